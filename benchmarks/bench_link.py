"""Deadline misses and round trip of the 1 kHz hardware link on loopback: the compiled loops beside the Python ones.

Each row runs a host against a ``vafts-device`` (the plant FMU, through its console entry point; its
servo loop is C, vafts_cosim/hil/c/rtlink.c) started for it, for ``--duration`` s at 1 ms:

* host ``link``: the link component alone (``UdpLink``, as graph=hil builds it) driven by a PD hold at
  the start position, in a process of its own: the paced exchange and nothing else;
* host ``run``: ``vafts-sim scenario=hardware_1khz engine=master graph=hil engine.compiled=false``, the
  whole closed loop (controller, master, the MCAP log written every step) in the master's Python loop;
* host ``core``: the same closed loop in the master's compiled core (the default of graph=hil with
  ``link.loop=c``): the whole paced run in one C call on a thread of its own, the records drained to the
  log from a ring by the main thread;

the first two with ``link.loop=python`` (the paced exchange in Python, as before issue 13: the baseline)
and ``link.loop=c`` (the compiled exchange, vafts_cosim/hil/c/rtlink.c), ``core`` with ``c`` (it runs
the exchange in C only), idle and with a CPU hog (a busy Python loop this script starts) on
``--hog-cpu``. The host loop is pinned to ``--host-cpu`` and the
device to ``--device-cpu`` (``link.cpus``, ``device.cpus``), both at SCHED_FIFO (``link.priority``,
``device.priority``; refused without CAP_SYS_NICE, which the ``realtime`` column shows). The figures
are the link's own counts (``UdpLink.timing``, summary.json's ``link``: every step) and the device's;
the targets of issue 13 are checked for every row: idle 0 misses, round trip p99 <= 0.3 ms and max
<= 1 ms; with the hog at most 0.1 % missed steps.

Before the rows, the **machine floor**: a C thread that never sleeps, pinned at SCHED_FIFO to the host's
CPU, then to the device's, for ``--duration`` s each, counts the gaps in its own clock readings (times
it did not run: the hypervisor or an interrupt took its virtual CPU). A step misses when the host or the
device is held for most of its 1 ms slot, so on a machine whose floor shows stalls > 1 ms, no loop
can reach 0 misses; the table prints both.

``--views off,on`` runs each ``run`` and ``core`` row twice, without and with the live view
(``log.live=true``, conf's ``log.live_every`` unless ``--live-every``): a Foxglove WebSocket client of this script (the
``websockets`` package, as tests/test_live.py) subscribes to every channel before the first step
(``log.live_wait``) and reads until the run ends; the ``view`` column says how many messages it received
and the table puts each row with the view beside the row without (the ``link`` host has no log, so no view).

Watchdog and link timeout are widened (``device.watchdog=0.25 link.timeout=0.3``, as the end-to-end
tests) so that a stall of a shared machine is counted as misses instead of ending the run; ``--strict``
keeps the 50 ms / 0.1 s defaults. The machine's load (``/proc/loadavg``) is printed before and after.

Usage: ``.venv/bin/python benchmarks/bench_link.py [--duration 60] [--json PATH]`` (docs/hardware-link.md).
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from vafts_cosim.codegen import compile_c
from vafts_cosim.hil.realtime import RealtimeSection

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ["scenario=hardware_1khz"]
TOLERANT = {"device": ["device.watchdog=0.25"], "link": ["link.timeout=0.3"]}
#: issue 13's targets: (max missed fraction, max p99 [s], max round trip [s]) per load
TARGETS = {"idle": (0.0, 0.3e-3, 1e-3), "hog": (1e-3, None, None)}
#: the link.loop values each host runs (the compiled core runs the exchange in C only)
HOST_LOOPS = {"link": ("python", "c"), "run": ("python", "c"), "core": ("c",)}
#: the hosts that can serve the live view (the link host writes no log)
VIEW_HOSTS = ("run", "core")
#: the live view's overrides: a free port, and the run waits (up to 60 s) for the benchmark's client
VIEW = ["log.live=true", "log.live_port=0", "log.live_wait=60"]


def load() -> str:
    """The 1, 5 and 15 minute load averages."""
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


@contextlib.contextmanager
def cpu_hog(cpu: int) -> Iterator[None]:
    """A busy loop pinned to ``cpu`` at normal priority while the context lasts, and never longer: the kernel
    kills it when this process dies (PR_SET_PDEATHSIG), so a benchmark killed midway leaves no hog behind."""
    hog = (
        "import ctypes, os, signal\n"
        "ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)\n"  # PR_SET_PDEATHSIG
        f"if os.getppid() != {os.getpid()}: raise SystemExit\n"  # the parent died before the prctl
        f"os.sched_setaffinity(0, {{{cpu}}})\n"
        "while True: pass"
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", hog],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        time.sleep(0.5)  # let it start spinning
        yield
    finally:
        proc.kill()
        proc.wait()


@contextlib.contextmanager
def device(run_dir: Path, overrides: Sequence[str]) -> Iterator[tuple[int, dict[str, Any]]]:
    """``vafts-device`` on a free loopback port; yields the port and, after the context, fills in its counts."""
    cmd = [sys.executable, "-m", "vafts_cosim.hil.device", *SCENARIO, "link.port=0", f"hydra.run.dir={run_dir}"]
    proc = subprocess.Popen(
        [*cmd, *overrides], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=run_dir.parent
    )
    assert proc.stdout is not None
    port = None
    for line in proc.stdout:  # the banner names the bound port
        if line.startswith("vafts-device: ") and "udp://" in line:
            port = int(line.split("udp://", 1)[1].split(",", 1)[0].rsplit(":", 1)[1])
            break
    if port is None:
        proc.kill()
        raise SystemExit(f"vafts-device did not start: {proc.communicate()[1]}")
    counts: dict[str, Any] = {}
    try:
        yield port, counts
    finally:
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=30)
        lines = [x for x in out.splitlines() if x.startswith("vafts-device: {")]
        counts.update(json.loads(lines[-1].split(": ", 1)[1]) if lines else {})


#: the PD hold of the ``link`` host at the start position [N.m/rad, N.m.s/rad] (no controller, no log)
HOLD_KP, HOLD_KD = 1.0, 0.02


def hold(overrides: Sequence[str], duration: float) -> dict[str, Any]:
    """Host ``link``: the link component alone for ``duration`` s, a PD hold at q(0); its status and timing."""
    import numpy as np  # the link host's imports: not needed by the benchmark's parent process

    from vafts_cosim.config.compose import load_config
    from vafts_cosim.config.packing import block_parameters
    from vafts_cosim.errors import ComponentError
    from vafts_cosim.hil.link import UdpLink

    cfg = load_config([*SCENARIO, "engine=master", "graph=hil", *overrides])
    link = UdpLink("plant", cfg.graph.components.plant.link, block_parameters(cfg, "plant"))
    h, q0, u = float(cfg.sim.step), np.asarray(cfg.scenario.q0, float), np.zeros(6)
    status = "ok"
    link.initialize(0.0)
    try:
        for k in range(round(duration / h)):
            y = link.get_outputs(k * h)
            u[:3] = HOLD_KP * (q0 - y[:3]) - HOLD_KD * y[3:6]
            link.set_inputs(u)
            link.step(k * h, h)
    except ComponentError as exc:
        status = exc.status
    finally:
        link.terminate()
    return {"status": status, "link": link.timing()}


def run(host: str, loop: str, hog: bool, view: bool, args: argparse.Namespace, work: Path) -> dict[str, Any]:
    """One benchmark row: ``host`` with ``loop``, idle or with the hog, with or without the live view (and its
    client), and the device's counts."""
    name = f"{host}_{loop}_{'hog' if hog else 'idle'}{'_view' if view else ''}"
    work = work / name
    work.mkdir()
    tolerant = {"device": [], "link": []} if args.strict else TOLERANT
    dev = [f"device.cpus=[{args.device_cpu}]", *tolerant["device"]]
    before = load()
    received: dict[str, int] = {}
    with cpu_hog(args.hog_cpu) if hog else contextlib.nullcontext(), device(work / "device", dev) as (port, counts):
        overrides = [f"link.port={port}", f"link.loop={loop}", f"link.cpus=[{args.host_cpu}]", *tolerant["link"]]
        if host == "link":
            cmd = [sys.executable, __file__, "--hold", json.dumps(overrides), "--duration", str(args.duration)]
        else:
            cmd = [sys.executable, "-m", "vafts_cosim", *SCENARIO, "engine=master", "graph=hil", *overrides]
            cmd += [f"engine.compiled={host == 'core'}", f"sim.duration={args.duration}"]
            cmd += [f"hydra.run.dir={work / 'run'}", *(VIEW if view else [])]
            cmd += [f"log.live_every={args.live_every}"] if view and args.live_every else []
        stdout, stderr = work / "stdout.txt", work / "stderr.txt"
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}  # the live view's address reaches the file at once
        with stdout.open("w") as out_file, stderr.open("w") as err_file:
            proc = subprocess.Popen(cmd, cwd=work, stdout=out_file, stderr=err_file, text=True, env=env)
        if view:
            watch(proc, stdout, received)
        proc.wait()
        out, err = stdout.read_text(), stderr.read_text()
    if host == "link":
        if proc.returncode != 0:
            raise SystemExit(f"{name}: the link host failed (exit {proc.returncode}): {err[-2000:]}")
        result = json.loads(out.strip().splitlines()[-1])
        status, message, link = result["status"], "", result["link"]
    else:
        summary_path = work / "run" / "summary.json"
        if not summary_path.is_file():
            raise SystemExit(f"{name}: vafts-sim wrote no summary (exit {proc.returncode}): {err[-2000:]}")
        summary = json.loads(summary_path.read_text())
        status, message, link = summary["status"], summary["message"], next(iter(summary.get("link", {}).values()), {})
    return {
        "name": name,
        "host": host,
        "loop": loop,
        "load": "hog" if hog else "idle",
        "view": received if view else None,
        "status": status,
        "message": message,
        "loadavg_before": before,
        "loadavg_after": load(),
        "link": link,
        "device": counts,
    }


#: the protocol the live view's server speaks, and its message-data frame's opcode
SUBPROTOCOL, MESSAGE_DATA = "foxglove.sdk.v1", 1


def watch(proc: subprocess.Popen[str], stdout: Path, received: dict[str, int]) -> None:
    """The live view's client: the URL from the run's ``stdout`` (polled while it runs), then subscribe to every
    advertised channel and count the messages until the run closes the connection (``received['messages']``)."""
    from websockets.sync.client import connect

    url = None
    while url is None and proc.poll() is None:
        time.sleep(0.05)
        said = [x for x in stdout.read_text().splitlines() if "live view on " in x]
        url = said[0].split("live view on ")[1].split()[0] if said else None
    if url is None:
        received["error"] = 1
        return
    received["messages"] = 0
    with contextlib.suppress(Exception), connect(url, subprotocols=[SUBPROTOCOL], max_size=None) as ws:
        channels: list[int] = []
        while not channels:  # serverInfo, then advertise
            msg = json.loads(ws.recv(timeout=60))
            channels = [c["id"] for c in msg.get("channels", [])] if msg["op"] == "advertise" else []
        subscriptions = [{"id": i, "channelId": c} for i, c in enumerate(channels)]
        ws.send(json.dumps({"op": "subscribe", "subscriptions": subscriptions}))
        for frame in ws:  # until the run closes the connection (ConnectionClosed ends the block)
            received["messages"] += isinstance(frame, bytes) and frame[0] == MESSAGE_DATA


STALL_PROBE = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdint.h>
#include <time.h>
static int64_t now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}
/* Spin for `seconds`, reading the clock; out: gaps > 0.1, 0.5, 1 ms between two readings and the longest [ns]. */
void probe(double seconds, int64_t out[4]) {
    int64_t last = now(), end = last + (int64_t)(seconds * 1e9);
    out[0] = out[1] = out[2] = out[3] = 0;
    while (last < end) {
        int64_t t = now(), gap = t - last;
        out[0] += gap > 100000;
        out[1] += gap > 500000;
        out[2] += gap > 1000000;
        if (gap > out[3]) out[3] = gap;
        last = t;
    }
}
"""


def machine_floor(cpus: Sequence[int], duration: float) -> list[dict[str, Any]]:
    """The stalls a never-sleeping thread sees on each of ``cpus`` in the loops' real-time section (pinned, SCHED_FIFO
    10), one CPU after the other for ``duration`` s each (two at once would starve the guest's own kernel threads)."""
    path, _ = compile_c({"stall_probe.c": STALL_PROBE}, "stall_probe")
    lib = ctypes.CDLL(str(path))  # releases the GIL while it spins
    results: list[dict[str, Any]] = []

    def spin(cpu: int) -> None:  # on a thread of its own, so that this one keeps its affinity and policy
        out = (ctypes.c_int64 * 4)()
        with RealtimeSection(10, [cpu], "floor") as section:
            lib.probe(ctypes.c_double(duration), out)
        gaps = {"gaps_0.1ms": out[0], "gaps_0.5ms": out[1], "gaps_1ms": out[2], "max_gap_s": out[3] * 1e-9}
        results.append({"cpu": cpu, "fifo": section.granted["sched_fifo"] is not None, **gaps})

    for cpu in sorted(set(cpus)):
        probe = threading.Thread(target=spin, args=(cpu,))
        probe.start()
        probe.join()
    return results


def floor_table(floor: list[dict[str, Any]], duration: float) -> str:
    """The machine floor as a Markdown table."""
    head = "| CPU | SCHED_FIFO | stalls > 0.1 / 0.5 / 1 ms | longest [ms] |"
    title = f"Machine floor: a SCHED_FIFO thread that never sleeps, {duration:g} s on each CPU in turn"
    lines = [title, "", head, "|---|---|---|---|"]
    for f in floor:
        lines.append(
            f"| {f['cpu']} | {f['fifo']} | {f['gaps_0.1ms']} / {f['gaps_0.5ms']} / {f['gaps_1ms']} | "
            f"{f['max_gap_s'] * 1e3:.3f} |"
        )
    return "\n".join(lines)


def verdict(row: dict[str, Any]) -> str:
    """``pass`` or what missed issue 13's target for the row's load."""
    link = row["link"]
    if not link.get("steps"):
        return "no steps"
    most, p99, peak = TARGETS[row["load"]]
    failed = []
    if link["miss_fraction"] > most:
        failed.append(f"misses > {most:.1%}")
    if p99 is not None and (link["latency_p99_s"] is None or link["latency_p99_s"] > p99):
        failed.append(f"p99 > {p99 * 1e3:g} ms")
    if peak is not None and (link["latency_max_s"] is None or link["latency_max_s"] > peak):
        failed.append(f"max > {peak * 1e3:g} ms")
    return "pass" if not failed else "FAIL: " + ", ".join(failed)


def viewed(view: dict[str, int] | None) -> str:
    """The view column: off, or the messages its client received."""
    if view is None:
        return "off"
    return "on: no client" if "error" in view else f"on: {view['messages']} msgs"


def table(rows: list[dict[str, Any]]) -> str:
    """The results as a Markdown table."""

    def ms(v: float | None) -> str:
        return "-" if v is None else f"{v * 1e3:.3f}"

    head = (
        "| host | loop | load | view | status | steps | missed | missed % | slips | held | "
        "round trip p50 / p99 / max [ms] | "
        "device late / held ticks | realtime | load avg before -> after | target |"
    )
    lines = [head, "|" + "---|" * head.count(" | ") + "---|"]
    for r in rows:
        t, d = r["link"], r["device"]
        rt = t.get("realtime") or {}
        lines.append(
            f"| {r['host']} | {r['loop']} | {r['load']} | {viewed(r['view'])} | {r['status']} | {t.get('steps', 0)} | "
            f"{t.get('missed_steps', '-')} | "
            f"{t.get('miss_fraction', 0) * 100:.3f} | {t.get('slips', '-')} | {t.get('held_states', '-')} | "
            f"{ms(t.get('latency_p50_s'))} / {ms(t.get('latency_p99_s'))} / {ms(t.get('latency_max_s'))} | "
            f"{d.get('late_ticks', 0)} / {d.get('held_ticks', 0)} | FIFO {rt.get('sched_fifo')} on {rt.get('cpus')}, "
            f"awake {rt.get('keep_awake')} | "
            f"{r['loadavg_before']} -> {r['loadavg_after']} | {verdict(r)} |"
        )
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the rows asked for, print the table, optionally write JSON; exit 1 if a row of the C loop failed."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0, help="seconds of each run (default 60)")
    ap.add_argument("--hosts", default="link,run,core", help="comma-separated: link, run, core (default all)")
    ap.add_argument("--loops", default="python,c", help="comma-separated link.loop values (default python,c)")
    ap.add_argument("--loads", default="idle,hog", help="comma-separated: idle, hog (default both)")
    ap.add_argument("--views", default="off", help="comma-separated: off, on (the live view; default off)")
    ap.add_argument("--live-every", type=int, default=None, help="log.live_every of the view rows (default: conf's)")
    ap.add_argument("--host-cpu", type=int, default=0)
    ap.add_argument("--device-cpu", type=int, default=1)
    ap.add_argument("--hog-cpu", type=int, default=1, help="the core the CPU hog spins on (default 1)")
    ap.add_argument("--strict", action="store_true", help="the default 50 ms watchdog and 0.1 s link timeout")
    ap.add_argument("--json", type=Path, default=None, help="also write the results here")
    ap.add_argument("--no-floor", action="store_true", help="skip the machine-floor probe before the rows")
    ap.add_argument("--hold", default=None, help=argparse.SUPPRESS)  # internal: the link host of one row
    args = ap.parse_args(argv)
    if args.hold is not None:
        print(json.dumps(hold(json.loads(args.hold), args.duration)))
        return 0
    print(f"load average {load()}, {os.cpu_count()} CPUs; {args.duration:g} s per run", flush=True)
    floor = [] if args.no_floor else machine_floor((args.host_cpu, args.device_cpu), args.duration)
    if floor:
        print(floor_table(floor, args.duration), flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_link_") as tmp:
        for host in args.hosts.split(","):
            for hog in (h == "hog" for h in args.loads.split(",")):
                for loop in (x for x in args.loops.split(",") if x in HOST_LOOPS[host]):
                    for view in (v == "on" for v in args.views.split(",") if v == "off" or host in VIEW_HOSTS):
                        rows.append(run(host, loop, hog, view, args, Path(tmp)))
                        r = rows[-1]
                        said = f" ({r['message']})" if r["status"] not in ("ok", "degraded") else ""
                        print(f"  {r['name']}: {r['status']}{said}, {viewed(r['view'])}, {verdict(r)}", flush=True)
    print(table(rows))
    if floor:
        print()
        print(floor_table(floor, args.duration))
    if args.json is not None:
        result = {"duration": args.duration, "cpus": os.cpu_count(), "floor": floor, "rows": rows}
        args.json.write_text(json.dumps(result, indent=2))
    return int(any(r["loop"] == "c" and verdict(r) != "pass" for r in rows))


if __name__ == "__main__":
    raise SystemExit(main())
