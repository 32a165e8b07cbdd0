"""``hydra/launcher=ray``: Hydra's Ray launcher with this app's stop rules (docs/master.md, the cluster extra).

hydra-ray-launcher 1.2.2 runs each job of a sweep as a Ray task. This subclass keeps the plugin's job body and
differs where the plugin's ``launch`` and defaults fail this app: its jobs went out all at once, so one could
start after a stop signal (here: as the cluster's CPUs free up, none after a stop); its ray.init replaced the
parent's SIGTERM handler with one that exits at once (kept here); a Ray it started listened on every interface
and ran the dashboard (here: 127.0.0.1 only, no dashboard UI); a job's worker exited at once on SIGTERM and so
killed the run's child while it wrote its log (here the job takes it); a dead worker's job was retried into the
same directory (max_retries 0); its object_store_memory default is refused by ray.init when it joins a running
cluster (Ray's default here); and a relative sweep directory was the nodes' working directory (the caller's
here). Hydra instantiates launchers from the hydra_plugins package only, hence this package; it replaces the
plugin's ``hydra/launcher/ray`` config with this one.
"""

import logging
import signal
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydra.core.config_store import ConfigStore
from hydra.core.singleton import Singleton
from hydra.core.utils import JobReturn, configure_log, filter_overrides, setup_globals
from omegaconf import OmegaConf, open_dict

try:  # the cluster extra; without it hydra/launcher=ray is not an option (Hydra scans this module every run)
    import hydra_plugins.hydra_ray_launcher._config  # noqa: F401  (registers the plugin's config, replaced below)
    from hydra_plugins.hydra_ray_launcher.ray_launcher import RayLauncher as HydraRayLauncher
except ImportError:
    HydraRayLauncher = None

log = logging.getLogger(__name__)


def run_hydra_job(*args: Any) -> JobReturn:
    """The plugin's job body in a Ray worker, with SIGTERM as Ctrl-C meanwhile (the worker holds SIGINT back):
    a run takes it as a stop request (vafts_cosim.interrupts.handling leaves a handler of Ray's alone), an
    experiment of many lanes ends ``interrupted`` with the lanes it finished."""
    from hydra_plugins.hydra_ray_launcher._launcher_util import _run_job  # imports ray

    from vafts_cosim.interrupts import interrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        return _run_job(*args)
    finally:
        signal.signal(signal.SIGTERM, previous)


@dataclass
class RayConf:
    """``hydra.launcher.ray``: the arguments of ray.init (the driver) and of ray.remote (each job's task)."""

    # address null: a local Ray for the sweep, every server on 127.0.0.1; host:6379 joins a running cluster
    # (ray start --head ...: each node imports this package and shares the sweep directory). object_store_memory
    # null: Ray's default (the plugin's 75 MB is refused by ray.init when it joins a running cluster)
    init: dict[str, Any] = field(
        default_factory=lambda: {"address": None, "include_dashboard": False, "object_store_memory": None}
    )
    # one CPU per job; a job whose worker died is not run again into its directory (a run's crash ends it as
    # crashed in any case, in its own child process)
    remote: dict[str, Any] = field(default_factory=lambda: {"num_cpus": 1, "max_retries": 0})


@dataclass
class RayLauncherConf:
    """``hydra/launcher=ray``."""

    _target_: str = "hydra_plugins.vafts_ray_launcher.ray_launcher.RayLauncher"
    ray: RayConf = field(default_factory=RayConf)


class RayLauncher(HydraRayLauncher or object):  # type: ignore[misc]
    """Hydra's Ray launcher with this app's stop rules and a local Ray on 127.0.0.1 (the module's docstring)."""

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Run the jobs, at most as many at once as the cluster has CPUs for; after a SIGINT or SIGTERM to this
        process no further job starts, and the sweep ends with KeyboardInterrupt once the running ones are done
        (vafts_cosim.app.own_process: an interrupted job just ends)."""
        from vafts_cosim.engines.cluster import local_ray_settings
        from vafts_cosim.errors import ConfigError, fail
        from vafts_cosim.interrupts import received, signals_kept

        assert self.config is not None
        local_ray_settings(self.ray_cfg.init.get("address"))
        import ray
        from hydra_plugins.hydra_ray_launcher._launcher_util import start_ray

        setup_globals()
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        sweep_dir = Path(str(self.config.hydra.sweep.dir))
        sweep_dir.mkdir(parents=True, exist_ok=True)
        log.info(f"Ray Launcher is launching {len(job_overrides)} jobs, sweep output dir: {sweep_dir}")
        with signals_kept():
            try:
                start_ray(self.ray_cfg.init)
            except (ValueError, TypeError, RuntimeError, ConnectionError) as exc:  # ray.init refuses its arguments
                fail("vafts-sim", ConfigError(f"hydra.launcher.ray.init: {exc}"))
        cpus = float(self.ray_cfg.remote.get("num_cpus") or 1)
        slots = max(1, int(ray.cluster_resources().get("CPU", 1) // cpus))
        returns: list[JobReturn | None] = [None] * len(job_overrides)
        waiting = list(enumerate(job_overrides))
        running: dict[Any, int] = {}
        while waiting or running:
            while waiting and len(running) < slots and not received:
                i, overrides = waiting.pop(0)
                running[self._submit(initial_job_idx + i, overrides, sweep_dir.absolute())] = i
            if not running:
                break
            done, _ = ray.wait(list(running), num_returns=1)
            i = running.pop(done[0])
            try:
                returns[i] = ray.get(done[0])
            except Exception:
                if not received:  # after a stop, a job that raised (an experiment's) leaves the others to finish
                    raise
        if received:
            raise KeyboardInterrupt
        return [r for r in returns if r is not None]

    def _submit(self, idx: int, overrides: Sequence[str], sweep_dir: Path) -> Any:
        """Job ``idx`` as a Ray task of ``hydra.launcher.ray.remote`` (as the plugin builds it), into ``sweep_dir``
        as this process sees it: a worker of a running cluster has the working directory of its ``ray start``."""
        import ray

        assert self.hydra_context is not None and self.config is not None and self.task_function is not None
        log.info(f"\t#{idx} : {' '.join(filter_overrides(overrides))}")
        sweep_config = self.hydra_context.config_loader.load_sweep_config(self.config, list(overrides))
        with open_dict(sweep_config):
            sweep_config.hydra.job.id = f"job_id_for_{idx}"
            sweep_config.hydra.job.num = idx
            sweep_config.hydra.sweep.dir = str(sweep_dir)
        task = ray.remote(**OmegaConf.to_container(self.ray_cfg.remote, resolve=True))(run_hydra_job)
        return task.remote(self.hydra_context, sweep_config, self.task_function, Singleton.get_state())


if HydraRayLauncher is not None:
    ConfigStore.instance().store(group="hydra/launcher", name="ray", node=RayLauncherConf, provider="vafts_cosim")
