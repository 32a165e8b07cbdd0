"""The gain search on the sensed loop (experiment=tune, docs/model.md D33): its objective against hand-computed cases,
the ensemble's measures against a single run's records, its committed result, and vafts-sim experiment=tune."""

from __future__ import annotations

import json
import re
import signal
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from cli_support import BIN, script

from vafts_cosim.config.compose import CONF_DIR, load_config
from vafts_cosim.engines.ensemble import MetricSpec, Options, run_lanes
from vafts_cosim.engines.select import simulate
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.tune import TABLE, TRIALS, CaseScore, check_tune, objective, point_columns
from vafts_cosim.graph.names import elements

ROOT = Path(__file__).resolve().parents[1]
VAFTS_SIM = str(BIN / "vafts-sim")
SCALAR = Options(width="1", workers=1)


def test_the_objective_is_the_documented_sum():
    tc = load_config(["experiment=tune"]).experiment.tune
    tc.saturation_weight, tc.variation_weight, tc.max_saturated = 0.01, 1e-4, 0.01
    tc.infeasible_cost, tc.diverged_cost = 1.0, 10.0
    a = CaseScore("ok", 2e-3, 0.0, 20.0)  # J = 2e-3 + 0 + 1e-4 * 20 = 4e-3
    b = CaseScore("ok", 4e-3, 0.01, 10.0)  # J = 4e-3 + 1e-4 + 1e-3 = 5.1e-3
    assert objective([a, b], tc) == pytest.approx((4e-3 + 5.1e-3) / 2, abs=1e-15)
    # c: J = 1e-3 + 0.01 x 0.05 = 1.5e-3; mean saturated (0 + 0.05) / 2 = 0.025 > 0.01: + 1.0 x 0.015
    c = CaseScore("ok", 1e-3, 0.05, 0.0)
    assert objective([a, c], tc) == pytest.approx((4e-3 + 1.5e-3) / 2 + 0.015, abs=1e-15)
    # a diverged case scores the divergence cost
    d = CaseScore("diverged", 0.0, 0.0, 0.0)
    assert objective([a, d], tc) == pytest.approx((4e-3 + 10.0) / 2, abs=1e-15)


def test_a_point_sets_the_surface_and_every_joint_of_a_vector_gain():
    cfg = load_config(["experiment=tune", "controller=aftsmc"])
    cols = point_columns(cfg, "aftsmc", cfg.experiment.tune, {"surface": 2.0, "kp": 0.1, "k1": 0.2, "theta_max": 0.05})
    assert cols == {
        **{f"controller.aftsmc.kc1[{i}]": 3.0 for i in range(3)},  # 1.5 x surface (conf/experiment/tune.yaml)
        **{f"controller.aftsmc.kc2[{i}]": 4.0 for i in range(3)},  # 2 x surface
        "controller.aftsmc.kp": 0.1,
        **{f"controller.aftsmc.k1[{i}]": 0.2 for i in range(3)},
        "controller.remedy.theta_max": 0.05,
    }


def d33_measures(signals, rows: np.ndarray, t: np.ndarray, settle: float, limit: list[float]) -> CaseScore:
    """D33's measures of one run's records, computed here from the records (not by the ensemble)."""
    late = t >= settle
    e3, tau = (
        rows[late][:, elements("controller.error", signals)[2]],
        rows[late][:, elements("controller.tau", signals)],
    )
    saturated = float((np.abs(tau) >= np.asarray(limit)).any(axis=1).mean())
    return CaseScore(
        "ok", float(np.abs(e3).max()), saturated, float(np.abs(np.diff(tau[:, 2])).sum() / (t[-1] - settle))
    )


@pytest.mark.slow
def test_the_ensembles_measures_are_those_of_the_single_runs_records():
    """One case of the search (exact-state gains: at the torque limit, chattering) by engine=native and as a lane."""
    base = ["scenario=real_robot", "controller=smc", "sim.duration=3", "controller.model.mismatch.seed=1"]
    cfg = load_config(base)
    ref = simulate(cfg)
    expected = d33_measures(ref.signals, ref.rows, ref.k * ref.step, 2.0, list(cfg.controller.torque_limit))
    lanes = pd.DataFrame({"plant.friction.scale": [1.0]})
    got = CaseScore.of(run_lanes(cfg, lanes, metrics=MetricSpec(after=2.0), options=SCALAR).iloc[0])
    assert 0 < expected.saturated < 1 and expected.variation > 1  # the measures see something to measure
    assert got.error3 == expected.error3 and got.saturated == expected.saturated
    assert got.variation == pytest.approx(expected.variation, rel=1e-12)


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("+experiment.tune.space.smc.kq=[0.1,1.0]", r"experiment.tune.space.smc.kq: not a gain of controller.smc"),
        ("experiment.tune.space.smc.kd=[1.0,0.1]", r"experiment.tune.space.smc.kd = \[1.0, 0.1\]: must be"),
        ("experiment.tune.seeds=[]", "experiment.tune.seeds is empty"),
        ("controller=aftsmc", None),
    ],
)
def test_a_config_that_cannot_tune_is_one_line_naming_its_key(override, message):
    cfg = load_config(["experiment=tune", "controller=smc", override])
    if message is None:
        assert check_tune(cfg) == "aftsmc"
        return
    with pytest.raises(ConfigError, match=message):
        check_tune(cfg)


@pytest.mark.parametrize("law", ["aftsmc", "smc"])
def test_the_committed_gains_are_those_the_search_proposed(law):
    proposed = yaml.safe_load((ROOT / "reports" / "tune" / f"{law}_real_robot.yaml").read_text())
    committed = yaml.safe_load((CONF_DIR / "gains" / law / "real_robot.yaml").read_text())
    assert committed == proposed
    text = (CONF_DIR / "gains" / law / "real_robot.yaml").read_text()
    assert f"vafts-sim experiment=tune controller={law}" in text  # the command that found them


def test_the_committed_remedy_is_the_one_the_search_proposed():
    proposed = yaml.safe_load((ROOT / "reports" / "tune" / "aftsmc_real_robot_remedy.yaml").read_text())
    assert yaml.safe_load((CONF_DIR / "remedy" / "real_robot.yaml").read_text()) == proposed
    assert proposed["kind"] == "projection" and 0 < proposed["theta_max"] < 0.4455  # below the torque limit


@pytest.mark.slow
def test_vafts_sim_tunes_checks_held_out_seeds_and_refuses_a_bad_key(tmp_path):
    run, report = tmp_path / "run", tmp_path / "report"
    tiny = ["experiment.search.trials=2", "experiment.search.batch=2", "experiment.tune.duration=6"]
    args = ["experiment=tune", "controller=smc", *tiny, "experiment.tune.check_duration=6.5"]
    reproducible = [f"experiment.tune.report={report}", "log.reproducible=true", f"hydra.run.dir={run}"]
    out = script("vafts-sim", *args, *reproducible, cwd=tmp_path, timeout=600)
    assert out.returncode == 0, out.stderr
    assert "[ok] tune smc: 2 trials x 6 cases" in out.stdout and " s (budget: 15 min per law)" in out.stdout
    table = (run / TABLE).read_text()
    assert "exact-state gains on the sensed loop, held-out seeds" in table and "tuned, held-out seeds, 6.5 s" in table
    assert (report / "tune_smc_real_robot.md").read_text() == table
    gains = yaml.safe_load((run / "smc_real_robot.yaml").read_text())
    assert set(gains) == {"slope", "kd", "ks", "phi"}
    trials, summary = pd.read_csv(run / TRIALS), json.loads((run / "summary.json").read_text())
    assert trials["trial"].tolist() == [0, 1] and trials["objective"].min() == pytest.approx(summary["best_value"])
    # reproducible records: no wall-clock field, no path of this checkout
    assert summary["status"] == "ok" and "wall_time_s" not in summary and str(ROOT) not in json.dumps(summary)
    bad = script("vafts-sim", *args, "experiment.tune.seeds=[]", f"hydra.run.dir={tmp_path / 'bad'}", cwd=tmp_path)
    lines = bad.stderr.strip().splitlines()
    assert bad.returncode != 0 and len(lines) == 1 and "experiment.tune.seeds is empty" in lines[0], bad.stderr


@pytest.mark.slow
def test_an_interrupted_search_keeps_the_trials_told_and_says_so(tmp_path):
    run = tmp_path / "run"
    # 200 trials in batches of 2: far more batches than can run between a progress line and the signal
    args = ["experiment=tune", "controller=smc", "experiment.search.trials=200", "experiment.search.batch=2"]
    args += ["experiment.tune.duration=6", "log.progress_after=0", "log.progress_every=1", f"hydra.run.dir={run}"]
    proc = subprocess.Popen([VAFTS_SIM, *args], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        for line in proc.stderr:  # the progress lines: a total of 24 lanes or more is the second batch or later
            total = re.search(r"/(\d+) lanes", line)
            if total and int(total.group(1)) >= 24:
                break
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert (
        proc.returncode == 130
        and err.strip().splitlines()[-1] == "vafts-sim: interrupted; the runs that finished are kept"
    )
    summary, trials = json.loads((run / "summary.json").read_text()), pd.read_csv(run / TRIALS)
    assert summary["status"] == "interrupted" and 200 > summary["trials"] == len(trials) >= 2
