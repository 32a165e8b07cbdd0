"""The robust adaptive laws (docs/model.md D30-D32): off, the records of the code before they existed; on,
each term as its textbook form, and the paper loop bounded where the paper's law (29) diverges."""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from cli_support import script

from vafts_cosim.blocks import block
from vafts_cosim.config.compose import load_config
from vafts_cosim.controllers.robust import REMEDIES, REMEDY_PARAMS, dead_zone, leakage, project
from vafts_cosim.engines.select import simulate
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.long_horizon import long_run
from vafts_cosim.graph.spec import graph_spec
from vafts_cosim.paper import PAPER_BAND

#: runs recorded in tests/data/remedy_off_records.npz by main at 1f64a04 (the commit stored in the file),
#: before the remedies existed: overrides, horizon, decimation
CASES = {
    "paper_q055": (["scenario=paper_q055"], 1.0, 1000),
    "real_robot": (["scenario=real_robot"], 2.0, 100),
    "collision_vac": (["scenario=collision", "outer_loop=vac"], 1.0, 1000),
    "paper_q050_smc": (["scenario=paper_q050", "controller=smc"], 1.0, 1000),
}


@pytest.fixture(scope="module")
def records():
    return np.load(Path(__file__).parent / "data" / "remedy_off_records.npz")


@pytest.mark.parametrize("case", list(CASES))
def test_with_the_remedy_off_the_records_are_bit_identical_to_before_it_existed(case, records):
    overrides, duration, every = CASES[case]
    res = simulate(load_config([*overrides, "remedy=none"]), duration=duration, every=every)
    assert str(records["commit"]) == "1f64a04"
    assert tuple(records[f"{case}/signals"]) == res.signals
    assert np.array_equal(records[f"{case}/k"], res.k)
    assert np.array_equal(records[f"{case}/rows"], res.rows)


def test_the_paper_law_keeps_its_block_and_a_remedy_selects_the_robust_one():
    assert [b.spec.name for b in graph_spec(load_config([])).blocks if b.name == "controller"] == ["controller"]
    cfg = load_config(["remedy=sigma"])
    assert [b.spec.name for b in graph_spec(cfg).blocks if b.name == "controller"] == ["controller_robust"]
    assert "remedy_sigma" not in block("controller").parameter_names
    assert "remedy_sigma" in block("controller_robust").parameter_names


def _eval(expr_fn, *values: float) -> np.ndarray:
    syms = [ca.SX.sym(f"a{i}") for i in range(len(values) - REMEDY_PARAMS.size)]
    r = REMEDY_PARAMS.symbol("r")
    f = ca.Function("f", [*syms, r], [expr_fn(*syms, REMEDY_PARAMS.split(r))])
    n = len(syms)
    return np.asarray(f(*values[:n], ca.DM(values[n:]))).ravel()


def test_each_remedy_term_is_its_textbook_form():
    # (kind, delta, sigma, theta_max)
    dz, sg, pr = (REMEDIES[k] for k in ("dead_zone", "sigma", "projection"))
    # dead zone: the rate 0.5 of |s| = 0.02 passes outside delta = 0.01, vanishes inside delta = 0.05
    assert _eval(dead_zone, 0.02, 0.5, dz, 0.01, 0, 0)[0] == 0.5
    assert _eval(dead_zone, -0.02, 0.5, dz, 0.05, 0, 0)[0] == 0.0
    assert _eval(dead_zone, 0.02, 0.5, sg, 0.05, 0, 0)[0] == 0.5  # only under its own kind
    # sigma-modification: Theta' = rate - sigma Theta = 0.5 - 0.1 * 2
    assert _eval(leakage, 0.5, 2.0, sg, 0, 0.1, 0)[0] == pytest.approx(0.3, abs=1e-15)
    assert _eval(leakage, 0.5, 2.0, dz, 0, 0.1, 0)[0] == 0.5
    # projection onto [0, Theta_max]
    assert _eval(project, 3.0, pr, 0, 0, 1.5)[0] == 1.5
    assert _eval(project, -1.0, pr, 0, 0, 1.5)[0] == 0.0
    assert _eval(project, 0.7, pr, 0, 0, 1.5)[0] == 0.7
    assert _eval(project, 3.0, sg, 0, 0, 1.5)[0] == 3.0


def test_projection_holds_theta_at_its_bound_in_a_run():
    cfg = load_config(["remedy=projection", "controller.remedy.theta_max=5e-05"])
    res = simulate(cfg, duration=2.0, every=100)
    theta = res.signal("controller.theta")
    assert theta.max() == 5e-05  # reached and held exactly
    plain = simulate(load_config([]), duration=2.0, every=100).signal("controller.theta")
    assert plain.max() > 5e-05  # the bound is one the paper's law crosses


def test_a_remedy_on_the_controller_fmu_is_refused_in_one_line():
    with pytest.raises(ConfigError, match="native block"):
        graph_spec(load_config(["graph=paper", "engine=master", "remedy=dead_zone"]))


@pytest.mark.slow
def test_a_remedy_value_out_of_range_is_refused_at_start(tmp_path):
    out = script("vafts-sim", "remedy=sigma", "controller.remedy.sigma=-1", cwd=tmp_path)
    assert out.returncode != 0
    assert "controller.remedy.sigma" in out.stderr and "Traceback" not in out.stderr


#: a shortened long run: at 4e-5 s the paper's law diverges within SHORT (docs/model.md, Long horizons)
SHORT_STEP, SHORT = 4e-5, 200.0


@pytest.mark.slow
def test_the_paper_law_diverges_on_the_shortened_long_run():
    r = long_run(0.55, SHORT_STEP, "none", SHORT)
    assert r.status == "diverged" and r.end < SHORT


@pytest.mark.slow
@pytest.mark.parametrize("remedy", ["dead_zone", "sigma", "projection"])
def test_each_remedy_keeps_the_shortened_long_run_bounded_in_the_band(remedy):
    r = long_run(0.55, SHORT_STEP, remedy, SHORT)
    assert r.status == "ok" and r.end == pytest.approx(SHORT)
    assert r.max_error3_after_t_max < PAPER_BAND
    assert max(r.theta) < 10.0  # Theta stays bounded (the paper's law passes 1e2 N.m before it diverges)
