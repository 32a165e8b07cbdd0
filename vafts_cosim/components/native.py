"""Any native block (a :class:`~vafts_cosim.blocks.spec.BlockSpec`) as a master component, in generated C.

One class serves every block: its output, update and invariant functions, with the block's modes and
switched-off effects fixed (folded away), are compiled once per process and combination into one
library and called on preallocated NumPy buffers (CasADi ``Function.buffer``), so a step allocates
nothing. Sub-steps follow :func:`~vafts_cosim.blocks.spec.substep_count`.
"""

from __future__ import annotations

import functools

import casadi as ca
import numpy as np

from vafts_cosim.blocks import block
from vafts_cosim.blocks.spec import BlockSpec, substep_count
from vafts_cosim.codegen import BufferedFunction, CompiledLibrary, compile_functions
from vafts_cosim.components.base import Component, Ports
from vafts_cosim.graph.spec import GraphBlock
from vafts_cosim.stop import invariant_failure


def output_update(spec: BlockSpec) -> ca.Function | None:
    """``(t, h, x, u, p) -> (y, x_next)`` in one evaluation, for a stateful block without sub-steps.

    An executor that reads a block's outputs and then steps it with the same inputs (the controller
    in the paper loop) evaluates the block once instead of twice; the values are those of
    ``output`` and ``update`` (the same expressions, shared).
    """
    if spec.update is None or spec.internal_step is not None:
        return None
    t, h, x, u, p = spec.symbols()
    return ca.Function(
        f"{spec.name}_output_update",
        [t, h, x, u, p],
        [spec.output(t, x, u, p), spec.update(t, h, x, u, p)],
        ["t", "h", "x", "u", "p"],
        ["y", "x_next"],
        {"cse": True},
    )


def advance(spec: BlockSpec) -> ca.Function | None:
    """``(t, h, x, u, p, t_next) -> (x_next, y_next, *invariants)``: a step, the outputs after it and its checks.

    For a stateful block without direct feedthrough (the plant) the outputs at the next instant are a
    function of the new state alone, so an executor can take them from the step that made the state:
    kinematics, outputs and invariants (M(q) at the new state) share their subexpressions in one
    evaluation. The values are those of ``update``, ``output`` and the invariants called one by one.
    """
    if spec.update is None or any(spec.feedthrough.values()):
        return None
    (t, h, x, u, p), t_next = spec.symbols(), ca.SX.sym("t_next")
    x_next = spec.update(t, h, x, u, p)
    checks = [inv.function(x_next, p) for inv in spec.invariants]
    return ca.Function(
        f"{spec.name}_advance",
        [t, h, x, u, p, t_next],
        [x_next, spec.output(t_next, x_next, u, p), *checks],
        ["t", "h", "x", "u", "p", "t_next"],
        ["x_next", "y_next", *(inv.name for inv in spec.invariants)],
        {"cse": True},
    )


def with_fixed(f: ca.Function, spec: BlockSpec, fixed: tuple[tuple[int, float], ...]) -> ca.Function:
    """``f`` (same signature) with the ``fixed`` entries of its parameter argument as constants."""
    args = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    i = f.name_in().index("p")
    call = [*args[:i], spec.with_fixed(args[i], fixed), *args[i + 1 :]]
    return ca.Function(f.name(), args, f.call(call), f.name_in(), f.name_out(), {"cse": True})


def block_functions(spec: BlockSpec, fixed: tuple[tuple[int, float], ...] = ()) -> list[ca.Function]:
    """The functions of a block that executors call: output, update, output_update, advance and invariants.

    ``fixed``: parameter entries to fold in every function (:meth:`BlockSpec.fixed_entries`: the modes and
    switched-off effects of one run); the parameter argument keeps its place, so callers do not change."""
    fused = [f for f in (output_update(spec), advance(spec)) if f is not None]
    functions = [
        spec.output,
        *([spec.update] if spec.update is not None else []),
        *fused,
        *(i.function for i in spec.invariants),
    ]
    return [with_fixed(f, spec, fixed) for f in functions] if fixed else functions


def constant_outputs(spec: BlockSpec, fixed: tuple[tuple[int, float], ...], params: np.ndarray) -> np.ndarray | None:
    """The outputs of a stateless block without invariants whose output, with the run's ``fixed`` entries, depends
    on neither time nor inputs (the wall with the contact disabled), else None: an executor evaluates it once."""
    if not spec.stateless or spec.invariants:
        return None
    f = with_fixed(spec.output, spec, fixed) if fixed else spec.output  # (t, x, u, p) -> y
    if any(f.sparsity_jac(i, 0).nnz() for i in (0, 2)):
        return None
    return np.asarray(f(0.0, np.zeros(0), np.zeros(spec.inputs.size), params), float).ravel()


@functools.cache
def block_library(name: str, fixed: tuple[tuple[int, float], ...] = (), math: str = "libm") -> CompiledLibrary:
    """The compiled functions of native block ``name`` with the ``fixed`` parameter entries under sim.math
    ``math``, in one shared library (cached on disk by source hash: one per combination of modes and effects a
    run uses)."""
    return compile_functions(block_functions(block(name), fixed), f"block_{name}", math=math)


@functools.cache
def _library(name: str, fixed: tuple[tuple[int, float], ...], math: str) -> dict[str, ca.Function]:
    lib = block_library(name, fixed, math)
    return {n: lib.load(n) for n in lib.names}


class NativeBlock(Component):
    """A native block: ``get_outputs`` evaluates ``output`` at the current time, ``step`` runs ``update``."""

    def __init__(self, graph_block: GraphBlock) -> None:
        spec = graph_block.spec
        if spec is None:
            raise ValueError(f"{graph_block.name} is not a native block")
        super().__init__(graph_block.name, Ports.of(graph_block))
        self.spec = spec
        self.params = np.array([float(graph_block.parameters[n]) for n in spec.parameter_names])
        self.fixed = spec.fixed_entries(self.params)
        self.math = graph_block.math
        lib = _library(spec.name, self.fixed, self.math)
        self._out = BufferedFunction(lib[spec.output.name()])  # t, x, u, p
        self._out.args[3][:] = self.params
        self._x = self._out.args[1]
        self._u = self._out.args[2]
        self._upd = BufferedFunction(lib[spec.update.name()]) if spec.update is not None else None  # t, h, x, u, p
        if self._upd is not None:
            self._upd.args[4][:] = self.params
        self._checks = [(inv, BufferedFunction(lib[inv.function.name()])) for inv in spec.invariants]  # x, p
        for _, f in self._checks:
            f.args[1][:] = self.params
        names = spec.parameter_names
        self.bounds = [float(self.params[names.index(inv.bound)]) for inv in spec.invariants]
        self.internal_step = float(self.params[names.index(spec.internal_step)]) if spec.internal_step else None
        self.x0 = self._initial()
        self.u0 = np.array(graph_block.input_start, float)
        self.t = 0.0
        self._fresh = False

    def _initial(self) -> np.ndarray:
        if self.spec.initial is None:
            return np.zeros(0)
        return np.asarray(self.spec.initial(self.params), float).ravel()

    def _check(self, t: float) -> None:
        """The block's invariants at the state of time ``t``; a violation is a failed step."""
        for (inv, f), bound in zip(self._checks, self.bounds, strict=True):
            f.args[0][:] = self._x
            f()
            values = f.res[0]
            if not (values > bound).all():
                raise invariant_failure(self.name, inv, values, bound, t)

    def initialize(self, t0: float) -> None:
        self.t = t0
        self._x[:] = self.x0
        self._u[:] = self.u0
        self._fresh = False
        self._check(t0)

    def set_inputs(self, values: np.ndarray) -> None:
        self._u[:] = values
        self._fresh = False

    def get_outputs(self, t: float) -> np.ndarray:
        if not self._fresh or t != self._out.args[0][0]:
            self._out.args[0][0] = t
            self._out()
            self._fresh = True
        return self._out.res[0]

    def step(self, t: float, h: float) -> None:
        self._fresh = False
        self.t = t + h
        if self._upd is None:
            return
        n = substep_count(h, self.internal_step) if self.internal_step is not None else 1
        hs = h / n
        args, x_next = self._upd.args, self._upd.res[0]
        args[1][0] = hs
        args[3][:] = self._u
        for i in range(n):
            args[0][0] = t + i * hs
            args[2][:] = self._x
            self._upd()
            self._x[:] = x_next
        self._check(self.t)

    def terminate(self) -> None:
        """Nothing to release: the compiled library stays loaded for the process."""
