"""The collision claims of Section 6.1 over a sweep of runs: step convergence, robustness cases, verdicts.

Contact runs form *cases*: runs whose effective configs are equal except for the outer loop (VAC
or constant admittance, the pair a claim compares) and the log. The *step series* is the largest
set of cases that differ only in ``sim.step``. Its member at the *reported step* is the nominal
case, whose values the collision table prints: the reported step is the largest step at which
every printed collision metric of every outer loop prints as at every finer step of the series
(converged to the printed precision); the finest step when some metric never does. Every other
case is a robustness case, labelled by what differs from the nominal one.

A claim is a set of checks on the (VAC, constant admittance) metrics of a case, each with a margin
that is positive where it holds. The verdict rule (:func:`judge`): reproduced when every check holds
in every case, not reproduced when no check holds in any case, else partly reproduced, naming the
cases where a check fails.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pandas as pd
from omegaconf import DictConfig, OmegaConf

from vafts_cosim.analysis.metrics import RunMetrics, every_step, reference_period, velocity_profile
from vafts_cosim.analysis.runs import effective_config
from vafts_cosim.analysis.tables import (
    LAW_NAMES,
    OUTER_LOOP_NAMES,
    PROVENANCE_COLUMNS,
    Column,
    Table,
    _provenance,
    fixed,
    integer,
    text,
)
from vafts_cosim.analysis.verdicts import NOT_REPRODUCED, PARTLY, REPRODUCED, SIGNIFICANT, Claim, missing
from vafts_cosim.models.omni import forward_kinematics
from vafts_cosim.models.reference import REFERENCE_PARAMS, joint_reference
from vafts_cosim.observers.contact import REBOUND_WINDOW

VAC, FIXED = "vac", "fixed_admittance"
STEP = "sim.step"
#: the plant's RK4 sub-steps per communication step: refining it at a fixed controller period T = h
SUBSTEPS = "sim.substeps"
#: config subtrees that do not make a different case: the outer loop (the pair within a case) and the log
NOT_A_CASE = ("outer_loop.mode", "log")
#: settings a case label names by symbol and unit (others by their config key)
SYMBOLS = {STEP: ("h", "s"), "scenario.contact.stiffness": ("k", "N/m"), "scenario.contact.damping": ("b", "N.s/m")}
#: the collision metrics as printed (key, Markdown header, LaTeX header, format): the printed precision
COLLISION_METRICS = (
    ("contacts", "contacts", "Contacts", integer),
    ("contact_duration", "contact duration [s]", "Contact [s]", fixed(3)),
    ("contact_span", "first to last contact [s]", "Span [s]", fixed(3)),
    ("peak_force", "peak |F| [N]", "$\\max|F|$ [N]", fixed(2)),
    ("impulse", "impulse int |F| dt [N s]", "$\\int|F|\\,dt$ [N\\,s]", fixed(4)),
    ("impact_speed", "impact speed |v| [m/s]", "$|v|$ at impact [m/s]", fixed(3)),
    ("impact_normal_speed", "impact speed n.v [m/s]", "$n \\cdot v$ at impact [m/s]", fixed(3)),
    ("deceleration_time", "deceleration time [s]", "Deceleration [s]", fixed(3)),
    ("rebound_speed", "rebound speed [m/s]", "Rebound [m/s]", fixed(3)),
)
#: samples of one reference period on which the time behind the wall is measured
REFERENCE_SAMPLES = 200_000


def _flat(node: Any, prefix: str = "") -> dict[str, Any]:
    """A nested config as ``{dotted key: value}`` (lists of values as tuples, other lists by index: a graph's
    connections)."""
    if isinstance(node, list) and any(isinstance(v, dict | list) for v in node):
        node = {str(i): v for i, v in enumerate(node)}
    if isinstance(node, dict):
        out: dict[str, Any] = {}
        for k, v in node.items():
            out |= _flat(v, f"{prefix}{k}.")
        return out
    return {prefix[:-1]: tuple(node) if isinstance(node, list) else node}


def case_settings(m: RunMetrics) -> dict[str, Any]:
    """The run's effective config, flat, without what does not make a different case (NOT_A_CASE).

    The logged config is resolved already; it is read as text (``${project:}``, the data root of a
    reproducible log, is a placeholder, not an interpolation to resolve again).
    """
    resolved = OmegaConf.to_container(m.run.config, resolve=False)
    flat = _flat(effective_config(resolved)[0])
    return {k: v for k, v in flat.items() if not any(k == n or k.startswith(n + ".") for n in NOT_A_CASE)}


@dataclass
class Case:
    """Runs with one config but for the outer loop: its settings, runs by outer loop, and its label."""

    settings: dict[str, Any]
    runs: dict[str, RunMetrics]
    label: str = ""

    @property
    def step(self) -> float:
        """The communication step h = the controller's sample period T [s]."""
        return float(self.settings[STEP])

    @property
    def pair(self) -> tuple[dict[str, float], dict[str, float]] | None:
        """(VAC, constant admittance) collision metrics, if the case has both runs."""
        if VAC not in self.runs or FIXED not in self.runs:
            return None
        return self.runs[VAC].collision, self.runs[FIXED].collision


def collision_cases(results: Sequence[RunMetrics]) -> list[Case]:
    """The contact runs grouped into cases, in the order of their first run (the first run of an outer loop kept)."""
    cases: dict[tuple[tuple[str, Any], ...], Case] = {}
    for m in results:
        if m.collision is None:
            continue
        settings = case_settings(m)
        case = cases.setdefault(tuple(sorted(settings.items())), Case(settings, {}))
        case.runs.setdefault(m.run.outer_loop, m)
    return list(cases.values())


def plant_step(c: Case) -> float:
    """The plant's integration step h / n [s] of a case (n = sim.substeps RK4 sub-steps per step h)."""
    return c.step / int(c.settings.get(SUBSTEPS, 1))


def step_series(cases: Sequence[Case], key: str = STEP) -> list[Case]:
    """The largest set (at least two) of cases that differ only in ``key`` (the step h, or the plant's sub-steps at
    a fixed h), coarsest plant step first; [] if none."""
    groups: dict[tuple[tuple[str, Any], ...], list[Case]] = {}
    for c in cases:
        groups.setdefault(tuple(sorted((k, v) for k, v in c.settings.items() if k != key)), []).append(c)
    best = max(groups.values(), key=len, default=[])
    return sorted(best, key=lambda c: -plant_step(c)) if len(best) >= 2 else []


def converged_from(printed: Sequence[str]) -> int | None:
    """Index of the coarsest entry from which every finer entry prints the same; None if the two finest differ."""
    if len(printed) < 2 or printed[-1] != printed[-2]:
        return None
    i = len(printed) - 2
    while i > 0 and printed[i - 1] == printed[-1]:
        i -= 1
    return i


def last_changes(values: Sequence[float]) -> str:
    """``-0.0026, -0.0018 (x0.69)``: the changes of the full-precision values over the last two refinements.

    Their ratio tells how fast a metric is still moving: about 0.5 per halving of the step for a first-order
    error, near 1 for one that does not settle; ``-`` where both changes are zero, ``n/a`` with fewer than
    three values or a NaN.
    """
    if len(values) < 3 or not all(math.isfinite(v) for v in values[-3:]):
        return "n/a"
    d1, d2 = values[-2] - values[-3], values[-1] - values[-2]
    if d1 == d2 == 0:
        return "-"
    return f"{d1:+.2g}, {d2:+.2g}" + (f" (x{d2 / d1:.2f})" if d1 else "")


def _printed(case: Case, loop: str, key: str) -> str:
    """Metric ``key`` of the case's ``loop`` run as the collision table prints it."""
    fmt = next(f for k, _, _, f in COLLISION_METRICS if k == key)
    return fmt(case.runs[loop].collision[key])


def _symbol(key: str, value: Any, nominal: Any) -> str:
    """``h = 4e-05 s``, ``k = 1800 N/m (-10%)``: one setting of a case against the nominal case's."""
    if key == STEP:
        return f"h = {value:.3g} s"
    if key == SUBSTEPS:
        return f"{value} plant sub-steps"
    if key in SYMBOLS and isinstance(value, int | float) and isinstance(nominal, int | float) and nominal:
        name, unit = SYMBOLS[key]
        return f"{name} = {value:g} {unit} ({(value - nominal) / nominal:+.0%})"
    return f"{key} = {value}"


@dataclass
class CollisionStudy:
    """The cases of a set of runs: nominal first, then the rest of the step series, then the others."""

    cases: list[Case]
    series: list[Case]
    #: (metric, outer loop) -> index into ``series`` from which it has converged (None: not converged)
    converged: dict[tuple[str, str], int | None]
    #: the series at a fixed controller period T = h with the plant's step refined (sim.substeps), and its convergence
    plant_series: list[Case] = field(default_factory=list)
    plant_converged: dict[tuple[str, str], int | None] = field(default_factory=dict)

    @property
    def nominal(self) -> Case:
        """The case the collision table prints."""
        return self.cases[0]

    @property
    def compared(self) -> list[Case]:
        """The cases with both outer loops, nominal first: the cases each verdict is held against."""
        return [c for c in self.cases if c.pair is not None]


def collision_study(results: Sequence[RunMetrics]) -> CollisionStudy | None:
    """The cases, step series, convergence and nominal case of ``results``; None without contact runs."""
    cases = collision_cases(results)
    if not cases:
        return None
    series = step_series(cases)
    converged = convergence(series)
    plant = step_series(cases, SUBSTEPS)
    if series:
        at = converged.values()
        nominal = series[-1] if None in at or not converged else series[max(i for i in at if i is not None)]
    else:
        nominal = cases[0]
    ordered = [
        nominal,
        *(c for c in series if c is not nominal),
        *(c for c in cases if c not in series and c is not nominal),
    ]
    for c in ordered:
        diff = [
            k
            for k in sorted(c.settings.keys() | nominal.settings.keys())
            if c.settings.get(k) != nominal.settings.get(k)
        ]
        c.label = ", ".join(_symbol(k, c.settings.get(k), nominal.settings.get(k)) for k in diff) or "nominal"
    return CollisionStudy(ordered, series, converged, plant, convergence(plant))


def convergence(series: Sequence[Case]) -> dict[tuple[str, str], int | None]:
    """(metric, outer loop) -> index into ``series`` from which its printed value has converged (None: not)."""
    loops = [loop for loop in (VAC, FIXED) if series and all(loop in c.runs for c in series)]
    return {
        (key, loop): converged_from([_printed(c, loop, key) for c in series])
        for key, *_ in COLLISION_METRICS
        for loop in loops
    }


# --- verdicts -------------------------------------------------------------------------------------


def ratio(value: float) -> str:
    """``x5.55``."""
    return "n/a" if not math.isfinite(value) else f"x{value:.2f}"


def milliseconds(value: float) -> str:
    """``+1.4 ms`` (a time difference)."""
    return "n/a" if not math.isfinite(value) else f"{value * 1e3:+.1f} ms"


def speed_difference(value: float) -> str:
    """``+0.260 m/s``."""
    return "n/a" if not math.isfinite(value) else f"{value:+.3f} m/s"


@dataclass(frozen=True)
class Check:
    """One condition of a claim on a case's (VAC, constant admittance) metrics and how close it is to failing.

    It holds where ``value`` is above ``threshold`` (below if not ``above``), or equal if ``inclusive``;
    the margin is the signed distance from the threshold, positive where it holds.
    """

    what: str
    #: the measured quantity, e.g. ``impulse, VAC / constant admittance``
    quantity: str
    value: Callable[[Mapping[str, float], Mapping[str, float]], float]
    threshold: float
    fmt: Callable[[float], str]
    above: bool = True
    inclusive: bool = False

    def margin(self, value: float) -> float:
        """Signed distance of ``value`` from the threshold, positive on the side where the check holds."""
        return value - self.threshold if self.above else self.threshold - value

    def holds(self, value: float) -> bool:
        """Whether the check holds at ``value`` (NaN, a metric that does not exist, never does)."""
        m = self.margin(value)
        return bool(m >= 0 if self.inclusive else m > 0)  # NaN: does not hold


def judge(outcomes: Sequence[tuple[Check, Mapping[str, float]]]) -> tuple[str, str]:
    """The verdict rule: (verdict, reason) from each check's value per case label.

    Reproduced when every check holds in every case; not reproduced when none holds in any; else
    partly reproduced. The reason gives, per check, in how many cases it holds, its smallest margin
    where it holds (and in which case), and the cases where it fails with their values.
    """
    parts, held, total = [], 0, 0
    for check, values in outcomes:
        holding = [c for c, v in values.items() if check.holds(v)]
        failing = [c for c in values if c not in holding]
        held, total = held + len(holding), total + len(values)
        part = f"{check.what} in {len(holding)} of {len(values)} cases"
        if holding:
            closest = min(holding, key=lambda c: check.margin(values[c]))
            against = f" against {check.fmt(check.threshold)}" if check.threshold else ""
            part += f", smallest margin at {closest}: {check.fmt(values[closest])}{against}"
        if failing:
            part += "; fails at " + ", ".join(f"{c} ({check.fmt(values[c])})" for c in failing)
        parts.append(part)
    verdict = REPRODUCED if held == total else NOT_REPRODUCED if held == 0 else PARTLY
    return verdict, "; ".join(parts)


def _duration_ratio(v: Mapping[str, float], f: Mapping[str, float]) -> float:
    """Contact duration of the constant admittance over the VAC's (infinite if the VAC never touched)."""
    return f["contact_duration"] / v["contact_duration"] if v["contact_duration"] > 0 else math.inf


CONTACT = "contact duration, constant admittance / VAC"
CONTACT_CHECKS = (
    Check("constant admittance's contact longer", CONTACT, _duration_ratio, 1.0, ratio),
    Check(f"at least x{SIGNIFICANT:g} longer", CONTACT, _duration_ratio, SIGNIFICANT, ratio, inclusive=True),
)
PHASE_CHECKS = (
    Check(
        "shorter deceleration",
        "deceleration time, constant admittance - VAC",
        lambda v, f: f["deceleration_time"] - v["deceleration_time"],
        0.0,
        milliseconds,
    ),
    Check(
        "faster rebound",
        "rebound speed, VAC - constant admittance",
        lambda v, f: v["rebound_speed"] - f["rebound_speed"],
        0.0,
        speed_difference,
    ),
)
IMPULSE_CHECKS = (
    Check(
        "VAC's impulse smaller",
        "impulse, VAC / constant admittance",
        lambda v, f: v["impulse"] / f["impulse"],
        1.0,
        ratio,
        above=False,
    ),
)
CHECKS = (*CONTACT_CHECKS, *PHASE_CHECKS, *IMPULSE_CHECKS)


def _outcomes(study: CollisionStudy, checks: Sequence[Check]) -> list[tuple[Check, dict[str, float]]]:
    """Each check's value in each compared case."""
    return [(k, {c.label: k.value(*c.pair) for c in study.compared}) for k in checks]


def _contacts(c: Mapping[str, float]) -> str:
    """``1 contact`` or ``3 contacts``."""
    n = round(c["contacts"])
    return f"{n} contact" + ("" if n == 1 else "s")


def _value(c: Mapping[str, float], key: str) -> str:
    """Metric ``key`` as the collision table prints it."""
    return next(f for k, _, _, f in COLLISION_METRICS if k == key)(c[key])


def _ours(study: CollisionStudy, body: Callable[[Mapping[str, float], Mapping[str, float]], str]) -> str:
    """What the first compared case (the nominal one if it has both runs) shows, and at which step."""
    case = study.compared[0]
    v, f = case.pair
    where = "" if case is study.nominal else f"{case.label}, "
    return f"{where}h = {case.step:.3g} s: " + body(v, f)


def collision_claims(results: Sequence[RunMetrics]) -> list[Claim]:
    """The three collision claims of Section 6.1, each judged over every compared case."""
    study = collision_study(results)
    specs = (
        (
            "VAC shortens the collision",
            "the VAC significantly shortens the contact after a rigid collision (Fig. 18)",
            CONTACT_CHECKS,
            lambda v, f: (
                f"in contact {_value(v, 'contact_duration')} s over {_contacts(v)} against "
                f"{_value(f, 'contact_duration')} s over {_contacts(f)}; first to last contact "
                f"{_value(v, 'contact_span')} s against {_value(f, 'contact_span')} s"
            ),
        ),
        (
            "VAC decelerates and re-accelerates faster",
            "after the collision the VAC decelerates faster, then reverse-accelerates to a faster level (Fig. 18)",
            PHASE_CHECKS,
            lambda v, f: (
                f"deceleration to the velocity reversal {_value(v, 'deceleration_time')} s against "
                f"{_value(f, 'deceleration_time')} s; rebound speed (within {REBOUND_WINDOW:g} s) "
                f"{_value(v, 'rebound_speed')} m/s against {_value(f, 'rebound_speed')} m/s"
            ),
        ),
        (
            "VAC transfers less momentum",
            "the shorter collision reduces the momentum transferred to the robot",
            IMPULSE_CHECKS,
            lambda v, f: (
                f"impulse of |F| {_value(v, 'impulse')} N s against {_value(f, 'impulse')} N s; peak |F| "
                f"{_value(v, 'peak_force')} N against {_value(f, 'peak_force')} N"
            ),
        ),
    )
    if study is None or not study.compared:
        return [missing(claim, paper, "VAC and constant-admittance pair with contact") for claim, paper, *_ in specs]
    return [
        Claim(claim, paper, _ours(study, body), *judge(_outcomes(study, checks)))
        for claim, paper, checks, body in specs
    ]


# --- tables and the report section -----------------------------------------------------------------


def collision_table(study: CollisionStudy | None) -> Table:
    """The nominal case per outer loop: contacts, their duration and span, peak force, impulse, velocities."""
    rows = []
    for m in study.nominal.runs.values() if study else ():
        rows.append(
            {
                "outer_loop": OUTER_LOOP_NAMES.get(m.run.outer_loop, m.run.outer_loop),
                "controller": LAW_NAMES.get(m.run.law, m.run.law),
                "step": float(m.run.config.sim.step),
                **m.collision,
                **_provenance(m),
            }
        )
    columns = [
        Column("outer_loop", "outer loop", "Outer loop", text),
        Column("controller", "inner loop", "Inner loop", text),
        Column("step", "step [s]", "$h$ [s]", lambda h: f"{h:.3g}"),
        *(Column(k, h, t, f) for k, h, t, f in COLLISION_METRICS),
        *PROVENANCE_COLUMNS,
    ]
    caption = (
        "Collision (Section 6.1 analogue, simulated): VAC against constant admittance, the nominal case (below). "
        "In contact while |F| > 0; impact speed |v| and its component n.v along the wall normal n at the last "
        "step before the first contact; deceleration time from the first contact to the reversal of n.v; "
        f"rebound speed: largest speed away from the wall within {REBOUND_WINDOW:g} s after it."
    )
    return Table("collision", caption, columns, rows)


def _loops(converged: Mapping[tuple[str, str], int | None]) -> list[str]:
    """The outer loops of a series."""
    return sorted({loop for key, loop in converged}, key=lambda loop: (loop != VAC, loop))


def convergence_table(study: CollisionStudy, fixed_period: bool = False) -> Table:
    """Each metric of each outer loop against the step h = T (or, ``fixed_period``, against the plant's step at a
    fixed T), the step from which it has converged, and the cost."""
    series, converged = (study.plant_series, study.plant_converged) if fixed_period else (study.series, study.converged)
    rows: list[dict[str, Any]] = []
    for key, header, _, _ in COLLISION_METRICS:
        for loop in _loops(converged):
            i = converged[(key, loop)]
            since = f"{plant_step(series[i]):.3g} s" if i is not None else f"not by {plant_step(series[-1]):.3g} s"
            printed = {f"h{j}": _printed(c, loop, key) for j, c in enumerate(series)}
            values = [c.runs[loop].collision[key] for c in series]
            rows.append(
                {
                    "metric": header,
                    "outer_loop": OUTER_LOOP_NAMES[loop],
                    **printed,
                    "since": since,
                    "changes": last_changes(values),
                }
            )
    costs: list[tuple[str, Callable[[RunMetrics], str]]] = [("steps per run", lambda m: f"{_steps(m):,}")]
    if all(_wall_time(m) is not None for c in series for m in c.runs.values()):
        costs.append(("wall time per run [s]", lambda m: f"{_wall_time(m):.1f}"))
    for what, value in costs:
        for loop in _loops(converged):
            cells = {f"h{j}": value(c.runs[loop]) for j, c in enumerate(series)}
            rows.append({"metric": what, "outer_loop": OUTER_LOOP_NAMES[loop], **cells, "since": "", "changes": ""})
    sym = "h/n" if fixed_period else "h"
    columns = [
        Column("metric", "metric", "Metric", text),
        Column("outer_loop", "outer loop", "Outer loop", text),
        *(
            Column(f"h{j}", f"{sym} = {plant_step(c):.3g} s", f"${sym} = {plant_step(c):.3g}$ s", text)
            for j, c in enumerate(series)
        ),
        Column("since", "converged from", "Converged from", text),
        Column("changes", "last two changes", "Last two changes", text),
    ]
    if fixed_period:
        title = (
            f"Plant-step convergence of the collision metrics at a fixed controller period T = {series[0].step:.3g} s"
        )
        return Table("collision_convergence_fixed_period", title, columns, rows)
    return Table("collision_convergence", "Step convergence of the collision metrics", columns, rows)


def cases_table(study: CollisionStudy) -> Table:
    """Every compared case with the quantity of each claim's checks and the checks that fail there."""
    quantities = list(dict.fromkeys(k.quantity for k in CHECKS))
    rows = []
    for c in study.compared:
        values = [(k, k.value(*c.pair)) for k in CHECKS]
        measured = {k.quantity: k.fmt(v) for k, v in values}
        failing = [k.what for k, v in values if not k.holds(v)]
        rows.append({"case": c.label, "step": c.step, **measured, "fails": ", ".join(failing) or "-"})
    columns = [
        Column("case", "case", "Case", text),
        Column("step", "step [s]", "$h$ [s]", lambda h: f"{h:.3g}"),
        *(Column(q, q, q, text) for q in quantities),
        Column("fails", "fails", "Fails", text),
    ]
    return Table("collision_cases", "Robustness cases of the collision claims", columns, rows)


def reference_behind_wall(cfg: DictConfig, samples: int = REFERENCE_SAMPLES) -> tuple[float, float]:
    """(time [s] per reference period that the reference x_r = phi(q_r) is behind the wall, largest depth [m])."""
    t = ca.SX.sym("t")
    ref = cfg.scenario.reference
    p = ca.vertcat(*(ca.DM([float(v) for v in ref[f.name]]) for f in REFERENCE_PARAMS.fields))
    q, _, _ = joint_reference(t, p)
    x = forward_kinematics(q, ca.DM([float(v) for v in cfg.plant.link_lengths]))
    period = 2 * math.pi / min(abs(float(w)) for w in ref.omega if float(w) != 0)
    ts = np.arange(samples) * (period / samples)
    xs = np.asarray(ca.Function("x_r", [t], [x]).map(samples)(ts))
    wall = cfg.scenario.contact
    n = np.asarray(wall.normal, float) / np.linalg.norm(np.asarray(wall.normal, float))
    depth = n @ xs - float(wall.offset)
    return float((depth > 0).mean() * period), float(depth.max())


def _step_note(study: CollisionStudy) -> str:
    """Which step the collision table reports and why, and what a run costs at it."""
    headers = {k: h for k, h, *_ in COLLISION_METRICS}
    loose = [f"{OUTER_LOOP_NAMES[loop]} {headers[key]}" for (key, loop), i in study.converged.items() if i is None]
    if loose:
        why = (
            f"the finest step of the series, since {len(loose)} printed metrics have not converged by it "
            f"({', '.join(loose)}): at these steps they still depend on h, and so on the controller's sample period"
        )
    else:
        why = "the largest step of the series at which every printed metric has converged"
    runs = list(study.nominal.runs.values())
    coarse = study.series[0]
    ratio_ = _steps(runs[0]) / _steps(next(iter(coarse.runs.values())))
    cost = f"{_steps(runs[0]):,} steps, {ratio_:g} times those at {coarse.step:.3g} s"
    walls = [_wall_time(m) for m in runs]
    if all(w is not None for w in walls):
        cost += " (wall time of `vafts-sim`, start-up and log included: " + ", ".join(f"{w:.1f} s" for w in walls) + ")"
    return f"Reported step h = {study.nominal.step:.3g} s: {why}. A run at it takes {cost}."


def _steps(m: RunMetrics) -> int:
    """Communication steps the run took."""
    return int(m.run.summary.get("steps", 0))


def _wall_time(m: RunMetrics) -> float | None:
    """The run's wall-clock time [s] if its summary records it (not under ``log.reproducible``)."""
    wall = m.run.summary.get("wall_time_s")
    return None if wall is None else float(wall)


def _source(study: CollisionStudy) -> str:
    """Whether the collision metrics were computed on every step or on the log's samples."""
    runs = [m for c in study.cases for m in c.runs.values()]
    every = [m for m in runs if every_step(m.run, m.collision)]
    if len(every) == len(runs):
        return "Every collision metric is computed on every communication step (the runs' summary records)."
    logged = ", ".join(m.run.name for m in runs if m not in every)
    return (
        f"Collision metrics on every communication step for {len(every)} of {len(runs)} runs; from the log's "
        f"samples for {logged} (no every-step metrics in their summary)."
    )


def collision_section(study: CollisionStudy | None, table: Table) -> str:
    """The Collision section of REPORT.md: the nominal table, the step convergence and the robustness cases."""
    if study is None:
        return "No contact run."
    behind, depth = reference_behind_wall(study.nominal.runs[next(iter(study.nominal.runs))].run.config)
    period = reference_period(next(iter(study.nominal.runs.values())).run)
    parts = [
        table.caption,
        "",
        table.markdown(),
        "Files: [collision.md](collision.md), [collision.csv](collision.csv), [collision.tex](collision.tex); "
        "every case: [collision_cases.csv](collision_cases.csv); velocity profiles: "
        "[collision_velocity.csv](collision_velocity.csv).",
        "",
        f"{_source(study)} The reference x_r = phi(q_r) is behind the wall for {behind:.3f} s of each "
        f"{period:.3g} s period (up to {depth * 1e3:.1f} mm).",
        "",
        "### Step convergence",
        "",
    ]
    if study.series:
        parts += [
            "Each collision metric against the communication step h, which is also the controller's sample period "
            "T (docs/model.md, Sampling), as printed in the collision table. Converged from: the largest step from "
            "which the printed value equals that of every finer step. Last two changes: of the full-precision "
            "value between the three finest steps, and their ratio. All values: "
            "[collision_convergence.csv](collision_convergence.csv).",
            "",
            convergence_table(study).markdown(),
            _step_note(study),
        ]
    else:
        parts.append("No step series: no two cases that differ only in the step.")
    if study.plant_series:
        t = study.plant_series[0].step
        parts += [
            "",
            f"### Plant-step convergence at a fixed controller period T = {t:.3g} s",
            "",
            f"The same metrics with the controller's sample period fixed at T = h = {t:.3g} s and the plant's RK4 "
            "step h/n refined by its sub-steps n (`sim.substeps`; docs/model.md, Sampling): the series separates the "
            "discretisation error of the plant from the dependence of the sampled VAC on its period T. All values: "
            "[collision_convergence_fixed_period.csv](collision_convergence_fixed_period.csv).",
            "",
            convergence_table(study, fixed_period=True).markdown(),
            f"The verdicts below use the nominal case of the step series (h = T = {study.nominal.step:.3g} s) and "
            "hold each claim against every case, the fixed-T series' cases included.",
        ]
    parts += [
        "",
        "### Robustness cases",
        "",
        "Every case with both outer loops (labelled by what differs from the nominal case), the quantity each "
        "check of the collision claims measures there and the checks that fail; the claims above give, per "
        "check, in how many cases it holds and its smallest margin (verdict rule under *Analysis choices*).",
        "",
        cases_table(study).markdown() if study.compared else "No case with both outer loops.",
    ]
    return "\n".join(parts)


def _cases_frame(study: CollisionStudy) -> pd.DataFrame:
    """Every case and run with its settings that differ across cases and every collision metric (full precision)."""
    varying = sorted({k for c in study.cases for k in c.settings if c.settings[k] != study.nominal.settings.get(k)})
    rows = []
    for c in study.cases:
        for m in c.runs.values():
            rows.append(
                {
                    "case": c.label,
                    **{k: c.settings.get(k) for k in varying},
                    "outer_loop": m.run.outer_loop,
                    **m.collision,
                    "every_step": every_step(m.run, m.collision),
                    **_provenance(m),
                }
            )
    return pd.DataFrame(rows)


def _convergence_frame(series: Sequence[Case], converged: Mapping[tuple[str, str], int | None]) -> pd.DataFrame:
    """A series in long form: metric, outer loop, step, the plant step (where sub-steps refine it), value (full
    precision) and as printed."""
    refined = any(plant_step(c) != c.step for c in series)
    rows = [
        {
            "metric": key,
            "outer_loop": loop,
            "step": c.step,
            **({"plant_step": plant_step(c)} if refined else {}),
            "value": c.runs[loop].collision[key],
            "printed": _printed(c, loop, key),
        }
        for key, *_ in COLLISION_METRICS
        for loop in _loops(converged)
        for c in series
    ]
    return pd.DataFrame(rows)


def velocity_profiles(study: CollisionStudy | None) -> pd.DataFrame:
    """|v| and n . v of the nominal case's runs against the time since their first contact, side by side."""
    cols = []
    for m in nominal_runs(study):
        p = velocity_profile(m.run, m.collision["impact_time"])
        cols.append(p.add_prefix(f"{m.run.name}:"))
    return pd.concat(cols, axis=1) if cols else pd.DataFrame()


def nominal_runs(study: CollisionStudy | None) -> list[RunMetrics]:
    """The nominal case's runs that touched the wall (those the collision figures show)."""
    runs = study.nominal.runs.values() if study else ()
    return [m for m in runs if math.isfinite(m.collision["impact_time"])]


def write_collision(study: CollisionStudy | None, out: Path) -> Table:
    """collision.md/.csv/.tex (the nominal case), collision_cases.csv, collision_convergence.csv, the velocities."""
    table = collision_table(study)
    table.write(out)
    velocity_profiles(study).to_csv(out / "collision_velocity.csv", float_format="%.9g")
    if study is not None:
        _cases_frame(study).to_csv(out / "collision_cases.csv", index=False, float_format="%.9g")
        for name, series, conv in (
            ("collision_convergence", study.series, study.converged),
            ("collision_convergence_fixed_period", study.plant_series, study.plant_converged),
        ):
            if series:
                _convergence_frame(series, conv).to_csv(out / f"{name}.csv", index=False, float_format="%.9g")
    return table
