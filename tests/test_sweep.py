"""experiment=sweep: axes in Hydra's sweep syntax, the lane table they make, the run through vafts-sim, its recorded
lanes (each its single run's log) and vafts-report on them."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pandas as pd
import pytest
import yaml
from cli_support import script
from mcap.reader import make_reader

from vafts_cosim.analysis.metrics import analyse
from vafts_cosim.analysis.real_robot import robot_metrics
from vafts_cosim.analysis.runs import load_run, load_runs
from vafts_cosim.config.compose import load_config
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.sweep import lane_overrides, parse_axis, record_positions, sweep_lanes
from vafts_cosim.results import LANES_DIR, SWEEP_TABLE
from vafts_cosim.run import run_experiment
from vafts_cosim.rundir import holding


def test_an_axis_is_a_grid_or_an_interval_in_hydras_syntax():
    assert parse_axis("controller.aftsmc.kp=8,10,12") == ("controller.aftsmc.kp", [8, 10, 12])
    assert parse_axis("controller.aftsmc.kp=range(8,13,2)") == ("controller.aftsmc.kp", [8, 10, 12])
    assert parse_axis("scenario.q0[2]=interval(0.5,0.6)") == ("scenario.q0[2]", (0.5, 0.6))
    assert parse_axis("plant.friction.scale=2") == ("plant.friction.scale", [2])
    with pytest.raises(ConfigError, match="is not `key=values`"):
        parse_axis("controller.aftsmc.kp")


def test_grid_axes_are_crossed_with_the_sampled_points():
    cfg = load_config(
        [
            "experiment=sweep",
            "experiment.samples=3",
            'experiment.axes=["controller.aftsmc.kp=8,12","plant.friction.scale=interval(0,2)"]',
        ]
    )
    lanes = sweep_lanes(cfg.experiment)
    assert list(lanes.columns) == ["controller.aftsmc.kp", "plant.friction.scale"] and len(lanes) == 6
    assert lanes["controller.aftsmc.kp"].tolist() == [8, 8, 8, 12, 12, 12]
    assert lanes["plant.friction.scale"].between(0, 2).all() and lanes["plant.friction.scale"].nunique() == 3


def test_a_sweep_without_axes_or_with_a_key_twice_is_one_line():
    with pytest.raises(ConfigError, match=r"needs experiment\.axes"):
        sweep_lanes(load_config(["experiment=sweep"]).experiment)
    twice = load_config(["experiment=sweep", 'experiment.axes=["sim.step=2e-5","sim.step=1e-5"]'])
    with pytest.raises(ConfigError, match="names a key twice"):
        sweep_lanes(twice.experiment)


@pytest.mark.slow
def test_vafts_sim_runs_a_sweep_and_refuses_a_structural_key(tmp_path):
    run = tmp_path / "run"
    args = ["experiment=sweep", "sim.duration=0.05", "experiment.after=0.02"]
    axes = 'experiment.axes=["controller.aftsmc.kp=8,12","sim.step=2e-5,1e-5"]'
    ok = script("vafts-sim", *args, axes, f"hydra.run.dir={run}", cwd=tmp_path)
    assert ok.returncode == 0, ok.stderr
    table = pd.read_csv(run / SWEEP_TABLE)
    assert len(table) == 4 and (table["status"] == "ok").all() and table["steps"].tolist() == [2500, 5000, 2500, 5000]
    assert json.loads((run / "summary.json").read_text())["statuses"] == {"ok": 4}
    bad = script(
        "vafts-sim",
        *args,
        'experiment.axes=["controller.law=smc,aftsmc"]',
        f"hydra.run.dir={tmp_path / 'bad'}",
        cwd=tmp_path,
    )
    lines = bad.stderr.strip().splitlines()
    assert bad.returncode != 0 and len(lines) == 1 and "'controller.law' is not a lane key" in lines[0]
    assert "use a Hydra multirun" in lines[0]


def test_the_recorded_lanes_are_positions_of_the_sweep_or_all():
    assert record_positions([], 4) == [] and record_positions("all", 3) == [0, 1, 2]
    assert record_positions([3, 0], 4) == [0, 3] and record_positions(2, 4) == [2]
    for bad, said in (([0, 4], "4 is not a lane position of this sweep (0 to 3"), (["x"], "'x' is not a lane")):
        with pytest.raises(ConfigError, match=re.escape(said)):
            record_positions(bad, 4)
    with pytest.raises(ConfigError, match="names a lane twice"):
        record_positions([1, 1], 4)


def test_a_lanes_command_line_is_the_sweeps_without_the_experiment_then_the_lanes_values():
    sweep = ["scenario=real_robot", "experiment=sweep", "experiment.record=all", "+experiment.x=1", "log.every=5"]
    lane = lane_overrides(sweep, {"plant.friction.scale": 2, "scenario.q0[2]": 0.5})
    assert lane == ["scenario=real_robot", "log.every=5", "plant.friction.scale=2", "scenario.q0[2]=0.5"]


def messages(path: Path) -> list[tuple[str, int, int, bytes]]:
    """Every message of an MCAP file: channel topic, log and publish time, serialized data."""
    with open(path, "rb") as f:
        return [(c.topic, m.log_time, m.publish_time, m.data) for _, c, m in make_reader(f).iter_messages()]


ROBOT = ["scenario=real_robot", "outer_loop=none", "sim.duration=0.3", "log.every=5", "log.reproducible=true"]
ROBOT_AXES = 'experiment.axes=["plant.friction.scale=0,2","controller.model.mismatch.size=0,0.1"]'


@pytest.mark.slow
def test_a_recorded_lane_is_the_single_native_run_message_for_message_and_vafts_report_reads_it(tmp_path):
    sweep, single = tmp_path / "sweep", tmp_path / "single"
    ran = script(
        "vafts-sim",
        *ROBOT,
        "experiment=sweep",
        ROBOT_AXES,
        "experiment.record=[0,3]",
        f"hydra.run.dir={sweep}",
        cwd=tmp_path,
    )
    assert ran.returncode == 0, ran.stderr
    assert "4 lanes" in ran.stdout and "2 recorded (scalar)" in ran.stdout
    # lane 3 (friction 2, mismatch 0.1) against engine=native with the same overrides (the width is auto: lanes of
    # a vector where the CPU has one, the recorded ones scalar)
    one = [*ROBOT, "engine=native", "plant.friction.scale=2", "controller.model.mismatch.size=0.1"]
    assert script("vafts-sim", *one, f"hydra.run.dir={single}", cwd=tmp_path).returncode == 0
    lane = sweep / LANES_DIR / "3"
    assert sorted(p.name for p in (sweep / LANES_DIR).iterdir()) == ["0", "3"]
    assert messages(lane / "run.mcap") == messages(single / "run.mcap") and len(messages(single / "run.mcap")) > 100
    assert yaml.safe_load((lane / "metadata.yaml").read_text()) == yaml.safe_load(
        (single / "metadata.yaml").read_text()
    )
    mine, theirs = (json.loads((d / "summary.json").read_text()) for d in (lane, single))
    for key in ("status", "message", "steps", "steps_total", "sim_time", "log_messages", "engine", "graph"):
        assert mine[key] == theirs[key], key
    assert mine["metrics"]["max_abs_error"] == theirs["metrics"]["max_abs_error"]
    assert mine["metrics"]["rms_error"] == pytest.approx(theirs["metrics"]["rms_error"], rel=1e-14)
    assert load_run(lane).config_sha256 == load_run(single).config_sha256  # the same config: counted once
    # vafts-report on the sweep: its recorded lanes are the sensitivity table's rows, the others one skipped line
    out = tmp_path / "rep"
    rep = script("vafts-report", str(sweep), "--out", str(out), cwd=tmp_path)
    assert rep.returncode == 0, rep.stderr
    assert "not recorded (2 of 4 lanes ended ok without a log" in rep.stdout + rep.stderr
    rows = pd.read_csv(out / "real_robot_sensitivity.csv")
    assert rows[["friction_scale", "mismatch_size"]].values.tolist() == [[0.0, 0.0], [2.0, 0.1]]
    expected = robot_metrics(analyse(load_run(single)).run)
    got = rows.iloc[1]
    for key in ("max_abs_error_after_settle", "mean_abs_error_after_settle"):
        assert got[key] == pytest.approx(expected[key], rel=1e-12, nan_ok=True), key
    assert "the sensitivity sweep (2 runs)" in (out / "REPORT.md").read_text()


@pytest.mark.slow
def test_a_lane_position_out_of_the_sweep_is_one_line(tmp_path):
    args = [*ROBOT, "experiment=sweep", ROBOT_AXES, "experiment.record=[1,4]"]
    bad = script("vafts-sim", *args, f"hydra.run.dir={tmp_path / 'bad'}", cwd=tmp_path)
    lines = bad.stderr.strip().splitlines()
    assert bad.returncode != 0 and len(lines) == 1, bad.stderr
    assert "experiment.record: 4 is not a lane position of this sweep (0 to 3, or all)" in lines[0]
    assert not (tmp_path / "bad" / LANES_DIR).exists()


@pytest.mark.slow
def test_vafts_report_on_an_ensemble_sweep_of_the_wall_gives_the_robustness_cases(tmp_path):
    sweep, out = tmp_path / "wall", tmp_path / "rep"
    sim = ["-m", "scenario=collision", "sim.duration=1.0", "log.every=50"]
    sim += ["outer_loop=vac,fixed_admittance", "experiment=sweep", "experiment.record=all"]
    sim += ['experiment.axes=["scenario.contact.stiffness=1800.0,2200.0"]', f"hydra.sweep.dir={sweep}"]
    ran = script("vafts-sim", *sim, cwd=tmp_path, timeout=600)
    assert ran.returncode == 0, ran.stderr
    assert "sweep done, 2 runs: 2 ok" in ran.stdout + ran.stderr  # the jobs, not their recorded lanes
    rep = script("vafts-report", str(sweep), "--out", str(out), cwd=tmp_path)
    assert rep.returncode == 0, rep.stderr
    report = (out / "REPORT.md").read_text()
    cases = report[report.index("### Robustness cases") :].split("\n## ")[0]
    rows = [line.split(" | ")[0] for line in cases.splitlines() if line.startswith("| ") and " | 2e-05 | " in line]
    assert rows == ["| nominal", "| k = 2200 N/m (+22%)"]  # each case once, by what differs from the first
    # the report's collision metrics (every step, the recorded runs' summaries) against the ensemble's own table
    got = pd.read_csv(out / "collision_cases.csv")
    for job, loop in ((0, "vac"), (1, "fixed_admittance")):
        table = pd.read_csv(sweep / str(job) / SWEEP_TABLE)
        mine = got[got.outer_loop == loop].sort_values("run_dir")
        for key in ("contacts", "contact_duration", "peak_force", "impulse", "impact_speed", "rebound_speed"):
            # collision_cases.csv keeps 9 significant digits
            assert mine[key].to_numpy() == pytest.approx(table[key].to_numpy(), rel=1e-8), (loop, key)


def test_vafts_report_lists_a_sweeps_failed_and_unrecorded_lanes_as_skipped(tmp_path):
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    (sweep / "summary.json").write_text(json.dumps({"status": "ok", "kind": "sweep"}))
    table = {"sim.step": [2e-5, 4e-5, 1e-5], "status": ["ok", "diverged", "ok"]}
    table["message"] = ["completed 10 steps", "|tau| > 1e3 at step 7", "completed 20 steps"]
    pd.DataFrame(table).to_csv(sweep / SWEEP_TABLE, index=False)
    runs, skipped = load_runs(tmp_path)
    assert runs == [] and [(s.reason, s.detail) for s in skipped] == [
        ("run diverged", "lane 1: |tau| > 1e3 at step 7"),
        ("not recorded", "2 of 3 lanes ended ok without a log (experiment.record): metrics in the table only"),
    ]


def test_a_recorded_lane_of_a_sweep_still_running_is_running_not_killed(tmp_path):
    whole, sweep = tmp_path / "whole", tmp_path / "sweep"
    run_experiment(load_config(["sim.duration=0.05", "engine=native"]), whole, quiet=True)
    lane = sweep / LANES_DIR / "0"
    lane.mkdir(parents=True)
    data = (whole / "run.mcap").read_bytes()
    (lane / "run.mcap").write_bytes(data[: len(data) // 2])  # a log being written: no summary yet
    with holding(sweep):  # the sweep's process holds its directory, not each lane's
        _, skipped = load_runs(sweep)
    assert [s.reason for s in skipped] == ["running"] and "is writing it" in skipped[0].detail
