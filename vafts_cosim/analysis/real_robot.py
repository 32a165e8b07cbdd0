"""Section 6.2 emulated: the Table 1 analogue on the real-robot plant and the sensitivity sweep (table, figure).

The runs are emulations (docs/model.md, Real-robot emulation): the paper's model with friction, end
stops, a mismatched controller model and the device's sensing (graph=robot). Nothing
here is hardware, and every caption says so. The paper's Table 1 is an image without numbers in
its text; the analogue reports what Section 6.2 compares: max and mean |e3| over the run and after
5 s, and the drift of the running mean over the last 10 s (its "convergence trend").
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from omegaconf import OmegaConf

from vafts_cosim.analysis.metrics import RunMetrics, reference_period, running_mean
from vafts_cosim.analysis.runs import Run
from vafts_cosim.analysis.tables import LAW_NAMES, PROVENANCE_COLUMNS, Column, Table, _provenance, fixed, sci, text
from vafts_cosim.paper import PAPER_JOINT, PAPER_ROBOT_SETTLE

#: the window at the end of a run over which the running mean's drift is measured [s] (the scenario runs 20 s)
DRIFT_WINDOW = 10.0
ROBOT_METRICS = (
    ("max_abs_error", "max", "max"),
    ("mean_abs_error", "mean", "mean"),
    ("max_abs_error_after_settle", f"max t>={PAPER_ROBOT_SETTLE:g} s", f"max$_{{t\\ge {PAPER_ROBOT_SETTLE:g}}}$"),
    ("mean_abs_error_after_settle", f"mean t>={PAPER_ROBOT_SETTLE:g} s", f"mean$_{{t\\ge {PAPER_ROBOT_SETTLE:g}}}$"),
    ("mean_drift", "drift", "drift"),
    ("mean_trend", "trend", "trend"),
)
#: the scenario whose gains were tuned on the sensed loop (docs/model.md D33); the other emulation runs use the gains
#: tuned on the exact state of hardware_1khz (D25), kept as the lesson
TUNED_SCENARIO = "real_robot_tuned"
GAINS = {True: "tuned on the sensed loop", False: "exact-state gains on the sensed loop"}
#: the swept quantities of the sensitivity study: (key, axis label)
SWEPT = (
    ("friction_scale", "friction level\n(x the estimate of docs/model.md D19)"),
    ("mismatch_size", "model mismatch\n(largest relative error of the k_i)"),
)


def friction_scale(run: Run) -> float:
    """The run's friction level: plant.friction.scale when friction is on, else 0."""
    on = bool(OmegaConf.select(run.config, "plant.friction.enabled", default=False))
    return float(run.config.plant.friction.scale) if on else 0.0


def mismatch_size(run: Run) -> float:
    """The size of the controller's model error: controller.model.mismatch.size unless the kind is none."""
    m = OmegaConf.select(run.config, "controller.model.mismatch", default=None)
    return 0.0 if m is None or str(m.kind) == "none" else float(m.size)


def mean_drift(t: np.ndarray, e: np.ndarray, window: float, last: float = DRIFT_WINDOW) -> tuple[float, float]:
    """(peak-to-peak, least-squares change) of the trailing running mean of ``e`` over the last ``last`` seconds.

    The peak-to-peak is how far the running mean wanders; the change is the slope of a line fitted to it
    times ``last``: a mean that converges has both near zero, one with a trend has a change of its size.
    """
    m = running_mean(t, e, window)
    tail = t >= t[-1] - last
    slope = np.polyfit(t[tail], m[tail], 1)[0]
    return float(np.ptp(m[tail])), float(slope * last)


def joint_error(run: Run) -> pd.Series:
    """The robot's joint-3 tracking error q3 - q_d,3, from the plant's position (/joint_states) and the reference.

    With the device's sensing the controller's own e (/controller) is of positions one tick old and in whole
    encoder counts (docs/model.md D21, D23); this is the error of the joint itself. Without it the two agree.
    """
    q = run.vector("/joint_states", "position")[f"position[{PAPER_JOINT}]"]
    return q - run.vector("/reference", "position")[f"position[{PAPER_JOINT}]"]


def robot_metrics(run: Run) -> dict[str, float]:
    """Section 6.2's measures of joint 3: max and mean |e3| overall and after 5 s, the running mean's drift."""
    e = joint_error(run)
    t, x = e.index.to_numpy(), e.to_numpy()
    after = np.abs(x[t >= PAPER_ROBOT_SETTLE])
    drift, trend = mean_drift(t, x, reference_period(run))
    return {
        "max_abs_error": float(np.abs(x).max()),
        "mean_abs_error": float(np.abs(x).mean()),
        "max_abs_error_after_settle": float(after.max()) if after.size else float("nan"),
        "mean_abs_error_after_settle": float(after.mean()) if after.size else float("nan"),
        "mean_drift": drift,
        "mean_trend": trend,
    }


def tuned(run: Run) -> bool:
    """Whether the run uses the gains tuned on the sensed loop (scenario real_robot_tuned)."""
    return run.scenario == TUNED_SCENARIO


def emulation_runs(results: Sequence[RunMetrics], swept: bool) -> list[RunMetrics]:
    """Tracking emulation runs: the single ones (``swept`` False) or the jobs of a sweep (True), whatever it sweeps."""
    return [m for m in results if m.run.tracking and m.run.emulation and m.run.sweep_member == swept]


def _row(m: RunMetrics) -> dict[str, object]:
    run = m.run
    return {
        "controller": LAW_NAMES.get(run.law, run.law),
        "law": run.law,
        "gains": GAINS[tuned(run)],
        "tuned": tuned(run),
        "q3_0": run.q0[PAPER_JOINT - 1],
        "friction_scale": friction_scale(run),
        "mismatch_size": mismatch_size(run),
        **robot_metrics(run),
        **_provenance(m),
    }


def robot_table(results: Sequence[RunMetrics]) -> Table:
    """Table 1 analogue on the emulated robot: one row per single (not swept) emulation run."""
    rows = sorted((_row(m) for m in emulation_runs(results, swept=False)), key=lambda r: not r["tuned"])
    columns = [
        Column("controller", "controller", "Controller", text),
        Column("gains", "gains", "Gains", text),
        Column("friction_scale", "friction", "Friction", fixed(2)),
        Column("mismatch_size", "mismatch", "Mismatch", fixed(2)),
        *(Column(k, f"{h} [rad]", t, sci, "joint 3 |e|") for k, h, t in ROBOT_METRICS[:4]),
        *(Column(k, f"{h} [rad]", t, sci, f"running mean, last {DRIFT_WINDOW:g} s") for k, h, t in ROBOT_METRICS[4:]),
        *PROVENANCE_COLUMNS,
    ]
    caption = (
        "Table 1 analogue on an emulated robot (not hardware: the paper's model with friction, end stops and a "
        "mismatched controller model, docs/model.md), with the gains tuned on the sensed loop (docs/model.md D33) and "
        "with the gains tuned on the exact state (D25): joint-3 |e| = |q3 - q_d,3| of the joint (not the controller's "
        f"sensed error) over the run and for t >= {PAPER_ROBOT_SETTLE:g} s; "
        f"running mean over one reference period, its peak-to-peak (drift) and least-squares change (trend) over the "
        f"last {DRIFT_WINDOW:g} s."
    )
    return Table("table1_real_robot", caption, columns, rows)


def sensitivity_table(results: Sequence[RunMetrics]) -> Table:
    """Every swept emulation run: law, friction level, mismatch size and its errors after 5 s."""
    rows = sorted(
        (_row(m) for m in emulation_runs(results, swept=True)),
        key=lambda r: (r["law"], r["friction_scale"], r["mismatch_size"]),
    )
    columns = [
        Column("controller", "controller", "Controller", text),
        Column("friction_scale", "friction", "Friction", fixed(2)),
        Column("mismatch_size", "mismatch", "Mismatch", fixed(2)),
        *(Column(k, f"{h} [rad]", t, sci, "joint 3 |e|") for k, h, t in ROBOT_METRICS[2:4]),
        *PROVENANCE_COLUMNS,
    ]
    caption = (
        "Sensitivity of the emulated robot (not hardware): joint-3 |e| for t >= "
        f"{PAPER_ROBOT_SETTLE:g} s per controller, friction level and model-mismatch size (the runs of one sweep: "
        "Hydra jobs or an ensemble sweep's recorded lanes; over the logged samples of each)."
    )
    return Table("real_robot_sensitivity", caption, columns, rows)


def robot_tables(results: Sequence[RunMetrics]) -> dict[str, Table]:
    """The emulated robot's Table 1 analogue and the sensitivity table, by name."""
    return {t.name: t for t in (robot_table(results), sensitivity_table(results))}
