"""The DVC pipeline of pipelines/dvc.yaml end to end, on a short horizon in a temporary copy of the repository.

The copy has no git (``core.no_scm`` in .dvc/config.local) and no DVC remote: ``dvc repro`` runs offline.
The simulations run the installed package; they compose ``conf/`` of the copy (``--config-path``).
"""

from __future__ import annotations

import csv
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from vafts_cosim.analysis.pipeline import compose_run, load_params
from vafts_cosim.analysis.runs import config_sha256, load_runs, resolved_dict
from vafts_cosim.config.compose import load_config
from vafts_cosim.experiments.sweep import parse_axis
from vafts_cosim.results import LANES_DIR, SWEEP_TABLE

#: processes, real time or a long simulation: the slow tier (make test-all)
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
COPIED = (
    "conf",
    "vafts_cosim",
    "docs/model.md",
    "pipelines/dvc.yaml",
    "pipelines/params.yaml",
    "pipelines/.gitignore",
    ".dvc/config",
    ".dvc/.gitignore",
    ".dvcignore",
)
#: horizons of the short variant [s]: the collision needs its first contact (at 0.64 s), the emulated robot's
#: analysis the time after 5 s
SHORT = {"paper": 0.3, "collision": 1.0, "real_robot": 6.0}
#: swept keys whose every value the short variant keeps: the pair a claim compares (and two steps of the step
#: series); every other swept key keeps its first value, and the collision runs the coarsest step
KEEP_ALL = ("controller", "outer_loop")
#: modules each stage's command imports (tests of the declared code dependencies)
STAGE_MODULES = {
    "specs": ("vafts_cosim.analysis.pipeline",),
    "sim": (
        "vafts_cosim.app",
        "vafts_cosim.run",
        "vafts_cosim.settling",
        "vafts_cosim.experiments.fixed_time.experiment",
        "vafts_cosim.experiments.sweep",
    ),
    "report": ("vafts_cosim.analysis.report",),
    "long_horizon": ("vafts_cosim.experiments.long_horizon",),
    "tune_aftsmc": ("vafts_cosim.app", "vafts_cosim.experiments.tune"),
    "tune_smc": ("vafts_cosim.app", "vafts_cosim.experiments.tune"),
}
#: the sampled box of the short fixed-time runs: near the reference start, at rest
NARROW = (
    "experiment.sampler.position=[[0.80,0.82],[0.80,0.82],[0.0,0.02]] "
    "experiment.sampler.velocity=[[0.0,0.0],[0.0,0.0],[0.0,0.0]]"
)
RAN = re.compile(r"Running stage 'pipelines/dvc.yaml:([^']+)'")


def _copy_repo(dst: Path) -> None:
    """The files the pipeline reads, with the run horizons shortened in params.yaml."""
    for rel in COPIED:
        src, out = ROOT / rel, dst / rel
        out.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, out, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(src, out)
    (dst / ".dvc" / "config.local").write_text("[core]\n    no_scm = true\n")
    params = load_params(dst / "pipelines" / "params.yaml")
    for name, overrides in params["runs"].items():
        horizon = next((v for k, v in SHORT.items() if f"scenario={k}" in overrides), SHORT["paper"])
        params["runs"][name] = re.sub(r"sim\.duration=\S+", f"sim.duration={horizon}", overrides)
    for name, overrides in params["runs"].items():
        if "experiment=" in overrides:  # two samples (two trials) of a narrow box that settle at once
            small = re.sub(r"experiment\.samples=\S+", "experiment.samples=2", overrides)
            small = re.sub(r"experiment\.search\.trials=\S+", "experiment.search.trials=2", small)
            params["runs"][name] = f"{small} {NARROW}"
    for name, overrides in params["sweeps"].items():
        horizon = next((v for k, v in SHORT.items() if f"scenario={k}" in overrides), SHORT["paper"])
        short = []
        for o in shlex.split(re.sub(r"sim\.duration=\S+", f"sim.duration={horizon}", overrides)):
            key, _, values = o.partition("=")
            if key == "sim.step" and "scenario=collision" in overrides:
                values = "4.0e-05,2.0e-05" if "," in values else "4.0e-05"
            elif key not in KEEP_ALL and not key.startswith("experiment"):  # an ensemble sweep's axes: every lane
                values = values.split(",")[0]
            short.append(shlex.quote(f"{key}={values}"))
        params["sweeps"][name] = " ".join(short)
    # the experiments: one short long run per kind, two trials of the gain search on short cases
    params["experiments"] = {
        "long_horizon": "--duration 1 --starts 0.55 --steps 4e-5 --remedies sigma",
        "tune": f"experiment.search.trials=2 experiment.search.batch=2 experiment.tune.duration={SHORT['real_robot']} "
        f"experiment.tune.check_duration={SHORT['real_robot'] + 0.5}",
    }
    (dst / "pipelines" / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


def dvc(repo: Path, *args: str) -> str:
    """Output of ``dvc ARGS`` in ``repo`` with this venv's tools on PATH; fails the test on an error."""
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    res = subprocess.run([str(BIN / "dvc"), *args], cwd=repo, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    return res.stdout + res.stderr


@pytest.fixture(scope="module")
def repo(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    """A copy of the repository after its first ``dvc repro``, and that run's output."""
    root = tmp_path_factory.mktemp("repo")
    _copy_repo(root)
    return root, dvc(root, "repro", "pipelines/dvc.yaml")


def _names(root: Path, kind: str = "runs") -> list[str]:
    return list(load_params(root / "pipelines" / "params.yaml")[kind])


def _logged(root: Path) -> list[str]:
    """The runs of params.yaml that log (run.mcap): every run but the experiment=fixed_time ones."""
    params = load_params(root / "pipelines" / "params.yaml")["runs"]
    return [n for n in params if "experiment=" not in params[n]]


@pytest.mark.slow
def test_first_repro_runs_every_stage_and_writes_the_report(repo):
    root, out = repo
    sweeps = _names(root, "sweeps")
    assert set(RAN.findall(out)) == {
        "specs",
        "report",
        *(f"sim@{n}" for n in _names(root)),
        *(f"sweep@{n}" for n in sweeps),
        "long_horizon",
        "tune_aftsmc",
        "tune_smc",
    }
    for name in ("tune_aftsmc_real_robot.md", "aftsmc_real_robot.yaml", "aftsmc_real_robot_remedy.yaml"):
        assert (root / "reports" / "tune" / name).stat().st_size > 0
    for name in ("REPORT.md", "table1.md", "table1.csv", "table1.tex", "collision.md", "metrics.csv"):
        assert (root / "reports" / name).stat().st_size > 0
    for name in ("table1_real_robot.md", "real_robot_sensitivity.csv", "figures/real_robot_sensitivity.png"):
        assert (root / "reports" / name).stat().st_size > 0
    assert len(list((root / "reports" / "figures").glob("*.png"))) >= 8 * 4 + 4
    runs, skipped = load_runs(root / "pipelines" / "runs")
    specs = {n: yaml.safe_load((root / "pipelines" / "specs" / f"{n}.yaml").read_text()) for n in sweeps}
    lanes = {  # the ensemble sweeps' jobs: their lane tables (every lane recorded)
        (n, i): pd.read_csv(root / "pipelines" / "runs" / n / str(i) / SWEEP_TABLE)
        for n, s in specs.items()
        for i, job in enumerate(s["jobs"])
        if job["config"].get("experiment")
    }
    jobs = sum(len(s["jobs"]) for s in specs.values()) - len(lanes) + sum(len(t) for t in lanes.values())
    assert not skipped and len(runs) == len(_logged(root)) + jobs
    for run in runs:
        if run.sweep_member and run.directory.parent.name == LANES_DIR:
            job, i = run.directory.parent.parent, int(run.directory.name)
            spec = specs[job.parent.name]["jobs"][int(job.name)]
            # the lane's single run: the job's command but its experiment, with the lane's values of its table
            table = lanes[(job.parent.name, int(job.name))]
            own = [o for o in shlex.split(spec["command"])[1:] if not o.startswith("experiment")]
            keys = table.columns[: list(table.columns).index("status")]
            single = compose_run(root / "conf", [*own, *(f"{k}={table.at[i, k]}" for k in keys)])
            assert config_sha256(resolved_dict(single)) == run.config_sha256, run.directory
            continue
        if run.sweep_member:
            spec = specs[run.directory.parent.name]["jobs"][int(run.directory.name)]
        else:
            spec = yaml.safe_load((root / "pipelines" / "specs" / f"{run.directory.name}.yaml").read_text())
        # the app logged the very config the specs stage composed
        assert spec["config_sha256"] == run.config_sha256, run.directory
    report = (root / "reports" / "REPORT.md").read_text()
    for label in ("AFTSMC continuous", "AFTSMC printed", "SMC", "AFTSMC continuous, search"):
        assert f"### {label}\n" in report
    # the step series and the robustness counts of the collision claims
    assert "| metric | outer loop | h = 4e-05 s | h = 2e-05 s | converged from | last two changes |" in report
    # with the fixed-T series' case (the short sweep keeps its first plant sub-step count) and the four wall cases
    # (the ensemble sweeps keep their axes whole): seven cases
    assert "at least x2 longer in 7 of 7 cases" in report and "Reported step h = " in report
    assert "### Plant-step convergence at a fixed controller period T = 4e-05 s" in report
    assert "| Bounded over long horizons |" in report and "![long horizons](figures/long_horizon.png)" in report


@pytest.mark.slow
def test_second_repro_runs_nothing(repo):
    root, _ = repo
    logs = sorted((root / "pipelines" / "runs").glob("*/run.mcap"))
    before = [p.stat().st_mtime_ns for p in logs]
    out = dvc(root, "repro", "pipelines/dvc.yaml")
    assert RAN.findall(out) == []
    assert "Data and pipelines are up to date" in out
    assert [p.stat().st_mtime_ns for p in logs] == before


@pytest.mark.slow
def test_a_rerun_elsewhere_reproduces_the_lock_and_reports_byte_for_byte(repo, tmp_path):
    """A clean copy at another path (no DVC cache, no runs) reruns everything into the same files."""
    root, _ = repo
    other = tmp_path / "elsewhere"
    shutil.copytree(root, other, ignore=shutil.ignore_patterns("cache", "runs", "tmp"))
    dvc(other, "repro", "pipelines/dvc.yaml")
    assert (other / "pipelines" / "dvc.lock").read_text() == (root / "pipelines" / "dvc.lock").read_text()
    for path in sorted((root / "reports").rglob("*")):
        if path.is_file():
            assert (other / path.relative_to(root)).read_bytes() == path.read_bytes(), path.name


@pytest.mark.slow
def test_table1_is_dvc_metrics_and_the_error_curves_dvc_plots(repo):
    root, _ = repo
    metrics = dvc(root, "metrics", "show", "--json")
    shown = json.loads(metrics[metrics.index("{") :])
    values = next(iter(shown.values()))["data"]["reports/table1.json"]["data"]
    table = json.loads((root / "reports" / "table1.json").read_text())
    shown_numbers = {run: {k: v for k, v in row.items() if v is not None} for run, row in table.items()}
    assert values == shown_numbers  # DVC leaves out null (here: the errors after T_max, past the short horizon)
    with open(root / "reports" / "table1.csv", newline="") as f:
        rows = {row["run"] for row in csv.DictReader(f)}
    assert rows and set(table) == rows  # Table 1's rows, by run name
    assert {"joint3_max_abs_error", "all_mean_abs_error_after_t_max", "t_max"} <= set(table["paper_q055_aftsmc"])
    out = dvc(root, "plots", "show", "--json")
    assert "reports/error_curves/paper_q055_smc.csv" in out


@pytest.mark.slow
def test_an_smc_gain_reruns_only_the_smc_runs(repo):
    root, _ = repo
    gains = root / "conf" / "gains" / "smc" / "baseline.yaml"
    gains.write_text(re.sub(r"(?m)^kd: .*$", "kd: [0.06, 0.06, 0.06]", gains.read_text()))
    # DVC sees the gain as a changed parameter of conf/ (dvc params diff shows it against the last commit)
    status = dvc(root, "status", "pipelines/dvc.yaml")
    assert "conf/gains/smc/baseline.yaml" in status and "kd" in status
    out = dvc(root, "repro", "pipelines/dvc.yaml")
    params = load_params(root / "pipelines" / "params.yaml")["runs"]
    # the emulated robot's SMC runs at 1 kHz with conf/gains/smc/hardware_1khz.yaml: it does not rerun; the
    # SMC's fixed-time experiment does
    smc = {
        f"sim@{n}"
        for n in _names(root)
        if "controller=smc" in params[n] and ("scenario=paper" in params[n] or "experiment=" in params[n])
    }
    assert len(smc) == 4
    assert set(RAN.findall(out)) == {"specs", "report", *smc}
    # the reruns composed the copy's conf/ (vafts-sim --config-path), not the installed package's
    runs, _ = load_runs(root / "pipelines" / "runs")
    assert {tuple(r.config.controller.smc.kd) for r in runs if r.law == "smc" and not r.emulation} == {(0.06,) * 3}


def test_dvc_params_list_every_conf_file_the_runs_compose():
    from hydra import compose, initialize_config_dir

    from vafts_cosim.analysis.pipeline import run_overrides

    params = load_params(ROOT / "pipelines" / "params.yaml")
    used = {"conf/config.yaml"}
    for name in params["runs"]:
        with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
            cfg = compose("config", overrides=run_overrides(params, name), return_hydra_config=True)
        used |= {
            f"conf/{group.split('@')[0]}/{choice}.yaml"
            for group, choice in cfg.hydra.runtime.choices.items()
            if choice is not None and not group.startswith("hydra/")
        }
    stage = yaml.safe_load((ROOT / "pipelines" / "dvc.yaml").read_text())["stages"]["specs"]
    listed = {next(iter(p)) for p in stage["params"] if isinstance(p, dict)}
    assert used <= listed and all((ROOT / f).is_file() for f in used)


def _declared(stage: dict) -> list[str]:
    body = stage.get("do", stage)
    return [d for d in body["deps"] if "${" not in d]


@pytest.mark.parametrize("stage", sorted(STAGE_MODULES))
def test_stage_dependencies_cover_the_code_it_imports(stage):
    deps = _declared(yaml.safe_load((ROOT / "pipelines" / "dvc.yaml").read_text())["stages"][stage])
    probe = (
        "import importlib, sys\n"
        f"for m in {STAGE_MODULES[stage]!r}: importlib.import_module(m)\n"
        "print('\\n'.join(sorted(getattr(m, '__file__', None) or '' for n, m in sys.modules.items() "
        "if n.startswith('vafts_cosim'))))"
    )
    files = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    for f in filter(None, files.splitlines()):
        rel = Path(f).resolve().relative_to(ROOT).as_posix()
        assert any(rel == d or rel.startswith(d.rstrip("/") + "/") for d in deps), f"{stage} imports {rel}, not a dep"


def test_params_run_every_paper_scenario():
    params = load_params(ROOT / "pipelines" / "params.yaml")
    assert "engine=native" in params["common"].split()
    runs = {tuple(sorted(o.split())) for o in params["runs"].values()}
    for q in ("050", "055", "065"):
        for law in ("aftsmc", "smc"):
            assert any(
                f"scenario=paper_q{q}" in r and f"controller={law}" in r and "sim.duration=10.0" in r for r in runs
            )
    # the paper's gains only below their stability limit (docs/model.md, Step size)
    paper = [r for r in runs if any(o.startswith("scenario=paper") for o in r)]
    assert len(paper) == 6 and all("sim.step=2.0e-05" in r for r in paper)
    sweeps = {n: shlex.split(o) for n, o in params["sweeps"].items() if "scenario=collision" in o.split()}
    assert all("outer_loop=vac,fixed_admittance" in o for o in sweeps.values())
    assert "sim.step=4.0e-05,2.0e-05,1.0e-05,5.0e-06" in sweeps["collision_step"]
    # the wall cases: stiffness +-10 %, damping +-50 % of the scenario's, the axes of ensemble sweeps
    wall = load_config(["scenario=collision"]).scenario.contact
    for key, scale in (("stiffness", 0.1), ("damping", 0.5)):
        (axes,) = (
            yaml.safe_load(o.partition("=")[2]) for o in sweeps[f"collision_{key}"] if o.startswith("experiment.axes=")
        )
        assert [parse_axis(a) for a in axes] == [
            (f"scenario.contact.{key}", [wall[key] * (1 - scale), wall[key] * (1 + scale)])
        ]
    for law in ("aftsmc", "smc"):
        assert any("scenario=real_robot" in r and f"controller={law}" in r and "sim.duration=20.0" in r for r in runs)
