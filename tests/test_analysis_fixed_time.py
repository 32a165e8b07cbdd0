"""The fixed-time report section: grouping (shards, searches), verdicts, figures, vafts-report on a real experiment."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
import yaml
from cli_support import script
from omegaconf import OmegaConf

from vafts_cosim.analysis import fixed_time
from vafts_cosim.analysis.report import main as report_main
from vafts_cosim.config.compose import load_config
from vafts_cosim.log import read_metadata
from vafts_cosim.results import CLASSES, TABLE

T_MAX, HORIZON = 6.152, 7.152
#: a narrow box around the reference start with zero velocity: every sample settles at the configured step
NARROW = [
    "experiment.sampler.position=[[0.80,0.82],[0.80,0.82],[0.0,0.02]]",
    "experiment.sampler.velocity=[[0.0,0.0],[0.0,0.0],[0.0,0.0]]",
]


def write_experiment(directory, overrides, rows):
    """An experiment directory as vafts-sim writes it: summary.json with the resolved config, fixed_time.csv."""
    cfg = load_config(overrides if "experiment=worst_case" in overrides else ["experiment=fixed_time", *overrides])
    directory.mkdir(parents=True)
    summary = {
        "status": "ok",
        "t_max": T_MAX,
        "horizon": HORIZON,
        "step": 2e-5,
        "smallest_step": 2.5e-6,
        "bound": {"lambda_min_M": 6.52e-4},
        "run": {"config": OmegaConf.to_yaml(cfg, resolve=True)},
    }
    (directory / "summary.json").write_text(json.dumps(summary))
    pd.DataFrame(rows).to_csv(directory / TABLE, index=False)


def rows(settling, classes=None, start=0):
    n = len(settling)
    return {
        "index": np.arange(start, start + n),
        **{c: np.linspace(0.1, 0.5, n) for c in ("q1", "q2", "q3", "qd1", "qd2", "qd3")},
        "initial_error": np.linspace(0.2, 1.8, n),
        "lambda_min_M0": np.full(n, 5e-4),
        "class": classes or ["settled"] * n,
        "settling_time": settling,
        "step": np.full(n, 2e-5),
        "first_run": ["settled"] * n,
        "peak_torque": np.full(n, 50.0),
        "max_error_after_t_max": np.full(n, 1e-4),
    }


def test_shards_are_one_experiment_and_a_late_sample_fails_the_claim(tmp_path):
    write_experiment(tmp_path / "0", ["experiment.shards=3", "experiment.shard=0"], rows([0.9, 1.0]))
    write_experiment(tmp_path / "1", ["experiment.shards=3", "experiment.shard=1"], rows([1.1, 6.5], start=2))
    found, skipped = fixed_time.find_experiments(tmp_path)
    (g,) = fixed_time.group_experiments(found)
    assert not skipped and len(g.table) == 4 and g.missing_shards() == [2]
    verdict, why = fixed_time.verdict(g)
    assert verdict == fixed_time.FAILS and "1 of 4 valid samples settle after T_max" in why
    assert int(fixed_time.worst(g)["index"]) == 3


def test_all_settled_inside_the_bound_holds_and_smc_has_no_bound(tmp_path):
    write_experiment(tmp_path / "a", [], rows([0.9, 1.2, np.nan], ["settled", "settled", "model_invalid"]))
    write_experiment(tmp_path / "s", ["controller=smc"], rows([0.5, 2.0, 4.1]))
    groups = fixed_time.group_experiments(fixed_time.find_experiments(tmp_path)[0])
    assert [g.label for g in groups] == ["AFTSMC continuous", "SMC"]
    assert fixed_time.verdict(groups[0]) == (
        fixed_time.HOLDS,
        "all 2 valid samples settle by 1.200 s, 5.1 times inside T_max = 6.152 s",
    )
    assert fixed_time.verdict(groups[1])[0] == fixed_time.NO_BOUND
    # settling time grows with |e(0)| for the SMC: by hand, over |e(0)| = 0.2, 1.0, 1.8 (rows()), 0.8 * 3.6 / 1.28
    assert "slope 2.250 s/rad" in fixed_time.section(groups, [])


def test_the_trials_of_a_search_are_one_group(tmp_path):
    # experiment=worst_case writes every trial into one table (vafts_cosim.experiments.fixed_time.experiment.search)
    trials = rows([1.0, 1.3, np.nan], ["settled", "settled", "not_settled_by_horizon"])
    write_experiment(tmp_path / "search", ["experiment=worst_case"], trials)
    (g,) = fixed_time.group_experiments(fixed_time.find_experiments(tmp_path)[0])
    assert g.search and len(g.table) == 3 and g.label == "AFTSMC continuous, search"
    assert int(fixed_time.worst(g)["index"]) == 2  # the trial that never settled is the worst
    assert fixed_time.verdict(g)[0] == fixed_time.FAILS


def test_a_broken_experiment_directory_is_skipped_with_its_reason(tmp_path):
    (tmp_path / "x").mkdir()
    (tmp_path / "x" / TABLE).write_text("index\n0\n")
    _, skipped = fixed_time.find_experiments(tmp_path)
    assert [s.reason for s in skipped] == ["missing"]


@pytest.mark.slow
def test_vafts_report_writes_the_section_of_a_small_experiment(tmp_path):
    run = tmp_path / "exp"
    proc = script(
        "vafts-sim",
        "experiment=fixed_time",
        "experiment.samples=3",
        "ensemble.workers=2",  # shards in two spawned worker processes
        "experiment.worst_logs=1",
        "experiment.convergence=1",
        *NARROW,
        f"hydra.run.dir={run}",
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1].startswith("[ok] fixed_time aftsmc continuous: 3 samples")
    table = pd.read_csv(run / TABLE)
    assert list(table["class"]) == ["settled"] * 3 and (table["settling_time"] < T_MAX).all()
    out = tmp_path / "report"
    proc = script("vafts-report", str(run), "--out", str(out), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    text = (out / "REPORT.md").read_text()
    section = text[text.index("## Fixed-time verification") : text.index("## Figures")]
    assert "| AFTSMC continuous | 3 | 0 | 0 | 3 | 0 |" in section
    assert f"all 3 valid samples settle by {table['settling_time'].max():.3f} s" in section
    assert "Fixed time: settling time <= T_max from every initial state (sampled)" in text  # the claims row
    assert "- Step convergence: 1 settled samples rerun at half their step" in section
    for stem in ("settling", "vs_error", "region"):
        for ext in ("png", "pdf"):
            assert (out / "figures" / f"fixed_time_aftsmc_continuous_{stem}.{ext}").stat().st_size > 1000
    # the slowest sample's log, through the normal run path, from its own initial state
    worst = json.loads((run / "worst" / "1" / "summary.json").read_text())
    assert worst["status"] == "ok" and "worst/1/run.mcap" in section
    slowest = table.loc[table["settling_time"].idxmax()]
    logged = yaml.safe_load(read_metadata(run / "worst" / "1" / "run.mcap")["run"]["config"])
    assert logged["scenario"]["q0"] == [slowest["q1"], slowest["q2"], slowest["q3"]] and logged["experiment"] is None
    samples = pd.read_csv(out / "fixed_time_samples.csv")
    assert len(samples) == 3 and set(samples["class"]) <= set(CLASSES)


def test_report_of_experiments_only_exits_zero(tmp_path):
    write_experiment(tmp_path / "e", [], rows([0.9, 1.0]))
    assert report_main([str(tmp_path), "--out", str(tmp_path / "r")]) == 0
    assert "## Fixed-time verification" in (tmp_path / "r" / "REPORT.md").read_text()


def test_a_sample_that_diverges_at_every_step_leaves_the_claim_holding_only_where_resolved(tmp_path):
    r = rows([0.9, np.nan], ["settled", "step_unstable"])
    r["lambda_min_M0"] = np.array([5e-4, 2e-5])
    write_experiment(tmp_path / "e", [], r)
    (g,) = fixed_time.group_experiments(fixed_time.find_experiments(tmp_path)[0])
    verdict, why = fixed_time.verdict(g)
    assert verdict == fixed_time.RESOLVED
    assert "1 diverge at every step down to 2e-05 s (unresolved: lambda_min(M(q(0))) <= 2e-05 kg m^2" in why
    claim = fixed_time.claim_row([g])
    assert claim is not None and claim[3] == fixed_time.RESOLVED


@pytest.mark.slow
def test_shards_of_a_sweep_are_joined_into_one_experiment(tmp_path):
    sweep = tmp_path / "sweep"
    args = ["experiment=fixed_time", "experiment.samples=2", "experiment.shards=2", "experiment.shard=range(0,2)"]
    proc = script(
        "vafts-sim", "-m", *args, "experiment.convergence=0", *NARROW, f"hydra.sweep.dir={sweep}", cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stderr
    assert [len(pd.read_csv(sweep / str(i) / TABLE)) for i in range(2)] == [1, 1]
    (g,) = fixed_time.group_experiments(fixed_time.find_experiments(sweep)[0])
    assert list(g.table["index"]) == [0, 1] and g.missing_shards() == [] and len(g.experiments) == 2
