"""The device's joint sensing as a block: the plant's true q, q' in, what the driver reports out.

The model is vafts_cosim.models.sensor (docs/model.md D21-D23); this block adds what a graph needs: the
initial state from the scenario's start, and the length of the previous tick in the state (as the
controller block keeps T), so that the output at t uses only what is known at t.
"""

from __future__ import annotations

import casadi as ca

from vafts_cosim.blocks.names import MODEL_IDENTIFIERS
from vafts_cosim.blocks.spec import BlockSpec, block_function, signature
from vafts_cosim.layout import Field, Layout
from vafts_cosim.models.sensor import SENSOR_INPUT, SENSOR_OUTPUT, SENSOR_PARAMS, SENSOR_STATE, sensor_functions

#: the sensor's own settings: where the device starts (at rest: its previous tick read q0, qd0) and its tick
SENSOR_SETTINGS = Layout(
    (
        Field("q0", 3, "rad", "joint positions at the start: the previous tick read their encoder counts"),
        Field("qd0", 3, "rad/s", "joint velocities at the start: the previous tick's velocity estimate"),
        Field("sample_time", 1, "s", "servo tick h assumed at the first sample (before the first step)"),
    )
)
#: block state: the model's previous-tick measurement and the length of the previous tick
SENSOR_BLOCK_STATE = Layout((*SENSOR_STATE.fields, Field("period", 1, "s", "length of the previous tick")))


def sensor_block() -> BlockSpec:
    """One servo tick of encoder quantization, velocity estimation and delay (vafts_cosim.models.sensor)."""
    f = sensor_functions()
    t, h, x, u, p = signature(SENSOR_BLOCK_STATE, SENSOR_INPUT, SENSOR_PARAMS + SENSOR_SETTINGS)
    z, period = x[: SENSOR_STATE.size], x[SENSOR_STATE.size]
    model, settings = p[: SENSOR_PARAMS.size], SENSOR_SETTINGS.split(p[SENSOR_PARAMS.size :])
    x0 = ca.vertcat(f["initial"](settings["q0"], settings["qd0"], model), settings["sample_time"])
    args = [("t", t), ("x", x), ("u", u), ("p", p)]
    return BlockSpec(
        name="sensor",
        model_identifier=MODEL_IDENTIFIERS["sensor"],
        description="Joint sensing of the PHANToM Omni: encoder counts, velocity from positions, one tick late",
        input_groups=(("INPUT", SENSOR_INPUT),),
        outputs=SENSOR_OUTPUT,
        parameters=SENSOR_PARAMS,
        settings=SENSOR_SETTINGS,
        state=SENSOR_BLOCK_STATE,
        output=block_function("sensor_output", args, [("y", f["output"](z, u, period, model))]),
        update=block_function(
            "sensor_update", [args[0], ("h", h), *args[1:]], [("x_next", ca.vertcat(f["update"](z, u, h, model), h))]
        ),
        initial=block_function("sensor_initial", [("p", p)], [("x0", x0)]),
    )
