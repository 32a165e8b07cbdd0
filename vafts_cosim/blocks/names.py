"""The FMI model identifier of each native block's FMU, by the block's registry name (vafts_cosim.blocks).

Declared apart from the blocks so that an FMU is recognised as one of ours without building every block's CasADi
functions (a run over our FMUs builds the declarations of its own blocks only).
"""

MODEL_IDENTIFIERS: dict[str, str] = {
    "plant": "VaftsOmniPlant",
    "controller": "VaftsController",
    "controller_robust": "VaftsControllerRobust",
    "wall": "VaftsWall",
    "sensor": "VaftsSensor",
}
