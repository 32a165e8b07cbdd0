"""The project's own FMUs by file: which model and FMI version a path names, and its ports before it is built.

A graph names our FMUs by path (``${project:}/fmus/VaftsOmniPlant.fmu``, ``.../fmus/fmi3/...``). Reading
the graph needs only their modelDescription, which is generated here from the same declaration the
builder uses, without compiling anything; the FMU itself is built when a run instantiates it
(vafts_cosim.components.fmu).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from fmpy import read_model_description
from fmpy.model_description import ModelDescription

from vafts_cosim.paths import fmu_dir

#: file name of each of our FMUs -> its key in fmu_specs()
OUR_FMUS = {"VaftsOmniPlant.fmu": "plant", "VaftsController.fmu": "controller", "VaftsWall.fmu": "wall"}
#: the GUID (instantiation token) of a planned description: the built FMU's own replaces it
PLANNED_GUID = "{00000000-0000-0000-0000-000000000000}"
#: the folder under fmu_dir() of each FMI version
VERSION_DIRS = {"2.0": "", "3.0": "fmi3"}


def own_fmu(path: Path) -> tuple[str, str] | None:
    """(model key, FMI version) when ``path`` is where the builder puts one of our FMUs, else None."""
    if path.name not in OUR_FMUS:
        return None
    for version, sub in VERSION_DIRS.items():
        if path.parent.resolve() == (fmu_dir() / sub).resolve():
            return OUR_FMUS[path.name], version
    return None


def planned_description(key: str, version: str) -> ModelDescription:
    """The modelDescription our FMU ``key`` of FMI ``version`` will have (ports, variables, value references).

    Its declarations load here, for an FMU not built yet: a run over built FMUs reads theirs from the files."""
    from vafts_cosim.fmu.model_description import model_description
    from vafts_cosim.fmu.spec import fmu_specs

    text = model_description(fmu_specs()[key], PLANNED_GUID, "vafts-cosim", ["sources.c"], version)
    with tempfile.TemporaryDirectory(prefix="vafts-md-") as tmp:
        xml = Path(tmp) / "modelDescription.xml"
        xml.write_text(text)
        return read_model_description(str(xml))
