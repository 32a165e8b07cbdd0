"""Cost of one communication step of the paper closed loop in every executor, beside FMPy's container FMU.

Every line runs the same graph (conf/graph/paper.yaml: plant, wall and controller; its native twin
graph=paper_native for the native blocks) at the same step; its wiring comes from the graph alone:

* ``master, compiled core, 3 FMUs``: engine=master, the Schedule run in C over the FMUs' fmi2 functions;
* ``master, Python loop, 3 FMUs``: the same with engine.compiled=false;
* ``master, compiled core, 3 FMI 3.0 FMUs``: the same graph over fmus/fmi3/ (fmi3 functions);
* ``FMPy container FMU, 3 FMUs``: FMPy's container (fmpy.container_fmu, written by
  vafts_cosim.graph.container.write_container from the same graph), one fmi2DoStep per step: the tool a
  user would pick to run the three FMUs as one at C speed;
* ``FMPy container FMU, 1 ms doStep``: the same container stepped as ``fmpy.simulate_fmu`` steps it recording at
  1 kHz: one fmi2DoStep of 1 ms, 50 internal steps, so that Python's ctypes call is paid once per 50 steps;
* ``master, compiled core, native blocks``: engine=master graph=paper_native;
* ``native (fused)``: engine=native, the graph composed into one compiled CasADi function;
* the full ``vafts-sim`` run of 10 s (500,000 steps, MCAP log and metrics) with engine=master and
  engine=native, as a user starts it (a subprocess of the console script);
* a whole 4 s ``vafts-sim engine=master`` run (log at 1 kHz) beside a whole FMPy run of the container FMU
  (``fmpy.simulate_fmu`` in a fresh ``python -c`` process, outputs recorded at 1 kHz), both timed alike (CPU
  time of the child process, start to exit), and both again over 2 ms: their start-up and exit alone, beside
  that of an empty Hydra app (benchmarks/tools/empty_hydra_app.py), the floor of any Hydra app's run; then the
  CPU time of Hydra's composition in a single run (also with OmegaConf's pure-Python YAML loader) and in the
  empty app (``COMPOSITION_PROBE``), and what the whole-run target leaves, beyond the empty app, the
  composition of conf/ and FMPy's steps, for the rest of a run, beside what a run spends on it. The project's
  modules are compiled to bytecode first, as an install compiles them (FMPy's are).

Lines are the best of three timed runs, the lines interleaved (a round of all after another), set-up left
out (an executor is timed between its first and last progress report; the container as the difference
between a long and a short run). Times are CPU times of the process (the full runs: of the child
process), so that other load on a shared machine shifts them less than wall time would; every line runs
on one thread. The whole runs and their 2 ms twins are interleaved too, best of 3 (the full runs best of
2). The ratios are the targets of the issues "One graph, compiled" and "What a user sees"
(docs/performance.md).

Usage: ``.venv/bin/python benchmarks/bench_step.py [--steps N] [--full-duration S] [--json PATH]``.
"""

from __future__ import annotations

import argparse
import compileall
import contextlib
import ctypes
import itertools
import json
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import casadi as ca
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import vafts_cosim
from vafts_cosim.components.native import NativeBlock, advance, output_update, with_fixed
from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.fused import compose
from vafts_cosim.engines.select import make_engine
from vafts_cosim.fmu.build import build_fmus
from vafts_cosim.graph.container import write_container
from vafts_cosim.graph.schedule import lower
from vafts_cosim.graph.spec import graph_spec

STEP = 2e-5
BASE = ["scenario=paper_q055", f"sim.step={STEP}", "sim.substeps=1"]
#: graph=paper over the FMI 3.0 builds of the same FMUs
FMI3 = [
    f"graph.components.{k}.path=${{project:}}/fmus/fmi3/{f}"
    for k, f in (("plant", "VaftsOmniPlant.fmu"), ("controller", "VaftsController.fmu"), ("wall", "VaftsWall.fmu"))
]
TARGETS = {
    "compiled master / container": 1.0,
    "compiled master, native blocks / fused native": 1.2,
    "fused native us/step": 0.8,
    "full run master / native": 2.0,
    "whole 4 s run: vafts-sim master / FMPy container": 1.2,
}
#: simulated seconds of the whole-run comparison with FMPy's container (issue 26), and of the run that times the
#: start-up and exit of both alone
WHOLE_RUN = 4.0
START_UP = 0.002


class NullSink:
    """Discards records (the benchmark times stepping, not logging)."""

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        pass


def engine_step(overrides: list[str], n: int) -> Callable[[], float]:
    """One timing of the engine of ``overrides``: seconds per step between its first and last progress report."""
    cfg = load_config([*BASE, *overrides])

    def timed() -> float:
        marks: list[tuple[int, float]] = []
        outcome = make_engine(cfg).run(n, NullSink(), lambda done: marks.append((done, time.process_time())))
        assert outcome.status == "ok", outcome.message
        (k1, t1), (k2, t2) = marks[0], marks[-1]
        return (t2 - t1) / (k2 - k1)

    return timed


def container_step(unzip: str, n: int, per: int) -> Callable[[], float]:
    """One timing of FMPy's container FMU extracted in ``unzip`` (graph=paper, fixed internal step ``STEP``), one
    doStep of ``per`` steps at a time: seconds per step, its set-up cancelled by subtracting a short run's time."""
    md = read_model_description(unzip)

    def run(steps: int) -> None:
        fmu = FMU2Slave(
            guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="c"
        )
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        do = fmu.dll["fmi2DoStep"]
        do.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        c = fmu.component
        for k in range(steps // per):
            if do(c, k * per * STEP, per * STEP, 1) > 1:
                raise RuntimeError(f"container doStep failed at step {k * per}")
        fmu.terminate()
        fmu.freeInstance()

    warm = 200 * per

    def timed() -> float:
        t0 = time.process_time()
        run(warm)
        t1 = time.process_time()
        run(n + warm)
        t2 = time.process_time()
        return ((t2 - t1) - (t1 - t0)) / n

    run(warm)
    return timed


def paper_container(directory: Path) -> Path:
    """FMPy's container FMU of graph=paper (vafts_cosim.graph.container.write_container), written into ``directory``:
    a fixed internal step ``STEP``, the plant's q3 among its outputs."""
    graph = graph_spec(load_config([*BASE, "engine=master", "graph=paper"]))
    return write_container(graph, lower(graph, "gauss_seidel"), directory / "loop.fmu", STEP, {"plant": ["q[3]"]})


@contextlib.contextmanager
def extracted_container() -> Iterator[str]:
    """:func:`paper_container`, extracted while in use."""
    with tempfile.TemporaryDirectory() as tmp:
        unzip = extract(str(paper_container(Path(tmp))))
        try:
            yield unzip
        finally:
            shutil.rmtree(unzip, ignore_errors=True)


def best_of(lines: dict[str, Callable[[], float]], repeat: int) -> dict[str, float]:
    """The least of ``repeat`` timings of each line, the lines interleaved in each round, so that a slow spell of a
    shared machine meets them alike."""
    best = dict.fromkeys(lines, float("inf"))
    for _ in range(repeat):
        for name, timed in lines.items():
            best[name] = min(best[name], timed())
    return best


#: a command of a whole run, given a fresh directory for its outputs
Command = Callable[[Path], list[str]]


def empty_hydra_app(out: Path) -> list[str]:
    """The empty Hydra app (benchmarks/tools/empty_hydra_app.py): the start-up and exit every Hydra app's run has."""
    return [sys.executable, str(Path(__file__).parent / "tools" / "empty_hydra_app.py"), f"hydra.run.dir={out}"]


def vafts_sim(engine: str, duration: float) -> Command:
    """``vafts-sim engine=<engine> sim.duration=<duration>`` (log, metrics, summary) as a user starts it."""
    exe = str(Path(sys.executable).parent / "vafts-sim")
    return lambda out: [exe, f"engine={engine}", f"sim.duration={duration}", f"hydra.run.dir={out}"]


def fmpy_run(container: Path, duration: float) -> Command:
    """A whole FMPy run of ``container`` as a user scripts it: ``fmpy.simulate_fmu`` in a fresh process, recording its
    outputs at 1 kHz (the container steps 2e-5 s inside)."""
    code = f"import fmpy; fmpy.simulate_fmu({str(container)!r}, stop_time={duration}, output_interval=1e-3)"
    return lambda out: [sys.executable, "-c", code]


def fresh_dirs(root: Path) -> Iterator[Path]:
    """Directories below ``root`` that no run has used: one for each run's outputs."""
    return (root / str(i) for i in itertools.count())


def cpu_times(commands: dict[str, Command], repeat: int) -> dict[str, float]:
    """The least CPU time (of the process and its children, start to exit) of each command over ``repeat`` rounds,
    interleaved (:func:`best_of`)."""
    with tempfile.TemporaryDirectory() as tmp:
        dirs = fresh_dirs(Path(tmp))

        def timed(command: Command) -> Callable[[], float]:
            def run() -> float:
                t0 = children_cpu()
                subprocess.run(command(next(dirs)), check=True, capture_output=True)
                return children_cpu() - t0

            return run

        return best_of({name: timed(command) for name, command in commands.items()}, repeat)


#: runs a Hydra app's script with ``sys.argv`` from its own, then prints (stderr, last line) the CPU seconds spent in
#: Hydra's compositions (``Hydra.compose_config``: for ``vafts-sim``, the one its single run does)
COMPOSITION_PROBE = r"""
import atexit, runpy, sys, time
from hydra._internal.hydra import Hydra
compose, spent = Hydra.compose_config, []
def timed(self, *args, **kwargs):
    start = time.process_time()
    try:
        return compose(self, *args, **kwargs)
    finally:
        spent.append(time.process_time() - start)
Hydra.compose_config = timed
atexit.register(lambda: print(sum(spent), file=sys.stderr))
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


#: put before the probe: OmegaConf's own YAML loader (pure Python) in place of libyaml's (vafts_cosim.config.compose)
PURE_PYTHON_YAML = (
    "import omegaconf._utils, vafts_cosim.config.compose as c; omegaconf._utils.get_yaml_loader = c.OMEGACONF_LOADER\n"
)


def compositions(repeat: int = 3) -> dict[str, float]:
    """CPU seconds of the composition in a whole run of ``vafts-sim engine=master`` (Hydra's composition of conf/ with
    the run's overrides; then the same with OmegaConf's pure-Python YAML loader) and of the empty Hydra app (Hydra's
    own ``hydra`` config only), each a fresh process, interleaved, the least of ``repeat``."""
    with tempfile.TemporaryDirectory() as tmp:
        dirs = fresh_dirs(Path(tmp))

        def timed(before: str, command: Command) -> Callable[[], float]:
            def run() -> float:
                argv = command(next(dirs))
                script = argv[1:] if argv[0] == sys.executable else argv
                probe = [sys.executable, "-c", before + COMPOSITION_PROBE, *script]
                proc = subprocess.run(probe, check=True, capture_output=True, text=True)
                return float(proc.stderr.strip().splitlines()[-1])

            return run

        run = vafts_sim("master", START_UP)
        lines = {
            "vafts-sim": timed("", run),
            "vafts-sim, pure-Python YAML": timed(PURE_PYTHON_YAML, run),
            "an empty Hydra app": timed("", empty_hydra_app),
        }
        return best_of(lines, repeat)


def empty_hydra_run(runs: int = 2) -> float:
    """CPU time of a whole run of the empty Hydra app, best of ``runs``."""
    return cpu_times({"empty": empty_hydra_app}, runs)["empty"]


def whole_runs(full_duration: float) -> dict[str, float]:
    """CPU time of every whole run the benchmark compares, interleaved, best of 3 (the full runs' of 2)."""
    with tempfile.TemporaryDirectory() as tmp:
        container = paper_container(Path(tmp))
        times = cpu_times(
            {
                "whole vafts-sim engine=master": vafts_sim("master", WHOLE_RUN),
                "whole FMPy container": fmpy_run(container, WHOLE_RUN),
                "start-up vafts-sim engine=master": vafts_sim("master", START_UP),
                "start-up FMPy container": fmpy_run(container, START_UP),
                "start-up an empty Hydra app": empty_hydra_app,
            },
            3,
        )
    full = cpu_times({f"full {e}": vafts_sim(e, full_duration) for e in ("master", "native")}, 2)
    return times | full


def compile_bytecode() -> None:
    """The project's modules compiled to bytecode, as an install compiles them (pip does; FMPy's are): in a checkout
    without ``__pycache__`` (``PYTHONDONTWRITEBYTECODE``) every timed run would compile each module anew, ~0.1 s."""
    for package in (Path(vafts_cosim.__file__).parent, Path(vafts_cosim.__file__).parent.parent / "hydra_plugins"):
        if package.is_dir():
            compileall.compile_dir(package, quiet=1)


def children_cpu() -> float:
    """User plus system CPU seconds of the finished child processes."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


#: CasADi operations that are calls into the C maths library
LIBM = ("SIN", "COS", "TAN", "POW", "TANH", "EXP", "LOG", "SQRT", "ATAN2", "ASIN", "ACOS", "ATAN")


def operations(f: ca.Function) -> dict[str, int]:
    """How many CasADi operations of each kind ``f`` evaluates."""
    names = {getattr(ca, n): n.removeprefix("OP_") for n in dir(ca) if n.startswith("OP_")}
    counts: dict[str, int] = {}
    for k in range(f.n_instructions()):
        name = names.get(f.instruction_id(k), "?")
        counts[name] = counts.get(name, 0) + 1
    return counts


def work(counts: dict[str, int]) -> int:
    """The operations of ``counts`` besides reading inputs and writing outputs."""
    return sum(counts.values()) - counts.get("INPUT", 0) - counts.get("OUTPUT", 0)


def fused_operations() -> dict[str, int]:
    """The composed period function of engine=native."""
    graph = graph_spec(load_config([*BASE, "engine=native"]))
    return operations(compose(graph, lower(graph, "gauss_seidel"), STEP).period)


def core_operations() -> dict[str, int]:
    """Per block of the core over native blocks, the operations of its fused call per step (``output_update``
    or ``advance``, with the run's fixed entries), as vafts_cosim/engines/compiled.py picks them."""
    out = {}
    for b in graph_spec(load_config([*BASE, "engine=master", "graph=paper_native"])).blocks:
        native = NativeBlock(b)  # its parameters and the entries the run fixes
        spec, fixed = native.spec, native.fixed
        for name, f in (("output_update", output_update(spec)), ("advance", advance(spec))):
            if f is not None:
                out[f"{b.name} {name}"] = work(operations(with_fixed(f, spec, fixed) if fixed else f))
                break
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20_000, help="steps per timed run of the master and the container")
    ap.add_argument("--full-duration", type=float, default=10.0, help="simulated seconds of the full vafts-sim runs")
    ap.add_argument("--json", type=Path, default=None, help="also write the figures as JSON to this path")
    args = ap.parse_args()
    build_fmus()
    n = args.steps
    with extracted_container() as unzip:
        lines = {
            "master, compiled core, 3 FMUs": engine_step(["engine=master", "graph=paper"], n),
            "master, Python loop, 3 FMUs": engine_step(["engine=master", "graph=paper", "engine.compiled=false"], n),
            "master, compiled core, 3 FMI 3.0 FMUs": engine_step(["engine=master", "graph=paper", *FMI3], n),
            "FMPy container FMU, 3 FMUs": container_step(unzip, n, 1),
            "FMPy container FMU, 1 ms doStep": container_step(unzip, n, 50),
            "master, compiled core, native blocks": engine_step(["engine=master", "graph=paper_native"], 10 * n),
            "native (fused)": engine_step(["engine=native"], 20 * n),
        }
        us = {k: v * 1e6 for k, v in best_of(lines, 3).items()}
    compile_bytecode()
    runs = whole_runs(args.full_duration)
    full = {e: runs[f"full {e}"] for e in ("master", "native")}
    whole = {k: runs[f"whole {k}"] for k in ("vafts-sim engine=master", "FMPy container")}
    fixed = {k: runs[f"start-up {k}"] for k in ("vafts-sim engine=master", "FMPy container", "an empty Hydra app")}
    native = us["native (fused)"]
    print(f"communication step {STEP:g} s, paper_q055, AFTSMC; best of 3 timed runs per line, CPU time")
    print(f"{'executor':<40} {'us/step':>9} {'steps/s':>12} {'x native':>9}")
    for name, v in us.items():
        print(f"{name:<40} {v:>9.2f} {1e6 / v:>12,.0f} {v / native:>9.2f}")
    print(
        f"full vafts-sim run, {args.full_duration:g} s simulated, CPU time: "
        + ", ".join(f"engine={e} {t:.2f} s" for e, t in full.items())
    )
    print(
        f"whole run, {WHOLE_RUN:g} s simulated, recording at 1 kHz, CPU time of the process: "
        + ", ".join(f"{k} {t:.2f} s" for k, t in whole.items())
    )
    print(
        f"of which start-up and exit (the same, {START_UP:g} s simulated): "
        + ", ".join(f"{k} {t:.2f} s" for k, t in fixed.items())
    )
    ratios = {
        "compiled master / container": us["master, compiled core, 3 FMUs"] / us["FMPy container FMU, 3 FMUs"],
        "compiled master, native blocks / fused native": us["master, compiled core, native blocks"] / native,
        "fused native us/step": native,
        "full run master / native": full["master"] / full["native"],
        "whole 4 s run: vafts-sim master / FMPy container": whole["vafts-sim engine=master"] / whole["FMPy container"],
    }
    print(f"{'target':<48} {'measured':>9} {'at most':>8}")
    for name, value in ratios.items():
        mark = "ok" if value <= TARGETS[name] else "MISSED"
        print(f"{name:<48} {value:>9.2f} {TARGETS[name]:>8.2f}  {mark}")
    print(
        f"compiled master / container at 1 ms doStep: "
        f"{us['master, compiled core, 3 FMUs'] / us['FMPy container FMU, 1 ms doStep']:.2f} (no target)"
    )
    # an app that composed no config, loaded no FMU, logged nothing and stepped as fast as the container
    empty, fmpy_steps = fixed["an empty Hydra app"], whole["FMPy container"] - fixed["FMPy container"]
    floor = (empty + fmpy_steps) / whole["FMPy container"]
    print(f"the least a Hydra app's whole 4 s run could be / FMPy container: {floor:.2f} (its start-up, FMPy's steps)")
    composed = compositions()
    config = composed["vafts-sim"] - composed["an empty Hydra app"]
    # what the target leaves, and what a run spends, beyond the empty app, the composition of conf/ and FMPy's steps
    target = TARGETS["whole 4 s run: vafts-sim master / FMPy container"]
    budget = target * whole["FMPy container"] - empty - config - fmpy_steps
    spent = whole["vafts-sim engine=master"] - empty - config - fmpy_steps
    print(
        f"the composition of conf/ in a single run: {composed['vafts-sim']:.3f} s (with OmegaConf's pure-Python YAML "
        f"loader {composed['vafts-sim, pure-Python YAML']:.3f} s), Hydra's own config in the empty "
        f"app: {composed['an empty Hydra app']:.3f} s; beyond the empty app, this composition and FMPy's steps, "
        f"the target leaves {budget:.2f} s for the rest of a run (validation, FMU loading, crash isolation, log, "
        f"metrics, steps slower than FMPy's), which spends {spent:.2f} s"
    )
    ops = fused_operations()
    calls = {k: v for k, v in ops.items() if k in LIBM}
    print(
        f"fused period: {work(ops)} operations, "
        f"{sum(calls.values())} libm calls ({', '.join(f'{v} {k.lower()}' for k, v in sorted(calls.items()))})"
    )
    blocks = core_operations()
    print("core over native blocks, per step: " + ", ".join(f"{k} {v} operations" for k, v in blocks.items()))
    if args.json is not None:
        report = {"step": STEP, "us_per_step": us, "full_run_s": full, "whole_run_s": whole, "ratios": ratios}
        report["start_up_s"] = fixed
        report["hydra_floor"] = floor
        report["compositions_s"] = composed
        report["budget_s"] = {"left by the target": budget, "spent": spent}
        report["targets"] = TARGETS
        args.json.write_text(json.dumps(report, indent=2) + "\n")


if __name__ == "__main__":
    main()
