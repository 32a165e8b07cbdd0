"""SIMD lanes against scalar lanes on 10^3 sampled states of the paper loop and the real-robot loop (slow).

Under ``sim.math=sleef`` (SLEEF's finz functions at every width) the issue's bound holds, with a worst
difference of exactly 0. Beside it, the same comparison between two runs of the same lanes whose starts
differ by one ulp: how much the metrics of these loops move on their own under a last-bit change, which is
why libm's few-ulp differences between libmvec and scalar libm cannot meet it (docs/ensemble.md; the libm
mode's measured difference is printed by benchmarks/bench_ensemble.py).
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pandas as pd
import pytest

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines import simd
from vafts_cosim.engines.ensemble import Options
from vafts_cosim.experiments.fixed_time.experiment import make_plan, reference_start, run_samples
from vafts_cosim.experiments.fixed_time.sampler import initial_states

#: the horizon of the comparison [s]: the sampled states settle (or not) well before it (tests/test_fixed_time_*)
HORIZON = 1.5
#: metrics compared to 1e-9 relative (the settling time to one step, the class exactly)
METRICS = ("peak_torque", "max_error_after_t_max", "min_minor_1", "min_minor_2", "min_minor_3")
#: the issue's bound on every metric but the class and the settling time (relative)
BOUND = 1e-9
GRAPHS = ("paper_native", "robot")


@functools.cache
def classified(graph: str, width: int, nudge: bool = False, math: str = "libm") -> pd.DataFrame:
    """The fixed-time rows of 10^3 sampled states at ``width`` lanes (``nudge``: every start one ulp up) under
    ``sim.math=math``."""
    cfg = load_config(
        [
            "experiment=fixed_time",
            f"graph={graph}",
            "experiment.samples=1000",
            "experiment.convergence=0",
            f"sim.math={math}",
        ]
    )
    plan = make_plan(cfg, 0.5)
    plan = dataclasses.replace(plan, horizon=HORIZON, options=Options(width=str(width), slots=256, periods=2000))
    states = initial_states(cfg.experiment)
    if nudge:
        states = np.nextafter(states, np.inf)
    rows, _ = run_samples(
        plan, list(range(len(states))), states, 0.0, np.asarray(cfg.plant.k, float), reference_start(cfg)
    )
    return pd.DataFrame(rows)


def differences(a: pd.DataFrame, b: pd.DataFrame) -> dict[str, float]:
    """Classes that differ, the worst settling-time difference in steps, the worst relative difference per metric."""
    worst = {"classes": float((a["class"] != b["class"]).sum())}
    both = a["settling_time"].notna() & b["settling_time"].notna()
    steps = (a["settling_time"][both] - b["settling_time"][both]).abs() / a["step"][both]
    worst["settling_time [steps]"] = float(steps.max()) if len(steps) else 0.0
    worst["settled in one only"] = float((a["settling_time"].notna() != b["settling_time"].notna()).sum())
    for m in METRICS:
        x, y = a[m].to_numpy(float), b[m].to_numpy(float)
        ok = np.isfinite(x) & np.isfinite(y)
        worst[m] = float((np.abs(x[ok] - y[ok]) / np.maximum(np.abs(x[ok]), 1e-300)).max(initial=0.0))
        worst[f"{m} finite in one only"] = float((np.isfinite(x) != np.isfinite(y)).sum())
    return worst


def within_bound(worst: dict[str, float]) -> bool:
    """The issue's agreement: no class or finiteness differs, settling within one step, metrics within BOUND."""
    counts = [v for k, v in worst.items() if k == "classes" or k.endswith("only")]
    return not any(counts) and worst["settling_time [steps]"] <= 1 + 1e-9 and all(worst[m] <= BOUND for m in METRICS)


def widest() -> int:
    width = max(simd.usable_widths())
    if width == 1:
        pytest.skip("no AVX2 or AVX-512 with libmvec on this machine")
    return width


@pytest.mark.slow
@pytest.mark.parametrize("width", [8, 4])
@pytest.mark.parametrize("graph", GRAPHS)
def test_under_sleef_simd_lanes_classify_every_state_as_scalar_lanes_do(graph, width):
    """The issue's agreement, met by bit-identical elementary functions (sim.math=sleef): classes sample for sample,
    settling within a step, every other metric within 1e-9 relative (measured: 0 everywhere)."""
    if width not in simd.usable_widths():
        pytest.skip(f"this CPU does not run {simd.width_label(width)}")
    worst = differences(classified(graph, 1, math="sleef"), classified(graph, width, math="sleef"))
    print(f"\n{graph}, sim.math=sleef, {width} lanes against scalar, 1000 states: worst difference {worst}")
    assert within_bound(worst), worst


@pytest.mark.slow
@pytest.mark.parametrize("graph", GRAPHS)
def test_a_one_ulp_change_of_the_starts_alone_breaks_the_bound(graph):
    """The bound above is finer than these loops' own conditioning: the same lanes from starts one ulp apart
    already differ by more, so only bit-identical arithmetic (one math at every width: sim.math=sleef) can meet it."""
    width = widest()
    worst = differences(classified(graph, width), classified(graph, width, nudge=True))
    print(f"\n{graph}, {width} lanes, 1000 starts against the same starts one ulp up: {worst}")
    assert not within_bound(worst), worst
