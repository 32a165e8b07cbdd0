"""The compiled stepping core (c/core.c): a Schedule run in C over FMUs, native blocks and hardware links.

Python does what is not on the hot path: it instantiates and initializes the FMUs (their own
shared libraries, through :class:`~vafts_cosim.components.fmu.FmuComponent`), loads the native blocks'
generated functions, connects the hardware links (their handshake), fills the C tables (value
references, bus slots, function pointers, buffers) and checks every block of records with the stop
policy. A hardware link is an external block: the core calls the C step its
:class:`~vafts_cosim.components.hardware.CompiledLink` names, knowing nothing of its transport. Per
instant the core makes exactly the calls the Python loop makes, in the same order, so both give
bit-identical records.

A graph without a hardware link runs a block of instants per call. A graph with one (a run paced to
wall-clock time) runs whole in one call of ``vafts_core_paced`` from a thread of its own, inside the
links' real-time section, while the main thread drains the records from a ring to the sinks
(:meth:`CompiledLoop._paced`): no Python between two deadlines.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
from collections.abc import Callable
from ctypes import POINTER, Structure, c_bool, c_double, c_int, c_long, c_longlong, c_uint, c_void_p
from pathlib import Path

import casadi as ca
import fmpy
import numpy as np

from vafts_cosim import supervise
from vafts_cosim.blocks.spec import substep_count
from vafts_cosim.codegen.compile import CompiledLibrary, compile_c
from vafts_cosim.components.base import Component
from vafts_cosim.components.fmu import FMI3, FmuComponent, ended, step_status
from vafts_cosim.components.hardware import CompiledLink, HardwareLink
from vafts_cosim.components.native import NativeBlock, advance, block_library, constant_outputs, output_update
from vafts_cosim.engines.python import PythonLoop, RecordSink, Rollback, deliver
from vafts_cosim.errors import ComponentError
from vafts_cosim.graph.schedule import Schedule
from vafts_cosim.interrupts import native_thread
from vafts_cosim.stop import Outcome, StopPolicy, at, failure_outcome, invariant_failure

C_DIR = Path(__file__).resolve().parent / "c"
#: the FmiApi role of each CALL_* of core.c that an FMU makes (CALL_GET: the getter of the failing kind)
_ROLES = ("set", "Real", "step")
KIND_FMI2, KIND_CASADI, KIND_FMI3, KIND_EXTERNAL = 0, 1, 2, 3
CALL_STEP, CALL_TERMINATE, CALL_EXTERNAL, CALL_SAVE = 2, 4, 5, 6
#: fmi2Discard / fmi3Discard
DISCARD = 2
#: how long the paced run's consumer waits between two drains of the ring [s]
DRAIN_EVERY = 0.005

c_long_p, c_double_p = POINTER(c_long), POINTER(c_double)


class Call(Structure):
    """casadi_call.h's Call: a generated function's entry point with its argument, result and work arrays."""

    _fields_ = [
        ("eval", c_void_p),
        ("arg", POINTER(c_double_p)),
        ("res", POINTER(c_double_p)),
        ("iw", POINTER(c_longlong)),
        ("w", c_double_p),
    ]


class Block(Structure):
    _fields_ = [
        ("kind", c_int),
        ("multiple", c_int),
        ("reset", c_int),
        ("n_in", c_int),
        ("in_slots", c_long_p),
        ("u", c_double_p),
        ("instance", c_void_p),
        ("set_real", c_void_p),
        ("do_step", c_void_p),
        ("get_state", c_void_p),
        ("state", c_void_p),
        ("boolean_status", c_void_p),
        ("real_status", c_void_p),
        ("ended", c_int),
        ("in_vr", POINTER(c_uint)),
        ("t", c_double_p),
        ("h", c_double_p),
        ("x", c_double_p),
        ("x_next", c_double_p),
        ("n_x", c_int),
        ("y", c_double_p),
        ("output", Call),
        ("update", Call),
        ("output_update", Call),
        ("advance", Call),
        ("use_output_update", c_int),
        ("cached", c_int),
        ("use_advance", c_int),
        ("advanced", c_int),
        ("t_next", c_double_p),
        ("n_sub", c_int),
        ("n_inv", c_int),
        ("invariant", POINTER(Call)),
        ("n_inv_calls", c_int),
        ("inv_value", c_double_p),
        ("inv_bound", c_double_p),
        ("external", c_void_p),
        ("external_self", c_void_p),
    ]


class Eval(Structure):
    _fields_ = [
        ("block", c_int),
        ("set_inputs", c_int),
        ("n_typed", c_int * 3),
        ("vr", POINTER(c_uint) * 3),
        ("typed_slot", c_long_p * 3),
        ("real_buf", c_double_p),
        ("int_buf", POINTER(c_int)),
        ("bool_buf", POINTER(c_bool)),
        ("get_real", c_void_p),
        ("get_integer", c_void_p),
        ("get_boolean", c_void_p),
        ("n_ports", c_int),
        ("ports", c_long_p),
        ("slots", c_long_p),
    ]


class Core(Structure):
    _fields_ = [
        ("n_blocks", c_int),
        ("blocks", POINTER(Block)),
        ("n_eval", c_int),
        ("eval", POINTER(Eval)),
        ("n_out", c_int),
        ("bus", c_double_p),
        ("n_delay", c_int),
        ("delay_slots", c_long_p),
        ("delay_src", c_long_p),
        ("delays", c_long_p),
        ("depth", c_long),
        ("history", c_double_p),
        ("h", c_double),
        ("save_states", c_int),
    ]


class Failure(Structure):
    _fields_ = [
        ("k", c_long),
        ("block", c_int),
        ("call", c_int),
        ("status", c_int),
        ("element", c_int),
        ("time", c_double),
        ("trail", POINTER(ctypes.c_int)),
    ]


def failure_record() -> Failure:
    """A failure record of the core, writing where the run is to the supervisor's trail when there is one."""
    trail = supervise.TRAIL
    return Failure() if trail is None else Failure(trail=ctypes.cast(trail.core_pointer, POINTER(ctypes.c_int)))


class Rules(Structure):
    """The stop policy's record rules (every value finite, limits on columns) for the paced run."""

    _fields_ = [("n", c_int), ("cols", c_long_p), ("limits", c_double_p)]


class Ring(Structure):
    """core.c's Ring: records from the paced run to Python (the counters are C11 atomics, read through core.c)."""

    _fields_ = [
        ("capacity", c_long),
        ("rows", c_double_p),
        ("ks", c_long_p),
        ("head", c_long),
        ("tail", c_long),
        ("dropped", c_long),
        ("stop", c_int),
    ]


@functools.cache
def core_library() -> ctypes.CDLL:
    """c/core.c compiled (cached by source hash) against FMPy's FMI 2.0 headers (it declares the FMI 3.0 calls)."""
    headers = Path(fmpy.__file__).parent / "c-code"
    sources = {name: (C_DIR / name).read_text() for name in ("core.c", "casadi_call.h", "stop_rules.h")}
    for name in ("fmi2FunctionTypes.h", "fmi2TypesPlatform.h"):
        sources[name] = (headers / name).read_text()
    path, _ = compile_c(sources, "vafts_core", ("-I", str(C_DIR), "-O3", "-std=c11"))
    lib = ctypes.CDLL(str(path))  # CDLL releases the GIL for the duration of each call
    lib.vafts_core_run.argtypes = [POINTER(Core), c_long, c_long, c_long, c_double_p, POINTER(Failure)]
    lib.vafts_core_run.restype = c_long
    lib.vafts_core_paced.argtypes = [POINTER(Core), c_long, c_long, POINTER(Rules), POINTER(Ring), POINTER(Failure)]
    lib.vafts_core_paced.restype = c_long
    for name in ("vafts_ring_head", "vafts_ring_dropped"):
        getattr(lib, name).argtypes, getattr(lib, name).restype = [POINTER(Ring)], c_long
    lib.vafts_ring_release.argtypes, lib.vafts_ring_release.restype = [POINTER(Ring), c_long], None
    lib.vafts_ring_stop.argtypes, lib.vafts_ring_stop.restype = [POINTER(Ring)], None
    lib.vafts_core_sizeof.argtypes, lib.vafts_core_sizeof.restype = [c_int], ctypes.c_size_t
    for i, mirror in enumerate((Call, Block, Eval, Core, Failure, Rules, Ring)):
        if (size := lib.vafts_core_sizeof(i)) != ctypes.sizeof(mirror):
            raise RuntimeError(f"{path}: sizeof({mirror.__name__}) {size} != ctypes mirror {ctypes.sizeof(mirror)}")
    return lib


def c_entry_points(components: list[Component]) -> bool:
    """Every component can run in the core: FMUs, native blocks and hardware links with a compiled step."""
    return all(
        isinstance(c, FmuComponent | NativeBlock) or (isinstance(c, HardwareLink) and c.compiled) for c in components
    )


class Keep:
    """Owns every buffer the C tables point into, for the life of the core."""

    def __init__(self) -> None:
        self.items: list[object] = []

    def longs(self, values: object) -> ctypes.Array:
        a = np.ascontiguousarray(np.asarray(values, dtype=np.int64).ravel())
        self.items.append(a)
        return a.ctypes.data_as(c_long_p)

    def doubles(self, n_or_values: int | np.ndarray) -> ctypes._Pointer:
        """A buffer of zeros (an int) or a copy of the values, as a pointer the C tables hold."""
        a = np.zeros(n_or_values) if isinstance(n_or_values, int) else np.array(n_or_values, dtype=float)
        a = np.ascontiguousarray(a)
        self.items.append(a)
        return a.ctypes.data_as(c_double_p)

    def obj(self, o: object) -> object:
        self.items.append(o)
        return o


class NativeCalls:
    """The C entry points of a library's generated functions (the same library as their Python calls)."""

    def __init__(self, lib: CompiledLibrary, keep: Keep) -> None:
        self.dll = ctypes.CDLL(str(lib.path))
        self.funcs = {n: lib.load(n) for n in lib.names}
        self.keep = keep

    def call(self, name: str, args: list[ctypes._Pointer], results: list[ctypes._Pointer]) -> Call:
        """A Call of function ``name`` with argument and result pointers, work arrays sized by its query."""
        f: ca.Function = self.funcs[name]
        sz_arg, sz_res, sz_iw, sz_w = f.sz_arg(), f.sz_res(), f.sz_iw(), f.sz_w()
        arg = (c_double_p * max(sz_arg, len(args)))(*args)
        res = (c_double_p * max(sz_res, len(results)))(*results)
        iw = (c_longlong * max(sz_iw, 1))()
        w = (c_double * max(sz_w, 1))()
        self.keep.obj((arg, res, iw, w))
        return Call(ctypes.cast(getattr(self.dll, name), c_void_p).value, arg, res, iw, ctypes.cast(w, c_double_p))


class CompiledLoop:
    """Runs a Schedule over FMU and native components in the compiled core at base step ``h``."""

    def __init__(
        self,
        schedule: Schedule,
        components: list[Component],
        h: float,
        policy: StopPolicy,
        chunk: int = 512,
        ring: int = 16384,
        rollback: Rollback | None = None,
    ) -> None:
        """``chunk``: instants per call; ``ring``: records the paced run (a graph with a hardware link) buffers;
        ``rollback``: sim.on_discard=retry (FMU graphs without links: the retry runs the Python loop's)."""
        if not c_entry_points(components):
            others = [c.name for c in components if not isinstance(c, FmuComponent | NativeBlock | HardwareLink)]
            raise ValueError(f"the compiled core runs FMUs, native blocks and compiled links only; not: {others}")
        self.s, self.components, self.h, self.policy, self.chunk = schedule, components, h, policy, chunk
        self.links = [c for c in components if isinstance(c, HardwareLink)]
        self.ring = ring
        #: records of the paced run lost to a full ring (the consumer fell behind): not in the sinks
        self.dropped = 0
        self.rollback = rollback
        self._python = PythonLoop(schedule, components, h, policy, rollback)
        self.lib = core_library()

    def _native(self, b: int, comp: NativeBlock, keep: Keep) -> Block:
        """The table entry of a native block: its state, inputs and outputs as buffers of the calls."""
        s, spec = self.s, comp.spec
        calls = NativeCalls(block_library(spec.name, comp.fixed, comp.math), keep)
        params, t_p, h_p = keep.doubles(comp.params), keep.doubles(1), keep.doubles(1)
        x_p, x_next_p = keep.doubles(comp.x0), keep.doubles(spec.state.size)
        u_p, y_p = keep.doubles(comp.u0), keep.doubles(spec.outputs.size)
        block = Block(kind=KIND_CASADI, multiple=s.multiples[b], reset=int(s.reset[b]), n_in=len(comp.u0))
        block.in_slots, block.u, block.t, block.h = keep.longs(s.input_slots[b]), u_p, t_p, h_p
        block.x, block.x_next, block.n_x, block.y = x_p, x_next_p, spec.state.size, y_p
        block.output = calls.call(spec.output.name(), [t_p, x_p, u_p, params], [y_p])
        if spec.update is not None:
            block.update = calls.call(spec.update.name(), [t_p, h_p, x_p, u_p, params], [x_next_p])
        ops = [op for op in s.evaluate if op.block == b]
        both = output_update(spec)
        if both is not None and len(ops) == 1 and ops[0].set_inputs and not s.reset[b]:
            block.output_update = calls.call(both.name(), [t_p, h_p, x_p, u_p, params], [y_p, x_next_p])
            block.use_output_update = 1
        block.n_sub = substep_count(s.multiples[b] * self.h, comp.internal_step) if comp.internal_step else 1
        sizes = [inv.function.numel_out(0) for inv in spec.invariants]
        values_p = keep.doubles(sum(sizes))
        bounds = np.concatenate([np.full(n, bd) for n, bd in zip(sizes, comp.bounds, strict=True)]) if sizes else []
        invs, outs, pos = [], [], 0
        for inv, n in zip(spec.invariants, sizes, strict=True):
            outs.append(ctypes.cast(ctypes.addressof(values_p.contents) + 8 * pos, c_double_p))
            invs.append(calls.call(inv.function.name(), [x_p, params], [outs[-1]]))
            pos += n
        stepped = advance(spec)
        if stepped is not None and not block.use_output_update:
            block.t_next = keep.doubles(1)
            args = [t_p, h_p, x_p, u_p, params, block.t_next]
            block.advance = calls.call(stepped.name(), args, [x_next_p, y_p, *outs])
            block.use_advance = 1
        block.n_inv, block.n_inv_calls = sum(sizes), len(invs)
        block.invariant = ctypes.cast(keep.obj((Call * max(1, len(invs)))(*invs)), POINTER(Call))
        block.inv_value, block.inv_bound = values_p, keep.doubles(bounds)
        return block

    def _fmu(self, b: int, comp: FmuComponent, keep: Keep) -> Block:
        """The table entry of an FMU: its instance and its version's functions (it is initialized already)."""
        s = self.s
        instance, fn = comp.entry_points()
        u_p = keep.doubles(len(comp.inputs))
        kind = KIND_FMI3 if comp.api is FMI3 else KIND_FMI2
        block = Block(kind=kind, multiple=s.multiples[b], reset=int(s.reset[b]), n_in=len(comp.inputs))
        block.in_slots, block.u = keep.longs(s.input_slots[b]), u_p
        block.instance, block.set_real, block.do_step = instance, fn["set"], fn["step"]
        block.boolean_status, block.real_status = fn.get("boolean_status"), fn.get("real_status")
        block.get_state, block.state = fn["get_state"], ctypes.addressof(comp.state)
        block.in_vr = ctypes.cast(comp._in_vr, POINTER(c_uint))
        self._fns[b] = fn
        return block

    def open(self) -> tuple[Core, Failure, int, int]:
        """The C tables over the initialized components for a caller that ticks them from C: the core, its
        failure record and the addresses of ``vafts_core_tick(core, k, failure)`` and ``vafts_core_read``."""
        self._keep = Keep()
        self._core = self._tables(self._keep)
        tick, read = (ctypes.cast(getattr(self.lib, n), c_void_p).value for n in ("vafts_core_tick", "vafts_core_read"))
        return self._core, failure_record(), int(tick or 0), int(read or 0)

    def _link(self, b: int, comp: HardwareLink, keep: Keep) -> Block:
        """The table entry of a hardware link (connected already): an external block, its own C step over its state."""
        s, c = self.s, comp.compiled_link()
        block = Block(kind=KIND_EXTERNAL, multiple=s.multiples[b], reset=int(s.reset[b]), n_in=len(comp.inputs))
        block.in_slots, block.u = keep.longs(s.input_slots[b]), keep.doubles(len(comp.inputs))
        block.y = c.outputs.ctypes.data_as(c_double_p)
        block.external, block.external_self = c.step, c.state
        self._compiled_links[b] = c  # it owns what external_self points into
        return block

    def _eval(self, op: object, keep: Keep) -> Eval:
        s = self.s
        b = op.block  # type: ignore[attr-defined]
        comp = self.components[b]
        ports = np.asarray(op.outputs, dtype=np.int64)  # type: ignore[attr-defined]
        slots = int(s.output_offsets[b]) + ports
        e = Eval(block=b, set_inputs=int(op.set_inputs))  # type: ignore[attr-defined]
        if isinstance(comp, FmuComponent):
            fn = self._fns[b]
            e.get_real, e.get_integer, e.get_boolean = fn["Real"], fn["Integer"], fn["Boolean"]
            types = comp.block.output_types
            for i, kind in enumerate(("Real", "Integer", "Boolean")):
                mine = [p for p in ports if types[p] == kind]
                e.n_typed[i] = len(mine)
                vr = [comp.variables[comp.outputs[p]].valueReference for p in mine]
                e.vr[i] = ctypes.cast(keep.obj((c_uint * max(1, len(vr)))(*vr)), POINTER(c_uint))
                e.typed_slot[i] = keep.longs(np.asarray(mine, dtype=np.int64) + int(s.output_offsets[b]))
            e.real_buf = keep.doubles(len(ports))
            e.int_buf = ctypes.cast(keep.obj((c_int * max(1, len(ports)))()), POINTER(c_int))
            e.bool_buf = ctypes.cast(keep.obj((c_bool * max(1, len(ports)))()), POINTER(c_bool))
        else:
            e.n_ports, e.ports, e.slots = len(ports), keep.longs(ports), keep.longs(slots)
        return e

    def _tables(self, keep: Keep) -> Core:
        s = self.s
        self._fns: dict[int, dict] = {}
        self._compiled_links: dict[int, CompiledLink] = {}
        blocks = [
            self._fmu(b, c, keep)
            if isinstance(c, FmuComponent)
            else self._link(b, c, keep)
            if isinstance(c, HardwareLink)
            else self._native(b, c, keep)  # type: ignore[arg-type]
            for b, c in enumerate(self.components)
        ]
        # a block whose outputs are constants in this run is evaluated here, once: its outputs stay on the bus
        bus, constant = s.bus_start.copy(), set()
        for b, c in enumerate(self.components):
            y = constant_outputs(c.spec, c.fixed, c.params) if isinstance(c, NativeBlock) else None
            if y is not None:
                bus[s.output_offsets[b] : s.output_offsets[b + 1]] = y
                constant.add(b)
        evals = [self._eval(op, keep) for op in s.evaluate if op.block not in constant]
        bus_p, history_p = keep.doubles(bus), keep.doubles(s.history)
        core = Core(
            n_blocks=len(blocks),
            blocks=ctypes.cast(keep.obj((Block * len(blocks))(*blocks)), POINTER(Block)),
            n_eval=len(evals),
            eval=ctypes.cast(keep.obj((Eval * max(1, len(evals)))(*evals)), POINTER(Eval)),
            n_out=s.n_out,
            bus=bus_p,
            n_delay=len(s.delays),
            delay_slots=keep.longs(s.delay_slots),
            delay_src=keep.longs(s.delay_src),
            delays=keep.longs(s.delays),
            depth=len(s.history),
            history=history_p,
            h=self.h,
            save_states=int(self.rollback is not None),
        )
        return core

    def failure(self, f: Failure) -> Outcome:
        """The outcome of a failed call, worded as the Python loop words it."""
        comp = self.components[f.block]
        k = int(f.k)
        if f.call == CALL_EXTERNAL:
            return failure_outcome(self._compiled_links[f.block].failure(int(f.status), k * self.h), k, self.h)
        if isinstance(comp, FmuComponent):
            status = int(f.status)
            if f.call == CALL_TERMINATE:  # done whole: the instant after the step is recorded (core.c ended_whole)
                flag = "terminateSimulation" if comp.api is FMI3 else "fmi2Terminated"
                mh = int(self.s.multiples[f.block]) * self.h
                exc = ended(comp.name, comp.api.functions["step"], k * self.h, mh, f.time, flag)
                return failure_outcome(exc, k + int(f.element), self.h)
            if f.call == CALL_STEP:
                return failure_outcome(self._step_error(comp, f), k, self.h)
            call = comp.api.functions["get_state" if f.call == CALL_SAVE else _ROLES[f.call]]
            return failure_outcome(comp._fail(call, status), k, self.h)
        spec = comp.spec  # type: ignore[attr-defined]
        values = np.asarray(self._inv_values(f.block))
        pos = 0
        for inv, bound in zip(spec.invariants, comp.bounds, strict=True):  # type: ignore[attr-defined]
            n = inv.function.numel_out(0)
            if pos <= f.element < pos + n:
                return failure_outcome(
                    invariant_failure(comp.name, inv, values[pos : pos + n], bound, (k + 1) * self.h), k, self.h
                )
            pos += n
        raise AssertionError("invariant element out of range")

    def _step_error(self, comp: FmuComponent, f: Failure) -> ComponentError:
        """The error of an FMU's refused step, worded as FmuComponent.step words it (a Discard: DiscardError)."""
        status = int(f.status)
        said = f"{comp.api.functions['step']} at t = {int(f.k) * self.h:.6g} s"
        return comp._fail(said, status, step_status(status), status)

    def _retry(self, f: Failure) -> Outcome | None:
        """After an FMU's Discard (sim.on_discard=retry): the Python loop's retry over the same FMUs and the core's
        own bus (the states C saved before the step); None when the step was redone, else how the run ends."""
        comp, k = self.components[f.block], int(f.k)
        helper = self._python
        helper.bus, helper.ended = np.ctypeslib.as_array(self._core.bus, shape=(len(self.s.bus_start),)), None
        try:
            helper.retry(k, self._step_error(comp, f))  # type: ignore[arg-type]
        except ComponentError as exc:
            return failure_outcome(exc, k, self.h)
        return None

    @property
    def retries(self) -> int:
        """Steps redone after a Discard, as the Python loop counts them."""
        return self._python.retries

    def _inv_values(self, b: int) -> np.ndarray:
        blk = self._core.blocks[b]
        return np.ctypeslib.as_array(blk.inv_value, shape=(blk.n_inv,)).copy()

    def run(self, n_steps: int, sink: RecordSink, progress: Callable[[int], None] | None = None) -> Outcome:
        """Initialize, run ``n_steps`` base steps into ``sink``, terminate; never raises for a failing run."""
        keep = Keep()
        failure = failure_record()
        self._k0 = 0
        try:
            for c in self.components:
                if isinstance(c, HardwareLink):
                    c.connect(0.0)
                else:
                    c.initialize(0.0)
            self._core = self._tables(keep)
            if self.links:
                return self._paced(n_steps, sink, progress, keep, failure)
            return self._blocks(n_steps, sink, progress, failure)
        except ComponentError as exc:
            return failure_outcome(exc, self._k0, self.h)
        except KeyboardInterrupt:
            k0 = self._k0
            return Outcome("interrupted", f"interrupted at {at(k0, self.h)}; the records before it are logged", k0)
        finally:
            for c in self.components:
                c.terminate()

    def _blocks(
        self, n_steps: int, sink: RecordSink, progress: Callable[[int], None] | None, failure: Failure
    ) -> Outcome:
        """The run in calls of ``chunk`` instants, each block of records checked and delivered between them."""
        h, rows = self.h, np.empty((self.chunk + 1, self.s.n_out))  # + 1: the instant after an FMU's end
        rows_p = rows.ctypes.data_as(c_double_p)
        k0 = 0
        while k0 <= n_steps:
            count = min(self.chunk, n_steps + 1 - k0)
            filled = int(
                self.lib.vafts_core_run(ctypes.byref(self._core), k0, count, n_steps, rows_p, ctypes.byref(failure))
            )
            failed, retried = failure.block >= 0, None
            if failed and self.rollback is not None and failure.call == CALL_STEP and failure.status == DISCARD:
                retried = self._retry(failure)
                failed = retried is not None  # redone: the run goes on from the next instant
            stop = deliver(self.policy, sink, k0, rows[:filled], h, failed or k0 + filled > n_steps) if filled else None
            if stop is not None:
                return stop
            if failed:
                return retried or self.failure(failure)
            k0 = self._k0 = k0 + filled
            if progress is not None:
                progress(min(k0, n_steps))
        return Outcome("ok", f"completed {n_steps} steps", n_steps)

    def _paced(
        self,
        n_steps: int,
        sink: RecordSink,
        progress: Callable[[int], None] | None,
        keep: Keep,
        failure: Failure,
    ) -> Outcome:
        """The whole run in one call of ``vafts_core_paced`` on a thread of its own, in the links' real-time sections.

        This thread drains the ring every DRAIN_EVERY s into the sink, holding back the newest record
        until the next one (or the end) says whether it is the last. A stop request (Ctrl-C, SIGTERM:
        ``progress`` raises KeyboardInterrupt) sets the ring's stop flag: the run ends before its next
        instant and every record it made is delivered. A record the full ring dropped is counted
        (``self.dropped``), never waited for; the run's last record is taken from the bus if it was.
        """
        n_out, cap = self.s.n_out, self.ring
        rows, ks = np.empty((cap, n_out)), np.empty(cap, dtype=np.int64)
        ring = Ring(capacity=cap, rows=rows.ctypes.data_as(c_double_p), ks=ks.ctypes.data_as(c_long_p))
        p = self.policy
        rules = Rules(n=len(p.cols), cols=keep.longs(p.cols), limits=keep.doubles(p.limits))
        result: list[int | BaseException] = []

        def pace() -> None:
            try:
                with contextlib.ExitStack() as sections:
                    for c in self._compiled_links.values():
                        sections.enter_context(c.realtime)
                    args = (ctypes.byref(self._core), 0, n_steps, ctypes.byref(rules), ctypes.byref(ring))
                    result.append(int(self.lib.vafts_core_paced(*args, ctypes.byref(failure))))
            except BaseException as exc:  # re-raised by the consumer
                result.append(exc)

        def take(taken: int) -> tuple[int, np.ndarray, np.ndarray]:
            head = int(self.lib.vafts_ring_head(ctypes.byref(ring)))
            slots = np.arange(taken, head) % cap
            got = ks[slots], rows[slots]  # copies: the slots are the run's again once released
            self.lib.vafts_ring_release(ctypes.byref(ring), head)
            return head, *got

        taken, held_k, held_rows = 0, ks[:0].copy(), rows[:0].copy()
        interrupted = False
        halt = functools.partial(self.lib.vafts_ring_stop, ctypes.byref(ring))
        with native_thread(pace, "vafts-paced-run", halt) as thread:
            try:
                while thread.is_alive():
                    thread.join(DRAIN_EVERY)
                    taken, new_k, new_rows = take(taken)
                    if not len(new_k):
                        continue
                    all_k, all_rows = np.concatenate([held_k, new_k]), np.concatenate([held_rows, new_rows])
                    held_k, held_rows = all_k[-1:], all_rows[-1:]
                    stop = self._deliver(sink, all_k[:-1], all_rows[:-1], False)
                    if stop is not None:
                        return stop
                    if progress is not None:
                        progress(min(int(held_k[0]), n_steps))
            except KeyboardInterrupt:
                interrupted = True
        if isinstance(result[0], BaseException):
            raise result[0]
        done = result[0]
        self.dropped = int(self.lib.vafts_ring_dropped(ctypes.byref(ring)))
        taken, new_k, new_rows = take(taken)
        all_k, all_rows = np.concatenate([held_k, new_k]), np.concatenate([held_rows, new_rows])
        if done and (not len(all_k) or all_k[-1] != done - 1):  # the ring dropped the last record: the bus has it
            all_k = np.append(all_k, done - 1)
            all_rows = np.concatenate([all_rows, np.ctypeslib.as_array(self._core.bus, (n_out,))[None, :]])
            self.dropped -= 1
        stop = self._deliver(sink, all_k, all_rows, True) if done else None
        if stop is not None:
            return stop
        if failure.block >= 0:
            return self.failure(failure)
        if interrupted and done <= n_steps:
            k = max(done - 1, 0)
            return Outcome("interrupted", f"interrupted at {at(k, self.h)}; the records before it are logged", k)
        return Outcome("ok", f"completed {n_steps} steps", n_steps)

    def _deliver(self, sink: RecordSink, ks: np.ndarray, rows: np.ndarray, last: bool) -> Outcome | None:
        """:func:`deliver` of the records of instants ``ks``, per run of consecutive ones (the ring may drop some)."""
        cuts = np.flatnonzero(np.diff(ks) != 1) + 1
        for i, (seg_k, seg_rows) in enumerate(zip(np.split(ks, cuts), np.split(rows, cuts), strict=True)):
            if len(seg_k):
                stop = deliver(self.policy, sink, int(seg_k[0]), seg_rows, self.h, last and i == len(cuts))
                if stop is not None:
                    return stop
        return None
