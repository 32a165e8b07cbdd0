"""``ensemble.backend=ray``: the ensemble's shards as Ray tasks (pip install 'vafts-cosim[cluster]').

Each shard (vafts_cosim.engines.ensemble.Shard: the resolved run config, the lanes' starts, the folded
entries) is one task of one CPU running :func:`~vafts_cosim.engines.ensemble.run_shard`; a task lost with
its worker or node is run again by Ray (``max_retries``), and the rows are placed by lane index, so the
table is the local backend's. ``ensemble.address`` joins a running cluster (``ray start --head ...``);
null starts a local Ray for the run. Every node must import this package (installed, or on PYTHONPATH).
"""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from concurrent.futures import Future
from pathlib import Path

from vafts_cosim.engines.ensemble import Options, Shard, run_shard
from vafts_cosim.errors import ConfigError
from vafts_cosim.interrupts import signals_kept

#: times Ray runs a shard again after its worker died (a killed process, a lost node)
RETRIES = 5
#: the directory holding this package, on the nodes' PYTHONPATH of a local cluster
ROOT = Path(__file__).resolve().parents[2]
#: the auth token of this process's local clusters: one per process, since Ray's driver reads the token once
#: (a second cluster with a fresh one refused the driver's connection: InvalidAuthToken)
TOKEN = secrets.token_hex(32)


@contextlib.contextmanager
def ray_workers(options: Options) -> Iterator[tuple[int, Callable[[Shard], Future]]]:
    """``(workers, submit)`` on the Ray cluster of ``options.address`` (a local Ray for the run if null):
    ``submit(shard)`` runs :func:`run_shard` as a task of one CPU, a future of its result. Workers: the
    cluster's CPUs unless ``options.workers``."""
    local_ray_settings(options.address)
    try:
        import ray
    except ImportError:
        raise ConfigError("ensemble.backend=ray needs Ray: pip install 'vafts-cosim[cluster]'") from None
    started = not ray.is_initialized()
    if started:
        with signals_kept():
            ray.init(address=options.address, include_dashboard=False, log_to_driver=False)
    try:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        task = ray.remote(num_cpus=1, max_retries=RETRIES)(run_shard)
        yield options.workers or cpus, lambda shard: task.remote(shard).future()
    finally:
        if started:
            ray.shutdown()


def local_ray_settings(address: str | None) -> None:
    """This app's Ray settings, set before Ray is first imported (it reads them then): usage stats off, every job's
    line printed (no deduplication across workers), no colour codes in them when ``NO_COLOR`` is set, and a Ray
    started here (``address`` null) on 127.0.0.1 only: on Linux Ray binds its servers to every interface and its
    node to the host's address unless told that the cluster is this machine alone
    (``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0``, Ray's single-machine mode)."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    os.environ.setdefault("RAY_DEDUP_LOGS", "0")
    if "NO_COLOR" in os.environ:
        os.environ.setdefault("RAY_COLOR_PREFIX", "0")
    if address is None:
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")


@contextlib.contextmanager
def local_cluster(nodes: int = 2, cpus: int = 1, timeout: float = 120.0) -> Iterator[str]:
    """A Ray cluster of ``nodes`` nodes of ``cpus`` CPUs on this machine, each started with
    ``--node-ip-address=127.0.0.1`` (Ray 2.61 still listens on every interface with several nodes, its single-machine
    mode takes one only), no dashboard, usage stats off, an auth token (:data:`TOKEN`, set in this process for the
    driver); yields its address. The nodes are this process's children (``ray start --block``), stopped by their
    process groups whatever happens."""
    import ray  # the cluster extra

    port = _free_port()
    os.environ["RAY_AUTH_TOKEN"] = TOKEN
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    env = os.environ | {"PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))}
    common = ["--node-ip-address=127.0.0.1", f"--num-cpus={cpus}", "--block", "--disable-usage-stats"]
    ray_cli = str(Path(sys.executable).parent / "ray")
    tmp = tempfile.mkdtemp(prefix="vr")  # short: Ray's socket paths must fit in 107 bytes
    head = [ray_cli, "start", "--head", f"--port={port}", "--include-dashboard=false", f"--temp-dir={tmp}"]
    procs: list[subprocess.Popen] = []
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "start_new_session": True, "env": env}
    try:
        procs.append(subprocess.Popen([*head, *common], **quiet))  # type: ignore[call-overload]
        _wait(lambda: _listening(port), timeout, "the Ray head did not listen")
        for _ in range(nodes - 1):
            procs.append(subprocess.Popen([ray_cli, "start", f"--address=127.0.0.1:{port}", *common], **quiet))  # type: ignore[call-overload]
        with signals_kept():
            ray.init(address=f"127.0.0.1:{port}", log_to_driver=False, _node_ip_address="127.0.0.1")
        _wait(lambda: sum(n["Alive"] for n in ray.nodes()) == nodes, timeout, "the Ray nodes did not join")
        yield f"127.0.0.1:{port}"
    finally:
        if ray.is_initialized():
            ray.shutdown()
        _stop(procs)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _listening(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
    except OSError:
        return False
    return True


def _wait(condition: Callable[[], bool], timeout: float, what: str) -> None:
    """A bounded poll of ``condition``."""
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise TimeoutError(f"{what} after {timeout:g} s")
        time.sleep(0.2)


def _stop(procs: list[subprocess.Popen]) -> None:
    """Stop the nodes by their process groups (each ``ray start --block`` and its children)."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for p in procs:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(p.pid, sig)
        for p in procs:
            with contextlib.suppress(subprocess.TimeoutExpired):
                p.wait(timeout=30)
