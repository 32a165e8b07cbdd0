"""The sampled controller as a block: measurements and an optional external reference in, torque out."""

from __future__ import annotations

from collections.abc import Mapping

import casadi as ca

from vafts_cosim.blocks.names import MODEL_IDENTIFIERS
from vafts_cosim.blocks.spec import BlockSpec, block_function, signature
from vafts_cosim.controllers.admittance import OUTER_LOOPS
from vafts_cosim.controllers.controller import (
    ADAPTATIONS,
    CTRL_INPUT,
    CTRL_OUTPUT,
    CTRL_PARAMS,
    CTRL_REFERENCE,
    CTRL_STATE,
    INNER_LAWS,
    REFERENCE_SOURCES,
    controller_expressions,
)
from vafts_cosim.controllers.robust import REMEDIES, REMEDY_PARAMS
from vafts_cosim.controllers.sliding import SWITCHING_FORMS
from vafts_cosim.controllers.task_space import TASK_SPACES
from vafts_cosim.layout import Field, Layout

#: the controller's own setting: the sample period assumed at the first sample
CTRL_SETTINGS = Layout(
    (Field("sample_time", 1, "s", "nominal sample period T, used at the first sample (before the first step)"),)
)
#: block state: the controller memory z and T, the length of the previous sample period
CTRL_BLOCK_STATE = Layout((*CTRL_STATE.fields, Field("period", 1, "s", "T: length of the previous sample period")))

#: integer-coded mode parameters of the controller -> their codes
CTRL_MODES: Mapping[str, Mapping[str, int]] = {
    "inner_law": INNER_LAWS,
    "task_space": TASK_SPACES,
    "switching_form": SWITCHING_FORMS,
    "adaptation": ADAPTATIONS,
    "outer_loop": OUTER_LOOPS,
    "reference_source": REFERENCE_SOURCES,
}


def controller_block(robust: bool = False) -> BlockSpec:
    """Figs. 1 and 6: one sample of reference, outer loop, inner loop and saturation per step.

    The output at t uses T of the previous period (``sample_time`` before the first step), so it
    depends only on what is known at t; ``update`` commits z and records T = h. ``robust`` adds the
    REMEDY_PARAMS of the robust adaptive laws (docs/model.md D30-D32): the block ``controller_robust``.
    """
    params = CTRL_PARAMS + REMEDY_PARAMS if robust else CTRL_PARAMS
    t, h, x, u, p = signature(CTRL_BLOCK_STATE, CTRL_INPUT + CTRL_REFERENCE, params + CTRL_SETTINGS)
    z, period = x[: CTRL_STATE.size], x[CTRL_STATE.size]
    meas, ref = u[: CTRL_INPUT.size], u[CTRL_INPUT.size :]
    remedy = p[CTRL_PARAMS.size : params.size] if robust else None
    y, z_next = controller_expressions(t, period, z, meas, ref, p[: CTRL_PARAMS.size], remedy)
    x0 = ca.vertcat(ca.SX.zeros(CTRL_STATE.size), p[params.size])
    args = [("t", t), ("x", x), ("u", u), ("p", p)]
    suffix = "_robust" if robust else ""
    return BlockSpec(
        name="controller" + suffix,
        model_identifier=MODEL_IDENTIFIERS["controller" + suffix],
        description="Variable admittance + adaptive fixed-time SMC of Gao et al. (Robotica 2024), one sample per step"
        + (", with a robust adaptive law (docs/model.md D30-D32)" if robust else ""),
        input_groups=(("INPUT", CTRL_INPUT), ("REFERENCE", CTRL_REFERENCE)),
        outputs=CTRL_OUTPUT,
        parameters=params,
        settings=CTRL_SETTINGS,
        state=CTRL_BLOCK_STATE,
        output=block_function("controller" + suffix + "_output", args, [("y", y)]),
        update=block_function(
            "controller" + suffix + "_update", [args[0], ("h", h), *args[1:]], [("x_next", ca.vertcat(z_next, h))]
        ),
        initial=block_function("controller" + suffix + "_initial", [("p", p)], [("x0", x0)]),
        integers={**CTRL_MODES, "remedy": REMEDIES} if robust else CTRL_MODES,
        roles={"tau": "torque_command"},
    )


def robust_controller_block() -> BlockSpec:
    """The controller block with a robust adaptive law (docs/model.md D30-D32)."""
    return controller_block(robust=True)
