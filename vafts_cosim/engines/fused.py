"""engine=native: a graph of native blocks composed into one CasADi function, compiled, run in chunks.

The composer executes the graph's :class:`~vafts_cosim.graph.schedule.Schedule` symbolically: for
every instant of one period of the step multiples it calls each due block's ``output`` in the
schedule's order and then each due block's ``update`` (sub-steps by
:func:`~vafts_cosim.blocks.spec.substep_count`), exactly as the Python loop and the compiled core
do with numbers. The result is one SX function (CasADi inlines every block, common
subexpressions are shared, integer-coded modes are fixed so unused branches fold away), compiled to
C and chained over a chunk of periods by ``c/fused_run.c`` (one call per chunk, state in place,
invariants checked after every step). The record columns are the graph's own signals.

Fused state: every stateful block's state, every block's current inputs (read by Jacobi), and a
shift register of the last d values per delayed connection.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from vafts_cosim.blocks.spec import BlockSpec, substep_count
from vafts_cosim.codegen import BufferedFunction, c_double_p, compile_c, generate_c, work_arrays
from vafts_cosim.engines.python import RecordSink, deliver
from vafts_cosim.errors import ConfigError
from vafts_cosim.graph.schedule import Schedule
from vafts_cosim.graph.spec import GraphSpec
from vafts_cosim.stop import Outcome, StopPolicy, at, failure_outcome, invariant_failure


@dataclass(frozen=True)
class Check:
    """One element of a native block's invariant, a column of the fused loop's check output."""

    block: int
    invariant: int
    element: int
    bound: float


@dataclass(frozen=True)
class Composition:
    """The composed functions of a graph and what their inputs and outputs hold."""

    #: ``period(X, t, h, P) -> (X_next, Y, Q)``: one period of L instants (Y: L records, Q: L check rows)
    period: ca.Function
    #: ``record(X, t, h, P) -> y``: the record at a period's first instant, without a step
    record: ca.Function
    x0: np.ndarray
    p: np.ndarray
    checks: tuple[Check, ...]
    length: int
    #: block name -> its state in X, and its parameter vector in P (e.g. to vary initial states in a batch)
    state_slices: dict[str, slice]
    parameter_slices: dict[str, slice]


def block_values(graph: GraphSpec) -> list[np.ndarray]:
    """Each block's parameter vector (its ``p``) as the graph gives it."""
    return [np.array([float(b.parameters[n]) for n in b.spec.parameter_names]) for b in graph.blocks]  # type: ignore[union-attr]


def compose(
    graph: GraphSpec, schedule: Schedule, h: float, fixed: list[tuple[tuple[int, float], ...]] | None = None
) -> Composition:
    """The period and record functions of an all-native ``graph`` at base step ``h``.

    ``fixed``: the parameter entries of each block folded as constants (default: each block's
    :meth:`~vafts_cosim.blocks.spec.BlockSpec.fixed_entries`; the ensemble passes those its lanes share)."""
    if not graph.native:
        kinds = ", ".join(f"{b.name} ({b.kind})" for b in graph.blocks if b.kind != "native")
        raise ConfigError(f"engine=native runs graphs of native blocks only; not native: {kinds}. Use engine=master")
    return _Composer(graph, schedule, h, fixed).composition()


class _Composer:
    """The schedule executed symbolically: per instant, each due block's output in order, then each update.

    Holds the symbolic fused state (block states, the inputs read before they are set within an instant,
    the delay lines) and the bus while one period (then one record) is built.
    """

    def __init__(
        self, graph: GraphSpec, schedule: Schedule, h: float, fixed: list[tuple[tuple[int, float], ...]] | None
    ) -> None:
        self.graph, self.schedule = graph, schedule
        self.specs: list[BlockSpec] = [b.spec for b in graph.blocks]  # type: ignore[misc]
        self.values = block_values(graph)
        pairs = zip(self.specs, self.values, strict=True)
        self.fixed = fixed if fixed is not None else [s.fixed_entries(v) for s, v in pairs]
        self.length = schedule.period
        self.substeps = [
            substep_count(m * h, float(v[s.parameter_names.index(s.internal_step)])) if s.internal_step else 1
            for s, v, m in zip(self.specs, self.values, schedule.multiples, strict=True)
        ]
        self.sizes_x = [s.state.size for s in self.specs]
        self.held = held_inputs(graph, schedule)
        self.delays = [int(d) for d in schedule.delays]
        sizes_u = [s.inputs.size if h_b else 0 for s, h_b in zip(self.specs, self.held, strict=True)]
        self.X = ca.SX.sym("X", sum(self.sizes_x) + sum(sizes_u) + sum(self.delays))
        self.t = ca.SX.sym("t", self.length)
        self.hs = ca.SX.sym("h")
        self.P = ca.SX.sym("P", sum(len(v) for v in self.values))
        self._split(sizes_u)
        self.bus: list[ca.SX] = [ca.SX(0.0)] * schedule.n_out + [
            ca.SX(float(v)) for v in schedule.bus_start[schedule.n_out :]
        ]
        self.checks = [
            Check(b, i, e, float(self.values[b][s.parameter_names.index(inv.bound)]))
            for b, s in enumerate(self.specs)
            for i, inv in enumerate(s.invariants)
            for e in range(inv.function.numel_out(0))
        ]

    def _split(self, sizes_u: list[int]) -> None:
        """The fused state X into block states, held inputs and delay registers; P into block parameters."""
        self.xs, self.us, self.regs, self.ps = [], [], [], []
        pos = 0
        for n in self.sizes_x:
            self.xs.append(self.X[pos : pos + n])
            pos += n
        for b, n in enumerate(sizes_u):
            # not held: any value will do, it is set before it is used (a zero keeps the expressions free of it)
            self.us.append(self.X[pos : pos + n] if self.held[b] else ca.SX.zeros(self.specs[b].inputs.size))
            pos += n
        for d in self.delays:
            self.regs.append([self.X[pos + i] for i in range(d)])  # newest first
            pos += d
        pos = 0
        for s, v, fixed in zip(self.specs, self.values, self.fixed, strict=True):
            self.ps.append(s.with_fixed(self.P[pos : pos + len(v)], fixed))
            pos += len(v)

    def _inputs(self, b: int) -> ca.SX:
        return ca.vertcat(*(self.bus[int(i)] for i in self.schedule.input_slots[b]))

    def _read(self, j: int, due: list[bool]) -> None:
        """Instant j's outputs onto the bus: the delay lines, then every due block in the schedule's order."""
        sch = self.schedule
        for slot, reg in zip(sch.delay_slots, self.regs, strict=True):
            self.bus[int(slot)] = reg[-1]
        for op in sch.evaluate:
            b = op.block
            if not due[b]:
                continue
            if op.set_inputs:
                self.us[b] = self._inputs(b)
            y = self.specs[b].output(self.t[j], self.xs[b], self.us[b], self.ps[b])
            offset = int(sch.output_offsets[b])
            for o in op.outputs:
                self.bus[offset + int(o)] = y[int(o)]

    def _step(self, j: int, due: list[bool]) -> None:
        """Instant j's step: the delay lines written, then every due block's update over its sub-steps."""
        sch = self.schedule
        for r, src in enumerate(sch.delay_src):
            self.regs[r] = [self.bus[int(src)], *self.regs[r][:-1]]
        for b, s in enumerate(self.specs):
            if not due[b]:
                continue
            if sch.reset[b]:
                self.us[b] = self._inputs(b)
            if s.update is None:
                continue
            m, n = sch.multiples[b], self.substeps[b]
            mh = self.hs if m == 1 else m * self.hs
            sub = mh if n == 1 else mh / n
            x = self.xs[b]
            for i in range(n):
                x = s.update(self.t[j] if i == 0 else self.t[j] + i * sub, sub, x, self.us[b], self.ps[b])
            self.xs[b] = x

    def instant(self, j: int, step: bool) -> tuple[list[ca.SX], list[ca.SX]]:
        """Evaluate instant j of the period (and step it): its record and its check values."""
        due = [j % m == 0 for m in self.schedule.multiples]
        self._read(j, due)
        record = self.bus[: self.schedule.n_out]
        if not step:
            return record, []
        self._step(j, due)
        checks = [
            self.specs[c.block].invariants[c.invariant].function(self.xs[c.block], self.ps[c.block])[c.element]
            for c in self.checks
        ]
        return record, checks

    def state(self) -> ca.SX:
        """The fused state after what was built so far."""
        held_u = (u for u, h_b in zip(self.us, self.held, strict=True) if h_b)
        return ca.vertcat(*self.xs, *held_u, *(v for reg in self.regs for v in reg))

    def composition(self) -> Composition:
        """The period function (every instant of one period, stepped) and the record function (instant 0 only)."""
        args, names = [self.X, self.t, self.hs, self.P], ["X", "t", "h", "P"]
        start = (list(self.xs), list(self.us), [list(r) for r in self.regs], list(self.bus))
        rows, qs = [], []
        for j in range(self.length):
            record, q = self.instant(j, True)
            rows.extend(record)
            qs.extend(q)
        outs = [self.state(), ca.vertcat(*rows), ca.vertcat(*qs) if qs else ca.SX(0, 1)]
        period = ca.Function("fused_period", args, outs, names, ["X_next", "Y", "Q"], {"cse": True})
        self.xs[:], self.us[:], self.regs[:], self.bus[:] = start
        record_fn = ca.Function(
            "fused_record", args, [ca.vertcat(*self.instant(0, False)[0])], names, ["y"], {"cse": True}
        )
        offsets_x = np.cumsum([0, *self.sizes_x])
        offsets_p = np.cumsum([0, *(len(v) for v in self.values)])
        blocks = [b.name for b in self.graph.blocks]
        return Composition(
            period,
            record_fn,
            initial_vector(self.graph, self.schedule, self.values),
            np.concatenate(self.values),
            tuple(self.checks),
            self.length,
            {n: slice(int(offsets_x[i]), int(offsets_x[i + 1])) for i, n in enumerate(blocks)},
            {n: slice(int(offsets_p[i]), int(offsets_p[i + 1])) for i, n in enumerate(blocks)},
        )


def held_inputs(graph: GraphSpec, schedule: Schedule) -> list[bool]:
    """Which blocks' inputs are fused state: those of an output read before they are set within the instant
    (Jacobi); elsewhere they are set from the bus before every use."""
    held = [False] * len(graph.blocks)
    for op in schedule.evaluate:
        blk = graph.blocks[op.block]
        if not op.set_inputs and any(blk.depends(blk.outputs[int(o)]) for o in op.outputs):
            held[op.block] = True
    return held


def initial_vector(graph: GraphSpec, schedule: Schedule, values: list[np.ndarray]) -> np.ndarray:
    """The fused state at t = 0 for the blocks' parameter ``values``: initial block states, held inputs at their
    start, delay lines at theirs."""
    specs = [b.spec for b in graph.blocks]
    held = held_inputs(graph, schedule)
    return np.concatenate(
        [
            *(
                np.asarray(s.initial(v), float).ravel() if s.initial is not None else np.zeros(0)  # type: ignore[union-attr]
                for s, v in zip(specs, values, strict=True)
            ),
            *(np.array(b.input_start, float) for b, h_b in zip(graph.blocks, held, strict=True) if h_b),
            *(
                np.full(int(d), float(schedule.bus_start[int(slot)]))
                for d, slot in zip(schedule.delays, schedule.delay_slots, strict=True)
            ),
        ]
    )


C_DIR = Path(__file__).resolve().parent / "c"


class _Chunk:
    """``fused_run`` (c/fused_run.c) over the generated period function: ``periods`` periods per call, in place."""

    def __init__(self, comp: Composition, h: float, periods: int, n_out: int, math: str) -> None:
        sources = generate_c([comp.period, comp.record], "fused")
        sources["fused_run.c"] = (C_DIR / "fused_run.c").read_text()
        path, _ = compile_c(sources, "fused", math=math)
        self.dll = ctypes.CDLL(str(path))
        self.record = ca.external(comp.record.name(), str(path))
        f = comp.period
        n_x, length, n_q = f.nnz_in(0), comp.length, len(comp.checks)
        self.x0, self.h, self.p = np.zeros(n_x), np.array([h]), comp.p.copy()
        self.t = np.zeros(periods * length)
        self.states = np.zeros((periods, n_x))
        self.rows = np.zeros((periods * length, n_out))
        self.q = np.zeros((periods * length, n_q))
        self.work = work_arrays(f)
        self.run_c = self.dll.fused_run
        self.run_c.restype = ctypes.c_long
        self.dims = (periods, length, n_x, n_out, n_q)

    def __call__(self) -> None:
        """Run the periods from ``x0`` at times ``t``; results in ``states``, ``rows``, ``q``."""
        ptr = [a.ctypes.data_as(c_double_p) for a in (self.x0, self.states, self.t, self.h, self.p)]
        done = self.run_c(
            *ptr,
            *map(ctypes.c_long, self.dims),
            self.rows.ctypes.data_as(c_double_p),
            self.q.ctypes.data_as(c_double_p),
            *self.work,
        )
        if done != self.dims[0]:
            raise RuntimeError(f"the fused period function failed in period {done}")


class FusedLoop:
    """A composed graph compiled for ``chunk`` steps per call, on preallocated NumPy buffers (``math``: sim.math)."""

    def __init__(
        self, graph: GraphSpec, schedule: Schedule, h: float, chunk: int, policy: StopPolicy, math: str = "libm"
    ) -> None:
        self.graph, self.h, self.policy = graph, h, policy
        comp = compose(graph, schedule, h)
        self.comp = comp
        self.periods = max(1, chunk // comp.length)
        self._chunk = _Chunk(comp, h, self.periods, schedule.n_out, math)
        self._rec = BufferedFunction(self._chunk.record)
        self._rec.args[2][:] = h
        self._rec.args[3][:] = comp.p
        self.rows, self.q, self.states = self._chunk.rows, self._chunk.q, self._chunk.states

    def _initial_failure(self) -> Outcome | None:
        """A native block whose initial state breaks its invariant stops the run before step 0."""
        return initial_failure(self.graph, self.comp, self.comp.x0, self.comp.p, self.h)

    def run(self, n_steps: int, sink: RecordSink, progress: Callable[[int], None] | None = None) -> Outcome:
        """``n_steps`` base steps into ``sink`` (records k = 0 .. n_steps); never raises for a failing run."""
        h, length = self.h, self.comp.length
        if n_steps % length:
            raise ConfigError(
                f"engine=native runs whole periods of the step multiples ({length} steps of {h:g} s); "
                f"{n_steps} steps is not a multiple: change sim.duration or use engine=master"
            )
        failed = self._initial_failure()
        if failed is not None:
            return failed
        x = self.comp.x0.copy()
        per_call = self.periods * length
        done = 0
        try:
            while done < n_steps:
                self._chunk.x0[:] = x
                self._chunk.t[:] = (done + np.arange(per_call)) * h
                self._chunk()
                take = min(per_call, n_steps - done)
                bad_q = self._first_check(take)
                end = take if bad_q is None else bad_q + 1
                stop = deliver(self.policy, sink, done, self.rows[:end], h, bad_q is not None)
                if stop is not None:
                    return stop
                if bad_q is not None:
                    return self._check_failure(done, bad_q)
                x = self.states[take // length - 1].copy()
                done += take
                if progress is not None:
                    progress(done)
            self._rec.args[0][:] = x
            self._rec.args[1][:] = n_steps * h
            self._rec()
            stop = deliver(self.policy, sink, n_steps, self._rec.res[0][None, :], h, True)
            return stop if stop is not None else Outcome("ok", f"completed {n_steps} steps", n_steps)
        except KeyboardInterrupt:
            return Outcome("interrupted", f"interrupted at {at(done, h)}; the records before it are logged", done)

    def _first_check(self, take: int) -> int | None:
        """The first instant whose step left a block's invariant (its check values after the step)."""
        if not self.comp.checks:
            return None
        bounds = np.array([c.bound for c in self.comp.checks])
        with np.errstate(invalid="ignore"):
            bad = ~(self.q[:take] > bounds).all(axis=1)
        return int(np.argmax(bad)) if bad.any() else None

    def _check_failure(self, done: int, row: int) -> Outcome:
        """The outcome of the step of instant ``done + row`` whose result broke an invariant."""
        return check_failure(self.graph, self.comp.checks, self.q[row], done + row, self.h)


def initial_failure(graph: GraphSpec, comp: Composition, x0: np.ndarray, p: np.ndarray, h: float) -> Outcome | None:
    """The outcome of a fused state ``x0`` (parameters ``p``) that breaks a block's invariant before step 0, or None."""
    for b in graph.blocks:
        s = b.spec
        x, v = x0[comp.state_slices[b.name]], p[comp.parameter_slices[b.name]]
        for inv in s.invariants:  # type: ignore[union-attr]
            values = np.asarray(inv.function(x, v), float).ravel()
            bound = float(v[s.parameter_names.index(inv.bound)])  # type: ignore[union-attr]
            if not (values > bound).all():
                return failure_outcome(invariant_failure(b.name, inv, values, bound, 0.0), 0, h)
    return None


def check_failure(graph: GraphSpec, checks: tuple[Check, ...], values: np.ndarray, k: int, h: float) -> Outcome:
    """The outcome of the step of instant ``k`` whose check ``values`` (one per :class:`Check`) broke an invariant."""
    first = next(i for i, c in enumerate(checks) if not values[i] > c.bound)
    c = checks[first]
    b = graph.blocks[c.block]
    inv = b.spec.invariants[c.invariant]  # type: ignore[union-attr]
    same = [i for i, d in enumerate(checks) if (d.block, d.invariant) == (c.block, c.invariant)]
    return failure_outcome(invariant_failure(b.name, inv, values[same], c.bound, (k + 1) * h), k, h)
