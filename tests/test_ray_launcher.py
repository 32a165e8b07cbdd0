"""``hydra/launcher=ray`` (hydra_plugins/vafts_ray_launcher) through ``vafts-sim`` from another directory.

Each job writes the files of the basic launcher, byte for byte (``log.reproducible=true``), for a sweep and for
the fixed-time experiment in shards; the local Ray that the launcher starts listens on 127.0.0.1 only, with no
dashboard UI. The stop rules under Ray are in tests/test_faults.py (its LAUNCHERS).
"""

from __future__ import annotations

import ipaddress
import os
import signal
import subprocess
from pathlib import Path

import pytest
from test_bad_input import clean, logged, one_line, script, started, summary, wait_for

from vafts_cosim.interrupts import descendants

pytest.importorskip("hydra_plugins.hydra_ray_launcher")
psutil = pytest.importorskip("psutil")

pytestmark = pytest.mark.slow  # console scripts and a local Ray

#: Hydra's record of the job's own Hydra config: it names the launcher, so it differs by design
LAUNCHER_RECORD = ".hydra/hydra.yaml"


def job_files(sweep: Path) -> dict[str, bytes]:
    """Every file of every job of ``sweep`` but Hydra's launcher record, by path below the sweep."""
    files = {p.relative_to(sweep).as_posix(): p for p in sweep.glob("*/**/*") if p.is_file()}
    return {name: p.read_bytes() for name, p in files.items() if not name.endswith(LAUNCHER_RECORD)}


def basic_and_ray(tmp_path: Path, *overrides: str) -> tuple[dict[str, bytes], dict[str, bytes], str]:
    """The job files of the same sweep under the basic and the Ray launcher, and the Ray sweep's stdout."""
    out = {}
    for launcher in ("basic", "ray"):
        sweep = tmp_path / launcher
        proc = script(
            "vafts-sim", "-m", *overrides, f"hydra/launcher={launcher}", f"hydra.sweep.dir={sweep}", cwd=tmp_path
        )
        clean(proc, 0)
        out[launcher] = (job_files(sweep), proc.stdout)
    return out["basic"][0], out["ray"][0], out["ray"][1]


def test_a_sweep_on_ray_writes_the_basic_launchers_files(tmp_path):
    overrides = ("controller=aftsmc,smc", "sim.duration=0.02,0.04", "log.reproducible=true")
    basic, ray, stdout = basic_and_ray(tmp_path, *overrides)
    assert sorted(basic) == sorted(ray) and {n.split("/")[0] for n in basic} == {"0", "1", "2", "3"}
    assert {"0/run.mcap", "3/summary.json", "3/.hydra/config.yaml"} <= set(basic)
    assert [n for n in basic if basic[n] != ray[n]] == []
    assert "sweep done, 4 runs: 4 ok, 0 failed" in stdout
    assert stdout.count("[ok] paper_q055 ") == 4  # every job's line, none merged by Ray's deduplication


def test_the_fixed_time_experiment_in_shards_on_ray_writes_the_basic_launchers_files(tmp_path):
    overrides = (
        "experiment=fixed_time",
        "experiment.samples=8",
        "experiment.shards=2",
        "experiment.shard=0,1",
        "ensemble.workers=1",
        "sim.duration=0.5",
        "log.reproducible=true",
    )
    basic, ray, _ = basic_and_ray(tmp_path, *overrides)
    assert {"0/fixed_time.csv", "1/fixed_time.csv", "1/summary.json"} <= set(basic) and sorted(basic) == sorted(ray)
    assert [n for n in basic if basic[n] != ray[n]] == []
    assert basic["0/fixed_time.csv"] != basic["1/fixed_time.csv"]  # two parts of the design, not one twice


def listening(pids: list[int]) -> set[tuple[str, str]]:
    """(address, process name) of every listening TCP socket of the processes ``pids``."""
    out = set()
    for pid in pids:
        try:
            p = psutil.Process(pid)
            out |= {(c.laddr.ip, p.name()) for c in p.net_connections("inet") if c.status == psutil.CONN_LISTEN}
        except psutil.Error:
            continue
    return out


def loopback(address: str) -> bool:
    """127.0.0.0/8 or ::1, also as an IPv4-mapped IPv6 address."""
    ip = ipaddress.ip_address(address)
    return ip.is_loopback or (ip.version == 6 and ip.ipv4_mapped is not None and ip.ipv4_mapped.is_loopback)


def test_the_launchers_local_ray_listens_on_127_0_0_1_only_without_the_dashboard_ui(tmp_path):
    sweep = tmp_path / "sweep"
    proc = started("vafts-sim", "-m", "hydra/launcher=ray", "sim.duration=60", f"hydra.sweep.dir={sweep}", cwd=tmp_path)
    try:
        wait_for(logged(sweep / "0" / "run.mcap"))
        below = descendants(proc.pid)
        sockets = listening([proc.pid, *below])
        names = {name for _, name in sockets}
        commands = [" ".join(psutil.Process(p).cmdline()) for p in below if psutil.pid_exists(p)]
    finally:
        os.kill(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    clean(subprocess.CompletedProcess(proc.args, proc.returncode, out, err), 128 + signal.SIGINT)
    assert {"gcs_server", "raylet"} <= names, sockets  # Ray's servers were seen
    assert [s for s in sockets if not loopback(s[0])] == []
    # Ray 2.61 starts its API server in any case; include_dashboard=false leaves it without the dashboard's UI
    heads = [c for c in commands if "dashboard/dashboard.py" in c]
    assert heads and all("--disable-frontend" in c for c in heads), heads
    assert summary(sweep / "0")["status"] == "interrupted"


def test_a_sweep_on_a_running_cluster_writes_the_basic_launchers_files_into_the_callers_directory(
    tmp_path, monkeypatch
):
    """A relative sweep directory is the caller's, not the nodes' working directory (that of their ray start)."""
    from vafts_cosim.engines.cluster import local_cluster

    monkeypatch.delenv("RAY_AUTH_TOKEN", raising=False)  # local_cluster sets its own; monkeypatch undoes it
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    overrides = ("-m", "controller=aftsmc,smc", "sim.duration=0.02", "log.reproducible=true")
    clean(script("vafts-sim", *overrides, "hydra.sweep.dir=basic", cwd=tmp_path), 0)
    with local_cluster(nodes=2, cpus=1) as address:  # both nodes stopped whatever happens
        joined = (f"hydra.launcher.ray.init.address='{address}'", "hydra.sweep.dir=ray")
        proc = script("vafts-sim", *overrides, "hydra/launcher=ray", *joined, cwd=tmp_path)
    clean(proc, 0)
    basic, ray = job_files(tmp_path / "basic"), job_files(tmp_path / "ray")
    assert {"0/run.mcap", "1/summary.json"} <= set(basic) and sorted(basic) == sorted(ray)
    assert [n for n in basic if basic[n] != ray[n]] == []


def test_an_argument_ray_init_refuses_is_one_line(tmp_path):
    sweep = tmp_path / "sweep"
    args = ("-m", "hydra/launcher=ray", "+hydra.launcher.ray.init.bogus=1", f"hydra.sweep.dir={sweep}")
    proc = script("vafts-sim", *args, cwd=tmp_path)
    clean(proc, 1)
    assert one_line(proc) == "vafts-sim: hydra.launcher.ray.init: Unknown keyword argument(s): bogus"
    assert not [p for p in sweep.iterdir() if p.is_dir()]  # no job started
