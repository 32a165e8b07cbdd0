"""``vafts-sim``: the Hydra app that runs one config (or a multirun sweep) and logs it (docs/master.md).

Each run writes ``run.mcap`` and ``summary.json`` into its Hydra run directory and prints one line.
A failed run in a multirun is caught and summarised so the other jobs go on; Ctrl-C (or SIGTERM)
ends the running job as ``interrupted`` and stops the sweep, keeping every finished run. A single
run exits with its status's code (:data:`EXIT_CODES`).
"""

from __future__ import annotations

import os

# a run's linear algebra is of 3-vectors (the compiled core and the FMUs do the rest), and OpenBLAS's thread pool
# costs about 0.05 s of CPU to start (docs/performance.md): one thread, unless the user chose; read when numpy
# loads (below, with the config schema)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import atexit
import contextlib
import gc
import importlib
import inspect
import logging
import pkgutil
import signal
import sys
import threading
from collections import defaultdict
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any, NoReturn

import hydra
from hydra._internal.hydra import Hydra
from hydra._internal.utils import (
    create_automatic_config_search_path,
    detect_calling_file_or_module_from_task_function,
    detect_task_name,
    run_and_report,
)
from hydra.core.config_search_path import ConfigSearchPath, SearchPathQuery
from hydra.core.global_hydra import GlobalHydra
from hydra.core.hydra_config import HydraConfig
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.plugins import Plugins, _is_concrete_plugin_type
from hydra.core.singleton import Singleton
from hydra.errors import MissingConfigException
from hydra.experimental.callback import Callback
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from vafts_cosim import rundir
from vafts_cosim.config.compose import CONF_DIR, check_overrides, readable
from vafts_cosim.config.validate import validate
from vafts_cosim.console import plain_when_redirected, say
from vafts_cosim.controllers.task_space import POSITION_UNITS
from vafts_cosim.errors import ConfigError, RunDirError, fail
from vafts_cosim.interrupts import SweepInterrupt, handling, received, wait_for_running_jobs

#: exit code of a single run by its status (docs/master.md); a config error at start exits with "error"'s
EXIT_CODES = {
    "ok": 0,
    "terminated": 0,
    "error": 1,
    "diverged": 2,
    "degraded": 3,
    "link_lost": 4,
    "crashed": 5,
    "interrupted": 130,
}
#: seconds a multirun waits after Ctrl-C for the jobs in worker processes to close their logs
SWEEP_GRACE = 10.0


def error_metric(summary: dict[str, Any], unit: str) -> str:
    """``, max|e| after T_max 6.15 s: 0.000172 rad``: the tracking error from T_max on, with its units.

    The window starts at the AFTSMC's T_max for every law (the runs compare there); it is called T_max only for a
    law that has the bound.
    """
    from vafts_cosim.settling import BOUNDED_LAWS

    m = summary.get("metrics") or {}
    after, t_max = m.get("max_abs_error_after_t_max"), m.get("t_max")
    if not after:
        return ""
    since = "T_max " if summary.get("controller") in BOUNDED_LAWS else ""
    return f", max|e| after {since}{t_max:.3g} s: {max(after):.3g} {unit}"


def result_line(summary: dict[str, Any], out_dir: Path, unit: str = "rad") -> str:
    """One line: what ran, its status, speed, the key metric (tracking error in ``unit``) and where the log is."""
    from vafts_cosim.run import describe

    metric = error_metric(summary, unit)
    rate = summary.get("steps_per_s") or 0.0
    what = describe(summary)
    text = (
        f"[{summary['status']}] {what}: {summary['steps']} steps ({summary['sim_time']:.4g} s) in "
        f"{summary['wall_time_s']:.3g} s ({rate:.3g} steps/s){metric} -> {out_dir / 'run.mcap'}"
    )
    if summary["status"] != "ok":
        text += f" | {summary['message']}"
    return text


#: the command line of ``hydra.main`` (hydra-core 1.3, pinned): flag names -> argparse options. Hydra keeps its
#: parser private (``hydra._internal``); this copy lets the pre-check read the overrides as Hydra will, and
#: tests/test_app.py checks it against Hydra's own parser.
HYDRA_FLAGS: tuple[tuple[tuple[str, ...], dict[str, Any]], ...] = (
    (("--help", "-h"), {"action": "store_true"}),
    (("--hydra-help",), {"action": "store_true"}),
    (("--version",), {"action": "store_true"}),
    (("--cfg", "-c"), {"choices": ["job", "hydra", "all"]}),
    (("--resolve",), {"action": "store_true"}),
    (("--package", "-p"), {}),
    (("--run", "-r"), {"action": "store_true"}),
    (("--multirun", "-m"), {"action": "store_true"}),
    (("--shell-completion", "-sc"), {"action": "store_true"}),
    (("--config-path", "-cp"), {}),
    (("--config-name", "-cn"), {}),
    (("--config-dir", "-cd"), {}),
    (("--experimental-rerun",), {}),
    (
        ("--info", "-i"),
        {
            "nargs": "?",
            "const": "all",
            "choices": ["all", "config", "defaults", "defaults-tree", "plugins", "searchpath"],
        },
    ),
)


def hydra_args(argv: list[str]) -> argparse.Namespace:
    """``argv`` parsed as ``hydra.main`` parses it (``overrides``, ``multirun``, ``config_dir``, ...); never exits.

    Bad flags are left to Hydra, which reports them when the app starts: ``unknown`` holds what it would refuse.
    """
    parser = argparse.ArgumentParser(add_help=False, exit_on_error=False)
    parser.add_argument("overrides", nargs="*")
    for flags, options in HYDRA_FLAGS:
        parser.add_argument(*flags, **options)
    try:
        args, unknown = parser.parse_known_args(argv)
    except argparse.ArgumentError:
        args, unknown = parser.parse_args([]), list(argv)
    args.unknown = unknown
    return args


def swept_keys(multirun_yaml: Path) -> list[str]:
    """The keys a multirun sweeps, from the command line Hydra saved with the sweep (``multirun.yaml``)."""
    if not multirun_yaml.is_file():
        return []
    task = OmegaConf.select(OmegaConf.load(multirun_yaml), "hydra.overrides.task", default=None) or []
    parsed = OverridesParser.create().parse_overrides([str(o) for o in task])
    return [o.get_key_element() for o in parsed if o.is_sweep_override() and not o.is_hydra_override()]


def portable_record(multirun_yaml: Path, cwd: str) -> None:
    """Hydra's record of a sweep without the launch directory (``log.reproducible``: the same in every clone).

    Every job may do it: the file is replaced atomically, and a second pass changes nothing.
    """
    if not multirun_yaml.is_file():
        return
    text = multirun_yaml.read_text()
    if cwd in text:
        tmp = multirun_yaml.with_name(f".{multirun_yaml.name}.{os.getpid()}")
        tmp.write_text(text.replace(cwd, "."))
        os.replace(tmp, multirun_yaml)


def wiring(cfg: DictConfig) -> None:
    """The wiring check of a job's graph, in the pre-check (fmpy and the blocks load only for a run)."""
    from vafts_cosim.graph.spec import check_wiring

    check_wiring(cfg)


def cli() -> None:
    """Console entry point: check the overrides (errors name the valid options), then run the Hydra app."""
    # the imports' objects live as long as the process: the collector's full passes during start-up, and the one at
    # exit, need not walk them again (about 0.07 s of CPU of a run's start-up, docs/performance.md)
    gc.freeze()
    args = hydra_args(sys.argv[1:])
    # a write beyond a file-size limit then fails with EFBIG (an error of the run) instead of killing it
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    # a log handler that cannot write (app.log on a full disk) drops the record, with no traceback on stderr: the
    # run says what failed in its own line
    logging.raiseExceptions = False
    plain_when_redirected()
    runs = not (args.help or args.hydra_help or args.cfg or args.info or args.shell_completion)
    if runs and not (hydras_own(args) or args.multirun):
        try:
            ran = single_run(args)
        except SystemExit as exc:
            leave(exc.code)
        if ran:
            leave(0)
    register_launchers()
    if runs:
        path = args.config_path
        try:
            check_overrides(
                args.overrides,
                config_dir=CONF_DIR if path is None else Path(__file__).parent / path,  # Hydra: relative to this file
                config_name=args.config_name or "config",
                extra_dir=None if args.config_dir is None else Path(args.config_dir),
                check=wiring,
            )
        except ConfigError as exc:
            fail("vafts-sim", exc)
    if args.multirun:
        sweep()
    else:
        try:
            main()
        except KeyboardInterrupt:
            print("vafts-sim: interrupted; the runs that finished are kept", file=sys.stderr)
            sys.exit(EXIT_CODES["interrupted"])


def leave(code: Any) -> NoReturn:
    """End a single run's process as ``sys.exit(code)`` does, without the interpreter's teardown of every module
    and object after it (about 0.05 s of CPU, docs/performance.md): the exit handlers run (logging's closes
    app.log), the streams are flushed. With a thread besides the main one, the exit is ``sys.exit``'s."""
    if threading.active_count() > 1:
        sys.exit(code)
    if code is not None and not isinstance(code, int):  # as sys.exit reports a message
        print(code, file=sys.stderr)
        code = 1
    atexit._run_exitfuncs()
    with contextlib.suppress(OSError, ValueError):
        sys.stdout.flush()
        sys.stderr.flush()
    os._exit(code or 0)


class ComposedOnce(Hydra):
    """Hydra's app whose run takes the config composed (and checked) before it, instead of composing it again."""

    #: (config name, overrides) and the config composed of them, for the next composition of the same in run mode
    composed: tuple[tuple[str, list[str]], DictConfig] | None = None

    def compose_config(self, config_name: str | None, overrides: list[str], run_mode: RunMode, **kwargs: Any) -> Any:
        """The config composed before, once, for the same name and overrides in run mode; else Hydra's composition."""
        composed, self.composed = self.composed, None
        if composed is not None and run_mode == RunMode.RUN and composed[0] == (config_name, list(overrides)):
            return composed[1]
        return super().compose_config(config_name, overrides, run_mode, **kwargs)


def hydras_own(args: argparse.Namespace) -> bool:
    """Whether Hydra's own command line handles ``args`` beyond a run: ``--version``, ``--resolve`` (an error
    without ``--cfg``), ``--experimental-rerun``, or what its parser refuses."""
    return bool(args.version or args.resolve or args.experimental_rerun or args.unknown)


def search_path(args: argparse.Namespace) -> ConfigSearchPath:
    """Hydra's config search path for ``args`` (``--config-path`` relative to this file, ``--config-dir`` first),
    as ``hydra.main`` makes it."""
    path = create_automatic_config_search_path(
        *task_origin(), str(CONF_DIR) if args.config_path is None else args.config_path
    )
    if args.config_dir is not None:
        if not Path(args.config_dir).is_dir():
            raise ConfigError(f"--config-dir {Path(args.config_dir)} is not a directory")
        where = f"file://{os.path.abspath(args.config_dir)}"
        path.prepend(provider="command-line", path=where, anchor=SearchPathQuery(provider="schema"))
    return path


def single_run(args: argparse.Namespace) -> bool:
    """A single run of a config composed once: Hydra's ``--run`` (``hydra._internal.utils._run_hydra``, hydra-core
    1.3, pinned) with the pre-check on the very config it runs, where Hydra alone would compose it twice (its run
    mode, then the run) beside the pre-check's own composition. A config error is its one line. Hydra's plugins
    are those of a run (:class:`RunPlugins`) unless the config names a launcher's or sweeper's config.

    False, with nothing done, for a config that asks for a multirun itself (``hydra.mode=MULTIRUN``).
    """
    name = args.config_name or "config"
    if Plugins not in Singleton._instances:  # Hydra's registry: a run's, not cached as a Singleton of its own
        Singleton._instances[Plugins] = type.__call__(RunPlugins)
    try:
        app = ComposedOnce.create_main_hydra2(detect_task_name(*task_origin()), search_path(args))

        def composed() -> DictConfig:
            return app.compose_config(name, args.overrides, run_mode=RunMode.RUN, with_log_configuration=True)

        with readable():
            try:
                cfg = composed()
            except MissingConfigException:  # perhaps a config of the plugins left out: compose with them all
                every_plugin()
                cfg = composed()
        if cfg.hydra.mode == RunMode.MULTIRUN:
            GlobalHydra.instance().clear()
            every_plugin()
            return False
        validate(cfg)
        wiring(cfg)
    except ConfigError as exc:
        fail("vafts-sim", exc)
    if cfg.hydra.mode is None:  # as Hydra's ``--run`` does, by the override it adds
        cfg.hydra.mode = RunMode.RUN
        cfg.hydra.overrides.hydra.append("hydra.mode=RUN")
    app.composed = ((name, list(args.overrides)), cfg)
    try:
        run_and_report(lambda: app.run(config_name=name, task_function=main, overrides=args.overrides))
    except KeyboardInterrupt:
        print("vafts-sim: interrupted; the runs that finished are kept", file=sys.stderr)
        sys.exit(EXIT_CODES["interrupted"])
    finally:
        GlobalHydra.instance().clear()
    return True


#: the ``hydra_plugins`` packages of launchers and sweepers (Hydra's plugins and this app's Ray launcher), which a
#: single run never uses: their modules, with the configs they register, are about 0.09 s of CPU to import
LAUNCHING_PLUGINS = frozenset(
    {
        "hydra_joblib_launcher",
        "hydra_optuna_sweeper",
        "hydra_ray_launcher",
        "hydra_submitit_launcher",
        "vafts_ray_launcher",
    }
)


class RunPlugins(Plugins):
    """Hydra's plugins for a single run: its scan (``Plugins._initialize``, hydra-core 1.3) without the packages of
    :data:`LAUNCHING_PLUGINS`; a plugin module that cannot be imported leaves it to Hydra's whole scan and its
    warning."""

    def _initialize(self) -> None:
        self.plugin_type_to_subclass_list = defaultdict(list)
        self.class_name_to_class = {}
        found, self.stats = self._scan_all_plugins(modules=[importlib.import_module("hydra._internal.core_plugins")])
        try:
            found += [c for m in run_plugin_modules() for _, c in inspect.getmembers(m) if _is_concrete_plugin_type(c)]
        except ImportError:
            super()._initialize()
            return
        for clazz in found:
            self._register(clazz)


def run_plugin_modules() -> Iterator[ModuleType]:
    """The modules of ``hydra_plugins`` that Hydra's scan imports, but those of :data:`LAUNCHING_PLUGINS`."""
    try:
        namespace = importlib.import_module("hydra_plugins")
    except ImportError:  # no plugin installed
        return
    for info in pkgutil.walk_packages(namespace.__path__, "hydra_plugins.", onerror=lambda name: None):
        package = info.name.split(".")[1]
        last = info.name.rpartition(".")[2]
        if package not in LAUNCHING_PLUGINS and not (last.startswith("_") and not last.startswith("__")):
            yield importlib.import_module(info.name)


def every_plugin() -> None:
    """Hydra's plugins of its whole scan (and this app's launcher) in place of a single run's."""
    if isinstance(Singleton._instances.get(Plugins), RunPlugins):
        del Singleton._instances[Plugins]
    register_launchers()


def task_origin() -> tuple[str | None, str | None]:
    """The file or module of the app's task function, from which Hydra names the job (``app``) and finds conf/."""
    return detect_calling_file_or_module_from_task_function(main)


def sweep() -> None:
    """A multirun whose SIGINT and SIGTERM stop every job under every local launcher: the running ones end
    ``interrupted``, no further one starts, nothing is left running; one line, exit 128 + the signal."""
    stop = SweepInterrupt(SWEEP_GRACE)
    try:
        with handling(stop):
            main()
    except BaseException as exc:
        if not received or (isinstance(exc, SystemExit) and exc.code in (0, None)):
            raise
    finally:
        stop.cancel()
    if received:
        stopped(stop)


def stopped(stop: SweepInterrupt) -> NoReturn:
    """The end of a multirun stopped by a signal: one line (unless the first signal's already said it), exit 128 +
    the signal; the launchers' workers stop at exit (their executor's shutdown), the runs with them."""
    if not stop.announced:
        name = signal.Signals(received[0]).name
        print(f"vafts-sim: {name}: interrupted; the runs that finished are kept", file=sys.stderr)
    sys.exit(128 + received[0])


class RunDirLock(Callback):
    """Hydra callback (conf/config.yaml): a single run holds its ``hydra.run.dir`` from before Hydra writes
    ``.hydra/`` there, so a second run into the same directory is refused without touching the first's files."""

    def on_run_start(self, config: DictConfig, **kwargs: Any) -> None:
        HydraConfig.instance().set_config(config)  # for ${hydra:...} in the directory, as Hydra does next
        self.directory = Path(str(config.hydra.run.dir)).absolute()
        try:
            rundir.acquire(self.directory)
        except RunDirError as exc:
            fail("vafts-sim", exc)

    def on_run_end(self, config: DictConfig, **kwargs: Any) -> None:
        rundir.release(self.directory)

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        """The sweep directory, created before a launcher does: one that cannot be is a one-line error."""
        HydraConfig.instance().set_config(config)
        directory = Path(str(config.hydra.sweep.dir)).absolute()
        try:
            directory.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            fail("vafts-sim", RunDirError(f"cannot create the sweep directory {directory}: {exc.strerror or exc}"))


def not_run(exc: Exception, multirun: bool) -> None:
    """A job that cannot start: alone, the one-line error and its exit code; in a sweep, a line and the next job."""
    if not multirun:
        fail("vafts-sim", exc)
    say(f"vafts-sim: job {HydraConfig.get().job.num} not run: {exc}", failed=True, stderr=True)


def lane_sweep(cfg: DictConfig, out_dir: Path, multirun: bool) -> None:
    """``experiment=sweep``: lanes over lane keys of the graph (vafts_cosim.experiments.sweep)."""
    from vafts_cosim.engines.simd import choose_width
    from vafts_cosim.experiments.sweep import result_line, run_sweep

    try:
        hc = HydraConfig.get()
        swept = swept_keys(Path(hc.sweep.dir) / "multirun.yaml") if multirun else []
        summary = run_sweep(cfg, out_dir, quiet=multirun, overrides=list(hc.overrides.task), swept=swept)
    except (ConfigError, RunDirError) as exc:
        not_run(exc, multirun)
        return
    say(result_line(summary, out_dir, choose_width(cfg.ensemble.width)), record=not cfg.log.reproducible)


def gain_search(cfg: DictConfig, out_dir: Path, multirun: bool, overrides: list[str]) -> None:
    """``experiment=tune``: the gain search on the sensed loop (vafts_cosim.experiments.tune); prints its table."""
    from vafts_cosim.experiments.tune import result_line, run_tune

    try:
        summary = run_tune(cfg, out_dir, overrides=overrides, quiet=multirun)
    except (ConfigError, RunDirError) as exc:
        not_run(exc, multirun)
        return
    say(summary["table"], record=not cfg.log.reproducible)
    say(result_line(summary, out_dir), record=not cfg.log.reproducible)


def fixed_time(cfg: DictConfig, out_dir: Path, multirun: bool) -> float | None:
    """``experiment=fixed_time``: classify the sampled states; returns the objective a sweeper maximises."""
    from vafts_cosim.experiments.fixed_time.experiment import check_experiment, run_fixed_time
    from vafts_cosim.experiments.fixed_time.experiment import result_line as experiment_line

    try:
        check_experiment(cfg)
        summary = run_fixed_time(cfg, out_dir, quiet=multirun)
    except ConfigError as exc:
        not_run(exc, multirun)
        return None
    say(experiment_line(summary, out_dir), failed=summary["status"] != "ok", record=not cfg.log.reproducible)
    if summary["status"] == "interrupted":
        raise KeyboardInterrupt
    if summary["status"] != "ok" and not multirun:
        sys.exit(EXIT_CODES.get(summary["status"], 1))
    return summary.get("objective")


def own_process(hc: Any) -> bool:
    """Whether each job of this multirun is a process of its own that the launcher waits for (submitit, and Ray's
    through hydra_plugins.vafts_ray_launcher): an interrupted job then just ends, as its siblings do, and the
    parent, which had the signal, stops the sweep."""
    target = str(OmegaConf.select(hc, "launcher._target_", default=""))
    return "submitit" in target or target.startswith("hydra_plugins.vafts_ray_launcher.")


def register_launchers() -> None:
    """This app's Hydra launcher plugin (``hydra/launcher=ray``, when the cluster extra is installed), registered
    by hand: Hydra's plugin scan does not see the hydra_plugins folder of an editable install."""
    from hydra.core.plugins import Plugins

    plugins = Plugins.instance()
    from hydra_plugins.vafts_ray_launcher import ray_launcher

    if ray_launcher.HydraRayLauncher is not None:
        plugins.register(ray_launcher.RayLauncher)


@hydra.main(config_path=str(CONF_DIR), config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> float | None:
    """Run the composed config (or export its graph as SSP with ``export_ssp=PATH``).

    Returns a value only for ``experiment=fixed_time``: the worst settling time, for a sweeper.
    """
    from vafts_cosim.run import run_experiment

    hc = HydraConfig.get()
    multirun = hc.mode == RunMode.MULTIRUN
    if cfg.export_ssp is not None:
        from vafts_cosim.graph.ssp import export_ssp

        path = export_ssp(cfg, Path(cfg.export_ssp))
        say(f"wrote {path}")
        return None
    out_dir = Path(hc.runtime.output_dir)
    if multirun and cfg.log.reproducible:
        portable_record(Path(hc.sweep.dir) / "multirun.yaml", hc.runtime.cwd)
    if cfg.experiment is not None and cfg.experiment.name == "sweep":
        return lane_sweep(cfg, out_dir, multirun)
    if cfg.experiment is not None and cfg.experiment.name == "tune":
        return gain_search(cfg, out_dir, multirun, list(hc.overrides.task))
    if cfg.experiment is not None:
        return fixed_time(cfg, out_dir, multirun)
    overrides = list(hc.overrides.task)
    swept = swept_keys(Path(hc.sweep.dir) / "multirun.yaml") if multirun else []
    try:
        summary = run_experiment(cfg, out_dir, quiet=multirun, overrides=overrides, swept=swept)
    except RunDirError as exc:
        not_run(exc, multirun)
        return None
    line = result_line(summary, out_dir, POSITION_UNITS[cfg.scenario.task_space.name])
    say(line, failed=summary["status"] != "ok", record=not cfg.log.reproducible)
    if multirun and summary["status"] == "interrupted" and not own_process(hc):
        # Hydra's launchers stop the sweep on it (they catch only Exception); joblib's kills its workers
        left = wait_for_running_jobs(Path(hc.sweep.dir), SWEEP_GRACE)
        if left:
            names = ", ".join(str(d) for d in left)
            say(
                f"vafts-sim: jobs still running after {SWEEP_GRACE:g} s (logs may be cut): {names}",
                failed=True,
                stderr=True,
            )
        raise KeyboardInterrupt
    if not multirun and summary["status"] != "ok":
        sys.exit(EXIT_CODES.get(summary["status"], 1))
    return None
