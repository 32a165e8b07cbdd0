"""Model declarations as blocks (vafts_cosim.blocks.spec) and the registry a config may name."""

from __future__ import annotations

import functools
from collections.abc import Callable

from vafts_cosim.blocks.controller import controller_block, robust_controller_block
from vafts_cosim.blocks.names import MODEL_IDENTIFIERS
from vafts_cosim.blocks.plant import plant_block
from vafts_cosim.blocks.sensor import sensor_block
from vafts_cosim.blocks.spec import BlockSpec
from vafts_cosim.blocks.wall import wall_block

#: native blocks by the config's ``model`` name: the only models a config can create
BLOCK_FACTORIES: dict[str, Callable[[], BlockSpec]] = {
    "plant": plant_block,
    "controller": controller_block,
    "controller_robust": robust_controller_block,
    "wall": wall_block,
    "sensor": sensor_block,
}


@functools.cache
def block(name: str) -> BlockSpec:
    """The declaration of the native block ``name`` (built once per process, checked)."""
    spec = BLOCK_FACTORIES[name]()
    spec.check()
    return spec


def by_model_identifier() -> dict[str, str]:
    """FMU model identifier -> native block name: our FMUs are these blocks."""
    return {MODEL_IDENTIFIERS[n]: n for n in BLOCK_FACTORIES}
