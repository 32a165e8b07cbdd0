"""The bad-input and fault matrix: every case ends in a clear one-line error or a truthful status, nothing lost.

One test per row of docs/master.md "What happens when": each runs a console script (``vafts-sim``,
``vafts-device``, ``vafts-report``) in a subprocess from its own working directory and asserts the
exit code, that no traceback is printed, the one-line message, and what is on disk afterwards
(``summary.json``'s status, the log's completeness). Runs are 2 ms of simulated time.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import time
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from cli_support import BIN, script
from conftest import build_gain_fmu

from vafts_cosim.app import EXIT_CODES
from vafts_cosim.log import TruncatedLogWarning, load_log, read_log

SHORT = ("sim.duration=0.002",)
NATIVE_GRAPH = ("engine=master", "graph=paper_native")
ENGINES = {"native": ("engine=native", "engine.chunk=200"), "master": NATIVE_GRAPH}
#: a parallel launcher's overrides for two jobs at once (Ray: a local Ray of two CPUs, whatever the machine has)
PARALLEL = {"joblib": ("hydra.launcher.n_jobs=2",), "ray": ("+hydra.launcher.ray.init.num_cpus=2",)}


def started(name: str, *args: str, cwd: Path) -> subprocess.Popen[str]:
    """Console script ``name`` started in its own process group (a terminal's Ctrl-C reaches all of it)."""
    cmd = [str(BIN / name), *args]
    return subprocess.Popen(
        cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def wait_for(condition: Callable[[], bool], timeout: float = 120.0) -> None:
    """Poll ``condition`` (an event, never a duration) until it holds; fail after ``timeout`` s."""
    end = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < end, "the event did not happen"
        time.sleep(0.05)


#: bytes of a log on disk by which its run is under way: metadata and a few flushed blocks (as tests/test_app.py)
UNDER_WAY = 32 * 1024


def logged(path: Path, size: int = UNDER_WAY) -> Callable[[], bool]:
    """Whether the log at ``path`` has ``size`` bytes on disk: its first blocks were written, so the run is past
    compiling (a signal then would reach the compiler) and under way."""
    return lambda: path.is_file() and path.stat().st_size >= size


def clean(proc: subprocess.CompletedProcess[str], code: int) -> None:
    """Exit code ``code`` and no Python traceback anywhere in the output."""
    assert proc.returncode == code, (proc.returncode, proc.stdout[-2000:], proc.stderr[-2000:])
    assert "Traceback" not in proc.stdout + proc.stderr


def one_line(proc: subprocess.CompletedProcess[str], program: str = "vafts-sim") -> str:
    """The one line ``program: message`` that is all of stderr."""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{program}: "), proc.stderr
    return lines[0]


def result(proc: subprocess.CompletedProcess[str]) -> str:
    """The result line a run prints last."""
    return proc.stdout.strip().splitlines()[-1]


def summary(run: Path) -> dict[str, Any]:
    return json.loads((run / "summary.json").read_text())


def finished_log(run: Path) -> dict[str, Any]:
    """The channels of a log its writer finished (a truncated one fails the test)."""
    contents = load_log(run / "run.mcap")
    assert contents.truncation is None, contents.truncation
    return contents.topics


def graph_dir(tmp: Path, graph: dict[str, Any], name: str = "mine") -> str:
    """A graph file ``graph/<name>.yaml`` in a user's config dir; the override putting it on Hydra's search path."""
    (tmp / "conf" / "graph").mkdir(parents=True, exist_ok=True)
    (tmp / "conf" / "graph" / f"{name}.yaml").write_text(yaml.safe_dump({"name": name, **graph}))
    return f"hydra.searchpath=[file://{tmp / 'conf'}]"


def run_graph(
    tmp: Path, graph: dict[str, Any], *args: str, env: dict[str, str] | None = None
) -> tuple[subprocess.CompletedProcess[str], Path]:
    """``vafts-sim`` on the user's graph ``graph`` (engine=master, 2 ms) in ``tmp``; the run and its directory."""
    run = tmp / "run"
    overrides = (*SHORT, "engine=master", graph_dir(tmp, graph), "graph=mine", f"hydra.run.dir={run}", *args)
    return script("vafts-sim", *overrides, cwd=tmp, env=env), run


@pytest.fixture(scope="module")
def discrete_fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return build_gain_fmu(tmp_path_factory.mktemp("discrete"), "discrete")


def gains(fmu: Path, *connections: tuple[str, str]) -> dict[str, Any]:
    """A graph of two gain FMUs a, b (y = k u, per signal), connected as given, every other input declared open
    at 0: no block of ours."""
    components = {n: {"kind": "fmu", "path": str(fmu), "parameters": {"k": 0.5}} for n in ("a", "b")}
    dsts = {d for _, d in connections}
    free = [f"{n}.u[{i}]" for n in ("a", "b") for i in (1, 2, 3) if f"{n}.u" not in dsts and f"{n}.u[{i}]" not in dsts]
    return {
        "components": components,
        "connections": [{"src": s, "dst": d} for s, d in connections],
        "open_inputs": dict.fromkeys(free, 0.0),
    }


# --- config errors at start: one line, exit 1, nothing written --------------------------------------------------

CONFIG_ERRORS = [
    ("step_zero", ["sim.step=0"], "sim.step = 0.0: must be in [1e-09, inf) (the log's time resolution"),
    ("step_nan", ["sim.step=nan"], "sim.step = nan: must be in [1e-09, inf)"),
    ("duration_inf", ["sim.duration=inf"], "sim.duration = inf: must be in (0, inf)"),
    ("step_negative", ["sim.step=-2e-5"], "sim.step = -2e-05: must be in [1e-09, inf)"),
    ("duration_negative", ["sim.duration=-1"], "sim.duration = -1.0: must be in (0, inf)"),
    ("substeps_zero_native", ["sim.substeps=0"], "sim.substeps = 0: must be in [1, 100000]"),
    ("substeps_zero_master", [*NATIVE_GRAPH, "sim.substeps=0"], "sim.substeps = 0: must be in [1, 100000]"),
    ("substeps_negative", ["sim.substeps=-3"], "sim.substeps = -3: must be in [1, 100000]"),
    ("torque_limit", ["controller.torque_limit=[-1,-1,-1]"], "controller.torque_limit = [-1.0, -1.0, -1.0]: must"),
    ("gain_negative", ["controller.aftsmc.kp=-5"], "controller.aftsmc.kp = -5.0: must be in (0, inf) ((28)"),
    ("gain_length", ["controller.aftsmc.kc1=[1.5,1.5]"], "controller.aftsmc.kc1 = [1.5, 1.5]: must have 3 elements"),
    ("added_key", ["+sim.stpe=1e-5"], "unknown key sim.stpe (no code reads it; did you mean sim.step?)"),
    ("sweep_one_bad_job", ["-m", "sim.step=2e-5,0", *SHORT], "sim.step = 0.0: must be in [1e-09, inf)"),
    # handled before this round, kept in the matrix
    ("unknown_key", ["sim.stepp=1e-5"], "unknown key sim.stepp (no such key; did you mean sim.step"),
    ("unknown_group", ["controller=pid"], "Could not find 'controller/pid'; Available options in 'controller': aftsmc"),
]


@pytest.mark.slow
@pytest.mark.parametrize(("args", "message"), [c[1:] for c in CONFIG_ERRORS], ids=[c[0] for c in CONFIG_ERRORS])
def test_a_config_error_stops_at_start_in_one_line(tmp_path, args, message):
    proc = script("vafts-sim", *args, cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    assert message in one_line(proc)
    assert not any(tmp_path.iterdir())  # no run or sweep directory


@pytest.mark.slow
def test_a_device_config_error_is_one_line(tmp_path):
    proc = script("vafts-device", "device.faults.loss=2", f"hydra.run.dir={tmp_path / 'device'}", cwd=tmp_path)
    clean(proc, 1)
    assert "device.faults.loss = 2.0: must be in [0, 1]" in one_line(proc, "vafts-device")


@pytest.mark.slow
def test_a_device_on_a_port_in_use_is_one_line_and_leaves_nothing(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as busy:
        busy.bind(("127.0.0.1", 0))
        port = busy.getsockname()[1]
        args = (f"link.port={port}", f"hydra.run.dir={tmp_path / 'device'}")
        proc = script("vafts-device", *args, cwd=tmp_path, env={"TMPDIR": str(scratch)})
    clean(proc, 1)
    assert f"cannot serve udp://127.0.0.1:{port} ([Errno 98] Address already in use)" in one_line(proc, "vafts-device")
    assert not list(scratch.iterdir())  # the plant FMU was never unpacked


# --- runs that end with a status ------------------------------------------------------------------------------


@pytest.mark.slow
def test_a_directory_as_fmu_path(tmp_path):
    (tmp_path / "Plant.fmu").mkdir()
    run = tmp_path / "run"
    proc = script(
        "vafts-sim", "engine=master", f"graph.components.plant.path={tmp_path / 'Plant.fmu'}", f"hydra.run.dir={run}",
        cwd=tmp_path,
    )  # fmt: skip
    clean(proc, EXIT_CODES["error"])
    assert "is a directory, not an FMU file" in result(proc)
    assert summary(run)["status"] == "error" and finished_log(run) == {}


@pytest.mark.slow
@pytest.mark.parametrize("fault", ["junk", "escaping", "no_binary"])
def test_a_broken_or_refused_fmu_leaves_nothing_behind(tmp_path, gain_fmu, fault):
    fmu = tmp_path / "Gain3.fmu"
    if fault == "junk":
        fmu.write_text("not a zip")
    else:
        shutil.copy(gain_fmu, fmu)
        with zipfile.ZipFile(fmu, "a") as zf:
            if fault == "escaping":
                zf.writestr("../../escaped.txt", "owned")
    if fault == "no_binary":
        with zipfile.ZipFile(gain_fmu) as src, zipfile.ZipFile(fmu, "w") as dst:
            for item in src.infolist():
                if not item.filename.startswith("binaries/"):
                    dst.writestr(item, src.read(item))
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    proc, run = run_graph(tmp_path, gains(fmu), env={"TMPDIR": str(scratch)})
    clean(proc, EXIT_CODES["error"])
    expected = {
        "junk": "is not a readable FMU (BadZipFile",
        "escaping": "would be written outside",
        "no_binary": "a: cannot load Gain3.fmu: ",
    }
    assert expected[fault] in result(proc) and summary(run)["status"] == "error"
    finished_log(run)
    assert not list(scratch.iterdir())  # no vafts_<name>_* extraction directory left
    assert not list(tmp_path.rglob("escaped.txt"))


@pytest.mark.slow
def test_a_feedthrough_cycle_is_refused_naming_it(tmp_path, gain_fmu):
    graph = gains(gain_fmu, ("a.y", "b.u"), ("b.y", "a.u"))
    proc, run = run_graph(tmp_path, graph)
    clean(proc, EXIT_CODES["error"])
    assert "direct-feedthrough cycle" in result(proc) and summary(run)["status"] == "error"
    finished_log(run)


@pytest.mark.smoke
@pytest.mark.parametrize("engine", ENGINES)
def test_divergence_ends_the_run_as_diverged(tmp_path, engine):
    run = tmp_path / "run"
    proc = script("vafts-sim", *ENGINES[engine], *SHORT, "sim.torque_abort=0.5", f"hydra.run.dir={run}", cwd=tmp_path)
    clean(proc, EXIT_CODES["diverged"])
    assert result(proc).startswith("[diverged]") and "exceeds" in result(proc)
    assert summary(run)["status"] == "diverged"
    finished_log(run)


@pytest.mark.smoke
@pytest.mark.parametrize("engine", ENGINES)
def test_ctrl_c_ends_the_run_as_interrupted_with_its_log_whole(tmp_path, engine):
    run = tmp_path / "run"
    proc = started("vafts-sim", *ENGINES[engine], "sim.duration=60", f"hydra.run.dir={run}", cwd=tmp_path)
    # past its metadata (a resolved config of over 8 KiB reaches the disk before the run starts): blocks logged
    wait_for(logged(run / "run.mcap", 64 * 1024))
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    clean(subprocess.CompletedProcess(proc.args, proc.returncode, out, err), EXIT_CODES["interrupted"])
    s = summary(run)
    assert s["status"] == "interrupted" and s["steps"] > 0
    assert len(finished_log(run)["/joint_states"]) == -(-s["steps"] // 50)  # every record up to the stop


@pytest.mark.slow
def test_two_runs_into_one_directory_the_second_is_refused(tmp_path):
    run = tmp_path / "run"
    first = started("vafts-sim", "sim.duration=60", f"hydra.run.dir={run}", cwd=tmp_path)
    wait_for(logged(run / "run.mcap"))
    overrides = (run / ".hydra" / "overrides.yaml").read_text()
    second = script("vafts-sim", *SHORT, "controller=smc", f"hydra.run.dir={run}", cwd=tmp_path)
    clean(second, EXIT_CODES["error"])
    assert f"{run} is in use by another run (pid {first.pid} on " in one_line(second)
    assert (run / ".hydra" / "overrides.yaml").read_text() == overrides  # the first run's files untouched
    os.killpg(first.pid, signal.SIGINT)
    first.communicate(timeout=60)
    assert summary(run)["status"] == "interrupted" and summary(run)["controller"] == "aftsmc"
    finished_log(run)


@pytest.mark.slow
def test_a_file_size_limit_ends_in_error_with_the_complete_chunks_readable(tmp_path):
    run = tmp_path / "run"
    # the compiled loop first, without the limit (its library is larger than the limit; its C source is not)
    clean(script("vafts-sim", *SHORT, f"hydra.run.dir={tmp_path / 'warm'}", cwd=tmp_path), 0)
    # SIGXFSZ would kill the run at the limit: vafts-sim ignores it, so the write fails with EFBIG
    cmd = f"ulimit -f 512; exec {BIN / 'vafts-sim'} sim.duration=0.2 log.every=5 hydra.run.dir={run}"
    proc = subprocess.run(["bash", "-c", cmd], cwd=tmp_path, capture_output=True, text=True, timeout=180)
    clean(proc, EXIT_CODES["error"])
    s = summary(run)
    assert s["status"] == "error" and "cannot write run.mcap at step" in s["message"]
    assert "File too large" in s["message"] and "File too large" in result(proc)
    contents = load_log(run / "run.mcap")
    assert contents.truncation is not None and contents.truncation.chunks > 0
    assert 0 < len(contents.topics["/joint_states"]) <= -(-s["steps"] // 5)


@pytest.mark.slow
def test_sigkill_leaves_a_log_the_reader_and_report_salvage(tmp_path):
    run = tmp_path / "runs" / "killed"
    proc = started("vafts-sim", "sim.duration=60", "engine.chunk=200", f"hydra.run.dir={run}", cwd=tmp_path)
    wait_for(logged(run / "run.mcap", 64 * 1024))
    os.killpg(proc.pid, signal.SIGKILL)
    proc.communicate(timeout=60)
    assert not (run / "summary.json").exists()
    with pytest.warns(TruncatedLogWarning, match=r"truncated: never finished .* complete chunks read, up to t = "):
        frames = read_log(run / "run.mcap")
    assert len(frames["/joint_states"]) > 10
    report = script("vafts-report", str(tmp_path / "runs"), "--out", str(tmp_path / "report"), cwd=tmp_path)
    clean(report, 1)
    assert "killed/run.mcap: killed (no summary.json: stopped before its end; truncated" in report.stderr
    salvaged = script(
        "vafts-report", str(tmp_path / "runs"), "--salvage", "--out", str(tmp_path / "salvaged"), cwd=tmp_path
    )
    clean(salvaged, 0)
    assert "| killed, logged to t = " in (tmp_path / "salvaged" / "REPORT.md").read_text()
    # the killed run's lock died with it: the directory takes a new run
    again = script("vafts-sim", *SHORT, f"hydra.run.dir={run}", cwd=tmp_path)
    clean(again, 0)
    assert summary(run)["status"] == "ok"


@pytest.mark.slow
def test_a_custom_graph_on_the_search_path_and_through_config_dir(tmp_path):
    searchpath = graph_dir(tmp_path, {"defaults": ["paper_native", "_self_"]})
    for i, args in enumerate(([searchpath, "graph=mine"], ["--config-dir", str(tmp_path / "conf"), "graph=mine"])):
        run = tmp_path / f"run{i}"
        proc = script("vafts-sim", *args, "engine=master", *SHORT, f"hydra.run.dir={run}", cwd=tmp_path)
        clean(proc, 0)
        assert result(proc).startswith("[ok] paper_q055 aftsmc none graph=mine engine=master: 100 steps")
        assert summary(run)["graph"] == "mine"
    proc = script("vafts-sim", "engine=master", "graph=mine", *SHORT, cwd=tmp_path)
    clean(proc, 1)
    assert "Could not find 'graph/mine'" in one_line(proc)


@pytest.mark.slow
def test_shell_completion_install_is_not_read_as_a_key(tmp_path):
    proc = script("vafts-sim", "--shell-completion", "install=bash", cwd=tmp_path)
    clean(proc, 0)
    assert "complete -o nospace -o default -F hydra_bash_completion vafts-sim" in proc.stdout


@pytest.mark.slow
def test_a_foreign_graph_is_named_by_its_graph_with_only_its_metrics(tmp_path, gain_fmu):
    graph = gains(gain_fmu, ("a.y", "b.u"))
    proc, run = run_graph(tmp_path, graph)
    clean(proc, 0)
    assert result(proc).startswith("[ok] graph=mine engine=master: 100 steps") and "T_max" not in result(proc)
    s = summary(run)
    assert (s["graph"], s["scenario"], s["controller"], s["outer_loop"]) == ("mine", None, None, None)
    assert s["metrics"] == {"over": "every step"}  # no error, torque, force or T_max of ours
    meta = load_log(run / "run.mcap").metadata
    assert meta["run"]["graph"] == meta["summary"]["graph"] == "mine"
    assert set(finished_log(run)) == {"/signals/a", "/signals/b"}


@pytest.mark.smoke
def test_lost_link_ends_as_link_lost(tmp_path):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # nobody listens there once closed
    run = tmp_path / "run"
    args = ("scenario=hardware_1khz", "engine=master", "graph=hil", f"link.port={port}", "link.connect_timeout=0.3")
    proc = script("vafts-sim", *args, "sim.duration=0.01", f"hydra.run.dir={run}", cwd=tmp_path)
    clean(proc, EXIT_CODES["link_lost"])
    assert "no state from the device within link.connect_timeout = 0.3 s" in result(proc)
    assert summary(run)["status"] == "link_lost"
    finished_log(run)


@pytest.mark.slow
def test_malformed_datagrams_are_counted_and_the_device_goes_on(tmp_path):
    device = started(
        "vafts-device", "scenario=hardware_1khz", "link.port=0", f"hydra.run.dir={tmp_path / 'd'}", cwd=tmp_path
    )
    assert device.stdout is not None
    banner = device.stdout.readline()
    port = int(banner.split("udp://", 1)[1].split(",", 1)[0].rsplit(":", 1)[1])
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        for junk in (b"", b"\x00" * 7, b"VAFT" + b"\xff" * 60, os.urandom(2000)):
            s.sendto(junk, ("127.0.0.1", port))
        s.settimeout(0.2)
        with pytest.raises(TimeoutError):
            s.recv(2048)  # nothing answers garbage
    device.send_signal(signal.SIGTERM)
    out, err = device.communicate(timeout=30)
    clean(subprocess.CompletedProcess(device.args, device.returncode, out, err), 0)
    counts = json.loads(out.strip().splitlines()[-1].split("vafts-device: ", 1)[1])
    assert sum(v for k, v in counts.items() if k.startswith("rejected")) >= 3


# --- reports ----------------------------------------------------------------------------------------------------


@pytest.mark.slow
def test_report_on_short_runs_and_copies(tmp_path):
    runs = tmp_path / "runs"
    proc = script("vafts-sim", *SHORT, f"hydra.run.dir={runs / 'a'}", cwd=tmp_path)
    clean(proc, 0)
    shutil.copytree(runs / "a", runs / "b")
    (runs / "broken").mkdir()
    (runs / "broken" / "run.mcap").write_bytes(b"\x00garbage" * 100)
    report = script("vafts-report", str(runs), "--out", str(tmp_path / "report"), cwd=tmp_path)
    clean(report, 0)
    assert "b/run.mcap: copy (config sha256 " in report.stderr and "broken/run.mcap: not MCAP" in report.stderr
    text = (tmp_path / "report" / "REPORT.md").read_text()
    claims = text.split("## Claims")[1].split("## Table 1")[0]
    assert "**not evaluated**: the runs end before T_max" in claims and "nan" not in claims
    assert "analysed 1 run(s)" in report.stdout


@pytest.mark.slow
def test_report_without_a_usable_log_fails_in_one_line_per_skip(tmp_path):
    (tmp_path / "runs" / "x").mkdir(parents=True)
    (tmp_path / "runs" / "x" / "run.mcap").write_bytes(b"")
    report = script("vafts-report", str(tmp_path / "runs"), cwd=tmp_path)
    clean(report, 1)
    assert report.stderr.splitlines() == [
        "skipped runs/x/run.mcap: truncated (empty file)",
        f"vafts-report: no usable run log under {tmp_path / 'runs'}",
    ]


# --- engine rows: what every engine records and checks ---------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
def test_engine_the_step_that_diverges_is_logged_and_named(tmp_path, engine):
    run = tmp_path / "run"
    proc = script(
        "vafts-sim",
        *ENGINES[engine],
        *SHORT,
        "log.every=1",
        "sim.torque_abort=0.5",
        f"hydra.run.dir={run}",
        cwd=tmp_path,
    )
    clean(proc, EXIT_CODES["diverged"])
    s = summary(run)
    assert "|controller.tau[3]| = " in s["message"]  # the signal and its value
    t = finished_log(run)["/joint_states"].index
    assert len(t) == s["steps"] + 1 and t[-1] == pytest.approx(s["steps"] * 2e-5)  # the offending record too


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
def test_engine_the_last_instant_is_logged(tmp_path, engine):
    run = tmp_path / "run"
    proc = script("vafts-sim", *ENGINES[engine], *SHORT, "log.every=1", f"hydra.run.dir={run}", cwd=tmp_path)
    clean(proc, 0)
    assert finished_log(run)["/joint_states"].index[-1] == pytest.approx(0.002)


@pytest.mark.slow
def test_engine_integer_and_boolean_outputs_are_logged_or_named(tmp_path, discrete_fmu):
    graph = {"components": {"a": {"kind": "fmu", "path": str(discrete_fmu)}}, "open_inputs": {"a.u": 0.0}}
    proc, run = run_graph(tmp_path, graph)
    clean(proc, 0)
    fields = set(finished_log(run)["/signals/a"])
    assert {"steps", "failed"} <= fields or all(name in proc.stderr for name in ("steps", "failed"))


@pytest.mark.slow
def test_engine_feedthrough_is_checked_per_signal(tmp_path, gain_fmu):
    """a.u[1] -> a.y[1] -> b.u[1] -> b.y[1] -> a.u[2] -> a.y[2]: a cycle of components, none of signals."""
    graph = gains(gain_fmu, ("a.y[1]", "b.u[1]"), ("b.y[1]", "a.u[2]"))
    proc, run = run_graph(tmp_path, graph)
    clean(proc, 0)
    assert summary(run)["status"] == "ok"
