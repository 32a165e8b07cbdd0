"""Classification of sampled states (M indefinite, a smaller step needed, settled, not settled), objective, shards."""

from __future__ import annotations

import dataclasses
import io
import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from cli_support import script
from omegaconf import open_dict

from vafts_cosim import console
from vafts_cosim.analysis.metrics import settling_time
from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.ensemble import MetricSpec, Options, run_lanes
from vafts_cosim.engines.select import simulate
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.fixed_time.experiment import (
    STATE_KEYS,
    Run,
    Sample,
    check_experiment,
    counterexamples,
    make_plan,
    objective,
    reference_start,
    row,
    run_samples,
    shard_indices,
    start_values,
)
from vafts_cosim.experiments.fixed_time.sampler import initial_states
from vafts_cosim.paper import PAPER_BAND
from vafts_cosim.results import TABLE

#: q, q' of three samples of the default Sobol design (experiment=fixed_time, seed 0)
INDEFINITE = [
    0.10359143894165745,
    1.33460440649651,
    2.548162994729355,
    -1.6159901395440102,
    1.2924574129283428,
    0.3293108679354191,
]
NEEDS_HALF = [
    0.6584151608496904,
    0.02545696427114308,
    0.8992364098783583,
    1.5993116609752178,
    -1.2859990634024143,
    0.16997520625591278,
]
SETTLES = [
    0.820355876274407,
    0.24401438375934958,
    -0.01829283636063339,
    -0.33610430359840393,
    1.386290781199932,
    -0.22483332082629204,
]
ROOT = Path(__file__).resolve().parents[1]
#: a short horizon keeps the tests fast; every sample here settles (or not) well before it
HORIZON = 1.5


@pytest.fixture(scope="module")
def cfg():
    return load_config(["experiment=fixed_time"])


@pytest.fixture(scope="module")
def plan(cfg):
    return dataclasses.replace(make_plan(cfg, 6.152), horizon=HORIZON)


def classify(cfg, plan, states):
    rows, _ = run_samples(
        plan, list(range(len(states))), np.array(states), 0.0, np.asarray(cfg.plant.k), reference_start(cfg)
    )
    return rows


def native(cfg, plan, x0):
    """The single run of ``x0`` by the native engine (``simulate``) at the plan's step and horizon."""
    c = cfg.copy()
    with open_dict(c):
        c.experiment = None
        c.scenario.q0, c.scenario.qd0 = x0[:3], x0[3:]
    return simulate(c, step=plan.step, duration=plan.horizon)


def test_indefinite_start_is_model_invalid_and_not_run(cfg, plan):
    (r,) = classify(cfg, plan, [INDEFINITE])
    assert r["class"] == "model_invalid" and r["steps_tried"] == 0 and r["min_minor_0"] <= 0
    assert r["lambda_min_M0"] < 0 and np.isnan(r["settling_time"])


def test_a_state_that_diverges_at_the_step_settles_at_half_of_it(cfg, plan):
    (r,) = classify(cfg, plan, [NEEDS_HALF])
    assert r["first_run"].startswith("t = ")  # it diverged at the configured step: the stop policy's message
    assert r["class"] == "step_unstable" and r["step"] == plan.step / 2 and r["steps_tried"] == 2
    assert 0.5 < r["settling_time"] < HORIZON
    # the single native run agrees: it stops at the configured step, settles at half of it
    assert native(cfg, plan, NEEDS_HALF).status == "diverged"
    half = native(cfg, dataclasses.replace(plan, step=plan.step / 2), NEEDS_HALF)
    e = np.abs(half.signal("controller.error")).max(axis=1)
    assert half.status == "ok" and r["settling_time"] == pytest.approx(settling_time(half.t, e, PAPER_BAND), abs=1e-12)


def test_a_settled_state_has_the_settling_time_of_its_native_run(cfg, plan):
    (r,) = classify(cfg, dataclasses.replace(plan, convergence=1), [SETTLES])
    assert r["class"] == "settled" and r["step"] == plan.step and r["steps_tried"] == 1
    res = native(cfg, plan, SETTLES)
    e = np.abs(res.signal("controller.error")).max(axis=1)
    assert r["settling_time"] == pytest.approx(settling_time(res.t, e, PAPER_BAND), abs=1e-12)
    assert r["peak_torque"] == np.abs(res.signal("controller.tau")).max()
    assert r["initial_error"] == pytest.approx(np.linalg.norm(np.array(SETTLES[:3]) - np.radians(46.62)))
    # the half-step rerun of the convergence check: the settling time of the native run at half the step
    half = native(cfg, dataclasses.replace(plan, step=plan.step / 2), SETTLES)
    e_half = np.abs(half.signal("controller.error")).max(axis=1)
    assert r["settling_time_half"] == pytest.approx(settling_time(half.t, e_half, PAPER_BAND), abs=1e-12)
    assert abs(r["settling_time_half"] - r["settling_time"]) < 1e-3


def test_a_horizon_before_the_settling_is_not_settled_and_a_counterexample(cfg, plan):
    short = dataclasses.replace(plan, horizon=0.3, halvings=1)
    (r,) = classify(cfg, short, [SETTLES])
    assert (
        r["class"] == "not_settled_by_horizon"
        and r["steps_tried"] == 2
        and r["first_run"] == "outside the band at the horizon"
    )
    table = pd.DataFrame([r])
    assert len(counterexamples(table, 6.152)) == 1 and objective(table, 0.3) == 0.3


def rung_by_rung(cfg, plan, states):
    """The ladder as one ensemble call per rung, each after the rung before has finished (the reference schedule):
    per sample its runs, then its row."""
    samples = [Sample(i, np.asarray(x, float)) for i, x in enumerate(states)]
    starts = [start_values(s.x0[:3], np.asarray(cfg.plant.k), reference_start(cfg)) for s in samples]
    rows = {s.index: row(plan, s, starts[s.index]) for s in samples if starts[s.index]["min_minor_0"] <= 0.0}
    jobs, step = [s for s in samples if s.index not in rows], plan.step
    metrics = MetricSpec(plan.band, plan.t_max)
    while jobs:
        lanes = pd.DataFrame([s.x0 for s in jobs], columns=list(STATE_KEYS))
        lanes["sim.step"], lanes["sim.duration"] = step, plan.horizon
        table = run_lanes(plan.cfg, lanes, metrics=metrics, options=plan.options)
        follow = []
        for s, (_, r) in zip(jobs, table.iterrows(), strict=True):
            o = Run.of(r, plan.n_steps(step))
            if s.index in rows:  # the convergence check
                rows[s.index]["settling_time_half"] = o.settling_time
                continue
            s.runs.append(o)
            done = o.settled or step <= plan.smallest_step * (1 + 1e-9)
            if done:
                rows[s.index] = row(plan, s, starts[s.index]) | {"settling_time_half": np.nan}
            if not done or (o.settled and s.index < plan.convergence):
                follow.append(s)
        jobs, step = follow, step / 2
    return [rows[i] | {"settling_time_half": rows[i].get("settling_time_half", np.nan)} for i in range(len(states))]


@pytest.mark.slow
def test_the_queued_ladder_gives_the_rows_of_a_ladder_run_rung_by_rung(cfg, plan):
    # 2 worker processes and shards of one vector each, so that the rungs of different samples overlap
    states = initial_states(load_config(["experiment=fixed_time", "experiment.samples=40"]).experiment)
    queued = dataclasses.replace(plan, convergence=6, options=Options(slots=8, periods=200, workers=2))
    rows, _ = run_samples(queued, list(range(len(states))), states, 0.0, np.asarray(cfg.plant.k), reference_start(cfg))
    expected = rung_by_rung(cfg, dataclasses.replace(queued, options=Options(workers=1)), states)
    pd.testing.assert_frame_equal(pd.DataFrame(rows), pd.DataFrame(expected))
    assert {"settled", "step_unstable", "model_invalid"} <= {r["class"] for r in rows}
    assert max(r["steps_tried"] for r in rows) == plan.halvings + 1


@pytest.mark.slow
def test_the_progress_total_grows_with_each_rerun_before_it_finishes(cfg, plan):
    out = io.StringIO()
    bar = console.LineProgress(0, "lane", "fixed_time", delay=0.0, every=0.0, file=out)
    # scalar lanes in this process: a shard per lane, so that lanes finish while reruns are queued
    one = dataclasses.replace(plan, convergence=1, options=Options(width="1", slots=1, periods=500, workers=1))
    rows, _ = run_samples(
        one,
        [0, 1],
        np.array([SETTLES, NEEDS_HALF]),
        0.0,
        np.asarray(cfg.plant.k),
        reference_start(cfg),
        progress=bar,
    )
    # SETTLES: its run and the convergence check; NEEDS_HALF: its two steps
    assert bar.n == bar.total == 4 == sum(r["steps_tried"] for r in rows) + 1
    seen = [tuple(map(int, m.groups())) for m in re.finditer(r"(\d+)/(\d+) lanes", out.getvalue())]
    assert seen == [(1, 2), (2, 3), (3, 4)]


def test_objective_and_counterexamples_of_a_table():
    t = pd.DataFrame(
        {"class": ["settled", "step_unstable", "model_invalid", "settled"], "settling_time": [1.0, 7.0, np.nan, 2.0]}
    )
    assert objective(t, 8.0) == 7.0 and list(counterexamples(t, 6.15).index) == [1]
    assert objective(t[t["class"] == "model_invalid"], 8.0) == 0.0


def test_shards_partition_the_sample():
    parts = [shard_indices(10, 3, s) for s in range(3)]
    assert np.array_equal(np.concatenate(parts), np.arange(10))
    with pytest.raises(ValueError, match=r"shard must be in 0\.\.shards-1"):
        shard_indices(10, 3, 3)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("after_t_max", 0.5, r"experiment.after_t_max = 0.5: must be in \[1, inf\)"),
        ("shard", 2, "experiment.shard = 2 must be < experiment.shards = 1"),
    ],
)
def test_bad_experiment_values_are_config_errors(cfg, key, value, message):
    bad = cfg.copy()
    bad.experiment[key] = value
    with pytest.raises(ConfigError, match=message):
        check_experiment(bad)


@pytest.mark.slow
def test_the_worst_case_search_asks_batches_of_lanes_and_keeps_every_trial(tmp_path):
    run = tmp_path / "run"
    narrow = [
        "experiment.sampler.position=[[0.80,0.82],[0.80,0.82],[0.0,0.02]]",
        "experiment.sampler.velocity=[[0.0,0.0],[0.0,0.0],[0.0,0.0]]",
    ]
    args = ["experiment=worst_case", "experiment.search.trials=5", "experiment.search.batch=2", *narrow]
    args += ["log.reproducible=true", "hydra.output_subdir=null", f"hydra.run.dir={run}"]
    proc = script("vafts-sim", *args, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    table = pd.read_csv(run / TABLE)
    assert len(table) == 5 and (table["class"] == "settled").all() and table["index"].tolist() == list(range(5))
    assert {f"u_{c}" for c in ("q1", "q2", "q3", "qd1", "qd2", "qd3")} <= set(table.columns)
    summary = json.loads((run / "summary.json").read_text())
    assert summary["search"]["best_value"] == table["settling_time"].max() and summary["search"]["trials"] == 5
    # reproducible records: no wall-clock field, no path of this checkout or of the launch directory
    assert not {"wall_time_s", "sample_steps_per_s"} & set(summary) and summary["sample_steps"] > 0
    assert str(ROOT) not in (run / "summary.json").read_text()


@pytest.mark.slow
def test_a_bad_experiment_value_is_one_line_at_start(tmp_path):
    proc = script("vafts-sim", "experiment=fixed_time", "experiment.after_t_max=0.5", cwd=tmp_path)
    assert proc.returncode == 1 and proc.stderr.strip().splitlines() == [
        "vafts-sim: experiment.after_t_max = 0.5: must be in [1, inf) (D29: a settling after T_max must be seen)"
    ]
    assert not (tmp_path / "outputs").exists() or not list((tmp_path / "outputs").rglob(TABLE))
