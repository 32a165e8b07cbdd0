"""``vafts-report <run or multirun directory> [--out DIR]``: tables, figures and REPORT.md from run logs (an
``experiment=sweep`` directory: its recorded lanes, ``lanes/<i>/``, are its runs).

REPORT.md sets the paper's claims beside the numbers of the runs found, each with a verdict that
is computed from the metrics by the rules below (never written by hand), and lists every file it
skipped with the reason, the provenance of each run and the deviations from the printed paper.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from vafts_cosim.analysis import fixed_time, long_horizon
from vafts_cosim.analysis.collision import collision_claims, collision_section, collision_study, write_collision
from vafts_cosim.analysis.figures import comparison_title, write_figures
from vafts_cosim.analysis.metrics import DIRECTION_WINDOW, RunMetrics, analyse
from vafts_cosim.analysis.real_robot import DRIFT_WINDOW, robot_tables, tuned
from vafts_cosim.analysis.runs import LINK_TOPIC, Run, Skipped, display_path, load_runs
from vafts_cosim.analysis.tables import LAW_NAMES, OUTER_LOOP_NAMES, Table, fixed, sci, write_tables
from vafts_cosim.analysis.verdicts import (
    NOT_EVALUATED,
    NOT_REPRODUCED,
    PARTLY,
    REPRODUCED,
    SIGNIFICANT,
    Claim,
    missing,
)
from vafts_cosim.paper import PAPER_BAND, PAPER_JOINT, PAPER_ROBOT_SETTLE, PAPER_T_MAX
from vafts_cosim.paths import DOCS_DIR

#: relative difference of our bound from the paper's within which the value counts as reproduced / close
BOUND_MATCH, BOUND_CLOSE = 0.01, 0.10
MODEL_DOC = DOCS_DIR / "model.md"
DEVIATIONS_HEADING = "## Deviations from the printed paper"
#: the paper's figures of Sections 5-6 and the run (law, q3(0), on the emulated robot or not) and figure kind
#: of our analogue
PAPER_FIGURES = (
    ("Fig. 8", "trajectory", "aftsmc", 0.55, False),
    ("Fig. 9", "error", "aftsmc", 0.55, False),
    ("Fig. 10", "trajectory", "aftsmc", 0.50, False),
    ("Fig. 11", "error", "aftsmc", 0.50, False),
    ("Fig. 12", "trajectory", "aftsmc", 0.65, False),
    ("Fig. 13", "error", "aftsmc", 0.65, False),
    ("Fig. 14", "trajectory", "smc", 0.55, False),
    ("Fig. 15", "error", "smc", 0.55, False),
    ("Fig. 19", "trajectory", "aftsmc", 0.55, True),
    ("Fig. 20", "error_mean", "aftsmc", 0.55, True),
    ("Fig. 21", "input", "aftsmc", 0.55, True),
    ("Fig. 22", "error_mean", "smc", 0.55, True),
)
#: figures embedded in REPORT.md (the others are linked)
EMBEDDED = (
    "tracking_error_comparison",
    "paper_q055_aftsmc_error",
    "collision_velocity",
    "real_robot_tuned_aftsmc_trajectory",
    "real_robot_tuned_aftsmc_error_mean",
    "real_robot_tuned_aftsmc_input",
    "real_robot_tuned_smc_error_mean",
    # the lesson: the exact-state gains on the sensed loop, the torque pinned at its limits
    "real_robot_aftsmc_input",
    "real_robot_sensitivity",
)
#: how every claim about the paper's real robot is labelled: ours ran on a model of it
EMULATED = "Real robot, emulated (not hardware)"

#: the fixed-time section's verdicts in the words of the claims table
FIXED_TIME_VERDICTS = {
    fixed_time.HOLDS: REPRODUCED,
    fixed_time.RESOLVED: PARTLY,
    fixed_time.FAILS: NOT_REPRODUCED,
    fixed_time.NOT_EVALUATED: NOT_EVALUATED,
}
#: ``metrics.over`` of a summary whose figures the engine computed on every step (not only the logged records)
EVERY_STEP = "every step"
#: the reason of a claim about t >= T_max whose runs all end earlier
BEFORE_T_MAX = "the runs end before T_max"


def _before_t_max(claim: str, paper: str, runs: Iterable[RunMetrics]) -> Claim:
    """A claim about t >= T_max that runs whose logs all end before T_max cannot show."""
    runs = list(runs)
    ends = ", ".join(sorted({f"{m.run.end:.3g}" for m in runs}))
    t_max = min(m.run.t_max for m in runs)
    return Claim(claim, paper, f"logs end at t = {ends} s, T_max = {t_max:.3g} s", NOT_EVALUATED, BEFORE_T_MAX)


def _reaching(runs: dict[float, RunMetrics]) -> dict[float, RunMetrics]:
    """The runs whose logs reach T_max."""
    return {q: m for q, m in runs.items() if m.run.reaches_t_max}


def _by_start(results: Sequence[RunMetrics], law: str) -> dict[float, RunMetrics]:
    """Tracking runs of ``law`` by q3(0) (the first of equal starts)."""
    out: dict[float, RunMetrics] = {}
    for m in results:
        if m.run.tracking and m.run.law == law:
            out.setdefault(m.run.q0[PAPER_JOINT - 1], m)
    return out


def _per_start(values: dict[float, str]) -> str:
    """``q3(0) = 0.50: value, ...`` in the order of the initial positions."""
    return ", ".join(f"q3(0) = {q:.2f}: {v}" for q, v in sorted(values.items()))


def _span(ratios: Sequence[float]) -> str:
    """``x1.17`` or ``x1.17 to x1.33``: the range of ratios as printed in verdicts."""
    lo, hi = min(ratios), max(ratios)
    return f"x{lo:.2f}" if f"{lo:.2f}" == f"{hi:.2f}" else f"x{lo:.2f} to x{hi:.2f}"


def _ratio_verdict(
    ratios: Sequence[float], subject: str, other: str, more: str = "larger", less: str = "smaller"
) -> tuple[str, str]:
    """Verdict on "``subject`` is significantly ``more`` than ``other``'s" from the ratios subject / other."""
    if all(r >= SIGNIFICANT for r in ratios):
        return REPRODUCED, f"{subject} is {more} by {_span(ratios)} (>= x{SIGNIFICANT:g} in every case)"
    if all(r > 1 for r in ratios):
        return PARTLY, f"{subject} is {more}, but only by {_span(ratios)} (< x{SIGNIFICANT:g})"
    if all(r < 1 for r in ratios):
        return NOT_REPRODUCED, f"{subject} is {less}: {_span(ratios)} of the {other}'s"
    return NOT_REPRODUCED, f"{subject} is not {more} in every case: {_span(ratios)} of the {other}'s"


def claim_bound(results: Sequence[RunMetrics]) -> Claim:
    """Our T_max bound against the paper's 5.95 s."""
    claim, paper = "Settling-time bound T_max of Theorem 1", f"T_max = T_s,max + T_e,max ~ {PAPER_T_MAX} s"
    runs = _by_start(results, "aftsmc")
    if not runs:
        return missing(claim, paper, "AFTSMC tracking run")
    bounds = {round(m.run.t_max, 6): m.run.bound for m in runs.values()}
    b = next(iter(bounds.values()))
    ours = (
        f"T_max = {b['T_max']:.3f} s = T_s,max {b['T_s_max']:.2e} s + T_e,max {b['T_e_max']:.3f} s "
        f"(lambda_min(M) = {b['lambda_min_M']:.3g} kg m^2 along the reference)"
    )
    if len(bounds) > 1:
        ours += f"; the runs' gains give {len(bounds)} different bounds"
    rel = (b["T_max"] - PAPER_T_MAX) / PAPER_T_MAX
    verdict = REPRODUCED if abs(rel) <= BOUND_MATCH else PARTLY if abs(rel) <= BOUND_CLOSE else NOT_REPRODUCED
    return Claim(
        claim, paper, ours, verdict, f"{rel:+.1%} from the paper's value (absolute exponent factors, deviation 8)"
    )


def claim_convergence(results: Sequence[RunMetrics], band: float) -> Claim:
    """Measured settling of e3 into the band against T_max."""
    claim = "Convergence within T_max from every initial position"
    paper = "the error converges for t >= T_max from q3(0) = 0.5, 0.55, 0.65 rad (Figs. 9, 11, 13)"
    started = _by_start(results, "aftsmc")
    if not started:
        return missing(claim, paper, "AFTSMC tracking run")
    runs = _reaching(started)
    if not runs:
        return _before_t_max(claim, paper, started.values())
    settle = {q: float(m.joint(PAPER_JOINT)["settling_time"]) for q, m in runs.items()}
    ours = f"e3 settles into +-{band:.3g} rad at " + _per_start({q: fixed(3)(s) + " s" for q, s in settle.items()})
    late = [q for q, m in runs.items() if not settle[q] <= m.run.t_max]
    if late:
        return Claim(
            claim,
            paper,
            ours,
            NOT_REPRODUCED,
            "not settled by T_max from q3(0) = " + ", ".join(f"{q:.2f}" for q in late),
        )
    worst = max(settle.values())
    t_max = min(m.run.t_max for m in runs.values())
    return Claim(
        claim, paper, ours, REPRODUCED, f"all settle by {worst:.3f} s, {t_max / worst:.1f} times faster than the bound"
    )


def claim_band(results: Sequence[RunMetrics], band: float) -> Claim:
    """max |e| after T_max against the paper's +-1.65e-2 rad."""
    claim = f"Steady error band +-{band:.3g} rad"
    paper = f"after T_max the error stays within (-{band:.3g}, {band:.3g}) rad (Fig. 9)"
    started = _by_start(results, "aftsmc")
    if not started:
        return missing(claim, paper, "AFTSMC tracking run")
    runs = {
        q: m for q, m in _reaching(started).items() if math.isfinite(m.joint(PAPER_JOINT)["max_abs_error_after_t_max"])
    }
    if not runs:
        return _before_t_max(claim, paper, started.values())
    logged = {q: float(m.joint(PAPER_JOINT)["max_abs_error_after_t_max"]) for q, m in runs.items()}
    every = {q: _summary_after(m.run) for q, m in runs.items()}
    ours = "max |e3|, t >= T_max: " + _per_start(
        {
            q: sci(v) + " rad" + (f" (every step: {sci(every[q])})" if every[q] is not None else "")
            for q, v in logged.items()
        }
    )
    worst = max([*logged.values(), *(v for v in every.values() if v is not None)])
    joints = max(m.all_joints()["max_abs_error_after_t_max"] for m in runs.values())
    if worst < band:
        return Claim(
            claim,
            paper,
            ours,
            REPRODUCED,
            f"inside the band by a factor {band / worst:.0f} (all joints: max {sci(joints)} rad)",
        )
    return Claim(claim, paper, ours, NOT_REPRODUCED, f"max |e3| = {sci(worst)} rad leaves the band")


def _summary_after(run: Run) -> float | None:
    """max |e3| for t >= T_max over every step, from the run's summary record, where the run computed it so."""
    metrics = run.summary.get("metrics") or {}
    after = metrics.get("max_abs_error_after_t_max")
    return float(after[PAPER_JOINT - 1]) if after and metrics.get("over") == EVERY_STEP else None


def _law_pairs(results: Sequence[RunMetrics]) -> dict[float, tuple[RunMetrics, RunMetrics]]:
    """(AFTSMC, SMC) tracking runs with the same q3(0)."""
    fast, slow = _by_start(results, "aftsmc"), _by_start(results, "smc")
    return {q: (fast[q], slow[q]) for q in sorted(fast.keys() & slow.keys())}


def _pairs_after(results: Sequence[RunMetrics]) -> dict[float, tuple[RunMetrics, RunMetrics]]:
    """The (AFTSMC, SMC) pairs whose logs both reach T_max."""
    return {q: p for q, p in _law_pairs(results).items() if all(m.run.reaches_t_max for m in p)}


def _law_claim(
    results: Sequence[RunMetrics],
    claim: str,
    paper: str,
    metrics: Sequence[tuple[str, str]],
    value: Callable[[RunMetrics, str], float],
    after_t_max: bool,
) -> Claim:
    """SMC over AFTSMC ratios of ``metrics`` (key, label) per q3(0), judged by :func:`_ratio_verdict`;
    ``after_t_max``: of the pairs whose logs reach T_max."""
    everyone = _law_pairs(results)
    if not everyone:
        return missing(claim, paper, "AFTSMC and SMC pair with the same q3(0)")
    pairs = _pairs_after(results) if after_t_max else everyone
    if not pairs:
        return _before_t_max(claim, paper, (m for p in everyone.values() for m in p))
    parts, ratios = [], []
    for key, label in metrics:
        r = [value(slow, key) / value(fast, key) for fast, slow in pairs.values()]
        parts.append(f"{label} {_span(r)}")
        ratios += r
    ours = "SMC / AFTSMC: " + "; ".join(parts) + f" (q3(0) = {', '.join(f'{q:.2f}' for q in pairs)})"
    return Claim(claim, paper, ours, *_ratio_verdict(ratios, "the SMC's error", "AFTSMC"))


def _joint3(m: RunMetrics, key: str) -> float:
    """Metric ``key`` of the paper's joint."""
    return float(m.joint(PAPER_JOINT)[key])


def claim_smc_steady(results: Sequence[RunMetrics]) -> Claim:
    """SMC against AFTSMC after T_max: the paper's Table 1 and Figs. 14-15 claim."""
    return _law_claim(
        results,
        "SMC against AFTSMC, t >= T_max",
        "the traditional SMC's tracking error is significantly higher (Figs. 14-15, Table 1)",
        (("max_abs_error_after_t_max", "max |e3|"), ("mean_abs_error_after_t_max", "mean |e3|")),
        _joint3,
        after_t_max=True,
    )


def claim_smc_whole(results: Sequence[RunMetrics]) -> Claim:
    """SMC against AFTSMC over the whole run, the transient included."""
    return _law_claim(
        results,
        "SMC against AFTSMC, whole run",
        "the SMC's error is higher, also before T_max (Fig. 15 against Fig. 9)",
        (("mean_abs_error", "mean |e3|"), ("rms_error", "RMS e3")),
        _joint3,
        after_t_max=False,
    )


def claim_direction(results: Sequence[RunMetrics]) -> Claim:
    """Whether the SMC's error concentrates at the reference's direction changes, more than the AFTSMC's."""
    claim = "SMC worst at direction changes"
    paper = "the SMC tracks unsatisfactorily when the direction of motion changes (Fig. 14)"
    everyone = _law_pairs(results)
    if not everyone:
        return missing(claim, paper, "AFTSMC and SMC pair with the same q3(0)")
    pairs = _pairs_after(results)
    if not pairs:
        return _before_t_max(claim, paper, (m for p in everyone.values() for m in p))
    key = "direction_change_ratio"
    slow = [_joint3(s, key) for _, s in pairs.values()]
    fast = [_joint3(f, key) for f, _ in pairs.values()]
    ours = (
        f"mean |e3| within +-{DIRECTION_WINDOW:.0%} of a period of a direction change over mean |e3| elsewhere "
        f"(t >= T_max): SMC {_span(slow)}, AFTSMC {_span(fast)}"
    )
    if all(s > 1 and s > f for s, f in zip(slow, fast, strict=True)):
        return Claim(
            claim, paper, ours, REPRODUCED, "the SMC's error is larger at direction changes, more so than the AFTSMC's"
        )
    if all(s > 1 for s in slow):
        return Claim(
            claim, paper, ours, PARTLY, "the SMC's error is larger at direction changes, but no more than the AFTSMC's"
        )
    return Claim(claim, paper, ours, NOT_REPRODUCED, "the SMC's error is not larger at direction changes")


def _robot_rows(results: Sequence[RunMetrics]) -> list[dict[str, Any]]:
    """The emulated robot's Table 1 rows the verdicts use: those with the gains tuned on the sensed loop when there
    are any (as the paper adjusted its parameters on the robot, Section 6.2), else all."""
    rows = robot_tables(results)["table1_real_robot"].rows
    return [r for r in rows if r["tuned"]] or list(rows)


def _robot_pairs(results: Sequence[RunMetrics]) -> list[tuple[dict[str, Any], dict[str, Any]]]:
    """(AFTSMC, SMC) rows of the emulated robot's table with the same gains, start, friction level and mismatch size."""
    rows = _robot_rows(results)
    key = ("gains", "q3_0", "friction_scale", "mismatch_size")
    fast = {tuple(r[k] for k in key): r for r in reversed(rows) if r["law"] == "aftsmc"}
    slow = {tuple(r[k] for k in key): r for r in reversed(rows) if r["law"] == "smc"}
    return [(fast[c], slow[c]) for c in sorted(fast.keys() & slow.keys())]


def claim_robot_max(results: Sequence[RunMetrics]) -> Claim:
    """Table 1: the SMC's maximum error on the robot is larger."""
    claim = f"{EMULATED}: SMC's maximum error"
    paper = "the traditional SMC's maximum tracking error is larger (Table 1)"
    pairs = _robot_pairs(results)
    if not pairs:
        return missing(claim, paper, "AFTSMC and SMC pair on the emulated robot")
    after = [s["max_abs_error_after_settle"] / f["max_abs_error_after_settle"] for f, s in pairs]
    whole = [s["max_abs_error"] / f["max_abs_error"] for f, s in pairs]
    ours = (
        f"{pairs[0][0]['gains']}: SMC / AFTSMC max |e3|, t >= {PAPER_ROBOT_SETTLE:g} s: {_span(after)}; over the "
        f"whole run (the common start error included): {_span(whole)}"
    )
    return Claim(claim, paper, ours, *_ratio_verdict(after, "the SMC's max error", "AFTSMC"))


def claim_robot_mean(results: Sequence[RunMetrics]) -> Claim:
    """Section 6.2: the AFTSMC's running mean settles after about 5 s, the SMC's shows no convergence trend."""
    claim = f"{EMULATED}: running mean of the error"
    paper = (
        f"the AFTSMC's mean error converges to a steady value after about {PAPER_ROBOT_SETTLE:g} s (Fig. 20); the "
        "SMC's has no obvious convergence trend (Fig. 22, Table 1)"
    )
    pairs = _robot_pairs(results)
    if not pairs:
        return missing(claim, paper, "AFTSMC and SMC pair on the emulated robot")
    ours = "; ".join(
        f"{f['gains']}: running mean over the last {DRIFT_WINDOW:g} s, drift (peak-to-peak): "
        f"AFTSMC {sci(f['mean_drift'])} rad, SMC {sci(s['mean_drift'])} rad; "
        f"trend: AFTSMC {sci(f['mean_trend'])} rad, SMC {sci(s['mean_trend'])} rad"
        for f, s in pairs
    )
    ratios = [s["mean_drift"] / f["mean_drift"] for f, s in pairs]
    return Claim(claim, paper, ours, *_ratio_verdict(ratios, "the SMC's running-mean drift", "AFTSMC"))


def claim_robot_against_simulation(results: Sequence[RunMetrics]) -> Claim:
    """Section 6.2: on the robot the AFTSMC's error is larger than in simulation."""
    claim = f"{EMULATED}: error against simulation"
    paper = "the real robot's tracking error is slightly larger and less regular than the simulated one (Figs. 9, 20)"
    robot = [f for f, _ in _robot_pairs(results)] or [r for r in _robot_rows(results) if r["law"] == "aftsmc"]
    sim = _by_start([m for m in results if not m.run.emulation], "aftsmc")
    sim = {q: m for q, m in sim.items() if math.isfinite(_joint3(m, "max_abs_error_after_t_max"))}
    if not robot or not sim:
        return missing(claim, paper, "AFTSMC run on the emulated robot and simulated run after T_max")
    pairs = [(r, sim[r["q3_0"]]) for r in robot if r["q3_0"] in sim]
    if not pairs:
        return missing(claim, paper, "emulated and simulated AFTSMC runs from the same q3(0)")
    ratios = [r["max_abs_error_after_settle"] / _joint3(m, "max_abs_error_after_t_max") for r, m in pairs]
    ours = "; ".join(
        f"{r['gains']}: max |e3|: emulated robot (t >= {PAPER_ROBOT_SETTLE:g} s) "
        f"{sci(r['max_abs_error_after_settle'])} rad, "
        f"simulation (t >= T_max) {sci(_joint3(m, 'max_abs_error_after_t_max'))} rad"
        for r, m in pairs
    )
    return Claim(claim, paper, ours, *_ratio_verdict(ratios, "the emulated robot's error", "simulation's"))


def claims(results: Sequence[RunMetrics], band: float) -> list[Claim]:
    """Every claim of Sections 5-6 the runs can be held against, with its verdict.

    Simulations of the paper's model answer the claims of Sections 5 and 6.1; runs on the emulated robot
    (docs/model.md, Real-robot emulation) answer those of Section 6.2, labelled as emulations.
    """
    sim = [m for m in results if not m.run.emulation]
    return [
        claim_bound(sim),
        claim_convergence(sim, band),
        claim_band(sim, band),
        claim_smc_steady(sim),
        claim_smc_whole(sim),
        claim_direction(sim),
        *collision_claims(sim),
        claim_robot_max(results),
        claim_robot_mean(results),
        claim_robot_against_simulation(results),
    ]


def _figure_stem(results: Sequence[RunMetrics], kind: str, law: str, q3: float, emulated: bool) -> str | None:
    """Stem of our figure ``kind`` for the single tracking run of ``law`` from ``q3`` (emulated or not), if any."""
    # on the emulated robot, the runs with the gains tuned on the sensed loop first (docs/model.md D33)
    for m in sorted(results, key=lambda m: not tuned(m.run)):
        run = m.run
        single = run.tracking and run.emulation == emulated and run.own_figures
        if single and run.law == law and abs(run.q0[PAPER_JOINT - 1] - q3) < 1e-9:
            return f"{run.name}_{kind}"
    return None


def _figure_links(stem: str) -> str:
    """Markdown links to the PNG and PDF of ``stem``."""
    return f"[png](figures/{stem}.png), [pdf](figures/{stem}.pdf)"


def figures_section(results: Sequence[RunMetrics], written: Sequence[Path]) -> str:
    """The paper's figures against ours (linked), then the key figures embedded."""
    stems = {p.stem for p in written}
    rows = []
    for label, kind, law, q3, emulated in PAPER_FIGURES:
        stem = _figure_stem(results, kind, law, q3, emulated)
        where = ", emulated robot (not hardware)" if emulated else ""
        what = f"{LAW_NAMES[law]}, q3(0) = {q3:.2f} rad{where}, {kind.replace('_', ' ')}"
        rows.append(
            f"| {label} | {what} | " + (f"`{stem}` ({_figure_links(stem)})" if stem in stems else "no run") + " |"
        )
    loops = {m.run.outer_loop for m in results if m.collision is not None}
    outer = (
        "VAC against constant admittance"
        if {"vac", "fixed_admittance"} <= loops
        else ", ".join(OUTER_LOOP_NAMES.get(x, x) for x in sorted(loops))
    )
    for label, stem, what in (
        ("Fig. 18", "collision_velocity", f"|velocity| after the collision, {outer}"),
        ("-", "collision_force", "contact force and admittance damping after the collision"),
        ("-", "tracking_error_comparison", f"joint-3 |e|, {comparison_title(results)}, per q3(0)"),
        ("-", "real_robot_sensitivity", "emulated robot: joint-3 |e| after 5 s against friction and model mismatch"),
    ):
        rows.append(
            f"| {label} | {what.replace('|', chr(92) + '|')} | "
            + (f"`{stem}` ({_figure_links(stem)})" if stem in stems else "no run")
            + " |"
        )
    embedded = [f"![{s}](figures/{s}.png)" for s in EMBEDDED if s in stems]
    others = sorted(stems - set(EMBEDDED))
    return "\n".join(
        [
            "| paper | what | ours |",
            "|---|---|---|",
            *rows,
            "",
            *embedded,
            "",
            f"All figures ({len(stems)}, PNG and PDF) are in `figures/`: " + ", ".join(f"`{s}`" for s in others) + ".",
        ]
    )


def _ms(seconds: float | None) -> str:
    """``0.123`` [ms], or ``-`` for no value."""
    return "-" if seconds is None else f"{seconds * 1e3:.3f}"


#: the columns of the hardware-link table: heading and the cell of one link's summary ``t``
LINK_COLUMNS: tuple[tuple[str, Callable[[dict], str]], ...] = (
    ("loop", lambda t: str(t.get("loop"))),
    ("steps", lambda t: str(t["steps"])),
    ("missed (deadline or slip)", lambda t: f"{t['missed_steps']} ({t['miss_fraction']:.3%})"),
    ("allowed", lambda t: f"{t['max_miss_fraction']:.3%}"),
    ("slips", lambda t: str(t["slips"])),
    ("held states", lambda t: str(t["held_states"])),
    ("round trip p50 / p99 / max [ms]", lambda t: " / ".join(_ms(t[f"latency_{q}_s"]) for q in ("p50", "p99", "max"))),
    ("least slack [ms]", lambda t: _ms(t["slack_min_s"])),
)


def link_section(results: Sequence[RunMetrics], written: Sequence[Path]) -> str | None:
    """Timing of the runs through a hardware link (summary ``link`` and the /link figures); None without any."""
    runs = [m.run for m in results if LINK_TOPIC in m.run.topics]
    if not runs:
        return None
    stems = {p.stem for p in written}
    head = ["run", "status", "link", *(h for h, _ in LINK_COLUMNS)]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in runs:
        for name, t in (r.summary.get("link") or {}).items():
            cells = [r.name, str(r.summary.get("status")), name, *(cell(t) for _, cell in LINK_COLUMNS)]
            lines.append("| " + " | ".join(cells) + " |")
    figures = [s for r in runs for s in (f"{r.name}_link_latency", f"{r.name}_link_slack") if s in stems]
    return "\n".join(
        [
            "From each run's summary (`link`: every step, whatever `log.every`) and its `/link` channel (the figures). "
            "A run ends `degraded` when its missed fraction exceeds the allowed one (docs/hardware-link.md).",
            "",
            *lines,
            "",
            *(f"![{s}](figures/{s}.png)" for s in figures),
        ]
    )


def swept_text(results: Sequence[RunMetrics]) -> str:
    """The keys swept among the runs (from their recorded overrides), as a sentence."""
    keys = list(dict.fromkeys(k for m in results for k in m.run.swept))
    if not keys:
        return "No key was swept: the runs share their overrides."
    return (
        "Swept keys (overrides whose values differ among the runs, or that a multirun swept): "
        + ", ".join(f"`{k}`" for k in keys)
        + ". Runs of the same scenario, controller and outer loop are named by the values that tell them apart."
    )


def robot_section(results: Sequence[RunMetrics], tables: dict[str, Table], out: Path) -> str:
    """The emulated robot: what it adds to the paper's model, the Table 1 analogue, the controller's model error."""
    robot, sweep = tables["table1_real_robot"], tables["real_robot_sensitivity"]
    if not robot.rows and not sweep.rows:
        return "No run on the emulated robot."
    doc = Path(os.path.relpath(MODEL_DOC, out.resolve())).as_posix()
    lines = [
        "Every number here comes from an emulation, not from hardware: the paper's Omni model with joint friction, "
        "end stops, the 1 kHz servo loop and torque limits, and a controller whose model k1..k10 is off by a seeded "
        f"relative error ([docs/model.md]({doc}#real-robot-emulation)).",
        "",
        robot.caption,
        "",
        robot.markdown() if robot.rows else "No single run on the emulated robot.",
    ]
    for m in results:
        if m.run.emulation and m.run.tracking and m.run.own_figures:
            used = m.run.provenance.get("controller_model") or {}
            if used:
                e = ", ".join(f"{v:+.3f}" for v in used["relative_error"])
                lines.append(f"- `{m.run.name}`: the controller's k_i = k_i (1 + e_i), e = [{e}].")
    lines += [
        "",
        f"Files: [table1_real_robot.md](table1_real_robot.md), [.csv](table1_real_robot.csv), "
        f"[.tex](table1_real_robot.tex); the sensitivity sweep ({len(sweep.rows)} runs): "
        "[real_robot_sensitivity.md](real_robot_sensitivity.md), [.csv](real_robot_sensitivity.csv), "
        "[.tex](real_robot_sensitivity.tex).",
    ]
    return "\n".join(lines)


def runs_section(results: Sequence[RunMetrics]) -> str:
    """Provenance of each run: directory, its swept values, config hash, commit, step, horizon, decimation, versions."""
    keys = list(dict.fromkeys(k for m in results for k in m.run.swept))
    lines = [
        swept_text(results),
        "",
        "| run | status | directory | "
        + "".join(f"{k} | " for k in keys)
        + "config sha256 | git commit | step [s] | horizon [s] | logged every [s] |",
        "|---|---|---|" + "---|" * len(keys) + "---|---|---|---|---|",
    ]
    versions: dict[str, set[str]] = {}
    for m in results:
        r, p = m.run, m.run.provenance
        commit = str(p.get("git_commit", "not recorded"))[:10] + (" (dirty)" if p.get("git_dirty") is True else "")
        every = float(r.config.sim.step) * int(r.config.log.every)
        swept = "".join(f"`{r.swept.get(k, '')}` | " for k in keys)
        status = r.status if r.status == "ok" else f"{r.status}, logged to t = {r.end:.4g} s (salvaged)"
        lines.append(
            f"| {r.name} | {status} | `{display_path(r.directory)}` | {swept}`{r.config_sha256[:16]}` | {commit} | "
            f"{float(r.config.sim.step):.3g} | {float(r.config.sim.duration):g} | {every:.3g} |"
        )
        for k, v in (p.get("versions") or {}).items():
            versions.setdefault(k, set()).add(str(v))
    if versions:
        lines += ["", "Versions: " + ", ".join(f"{k} {'/'.join(sorted(v))}" for k, v in sorted(versions.items())) + "."]
    return "\n".join(lines)


def deviations_section(out: Path) -> str:
    """The deviations table of docs/model.md (linked), as it stands when the report is written."""
    if not MODEL_DOC.is_file():
        return f"`{MODEL_DOC}` is not available: see docs/model.md of the project."
    text = MODEL_DOC.read_text()
    start = text.find(DEVIATIONS_HEADING)
    body = text[start + len(DEVIATIONS_HEADING) :] if start >= 0 else ""
    body = re.split(r"\n## ", body)[0].strip()
    link = Path(os.path.relpath(MODEL_DOC, out.resolve())).as_posix()
    return f"From [docs/model.md]({link}#deviations-from-the-printed-paper) (the equations as implemented):\n\n{body}"


def choices_section(results: Sequence[RunMetrics], band: float) -> str:
    """The analysis choices behind the numbers above."""
    every = sorted({float(m.run.config.sim.step) * int(m.run.config.log.every) for m in results})
    return "\n".join(
        [
            f"- Every metric comes from the MCAP logs, whose records are decimated to one per "
            f"{', '.join(f'{e:.3g}' for e in every)} s (`log.every`). Where a run's summary record states its "
            f"figures over every step (`metrics.over: {EVERY_STEP}`), max |e| after T_max is quoted from it beside "
            "the logged one; a summary over the logged records only would repeat the same number, so it is not quoted.",
            "- Claims about t >= T_max are not evaluated on runs whose logs end before T_max; copies of one run (the "
            "same config hash) count once (the others are listed under *Skipped logs*).",
            "- A run's config hash is the SHA-256 of its logged config without the subtrees it does not read ("
            + (", ".join(f"`{k}`" for k in sorted({k for m in results for k in m.run.ignored})) or "none")
            + "), so that it identifies what the run computed.",
            "- T_max is evaluated per run from its logged gains (`vafts_cosim.settling.settling_bound`, lambda_min(M) "
            "over one reference period).",
            "- The tracking error is the controller's e = x - x_d (19), logged on `/controller`; means are over the "
            "logged samples; the settling time is the first sample from which |e| stays within the band "
            f"({band:.3g} rad) to the end of the run.",
            "- Running mean (Figs. 20, 22 analogues): trailing, over one reference period.",
            f"- Direction changes: sign changes of the reference velocity; 'near' is within +-{DIRECTION_WINDOW:.0%} "
            "of a reference period.",
            "- Collision metrics (docs/model.md, Collision metrics): contact while |F| > 0; the impulse is the "
            "trapezoidal integral of |F|; the velocities are the end effector's, n the wall normal; computed by "
            "each run on every communication step into its summary record (from the log's samples for a run "
            "without them: the Collision section says which).",
            "- Collision cases: runs equal but for the outer loop; the step series, the reported step and the "
            "robustness cases as in the Collision section. Verdict rule of the collision claims: reproduced when "
            "every check holds in every case, not reproduced when none holds in any, else partly reproduced with "
            "the failing cases named.",
            f"- Verdicts: 'significantly' larger means a ratio >= {SIGNIFICANT:g}; the bound counts as reproduced "
            f"within {BOUND_MATCH:.0%} of the paper's value and as partly reproduced within {BOUND_CLOSE:.0%}.",
            "- The paper does not say from which q3(0) its SMC figures start: our Figs. 14, 15 and 22 analogues use "
            "q3(0) = 0.55 rad, its first comparison group.",
            "- Figs. 19-22 and Table 1 are real-robot results in the paper; their analogues here run on an emulated "
            "robot (the paper's model with friction, end stops and a mismatched controller model, docs/model.md, "
            "Real-robot emulation), never on hardware. As Section 6.2 does, they judge the error after "
            f"{PAPER_ROBOT_SETTLE:g} s; "
            "the running mean is the Figs. 20, 22 one, its drift the peak-to-peak over the last "
            f"{DRIFT_WINDOW:g} s and its trend the least-squares change there. Runs of a sweep of the emulated robot "
            "(the jobs of a Hydra multirun, the recorded lanes of an ensemble sweep) go to the sensitivity table and "
            "figure only.",
        ]
    )


def claim_rows(
    results: Sequence[RunMetrics],
    band: float,
    experiments: Sequence[fixed_time.Group],
    long_runs: tuple[list[long_horizon.LongRun], float] | None,
) -> list[str]:
    """The claims table's rows: the runs' claims, the fixed-time experiment's and the long horizons' in their place."""
    rows = [c.row() for c in claims(results, band)]
    fixed_claim = fixed_time.claim_row(experiments)
    if fixed_claim is not None:
        claim, paper, ours, verdict, reason = fixed_claim
        rows.insert(2, Claim(claim, paper, ours, FIXED_TIME_VERDICTS[verdict], f"{verdict}: {reason}").row())
    if long_runs is not None:
        rows.insert(3, long_horizon.claim(*long_runs).row())
    return rows


def write_report(
    results: Sequence[RunMetrics],
    skipped: Sequence[Skipped],
    source: Path,
    band: float,
    out: Path,
    tables: dict[str, Table],
    figures: Sequence[Path],
    experiments: Sequence[fixed_time.Group] = (),
    skipped_experiments: Sequence[Skipped] = (),
    long_runs: tuple[list[long_horizon.LongRun], float] | None = None,
) -> Path:
    """REPORT.md in ``out``."""
    header = "| claim | paper | ours | verdict |\n|---|---|---|---|\n"
    skipped_text = "\n".join(f"- {s.line()}" for s in skipped) or "None."
    rows = claim_rows(results, band, experiments, long_runs)
    long_figure = next((f for f in figures if f.stem == "long_horizon" and f.suffix == ".png"), None)
    parts = [
        "# Reproduction report: Gao, Ma, Zhang, Zhou, Robotica 2024",
        "",
        f"Generated by `vafts-report {display_path(source)} --out {display_path(out)}` from {len(results)} run log(s); "
        "every number below is "
        "computed from those logs, and every verdict by the rules under *Analysis choices*. Do not edit: rerun "
        "`make reproduce` (or `vafts-report`).",
        "",
        swept_text(results),
        "",
        "## Claims",
        "",
        header + "\n".join(rows),
        "",
        "## Table 1 analogue",
        "",
        tables["table1"].caption,
        "",
        tables["table1"].markdown() if tables["table1"].rows else "No tracking run.",
        "Files: [table1.md](table1.md), [table1.csv](table1.csv), [table1.tex](table1.tex); every metric of every run "
        "and joint: [metrics.csv](metrics.csv).",
        "",
        "## Collision",
        "",
        collision_section(collision_study(results), tables["collision"]),
        "",
        "## Real robot, emulated (Section 6.2)",
        "",
        robot_section(results, tables, out),
        "",
        "## Fixed-time verification",
        "",
        fixed_time.section(experiments, skipped_experiments),
        "",
        *(["## Long horizons", "", long_horizon.section(*long_runs, long_figure), ""] if long_runs else []),
        *(["## Hardware link", "", link, ""] if (link := link_section(results, figures)) else []),
        "## Figures",
        "",
        figures_section(results, figures),
        "",
        "## Runs",
        "",
        runs_section(results),
        "",
        "## Skipped logs",
        "",
        skipped_text,
        "",
        "## Analysis choices",
        "",
        choices_section(results, band),
        "",
        "## Deviations from the printed paper",
        "",
        deviations_section(out),
        "",
    ]
    path = out / "REPORT.md"
    path.write_text("\n".join(parts))
    return path


def report(
    source: Path, out: Path, band: float = PAPER_BAND, salvage: bool = False
) -> tuple[list[Path], list[Run], list[Skipped]]:
    """Analyse the runs under ``source`` into ``out`` (tables, figures, REPORT.md): files written, runs, skipped.

    ``salvage``: also the records of runs cut short (killed, interrupted, a log that could not be finished).
    Experiment directories (``experiment=fixed_time``) go to the fixed-time section.
    """
    runs, skipped = load_runs(source, salvage)
    found, skipped_experiments = fixed_time.find_experiments(source)
    if not runs and not found:
        return [], runs, [*skipped, *skipped_experiments]
    experiments = fixed_time.group_experiments(found)
    results = [analyse(r, band) for r in runs]
    out.mkdir(parents=True, exist_ok=True)
    fig_dir = out / "figures"
    for old in (*fig_dir.glob("*.png"), *fig_dir.glob("*.pdf")) if fig_dir.is_dir() else ():
        old.unlink()
    tables = write_tables(results, out) | {"collision": write_collision(collision_study(results), out)}
    for name, table in robot_tables(results).items():
        table.write(out)
        tables[name] = table
    fixed_time.write_tables(experiments, out)
    figures = write_figures(results, band, fig_dir) + fixed_time.write_figures(experiments, fig_dir)
    long_runs = long_horizon.load(source)
    if long_runs is not None:
        figures.append(long_horizon.figure(long_runs[0], fig_dir))
    path = write_report(
        results, skipped, source, band, out, tables, figures, experiments, skipped_experiments, long_runs
    )
    written = [*sorted(out.glob("*.md")), *sorted(out.glob("*.csv")), *sorted(out.glob("*.tex")), out / "table1.json"]
    written += [*sorted((out / "error_curves").glob("*.csv")), *figures]
    return [path, *[p for p in written if p != path]], runs, [*skipped, *skipped_experiments]


def io_problem(exc: OSError, out: Path) -> str:
    """One line for an I/O error of the report: the file, what the OS said, and whether it is under ``--out``."""
    where = exc.filename if exc.filename is not None else out
    inside = Path(str(where)).absolute().is_relative_to(out.absolute())
    what = f"cannot write the report to {out}" if inside else f"cannot read {where}"
    return f"{what}: {exc.strerror or exc}" + (f" ({where})" if inside and Path(str(where)) != out else "")


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: exit 0 when at least one run was analysed, 1 when none could be, 2 for a bad path (also an
    output directory that cannot be written)."""
    parser = argparse.ArgumentParser(prog="vafts-report", description=__doc__.splitlines()[0])
    parser.add_argument(
        "source", type=Path, help="a run directory of vafts-sim, or a directory of them (multirun, ensemble sweep)"
    )
    parser.add_argument("--out", type=Path, default=None, help="output directory (default: SOURCE/report)")
    parser.add_argument("--band", type=float, default=PAPER_BAND, help=f"error band [rad] (default {PAPER_BAND:g})")
    parser.add_argument(
        "--salvage",
        action="store_true",
        help="also analyse what runs cut short logged (killed: the complete chunks of the log; interrupted)",
    )
    args = parser.parse_args(argv)
    if not args.source.is_dir():
        print(f"vafts-report: {args.source} is not a directory", file=sys.stderr)
        return 2
    out = args.out or args.source / "report"
    try:
        written, runs, skipped = report(args.source, out, args.band, args.salvage)
    except OSError as exc:
        print(f"vafts-report: {io_problem(exc, out)}", file=sys.stderr)
        return 2
    for s in skipped:
        print(f"skipped {s.line()}", file=sys.stderr)
    if not written:
        print(f"vafts-report: no usable run log under {args.source}", file=sys.stderr)
        return 1
    print(
        f"analysed {len(runs)} run(s) under {args.source}, skipped {len(skipped)}; wrote {len(written)} files "
        f"to {out} ({out / 'REPORT.md'})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
