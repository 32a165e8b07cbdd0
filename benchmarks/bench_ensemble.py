"""The ensemble on the paper loop (issue 21): us per lane-step per core at each lane width, beside one native run.

In one run: N lanes (sampled initial states of the fixed-time box) of the paper loop for S steps of 2e-5 s
in one process (``ensemble.workers=1``, one core) at every width this CPU runs (8 AVX-512, 4 AVX2, 1
scalar), and one native run (``engine=native``, the fused loop, records every 50 steps) of the same
loop; best of 3 each, process CPU time and wall time; each in both ``sim.math`` modes (libm: libmvec in
the vector lanes; sleef: SLEEF's finz functions at every width), with the worst difference between the
widest width's and the scalar lanes' result columns in each mode. The removed fixed-time batch's last figure is
quoted from docs/performance.md (0.51 us per sample-step per core, commit 9454be7). Optional:
``--fixed-time N`` times ``vafts-sim experiment=fixed_time experiment.samples=N`` from start to exit.

``--ray`` compares the local backend (2 workers) with a two-node Ray cluster of this machine (1 CPU each).

Usage: ``.venv/bin/python benchmarks/bench_ensemble.py [--lanes N] [--steps S] [--fixed-time N] [--ray] [--json PATH]``
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from vafts_cosim.codegen.mathlib import MATHS
from vafts_cosim.config.compose import load_config
from vafts_cosim.engines import simd
from vafts_cosim.engines.ensemble import MetricSpec, Options, prepare, run_lanes, run_plan
from vafts_cosim.engines.select import simulate
from vafts_cosim.experiments.fixed_time.experiment import STATE_KEYS
from vafts_cosim.experiments.fixed_time.sampler import initial_states

#: the issue's targets: us per lane-step per core at SIMD width, and the 10^4-sample experiment [s]
TARGET_US, TARGET_FIXED_TIME_S = 0.15, 600.0
#: the removed batch's last figure (docs/performance.md, "Fixed-time experiment", commit 9454be7)
OLD_BATCH_US = 0.51


def lanes_of(n: int) -> pd.DataFrame:
    """``n`` sampled states of the fixed-time box (Sobol, seed 0) that keep M(q) positive definite."""
    cfg = load_config(["experiment=fixed_time", f"experiment.samples={4 * n}"])
    states = initial_states(cfg.experiment)
    table = pd.DataFrame(states, columns=list(STATE_KEYS))
    return table[(table["scenario.q0[2]"] - table["scenario.q0[1]"]).abs() < 1.0].head(n).reset_index(drop=True)


def time_lanes(lanes: pd.DataFrame, steps: int, width: int, math: str) -> tuple[dict[str, float], dict[int, dict]]:
    """Best of 3: CPU and wall seconds per lane-step of the lanes at ``width`` under ``sim.math=math`` in this
    process (the lanes' set-up, their starts and kernels, timed apart: ``setup_s``); and the result rows."""
    cfg = load_config([f"sim.duration={steps * 2e-5}", "sim.torque_abort=1e4", f"sim.math={math}"])
    options = Options(width=str(width), slots=len(lanes), periods=2000, workers=1)
    w0 = time.perf_counter()
    plan = prepare(cfg, lanes, MetricSpec(), options)
    run_plan(plan, {}, None)  # compile or load once
    setup = time.perf_counter() - w0
    best_cpu = best_wall = float("inf")
    for _ in range(3):
        c0, w0 = time.process_time(), time.perf_counter()
        rows = run_plan(plan, {}, None)
        best_cpu = min(best_cpu, time.process_time() - c0)
        best_wall = min(best_wall, time.perf_counter() - w0)
    done = float(sum(r["steps"] for _, r in rows))
    return {"cpu_us": best_cpu / done * 1e6, "wall_us": best_wall / done * 1e6, "setup_s": setup}, dict(rows)


def worst_difference(a: dict[int, dict], b: dict[int, dict]) -> dict[str, Any]:
    """Lanes whose status or step count differ, and the worst relative difference of any numeric result column
    (with its column)."""
    status = sum((a[i]["status"], a[i]["steps"]) != (b[i]["status"], b[i]["steps"]) for i in a)
    worst, where = 0.0, "none"
    for i in a:
        for key, x in a[i].items():
            if isinstance(x, float) and math.isfinite(x) and math.isfinite(b[i][key]) and x != b[i][key]:
                d = abs(x - b[i][key]) / max(abs(x), 1e-300)
                worst, where = max((worst, where), (d, key))
    return {"status_or_steps": float(status), "relative": worst, "column": where}


def time_native(steps: int, math: str) -> dict[str, float]:
    """Best of 3: one native run's CPU and wall seconds per step under ``sim.math=math``, set-up cancelled by a
    short run."""
    cfg = load_config(["scenario=paper_q055", "sim.step=2e-5", f"sim.math={math}"])
    short, step = 2000, 2e-5
    simulate(cfg, duration=short * step, every=50)
    best_cpu = best_wall = float("inf")
    for _ in range(3):
        c0, w0 = time.process_time(), time.perf_counter()
        simulate(cfg, duration=short * step, every=50)
        c1, w1 = time.process_time(), time.perf_counter()
        simulate(cfg, duration=(short + steps) * step, every=50)
        c2, w2 = time.process_time(), time.perf_counter()
        best_cpu = min(best_cpu, ((c2 - c1) - (c1 - c0)) / steps)
        best_wall = min(best_wall, ((w2 - w1) - (w1 - w0)) / steps)
    return {"cpu_us": best_cpu * 1e6, "wall_us": best_wall * 1e6}


def time_ray(lanes: pd.DataFrame, steps: int) -> dict[str, float]:
    """Lane-steps per second of the local backend (2 worker processes) and of a two-node local Ray cluster (1 CPU
    each), the same lanes, after a warm-up of each; the tables must be equal."""
    from vafts_cosim.engines.cluster import local_cluster

    cfg = load_config([f"sim.duration={steps * 2e-5}", "sim.torque_abort=1e4"])
    rates = {}
    for backend in ("local", "ray"):
        with local_cluster(nodes=2, cpus=1) if backend == "ray" else contextlib.nullcontext():
            options = Options(slots=64, periods=2000, backend=backend, workers=2)
            run_lanes(cfg, lanes.head(16), options=options)
            t0 = time.perf_counter()
            table = run_lanes(cfg, lanes, options=options)
            rates[backend] = float(table["steps"].sum()) / (time.perf_counter() - t0)
            rates[f"{backend}_table"] = table
    pd.testing.assert_frame_equal(rates.pop("local_table"), rates.pop("ray_table"))
    return rates


def time_fixed_time(samples: int) -> dict[str, Any]:
    """Wall time of ``vafts-sim experiment=fixed_time experiment.samples=N``, start to exit, and its counts."""
    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp) / "run"
        args = [sys.executable, "-m", "vafts_cosim", "experiment=fixed_time", f"experiment.samples={samples}"]
        t0 = time.perf_counter()
        proc = subprocess.run([*args, f"hydra.run.dir={run}"], cwd=tmp, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if proc.returncode != 0:
            raise SystemExit(f"bench_ensemble: vafts-sim failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
        summary = json.loads((run / "summary.json").read_text())
    return {"wall_s": wall, "counts": summary["counts"], "sample_steps": summary["sample_steps"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lanes", type=int, default=512)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--fixed-time", type=int, default=0, help="also time the fixed-time experiment of N samples")
    ap.add_argument("--ray", action="store_true", help="also the Ray backend on a two-node local cluster")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    load = os.getloadavg()[0]
    lanes = lanes_of(args.lanes)
    rows, worst = {}, {}
    top = max(simd.usable_widths())
    for m in MATHS:
        results = {}
        for w in simd.usable_widths():
            rows[f"ensemble, {simd.width_label(w)}, {m}"], results[w] = time_lanes(lanes, args.steps, w, m)
        rows[f"one native run (engine=native), {m}"] = time_native(args.steps * 10, m)
        worst[m] = worst_difference(results[1], results[top])
    print(f"paper loop at 2e-5 s: {len(lanes)} lanes x {args.steps} steps, one process; load average {load:.2f}")
    print(f"{'what':50s} {'us/step, CPU':>14s} {'us/step, wall':>14s}")
    for name, r in rows.items():
        setup = f"   (set-up {r['setup_s']:.2f} s)" if "setup_s" in r else ""
        print(f"{name:50s} {r['cpu_us']:14.3f} {r['wall_us']:14.3f}{setup}")
    print(f"{'fixed-time batch (removed; docs/performance.md)':50s} {OLD_BATCH_US:14.3f} {'':>14s}")
    for m, d in worst.items():
        print(
            f"sim.math={m}: {simd.width_label(top)} against scalar lanes: {d['status_or_steps']:.0f} lanes differ in "
            f"status or steps, worst relative difference of a result column {d['relative']:.3g} ({d['column']})"
        )
    widest = rows[f"ensemble, {simd.width_label(top)}, libm"]
    verdict = "met" if widest["cpu_us"] <= TARGET_US else "MISSED"
    sleef = rows[f"ensemble, {simd.width_label(top)}, sleef"]["cpu_us"]
    print(
        f"widest width, default sim.math=libm: {widest['cpu_us']:.3f} us per lane-step per core against {TARGET_US} "
        f"({verdict}); sim.math=sleef: {sleef:.3f} ({sleef / widest['cpu_us']:.2f} x)"
    )
    out: dict[str, Any] = {"load": load, "lanes": len(lanes), "steps": args.steps, "rows": rows, "worst": worst}
    if args.ray:
        r = time_ray(lanes, args.steps)
        verdict = "met" if r["ray"] >= 0.85 * r["local"] else "MISSED"
        print(
            f"local backend, 2 workers: {r['local']:.3g} lane-steps/s; Ray, two local nodes of 1 CPU: {r['ray']:.3g} "
            f"({r['ray'] / r['local']:.2f} of local against 0.85: {verdict}); the same table"
        )
        out["ray"] = r
    if args.fixed_time:
        ft = time_fixed_time(args.fixed_time)
        verdict = "met" if ft["wall_s"] <= TARGET_FIXED_TIME_S else "MISSED"
        command = f"vafts-sim experiment=fixed_time experiment.samples={args.fixed_time}"
        print(f"{command}: {ft['wall_s']:.1f} s start to exit ({verdict}); {ft['counts']}")
        out["fixed_time"] = ft
    if args.json:
        args.json.write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
