"""The vafts-sim app end to end: single runs, config errors, Ctrl-C, multirun (basic and joblib), SSP export."""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from subprocess import PIPE

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd
from master_support import NATIVE, cli, run_outputs
from omegaconf import OmegaConf
from test_bad_input import PARALLEL

from vafts_cosim.app import EXIT_CODES, HYDRA_FLAGS, hydra_args
from vafts_cosim.config.compose import load_config
from vafts_cosim.log import McapLog, read_log
from vafts_cosim.observers.contact import contact_metrics
from vafts_cosim.run import run_experiment


@pytest.mark.smoke
def test_single_run_writes_log_and_summary(tmp_path):
    out = tmp_path / "run"
    proc = cli("scenario=paper_q055", "controller=aftsmc", "sim.duration=0.1", f"hydra.run.dir={out}", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    line = proc.stdout.strip().splitlines()[-1]
    assert (
        line.startswith("[ok] paper_q055 aftsmc none graph=paper_native engine=native: 5000 steps")
        and "run.mcap" in line
    )
    summary, channels, meta = run_outputs(out)
    assert summary["status"] == "ok" and summary["steps"] == 5000 and summary["wall_time_s"] > 0
    assert summary["metrics"]["max_abs_error_after_t_max"] is None  # 0.1 s is before T_max ~ 6.15 s
    assert len(channels["/joint_states"]) == 101  # k = 0, 50, .., 5000: the final state too
    assert "scenario:" in meta["run"]["config"] and json.loads(meta["run"]["versions"])["casadi"]
    assert len(meta["run"]["git_commit"]) in (40, 7)  # a commit hash, or "unknown" outside a checkout


@pytest.mark.slow
def test_summary_metrics_see_every_step_whatever_the_log_keeps(tmp_path):
    """A collision run logged every step and every 25 steps: the summary's metrics are the same, those of every step."""
    sweep = tmp_path / "sweep"
    base = ("scenario=collision", "outer_loop=vac", "sim.step=4e-5", "sim.duration=0.75")
    proc = cli("-m", *base, "log.every=1,25", f"hydra.sweep.dir={sweep}", cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stderr
    (every, logged, _), (sparse, _, _) = run_outputs(sweep / "0"), run_outputs(sweep / "1")
    assert every["metrics"] == sparse["metrics"]
    contact = every["metrics"]["contact"]
    # records k = 0 .. N: one more than the steps
    assert contact["samples"] == every["steps"] + 1 == 18751 and contact["contacts"] == 1
    # the every-step log holds the very samples the run's metrics saw
    force, v = logged["/wrench"], logged["/end_effector"]
    cols = [f"velocity[{i}]" for i in (1, 2, 3)]
    assert contact == pytest.approx(contact_metrics(force.index, force.to_numpy(), v[cols].to_numpy(), (1, 0, 0)))
    e = logged["/controller"][[f"error[{i}]" for i in (1, 2, 3)]].abs().max().to_numpy()
    assert every["metrics"]["max_abs_error"] == pytest.approx(e)


@pytest.mark.smoke
def test_config_error_fails_at_start_naming_the_valid_keys(tmp_path):
    proc = cli("engine=master", "graph.components.plant.paht=x.fmu", cwd=tmp_path)
    assert proc.returncode == 1
    assert "valid keys at graph.components.plant: kind, link, model, parameters, parameters_from, path" in proc.stderr
    assert not (tmp_path / "outputs").exists()


@pytest.mark.slow
def test_user_graph_error_is_a_summarised_run(tmp_path):
    out = tmp_path / "run"
    proc = cli(
        "engine=master",
        "graph=paper_native",
        "graph.connections.0.src=plant.ee_pos",
        f"hydra.run.dir={out}",
        cwd=tmp_path,
    )
    assert proc.returncode == 1
    summary, channels, meta = run_outputs(out)
    assert summary["status"] == "error" and "did you mean ee_position" in summary["message"]
    assert channels == {} and meta["summary"]["status"] == "error"


#: bytes of a log on disk by which its run is well under way (metadata and a few chunks: thousands of steps)
UNDER_WAY = 32 * 1024


def ctrl_c(tmp_path: Path, *args: str, once: Path | tuple[Path, ...]) -> subprocess.CompletedProcess[str]:
    """Run vafts-sim with ``args``; Ctrl-C its process group (as a terminal does) once every log ``once`` has
    UNDER_WAY bytes (the writer flushes per block: the run is past compiling and has logged blocks)."""
    cmd = [sys.executable, "-m", "vafts_cosim", *args]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=PIPE, stderr=PIPE, text=True, start_new_session=True)
    logs = (once,) if isinstance(once, Path) else once
    deadline = time.monotonic() + 120
    while not all(p.exists() and p.stat().st_size >= UNDER_WAY for p in logs) and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)


@pytest.mark.slow
@pytest.mark.parametrize("engine", [["engine=master", "graph=paper_native"], ["engine=native", "engine.chunk=200"]])
def test_ctrl_c_closes_the_log(tmp_path, engine):
    out = tmp_path / "run"
    proc = ctrl_c(tmp_path, *engine, "sim.duration=60", f"hydra.run.dir={out}", once=out / "run.mcap")
    assert proc.returncode == 130, proc.stderr
    summary, channels, meta = run_outputs(out)
    assert summary["status"] == "interrupted" and meta["summary"]["status"] == "interrupted"
    if engine[0] == "engine=master":
        assert summary["steps"] > 1000 and abs(len(channels["/joint_states"]) - summary["steps"] / 50) <= 1


@pytest.mark.parametrize("engine", [NATIVE, ["engine=native", "engine.chunk=200"]])
def test_an_interrupt_inside_a_log_write_loses_no_record(tmp_path, monkeypatch, engine):
    """SIGINT while a block is half logged: the run stops after that block, and the log holds all of it."""
    write, calls = McapLog.write, []

    def interrupted_write(log: McapLog, ks: np.ndarray, rows: np.ndarray) -> None:
        calls.append(len(ks))
        half = len(ks) // 2
        write(log, ks[:half], rows[:half])
        if len(calls) == 3:
            os.kill(os.getpid(), signal.SIGINT)
        write(log, ks[half:], rows[half:])

    monkeypatch.setattr(McapLog, "write", interrupted_write)
    # in process (sim.isolate=false): the test counts the writes it patched
    summary = run_experiment(load_config([*engine, "sim.duration=1", "log.every=7", "sim.isolate=false"]), tmp_path)
    assert summary["status"] == "interrupted" and len(calls) == 3
    steps, h = summary["steps"], summary["step"]
    t = read_log(tmp_path / "run.mcap")["/joint_states"].index
    assert len(t) == sum(calls) == -(-steps // 7)  # every record of the grid k % 7 == 0, k < steps
    assert t[-1] == pytest.approx((steps - 1) // 7 * 7 * h)


@pytest.mark.slow
def test_multirun_goes_on_after_a_failed_run(tmp_path):
    """Basic launcher, one job per value; a graph whose connection names no output fails that run only."""
    wire = "graph.connections.0.src=plant.ee_pos,plant.ee_position"
    proc = cli("-m", *NATIVE, wire, "sim.duration=0.02", f"hydra.sweep.dir={tmp_path / 'sweep'}", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    failed, ok = (run_outputs(tmp_path / "sweep" / str(i))[0] for i in (0, 1))
    assert ok["status"] == "ok" and failed["status"] == "error" and "did you mean ee_position" in failed["message"]


@pytest.mark.slow
def test_ctrl_c_stops_a_sweep_and_keeps_the_finished_runs(tmp_path):
    sweep = tmp_path / "sweep"
    proc = ctrl_c(tmp_path, "-m", "sim.duration=0.02,60,0.02", f"hydra.sweep.dir={sweep}", once=sweep / "1/run.mcap")
    assert proc.returncode == 130 and "interrupted; the runs that finished are kept" in proc.stderr, proc.stderr
    done, stopped = run_outputs(sweep / "0"), run_outputs(sweep / "1")
    assert done[0]["status"] == "ok" and len(done[1]["/joint_states"]) == 21
    assert stopped[0]["status"] == "interrupted" and stopped[2]["summary"]["status"] == "interrupted"
    assert not (sweep / "2").exists()  # the sweep stopped


@pytest.mark.slow
@pytest.mark.parametrize("name", ["joblib", "ray"])
def test_ctrl_c_of_a_parallel_sweep_lets_the_running_jobs_close_their_logs(tmp_path, name):
    launcher = (f"hydra/launcher={name}", *PARALLEL[name])
    sweep = tmp_path / "sweep"
    args = ("-m", *launcher, "sim.duration=60,60,0.02", f"hydra.sweep.dir={sweep}")
    proc = ctrl_c(tmp_path, *args, once=(sweep / "0/run.mcap", sweep / "1/run.mcap"))  # both jobs running
    assert proc.returncode == 130 and "running jobs close their logs" in proc.stderr, proc.stderr
    for job in ("0", "1"):
        summary, channels, meta = run_outputs(sweep / job)
        assert summary["status"] == "interrupted" and meta["summary"]["status"] == "interrupted"
        assert len(channels["/joint_states"]) == -(-summary["steps"] // 50)  # every record up to the stop
    assert not (sweep / "2").exists()


@pytest.mark.slow
def test_multirun_in_parallel_with_joblib(tmp_path):
    sweep = tmp_path / "sweep"
    proc = cli(
        "-m",
        "controller=aftsmc,smc",
        "scenario=paper_q055",
        "sim.duration=0.02",
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
        f"hydra.sweep.dir={sweep}",
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    assert "Joblib.Parallel(n_jobs=2" in proc.stderr + proc.stdout
    summaries = [run_outputs(sweep / str(i))[0] for i in (0, 1)]
    assert [s["controller"] for s in summaries] == ["aftsmc", "smc"]
    assert all(s["status"] == "ok" for s in summaries)
    assert all(len(read_log(sweep / str(i) / "run.mcap")["/joint_states"]) == 21 for i in (0, 1))


@pytest.mark.slow
def test_export_ssp(tmp_path, fmus):
    path = tmp_path / "paper.ssp"
    proc = cli("engine=master", f"export_ssp={path}", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    ssd = read_ssd(str(path))  # validated against the SSP 1.0 schema
    comps = {c.name: c for c in ssd.system.elements}
    assert set(comps) == {"plant", "wall", "controller"}
    assert len(ssd.system.connections) == 21
    params = {p.name: p.value for p in comps["plant"].parameterBindings[0].parameterValues[0].parameters}
    assert float(params["q0[3]"]) == 0.55 and float(params["internal_step"]) == 2e-5


@pytest.mark.slow
@pytest.mark.skipif(os.environ.get("VAFTS_SKIP_SUBMITIT") == "1", reason="submitit smoke test disabled")
def test_submitit_local_launcher(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    sweep = tmp_path / "sweep"
    proc = cli(
        "-m",
        "controller=aftsmc,smc",
        "sim.duration=0.02",
        "hydra/launcher=submitit_local",
        "hydra.launcher.timeout_min=5",
        f"hydra.sweep.dir={sweep}",
        cwd=tmp_path,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert all(run_outputs(sweep / str(i))[0]["status"] == "ok" for i in (0, 1))


def test_hydra_flags_match_hydras_own_parser():
    from hydra._internal.utils import get_args_parser  # the private parser that app.HYDRA_FLAGS copies

    def flags(actions):
        # option strings -> takes a value; --version prints and exits in Hydra's parser, a flag in ours
        return {tuple(sorted(a.option_strings)): a.nargs != 0 and a.dest != "version" for a in actions}

    ours = argparse.ArgumentParser(add_help=False)
    for names, options in HYDRA_FLAGS:
        ours.add_argument(*names, **options)
    theirs = [a for a in get_args_parser()._actions if a.option_strings]
    assert flags(ours._actions) == flags(theirs)


def test_hydra_args_reads_the_overrides_as_hydra_does():
    args = hydra_args(["-m", "--config-dir", "mine", "controller=aftsmc,smc", "sim.step=1e-5", "-i"])
    assert args.multirun and args.config_dir == "mine" and args.info == "all"
    assert args.overrides == ["controller=aftsmc,smc", "sim.step=1e-5"]
    assert hydra_args(["--cfg", "nonsense", "a=1"]).overrides == []  # a bad flag is Hydra's to report


@pytest.mark.parametrize(
    "argv",
    [
        ["a=1", "b=2"],
        ["-m", "a=1,2", "b=3"],
        ["--config-dir", "mine", "a=1"],
        ["--foo", "a=1"],
        ["--cfg", "nonsense", "a=1"],
        ["a=1", "--cfg", "job", "b=2"],
        ["a=1", "-m", "b=1,2"],
    ],
)
def test_hydra_args_leaves_to_hydra_what_its_parser_refuses(argv, capsys):
    from hydra._internal.utils import get_args_parser

    try:
        get_args_parser().parse_args(argv)
        refused = False
    except SystemExit:
        refused = True
    capsys.readouterr()
    assert bool(hydra_args(argv).unknown) == refused


#: a vafts-sim whose Hydra counts its compositions of the config (printed last, on stderr)
COUNTING = """
import atexit, sys
from hydra._internal.config_loader_impl import ConfigLoaderImpl
real, calls = ConfigLoaderImpl.load_configuration, []
def counted(self, *args, **kwargs):
    calls.append(kwargs.get("run_mode"))
    return real(self, *args, **kwargs)
ConfigLoaderImpl.load_configuration = counted
atexit.register(lambda: print(f"compositions: {len(calls)}", file=sys.stderr))
from vafts_cosim.app import cli
sys.argv = ["vafts-sim", *sys.argv[1:]]
cli()
"""


@pytest.mark.slow
def test_a_single_run_composes_its_config_once_as_hydra_would(tmp_path):
    """The pre-check, Hydra's run mode and the run share one composition (issue 26: start-up); Hydra's record of
    the run is as its own ``--run`` writes it (the mode and the override it adds), the job named ``app``."""
    out = tmp_path / "run"
    args = ["engine=master", "sim.duration=0.002", f"hydra.run.dir={out}"]
    proc = subprocess.run([sys.executable, "-c", COUNTING, *args], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip().splitlines()[-1] == "compositions: 1"
    assert run_outputs(out)[0]["status"] == "ok"
    hydra_cfg = OmegaConf.load(out / ".hydra" / "hydra.yaml").hydra
    assert hydra_cfg.mode == "RUN" and list(hydra_cfg.overrides.hydra) == [f"hydra.run.dir={out}", "hydra.mode=RUN"]
    assert hydra_cfg.job.name == "app" and (out / "app.log").is_file()
    bad = subprocess.run([sys.executable, "-c", COUNTING, "sim.stepp=1"], cwd=tmp_path, capture_output=True, text=True)
    assert bad.returncode == 1 and bad.stderr.splitlines()[0].startswith("vafts-sim: unknown key sim.stepp")
    assert bad.stderr.strip().splitlines()[-1] == "compositions: 1" and not (tmp_path / "outputs").exists()


#: a vafts-sim that prints, at exit, the modules it loaded of those a run over built FMUs must not load, and its
#: threads (Linux): OpenBLAS's pool would be more than the main one
LOADED = """
import atexit, os, sys
from vafts_cosim.app import LAUNCHING_PLUGINS, cli
def loaded():
    names = [m for m in sys.modules if m.split(".")[0] in ("tqdm", "optuna", "ray", "submitit", "pandas")
             or m.startswith("vafts_cosim.fmu.spec")
             or (m.startswith("hydra_plugins.") and m.count(".") > 1 and m.split(".")[1] in LAUNCHING_PLUGINS)]
    print("loaded:", sorted(names), "threads:", len(os.listdir("/proc/self/task")), file=sys.stderr)
atexit.register(loaded)
sys.argv = ["vafts-sim", *sys.argv[1:]]
cli()
"""


@pytest.mark.slow
def test_a_single_run_loads_no_launcher_and_no_bar(tmp_path):
    """A single run over built FMUs (issue 26: start-up) imports no launcher or sweeper plugin module, no tqdm (its
    output is a file) and not the FMU declarations; numpy's BLAS starts no thread; the exit handlers run (the
    last line is the one above, app.log is closed with the outcome line), the exit codes are the statuses'."""
    out = tmp_path / "run"
    args = ["engine=master", "sim.duration=0.002", f"hydra.run.dir={out}", "sim.isolate=false"]
    proc = subprocess.run([sys.executable, "-c", LOADED, *args], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.strip().splitlines()[-1] == "loaded: [] threads: 1"
    assert run_outputs(out)[0]["status"] == "ok"
    assert (out / "app.log").read_text().strip().splitlines()[-1].endswith(proc.stdout.strip().splitlines()[-1])
    diverged = [*args[:2], f"hydra.run.dir={tmp_path / 'diverged'}", "sim.torque_abort=1e-9"]
    proc = subprocess.run([sys.executable, "-c", LOADED, *diverged], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == EXIT_CODES["diverged"] and proc.stderr.strip().endswith("loaded: [] threads: 1")
    assert "[diverged]" in (tmp_path / "diverged" / "app.log").read_text()


@pytest.mark.slow
def test_a_single_run_may_name_a_launcher(tmp_path):
    """A single run whose config names a launcher plugin's config (left out of a run's plugin scan) composes again
    with every plugin: it runs, and Hydra's record names that launcher."""
    pytest.importorskip("hydra_plugins.hydra_joblib_launcher")
    out = tmp_path / "run"
    proc = cli("engine=master", "sim.duration=0.002", "hydra/launcher=joblib", f"hydra.run.dir={out}", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert OmegaConf.load(out / ".hydra" / "hydra.yaml").hydra.runtime.choices["hydra/launcher"] == "joblib"
    assert run_outputs(out)[0]["status"] == "ok"


def test_a_runs_plugins_are_hydras_but_the_launchers():
    """app.RunPlugins finds every plugin of Hydra's own scan but those of the launcher and sweeper packages."""
    from hydra.core.plugins import Plugins

    from vafts_cosim.app import LAUNCHING_PLUGINS, RunPlugins

    ours = set(RunPlugins().class_name_to_class)
    hydras = set(Plugins.instance().class_name_to_class)
    left_out = {n for n in hydras if n.startswith("hydra_plugins.") and n.split(".")[1] in LAUNCHING_PLUGINS}
    assert "hydra._internal.core_plugins.file_config_source.FileConfigSource" in ours
    assert ours == hydras - left_out and left_out


@pytest.mark.slow
def test_hydras_own_flags_stay_hydras(tmp_path):
    """``--version`` prints Hydra's version and runs nothing, as Hydra's command line does."""
    proc = cli("--version", "sim.duration=0.002", cwd=tmp_path)
    assert proc.returncode == 0 and proc.stdout.startswith("Hydra ") and not any(tmp_path.iterdir())
