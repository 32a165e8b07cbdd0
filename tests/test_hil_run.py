"""The 1 kHz scenario through the UDP link to ``vafts-device`` (the plant FMU, in a child process).

Loopback, bounded in time: each run is 2-3 s of wall-clock time. The reference is the same
scenario with the plant FMU inside the master (graph=paper): same plant numerics, same zero-order
hold, so until the first *timing event* (a state that missed its deadline, or a servo tick that did
not keep pace: device time != t + h) the two runs are bit-identical; after one, they differ by
what a held torque did to the plant (docs/hardware-link.md).

This machine's virtual CPUs can stall a process for tens of milliseconds even under SCHED_FIFO, so
these runs use a 0.25 s device watchdog and a 0.3 s link timeout (the 50 ms / 0.1 s defaults are
tested without such stalls in test_hil_device.py and test_hil_link.py), and allow any fraction of
missed deadlines, except the test of the ``degraded`` status, whose injected delay misses every one.

A graph with the link runs in the master's compiled core by default (the whole paced run in one C
call, records through a ring to the log); ``engine.compiled=false`` is the Python loop around the same
compiled exchange. Both are held to the same reference.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
from cli_support import script
from hil_support import EmulatorProcess, config, wait_until

from vafts_cosim.engines.compiled import CompiledLoop
from vafts_cosim.engines.python import PythonLoop
from vafts_cosim.engines.select import make_engine
from vafts_cosim.log import read_log
from vafts_cosim.paper import PAPER_BAND
from vafts_cosim.run import run_experiment

#: processes, real time or a long simulation: the slow tier (make test-all)
pytestmark = pytest.mark.slow

TOLERANT = ("link.timeout=0.3", "link.max_miss_fraction=1")
DEVICE = ("device.watchdog=0.25",)
H = 1e-3


def run(tmp: Path, name: str, *overrides: str) -> tuple[dict[str, Any], dict[str, pd.DataFrame]]:
    """The run's summary and log; the summary's ``ended`` is when the run returned (before the log was read)."""
    summary = run_experiment(config("engine=master", *overrides), tmp / name)
    summary["ended"] = time.perf_counter()
    return summary, read_log(tmp / name / "run.mcap")


def hil(tmp: Path, port: int, *overrides: str) -> tuple[dict[str, Any], dict[str, pd.DataFrame]]:
    return run(tmp, "hil", "graph=hil", f"link.port={port}", *TOLERANT, *overrides)


def positions(log: dict[str, pd.DataFrame]) -> np.ndarray:
    return log["/joint_states"].filter(like="position").to_numpy()


#: the two executors of a graph with a hardware link: the compiled core (default) and the Python loop
EXECUTORS = ("engine.compiled=true", "engine.compiled=false")


def vafts_sim(cwd: Path, port: int, *overrides: str) -> subprocess.Popen:
    """``vafts-sim scenario=hardware_1khz engine=master graph=hil`` against the device on ``port``, into cwd/run."""
    cmd = [sys.executable, "-m", "vafts_cosim", "scenario=hardware_1khz", "engine=master", "graph=hil"]
    cmd += [f"link.port={port}", "hydra.run.dir=run", *overrides]
    return subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize(
    ("overrides", "executor"),
    [((), CompiledLoop), (("engine.compiled=false",), PythonLoop), (("link.loop=python",), PythonLoop)],
)
def test_a_graph_with_a_compiled_link_runs_in_the_compiled_core_by_default(overrides, executor):
    engine = make_engine(config("engine=master", "graph=hil", *overrides))
    assert type(engine.executor) is executor


@pytest.mark.parametrize("executor", EXECUTORS)
def test_three_seconds_through_the_link_match_the_plant_fmu_until_a_timing_event(tmp_path, executor):
    with EmulatorProcess(tmp_path / "device", *DEVICE) as device:
        summary, log = hil(tmp_path, device.port, "sim.duration=3", executor)
        counts = device.stop()
    assert summary["status"] == "ok", summary["message"]
    timing = summary["link"]["plant"]
    # paced to real time: 3000 steps of 1 ms take at least 3 s. How much longer is the machine's (a loaded CI
    # machine took 4.96 s), so there is no upper bound on the clock: the link's own counts say what happened
    assert summary["steps"] == timing["steps"] == 3000 and summary["wall_time_s"] >= 3.0
    # the device took every command the link sent (hello(s), 3000 steps, the switch-off), in one session
    assert counts["sessions"] == 1 and counts["accepted"] == timing["commands"] >= 3002
    assert "watchdog_trips" not in counts
    link = log["/link"]
    assert len(link) == 3001 and int(link["deadline_miss"].sum()) == timing["deadline_misses"]
    # some steps answered in time; how many is the machine's (a loaded 2-core VM missed up to 45 %): what
    # matters below is the agreement up to the first timing event
    assert (link["latency"] > 0).any()
    reference, ref_log = run(tmp_path, "fmu", "graph=paper", "sim.duration=3")
    assert reference["status"] == "ok"
    q, q_ref = positions(log), positions(ref_log)
    # record k holds the state answering step k - 1: in pace when it came in time and is the device's state at t_k
    in_pace = (link["deadline_miss"] == 0) & np.isclose(link["device_time"], link.index, rtol=0, atol=1e-9)
    first = int(np.argmin(in_pace.to_numpy())) if not in_pace.all() else len(q)
    assert np.abs(q[:first] - q_ref[:first]).max() == 0.0  # bit-identical up to the first timing event
    # after it, held torques move the plant (a 30 ms host stall at 0.4 N.m moves q3 by ~0.3 rad); still tracking
    assert np.abs(q - q_ref).max() < 0.5
    # a host stall near the end leaves a transient of up to ~0.1 rad (this VM stalls up to ~10 ms even
    # idle), so the claim is on the typical error of the last second: inside the paper's band
    last = np.abs(log["/controller"].filter(regex=r"^error\[").to_numpy()[-1000:])
    assert np.median(last, axis=0).max() < PAPER_BAND


def test_a_run_that_misses_its_deadlines_ends_degraded_with_exit_code_3(tmp_path):
    # 3 ms each way: every answer comes 6 ms after its command, long after its 1 ms slot ended
    with EmulatorProcess(tmp_path / "device", *DEVICE, "device.faults.delay=0.003") as device:
        cmd = [sys.executable, "-m", "vafts_cosim", "scenario=hardware_1khz", "engine=master", "graph=hil"]
        cmd += [f"link.port={device.port}", "link.timeout=0.3", "sim.duration=1", "hydra.run.dir=run"]
        proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120)
        device.stop()
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert proc.returncode == 3, proc.stderr
    assert summary["status"] == "degraded" and proc.stdout.splitlines()[-1].startswith("[degraded]")
    link = summary["link"]["plant"]
    assert summary["steps"] == link["steps"] == 1000
    assert link["deadline_misses"] >= 990 and link["miss_fraction"] > link["max_miss_fraction"] == 1e-3
    assert "missed their deadline" in summary["message"] and f"{link['missed_steps']} of 1000" in summary["message"]
    # vafts-report analyses the degraded run (its records are whole) and draws its link timing
    done = script("vafts-report", "run", "--out", "report", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    text = (tmp_path / "report" / "REPORT.md").read_text()
    section = text.split("## Hardware link", 1)[1].split("\n## ", 1)[0]
    row = f"| degraded | plant | c | 1000 | {link['missed_steps']} ({link['miss_fraction']:.3%}) | 0.100% |"
    assert row in section, section
    for stem in ("hardware_1khz_aftsmc_link_latency", "hardware_1khz_aftsmc_link_slack"):
        assert (tmp_path / "report" / "figures" / f"{stem}.png").is_file() and f"figures/{stem}.png" in section


def test_five_percent_loss_completes_with_the_losses_counted(tmp_path):
    with EmulatorProcess(tmp_path / "device", *DEVICE, "device.faults.loss=0.05", "device.faults.seed=3") as device:
        summary, log = hil(tmp_path, device.port, "sim.duration=2")
        counts = device.stop()
    assert summary["status"] == "ok", summary["message"]
    dropped = counts["dropped_rx"] + counts["dropped_tx"]
    assert 100 < dropped < 320  # 5 % of ~2 x 2000 datagrams
    assert counts["held_ticks"] >= counts["dropped_rx"] - 5  # a lost command: the device holds the torque
    assert log["/link"]["deadline_miss"].sum() >= counts["dropped_tx"] - 5  # a lost state: the master holds it


def test_killing_the_device_mid_run_ends_in_link_lost_with_a_readable_log(tmp_path):
    timeout = 0.3
    with EmulatorProcess(tmp_path / "device", *DEVICE) as device:
        killed: list[float] = []

        def kill_once_running() -> None:
            """Kill the device once the run has logged records (a bounded poll, not a guess of its start-up)."""
            log = tmp_path / "hil" / "run.mcap"
            wait_until(lambda: log.exists() and log.stat().st_size > 160 * 1024, timeout=60.0)
            killed.append(time.perf_counter())  # before the kill: the device stops answering from here
            device.kill()

        killer = threading.Thread(target=kill_once_running)
        killer.start()
        summary, log = hil(tmp_path, device.port, "sim.duration=5")
        ended = summary["ended"]
        killer.join()
    assert summary["status"] == "link_lost" and f"no valid state for link.timeout = {timeout:g} s" in summary["message"]
    # link_lost comes link.timeout after the last valid state, which came in before the kill or in its
    # aftermath, so no earlier than the timeout less a stall of the device before the kill (half of it
    # here); the upper bound is generous: it says the run ended, not how fast on a loaded machine
    assert timeout / 2 < ended - killed[0] < timeout + 5.0
    steps = summary["steps"]
    assert 100 < steps < 5000  # the run got going and ended before its 5 s
    t = log["/joint_states"].index
    assert len(t) == steps + 1 and t[-1] == pytest.approx(steps * H)  # up to the instant the link was lost
    assert np.isfinite(positions(log)).all()


@pytest.mark.parametrize("loop", [[], ["engine.compiled=false"]], ids=["compiled", "python"])
def test_a_torque_beyond_the_abort_limit_stops_the_run_before_it_is_sent(tmp_path, loop):
    # both loops check the record rules before the instant's step: the offending torque never leaves the host.
    # The controller's first torque (the reaching phase, ~0.4 N.m) is far beyond 0.01 N.m: instant 0 breaks it
    with EmulatorProcess(tmp_path / "device", *DEVICE) as device:
        summary, log = hil(tmp_path, device.port, "sim.duration=1", "sim.torque_abort=0.01", *loop)
        counts = device.stop()
    assert summary["status"] == "diverged" and "exceeds sim.torque_abort = 0.01" in summary["message"]
    assert summary["steps"] == summary["link"]["plant"]["steps"] == 0
    assert np.abs(log["/joint_states"].filter(like="effort").to_numpy()).max() > 0.01
    assert "ticks" not in counts  # the device never ran a servo tick: no torque reached the plant


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_the_compiled_paced_run_with_its_log_whole(tmp_path, sig):
    with EmulatorProcess(tmp_path / "device", *DEVICE) as device:
        proc = vafts_sim(tmp_path, device.port, "sim.duration=30", *TOLERANT)
        log_path = tmp_path / "run" / "run.mcap"
        assert wait_until(lambda: log_path.exists() and log_path.stat().st_size > 64 * 1024, timeout=60.0)
        proc.send_signal(sig)
        err = proc.communicate(timeout=60)[1]
        device.stop()
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "interrupted" and "records_dropped" not in summary
    steps = summary["steps"]
    assert 0 < steps < 30000 and summary["link"]["plant"]["steps"] in (steps, steps + 1)
    log = read_log(log_path)  # closed and whole: every record up to the last instant, in order
    t = log["/joint_states"].index
    assert len(t) == steps + 1 and t[-1] == pytest.approx(steps * H)
    assert np.allclose(np.diff(t), H)


def test_records_the_logger_could_not_take_are_counted_and_the_run_is_degraded(tmp_path):
    # a ring of one record: the logger drains it every few ms, so the run's records overflow it; the run
    # goes on (never waits for the logger) and its status says what the log lost
    with EmulatorProcess(tmp_path / "device", *DEVICE) as device:
        proc = vafts_sim(tmp_path, device.port, "sim.duration=0.5", "engine.ring=1", *TOLERANT)
        err = proc.communicate(timeout=120)[1]
        device.stop()
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert proc.returncode == 3, err
    dropped = summary["records_dropped"]
    assert summary["status"] == "degraded" and f"{dropped} of 501 records were dropped" in summary["message"]
    assert summary["link"]["plant"]["steps"] == summary["steps"] == 500  # the run itself completed
    t = read_log(tmp_path / "run" / "run.mcap")["/joint_states"].index
    assert len(t) == 501 - dropped and t[-1] == pytest.approx(0.5)  # the last record is always kept
