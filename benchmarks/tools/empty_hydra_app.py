"""The least a Hydra app that runs FMUs and logs to MCAP costs to start and end: ``hydra.main`` with no config, whose
task only imports what such a run cannot do without (numpy, fmpy's FMI 2.0 binding, the MCAP writer).

``benchmarks/bench_step.py`` times a whole run of it beside ``vafts-sim``'s and FMPy's (docs/performance.md,
"A whole run against FMPy's"): Hydra's own start-up (its import, the composition of its ``hydra`` config, the job's
``.hydra/`` record and logging) is in every Hydra app's run, ours included. It starts as a single ``vafts-sim`` run
does, with Hydra's core plugins only and numpy's OpenBLAS on one thread, so that it is the floor of our run and
not more. Usage: ``python benchmarks/tools/empty_hydra_app.py hydra.run.dir=DIR``.
"""

from __future__ import annotations

import importlib
import os
from collections import defaultdict

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

# numpy reads the thread count when it loads (in the task)
import hydra
from hydra.core.plugins import Plugins
from hydra.core.singleton import Singleton
from omegaconf import DictConfig


class CorePlugins(Plugins):
    """Hydra's plugin registry with its core plugins only (no launcher or sweeper package is scanned)."""

    def _initialize(self) -> None:
        self.plugin_type_to_subclass_list = defaultdict(list)
        self.class_name_to_class = {}
        found, self.stats = self._scan_all_plugins(modules=[importlib.import_module("hydra._internal.core_plugins")])
        for clazz in found:
            self._register(clazz)


@hydra.main(config_path=None, version_base="1.3")
def main(cfg: DictConfig) -> None:
    """Load what a run over FMUs logged to MCAP needs, and nothing more."""
    import fmpy.fmi2  # noqa: F401
    import mcap.writer  # noqa: F401
    import numpy  # noqa: F401


if __name__ == "__main__":
    Singleton._instances[Plugins] = type.__call__(CorePlugins)
    main()
