"""``experiment=tune``: the gains of the emulated robot, searched on its sensed loop (docs/model.md D33).

``vafts-sim experiment=tune controller=aftsmc|smc`` searches the law's gains (``experiment.tune.space``; for the
AFTSMC also the bound of its projection, D32) with Optuna (``experiment.search``: TPE or CMA-ES, seeded) on
``scenario=real_robot``: the device's sensing, friction, end stops, mismatch, 1 kHz hold and torque limits. Optuna
asks ``search.batch`` trials at a time; the batch's trials x cases (mismatch seed x friction level) are the lanes of
one ensemble call (vafts_cosim.engines.ensemble), and each trial is told the mean :func:`objective` of its cases.
The best trial and the configured gains are then run on the tuning and the held-out seeds, also as lanes. The run
directory gets the result table, every trial, the gains file it proposes and summary.json.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from omegaconf import DictConfig, OmegaConf, open_dict

from vafts_cosim import console
from vafts_cosim.config.validate import validate
from vafts_cosim.engines.ensemble import MetricSpec, Options, lane_config, run_config, run_lanes
from vafts_cosim.engines.simd import choose_width, width_label
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.search import make_study, run_batches
from vafts_cosim.rundir import holding

#: the laws the tuner searches (controller.law)
LAWS = ("aftsmc", "smc")
#: the result table and every trial, in the run directory
TABLE, TRIALS = "tune.md", "trials.csv"
#: the lane columns of a case
SEED, FRICTION = "controller.model.mismatch.seed", "plant.friction.scale"


@dataclass(frozen=True)
class CaseScore:
    """One case's measures after the settling time: max |e3|, saturated fraction, tau3 variation per second."""

    status: str
    error3: float  # rad
    saturated: float  # fraction of records with some |tau_j| at its limit
    variation: float  # N.m/s

    @classmethod
    def of(cls, r: pd.Series) -> CaseScore:
        """The measures of a lane's result row (vafts_cosim.engines.ensemble.run_lanes, ``after`` = settle)."""
        return cls(
            str(r["status"]),
            float(r["max_abs_error_after_3"]),
            float(r["at_limit_fraction_after"]),
            float(r["tv_tau_after_per_s_3"]),
        )


def objective(cases: Sequence[CaseScore], tc: DictConfig) -> float:
    """J = mean over cases of max|e3| + w_s saturated + w_v variation, plus the infeasibility and divergence costs.

    A diverged case scores ``diverged_cost``; a mean saturated fraction above ``max_saturated`` adds
    ``infeasible_cost`` times the excess (docs/model.md D33).
    """
    per = [
        float(tc.diverged_cost)
        if c.status != "ok"
        else c.error3 + float(tc.saturation_weight) * c.saturated + float(tc.variation_weight) * c.variation
        for c in cases
    ]
    excess = max(0.0, float(np.mean([c.saturated for c in cases])) - float(tc.max_saturated))
    return float(np.mean(per)) + float(tc.infeasible_cost) * excess


def law_of(cfg: DictConfig) -> str:
    """The law the config's controller runs, one the tuner searches (one-line ConfigError otherwise)."""
    law = cfg.controller.law.name
    if law not in LAWS:
        raise ConfigError(f"experiment=tune searches controller={' or '.join(LAWS)}, not controller.law={law}")
    return law


def gain_keys(cfg: DictConfig, law: str, tc: DictConfig, name: str) -> list[tuple[str, float]]:
    """The config keys (and factors) a searched ``name`` sets: ``surface``, a gain of the law, or a remedy key."""
    if name == "surface":
        return [(f"controller.{law}.{k}", float(f)) for k, f in (tc.surface.get(law) or {}).items()]
    if name in cfg.controller[law]:
        return [(f"controller.{law}.{name}", 1.0)]
    if law == "aftsmc" and name in cfg.controller.remedy and name != "kind":
        return [(f"controller.remedy.{name}", 1.0)]
    return []


def point_columns(cfg: DictConfig, law: str, tc: DictConfig, point: Mapping[str, float]) -> dict[str, float]:
    """The lane columns of a point of the space (a vector gain: one value on every joint)."""
    out: dict[str, float] = {}
    for name, value in point.items():
        for key, factor in gain_keys(cfg, law, tc, name):
            node = OmegaConf.select(cfg, key)
            size = len(node) if OmegaConf.is_list(node) else 0
            out |= {f"{key}[{i}]": factor * value for i in range(size)} if size else {key: factor * value}
    return out


def check_tune(cfg: DictConfig) -> str:
    """The law to tune, or a one-line ConfigError naming the key of a config that cannot run, before anything runs."""
    validate(cfg)
    law, tc = law_of(cfg), cfg.experiment.tune
    space = tc.space[law]
    if not space:
        raise ConfigError(f"experiment.tune.space.{law} is empty: name at least one gain to search")
    for name, bounds in space.items():
        key = f"experiment.tune.space.{law}.{name}"
        if not gain_keys(cfg, law, tc, name):
            gains = cfg.controller[law]
            valid = ["surface", *(k for k in gains if isinstance(gains[k], float) or OmegaConf.is_list(gains[k]))]
            valid += [k for k in cfg.controller.remedy if k != "kind"] if law == "aftsmc" else []
            raise ConfigError(f"{key}: not a gain of controller.{law} (valid: {', '.join(map(str, valid))})")
        if len(bounds) != 2 or not 0 < bounds[0] < bounds[1]:
            raise ConfigError(f"{key} = {list(bounds)}: must be [low, high] with 0 < low < high (a log scale)")
    for k in ("seeds", "held_out_seeds", "frictions"):
        if not tc[k]:
            raise ConfigError(f"experiment.tune.{k} is empty")
    if not tc.settle < min(tc.duration, tc.check_duration):
        raise ConfigError(f"experiment.tune.settle = {tc.settle} must be < duration and check_duration")
    return law


def search_config(cfg: DictConfig, law: str, tc: DictConfig, *, robust: bool = True) -> DictConfig:
    """The run every lane varies: the config's for ``duration``; searched (``robust``), the AFTSMC with the search's
    robust adaptive law (``experiment.tune.remedy``), else with the configured one."""
    c = run_config(cfg)
    with open_dict(c):
        c.sim.duration = float(tc.duration)
        if law == "aftsmc" and robust:
            c.controller.remedy.kind = tc.remedy.name
    return c


def cases(seeds: Sequence[int], tc: DictConfig) -> list[dict[str, float]]:
    """The lane columns of every (mismatch seed, friction level) case."""
    return [{SEED: int(s), FRICTION: float(f)} for s in seeds for f in tc.frictions]


def run_cases(cfg: DictConfig, rows: list[dict[str, float]], run: Any) -> list[CaseScore]:
    """Every row as a lane of one ensemble call (``run``: :func:`lane_runner`), scored after ``settle``."""
    table = run(cfg, pd.DataFrame(rows))
    return [CaseScore.of(r) for _, r in table.iterrows()]


def lane_runner(tc: DictConfig, options: Options, progress: Any) -> Callable[[DictConfig, pd.DataFrame], pd.DataFrame]:
    """One ensemble call of a lane table, measured after ``settle``, counted in ``progress``."""

    def run(cfg: DictConfig, lanes: pd.DataFrame) -> pd.DataFrame:
        progress.total += len(lanes)
        spec = MetricSpec(after=float(tc.settle))
        return run_lanes(cfg, lanes, metrics=spec, progress=progress.update, options=options)

    return run


def search(cfg: DictConfig, law: str, run: Any, trials: list[dict[str, Any]]) -> tuple[dict[str, float], float]:
    """The best point of the search and its objective; ``trials`` gets every trial (its point and J) as it is told."""
    x = cfg.experiment
    tc, s = x.tune, x.search
    study = make_study(s.sampler.name, int(s.seed), "minimize", startup=s.startup)
    import optuna  # the search extra (make_study imported it)

    log_uniform = optuna.distributions.LogUniformDistribution
    space = {k: log_uniform(float(lo), float(hi)) for k, (lo, hi) in tc.space[law].items()}
    base, each = search_config(cfg, law, tc), cases(tc.seeds, tc)

    def batch(points: list[dict[str, float]]) -> list[float]:
        rows = [point_columns(base, law, tc, p) | c for p in points for c in each]
        scores = run_cases(base, rows, run)
        values = [objective(scores[i * len(each) : (i + 1) * len(each)], tc) for i in range(len(points))]
        first = len(trials)
        trials.extend(
            {"trial": first + i, **p, "objective": v} for i, (p, v) in enumerate(zip(points, values, strict=True))
        )
        return values

    run_batches(study, space, int(s.trials), int(s.batch), batch)
    return dict(study.best_params), float(study.best_value)


def summary_row(name: str, scores: Sequence[CaseScore], tc: DictConfig) -> str:
    """A markdown row: objective, worst and mean max|e3|, mean saturated fraction, mean variation, diverged."""
    ok = [c for c in scores if c.status == "ok"]
    worst = max((c.error3 for c in ok), default=math.nan)
    mean_e = float(np.mean([c.error3 for c in ok])) if ok else math.nan
    sat = float(np.mean([c.saturated for c in scores]))
    var = float(np.mean([c.variation for c in ok])) if ok else math.nan
    feasible = "yes" if sat <= float(tc.max_saturated) and len(ok) == len(scores) else "no"
    return (
        f"| {name} | {objective(scores, tc):.4g} | {worst:.3e} | {mean_e:.3e} | {100 * sat:.2f} % | {var:.3g} "
        f"| {len(scores) - len(ok)} | {feasible} |"
    )


HEADER = (
    "| gains | objective J | worst max\\|e3\\| after settle [rad] | mean max\\|e3\\| [rad] | time at the torque "
    "limit | tau3 variation [N.m/s] | diverged | feasible (<= 1 % at the limit) |\n|---|---|---|---|---|---|---|---|"
)


def check_rows(cfg: DictConfig, law: str, point: dict[str, float], run: Any) -> list[str]:
    """The table rows of the configured (exact-state) gains and of ``point`` on the tuning and the held-out seeds
    (two ensemble calls: the exact-state gains keep the configured adaptive law), and of ``point`` on the held-out
    seeds for ``check_duration``."""
    tc = cfg.experiment.tune
    exact = search_config(cfg, law, tc, robust=False)
    tuned, cols = search_config(cfg, law, tc), point_columns(exact, law, tc, point)
    tuning, held = cases(tc.seeds, tc), cases(tc.held_out_seeds, tc)
    a = run_cases(exact, tuning + held, run)
    short, long = ({"sim.duration": float(tc[k])} for k in ("duration", "check_duration"))
    b = run_cases(tuned, [cols | c | short for c in tuning + held] + [cols | c | long for c in held], run)
    n, m = len(tuning), len(held)
    name = "exact-state gains on the sensed loop"
    return [
        summary_row(f"{name}, tuning seeds", a[:n], tc),
        summary_row("tuned, tuning seeds", b[:n], tc),
        summary_row(f"{name}, held-out seeds", a[n:], tc),
        summary_row("tuned, held-out seeds", b[n : n + m], tc),
        summary_row(f"tuned, held-out seeds, {float(tc.check_duration):g} s", b[n + m :], tc),
    ]


def gains_yaml(cfg: DictConfig, law: str, point: dict[str, float], command: str, best: float) -> str:
    """The gains file of the best point, headed by the command that found it (no wall time: reproducible)."""
    tc = cfg.experiment.tune
    base = search_config(cfg, law, tc)
    tuned = lane_config(base, point_columns(base, law, tc, point))
    remedy = f"; with remedy={tc.remedy.name} (conf/remedy/real_robot.yaml)" if law == "aftsmc" else ""
    head = (
        f"# {law} gains of the emulated robot's sensed loop (scenario=real_robot_tuned), found by\n#   {command}\n"
        f"# (docs/model.md D33: {cfg.experiment.search.sampler.name} on conf/experiment/tune.yaml, objective "
        f"{best:.4g}{remedy})\n"
    )
    return head + OmegaConf.to_yaml(tuned.controller[law])


def remedy_yaml(cfg: DictConfig, point: dict[str, float], command: str) -> str:
    """The remedy file (conf/remedy/real_robot.yaml) of the AFTSMC's best point: its law and searched keys."""
    tc = cfg.experiment.tune
    keys = {
        name: point[name] for name in point if gain_keys(cfg, "aftsmc", tc, name)[0][0].startswith("controller.remedy.")
    }
    lines = "".join(f"{k}: {v!r}\n" for k, v in keys.items())
    return (
        "# @package controller.remedy\n"
        f"# the AFTSMC's robust adaptive law on the emulated robot's sensed loop (docs/model.md D32, D33), found by\n"
        f"#   {command}\n"
        f"defaults:\n  - none\n  - _self_\n\nkind: {tc.remedy.name}\n{lines}"
    )


def command_of(law: str, overrides: Sequence[str]) -> str:
    """The command that reproduces the search: its overrides without those of where it writes and logs."""
    kept = [o for o in overrides if not o.startswith(("hydra.", "experiment.tune.report", "log.", "controller="))]
    return " ".join(["vafts-sim experiment=tune", f"controller={law}", *(o for o in kept if o != "experiment=tune")])


def run_tune(cfg: DictConfig, out_dir: Path, *, overrides: Sequence[str] = (), quiet: bool = False) -> dict[str, Any]:
    """Search, check and write (the run directory and ``experiment.tune.report``); returns the summary."""
    law = check_tune(cfg)
    with holding(out_dir):
        out_dir.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        x, options = cfg.experiment, Options.of(cfg)
        summary: dict[str, Any] = {
            "status": "interrupted",
            "message": "interrupted; the trials told so far are in trials.csv",
            "kind": "tune",
            "experiment": str(x.name),
            "controller": law,
            "cases": len(cases(x.tune.seeds, x.tune)),
            "lane_width": choose_width(options.width),
        }
        progress = console.progress(
            0, "lane", "tune", delay=float(cfg.log.progress_after), every=float(cfg.log.progress_every), disable=quiet
        )
        trials: list[dict[str, Any]] = []
        try:
            with progress:
                run = lane_runner(x.tune, options, progress)
                point, best = search(cfg, law, run, trials)
                rows = check_rows(cfg, law, point, run)
        except KeyboardInterrupt:
            pd.DataFrame(trials).to_csv(out_dir / TRIALS, index=False)
            write_summary(cfg, summary | {"trials": len(trials), "wall_time_s": time.perf_counter() - start}, out_dir)
            raise
        files = write_results(cfg, law, point, best, trials, rows, command_of(law, overrides), out_dir)
        summary |= {"status": "ok", "message": f"{len(trials)} trials", "trials": len(trials), "best_value": best}
        summary |= {"best_point": point, "files": files, "wall_time_s": time.perf_counter() - start}
        write_summary(cfg, summary, out_dir)
        return summary | {"table": (out_dir / TABLE).read_text()}


def write_summary(cfg: DictConfig, summary: dict[str, Any], out_dir: Path) -> None:
    """summary.json with the run's metadata (no wall-clock fields under ``log.reproducible``)."""
    from vafts_cosim.run import recorded, run_metadata

    summary = summary | {"run": run_metadata(cfg, ())}
    (out_dir / "summary.json").write_text(json.dumps(recorded(cfg, summary), indent=2, default=float) + "\n")


def write_results(
    cfg: DictConfig,
    law: str,
    point: dict[str, float],
    best: float,
    trials: list[dict[str, Any]],
    rows: list[str],
    command: str,
    out_dir: Path,
) -> list[str]:
    """tune.md, trials.csv and the gains (and remedy) files in ``out_dir``, and the table and gains files in
    ``experiment.tune.report`` (as ``tune_<law>_real_robot.md``, ...); returns the names written in ``out_dir``."""
    x = cfg.experiment
    tc, s = x.tune, x.search
    table = (
        f"### {law}: {len(trials)} trials ({s.sampler.name}, batches of {int(s.batch)} on the ensemble)\n\n"
        f"Cases: mismatch seeds {list(tc.seeds)} (held out: {list(tc.held_out_seeds)}) x friction "
        f"{list(tc.frictions)}, {float(tc.duration):g} s each, scored after {float(tc.settle):g} s. Best point: "
        f"{point}\n\n" + HEADER + "\n" + "\n".join(rows) + "\n"
    )
    files = {TABLE: table, f"{law}_real_robot.yaml": gains_yaml(cfg, law, point, command, best)}
    if law == "aftsmc":
        files["aftsmc_real_robot_remedy.yaml"] = remedy_yaml(cfg, point, command)
    for name, text in files.items():
        (out_dir / name).write_text(text)
    pd.DataFrame(trials).to_csv(out_dir / TRIALS, index=False)
    if tc.report is not None:
        report = Path(str(tc.report))
        report.mkdir(parents=True, exist_ok=True)
        for name, text in files.items():
            (report / (f"tune_{law}_real_robot.md" if name == TABLE else name)).write_text(text)
    return [*files, TRIALS]


def result_line(summary: dict[str, Any], out_dir: Path) -> str:
    """One line: the law, the trials and cases, the lane width, the elapsed time, the best J and the table."""
    return (
        f"[{summary['status']}] tune {summary['controller']}: {summary['trials']} trials x {summary['cases']} cases "
        f"({width_label(summary['lane_width'])}) in {summary['wall_time_s']:.0f} s (budget: 15 min per law); "
        f"best J {summary['best_value']:.4g} -> {out_dir / TABLE}"
    )
