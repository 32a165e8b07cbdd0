"""The ensemble executor: N lanes of one graph of native blocks, W lanes per vector, metrics and status per lane.

A lane is one run of the config's graph with its own values of non-structural keys (initial state,
gains, plant parameters, friction scale, mismatch, wall stiffness and damping, the step): one row
of a lane table (pandas, one column per config key, :data:`LANE_KEYS`). The graph is composed once
(the fused loop's :func:`~vafts_cosim.engines.fused.compose`), the parameters a per-lane input and the modes
and switched-off effects every lane shares folded, as the fused loop folds them. The composed period and
the running metrics (:class:`_Account`) are emitted as lane kernels (:mod:`vafts_cosim.engines.simd`)
and chained by ``c/ensemble_run.c``, which checks every record with the stop policy's record rules
(``c/stop_rules.h``) and every step with the blocks' invariants. A lane's status and message come
from the same :class:`~vafts_cosim.stop.StopPolicy` and invariant messages as a single run.

Per lane the result is one table row: the lane's columns, ``status``, ``message``, ``steps`` and the
metrics. Chosen lanes also hand every record to a sink (e.g. a decimated MCAP log), the records of
``engine=native`` bit for bit at width 1.
"""

from __future__ import annotations

import atexit
import contextlib
import ctypes
import fnmatch
import math
import os
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, replace
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np
import pandas as pd
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import ValidationError

from vafts_cosim.blocks.spec import substep_count
from vafts_cosim.codegen import c_double_p, compile_c
from vafts_cosim.codegen.mathlib import check_math, math_of
from vafts_cosim.engines import simd
from vafts_cosim.engines.fused import Composition, block_values, check_failure, compose, initial_failure, initial_vector
from vafts_cosim.engines.python import RecordSink
from vafts_cosim.engines.select import stop_policy
from vafts_cosim.errors import ConfigError
from vafts_cosim.graph.names import elements
from vafts_cosim.graph.schedule import Schedule, lower
from vafts_cosim.graph.spec import GraphSpec, graph_spec
from vafts_cosim.observers.contact import REBOUND_WINDOW
from vafts_cosim.paper import PAPER_BAND
from vafts_cosim.stop import Outcome, StopPolicy, at

#: config keys a lane may set (fnmatch patterns; a list key also element by element, ``scenario.q0[1]``):
#: everything that only changes numbers of the composed graph. Any other key changes its structure (the
#: graph, a mode, the sub-steps): a Hydra multirun runs those.
LANE_KEYS = (
    "scenario.q0",
    "scenario.qd0",
    "sim.step",
    "sim.duration",
    "controller.aftsmc.*",
    "controller.smc.*",
    "controller.torque_limit",
    "controller.model.k",
    "controller.model.link_lengths",
    "controller.model.mismatch.size",
    "controller.model.mismatch.seed",
    "controller.model.mismatch.direction",
    "controller.remedy.delta",
    "controller.remedy.sigma",
    "controller.remedy.theta_max",
    "plant.k",
    "plant.link_lengths",
    "plant.friction.scale",
    "plant.friction.viscous",
    "plant.friction.coulomb",
    "plant.friction.velocity",
    "plant.disturbance.*",
    "plant.end_stops.stiffness",
    "plant.end_stops.damping",
    "scenario.contact.stiffness",
    "scenario.contact.damping",
    "scenario.contact.offset",
    "scenario.reference.*",
    "sensor.counts",
    "sensor.cutoff",
    "outer_loop.params.*",
)
#: lane status codes of c/ensemble_run.c
RUNNING, COMPLETED, RULE, INVARIANT, EMPTY = 0, 1, 2, 3, -1
_ELEMENT = re.compile(r"^(?P<key>[A-Za-z0-9_.]+)\[(?P<index>\d+)\]$")


def lane_key(column: str) -> tuple[str, int | None]:
    """``(key, element)`` of a lane-table column (``scenario.q0[1]`` -> ``("scenario.q0", 1)``)."""
    m = _ELEMENT.match(column)
    return (m["key"], int(m["index"])) if m else (column, None)


def check_columns(cfg: DictConfig, columns: Sequence[str]) -> None:
    """Each column must be a lane key of ``cfg`` (one-line ConfigError naming the valid keys otherwise)."""
    for column in columns:
        key, index = lane_key(str(column))
        if not any(fnmatch.fnmatchcase(key, p) for p in LANE_KEYS):
            raise ConfigError(
                f"lane column {column!r} is not a lane key (it changes the graph's structure: use a Hydra "
                f"multirun); lane keys: {', '.join(LANE_KEYS)}"
            )
        node = OmegaConf.select(cfg, key, default="__missing__")
        if isinstance(node, str) and node == "__missing__":
            raise ConfigError(f"lane column {column!r}: the config has no key {key}")
        if index is not None and not (OmegaConf.is_list(node) and index < len(node)):
            raise ConfigError(f"lane column {column!r}: {key} is not a list with an element {index}")


def lane_config(cfg: DictConfig, row: Mapping[str, Any]) -> DictConfig:
    """``cfg`` with the lane's values (columns :func:`check_columns` accepted), interpolations resolved after."""
    c = cfg.copy()
    with open_dict(c):
        for column, value in row.items():
            key, index = lane_key(str(column))
            v = value.tolist() if isinstance(value, np.ndarray) else value
            v = float(v) if isinstance(v, np.floating) else int(v) if isinstance(v, np.integer) else v
            try:
                if index is None:
                    OmegaConf.update(c, key, v, merge=False)
                else:
                    values = list(OmegaConf.select(c, key))
                    values[index] = v
                    OmegaConf.update(c, key, values, merge=False)
            except ValidationError as exc:
                raise ConfigError(f"lane column {column!r}: {str(exc).splitlines()[0]}") from None
    return c


@dataclass(frozen=True)
class Structure:
    """What every lane shares with the config's own run: graph wiring, schedule, modes, sub-steps, bounds."""

    graph: GraphSpec
    schedule: Schedule
    base: Starts
    #: indices into the fused parameter vector of every mode (integer-coded parameter) and check bound
    fixed_idx: np.ndarray
    #: per block with an internal step: (its step multiple, index of the internal step in the fused p)
    internal: tuple[tuple[int, int], ...]
    #: per block: offset of its parameters in the fused p
    offsets: tuple[int, ...]

    @classmethod
    def of(cls, cfg: DictConfig) -> Structure:
        """The structure of ``cfg``'s graph (native blocks only; a one-line ConfigError otherwise)."""
        graph = graph_spec(cfg)
        if not graph.native:
            kinds = ", ".join(f"{b.name} ({b.kind})" for b in graph.blocks if b.kind != "native")
            raise ConfigError(
                f"the ensemble runs graphs of native blocks only; not native: {kinds} (graph=paper_native)"
            )
        schedule = lower(graph, cfg.engine.ordering.name)
        offsets = tuple(int(o) for o in np.cumsum([0, *(len(b.spec.parameter_names) for b in graph.blocks)])[:-1])  # type: ignore[union-attr]
        fixed, internal = [], []
        for b, off, m in zip(graph.blocks, offsets, schedule.multiples, strict=True):
            s = b.spec
            pv = s.parameter_vector  # type: ignore[union-attr]
            fixed += [off + pv.slice(n).start for n in s.integers]  # type: ignore[union-attr]
            fixed += [off + s.parameter_names.index(inv.bound) for inv in s.invariants]  # type: ignore[union-attr]
            if s.internal_step:  # type: ignore[union-attr]
                internal.append((int(m), off + s.parameter_names.index(s.internal_step)))  # type: ignore[union-attr]
        base = Starts.of([_start(graph, schedule, cfg)])
        return cls(graph, schedule, base, np.array(sorted(set(fixed)), dtype=np.intp), tuple(internal), offsets)

    def wiring(self, graph: GraphSpec) -> tuple[Any, ...]:
        """Everything of a graph but its parameter values (a lane's graph must have the same)."""
        return (
            tuple((b.name, b.kind, b.spec.name if b.spec else None, b.multiple, b.input_start) for b in graph.blocks),
            graph.connections,
            tuple(sorted(graph.limits.items())),
        )


@dataclass
class Starts:
    """Per lane: fused initial state, fused parameters, step and horizon in steps (rows in lane order)."""

    x0: np.ndarray
    p: np.ndarray
    h: np.ndarray
    duration: np.ndarray

    @classmethod
    def of(cls, starts: Sequence[tuple[np.ndarray, np.ndarray, float, float]]) -> Starts:
        x0, p, h, d = zip(*starts, strict=True)
        return cls(np.array(x0, float), np.array(p, float), np.array(h, float), np.array(d, float))

    def take(self, idx: np.ndarray) -> Starts:
        return Starts(self.x0[idx], self.p[idx], self.h[idx], self.duration[idx])

    @property
    def n_steps(self) -> np.ndarray:
        """Steps to the horizon, ``round(sim.duration / sim.step)`` as a single run counts them."""
        return np.rint(self.duration / self.h).astype(np.int64)

    @property
    def vector(self) -> np.ndarray:
        """Everything a lane's config sets, one row per lane (for the probes of :func:`lane_starts`)."""
        return np.hstack([self.x0, self.p, self.h[:, None], self.duration[:, None]])


def _start(graph: GraphSpec, schedule: Schedule, cfg: DictConfig) -> tuple[np.ndarray, np.ndarray, float, float]:
    values = block_values(graph)
    return initial_vector(graph, schedule, values), np.concatenate(values), float(cfg.sim.step), float(cfg.sim.duration)


def _slow_start(structure: Structure, cfg: DictConfig, row: Mapping[str, Any]) -> tuple[np.ndarray, ...]:
    """A lane's start from its own config and graph (the reference path)."""
    c = lane_config(cfg, row)
    graph = graph_spec(c)
    if structure.wiring(graph) != structure.wiring(structure.graph):
        raise ConfigError(f"lane {dict(row)} changes the graph's blocks, connections or limits: use a Hydra multirun")
    return _start(graph, structure.schedule, c)


def lane_starts(structure: Structure, cfg: DictConfig, lanes: pd.DataFrame) -> Starts:
    """The :class:`Starts` of every lane of ``lanes`` (columns checked by :func:`check_columns`).

    Each distinct row is applied to ``cfg`` and its graph read (the reference path, a few ms). When every
    column is a copy key (setting it writes its value, unchanged, into fixed entries of the start: initial
    states, most gains and parameters, the step), found by probing the column's two extreme values and
    confirmed on up to three lanes of the reference path, the starts are the base's with those entries set.
    """
    base = structure.base.vector[0]
    if lanes.empty:
        return structure.base.take(np.zeros(0, dtype=np.intp))
    targets = _copy_targets(structure, cfg, lanes, base)
    if targets is None:
        starts = [_slow_start(structure, cfg, r) for r in lanes.to_dict("records")]
        return Starts.of(starts)  # type: ignore[arg-type]
    vec = np.tile(base, (len(lanes), 1))
    for column, idx in targets.items():
        vec[:, idx] = lanes[column].to_numpy(float)[:, None]
    out = _split(structure, vec)
    probe = np.unique(np.linspace(0, len(lanes) - 1, 3).round().astype(int))
    check = Starts.of([_slow_start(structure, cfg, lanes.iloc[i].to_dict()) for i in probe])  # type: ignore[misc]
    if not np.array_equal(check.vector, out.take(probe).vector, equal_nan=True):
        raise RuntimeError("the ensemble's copied lane starts differ from the lanes' own configs")
    return out


def _split(structure: Structure, vec: np.ndarray) -> Starts:
    n_x, n_p = structure.base.x0.shape[1], structure.base.p.shape[1]
    return Starts(vec[:, :n_x], vec[:, n_x : n_x + n_p], vec[:, n_x + n_p].copy(), vec[:, n_x + n_p + 1].copy())


def _copy_targets(
    structure: Structure, cfg: DictConfig, lanes: pd.DataFrame, base: np.ndarray
) -> dict[str, np.ndarray] | None:
    """Column -> the start entries it is copied into, if every column is a scalar copy key; else None."""
    targets = {}
    for column in lanes.columns:
        if not pd.api.types.is_numeric_dtype(lanes[column]):
            return None  # lists, names: the reference path
        values = lanes[column].to_numpy(float)
        lo, hi = float(np.min(values)), float(np.max(values))
        found = []
        for v in {lo, hi, lo + (hi - lo) / 3 if hi > lo else lo + 1.0}:
            try:
                vec = np.concatenate([np.ravel(a) for a in _slow_start(structure, cfg, {column: v})])
            except ConfigError:
                return None  # e.g. an integer key: the reference path says what is wrong, if anything
            changed = np.flatnonzero(vec != base)
            if not (vec[changed] == v).all():
                return None
            found.append(changed)
        if any(not np.array_equal(found[0], f) for f in found[1:]) or not found[0].size:
            return None
        targets[column] = found[0]
    return targets


def check_structure(structure: Structure, starts: Starts, lanes: pd.DataFrame) -> None:
    """Every lane keeps the config's modes, check bounds and sub-steps; a one-line ConfigError names the first."""
    base_p = structure.base.p[0]
    bad = (starts.p[:, structure.fixed_idx] != base_p[structure.fixed_idx]).any(axis=1)
    h0 = float(structure.base.h[0])
    for m, i in structure.internal:
        n0 = substep_count(m * h0, float(base_p[i]))
        pairs = np.unique(np.column_stack([starts.h, starts.p[:, i]]), axis=0)
        wrong = {(h, d) for h, d in pairs if substep_count(m * h, d) != n0}
        bad |= np.array([(h, d) in wrong for h, d in zip(starts.h, starts.p[:, i], strict=True)])
    if bad.any():
        j = int(np.argmax(bad))
        raise ConfigError(
            f"lane {j} ({', '.join(f'{c}={lanes.iloc[j][c]}' for c in lanes.columns)}) changes a mode, an "
            "invariant's bound or the sub-steps of the graph: those are structural, use a Hydra multirun"
        )


@dataclass(frozen=True)
class MetricSpec:
    """Constants of the running metrics: the settling band, the start of the 'after' window, the rebound window."""

    band: float = PAPER_BAND
    #: max and mean |e| over the records with t >= after (the fixed-time experiment: T_max)
    after: float = math.inf
    rebound_window: float = REBOUND_WINDOW


@dataclass(frozen=True)
class Metric:
    """One running metric of a lane: its size and value before the first record."""

    name: str
    size: int
    initial: float


class _Account:
    """The running metrics of one lane as SX: fields, their update by one record, and the inputs it reads."""

    def __init__(self, structure: Structure, comp: Composition, p: ca.SX, pv: ca.SX, spec: MetricSpec) -> None:
        g = structure.graph
        sig = g.signals
        self.error, self.tau = elements("controller.error", sig), g.roles().get("torque_command", [])
        self.force, self.velocity = elements("wall.force", sig), elements("plant.ee_velocity", sig)
        self.limit = self._parameter(structure, "controller", "torque_limit")
        self.normal = self._parameter(structure, "wall", "normal")
        self.contact = len(self.force) == len(self.velocity) == len(self.normal) == 3
        n_e, n_t, n_q = len(self.error), len(self.tau), len(comp.checks)
        inf, nan = math.inf, math.nan
        fields = [Metric("records", 1, 0.0), Metric("min_check", n_q, inf)]
        if n_e:
            fields += [
                Metric("last_outside", 1, -1.0),
                Metric("max_abs_error", n_e, 0.0),
                Metric("max_abs_error_after", n_e, -inf),
                Metric("sum_abs_error_after", n_e, 0.0),
                Metric("records_after", 1, 0.0),
                Metric("sum_sq_error", n_e, 0.0),
            ]
        if n_t:
            fields += [
                Metric("max_abs_tau", n_t, 0.0),
                Metric("tv_tau", 1, 0.0),
                Metric("tv_tau_after", n_t, 0.0),
                Metric("prev_tau", n_t, 0.0),
                Metric("records_after_tau", 1, 0.0),
            ]
            if len(self.limit) == n_t:
                fields += [Metric("at_limit", 1, 0.0), Metric("at_limit_after", 1, 0.0)]
        if self.contact:
            fields += [
                Metric(n, 1, v)
                for n, v in (
                    ("peak_force", 0.0),
                    ("impulse", 0.0),
                    ("contacts", 0.0),
                    ("contact_duration", 0.0),
                    ("first_start", nan),
                    ("last_end", nan),
                    ("impact_speed", nan),
                    ("impact_normal_speed", nan),
                    ("reversal", nan),
                    ("reversed", 0.0),
                    ("rebound", -inf),
                    ("prev_force", 0.0),
                    ("prev_in", 0.0),
                )
            ] + [Metric("prev_v", 3, 0.0)]
        fields += [Metric("prev_t", 1, 0.0)]
        self.fields = tuple(fields)
        self.spec, self.p, self.pv = spec, p, pv

    @staticmethod
    def _parameter(structure: Structure, block: str, name: str) -> list[int]:
        names = [b.name for b in structure.graph.blocks]
        if block not in names:
            return []
        i = names.index(block)
        spec = structure.graph.blocks[i].spec
        if name not in spec.parameter_vector.names:  # type: ignore[union-attr]
            return []
        sl = spec.parameter_vector.slice(name)  # type: ignore[union-attr]
        return list(range(structure.offsets[i] + sl.start, structure.offsets[i] + sl.stop))

    @property
    def initial(self) -> np.ndarray:
        return np.concatenate([np.full(f.size, f.initial) for f in self.fields])

    def slices(self) -> dict[str, slice]:
        out, pos = {}, 0
        for f in self.fields:
            out[f.name] = slice(pos, pos + f.size)
            pos += f.size
        return out

    def function(self, n_out: int, n_q: int) -> ca.Function:
        """``lane_account(M, y, q, t, h, k, ok, stepped, Pv)``: M after one record (unchanged unless ``ok``)."""
        size = sum(f.size for f in self.fields)
        M = ca.SX.sym("M", size)
        y, q = ca.SX.sym("y", n_out), ca.SX.sym("q", n_q)
        t, h, k, ok, st = (ca.SX.sym(n) for n in ("t", "h", "k", "ok", "stepped"))
        sl = self.slices()
        v = {n: M[s] for n, s in sl.items()}
        new = dict(v)
        new["records"] = v["records"] + 1
        if n_q:
            new["min_check"] = ca.if_else(st, ca.fmin(v["min_check"], q), v["min_check"])
        if self.error:
            e = ca.fabs(y[self.error])
            after = t >= self.spec.after
            new["last_outside"] = ca.if_else(ca.mmax(e) > self.spec.band, k, v["last_outside"])
            new["max_abs_error"] = ca.fmax(v["max_abs_error"], e)
            new["max_abs_error_after"] = ca.if_else(
                after, ca.fmax(v["max_abs_error_after"], e), v["max_abs_error_after"]
            )
            new["sum_abs_error_after"] = v["sum_abs_error_after"] + ca.if_else(after, e, ca.DM.zeros(len(self.error)))
            new["records_after"] = v["records_after"] + ca.if_else(after, 1, 0)
            new["sum_sq_error"] = v["sum_sq_error"] + e * e
        if self.tau:
            tau = y[self.tau]
            new["max_abs_tau"] = ca.fmax(v["max_abs_tau"], ca.fabs(tau))
            step = ca.sum1(ca.fabs(tau - v["prev_tau"]))
            new["tv_tau"] = v["tv_tau"] + ca.if_else(v["records"] > 0, step, 0)
            # the after-window's variation: between consecutive records that are both at t >= after
            late = ca.logic_and(v["records"] > 0, v["prev_t"] >= self.spec.after)
            after_tau = t >= self.spec.after
            new["tv_tau_after"] = v["tv_tau_after"] + ca.if_else(
                late, ca.fabs(tau - v["prev_tau"]), ca.DM.zeros(len(self.tau))
            )
            new["records_after_tau"] = v["records_after_tau"] + ca.if_else(after_tau, 1, 0)
            new["prev_tau"] = tau
            if "at_limit" in v:
                lim = self.p[self.limit]
                hit = ca.mmax(ca.fabs(tau) - lim) >= 0
                new["at_limit"] = v["at_limit"] + ca.if_else(hit, 1, 0)
                new["at_limit_after"] = v["at_limit_after"] + ca.if_else(ca.logic_and(hit, after_tau), 1, 0)
        if self.contact:
            self._contact(v, new, y, t)
        new["prev_t"] = t
        out = ca.vertcat(*(ca.if_else(ok, new[f.name], v[f.name]) for f in self.fields))
        args = [M, y, q, t, h, k, ok, st, self.pv]
        names = ["M", "y", "q", "t", "h", "k", "ok", "stepped", "Pv"]
        return ca.Function("lane_account", args, [out], names, ["M_next"], {"cse": True})

    def _contact(self, v: dict[str, ca.SX], new: dict[str, ca.SX], y: ca.SX, t: ca.SX) -> None:
        """The collision metrics of vafts_cosim.analysis.contact, one sample at a time (threshold 0)."""
        n = self.p[self.normal]
        f, vel = ca.norm_2(y[self.force]), y[self.velocity]
        vn = ca.dot(vel, n)
        first = v["records"] == 0
        dt = t - v["prev_t"]
        on = f > 0
        rising = ca.logic_and(on, ca.logic_not(v["prev_in"]))
        impact = ca.logic_and(rising, v["contacts"] == 0)
        prior = ca.if_else(first, vel, v["prev_v"])
        new["peak_force"] = ca.fmax(v["peak_force"], f)
        new["impulse"] = v["impulse"] + ca.if_else(first, 0, 0.5 * (f + v["prev_force"]) * dt)
        new["contacts"] = v["contacts"] + ca.if_else(rising, 1, 0)
        new["contact_duration"] = v["contact_duration"] + ca.if_else(v["prev_in"], dt, 0)
        new["first_start"] = ca.if_else(impact, t, v["first_start"])
        new["last_end"] = ca.if_else(v["prev_in"], t, v["last_end"])
        new["impact_speed"] = ca.if_else(impact, ca.norm_2(prior), v["impact_speed"])
        new["impact_normal_speed"] = ca.if_else(impact, ca.dot(prior, n), v["impact_normal_speed"])
        hit = ca.logic_or(impact, v["contacts"] > 0)
        now = ca.logic_and(ca.logic_and(hit, v["reversed"] == 0), vn <= 0)
        reversal = ca.if_else(now, t, v["reversal"])
        new["reversal"], new["reversed"] = reversal, ca.if_else(now, 1, v["reversed"])
        window = ca.logic_and(new["reversed"], ca.logic_and(t >= reversal, t <= reversal + self.spec.rebound_window))
        new["rebound"] = ca.if_else(window, ca.fmax(v["rebound"], -vn), v["rebound"])
        new["prev_force"], new["prev_in"], new["prev_v"] = f, ca.if_else(on, 1, 0), vel

    def columns(self, m: np.ndarray, h: float, steps: int) -> dict[str, float]:
        """The table columns of a lane's final metrics ``m`` (NaN where undefined)."""
        v = {n: m[s] for n, s in self.slices().items()}
        records = float(v["records"][0])
        out: dict[str, float] = {}
        if self.error:
            after = float(v["records_after"][0])
            last = float(v["last_outside"][0])
            out["last_outside"] = last
            for j in range(len(self.error)):
                out[f"max_abs_error_{j + 1}"] = float(v["max_abs_error"][j])
                out[f"rms_error_{j + 1}"] = math.sqrt(v["sum_sq_error"][j] / records) if records else math.nan
                out[f"max_abs_error_after_{j + 1}"] = float(v["max_abs_error_after"][j]) if after else math.nan
                out[f"mean_abs_error_after_{j + 1}"] = float(v["sum_abs_error_after"][j] / after) if after else math.nan
        if self.tau:
            for j in range(len(self.tau)):
                out[f"max_abs_tau_{j + 1}"] = float(v["max_abs_tau"][j])
            span = (records - 1) * h
            out["tv_tau_per_s"] = float(v["tv_tau"][0] / span) if span > 0 else math.nan
            late, span_after = float(v["records_after_tau"][0]), float(v["prev_t"][0]) - self.spec.after
            for j in range(len(self.tau)):
                tv = float(v["tv_tau_after"][j] / span_after) if late and span_after > 0 else math.nan
                out[f"tv_tau_after_per_s_{j + 1}"] = tv
            if "at_limit" in v:
                out["at_limit_fraction"] = float(v["at_limit"][0] / records) if records else math.nan
                out["at_limit_fraction_after"] = float(v["at_limit_after"][0] / late) if late else math.nan
        if self.contact:
            start, end, rev = (float(v[n][0]) for n in ("first_start", "last_end", "reversal"))
            contacts = float(v["contacts"][0])
            out |= {
                "contacts": contacts,
                "contact_duration": float(v["contact_duration"][0]),
                "contact_span": (end - start) if contacts else 0.0,
                "peak_force": float(v["peak_force"][0]),
                "impulse": float(v["impulse"][0]),
                "impact_time": start,
                "impact_speed": float(v["impact_speed"][0]),
                "impact_normal_speed": float(v["impact_normal_speed"][0]),
                "deceleration_time": rev - start,
                "rebound_speed": float(v["rebound"][0]) if math.isfinite(v["rebound"][0]) else math.nan,
            }
        return out


@dataclass(frozen=True)
class Kernels:
    """The lane kernels of a structure: which parameter entries are per lane, and the compiled library."""

    comp: Composition
    account: _Account
    #: the entries of the fused p that are kernel inputs (Pv); the others are constants of the generated code
    varying: np.ndarray
    library: Path
    width: int
    n_out: int
    n_q: int
    n_m: int


def _folded(structure: Structure, p: np.ndarray) -> list[tuple[tuple[int, float], ...]]:
    """Per block, the entries the composition folds: each mode, and each switch that is zero in every lane
    (``p``: one row per lane), exactly as ``engine=native`` folds them for one run."""
    out = []
    for b, off in zip(structure.graph.blocks, structure.offsets, strict=True):
        n = len(b.spec.parameter_names)  # type: ignore[union-attr]
        fixed = b.spec.fixed_entries(p[0, off : off + n])  # type: ignore[union-attr]
        out.append(tuple((i, v) for i, v in fixed if (p[:, off + i] == v).all()))
    return out


def build_kernels(
    structure: Structure,
    folded: list[tuple[tuple[int, float], ...]],
    spec: MetricSpec,
    width: int,
    shared: np.ndarray,
    math: str = "libm",
) -> Kernels:
    """Compose the graph as the fused loop does (the ``folded`` entries of :func:`_folded` constants), emit both
    kernels at ``width`` calling ``math``'s functions (sim.math), compile (cached on disk).

    At width 1 every parameter stays an input, as in the fused loop, so a lane's numbers are that loop's bit for
    bit (folding a parameter changes the rounding: CasADi simplifies with constants). At width 4 and 8 under
    libm, whose numbers are libmvec's anyway, the entries every lane shares (``shared``: the fused p, NaN where
    lanes differ) are constants: a seventh fewer operations on the paper loop. Under sleef no width folds: every
    width runs the same operations on the same bits."""
    comp = compose(structure.graph, structure.schedule, float(structure.base.h[0]), folded)
    f = comp.period
    fold = width > 1 and math == "libm"
    varying = np.flatnonzero(np.isnan(shared)) if fold else np.arange(f.nnz_in(3))
    pv = ca.SX.sym("Pv", len(varying))
    p = ca.SX(ca.DM(np.nan_to_num(shared))) if fold else pv
    for j, i in enumerate(varying.tolist() if fold else []):
        p[i] = pv[j]
    X, t, h = ca.SX.sym("X", f.nnz_in(0)), ca.SX.sym("t", comp.length), ca.SX.sym("h")
    period = ca.Function("lane_period", [X, t, h, pv], f(X, t, h, p), {"cse": True})
    n_out, n_q = f.nnz_out(1) // comp.length, len(comp.checks)
    account = _Account(structure, comp, p, pv, spec)
    acc = account.function(n_out, n_q)
    n_m = acc.nnz_in(0)
    sizes = {"LANES": width, "N_X": f.nnz_in(0), "N_OUT": n_out, "N_Q": n_q, "N_PV": max(len(varying), 1), "N_M": n_m}
    header = "\n".join(
        [
            "/* Generated by vafts_cosim/engines/ensemble.py: the lane kernels of one composed graph. */",
            *(f"#define {k} {v}" for k, v in sizes.items()),
            f"#define PERIOD {comp.length}",
            '#include "lane_ops.h"',
            simd.kernel(period, "lane_period"),
            simd.kernel(acc, "lane_account"),
        ]
    )
    sources = {
        "lanes.h": header,
        "lane_ops.h": (simd.C_DIR / "lane_ops.h").read_text(),
        "stop_rules.h": (simd.C_DIR / "stop_rules.h").read_text(),
        "ensemble_run.c": (simd.C_DIR / "ensemble_run.c").read_text(),
    }
    path, _ = compile_c(sources, f"ensemble{width}", simd.WIDTH_FLAGS[width], math=math)
    return Kernels(comp, account, varying, path, width, n_out, n_q, n_m)


class _LanesStruct(ctypes.Structure):
    """c/ensemble_run.c's ``Lanes``."""

    _fields_ = [
        ("n_blocks", ctypes.c_long),
        ("x", c_double_p),
        ("pv", c_double_p),
        ("h", c_double_p),
        ("m", c_double_p),
        ("k", ctypes.POINTER(ctypes.c_long)),
        ("k_end", ctypes.POINTER(ctypes.c_long)),
        ("status", ctypes.POINTER(ctypes.c_long)),
        ("stop_row", c_double_p),
        ("record", ctypes.POINTER(ctypes.c_long)),
        ("rec_rows", c_double_p),
        ("rec_ks", ctypes.POINTER(ctypes.c_long)),
        ("rec_count", ctypes.POINTER(ctypes.c_long)),
        ("capacity", ctypes.c_long),
        ("bounds", c_double_p),
    ]


class _Rules(ctypes.Structure):
    """c/stop_rules.h's ``Rules``."""

    _fields_ = [("n", ctypes.c_int), ("cols", ctypes.POINTER(ctypes.c_long)), ("limits", c_double_p)]


def _ptr(a: np.ndarray, kind: Any = ctypes.c_double) -> Any:
    return a.ctypes.data_as(ctypes.POINTER(kind))


class LaneRunner:
    """Runs lanes through the compiled kernels, ``slots`` at a time, refilling finished slots between calls."""

    def __init__(self, structure: Structure, kernels: Kernels, policy: StopPolicy, slots: int, periods: int) -> None:
        self.structure, self.kernels, self.policy = structure, kernels, policy
        lib = ctypes.CDLL(str(kernels.library))
        self._run = lib.ensemble_run
        self._run.restype = ctypes.c_long
        self._run.argtypes = [ctypes.POINTER(_LanesStruct), ctypes.POINTER(_Rules), ctypes.c_long]
        layout = lib.ensemble_layout
        layout.restype = ctypes.c_long
        if layout(0) != ctypes.sizeof(_LanesStruct):
            raise RuntimeError("c/ensemble_run.c's Lanes and ensemble.py's mirror differ")
        w, comp = kernels.width, kernels.comp
        self.w, self.nb = w, max(1, -(-slots // w))
        self.periods = periods
        n_x, n_pv = comp.x0.size, len(kernels.varying)
        nb, n_out, n_q = self.nb, kernels.n_out, kernels.n_q
        self.x, self.pv = np.zeros((nb, n_x, w)), np.zeros((nb, max(n_pv, 1), w))
        self.h, self.m = np.ones((nb, w)), np.zeros((nb, kernels.n_m, w))
        self.k, self.k_end = np.zeros((nb, w), np.int64), np.zeros((nb, w), np.int64)
        self.status, self.record = np.full((nb, w), EMPTY, np.int64), np.full((nb, w), -1, np.int64)
        self.stop_row = np.zeros((nb * w, n_out + n_q))
        self.bounds = np.array([c.bound for c in comp.checks] or [0.0])
        self._cols = np.asarray(policy.cols, np.int64)
        self._limits = np.asarray(policy.limits, float)
        self._rules = _Rules(len(self._cols), _ptr(self._cols, ctypes.c_long), _ptr(self._limits))
        self.capacity = periods * comp.length
        self.lane_steps = 0

    def _struct(self, n_rec: int) -> _LanesStruct:
        self.rec_rows = np.zeros((max(n_rec, 1), self.capacity, self.kernels.n_out))
        self.rec_ks = np.zeros((max(n_rec, 1), self.capacity), np.int64)
        self.rec_count = np.zeros(max(n_rec, 1), np.int64)
        L = ctypes.c_long
        return _LanesStruct(
            self.nb,
            _ptr(self.x),
            _ptr(self.pv),
            _ptr(self.h),
            _ptr(self.m),
            _ptr(self.k, L),
            _ptr(self.k_end, L),
            _ptr(self.status, L),
            _ptr(self.stop_row),
            _ptr(self.record, L),
            _ptr(self.rec_rows),
            _ptr(self.rec_ks, L),
            _ptr(self.rec_count, L),
            self.capacity,
            _ptr(self.bounds),
        )

    def _fill(self, slot: int, starts: Starts, i: int, rec: int) -> None:
        b, j = divmod(slot, self.w)
        self.x[b, :, j] = starts.x0[i]
        self.pv[b, : len(self.kernels.varying), j] = starts.p[i, self.kernels.varying]
        self.h[b, j], self.m[b, :, j] = starts.h[i], self.kernels.account.initial
        self.k[b, j], self.k_end[b, j], self.status[b, j], self.record[b, j] = 0, starts.n_steps[i], RUNNING, rec

    def _outcome(self, slot: int, h: float, n: int) -> Outcome:
        b, j = divmod(slot, self.w)
        status, k = int(self.status[b, j]), int(self.k[b, j])
        row = self.stop_row[slot]
        if status == COMPLETED:
            return Outcome("ok", f"completed {n} steps", n)
        if status == RULE:
            bad = self.policy.first(row[None, : self.kernels.n_out])
            if bad is None:
                raise RuntimeError("c/stop_rules.h stopped a lane on a record StopPolicy accepts")
            return Outcome("diverged", f"{at(k, h)}: {bad[1]}", k)
        return check_failure(self.structure.graph, self.kernels.comp.checks, row[self.kernels.n_out :], k, h)

    def run(
        self,
        starts: Starts,
        sinks: Mapping[int, RecordSink],
        done: Callable[[int, Outcome, dict[str, float]], None],
    ) -> None:
        """Run every lane of ``starts``; ``done(i, outcome, metrics)`` for each, ``sinks[i]`` gets lane i's records."""
        comp, graph = self.kernels.comp, self.structure.graph
        queue = []
        for i in range(len(starts.h)):
            failed = initial_failure(graph, comp, starts.x0[i], starts.p[i], float(starts.h[i]))
            if failed is not None:
                done(i, failed, {"stopped_by": "invariant"})
            else:
                queue.append(i)
        if not queue:
            return
        for s in range(self.nb * self.w):  # every slot computes with real numbers, also an empty one
            self._fill(s, starts, queue[0], -1)
            self.status.flat[s] = EMPTY
        rec_lanes = [i for i in queue if i in sinks]
        struct = self._struct(len(rec_lanes))
        lane_of = np.full(self.nb * self.w, -1, np.int64)
        pending = list(reversed(queue))
        while True:
            for s in np.flatnonzero(self.status.ravel() == EMPTY):
                if not pending:
                    break
                i = pending.pop()
                self._fill(int(s), starts, i, rec_lanes.index(i) if i in sinks else -1)
                lane_of[s] = i
            running = self.status.ravel() == RUNNING
            if not running.any():
                break
            if not pending:
                self._compact(lane_of)
            self.rec_count[:] = 0
            self.lane_steps += int(self._run(ctypes.byref(struct), ctypes.byref(self._rules), self.periods))
            status = self.status.ravel()
            for r, i in enumerate(rec_lanes):
                n = int(self.rec_count[r])
                slot = np.flatnonzero(lane_of == i)
                last = bool(slot.size) and status[slot[0]] != RUNNING
                if n:
                    sinks[i].write(self.rec_ks[r, :n].copy(), self.rec_rows[r, :n].copy(), last)
            for s in np.flatnonzero((status != RUNNING) & (status != EMPTY)):
                i = int(lane_of[s])
                h, n = float(starts.h[i]), int(starts.n_steps[i])
                b, j = divmod(int(s), self.w)
                metrics = self.kernels.account.columns(self.m[b, :, j], h, n)
                by = STOPPED_BY[int(self.status[b, j])]
                done(i, self._outcome(int(s), h, n), {"stopped_by": by, **metrics, **self._checks(self.m[b, :, j])})
                self.status[b, j] = EMPTY
                lane_of[s] = -1

    def _compact(self, lane_of: np.ndarray) -> None:
        """Move the running lanes into the first blocks (in place: C holds the buffers), so that the blocks of the
        lanes that stopped, with nothing left to refill them, cost nothing."""
        running = self.status.ravel() == RUNNING
        if np.count_nonzero(running.reshape(self.nb, self.w).any(axis=1)) <= -(-int(running.sum()) // self.w):
            return
        order = np.argsort(~running, kind="stable")
        for a in (self.x, self.pv, self.m):  # blocks x elements x lanes
            slots = a.transpose(0, 2, 1).reshape(-1, a.shape[1])[order]
            a[...] = slots.reshape(self.nb, self.w, -1).transpose(0, 2, 1)
        for a in (self.h, self.k, self.k_end, self.status, self.record):  # blocks x lanes
            a[...] = a.ravel()[order].reshape(a.shape)
        self.stop_row[...] = self.stop_row[order]
        lane_of[...] = lane_of[order]

    def _checks(self, m: np.ndarray) -> dict[str, float]:
        """``min_<block>.<invariant>_<element>`` of a lane's metrics: the smallest check value after any step."""
        graph, sl = self.structure.graph, self.kernels.account.slices()["min_check"]
        out = {}
        for c, value in zip(self.kernels.comp.checks, m[sl], strict=True):
            b = graph.blocks[c.block]
            out[f"min_{b.name}.{b.spec.invariants[c.invariant].name}_{c.element + 1}"] = float(value)  # type: ignore[union-attr]
        return out


@dataclass(frozen=True)
class Options:
    """``cfg.ensemble``: lane width, lanes in flight per process, periods per compiled call, backend, workers."""

    width: str = "auto"
    slots: int = 256
    periods: int = 2000
    backend: str = "local"
    workers: int | None = None
    address: str | None = None

    @classmethod
    def of(cls, cfg: DictConfig) -> Options:
        """The options of ``cfg.ensemble`` (the defaults where a config has none)."""
        e = OmegaConf.select(cfg, "ensemble", default=None)
        if e is None:
            return cls()
        backend = e.backend.name if hasattr(e.backend, "name") else str(e.backend)
        workers = None if e.workers is None else int(e.workers)
        address = None if e.address is None else str(e.address)
        return cls(str(e.width), int(e.slots), int(e.periods), backend, workers, address)


def run_config(cfg: DictConfig) -> DictConfig:
    """``cfg`` without its ``experiment``: the single run every lane varies (Hydra's resolvers kept for lanes)."""
    c = cfg.copy()
    with open_dict(c):
        c.experiment = None
    return c


#: result columns every lane has, before its metrics
OUTCOME_COLUMNS = ("status", "message", "steps", "stopped_by")
#: why a lane stopped, by status code of c/ensemble_run.c ("" for a completed run)
STOPPED_BY = {COMPLETED: "", RULE: "record rule", INVARIANT: "invariant"}


def run_lanes(
    cfg: DictConfig,
    lanes: pd.DataFrame,
    *,
    metrics: MetricSpec | None = None,
    record_lanes: Mapping[int, RecordSink] | None = None,
    progress: Callable[[int], None] | None = None,
    options: Options | None = None,
) -> pd.DataFrame:
    """Run every row of ``lanes`` as one run of ``cfg``'s graph of native blocks; one result row per lane.

    ``lanes``: one column per lane key (:data:`LANE_KEYS`; ``key[i]`` for one element of a list), one row per
    lane; keys it does not set keep ``cfg``'s values. The result, in ``lanes``' order and index, holds the
    lane's columns, then ``status``, ``message`` and ``steps`` (exactly what ``engine=native`` says of the same
    run), ``stopped_by`` (``""``, ``record rule`` or ``invariant``), then the running metrics over every
    record (:class:`MetricSpec`; NaN where undefined): ``last_outside`` (last step k with max_j |e_j| > band),
    ``max_abs_error_j``, ``rms_error_j``, ``max_abs_error_after_j``, ``mean_abs_error_after_j``,
    ``max_abs_tau_j``, ``tv_tau_per_s``, ``at_limit_fraction``, the collision metrics of
    vafts_cosim.observers.contact where the graph has a wall, and ``min_<block>.<invariant>_<i>`` (the smallest
    check value after any step). ``record_lanes``: lane position -> a sink that receives every record of that
    lane (vafts_cosim.run.Decimate for a log); those lanes run in this process as scalar lanes (width 1, whatever
    the plan's: their records are ``engine=native``'s bit for bit). ``progress(n)``: n more lanes
    finished. ``options``: default ``Options.of(cfg)`` (``cfg.ensemble``: width, backend, workers).
    """
    options = options or Options.of(cfg)
    plan = prepare(cfg, lanes, metrics or MetricSpec(), options)
    rows: list[dict[str, Any] | None] = [None] * len(lanes)
    for i, row in run_plan(plan, dict(record_lanes or {}), progress):
        rows[i] = row
    return result_table(lanes, rows)


def result_table(lanes: pd.DataFrame, rows: Sequence[Mapping[str, Any] | None]) -> pd.DataFrame:
    """The lanes' columns beside their result rows (in lane order, with ``lanes``' index)."""
    out = pd.DataFrame([r or {} for r in rows], index=lanes.index)
    return pd.concat([lanes, out], axis=1)


@dataclass(frozen=True)
class Plan:
    """An ensemble, checked and ready to split: the resolved run config, every lane's start, the folded entries."""

    cfg: DictConfig
    starts: Starts
    folded: list[tuple[tuple[int, float], ...]]
    metrics: MetricSpec
    width: int
    options: Options
    #: the fused p where every lane has the same value, NaN where lanes differ
    shared: np.ndarray

    def shard(self, index: np.ndarray) -> Shard:
        return Shard(
            self.cfg, self.folded, self.metrics, self.width, self.options, index, self.starts.take(index), self.shared
        )


@dataclass(frozen=True)
class Shard:
    """Lanes ``index`` of a :class:`Plan`, everything a worker process or a Ray task needs (picklable)."""

    cfg: DictConfig
    folded: list[tuple[tuple[int, float], ...]]
    metrics: MetricSpec
    width: int
    options: Options
    index: np.ndarray
    starts: Starts
    shared: np.ndarray

    @property
    def key(self) -> str:
        fixed = (self.folded, self.metrics, self.width, self.options.periods, self.shared.tobytes())
        return OmegaConf.to_yaml(self.cfg) + repr(fixed)


def prepare(cfg: DictConfig, lanes: pd.DataFrame, metrics: MetricSpec, options: Options) -> Plan:
    """Check the lane table against ``cfg`` and compute every lane's start (the kernels are built by each process)."""
    cfg = run_config(cfg)
    check_math(math_of(cfg))
    check_columns(cfg, list(lanes.columns))
    missing = [str(c) for c in lanes.columns if lanes[c].isna().any()]
    if missing:
        raise ConfigError(f"lane columns {', '.join(missing)}: a lane has no value (NaN); give every lane a value")
    structure = Structure.of(cfg)
    starts = lane_starts(structure, cfg, lanes)
    check_structure(structure, starts, lanes)
    resolved = cfg.copy()
    OmegaConf.resolve(resolved)  # workers know no resolvers
    p = starts.p if len(starts.p) else structure.base.p
    shared = np.where((p == p[0]).all(axis=0), p[0], np.nan)
    return Plan(resolved, starts, _folded(structure, p), metrics, simd.choose_width(options.width), options, shared)


#: per process: the structure, kernels and policy of a shard's key
_BUILT: dict[str, tuple[Structure, Kernels, StopPolicy]] = {}


def _built(shard: Shard) -> tuple[Structure, Kernels, StopPolicy]:
    key = shard.key
    if key not in _BUILT:
        structure = Structure.of(shard.cfg)
        kernels = build_kernels(structure, shard.folded, shard.metrics, shard.width, shard.shared, math_of(shard.cfg))
        _BUILT[key] = (structure, kernels, stop_policy(structure.graph, shard.cfg))
    return _BUILT[key]


def run_shard(
    shard: Shard, sinks: Mapping[int, RecordSink] | None = None, progress: Callable[[int], None] | None = None
) -> tuple[list[tuple[int, dict[str, Any]]], int]:
    """Run a shard's lanes in this process: ``(lane index, result row)`` per lane, and the lane-steps computed."""
    structure, kernels, policy = _built(shard)
    runner = LaneRunner(structure, kernels, policy, shard.options.slots, shard.options.periods)
    out: list[tuple[int, dict[str, Any]]] = []

    def done(i: int, outcome: Outcome, values: dict[str, Any]) -> None:
        out.append((int(shard.index[i]), {**outcome_columns(outcome, values.pop("stopped_by", "invariant")), **values}))
        if progress is not None:
            progress(1)

    local = {int(np.flatnonzero(shard.index == i)[0]): s for i, s in (sinks or {}).items()}
    runner.run(shard.starts, local, done)
    return out, runner.lane_steps


def outcome_columns(outcome: Outcome, stopped_by: str) -> dict[str, Any]:
    return {"status": outcome.status, "message": outcome.message, "steps": outcome.steps, "stopped_by": stopped_by}


#: shards per worker process, of the lane-steps still queued: small, so that the last ones leave the other
#: workers idle briefly
SHARDS_PER_WORKER = 8
#: shards in flight per worker: the one it runs and the next, so that it never waits on this process
IN_FLIGHT = 2


def run_plan(
    plan: Plan, sinks: Mapping[int, RecordSink], progress: Callable[[int], None] | None
) -> list[tuple[int, dict[str, Any]]]:
    """Every lane of ``plan`` on its backend: recorded lanes in this process, the others in shards."""
    n = len(plan.starts.h)
    recorded = np.array(sorted(sinks), dtype=np.intp)
    rest = np.setdiff1d(np.arange(n), recorded)
    out: list[tuple[int, dict[str, Any]]] = []
    if recorded.size:  # scalar lanes: a record is its single run's, bit for bit, whatever the plan's width
        out += run_shard(replace(plan.shard(recorded), width=1), sinks, progress)[0]
    if not rest.size:
        return out
    with LaneQueue(plan.options, progress) as queue:
        queue.add(plan, rest)
        for _, rows in queue.finished():
            out += rows
    return out


@dataclass
class _Pending:
    """Lanes of one plan waiting for a shard, with their priority and the order they came in."""

    priority: int
    order: int
    plan: Plan
    lanes: np.ndarray

    @property
    def work(self) -> np.ndarray:
        """Each waiting lane's steps to its horizon (what it costs at most)."""
        return self.plan.starts.n_steps[self.lanes]


class LaneQueue:
    """A work queue of lanes on the backend of ``options``: lanes of any plans, added at any time (also while
    shards run), cut into shards as workers free up, the highest ``priority`` first, then in the order added.

    A shard holds whole vectors of one plan's lanes, about 1 / (workers x :data:`SHARDS_PER_WORKER`) of the
    lane-steps still queued, so shards shrink towards the end and no core waits long for the last one.
    :meth:`finished` yields each shard's rows as it finishes; a caller may :meth:`add` the lanes those rows
    call for (an experiment's next rung) before it asks for the next, and they run while the rest still run.
    A lane's row does not depend on which lanes share its shard or vector.
    """

    def __init__(self, options: Options, progress: Callable[[int], None] | None = None) -> None:
        self.options, self.progress = options, progress
        self.pending: list[_Pending] = []
        self.running: dict[Future, Plan] = {}
        self._compiled: list[Plan] = []  # plans whose kernels this process has built
        self._added = 0
        self._stack = contextlib.ExitStack()
        self.workers = 0
        self._submit: Callable[[Shard], Future] | None = None

    def __enter__(self) -> LaneQueue:
        return self

    def __exit__(self, *exc: object) -> None:
        for f in self.running:
            f.cancel()
        self._stack.__exit__(*exc)

    def add(self, plan: Plan, lanes: Sequence[int] | np.ndarray, priority: int = 0) -> None:
        """Queue ``lanes`` (positions in ``plan``) to run, before every lane of a lower ``priority``; behind the
        lanes of the same plan and priority still queued, which they join (to fill vectors)."""
        lanes = np.asarray(lanes, dtype=np.intp)
        same = [p for p in self.pending if p.plan is plan and p.priority == priority]
        if same:
            same[0].lanes = np.concatenate([same[0].lanes, lanes])
        elif lanes.size:
            self.pending.append(_Pending(priority, self._added, plan, lanes))
            self._added += 1
            self.pending.sort(key=lambda p: (-p.priority, p.order))

    def finished(self) -> Iterator[tuple[Plan, list[tuple[int, dict[str, Any]]]]]:
        """``(plan, [(lane, row), ...])`` of each shard as it finishes, until nothing is queued or running."""
        while self.pending or self.running:
            self._fill()
            done, _ = wait(self.running, return_when=FIRST_COMPLETED)
            for f in done:
                plan = self.running.pop(f)
                rows, _ = f.result()
                if self.progress is not None:
                    self.progress(len(rows))
                yield plan, rows

    def _fill(self) -> None:
        """Submit shards until every worker has :data:`IN_FLIGHT` or nothing is queued."""
        if self._submit is None:
            options = self.options
            if options.backend == "local" and sum(p.lanes.size for p in self.pending) <= self.pending[0].plan.width:
                options = replace(options, workers=1)  # one vector at first: no worker processes to start
            self.workers, self._submit = self._stack.enter_context(workers(options))
        while self.pending and len(self.running) < self.workers * IN_FLIGHT:
            plan, shard = self._cut()
            if self.workers > 1 and not any(p is plan for p in self._compiled):
                _built(shard)  # compile once, here, before the workers load it
                self._compiled.append(plan)
            self.running[self._submit(shard)] = plan

    def _cut(self) -> tuple[Plan, Shard]:
        """The next shard: about its share of the queued lane-steps from the first pending lanes that fill a
        vector, in whole vectors (the rest waits for lanes to join it); a part of a vector only when no
        pending lanes fill one."""
        first = next((p for p in self.pending if p.lanes.size >= p.plan.width), self.pending[0])
        queued = sum(float(p.work.sum()) for p in self.pending)
        share = queued / (self.workers * SHARDS_PER_WORKER)
        w = first.plan.width
        whole = first.lanes.size // w * w or first.lanes.size
        n = min(whole, -(-(int(np.searchsorted(np.cumsum(first.work), share)) + 1) // w) * w)
        lanes, first.lanes = first.lanes[:n], first.lanes[n:]
        if not first.lanes.size:
            self.pending.remove(first)
        return first.plan, first.plan.shard(lanes)


def _inline(shard: Shard) -> Future:
    """A shard run in this process, as a finished future."""
    f: Future = Future()
    f.set_result(run_shard(shard))
    return f


@contextlib.contextmanager
def workers(options: Options) -> Iterator[tuple[int, Callable[[Shard], Future]]]:
    """``(workers, submit)`` of a backend: ``submit(shard)`` runs :func:`run_shard` there, a future of its result."""
    if options.backend == "ray":
        from vafts_cosim.engines.cluster import ray_workers

        with ray_workers(options) as found:
            yield found
        return
    n = options.workers or os.cpu_count() or 1
    if n <= 1:
        yield 1, _inline
        return
    pool = _pool(n)
    try:
        yield n, lambda shard: pool.submit(run_shard, shard)
    except BaseException:
        _POOLS.pop(n, None)
        pool.shutdown(wait=False, cancel_futures=True)
        raise


#: the worker processes of this process, by their number: kept between calls (an experiment's calls reuse
#: them, and their compiled kernels), shut down at exit
_POOLS: dict[int, ProcessPoolExecutor] = {}


def _pool(n: int) -> ProcessPoolExecutor:
    if n not in _POOLS:
        _POOLS[n] = ProcessPoolExecutor(max_workers=n, mp_context=get_context("spawn"))
    return _POOLS[n]


@atexit.register
def _shutdown_pools() -> None:
    for pool in _POOLS.values():
        pool.shutdown(wait=False, cancel_futures=True)
    _POOLS.clear()
