"""Where a single ``vafts-sim`` run's CPU goes, phase by phase (docs/performance.md, "A whole run against FMPy's").

Each of ``--runs`` fresh processes runs the app's ``cli`` with marks at the phases' ends (CPU time of the process;
the run's child from ``getrusage(RUSAGE_CHILDREN)``); the table gives each phase's least time over the runs, then
the whole run of an empty Hydra app (benchmarks/tools/empty_hydra_app.py, one after each run, the least), whose
start-up and exit are in every Hydra app's run, and how much the sum exceeds it.
The project's modules are compiled to bytecode first, as an install compiles them.

Usage: ``.venv/bin/python benchmarks/bench_startup.py [--runs N] [vafts-sim overrides ...]``
(default: ``engine=master sim.duration=0.002``).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile

from bench_step import compile_bytecode, empty_hydra_run

#: the instrumented app: prints the marks as JSON on its last stderr line
PROBE = r"""
import atexit, json, resource, sys, time
marks = [("interpreter start, site", time.process_time())]
import vafts_cosim.app as app
marks.append(("import vafts_cosim.app", time.process_time()))
from hydra._internal import hydra as H
compose, run_job, validate, wiring = H.Hydra.compose_config, H.run_job, app.validate, app.wiring
def mark(name, f):
    def marked(*a, **k):
        out = f(*a, **k)
        marks.append((name, time.process_time()))
        return out
    return marked
def composed(self, *a, **k):
    marks.append(("the run's plugin scan, Hydra's app", time.process_time()))
    return mark("the composition", compose)(self, *a, **k)
H.Hydra.compose_config = composed
app.validate = mark("validation", validate)
app.wiring = mark("wiring check", wiring)
H.run_job = mark("Hydra's job, the run's imports, the fork", run_job)
def report():
    child = resource.getrusage(resource.RUSAGE_CHILDREN)
    times = [t - s for (_, s), (_, t) in zip([("", 0.0), *marks], marks)]
    phases = dict(zip([n for n, _ in marks], times)) | {"the run's child": child.ru_utime + child.ru_stime}
    print(json.dumps(phases), file=sys.stderr)
atexit.register(report)
sys.argv = ["vafts-sim", *sys.argv[1:]]
app.cli()
"""


def phases(overrides: list[str]) -> dict[str, float]:
    """The CPU seconds of each phase of one run of ``overrides`` in a fresh process."""
    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.run(
            [sys.executable, "-c", PROBE, *overrides, f"hydra.run.dir={tmp}"], capture_output=True, text=True
        )
    if proc.returncode != 0:
        raise SystemExit(f"bench_startup: the run failed: {proc.stderr.strip().splitlines()[-1:]}")
    return json.loads(proc.stderr.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=4, help="fresh processes; each phase's least time is printed")
    ap.add_argument("overrides", nargs="*", default=["engine=master", "sim.duration=0.002"])
    args = ap.parse_args()
    compile_bytecode()
    # interleaved, so that a slow spell of a shared machine meets both alike
    pairs = [(phases(args.overrides), empty_hydra_run(1)) for _ in range(args.runs)]
    runs, empty = [r for r, _ in pairs], min(e for _, e in pairs)
    least = {name: min(r[name] for r in runs) for name in runs[0]}
    print(f"vafts-sim {' '.join(args.overrides)}: CPU seconds, least of {args.runs} runs per phase")
    for name, t in least.items():
        print(f"{name:<44} {t:6.3f}")
    print(f"{'sum':<44} {sum(least.values()):6.3f}")
    print(f"{'an empty Hydra app, whole run':<44} {empty:6.3f}  (benchmarks/tools/empty_hydra_app.py)")
    print(f"{'the sum beyond it':<44} {sum(least.values()) - empty:6.3f}")


if __name__ == "__main__":
    main()
