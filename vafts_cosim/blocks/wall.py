"""The contact wall as a block: end-effector position and velocity in, contact force out; no state."""

from __future__ import annotations

from vafts_cosim.blocks.names import MODEL_IDENTIFIERS
from vafts_cosim.blocks.spec import BlockSpec, block_function, signature
from vafts_cosim.layout import Field, Layout
from vafts_cosim.models.contact import WALL_PARAMS, wall_force
from vafts_cosim.models.omni import PLANT_OUTPUT

WALL_INPUT = Layout((PLANT_OUTPUT.field("ee_position"), PLANT_OUTPUT.field("ee_velocity")))
WALL_OUTPUT = Layout((Field("force", 3, "N", "contact force on the end effector, as a force/torque sensor reads it"),))


def wall_block() -> BlockSpec:
    """The unilateral spring-damper wall of vafts_cosim.models.contact, memoryless (direct feedthrough)."""
    t, _, x, u, p = signature(Layout(()), WALL_INPUT, WALL_PARAMS)
    return BlockSpec(
        name="wall",
        model_identifier=MODEL_IDENTIFIERS["wall"],
        description="Contact environment: a wall with stiffness and damping, read by an end-effector F/T sensor",
        input_groups=(("INPUT", WALL_INPUT),),
        outputs=WALL_OUTPUT,
        parameters=WALL_PARAMS,
        settings=Layout(()),
        state=Layout(()),
        output=block_function(
            "wall_output", [("t", t), ("x", x), ("u", u), ("p", p)], [("force", wall_force(u[:3], u[3:], p))]
        ),
        update=None,
        initial=None,
        # a disabled contact is a wall of zero stiffness and damping (config.packing.wall_vector)
        switches=("stiffness", "damping"),
    )
