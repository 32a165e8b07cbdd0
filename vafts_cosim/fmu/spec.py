"""What each FMU exposes, derived from its block's declaration (vafts_cosim.blocks): variables, functions, hooks.

The FMU variables of a block are ``Layout.scalar_names()`` of its parameters, settings, input
groups and outputs, in that order; their value references are their positions in one flat array.
The C side gets the offsets from the generated header, so ``v + VR_PARAMS`` is exactly the
parameter vector the CasADi functions take. ``<ModelStructure>`` dependencies come from the
block's ``output`` function, as the feedthrough of every engine does.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from omegaconf import DictConfig

from vafts_cosim.blocks import block
from vafts_cosim.blocks.spec import BlockSpec
from vafts_cosim.config.compose import load_config
from vafts_cosim.config.packing import block_parameters
from vafts_cosim.controllers.controller import CTRL_INPUT, CTRL_STATE, controller_function
from vafts_cosim.layout import Field, Layout
from vafts_cosim.models.contact import wall_function
from vafts_cosim.models.omni import plant_functions

PARAMETER, INPUT, OUTPUT = "parameter", "input", "output"


@dataclass(frozen=True)
class Block:
    """A contiguous run of FMU variables with one causality, ``VR_<NAME>`` in the generated header."""

    name: str
    layout: Layout
    causality: str
    start: tuple[float, ...] = ()
    integers: Mapping[str, Mapping[str, int]] = field(default_factory=dict)


@dataclass(frozen=True)
class Variable:
    """One scalar FMU variable; ``vr`` is both its value reference and its index in the C array."""

    name: str
    vr: int
    block: Block
    field: Field
    start: float
    is_integer: bool
    bounds: tuple[float, float] | None

    @property
    def causality(self) -> str:
        return self.block.causality


@dataclass(frozen=True)
class FmuSpec:
    """Everything the builder needs to make one FMU."""

    key: str
    model_identifier: str
    description: str
    blocks: tuple[Block, ...]
    functions: tuple[ca.Function, ...]
    hooks: str
    n_state: int
    step_size: float
    #: the block the FMU is built from (its ports, parameters and output function)
    block: BlockSpec

    @property
    def casadi_name(self) -> str:
        return f"casadi_{self.key}"

    def variables(self) -> list[Variable]:
        """All scalar variables in value-reference order (outputs last, which the C wrapper relies on)."""
        out: list[Variable] = []
        for b in self.blocks:
            for name, f, _ in b.layout.scalar_names():
                codes = b.integers.get(f.name)
                vr = len(out)
                start = b.start[vr - self.offset(b.name)] if b.start else 0.0
                bounds = (float(min(codes.values())), float(max(codes.values()))) if codes else None
                out.append(Variable(name, vr, b, f, float(start), codes is not None, bounds))
        return out

    def offset(self, block: str) -> int:
        """Value reference of the first variable of ``block``."""
        start = 0
        for b in self.blocks:
            if b.name == block:
                return start
            start += b.layout.size
        raise KeyError(block)

    def dependencies(self) -> tuple[dict[int, list[int]], dict[int, list[int]]]:
        """Structural dependencies per output vr: on inputs while stepping, on all knowns at initialization."""
        spec = self.block
        t, _, x, u, p = spec.symbols()
        y = spec.output(t, x, u, p)
        y0 = ca.substitute(y, x, spec.initial(p)) if spec.initial is not None else y
        knowns = ca.vertcat(p, u)  # value-reference order: parameters, settings, inputs
        inputs = set(range(p.numel(), knowns.numel()))
        first_out = self.offset(OUTPUT.upper())

        def deps(expr: ca.SX, allowed: set[int] | None) -> dict[int, list[int]]:
            sp = ca.jacobian(expr, knowns).sparsity()
            rows: dict[int, list[int]] = {first_out + i: [] for i in range(expr.numel())}
            for r, c in zip(sp.row(), sp.get_col(), strict=True):
                if allowed is None or c in allowed:
                    rows[first_out + r].append(c)
            return {k: sorted(set(d)) for k, d in rows.items()}

        return deps(y, inputs), deps(y0, None)


def _block(
    name: str,
    layout: Layout,
    causality: str,
    start: np.ndarray | list[float] | None = None,
    integers: Mapping[str, Mapping[str, int]] | None = None,
) -> Block:
    """A Block with its start values checked against the layout size."""
    values = () if start is None else tuple(float(s) for s in np.asarray(start, float).ravel())
    if values and len(values) != layout.size:
        raise ValueError(f"block {name}: {len(values)} start values for {layout.size} variables")
    return Block(name, layout, causality, values, dict(integers or {}))


def _spec(
    spec: BlockSpec,
    cfg: DictConfig,
    functions: tuple[ca.Function, ...],
    n_state: int,
    step_size: float,
    input_start: Mapping[str, np.ndarray] | None = None,
) -> FmuSpec:
    """The FMU of ``spec`` with start values from ``cfg`` (the parameter set of its block)."""
    values = np.array(list(block_parameters(cfg, spec.name).values()))
    n_par = spec.parameters.size
    blocks = [_block("PARAMS", spec.parameters, PARAMETER, values[:n_par], integers=spec.integers)]
    if spec.settings.size:
        blocks.append(_block("EXTRA", spec.settings, PARAMETER, values[n_par:]))
    starts = input_start or {}
    for name, layout in spec.input_groups:
        blocks.append(_block(name, layout, INPUT, starts.get(name, np.zeros(layout.size))))
    blocks.append(_block("OUTPUT", spec.outputs, OUTPUT))
    return FmuSpec(
        key=spec.name,
        model_identifier=spec.model_identifier,
        description=spec.description,
        blocks=tuple(blocks),
        functions=functions,
        hooks=f"model_{spec.name}.c",
        n_state=n_state,
        step_size=step_size,
        block=spec,
    )


def plant_spec(cfg: DictConfig) -> FmuSpec:
    """VaftsOmniPlant: tau, force -> q, q', end-effector position and velocity (RK4 sub-steps inside doStep)."""
    f = plant_functions(1)
    spec = block("plant")
    step = float(cfg.sim.step) / int(cfg.sim.substeps)
    return _spec(spec, cfg, (f["step"], f["output"], f["minors"]), spec.state.size, step)


def controller_spec(cfg: DictConfig) -> FmuSpec:
    """VaftsController: the sampled VAC + AFTSMC/SMC controller, every mode and gain a parameter.

    Its measurement inputs start at the scenario's initial position, so the FMU alone starts at rest there.
    """
    meas = CTRL_INPUT.pack({"q": list(cfg.scenario.q0), "qd": 0.0, "force": 0.0})
    # state: z, the length of the previous step, whether a step was taken (model_controller.c)
    return _spec(
        block("controller"), cfg, (controller_function(),), CTRL_STATE.size + 2, float(cfg.sim.step), {"INPUT": meas}
    )


def wall_spec(cfg: DictConfig) -> FmuSpec:
    """VaftsWall: unilateral spring-damper wall, end-effector position and velocity -> contact force."""
    # memoryless; one unused state element because C99 has no zero-length arrays
    return _spec(block("wall"), cfg, (wall_function(),), 1, float(cfg.sim.step))


#: scenario whose (enabled) contact gives the wall FMU's default parameters
WALL_DEFAULT_SCENARIO = "collision"


def fmu_specs(cfg: DictConfig | None = None) -> dict[str, FmuSpec]:
    """The three FMUs with start values from ``cfg``.

    By default: the composed default config, except the wall, whose defaults come from the
    ``collision`` scenario (the default scenario has no contact, i.e. a wall of zero stiffness).
    """
    base = load_config() if cfg is None else cfg
    contact = load_config([f"scenario={WALL_DEFAULT_SCENARIO}"]) if cfg is None else cfg
    return {s.key: s for s in (plant_spec(base), controller_spec(base), wall_spec(contact))}
