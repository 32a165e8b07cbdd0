"""Fixed-time experiment at scale (issues 10, 21): N sampled states through ``vafts-sim``, against one native run.

Runs the documented command ``vafts-sim experiment=fixed_time experiment.samples=N`` (horizon
T_max + 1 s, step 2e-5 s, reruns at smaller steps where a sample needs them, every core) in a
temporary directory and times it from start to exit, compilation and process start-up included
(the compiled lane kernels are cached on disk, as after any first run). In the same run it times the
single-run native engine (``simulate`` of paper_q055 at the same step: the fused loop of
engine=native, every step computed, records kept every 50 steps) and full vectors of lanes in one
process (``bench_ensemble.time_lanes``: 64 sampled states, 20,000 steps, the experiment's width), and
prints one table: wall time, sample-steps per second, their ratio to the single native run, and the
experiment's sample-steps at the full-vector rate on every core (what a schedule without idle cores or
part-empty vectors would take) against its wall time. Targets: 1,000 states in at most 180 s (issue 10),
10,000 in at most 600 s (issue 21), on 2 cores.

Usage: ``.venv/bin/python benchmarks/bench_fixed_time.py [--samples N] [--json PATH] [--keep DIR]``
(docs/performance.md); ``--keep DIR`` keeps the experiment's directory for ``vafts-report DIR``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.select import simulate

#: the targets [s] by number of states: issue 10's for 1,000, issue 21's for 10,000 (other sizes: issue 10's, scaled)
TARGETS_S = {1000: 180.0, 10_000: 600.0}


def target_s(samples: int) -> float:
    """The target wall time of ``samples`` states [s]."""
    return TARGETS_S.get(samples, TARGETS_S[1000] * samples / 1000)


def full_vector_us(width: int) -> float:
    """CPU us per lane-step of full vectors of ``width`` lanes in one process (bench_ensemble.time_lanes)."""
    from bench_ensemble import lanes_of, time_lanes  # benchmarks/ is this script's directory

    return time_lanes(lanes_of(64), 20_000, width)["cpu_us"]


def native_steps_per_s(steps: int = 200_000) -> float:
    """Steps per second of one native run of paper_q055 at 2e-5 s: best of 3, set-up cancelled by a short run."""
    cfg = load_config(["scenario=paper_q055", "sim.step=2e-5"])
    short, step = 10_000, float(cfg.sim.step)
    simulate(cfg, duration=short * step, every=50)  # compile or load once
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        simulate(cfg, duration=short * step, every=50)
        t1 = time.perf_counter()
        simulate(cfg, duration=(short + steps) * step, every=50)
        t2 = time.perf_counter()
        best = min(best, ((t2 - t1) - (t1 - t0)) / steps)
    return 1.0 / best


def run_experiment(samples: int, workers: int | None, out: Path) -> tuple[float, dict[str, Any]]:
    """Wall time of ``vafts-sim experiment=fixed_time experiment.samples=N`` and its summary.json."""
    args = [sys.executable, "-m", "vafts_cosim", "experiment=fixed_time", f"experiment.samples={samples}"]
    if workers is not None:
        args.append(f"ensemble.workers={workers}")
    t0 = time.perf_counter()
    proc = subprocess.run([*args, f"hydra.run.dir={out}"], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"bench_fixed_time: vafts-sim failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return wall, json.loads((out / "summary.json").read_text())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--workers", type=int, default=None, help="worker processes (default: every core)")
    ap.add_argument("--json", type=Path, default=None, help="also write the figures as JSON to this path")
    ap.add_argument("--keep", type=Path, default=None, help="run directory to keep (default: a temporary one)")
    args = ap.parse_args()
    load_before = os.getloadavg()
    native = native_steps_per_s()
    with tempfile.TemporaryDirectory() as tmp:
        wall, summary = run_experiment(args.samples, args.workers, args.keep or Path(tmp) / "run")
    load_after = os.getloadavg()
    lane_us = full_vector_us(int(summary["lane_width"]))
    rate = summary["sample_steps"] / wall
    cores = args.workers or os.cpu_count() or 1
    ideal = summary["sample_steps"] * lane_us * 1e-6 / cores
    counts = summary["counts"]
    horizon_steps = round(summary["horizon"] / summary["step"])
    result = {
        "samples": summary["samples"],
        "horizon_s": summary["horizon"],
        "step_s": summary["step"],
        "wall_time_s": wall,
        "experiment_time_s": summary["wall_time_s"],
        "sample_steps": summary["sample_steps"],
        "sample_steps_per_horizon": summary["sample_steps"] / (summary["samples"] * horizon_steps),
        "sample_steps_per_s": rate,
        "native_steps_per_s": native,
        "ratio_to_native": rate / native,
        "cores": cores,
        "counts": counts,
        "lane_width": summary["lane_width"],
        "full_vector_us_per_lane_step": lane_us,
        "full_vector_wall_s": ideal,
        "target_s": target_s(summary["samples"]),
        "load_average_before": load_before,
        "load_average_after": load_after,
    }
    print(
        f"fixed-time experiment: {result['samples']} states, horizon {result['horizon_s']:.3f} s at "
        f"{result['step_s']:.3g} s ({horizon_steps} steps), {cores} cores; load average "
        f"{load_before[0]:.2f} before, {load_after[0]:.2f} after"
    )
    print(f"{'what':<60}{'value':>16}")
    rows = (
        ("wall time of vafts-sim, start to exit [s]", f"{wall:.1f}"),
        ("  of which classifying the samples [s]", f"{summary['wall_time_s']:.1f}"),
        ("sample-steps computed", f"{summary['sample_steps']:,}"),
        ("  per sample, in horizons at 2e-5 s (reruns: > 1)", f"{result['sample_steps_per_horizon']:.2f}"),
        ("sample-steps per second (ensemble, all cores)", f"{rate:,.0f}"),
        ("steps per second (one native run, one core)", f"{native:,.0f}"),
        ("ensemble over one native run", f"x{rate / native:.2f}"),
        ("  per core", f"x{rate / native / cores:.2f}"),
        (f"full vectors of {summary['lane_width']} lanes, one process [us/lane-step]", f"{lane_us:.3f}"),
        (f"  the sample-steps at that rate on {cores} cores [s]", f"{ideal:.1f}"),
        ("  over the classifying's wall time", f"{ideal / summary['wall_time_s']:.2f}"),
    )
    for what, value in rows:
        print(f"{what:<60}{value:>16}")
    print("classes: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    ok = wall <= result["target_s"]
    print(f"{'met' if ok else 'MISSED'}: {wall:.1f} s against the target {result['target_s']:.0f} s")
    if args.json is not None:
        args.json.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
