"""vafts-report on directories of synthetic runs: skipped files and their reasons, tables, figures, verdicts."""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil

import pandas as pd
import pytest
from analysis_support import collision_columns, tracking_columns, write_run
from cli_support import script
from mcap.writer import Writer

from vafts_cosim import rundir
from vafts_cosim.analysis.figures import comparison_title
from vafts_cosim.analysis.metrics import analyse
from vafts_cosim.analysis.report import (
    BEFORE_T_MAX,
    NOT_EVALUATED,
    NOT_REPRODUCED,
    PARTLY,
    REPRODUCED,
    claim_smc_steady,
    claims,
    main,
)
from vafts_cosim.analysis.runs import Run, load_runs
from vafts_cosim.analysis.tables import table1

BAND = 1.65e-2


def _pair(root, smc_factor: float) -> list:
    """AFTSMC and SMC runs from q3(0) = 0.55 rad whose steady errors differ by ``smc_factor``."""
    write_run(root / "a", ["scenario=paper_q055", "controller=aftsmc"], tracking_columns(1e-3))
    write_run(root / "s", ["scenario=paper_q055", "controller=smc"], tracking_columns(smc_factor * 1e-3))
    runs, skipped = load_runs(root)
    assert not skipped
    return [analyse(r, BAND) for r in runs]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """A multirun-like directory: two good runs, a collision pair, and five logs the report must skip."""
    root = tmp_path_factory.mktemp("sweep")
    write_run(root / "0", ["scenario=paper_q055", "controller=aftsmc"], tracking_columns(1e-3))
    write_run(root / "1", ["scenario=paper_q055", "controller=smc"], tracking_columns(3e-3))
    write_run(root / "2", ["scenario=collision", "outer_loop=vac"], collision_columns())
    good = write_run(root / "3", ["scenario=paper_q050"], tracking_columns(1e-3))
    (root / "corrupt").mkdir()
    (root / "corrupt" / "run.mcap").write_bytes(b"\x00garbage" * 100)
    (root / "truncated").mkdir()
    (root / "truncated" / "run.mcap").write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    (root / "missing").mkdir()
    (root / "missing" / "summary.json").write_text(json.dumps({"status": "error"}))
    write_run(root / "diverged", ["scenario=paper_q065"], tracking_columns(1e-3), status="diverged")
    (root / "foreign").mkdir()
    with open(root / "foreign" / "run.mcap", "wb") as f:
        w = Writer(f)
        w.start()
        sid = w.register_schema("x", "jsonschema", b"{}")
        w.add_message(w.register_channel("/other", "json", sid), log_time=0, publish_time=0, data=b"{}")
        w.finish()
    shutil.rmtree(root / "3")  # only its bytes were needed, for the truncated copy
    return root


@pytest.fixture(scope="module")
def reported(sweep, tmp_path_factory):
    """vafts-report run once on the sweep: exit code, output directory, stderr."""
    out = tmp_path_factory.mktemp("report")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main([str(sweep), "--out", str(out)])
    return code, out, err.getvalue()


def test_report_skips_each_bad_log_with_its_reason(reported):
    code, out, err = reported
    assert code == 0
    expected = {
        "corrupt": "not MCAP",
        "truncated": "killed",
        "missing": "missing",
        "diverged": "run diverged",
        "foreign": "wrong schema",
    }
    for name, reason in expected.items():
        line = next(x for x in err.splitlines() if f"/{name}/run.mcap" in x)
        assert line.startswith("skipped ") and f": {reason} (" in line
    text = (out / "REPORT.md").read_text()
    for name, reason in expected.items():
        assert f"{name}/run.mcap: {reason}" in text


def test_report_writes_tables_and_figures_of_the_good_runs(reported):
    _, out, _ = reported
    for name in ("table1", "collision"):
        for ext in ("md", "csv", "tex"):
            assert (out / f"{name}.{ext}").stat().st_size > 0
    rows = (out / "table1.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 and "config_sha256" in rows[0]
    assert len((out / "collision.csv").read_text().splitlines()) == 1 + 1
    for stem in (
        "paper_q055_aftsmc_trajectory",
        "paper_q055_aftsmc_error",
        "paper_q055_smc_error_mean",
        "paper_q055_aftsmc_input",
        "tracking_error_comparison",
        "collision_velocity",
        "collision_force",
    ):
        assert (out / "figures" / f"{stem}.png").stat().st_size > 0
        assert (out / "figures" / f"{stem}.pdf").stat().st_size > 0
    assert "\\begin{tabular}" in (out / "table1.tex").read_text()


def test_report_without_usable_runs_fails(tmp_path, capsys):
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "run.mcap").write_bytes(b"")
    assert main([str(tmp_path), "--out", str(tmp_path / "out")]) == 1
    assert "truncated (empty file)" in capsys.readouterr().err
    assert main([str(tmp_path / "nowhere")]) == 2


@pytest.mark.parametrize(("factor", "verdict"), [(3.0, REPRODUCED), (1.5, PARTLY), (0.5, NOT_REPRODUCED)])
def test_smc_verdict_follows_the_error_ratio(tmp_path, factor, verdict):
    claim = claim_smc_steady(_pair(tmp_path, factor))
    assert claim.verdict == verdict
    assert f"x{factor:.2f}" in claim.ours


def test_claims_without_matching_runs_are_not_evaluated(tmp_path):
    write_run(tmp_path / "c", ["scenario=collision", "outer_loop=vac"], collision_columns())
    runs, _ = load_runs(tmp_path)
    verdicts = {c.claim: c.verdict for c in claims([analyse(r) for r in runs], BAND)}
    assert verdicts["SMC against AFTSMC, t >= T_max"] == NOT_EVALUATED
    assert verdicts["VAC shortens the collision"] == NOT_EVALUATED


def test_table1_row_traces_to_run_and_config(tmp_path):
    results = _pair(tmp_path, 2.0)
    t = table1(results)
    assert [r["controller"] for r in t.rows] == ["AFTSMC", "SMC"]
    run: Run = results[0].run
    assert t.rows[0]["config_sha256"] == run.config_sha256 and t.rows[0]["run_dir"].endswith("a")
    md = t.markdown()
    assert "\\|e\\|" in md and run.config_sha256[:12] in md
    assert "$1.00\\times10^{-3}$" in t.latex()


@pytest.mark.slow
def test_a_sweep_report_names_runs_rows_and_lines_by_the_swept_values(tmp_path):
    """A real sweep of the step, AFTSMC only, through the console scripts a user runs."""
    sweep = tmp_path / "sweep"
    proc = script(
        "vafts-sim", "-m", "sim.step=2e-5,1e-5", "sim.duration=0.05", f"hydra.sweep.dir={sweep}", cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((sweep / "1" / "summary.json").read_text())
    assert summary["swept"] == ["sim.step"] and "sim.step=1e-05" in summary["overrides"]
    proc = script("vafts-report", str(sweep), "--out", str(tmp_path / "rep"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    text = (tmp_path / "rep" / "REPORT.md").read_text()
    assert "Swept keys (overrides whose values differ among the runs, or that a multirun swept): `sim.step`." in text
    assert "| paper_q055_aftsmc__sim.step=1e-05 |" in text and "| paper_q055_aftsmc__sim.step=2e-05 |" in text
    table = pd.read_csv(tmp_path / "rep" / "table1.csv")
    assert sorted(table["sim.step"].astype(str)) == ["1e-05", "2e-05"]
    assert "| AFTSMC | `1e-05` |" in (tmp_path / "rep" / "table1.md").read_text()
    # the comparison figure compares what the runs contain: no SMC run, so no claim against it
    assert "joint-3 \\|e\\|, AFTSMC, by h, per q3(0)" in text and "against classical SMC" not in text


def test_comparison_title_claims_only_the_laws_present(tmp_path):
    results = _pair(tmp_path, 3.0)
    assert comparison_title(results) == "AFTSMC against classical SMC"
    assert comparison_title(results[:1]) == "AFTSMC"


def test_salvage_analyses_the_complete_chunks_of_a_killed_run(sweep):
    runs, skipped = load_runs(sweep, salvage=True)
    killed = next(r for r in runs if r.directory.name == "truncated")
    assert killed.status == "killed" and killed.truncation is not None
    assert 0 < killed.end < 8.0 and killed.end == pytest.approx(killed.truncation.end)
    assert "truncated" not in {s.path.parent.name for s in skipped}


def test_copies_of_one_run_count_once(tmp_path):
    for name in ("a", "b"):
        write_run(tmp_path / name, ["scenario=paper_q055", "controller=aftsmc"], tracking_columns(1e-3))
    runs, skipped = load_runs(tmp_path)
    assert [r.directory.name for r in runs] == ["a"]
    assert [(s.path.parent.name, s.reason) for s in skipped] == [("b", "copy")]
    assert f"config sha256 {runs[0].config_sha256[:16]} as " in skipped[0].detail


def test_native_runs_of_different_graphs_are_not_copies(tmp_path):
    # engine=native runs cfg.graph: the joint sensing of graph=robot makes it another computation
    for name, graph in (("a", "paper_native"), ("b", "robot")):
        write_run(tmp_path / name, ["scenario=paper_q055", "engine=native", f"graph={graph}"], tracking_columns(1e-3))
    runs, skipped = load_runs(tmp_path)
    assert sorted(r.directory.name for r in runs) == ["a", "b"] and not skipped
    assert runs[0].config_sha256 != runs[1].config_sha256


def test_claims_after_t_max_are_not_evaluated_on_runs_that_end_before_it(tmp_path):
    write_run(tmp_path / "a", ["scenario=paper_q055", "controller=aftsmc"], tracking_columns(1e-3, duration=3.0))
    write_run(tmp_path / "s", ["scenario=paper_q055", "controller=smc"], tracking_columns(3e-3, duration=3.0))
    runs, _ = load_runs(tmp_path)
    verdicts = {c.claim: c for c in claims([analyse(r) for r in runs], BAND)}
    for claim in ("Convergence within T_max from every initial position", "SMC against AFTSMC, t >= T_max"):
        assert (verdicts[claim].verdict, verdicts[claim].reason) == (NOT_EVALUATED, BEFORE_T_MAX)
    assert verdicts["SMC against AFTSMC, whole run"].verdict != NOT_EVALUATED
    assert "nan" not in " ".join(c.ours + c.reason for c in verdicts.values())


def test_a_run_still_writing_its_log_is_listed_as_running(tmp_path):
    path = write_run(tmp_path / "r", ["scenario=paper_q055"], tracking_columns(1e-3, duration=1.0))
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with rundir.holding(tmp_path / "r"):
        runs, skipped = load_runs(tmp_path, salvage=True)
    assert not runs and [s.reason for s in skipped] == ["running"]
    assert f"pid {os.getpid()} on " in skipped[0].detail


@pytest.mark.parametrize("over", ["logged records", "every step"])
def test_the_band_claim_quotes_the_summary_only_where_it_is_over_every_step(tmp_path, over):
    metrics = {"over": over, "max_abs_error_after_t_max": [1e-4, 1e-4, 2e-3]}
    write_run(tmp_path / "a", ["scenario=paper_q055"], tracking_columns(1e-3), metrics=metrics)
    runs, _ = load_runs(tmp_path)
    band = next(c for c in claims([analyse(r) for r in runs], BAND) if c.claim.startswith("Steady error band"))
    assert ("rad (every step: 2.00e-03)" in band.ours) == (over == "every step")
