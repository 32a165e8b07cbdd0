"""``experiment=fixed_time``: classify sampled initial states against the fixed-time bound T_max.

Each sample is classified before and during its run (docs/fixed-time.md, docs/model.md D29):

- ``model_invalid``: a leading principal minor of M(q(0)) is <= ``sim.minor_tol`` (no run), or the
  run leaves the region where M(q) is positive definite at every step tried;
- ``settled``: at ``sim.step`` the run reaches the horizon T_max + ``after_t_max`` without a
  violation and max_j |e_j| is inside the band from its settling time on;
- ``step_unstable``: it does not settle at ``sim.step`` (diverges, or ends outside the band) but does at
  ``sim.step / 2^i`` for some i <= ``halvings`` (the row gives that step), or it diverges at every
  step tried (no settling time);
- ``not_settled_by_horizon``: it completes at every step tried but is outside the band at the horizon.

A settled sample whose settling time exceeds T_max, and every ``not_settled_by_horizon`` one, is a
counterexample to "settling time <= T_max for every initial state in the valid region".
"""

from __future__ import annotations

import copy
import functools
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pandas as pd
from omegaconf import DictConfig

from vafts_cosim import console
from vafts_cosim.config.validate import validate
from vafts_cosim.engines.ensemble import LaneQueue, MetricSpec, Options, Structure, prepare, run_config
from vafts_cosim.engines.ensemble import Plan as EnsemblePlan
from vafts_cosim.engines.simd import choose_width, width_label
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.fixed_time.sampler import COORDINATES, initial_states, to_states
from vafts_cosim.experiments.search import make_study, run_batches
from vafts_cosim.graph.names import elements
from vafts_cosim.models.omni import leading_minors, mass_matrix
from vafts_cosim.models.reference import REFERENCE_PARAMS, joint_reference
from vafts_cosim.paper import PAPER_BAND
from vafts_cosim.results import CLASSES, TABLE
from vafts_cosim.rundir import holding

STATE_COLUMNS = ("q1", "q2", "q3", "qd1", "qd2", "qd3")
#: the lane-table columns of a sample's initial state (vafts_cosim.engines.ensemble), in STATE_COLUMNS' order
STATE_KEYS = tuple(f"scenario.{k}[{i}]" for k in ("q0", "qd0") for i in range(3))
#: the plant's invariant whose violation makes a sample model_invalid (docs/model.md D18)
MINORS = "min_plant.minors"


@dataclass(frozen=True)
class Plan:
    """What every sample of an experiment shares: the loop's config, band, horizon, step ladder, ensemble."""

    cfg: DictConfig  # the single run every sample varies (vafts_cosim.engines.ensemble.run_config)
    band: float
    t_max: float
    step: float
    halvings: int
    horizon: float
    convergence: int  # samples with an index below it are checked at half their step
    options: Options

    def n_steps(self, step: float) -> int:
        """Communication steps to the horizon at ``step``."""
        return round(self.horizon / step)

    @property
    def smallest_step(self) -> float:
        """The last step of the rerun ladder, ``step / 2^halvings``."""
        return self.step / 2**self.halvings


def check_loop(cfg: DictConfig) -> None:
    """The config's graph must be the closed loop the experiment classifies: native blocks (the ensemble's),
    a ``controller`` with its error and torque command and a ``plant`` with its leading minors of M."""
    graph = Structure.of(run_config(cfg)).graph
    names = [b.name for b in graph.blocks]
    plant = graph.blocks[names.index("plant")].spec if "plant" in names else None
    ok = elements("controller.error", graph.signals) and graph.roles().get("torque_command")
    if not ok or plant is None or "minors" not in [i.name for i in plant.invariants]:
        raise ConfigError(
            "experiment=fixed_time needs a graph with blocks `plant` and `controller` (controller.error, its "
            f"torque command, the plant's minors of M); graph {graph.name} has {', '.join(names)}"
        )


def check_experiment(cfg: DictConfig) -> None:
    """Raise :class:`ConfigError` (one line) for an experiment config that cannot run, before anything runs.

    The schema's ranges (``vafts_cosim.config.validate``), the sampled box (three [low, high] pairs) and
    the graph (:func:`check_loop`).
    """
    validate(cfg)
    try:
        initial_states(cfg.experiment)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    check_loop(cfg)


def make_plan(cfg: DictConfig, t_max: float) -> Plan:
    """The :class:`Plan` of a config with an ``experiment`` (checked by :func:`check_experiment`)."""
    x = cfg.experiment
    return Plan(
        cfg=run_config(cfg),
        band=PAPER_BAND,
        t_max=t_max,
        step=float(cfg.sim.step),
        halvings=int(x.halvings),
        horizon=t_max + float(x.after_t_max),
        convergence=int(x.convergence),
        options=Options.of(cfg),
    )


@dataclass(frozen=True)
class Run:
    """One run of one sample, from its lane of the ensemble: step, horizon, how it ended, its metrics."""

    step: float
    n_steps: int
    status: str
    message: str
    stopped_by: str
    steps: int
    last_outside: float
    max_error_after: float
    peak_torque: float
    min_minors: tuple[float, ...]

    @classmethod
    def of(cls, r: pd.Series, n_steps: int) -> Run:
        """The run of lane row ``r`` (vafts_cosim.engines.ensemble.run_lanes) with ``n_steps`` to the horizon."""

        def joints(prefix: str) -> list[float]:
            return [float(r[c]) for c in r.index if str(c).startswith(prefix)]

        after = joints("max_abs_error_after_")
        return cls(
            step=float(r["sim.step"]),
            n_steps=n_steps,
            status=str(r["status"]),
            message=str(r["message"]),
            stopped_by=str(r["stopped_by"]),
            steps=int(r["steps"]),
            last_outside=float(r.get("last_outside", math.nan)),
            max_error_after=float(np.max(after)) if after and not np.isnan(after).all() else math.nan,
            peak_torque=float(np.max(joints("max_abs_tau_"))) if joints("max_abs_tau_") else math.nan,
            min_minors=tuple(joints(MINORS)),
        )

    @property
    def completed(self) -> bool:
        return self.status == "ok"

    @property
    def settled(self) -> bool:
        """True when the run completed and max_j |e_j| was inside the band at its last record (t = horizon)."""
        return self.completed and self.last_outside < self.n_steps

    @property
    def settling_time(self) -> float:
        """First time after which max_j |e_j| stays inside the band to the horizon (NaN if not settled)."""
        return (self.last_outside + 1) * self.step if self.settled else math.nan

    @property
    def reason(self) -> str:
        """Why the run stopped before its horizon (the stop policy's message), ``""`` if it did not."""
        return "" if self.completed else self.message


@dataclass
class Sample:
    """One sample's runs so far (first at the configured step, then the reruns)."""

    index: int
    x0: np.ndarray
    runs: list[Run] = field(default_factory=list)


def classify(plan: Plan, sample: Sample) -> str:
    """The class of a sample whose ladder of runs is finished (see the module docstring)."""
    last = sample.runs[-1]
    if last.settled:
        return "settled" if len(sample.runs) == 1 else "step_unstable"
    if last.stopped_by == "invariant":
        return "model_invalid"
    return "step_unstable" if not last.completed else "not_settled_by_horizon"


def row(plan: Plan, sample: Sample, start: dict[str, float]) -> dict[str, Any]:
    """The table row of a finished sample: initial state, class, settling time, step used, metrics."""
    out: dict[str, Any] = {
        "index": sample.index,
        **dict(zip(STATE_COLUMNS, map(float, sample.x0), strict=True)),
        **start,
    }
    if not sample.runs:
        return out | {
            "class": "model_invalid",
            "settling_time": math.nan,
            "step": math.nan,
            "steps_tried": 0,
            "stop_reason": "M(q(0)) not positive definite",
            "stop_time": 0.0,
            "first_run": "not run",
            "peak_torque": math.nan,
            "max_error_after_t_max": math.nan,
            "min_minor_1": math.nan,
            "min_minor_2": math.nan,
            "min_minor_3": math.nan,
        }
    last, first = sample.runs[-1], sample.runs[0]
    return out | {
        "class": classify(plan, sample),
        "settling_time": last.settling_time,
        "step": last.step,
        "steps_tried": len(sample.runs),
        "stop_reason": last.reason,
        "stop_time": last.steps * last.step,
        "first_run": "settled" if first.settled else first.reason or "outside the band at the horizon",
        "peak_torque": last.peak_torque,
        "max_error_after_t_max": last.max_error_after,
        **{f"min_minor_{i + 1}": m for i, m in enumerate(last.min_minors)},
    }


@functools.cache
def _mass_and_minors() -> ca.Function:
    q, k = ca.SX.sym("q", 3), ca.SX.sym("k", 10)
    m = mass_matrix(q, k)
    return ca.Function("mass_minors", [q, k], [m, leading_minors(m)])


def start_values(q: np.ndarray, k: np.ndarray, q_ref0: np.ndarray) -> dict[str, float]:
    """Initial error norm |q(0) - q_r(0)|, lambda_min(M(q(0))) and the smallest leading minor at q(0)."""
    m, minors = (np.asarray(v) for v in _mass_and_minors()(q, k))
    return {
        "initial_error": float(np.linalg.norm(q - q_ref0)),
        "lambda_min_M0": float(np.linalg.eigvalsh(m).min()),
        "min_minor_0": float(minors.min()),
    }


def reference_start(cfg: DictConfig) -> np.ndarray:
    """q_r(0) of the scenario's reference."""
    r = cfg.scenario.reference
    p = REFERENCE_PARAMS.pack({n: list(r[n]) for n in REFERENCE_PARAMS.names})
    return np.asarray(ca.DM(joint_reference(ca.DM(0.0), ca.DM(p))[0])).ravel()


@dataclass
class Ladder:
    """The ensemble plans of a set of samples, one per step of the rerun ladder (made when a sample first needs
    it), each with every sample as a lane: one kernel per step, whichever samples share a shard."""

    plan: Plan
    samples: list[int]  # the lanes of every rung, in this order
    states: np.ndarray
    rungs: dict[float, EnsemblePlan] = field(default_factory=dict)

    def rung(self, step: float) -> EnsemblePlan:
        """The plan of every sample at ``step``, to the horizon."""
        if step not in self.rungs:
            lanes = pd.DataFrame(self.states.reshape(len(self.samples), len(STATE_KEYS)), columns=list(STATE_KEYS))
            lanes["sim.step"] = step
            lanes["sim.duration"] = self.plan.horizon
            metrics = MetricSpec(self.plan.band, self.plan.t_max)
            self.rungs[step] = prepare(self.plan.cfg, lanes, metrics, self.plan.options)
        return self.rungs[step]

    def depth(self, step: float) -> int:
        """How many halvings of ``sim.step`` ``step`` is: the rung's priority in the queue (deepest first)."""
        return round(math.log2(self.plan.step / step))


def run_samples(
    plan: Plan,
    indices: Sequence[int],
    states: np.ndarray,
    minor_tol: float,
    k: np.ndarray,
    q_ref0: np.ndarray,
    progress: Any = None,
) -> tuple[list[dict[str, Any]], int]:
    """Classify ``states`` (rows for ``indices``) on the ensemble: the rows and the sample-steps computed.

    Every valid sample first runs at ``sim.step``; one that does not settle runs again at half its step, down
    to ``plan.smallest_step``, and one whose index is below ``plan.convergence`` that settles runs once more at
    half the step that settled it (its row gets ``settling_time_half``). Each rerun joins the ensemble's queue
    (:class:`~vafts_cosim.engines.ensemble.LaneQueue`, deeper rungs first) as soon as its sample's last run is
    classified, so the rungs overlap and every worker stays busy to the end. ``progress``: a bar of
    vafts_cosim.console.progress, whose total grows by each run queued.
    """
    progress = progress or console.progress(0, "lane", "fixed_time", delay=0.0, every=math.inf, disable=True)
    samples = {i: Sample(i, np.asarray(x, float)) for i, x in zip(indices, states, strict=True)}
    starts = {i: start_values(s.x0[:3], k, q_ref0) for i, s in samples.items()}
    rows = {i: row(plan, s, starts[i]) for i, s in samples.items() if starts[i]["min_minor_0"] <= minor_tol}
    valid = [i for i in samples if i not in rows]
    ladder = Ladder(plan, valid, np.array([samples[i].x0 for i in valid]))
    checking: set[int] = set()  # samples whose half-step run is queued
    steps = 0
    with LaneQueue(plan.options, progress.update) as queue:

        def put(lanes: list[int], step: float) -> None:
            progress.total += len(lanes)  # before any of them can finish
            queue.add(ladder.rung(step), lanes, ladder.depth(step))

        if valid:
            put(list(range(len(valid))), plan.step)
        for rung, results in queue.finished():
            h = float(rung.starts.h[0])
            follow = []
            for lane, r in results:
                i, o = valid[lane], Run.of(pd.Series({"sim.step": h, **r}), plan.n_steps(h))
                steps += min(o.steps, o.n_steps)
                if i in checking:
                    rows[i]["settling_time_half"] = o.settling_time
                    continue
                samples[i].runs.append(o)
                if not o.settled and o.step > plan.smallest_step * (1 + 1e-9):
                    follow.append(lane)
                    continue
                rows[i] = row(plan, samples[i], starts[i]) | {"settling_time_half": math.nan}
                if o.settled and i < plan.convergence:
                    checking.add(i)
                    follow.append(lane)
            if follow:
                put(follow, h / 2)
    for i in rows:
        rows[i].setdefault("settling_time_half", math.nan)
    return [rows[i] for i in indices], steps


def search(
    x: DictConfig, horizon: float, run: Callable[[list[int], np.ndarray], tuple[list[dict[str, Any]], int]]
) -> tuple[list[dict[str, Any]], int, dict[str, Any]]:
    """The worst-case search: Optuna asks ``batch`` design points of the box at a time, each batch runs as the lanes
    of one ensemble call (``run``: :func:`run_samples`), each trial is told its :func:`objective`. Returns every
    trial's row (with its design point ``u_*``), the sample-steps and the summary's ``search`` entry."""
    s = x.search
    seed = int(s.seed)
    study = make_study(s.sampler.name, seed, "maximize", x0=dict.fromkeys(COORDINATES, 0.5), startup=s.startup)
    import optuna  # the search extra (make_study imported it)

    space = {c: optuna.distributions.UniformDistribution(0.0, 1.0) for c in COORDINATES}
    rows: list[dict[str, Any]] = []
    steps = 0

    def batch(points: list[dict[str, float]]) -> list[float]:
        nonlocal steps
        u = np.array([[p[c] for c in COORDINATES] for p in points])
        found, n = run(list(range(len(rows), len(rows) + len(points))), to_states(u, x.sampler))
        for point, r in zip(u, found, strict=True):
            r |= {f"u_{c}": float(v) for c, v in zip(COORDINATES, point, strict=True)}
        rows.extend(found)
        steps += n
        return [objective(pd.DataFrame([r]), horizon) for r in found]

    run_batches(study, space, int(s.trials), int(s.batch), batch)
    best = study.best_trial
    entry = {"sampler": s.sampler.name, "trials": len(rows), "batch": int(s.batch), "seed": seed}
    return rows, steps, {"search": entry | {"best_trial": best.number, "best_value": best.value}}


def counts(table: pd.DataFrame) -> dict[str, int]:
    """Samples per class, every class listed."""
    return {c: int((table["class"] == c).sum()) for c in CLASSES}


def counterexamples(table: pd.DataFrame, t_max: float) -> pd.DataFrame:
    """Rows that contradict the bound: settling after T_max, or not settled by the horizon."""
    late = table["class"].isin(("settled", "step_unstable")) & (table["settling_time"] > t_max)
    return table[late | (table["class"] == "not_settled_by_horizon")]


def objective(table: pd.DataFrame, horizon: float) -> float:
    """The worst settling time of the valid samples [s], the horizon for one that never settled, 0 if none is valid.

    This is what the app's task function returns, so that a sweeper (Optuna) can maximise it.
    """
    valid = table[table["class"] != "model_invalid"]
    if valid.empty:
        return 0.0
    return float(valid["settling_time"].fillna(horizon).max())


def shard_indices(n: int, shards: int, shard: int) -> np.ndarray:
    """The sample indices of shard ``shard`` of ``shards`` (contiguous, nearly equal parts)."""
    if shards < 1 or not 0 <= shard < shards:
        raise ValueError(f"experiment.shard must be in 0..shards-1 with shards >= 1, got shard={shard} shards={shards}")
    return np.array_split(np.arange(n), shards)[shard]


def worst_rows(table: pd.DataFrame, k: int) -> pd.DataFrame:
    """The ``k`` valid samples with the longest settling time (never settled counts as longest)."""
    valid = table[table["class"] != "model_invalid"].copy()
    valid["_order"] = valid["settling_time"].fillna(np.inf)
    return valid.sort_values("_order", ascending=False).head(k).drop(columns="_order")


def log_worst(cfg: DictConfig, table: pd.DataFrame, k: int, horizon: float, out_dir: Path) -> list[str]:
    """MCAP logs of the ``k`` worst samples through the normal run path, in ``out_dir/worst/<rank>``."""
    from vafts_cosim.run import run_experiment

    lines = []
    for rank, (_, r) in enumerate(worst_rows(table, k).iterrows(), start=1):
        c = copy.deepcopy(cfg)
        c.experiment = None
        c.scenario.q0 = [float(r[n]) for n in STATE_COLUMNS[:3]]
        c.scenario.qd0 = [float(r[n]) for n in STATE_COLUMNS[3:]]
        c.sim.step = float(r["step"]) if math.isfinite(r["step"]) else float(cfg.sim.step)
        c.sim.duration = horizon
        summary = run_experiment(c, out_dir / "worst" / str(rank), quiet=True)
        lines.append(f"worst {rank}: sample {int(r['index'])} [{summary['status']}] -> worst/{rank}/run.mcap")
    return lines


def run_fixed_time(cfg: DictConfig, out_dir: Path, *, quiet: bool = False) -> dict[str, Any]:
    """Run the experiment of ``cfg`` into ``out_dir`` (fixed_time.csv, summary.json); returns the summary.

    A directory that another run holds is refused (:class:`~vafts_cosim.errors.RunDirBusyError`), as
    for every run (vafts_cosim.rundir).
    """
    with holding(out_dir):
        return _run_fixed_time(cfg, out_dir, quiet)


def _run_fixed_time(cfg: DictConfig, out_dir: Path, quiet: bool) -> dict[str, Any]:
    """:func:`run_fixed_time` in a directory this process holds."""
    from vafts_cosim.run import recorded, run_metadata
    from vafts_cosim.settling import settling_bound

    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    x = cfg.experiment
    summary: dict[str, Any] = {
        "status": "error",
        "message": "",
        "kind": "fixed_time",
        "experiment": str(x.name),
        "scenario": cfg.scenario.name,
        "controller": cfg.controller.law.name,
        "switching_form": cfg.controller.switching_form.name,
        "step": float(cfg.sim.step),
        "table": TABLE,
    }
    rows: list[dict[str, Any]] = []
    steps = 0
    try:
        check_experiment(cfg)
        bound = settling_bound(cfg)
        plan = make_plan(cfg, float(bound["T_max"]))
        summary |= {
            "t_max": bound["T_max"],
            "bound": bound,
            "horizon": plan.horizon,
            "band": PAPER_BAND,
            "smallest_step": plan.smallest_step,
            "lane_width": choose_width(plan.options.width),
        }
        rows, steps = _classify(cfg, plan, quiet, summary)
        summary |= {"status": "ok", "message": f"classified {len(rows)} samples"}
    except KeyboardInterrupt as exc:
        rows = getattr(exc, "rows", [])
        summary |= {"status": "interrupted", "message": f"interrupted; the {len(rows)} samples finished are kept"}
    except Exception as exc:
        summary |= {"status": "error", "message": f"{type(exc).__name__}: {exc}"}
    table = pd.DataFrame(rows, columns=list(rows[0]) if rows else ["index", *STATE_COLUMNS, "class", "settling_time"])
    table.to_csv(out_dir / TABLE, index=False)
    wall = time.perf_counter() - start
    summary |= {"wall_time_s": wall, "sample_steps": steps, "sample_steps_per_s": steps / wall if wall > 0 else None}
    if rows:
        t_max = float(summary["t_max"])
        summary |= {
            "counts": counts(table),
            "counterexamples": len(counterexamples(table, t_max)),
            "objective": objective(table, float(summary["horizon"])),
            "max_settling_time": float(table["settling_time"].max()) if table["settling_time"].notna().any() else None,
        }
        if summary["status"] == "ok" and int(x.worst_logs) > 0:
            summary["worst_logs"] = log_worst(cfg, table, int(x.worst_logs), float(summary["horizon"]), out_dir)
    summary["run"] = run_metadata(cfg, ())
    (out_dir / "summary.json").write_text(json.dumps(recorded(cfg, summary), indent=2, default=float) + "\n")
    return summary


def _classify(cfg: DictConfig, plan: Plan, quiet: bool, summary: dict[str, Any]) -> tuple[list[dict[str, Any]], int]:
    """The experiment's rows and sample-steps: its sample (or this shard of it), or its search; ``summary`` gets
    the sample's size and shard, or the search's result."""
    x = cfg.experiment
    progress = console.progress(
        0, "lane", str(x.name), delay=float(cfg.log.progress_after), every=float(cfg.log.progress_every), disable=quiet
    )
    run = functools.partial(
        run_samples,
        plan,
        minor_tol=float(cfg.sim.minor_tol),
        k=np.asarray(cfg.plant.k, float),
        q_ref0=reference_start(cfg),
        progress=progress,
    )
    with progress:
        if x.search is not None:
            rows, steps, found = search(x, plan.horizon, run)
            summary |= found | {"samples": len(rows)}
            return rows, steps
        states = initial_states(x)
        total = len(states)
        idx = np.arange(total) if x.point is not None else shard_indices(total, int(x.shards), int(x.shard))
        summary |= {"samples_total": total, "shards": int(x.shards), "shard": int(x.shard), "samples": len(idx)}
        return run(idx.tolist(), states[idx])


def result_line(summary: dict[str, Any], out_dir: Path) -> str:
    """One line: the experiment, its status, counts per class, the worst settling time and the table."""
    c = summary.get("counts") or {}
    parts = ", ".join(f"{k} {v}" for k, v in c.items())
    worst = summary.get("max_settling_time")
    from vafts_cosim.settling import BOUNDED_LAWS

    bounded = summary["controller"] in BOUNDED_LAWS  # T_max is the AFTSMC's: no bound to quote for another law
    t_max = summary.get("t_max") if bounded else None
    text = (
        f"[{summary['status']}] {summary['experiment']} {summary['controller']} {summary['switching_form']}: "
        f"{summary.get('samples', 0)} samples"
        + (f" ({width_label(summary['lane_width'])})" if "lane_width" in summary else "")
        + f" in {summary['wall_time_s']:.3g} s"
        + (f" ({summary['sample_steps_per_s']:.3g} sample-steps/s)" if summary.get("sample_steps") else "")
        + (f"; {parts}" if parts else "")
        + (f"; longest settling {worst:.3f} s" if worst is not None else "")
        + (f" against T_max {t_max:.3f} s" if worst is not None and t_max else "")
        + (f", {summary['counterexamples']} counterexamples" if bounded and "counterexamples" in summary else "")
        + f" -> {out_dir / TABLE}"
    )
    if summary["status"] != "ok":
        text += f" | {summary['message']}"
    return text
