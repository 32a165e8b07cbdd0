"""The bad-input and fault matrix, round 3 (issue 25): a crashing FMU, an unwired graph, a signalled sweep, a log
that lies, a disk too small, and the tracebacks left after round 2 (tests/test_bad_input.py has the others).

Each case runs a console script (``vafts-sim``, ``vafts-report``, ``vafts-build-fmus``) in a subprocess from
its own working directory, as a user would, and checks the exit code, that no traceback is printed, the one
line, and what is on disk. The FMUs that crash are built here, from tests/data/gain_fmu/gain.c.
"""

from __future__ import annotations

import json
import os
import re
import signal
import stat
import subprocess
from pathlib import Path

import pytest
import yaml
from cli_support import BIN, script
from conftest import build_gain_fmu
from test_bad_input import (
    NATIVE_GRAPH,
    PARALLEL,
    SHORT,
    clean,
    finished_log,
    gains,
    graph_dir,
    logged,
    one_line,
    result,
    run_graph,
    started,
    summary,
    wait_for,
)

from vafts_cosim.app import EXIT_CODES
from vafts_cosim.interrupts import descendants
from vafts_cosim.log import load_log
from vafts_cosim.run import write_atomically

pytestmark = pytest.mark.slow  # every case starts a console script

LAUNCHERS = ("basic", "joblib", "submitit_local", "ray")


def nothing_written(tmp_path: Path) -> None:
    """No run or sweep directory: only the user's own config dir (if any) is there."""
    assert {p.name for p in tmp_path.iterdir()} <= {"conf"}


# --- 5. tracebacks that remained: one line naming the file or override ------------------------------------------


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("name: mine\ncomponents: {a: [\n", "3:1: not valid YAML (while parsing a flow node: did not find exp"),
        ("name: mine\nname: again\ncomponents: {}\n", "2:1: not valid YAML (while constructing a mapping: found dup"),
    ],
    ids=["syntax_error", "duplicate_key"],
)
def test_a_graph_file_that_is_not_yaml_is_one_line(tmp_path, text, problem):
    searchpath = graph_dir(tmp_path, {})
    (tmp_path / "conf" / "graph" / "mine.yaml").write_text(text)
    proc = script("vafts-sim", searchpath, "graph=mine", *SHORT, cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    assert f"{tmp_path / 'conf' / 'graph' / 'mine.yaml'}:{problem}" in one_line(proc)
    nothing_written(tmp_path)


@pytest.mark.parametrize("override", ["sim.step=[1", "controller.aftsmc.kc1=[1.5,1.5", "sim.duration=1)"])
def test_an_override_hydra_cannot_parse_is_one_line(tmp_path, override):
    proc = script("vafts-sim", override, cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    assert f"vafts-sim: override {override!r} cannot be parsed: " in one_line(proc)
    nothing_written(tmp_path)


@pytest.mark.parametrize("multirun", [False, True], ids=["run", "sweep"])
def test_a_run_directory_that_cannot_be_created_is_one_line(tmp_path, multirun):
    (tmp_path / "a_file").write_text("not a directory")
    where = tmp_path / "a_file" / "run"
    args = ["-m", "controller=aftsmc,smc", f"hydra.sweep.dir={where}"] if multirun else [f"hydra.run.dir={where}"]
    proc = script("vafts-sim", *args, *SHORT, cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    what = "sweep" if multirun else "run"
    assert f"vafts-sim: cannot create the {what} directory {where}: Not a directory" == one_line(proc)


def test_a_step_below_the_log_resolution_is_refused_by_the_schema(tmp_path):
    proc = script("vafts-sim", "sim.step=1e-310", cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    assert "sim.step = 1e-310: must be in [1e-09, inf) (the log's time resolution" in one_line(proc)
    nothing_written(tmp_path)


# --- 2. the wiring check ----------------------------------------------------------------------------------------


def paper_without(*dropped: str) -> dict:
    """The paper graph of native blocks with the connections into ``dropped`` inputs left out."""
    conf = Path(__file__).parents[1] / "conf" / "graph"
    paper = yaml.safe_load((conf / "paper.yaml").read_text())
    kept = [c for c in paper["connections"] if c["dst"] not in dropped]
    return {"defaults": ["paper_native", "_self_"], "connections": kept}


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (("graph.connections=[]",), "plant.tau, plant.force, wall.ee_position, wall.ee_velocity, controller.q,"),
        (("graph=mine",), "inputs driven by no connection: plant.tau; connect each in graph.connections"),
        (("-m", "graph=paper_native,mine"), "inputs driven by no connection: plant.tau; connect"),
    ],
    ids=["no_connections", "no_torque_link", "sweep_precheck"],
)
def test_an_unwired_graph_stops_before_it_starts_naming_the_inputs(tmp_path, args, named):
    searchpath = graph_dir(tmp_path, paper_without("plant.tau"))
    proc = script("vafts-sim", *args, searchpath, *NATIVE_GRAPH[:1], *SHORT, cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    line = one_line(proc)
    assert named in line and "graph.open_inputs" in line
    nothing_written(tmp_path)


def test_an_open_input_holds_its_declared_start_value(tmp_path, gain_fmu):
    """a.u declared open at 2, b.u = a.y: b.y = k_b k_a 2 = 0.5 (k = 0.5 each, tests/test_bad_input.gains)."""
    graph = gains(gain_fmu, ("a.y", "b.u")) | {"open_inputs": {"a.u": 2.0}}
    proc, run = run_graph(tmp_path, graph)
    clean(proc, 0)
    b = finished_log(run)["/signals/b"]
    assert (b[["y[1]", "y[2]", "y[3]"]] == 0.5).all().all()


def test_an_open_input_that_a_connection_drives_is_refused(tmp_path, gain_fmu):
    graph = gains(gain_fmu, ("a.y", "b.u")) | {"open_inputs": {"a.u": 0.0, "b.u[2]": 1.0}}
    proc, _ = run_graph(tmp_path, graph)
    clean(proc, EXIT_CODES["error"])
    assert "graph.open_inputs declares b.u[2] open, but a.y drives it (remove it there)" in one_line(proc)


# --- 4. vafts-report checks its inputs --------------------------------------------------------------------------


def test_report_follows_no_symlink_and_finds_each_run_once(tmp_path):
    runs, elsewhere = tmp_path / "runs", tmp_path / "elsewhere"
    for d in (runs / "a", elsewhere / "b"):
        clean(script("vafts-sim", *SHORT, f"hydra.run.dir={d}", cwd=tmp_path), 0)
    (runs / "loop").symlink_to(runs, target_is_directory=True)  # back into the tree: a loop
    (runs / "a" / "again").symlink_to(runs / "a", target_is_directory=True)
    (runs / "out").symlink_to(elsewhere, target_is_directory=True)  # out of the tree
    report = script("vafts-report", str(runs), "--out", str(tmp_path / "report"), cwd=tmp_path)
    clean(report, 0)
    assert "analysed 1 run(s)" in report.stdout and "skipped 0" in report.stdout
    assert "copy" not in report.stderr


def cut_run(tmp_path: Path) -> Path:
    """A run whose summary.json says ok over 0.2 s, but whose run.mcap was cut to 40 % afterwards."""
    run = tmp_path / "runs" / "cut"
    clean(script("vafts-sim", "sim.duration=0.2", "log.every=1", f"hydra.run.dir={run}", cwd=tmp_path), 0)
    log = run / "run.mcap"
    os.truncate(log, int(log.stat().st_size * 0.4))
    assert summary(run)["status"] == "ok" and summary(run)["sim_time"] == pytest.approx(0.2)
    return run


def test_report_calls_a_log_shorter_than_its_summary_truncated(tmp_path):
    cut_run(tmp_path)
    runs = tmp_path / "runs"
    report = script("vafts-report", str(runs), "--out", str(tmp_path / "report"), cwd=tmp_path)
    clean(report, 1)
    assert "runs/cut/run.mcap: truncated (summary.json says ok at t = 0.2 s, but the log ends at t = " in report.stderr
    salvaged = script("vafts-report", str(runs), "--salvage", "--out", str(tmp_path / "salvaged"), cwd=tmp_path)
    clean(salvaged, 0)
    text = (tmp_path / "salvaged" / "REPORT.md").read_text()
    assert "| truncated, logged to t = " in text  # not as the 0.2 s its summary claims


@pytest.mark.parametrize("fault", ["under_a_file", "report_is_a_directory"])
def test_report_out_that_cannot_be_written_is_one_line(tmp_path, fault):
    runs = tmp_path / "runs"
    clean(script("vafts-sim", *SHORT, f"hydra.run.dir={runs / 'a'}", cwd=tmp_path), 0)
    (tmp_path / "a_file").write_text("")
    out = tmp_path / "a_file" / "report" if fault == "under_a_file" else tmp_path / "report"
    if fault == "report_is_a_directory":
        (out / "REPORT.md").mkdir(parents=True)
    proc = script("vafts-report", str(runs), "--out", str(out), cwd=tmp_path)
    clean(proc, 2)
    said = "Not a directory" if fault == "under_a_file" else "Is a directory"
    assert one_line(proc, "vafts-report").startswith(f"vafts-report: cannot write the report to {out}: {said}")


# --- 7. outputs follow the umask --------------------------------------------------------------------------------


@pytest.mark.parametrize("umask", [0o022, 0o027], ids=["umask022", "umask027"])
def test_fmus_follow_the_umask(tmp_path, umask):
    out = tmp_path / "fmus"
    cmd = f"umask {umask:03o}; exec {BIN / 'vafts-build-fmus'} --out {out}"
    proc = subprocess.run(["bash", "-c", cmd], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    clean(proc, 0)
    fmus = sorted(out.rglob("*.fmu"))
    assert len(fmus) >= 6  # plant, controller, wall (and any other of ours) in FMI 2.0 and 3.0
    assert {stat.S_IMODE(p.stat().st_mode) for p in fmus} == {0o666 & ~umask}


# --- 6. pre-flight ----------------------------------------------------------------------------------------------


def test_a_run_whose_log_cannot_fit_is_refused_naming_both_sizes(tmp_path):
    run = tmp_path / "run"
    proc = script("vafts-sim", "sim.duration=1e9", "log.every=1", f"hydra.run.dir={run}", cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    s = summary(run)
    assert s["status"] == "error" and s["steps"] == 0
    pattern = r"the log would not fit: about [\d.]+ [kMGTPE]?B \(50000000000002 records x \d+ bytes, before compressi"
    assert re.search(pattern + r"on\) against [\d.]+ [kMGTPE]?B free in the run directory; ", s["message"])
    assert "log.check_space=false" in s["message"]
    assert s["message"] in result(proc)


def test_a_run_of_more_than_an_hour_says_so_first_and_check_space_false_runs_anyway(tmp_path):
    run = tmp_path / "run"
    proc = started("vafts-sim", "sim.duration=1e9", "log.every=1000000", "log.check_space=false",
                   f"hydra.run.dir={run}", cwd=tmp_path)  # fmt: skip
    assert proc.stderr is not None
    first = proc.stderr.readline()
    assert first.startswith("vafts-sim: this run is expected to take about ") and " h and to log up to " in first
    wait_for(logged(run / "run.mcap", 1))
    os.killpg(proc.pid, signal.SIGINT)
    proc.communicate(timeout=60)
    assert proc.returncode == EXIT_CODES["interrupted"] and summary(run)["status"] == "interrupted"


@pytest.fixture
def small_fs(tmp_path: Path):
    """A 256 kB file system (tmpfs) at ``tmp_path / "small"``: needs root and a kernel that lets it mount."""
    where = tmp_path / "small"
    where.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(where)], capture_output=True)
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a small file system here ({mounted.stderr.decode().strip()})")
    yield where
    subprocess.run(["umount", str(where)], check=True)


def test_a_full_disk_refuses_the_run_or_leaves_no_empty_summary(tmp_path, small_fs):
    args = ("sim.duration=0.5", "log.every=1")
    proc = script("vafts-sim", *args, f"hydra.run.dir={small_fs / 'run'}", cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    said = summary(small_fs / "run")["message"]
    assert re.search(r"the log would not fit: about [\d.]+ MB .* against [\d.]+ kB free", said)
    anyway = script("vafts-sim", *args, "log.check_space=false", f"hydra.run.dir={small_fs / 'run2'}", cwd=tmp_path)
    clean(anyway, EXIT_CODES["error"])
    assert "No space left on device" in result(anyway)
    assert not (small_fs / "run2" / "summary.json").exists()  # not an empty one: the write is atomic
    assert f"vafts-sim: cannot write {small_fs / 'run2' / 'summary.json'} ([Errno 28]" in anyway.stderr


def test_summary_json_is_replaced_whole_or_not_at_all(tmp_path, monkeypatch):
    """A full disk while summary.json is written (here: its fsync fails) leaves the old file, no part of a new one."""
    path = tmp_path / "summary.json"
    path.write_text('{"status": "ok"}\n')

    def full(fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OSError, match="No space left"):
        write_atomically(path, '{"status": "error"}\n')
    assert json.loads(path.read_text()) == {"status": "ok"} and [p.name for p in tmp_path.iterdir()] == [path.name]


# --- 3. signals to a multirun -----------------------------------------------------------------------------------


@pytest.mark.parametrize("launcher", LAUNCHERS)
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_to_the_parent_of_a_multirun_stops_every_job(tmp_path, launcher, sig):
    sweep = tmp_path / "sweep"
    parallel = launcher != "basic"
    durations = "60,60,0.002" if parallel else "0.002,60,60"
    args = ("-m", f"hydra/launcher={launcher}", f"sim.duration={durations}", f"hydra.sweep.dir={sweep}")
    proc = started("vafts-sim", *args, *PARALLEL.get(launcher, ()), cwd=tmp_path)
    running = ("0", "1") if parallel else ("1",)
    wait_for(lambda: all(logged(sweep / job / "run.mcap")() for job in running))
    below = descendants(proc.pid)
    os.kill(proc.pid, sig)  # the parent alone, as a job manager does
    out, err = proc.communicate(timeout=120)
    clean(subprocess.CompletedProcess(proc.args, proc.returncode, out, err), 128 + sig)
    ours = [line for line in err.splitlines() if line.startswith("vafts-sim: ")]
    assert len(ours) == 1, err
    for job in running:
        s = summary(sweep / job)
        assert s["status"] == "interrupted" and s["steps"] > 0
        assert len(finished_log(sweep / job)["/joint_states"]) == -(-s["steps"] // 50)
    if not parallel:
        assert summary(sweep / "0")["status"] == "ok" and not (sweep / "2").exists()
    wait_for(lambda: not [p for p in below if Path(f"/proc/{p}").exists()], timeout=30)  # no orphan left


# --- 1. crash isolation -----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def crashing(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Gain3 FMUs that segfault in fmi2Instantiate and abort in fmi2DoStep (at t >= fail_time)."""
    return {
        where: build_gain_fmu(tmp_path_factory.mktemp(where), crash=code)
        for where, code in (("instantiate", 1), ("do_step", 2))
    }


def crash_graph(fmu: Path) -> dict:
    """One crashing gain FMU a, its inputs open; it aborts at t = 0.5 s when built to crash in fmi2DoStep."""
    component = {"kind": "fmu", "path": str(fmu), "parameters": {"fail_time": 0.5}}
    return {"components": {"a": component}, "open_inputs": {"a.u": 1.0}}


@pytest.mark.parametrize(
    ("where", "said"),
    [
        ("instantiate", "SIGSEGV (Segmentation fault) in component a (initializing, fmi2Instantiate); 0 steps"),
        ("do_step", "SIGABRT (Aborted) in component a (fmu, fmi2DoStep); "),
    ],
)
def test_a_native_crash_ends_its_run_as_crashed(tmp_path, crashing, where, said):
    run, scratch = tmp_path / "run", tmp_path / "tmp"
    scratch.mkdir()
    args = ("engine=master", graph_dir(tmp_path, crash_graph(crashing[where])), "graph=mine", "sim.duration=1")
    proc = script("vafts-sim", *args, "log.every=1", f"hydra.run.dir={run}", cwd=tmp_path, env={"TMPDIR": str(scratch)})
    clean(proc, EXIT_CODES["crashed"])
    assert result(proc).startswith("[crashed] graph=mine") and said in result(proc)
    assert proc.stderr == ""
    s = summary(run)
    assert s["status"] == "crashed" and said in s["message"]
    contents = load_log(run / "run.mcap")  # readable up to the crash
    if where == "do_step":
        # the steps done before the crash (t = 0.5 s), logged but for the chunk the writer was filling
        assert 0 < s["steps"] <= 25000 and 0 < len(contents.topics["/signals/a"]) <= s["steps"] + 1
    assert not list(scratch.iterdir())  # the crashed child's FMU extraction is removed


@pytest.mark.parametrize("launcher", LAUNCHERS)
def test_a_crash_in_a_sweep_ends_that_job_only(tmp_path, crashing, launcher):
    sweep = tmp_path / "sweep"
    searchpath = graph_dir(tmp_path, crash_graph(crashing["do_step"]), "crash")
    args = (
        "-m",
        "engine=master",
        searchpath,
        "graph=crash,paper_native",
        "sim.duration=0.6",  # the crash at t = 0.5 s; paper_native runs 0.6 s
        f"hydra.sweep.dir={sweep}",
    )
    proc = script("vafts-sim", *args, f"hydra/launcher={launcher}", cwd=tmp_path)
    clean(proc, 0)
    assert [summary(sweep / job)["status"] for job in ("0", "1")] == ["crashed", "ok"]
    assert "Fatal Python error" not in proc.stderr and "TerminatedWorkerError" not in proc.stderr
