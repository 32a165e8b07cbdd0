"""The emulated robot's analysis on synthetic logs: drift measure, Table 1 analogue, verdicts, sensitivity sweep."""

from __future__ import annotations

import numpy as np
import pytest
from analysis_support import columns_on_cosine, tracking_columns, write_run

from vafts_cosim.analysis.metrics import analyse
from vafts_cosim.analysis.real_robot import mean_drift, robot_table, sensitivity_table
from vafts_cosim.analysis.report import NOT_REPRODUCED, REPRODUCED, claims, main
from vafts_cosim.analysis.runs import load_runs
from vafts_cosim.analysis.tables import table1

DURATION = 13.0  # s: a 0.5 s transient, then 5 s and the 10 s drift window at the end clear of it
STEP = 5e-3  # s between the synthetic records


def test_the_drift_of_a_ramp_is_its_rise_over_the_window_and_a_periodic_error_has_none():
    t = np.arange(20001) * 1e-3
    # the trailing 2 s mean of a t is a (t - 1) once t > 2 s: over the last 10 s it rises by 10 a
    drift, trend = mean_drift(t, 1e-4 * t, window=2.0)
    assert drift == pytest.approx(1e-3, rel=1e-3) and trend == pytest.approx(1e-3, rel=1e-3)
    # a 1 Hz cosine averages to 0 over every 2 s window
    drift, trend = mean_drift(t, 1e-3 * np.cos(2 * np.pi * t), window=2.0)
    assert drift < 1e-6 and abs(trend) < 1e-6


def robot_columns(amplitude: float, ramp: float) -> dict[str, np.ndarray]:
    """Joint 3: 0.1 rad for 0.5 s, then amplitude cos(2 pi t) + ramp t; reference on cos(pi t)."""
    t = np.arange(round(DURATION / STEP) + 1) * STEP
    e = np.zeros((len(t), 3))
    e[:, 2] = np.where(t < 0.5, 0.1, amplitude * np.cos(2 * np.pi * t) + ramp * t)
    return columns_on_cosine(t, e, np.outer(0.1 * np.cos(2 * np.pi * t), np.ones(3)))


def write(directory, overrides: list[str], amplitude: float, ramp: float = 0.0) -> None:
    write_run(
        directory, ["scenario=real_robot", "sim.duration=13", *overrides], robot_columns(amplitude, ramp), step=STEP
    )


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """A simulated AFTSMC run, the emulated robot with both controllers, and a two-job sweep of it."""
    root = tmp_path_factory.mktemp("robot")
    write_run(root / "sim", ["scenario=paper_q055", "controller=aftsmc"], tracking_columns(1e-4, 8.0))
    write(root / "fast", ["controller=aftsmc"], 1e-3)
    write(root / "slow", ["controller=smc"], 3e-3, 1e-4)
    sweep = root / "sweep"
    sweep.mkdir()
    (sweep / "multirun.yaml").write_text("hydra: {}\n")  # what Hydra leaves at the root of a multirun
    for i, scale in enumerate((0.0, 2.0)):
        over = ["scenario.name=real_robot_sensitivity", f"plant.friction.scale={scale}", "controller=smc"]
        write(sweep / str(i), over, 1e-3 * (1 + scale))
    runs, skipped = load_runs(root)
    assert not skipped
    return root, [analyse(r) for r in runs]


def test_emulation_runs_have_their_own_table_and_stay_out_of_the_simulations(results):
    _, res = results
    assert [r["controller"] for r in table1(res).rows] == ["AFTSMC"]  # the simulation only
    rows = {r["law"]: r for r in robot_table(res).rows}
    assert set(rows) == {"aftsmc", "smc"}  # the single emulation runs, not the sweep's
    fast, slow = rows["aftsmc"], rows["smc"]
    assert fast["max_abs_error"] == pytest.approx(0.1) and fast["friction_scale"] == 1.0
    assert fast["mismatch_size"] == pytest.approx(0.1)
    assert fast["max_abs_error_after_settle"] == pytest.approx(1e-3, rel=1e-6)
    assert fast["mean_abs_error_after_settle"] == pytest.approx(2e-3 / np.pi, rel=1e-3)  # mean |cos| = 2/pi
    # 3e-3 cos + 1e-4 t: its largest value after 5 s is at t = 13 s, 3e-3 + 1.3e-3
    assert slow["max_abs_error_after_settle"] == pytest.approx(4.3e-3, rel=1e-6)
    assert slow["mean_drift"] == pytest.approx(1e-3, rel=1e-2) and fast["mean_drift"] < 1e-6


def test_real_robot_claims_are_judged_on_the_emulation_and_say_so(results):
    _, res = results
    by_claim = {c.claim: c for c in claims(res, 1.65e-2)}
    robot = {k: c for k, c in by_claim.items() if k.startswith("Real robot, emulated (not hardware)")}
    assert len(robot) == 3
    assert robot["Real robot, emulated (not hardware): SMC's maximum error"].verdict == REPRODUCED  # x4.3
    assert "x4.30" in robot["Real robot, emulated (not hardware): SMC's maximum error"].ours
    assert robot["Real robot, emulated (not hardware): running mean of the error"].verdict == REPRODUCED
    against_sim = robot["Real robot, emulated (not hardware): error against simulation"]
    assert against_sim.verdict == REPRODUCED and "x10.00" in against_sim.reason  # 1e-3 against 1e-4
    # the simulation's claims do not see the emulated runs: the SMC comparison has no simulated SMC run
    assert by_claim["SMC against AFTSMC, t >= T_max"].verdict == "not evaluated"


def test_a_smaller_smc_error_on_the_robot_is_not_reproduced(tmp_path):
    write(tmp_path / "a", ["controller=aftsmc"], 2e-3, 1e-4)
    write(tmp_path / "s", ["controller=smc"], 1e-3)
    runs, _ = load_runs(tmp_path)
    verdicts = {c.claim: c.verdict for c in claims([analyse(r) for r in runs], 1.65e-2)}
    assert verdicts["Real robot, emulated (not hardware): SMC's maximum error"] == NOT_REPRODUCED
    assert verdicts["Real robot, emulated (not hardware): running mean of the error"] == NOT_REPRODUCED


def test_the_sweep_goes_to_the_sensitivity_table_and_figure_only(results, tmp_path):
    root, res = results
    rows = sensitivity_table(res).rows
    assert [(r["law"], r["friction_scale"]) for r in rows] == [("smc", 0.0), ("smc", 2.0)]
    assert rows[1]["max_abs_error_after_settle"] == pytest.approx(3e-3, rel=1e-6)
    assert main([str(root), "--out", str(tmp_path)]) == 0
    figures = {p.stem for p in (tmp_path / "figures").glob("*.png")}
    assert {"real_robot_sensitivity", "real_robot_aftsmc_error_mean", "real_robot_smc_input"} <= figures
    assert not any(f.startswith("real_robot_sensitivity_") for f in figures)  # no per-run figures of sweep jobs
    report = (tmp_path / "REPORT.md").read_text()
    assert "## Real robot, emulated (Section 6.2)" in report and "not hardware" in report
    assert (
        "| Fig. 20 | AFTSMC, q3(0) = 0.55 rad, emulated robot (not hardware), error mean | `real_robot_aftsmc" in report
    )
    assert (tmp_path / "table1_real_robot.csv").is_file() and (tmp_path / "real_robot_sensitivity.csv").is_file()


def test_the_devices_sensing_alone_makes_a_run_an_emulation(tmp_path):
    """A graph with the sensor block (graph=robot, docs/model.md D21-D23) is an emulation, as friction is."""
    emulation = {}
    for name, overrides in (("sensed", ["graph=robot"]), ("exact", [])):
        write_run(tmp_path / name, ["scenario=paper_q055", *overrides], tracking_columns(1e-4, 8.0))
        (run,), _ = load_runs(tmp_path / name)
        emulation[name] = run.emulation
    assert emulation == {"sensed": True, "exact": False}
