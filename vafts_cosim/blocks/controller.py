"""The sampled controller as a block: measurements and an optional external reference in, torque out."""

from __future__ import annotations

from collections.abc import Mapping

import casadi as ca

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


def controller_block() -> BlockSpec:
    """Figs. 1 and 6: one sample of reference, outer loop, inner loop and saturation per step.

    The output at t uses T of the previous period (``sample_time`` before the first step), so it
    depends only on what is known at t; ``update`` commits z and records T = h.
    """
    t, h, x, u, p = signature(CTRL_BLOCK_STATE, CTRL_INPUT + CTRL_REFERENCE, CTRL_PARAMS + CTRL_SETTINGS)
    z, period = x[: CTRL_STATE.size], x[CTRL_STATE.size]
    meas, ref = u[: CTRL_INPUT.size], u[CTRL_INPUT.size :]
    y, z_next = controller_expressions(t, period, z, meas, ref, p[: CTRL_PARAMS.size])
    x0 = ca.vertcat(ca.SX.zeros(CTRL_STATE.size), p[CTRL_PARAMS.size])
    args = [("t", t), ("x", x), ("u", u), ("p", p)]
    return BlockSpec(
        name="controller",
        model_identifier="VaftsController",
        description="Variable admittance + adaptive fixed-time SMC of Gao et al. (Robotica 2024), one sample per step",
        input_groups=(("INPUT", CTRL_INPUT), ("REFERENCE", CTRL_REFERENCE)),
        outputs=CTRL_OUTPUT,
        parameters=CTRL_PARAMS,
        settings=CTRL_SETTINGS,
        state=CTRL_BLOCK_STATE,
        output=block_function("controller_output", args, [("y", y)]),
        update=block_function("controller_update", [args[0], ("h", h), *args[1:]], [("x_next", ca.vertcat(z_next, h))]),
        initial=block_function("controller_initial", [("p", p)], [("x0", x0)]),
        integers=CTRL_MODES,
        roles={"tau": "torque_command"},
    )
