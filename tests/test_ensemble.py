"""The ensemble executor (vafts_cosim.engines.ensemble): each lane is the single native run of its config."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from omegaconf import OmegaConf

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines import ensemble, simd
from vafts_cosim.engines.ensemble import Options, run_lanes
from vafts_cosim.engines.select import simulate
from vafts_cosim.errors import ConfigError
from vafts_cosim.run import Metrics

SCALAR = Options(width="1", slots=4, periods=300, workers=1)


class Keep:
    """A record sink keeping every record."""

    def __init__(self) -> None:
        self.ks: list[np.ndarray] = []
        self.rows: list[np.ndarray] = []
        self.last = False

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        self.ks.append(ks)
        self.rows.append(rows)
        self.last = last

    @property
    def k(self) -> np.ndarray:
        return np.concatenate(self.ks)

    @property
    def records(self) -> np.ndarray:
        return np.concatenate(self.rows)


def native(base: list[str], lane: dict[str, object]) -> object:
    """The single run of a lane by ``engine=native``: the base overrides plus the lane's values as Hydra overrides
    (an element ``key[i]`` as the whole list ``key=[...]`` of the base config with element i replaced)."""
    cfg, overrides = load_config(base), []
    for key, value in lane.items():
        name, _, index = key.partition("[")
        if index:
            values = list(OmegaConf.select(cfg, name))
            values[int(index[:-1])] = value
            value = "[" + ",".join(repr(float(v)) for v in values) + "]"
        overrides.append(f"{name}={value}")
    return simulate(load_config([*base, *overrides]))


def assert_lanes_are_native_runs(
    base: list[str], lanes: pd.DataFrame, options: Options = SCALAR, recorded: list[int] | None = None
) -> pd.DataFrame:
    """Run ``lanes`` recording ``recorded`` (default all), and check each recorded lane against its native run."""
    sinks = {i: Keep() for i in (range(len(lanes)) if recorded is None else recorded)}
    table = run_lanes(load_config(base), lanes, record_lanes=sinks, options=options)
    for i, lane in enumerate(lanes.to_dict("records")):
        if i not in sinks:
            continue
        ref = native(base, lane)
        row = table.iloc[i]
        assert (row.status, row.message, row.steps) == (ref.outcome.status, ref.outcome.message, ref.outcome.steps)
        if ref.k.size:
            assert sinks[i].last
            np.testing.assert_array_equal(sinks[i].k, ref.k)
            np.testing.assert_array_equal(sinks[i].records, ref.rows)  # bit for bit
    return table


@pytest.mark.parametrize("graph", ["paper_native", "robot"])
def test_each_lane_gives_the_records_of_engine_native_bit_for_bit(graph):
    # the config's own run, a copied initial state, and keys read through the lane's whole config (gains,
    # a mismatch, the step and the horizon: a lane has its own number of steps)
    lanes = pd.DataFrame(
        {
            "scenario.q0[2]": [0.55, 0.6, 0.55, 0.5],
            "controller.aftsmc.kp": [10.0, 10.0, 12.0, 10.0],
            "controller.model.mismatch.size": [0.0, 0.0, 0.0, 0.1],
            "sim.step": [2e-5, 2e-5, 1e-5, 2e-5],
        }
    )
    base = [f"graph={graph}", "sim.duration=0.02", "mismatch=seeded"]
    table = assert_lanes_are_native_runs(base, lanes)
    assert (table.status == "ok").all() and table.steps.tolist() == [1000, 1000, 2000, 1000]


def test_recorded_lanes_run_scalar_beside_vector_lanes_and_are_native_runs_bit_for_bit():
    """A record is its single run's whatever ensemble.width: the recorded lanes run at width 1, the others in vectors
    (on the robot loop the vector math differs from libm in the last bits within a few steps)."""
    widths = [w for w in (8, 4) if w in simd.usable_widths()]
    if not widths:
        pytest.skip("no AVX2 or AVX-512 with libmvec on this machine")
    lanes = pd.DataFrame({"scenario.q0[2]": [0.5, 0.52, 0.55, 0.58, 0.6, 0.62, 0.64, 0.66, 0.68]})
    options = Options(width=str(widths[0]), slots=16, periods=300, workers=1)
    assert_lanes_are_native_runs(["graph=robot", "sim.duration=0.05"], lanes, options, recorded=[1, 6])


def test_friction_switched_off_in_some_lanes_only_is_still_each_lanes_own_run():
    """A zero friction scale is folded away by a single run; lanes that differ in it keep it a parameter."""
    lanes = pd.DataFrame({"plant.friction.scale": [0.0, 1.0, 2.0]})
    assert_lanes_are_native_runs(["sim.duration=0.01", "plant.friction.enabled=true"], lanes)


def test_lanes_stop_on_the_step_and_with_the_message_of_a_single_run():
    # a torque above sim.torque_abort (a record rule, stop_rules.h), a step leaving M(q) > minor_tol (an
    # invariant checked in the lane loop), a start where M(q(0)) is not positive definite, and a lane that runs on
    lanes = pd.DataFrame(
        {
            "sim.step": [6e-5, 2e-5, 2e-5, 2e-5],
            "scenario.qd0[2]": [0.0, -5.0, 0.0, 0.0],
            "scenario.q0[2]": [0.55, 0.55, 1.4 + np.pi / 2, 0.55],
        }
    )
    table = assert_lanes_are_native_runs(
        ["sim.duration=0.01", "sim.torque_abort=300", "sim.minor_tol=4.4616e-9"], lanes
    )
    assert table.status.tolist() == ["diverged", "diverged", "diverged", "ok"]
    assert "exceeds sim.torque_abort = 300" in table.message[0]
    assert "M(q) is not positive definite" in table.message[1] and table.steps[1] == 0


def test_a_structural_or_unknown_column_is_one_line_naming_the_lane_keys():
    cfg = load_config(["sim.duration=0.01"])
    with pytest.raises(
        ConfigError, match=r"'controller.law' is not a lane key .*Hydra multirun.*lane keys: scenario.q0"
    ):
        run_lanes(cfg, pd.DataFrame({"controller.law": ["smc"]}), options=SCALAR)
    with pytest.raises(ConfigError, match=r"'plant.k\[12\]': plant.k is not a list with an element 12"):
        run_lanes(cfg, pd.DataFrame({"plant.k[12]": [1.0]}), options=SCALAR)
    with pytest.raises(ConfigError, match="native blocks only; not native: plant"):
        run_lanes(load_config(["graph=paper"]), pd.DataFrame({"sim.step": [2e-5]}), options=SCALAR)


def test_a_lane_that_would_change_a_mode_or_the_sub_steps_is_refused(monkeypatch):
    """The guard behind LANE_KEYS: were a structural key listed, its lanes would still be refused."""
    monkeypatch.setattr(ensemble, "LANE_KEYS", (*ensemble.LANE_KEYS, "controller.law", "sim.substeps"))
    cfg = load_config(["sim.duration=0.01"])
    for column, values in {"controller.law": ["aftsmc", "smc"], "sim.substeps": [1, 2]}.items():
        with pytest.raises(ConfigError, match=rf"lane 1 \({column}={values[1]}\) changes a mode.*sub-steps"):
            run_lanes(cfg, pd.DataFrame({column: values}), options=SCALAR)


def test_the_metrics_are_those_of_a_single_runs_summary_over_every_step():
    """The lane metrics against vafts_cosim.run.Metrics (the summary.json of a run) over the same records."""
    base = ["scenario=collision", "sim.duration=1.5"]
    cfg = load_config(base)
    table = run_lanes(cfg, pd.DataFrame({"scenario.contact.stiffness": [2000.0]}), options=SCALAR)
    ref = simulate(cfg)
    m = Metrics(ref.signals, ref.step, None, list(cfg.scenario.contact.normal))
    m.write(ref.k, ref.rows, True)
    s = m.summary()
    row = table.iloc[0]
    assert row.contacts >= 1  # the reference is behind the wall
    for j in range(3):
        assert row[f"max_abs_error_{j + 1}"] == s["max_abs_error"][j]
        assert row[f"max_abs_tau_{j + 1}"] == s["max_abs_tau"][j]
        assert row[f"rms_error_{j + 1}"] == pytest.approx(s["rms_error"][j], rel=1e-12)
    for key, value in s["contact"].items():
        if key != "samples":
            assert row[key] == pytest.approx(value, rel=1e-9, nan_ok=True), key


@pytest.mark.parametrize("graph", ["paper_native", "robot"])
def test_vector_lanes_agree_with_scalar_lanes(graph):
    widths = [w for w in (8, 4) if w in simd.usable_widths()]
    if not widths:
        pytest.skip("no AVX2 or AVX-512 with libmvec on this machine")
    rng = np.random.default_rng(3)
    n = 37  # not a multiple of a width: a partly empty block
    lanes = pd.DataFrame({"scenario.q0[2]": 0.45 + 0.2 * rng.random(n), "scenario.qd0[1]": rng.random(n) - 0.5})
    cfg = load_config([f"graph={graph}", "sim.duration=0.02"])
    scalar = run_lanes(cfg, lanes, options=SCALAR)
    for w in widths:
        vector = run_lanes(cfg, lanes, options=Options(width=str(w), slots=16, periods=300, workers=1))
        assert vector.status.tolist() == scalar.status.tolist() and vector.steps.tolist() == scalar.steps.tolist()
        numbers = scalar.select_dtypes("number").columns
        np.testing.assert_allclose(vector[numbers], scalar[numbers], rtol=1e-9, atol=0)


@pytest.mark.slow
def test_worker_processes_give_the_table_of_one_process():
    """The local backend's shards (spawned processes) against one process: the same rows, in lane order."""
    rng = np.random.default_rng(5)
    lanes = pd.DataFrame({"scenario.q0[2]": 0.45 + 0.2 * rng.random(40), "sim.step": 2e-5})
    cfg = load_config(["sim.duration=0.01"])
    one = run_lanes(cfg, lanes, options=Options(width="1", slots=8, periods=200, workers=1))
    two = run_lanes(cfg, lanes, options=Options(width="1", slots=8, periods=200, workers=2))
    pd.testing.assert_frame_equal(one, two)
