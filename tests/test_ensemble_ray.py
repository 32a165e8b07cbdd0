"""ensemble.backend=ray on a two-node Ray cluster of this machine (nodes at 127.0.0.1): the local table, lost shards."""

from __future__ import annotations

import signal
import threading
import time

import numpy as np
import pandas as pd
import pytest

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.ensemble import Options, run_lanes

ray = pytest.importorskip("ray")
psutil = pytest.importorskip("psutil")
from vafts_cosim.engines.cluster import local_cluster  # noqa: E402  (needs ray)

#: a bounded poll for a shard's worker [s]
WORKER_TIMEOUT = 120.0


def _kill_a_shard(killed: threading.Event) -> None:
    """Kill the first worker process running a shard (process title ``ray::run_shard``) among our descendants."""
    end = time.monotonic() + WORKER_TIMEOUT
    while time.monotonic() < end:  # a bounded poll
        for child in psutil.Process().children(recursive=True):
            try:
                if "run_shard" in " ".join(child.cmdline()):
                    child.kill()
                    killed.set()
                    return
            except psutil.Error:
                continue
        time.sleep(0.05)


@pytest.mark.slow
def test_the_ray_backend_gives_the_local_table_also_when_a_worker_is_killed(monkeypatch):
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    monkeypatch.delenv("RAY_AUTH_TOKEN", raising=False)  # local_cluster sets its own; monkeypatch undoes it
    rng = np.random.default_rng(11)
    lanes = pd.DataFrame({"scenario.q0[2]": 0.45 + 0.2 * rng.random(96), "scenario.qd0[0]": rng.random(96) - 0.5})
    cfg = load_config(["sim.duration=2.0"])
    local = run_lanes(cfg, lanes, options=Options(width="auto", slots=16, periods=500, workers=1))
    handlers = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    with local_cluster(nodes=2, cpus=1) as address:  # both nodes stopped whatever happens
        killed = threading.Event()
        killer = threading.Thread(target=_kill_a_shard, args=(killed,), daemon=True)
        killer.start()
        options = Options(width="auto", slots=16, periods=500, backend="ray", workers=2, address=address)
        remote = run_lanes(cfg, lanes, options=options)
        killer.join(timeout=WORKER_TIMEOUT)
    assert killed.is_set(), "no shard's worker was seen to kill"
    pd.testing.assert_frame_equal(local, remote)
    # Ray's driver leaves the process's signal handlers alone (its own SIGTERM handler would exit at once)
    assert {sig: signal.getsignal(sig) for sig in handlers} == handlers
