"""The wheel's packages, derived from the tree so a moved or added folder cannot fall out of the list.

Every folder of vafts_cosim/ (the C sources' folders too) is a package, and so is every folder of the top-level
conf/ and docs/, shipped inside it as vafts_cosim.conf and vafts_cosim.docs (vafts_cosim.paths finds them there).
hydra_plugins/vafts_ray_launcher is the app's Hydra launcher plugin (Hydra loads launchers from that namespace only).
"""

from pathlib import Path

from setuptools import find_namespace_packages, setup

#: top-level folders shipped inside the package: their package name and folder
MAPPED = {"vafts_cosim.conf": "conf", "vafts_cosim.docs": "docs"}
#: the data files a package folder ships beside its modules
DATA = ["*.c", "*.h", "*.yaml", "*.md", "*.json"]


def _mapped_packages() -> list[str]:
    """vafts_cosim.conf, vafts_cosim.conf.controller, ...: one package per folder of conf/ and docs/."""
    root = Path(__file__).parent
    return [
        ".".join([name, *d.relative_to(root / folder).parts])
        for name, folder in MAPPED.items()
        for d in [root / folder, *sorted(p for p in (root / folder).rglob("*") if p.is_dir())]
        if "__pycache__" not in d.parts
    ]


setup(
    packages=[
        *find_namespace_packages(
            include=["vafts_cosim", "vafts_cosim.*", "hydra_plugins.vafts_ray_launcher"], exclude=["*__pycache__"]
        ),
        *_mapped_packages(),
    ],
    package_dir=MAPPED,
    package_data={"": DATA},
)
