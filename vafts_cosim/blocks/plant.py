"""The PHANToM Omni plant as a block: torque and contact force in, joint and end-effector state out."""

from __future__ import annotations

import casadi as ca

from vafts_cosim.blocks.names import MODEL_IDENTIFIERS
from vafts_cosim.blocks.spec import BlockSpec, Invariant, block_function, signature
from vafts_cosim.layout import Field, Layout
from vafts_cosim.models.omni import (
    PLANT_INPUT,
    PLANT_OUTPUT,
    PLANT_PARAMS,
    PLANT_STATE,
    leading_minors,
    mass_matrix,
    plant_output,
    rk4_step,
)

#: the plant's own settings: its initial state, the RK4 internal step and the validity tolerance of M(q)
PLANT_SETTINGS = Layout(
    (
        Field("q0", 3, "rad", "initial joint positions q(t0)"),
        Field("qd0", 3, "rad/s", "initial joint velocities q'(t0)"),
        Field("internal_step", 1, "s", "RK4 step d: a step h takes max(1, ceil(h/d - 1e-9)) equal sub-steps"),
        Field("minor_tol", 1, "", "M(q) counts as positive definite while every leading minor exceeds this"),
    )
)


def plant_block() -> BlockSpec:
    """(1)-(2) with the Omni model (49)-(52): RK4 sub-steps with u held, outputs from the state only."""
    t, h, x, u, p = signature(PLANT_STATE, PLANT_INPUT, PLANT_PARAMS + PLANT_SETTINGS)
    model, settings = p[: PLANT_PARAMS.size], PLANT_SETTINGS.split(p[PLANT_PARAMS.size :])
    k = PLANT_PARAMS.split(model)["k"]
    args = [("t", t), ("h", h), ("x", x), ("u", u), ("p", p)]
    return BlockSpec(
        name="plant",
        model_identifier=MODEL_IDENTIFIERS["plant"],
        description="PHANToM Omni dynamics of Gao et al. (Robotica 2024), (48)-(52), fixed-step RK4",
        input_groups=(("INPUT", PLANT_INPUT),),
        outputs=PLANT_OUTPUT,
        parameters=PLANT_PARAMS,
        settings=PLANT_SETTINGS,
        state=PLANT_STATE,
        output=block_function("plant_output", [*args[:1], *args[2:]], [("y", plant_output(x, model))]),
        update=block_function("plant_update", args, [("x_next", rk4_step(t, x, u, h, model))]),
        initial=block_function("plant_initial", [("p", p)], [("x0", ca.vertcat(settings["q0"], settings["qd0"]))]),
        internal_step="internal_step",
        switches=("friction_viscous", "friction_coulomb", "stop_stiffness", "stop_damping"),
        invariants=(
            Invariant(
                "minors",
                block_function(
                    "plant_minors", [("x", x), ("p", p)], [("minors", leading_minors(mass_matrix(x[:3], k)))]
                ),
                "minor_tol",
                "M(q) is not positive definite",
                "docs/model.md D18",
            ),
        ),
    )
