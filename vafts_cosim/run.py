"""One run of a resolved config: engine, MCAP log, metrics and ``summary.json``, on every path.

Every engine hands every record (rows of the graph's signals) to the same sinks, so their logs and
summaries have the same form; the metrics see every step, the log its decimation grid. A run never raises
for a failing simulation: it ends with a status (``ok``, ``diverged``, ``error``, ``interrupted``,
``degraded`` for a hardware-link run that missed too many deadlines, or a component's own, such as a
link's ``link_lost``), a closed ``run.mcap`` and ``summary.json``.
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import json
import math
import os
import platform
import subprocess
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from omegaconf import DictConfig, OmegaConf

from vafts_cosim import console
from vafts_cosim.components.fmu import sha256
from vafts_cosim.components.hardware import HardwareLink
from vafts_cosim.config.packing import controller_model_k, model_error
from vafts_cosim.config.validate import validate
from vafts_cosim.engines.compiled import CompiledLoop
from vafts_cosim.engines.python import PythonLoop, RecordSink
from vafts_cosim.engines.select import Engine, make_engine
from vafts_cosim.errors import ConfigError, LogWriteError
from vafts_cosim.graph.names import elements
from vafts_cosim.graph.spec import graph_spec
from vafts_cosim.hil.realtime import RealtimeSection
from vafts_cosim.interrupts import StopRequest, begin, handling, interrupt
from vafts_cosim.log import ros2
from vafts_cosim.log.writer import McapLog

if TYPE_CHECKING:
    from vafts_cosim.log.live import LiveView
from vafts_cosim.observers.contact import ContactMetrics
from vafts_cosim.paths import SOURCE_ROOT, data_root
from vafts_cosim.preflight import check, estimate
from vafts_cosim.rundir import holding
from vafts_cosim.supervise import running, steps_done, supervised

PACKAGES = ("vafts-cosim", "casadi", "fmpy", "numpy", "pandas", "mcap", "hydra-core", "omegaconf")


class Decimate:
    """The log's view of the records: instants k with k % every == 0, and the run's last record."""

    def __init__(self, sink: McapLog, every: int) -> None:
        self.sink, self.every = sink, every

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        keep = ks % self.every == 0
        if last:
            keep[-1] = True
        if keep.all():  # log.every=1: the block as it is, not a copy
            self.sink.write(ks, rows)
        elif keep.any():
            self.sink.write(ks[keep], rows[keep])


class Metrics:
    """Key figures of a run from every record (every step, not only the logged ones): errors, torques, force.

    Only figures whose signals the run has; the error after T_max only with our controller (``t_max``).
    With a wall ``normal`` (a contact scenario whose records have the wall force and the end-effector
    velocity) also the collision metrics of :mod:`vafts_cosim.observers.contact`.
    """

    #: which records the figures are over (the report quotes it)
    OVER = "every step"

    def __init__(
        self, signals: tuple[str, ...], step: float, t_max: float | None, normal: Sequence[float] | None = None
    ) -> None:
        self.h, self.t_max = step, t_max
        self.error, self.tau = elements("controller.error", signals), elements("controller.tau", signals)
        self.force, self.velocity = elements("wall.force", signals), elements("plant.ee_velocity", signals)
        use = normal is not None and len(self.force) == len(self.velocity) == 3
        self.contact = ContactMetrics(normal) if use else None
        n_e = len(self.error)
        self.max_error, self.max_error_after = np.zeros(n_e), np.full(n_e, -np.inf)
        self.sum_sq, self.count = np.zeros(n_e), 0
        self.max_tau, self.max_force = np.zeros(len(self.tau)), 0.0

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        e = np.abs(rows[:, self.error])
        self.max_error = np.fmax(self.max_error, e.max(axis=0, initial=0.0))
        after = ks * self.h >= (np.inf if self.t_max is None else self.t_max)
        if after.any():
            self.max_error_after = np.fmax(self.max_error_after, e[after].max(axis=0))
        self.sum_sq += (e**2).sum(axis=0)
        self.count += len(rows)
        self.max_tau = np.fmax(self.max_tau, np.abs(rows[:, self.tau]).max(axis=0, initial=0.0))
        if self.force:
            self.max_force = max(self.max_force, float(np.linalg.norm(rows[:, self.force], axis=1).max(initial=0.0)))
        if self.contact is not None:
            self.contact.update(ks * self.h, rows[:, self.force], rows[:, self.velocity])

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = {"over": self.OVER}
        if self.t_max is not None:
            after = self.max_error_after.tolist() if np.isfinite(self.max_error_after).all() else None
            out |= {"t_max": self.t_max, "max_abs_error_after_t_max": after}
        if self.error:
            rms = np.sqrt(self.sum_sq / self.count).tolist() if self.count else None
            out |= {"max_abs_error": self.max_error.tolist(), "rms_error": rms}
        if self.tau:
            out["max_abs_tau"] = self.max_tau.tolist()
        if self.force:
            out["max_contact_force"] = self.max_force
        if self.contact is not None:
            # NaN (no contact, no reversal) as null: summary.json stays standard JSON
            out["contact"] = {k: v if math.isfinite(v) else None for k, v in self.contact.result().items()}
        return out


def our_blocks(cfg: DictConfig) -> frozenset[str]:
    """Which of our models (plant, controller, wall, ...) the run's graph has: each native block and each
    component that takes its parameter set from the config."""
    found = set()
    for spec in cfg.graph.components.values():
        source = spec.model if spec.kind.name == "native" else spec.parameters_from
        if source is not None:
            found.add(source.name)
    return frozenset(found)


def describe(summary: dict[str, Any]) -> str:
    """``paper_q055 aftsmc none [graph=paper] engine=master``: the labels of a run that apply to it."""
    labels = [summary.get(k) for k in ("scenario", "controller", "outer_loop")]
    graph = [f"graph={summary['graph']}"] if summary.get("graph") else []
    return " ".join([*(str(x) for x in labels if x is not None), *graph, f"engine={summary['engine']}"])


def run_labels(cfg: DictConfig) -> dict[str, Any]:
    """What ran, for the summary: the engine, the master's graph and ordering, and the scenario, law and
    outer loop where the run has our blocks (a foreign graph is named by its graph alone)."""
    ours = our_blocks(cfg)
    control = "controller" in ours
    labels: dict[str, Any] = {
        "engine": cfg.engine.name.name,
        "scenario": cfg.scenario.name if ours else None,
        "controller": cfg.controller.law.name if control else None,
        "outer_loop": cfg.outer_loop.mode.name if control else None,
    }
    return labels | {"graph": cfg.graph.name, "ordering": cfg.engine.ordering.name}


class Tee:
    """Hands each block of records to several sinks."""

    def __init__(self, *sinks: RecordSink) -> None:
        self.sinks = sinks

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        for s in self.sinks:
            s.write(ks, rows, last)


#: what the reproduction pipeline itself rewrites while it runs: not a change of the code that ran
PIPELINE_OUTPUTS = (":(exclude)pipelines/dvc.lock", ":(exclude)pipelines/specs", ":(exclude)reports")


def _git() -> dict[str, Any]:
    """Commit and dirtiness of the project checkout (read-only git calls), or unknown outside one (a wheel)."""
    if SOURCE_ROOT is None:
        return {"git_commit": "unknown"}
    root = str(SOURCE_ROOT)
    status = ["git", "-C", root, "status", "--porcelain", "--", ".", *PIPELINE_OUTPUTS]
    try:
        commit = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
        # no index refresh: the runs of a sweep call this at once, and a read-only probe writes nothing
        quiet = {**os.environ, "GIT_OPTIONAL_LOCKS": "0"}
        dirty = subprocess.run(status, capture_output=True, text=True, timeout=10, env=quiet)
    except (OSError, subprocess.TimeoutExpired):
        return {"git_commit": "unknown"}
    if commit.returncode != 0:
        return {"git_commit": "unknown"}
    return {"git_commit": commit.stdout.strip(), "git_dirty": bool(dirty.stdout.strip())}


def _versions() -> dict[str, str]:
    """Python and the installed versions of the packages a run depends on."""
    out = {"python": platform.python_version()}
    for dist in PACKAGES:
        with contextlib.suppress(importlib.metadata.PackageNotFoundError):
            out[dist] = importlib.metadata.version(dist)
    return out


#: summary fields that differ between identical runs (left out of the files with ``log.reproducible``)
WALL_CLOCK = ("wall_time_s", "steps_per_s", "sample_steps_per_s")


def _portable(text: str, cfg: DictConfig) -> str:
    """``text`` with the data root (checkout or user cache) written as ``${project:}`` under ``log.reproducible``."""
    return text.replace(str(data_root()), "${project:}") if cfg.log.reproducible else text


def run_metadata(cfg: DictConfig, files: tuple[str, ...]) -> dict[str, Any]:
    """The ``run`` metadata record: resolved config, package versions, git commit, SHA-256 of each FMU, and the
    model the controller used (its relative error against controller.model.k, docs/model.md D24).

    With ``log.reproducible`` (the pipeline's runs) the record is the same for identical runs anywhere:
    no git commit (a committed log cannot name the commit that contains it) and no checkout path.
    """
    return {
        "config": _portable(OmegaConf.to_yaml(cfg, resolve=True), cfg),
        "graph": cfg.graph.name,
        "versions": _versions(),
        **({} if cfg.log.reproducible else _git()),
        "fmu_sha256": {_portable(f, cfg): sha256(Path(f)) for f in files},
        "controller_model": {"relative_error": model_error(cfg).tolist(), "k": controller_model_k(cfg).tolist()},
    }


def _t_max(cfg: DictConfig) -> float:
    """T_max of Theorem 1 for the config's gains: the time after which the error bound applies."""
    from vafts_cosim.settling import settling_bound

    return float(settling_bound(cfg)["T_max"])


def live_view(cfg: DictConfig, log: McapLog, engine: Engine) -> LiveView | None:
    """``log.live=true``: the Foxglove server of the run's channels (vafts_cosim.log.live), or None."""
    if not cfg.log.live:
        return None
    from vafts_cosim.log.live import LiveView

    executor = engine.executor
    components = executor.components if isinstance(executor, PythonLoop | CompiledLoop) else []
    links = [c for c in components if isinstance(c, HardwareLink)]
    view = LiveView(
        log,
        host=str(cfg.log.live_host),
        port=int(cfg.log.live_port),
        rate=float(cfg.log.live_rate),
        paced_elsewhere=bool(links),
        section=_below(next((c.realtime for c in links if getattr(c, "realtime", None) is not None), None)),
    )
    console.say(f"vafts-sim: live view on ws://{cfg.log.live_host}:{view.port} (Foxglove: open a connection there)")
    view.wait_for_client(float(cfg.log.live_wait))
    return view


def _below(loop: RealtimeSection | None) -> RealtimeSection | None:
    """The live view thread's section in a run through a hardware link: SCHED_FIFO one below the loop's, on its
    CPUs. There no process of normal priority preempts it while it holds the interpreter lock, which the loop, back
    from a C step, waits for: it gives the lock up within the switch interval (vafts_cosim.log.live.SWITCH)."""
    if loop is None or loop.priority < 2:
        return None
    return RealtimeSection(loop.priority - 1, loop.cpus, "the live view (below link.priority)")


def link_timing(engine: Engine) -> dict[str, dict[str, Any]]:
    """Each hardware link's timing (HardwareLink.timing) by block name; empty without links (which run in
    the Python loop or the compiled core)."""
    executor = engine.executor
    components = executor.components if isinstance(executor, PythonLoop | CompiledLoop) else []
    return {c.name: t for c in components if isinstance(c, HardwareLink) and (t := c.timing()) is not None}


def dropped_status(status: str, message: str, dropped: int, steps: int) -> tuple[str, str]:
    """``degraded`` instead of ``ok`` when the paced compiled run dropped records its logger did not take in time."""
    if status not in ("ok", "degraded") or not dropped:
        return status, message
    said = f"{dropped} of {steps + 1} records were dropped: the logger fell behind (engine.ring)"
    return "degraded", f"{message}; {said}" if status == "degraded" else f"{message}, but {said}"


def deadline_status(status: str, message: str, links: dict[str, dict[str, Any]]) -> tuple[str, str]:
    """The run's status and message after its links' timing: ``degraded`` instead of ``ok`` when a link's
    fraction of missed steps (deadline missed or slipped) exceeds its ``link.max_miss_fraction``."""
    over = {
        name: t
        for name, t in links.items()
        if t.get("miss_fraction") is not None and t["miss_fraction"] > t["max_miss_fraction"]
    }
    if status != "ok" or not over:
        return status, message
    why = "; ".join(
        f"{name}: {t['missed_steps']} of {t['steps']} steps missed their deadline "
        f"({t['miss_fraction']:.3%} > link.max_miss_fraction = {t['max_miss_fraction']:.3%})"
        for name, t in over.items()
    )
    return "degraded", f"{message}, but {why}"


def preflight(cfg: DictConfig, engine: Engine, log: McapLog, n_steps: int, out_dir: Path) -> None:
    """Refuse a run whose log cannot fit in its directory's free space; a run of over an hour says so first."""
    paced = any(b.kind == "hardware" for b in engine.graph.blocks)
    line = check(estimate(cfg, n_steps, log.record_bytes(), out_dir, paced), cfg)
    if line is not None:
        console.say(line, stderr=True, record=not cfg.log.reproducible)


def run_experiment(
    cfg: DictConfig,
    out_dir: Path,
    *,
    quiet: bool = False,
    overrides: Sequence[str] = (),
    swept: Sequence[str] = (),
) -> dict[str, Any]:
    """Run ``cfg`` into ``out_dir`` (run.mcap, summary.json); returns the summary, whatever happens.

    ``overrides`` (the command line that composed ``cfg``) and ``swept`` (the keys a multirun sweeps)
    are recorded in the summary and the run metadata, so a report can name the run by them. A
    directory that another run holds is refused (:class:`~vafts_cosim.errors.RunDirBusyError`) before
    anything is written there (vafts_cosim.rundir).
    """
    start = time.perf_counter()
    with holding(out_dir):
        if not cfg.sim.isolate:
            return _run(cfg, out_dir, quiet, list(overrides), list(swept))

        def crashed(message: str, steps: int, status: str) -> dict[str, Any]:
            summary = _first_summary(cfg, list(overrides), list(swept)) | {"status": status, "message": message}
            summary["steps_total"] = round(float(cfg.sim.duration) / float(cfg.sim.step))
            _ended(summary, steps, float(cfg.sim.step), start, None)
            write_summary(cfg, summary, out_dir)
            return summary

        return supervised(lambda: _run(cfg, out_dir, quiet, list(overrides), list(swept)), crashed)


def _first_summary(cfg: DictConfig, overrides: list[str], swept: list[str]) -> dict[str, Any]:
    """A run's summary before it starts: what runs, and status ``error`` until it ends otherwise."""
    return {
        "status": "error",
        "message": "",
        **run_labels(cfg),
        "step": float(cfg.sim.step),
        "duration": float(cfg.sim.duration),
        "steps_total": None,
        "steps": 0,
        "overrides": overrides,
        "swept": swept,
    }


def _ended(summary: dict[str, Any], steps: int, step: float, start: float, metrics: Metrics | None) -> None:
    """The summary's fields of how far the run got and how fast."""
    wall = time.perf_counter() - start
    summary |= {
        "steps": steps,
        "sim_time": steps * step,
        "wall_time_s": wall,
        "steps_per_s": steps / wall if wall > 0 else None,
        "metrics": metrics.summary() if metrics is not None else None,
        "log": "run.mcap",
    }


def open_log(
    cfg: DictConfig, out_dir: Path, signals: tuple[str, ...], files: tuple[str, ...], overrides: list[str]
) -> tuple[McapLog, Metrics]:
    """A run's ``run.mcap`` (ROS 2 channels of ``signals``, the ``run`` metadata record) and the metrics of its
    records: what every run writes, whichever executor computes the records."""
    step = float(cfg.sim.step)
    log = McapLog(out_dir / "run.mcap", signals, step, cfg.log.encoding.name, ros2.Robot.of(cfg))
    log.add_metadata("run", run_metadata(cfg, files) | {"overrides": overrides})
    contact = cfg.scenario.contact
    normal = list(contact.normal) if contact.enabled else None
    return log, Metrics(signals, step, _t_max(cfg) if "controller" in our_blocks(cfg) else None, normal)


class RecordedRun:
    """A run whose records another executor computes (a recorded lane of the ensemble), written as a single run
    writes it: ``run.mcap`` on ``log.every``'s grid (and rosbag2's metadata.yaml), the metrics of every record
    in the ``summary`` record and ``summary.json``. ``sink`` takes the records; :meth:`close` says how it ended."""

    def __init__(self, cfg: DictConfig, out_dir: Path, overrides: list[str], swept: list[str]) -> None:
        self.cfg, self.out_dir, self.start = cfg, out_dir, time.perf_counter()
        self.summary = _first_summary(cfg, overrides, swept)
        self.summary["steps_total"] = round(float(cfg.sim.duration) / float(cfg.sim.step))
        out_dir.mkdir(parents=True, exist_ok=True)
        self.log, self.metrics = open_log(cfg, out_dir, graph_spec(cfg).signals, (), overrides)
        self.sink = Tee(Decimate(self.log, int(cfg.log.every)), self.metrics)

    def close(self, status: str, message: str, steps: int) -> dict[str, Any]:
        """Finish the log and write summary.json with the run's status, message and steps; the summary."""
        self.summary |= {"status": status, "message": message, "steps": steps}
        _ended(self.summary, steps, float(self.cfg.sim.step), self.start, self.metrics)
        finish(self.cfg, self.log, self.summary, self.out_dir)
        return self.summary


def _run(cfg: DictConfig, out_dir: Path, quiet: bool, overrides: list[str], swept: list[str]) -> dict[str, Any]:
    """:func:`run_experiment` in a directory this process holds."""
    begin()
    start = time.perf_counter()
    step, duration = float(cfg.sim.step), float(cfg.sim.duration)
    summary = _first_summary(cfg, overrides, swept)
    log: McapLog | None = None
    metrics: Metrics | None = None
    stop = StopRequest()
    with handling(interrupt):
        try:
            validate(cfg)
            n_steps = summary["steps_total"] = round(duration / step)
            engine = make_engine(cfg)
            log, metrics = open_log(cfg, out_dir, engine.signals, engine.files, overrides)
            preflight(cfg, engine, log, n_steps, out_dir)
            bar = console.progress(
                n_steps,
                "step",
                describe(summary),
                delay=float(cfg.log.progress_after),
                every=float(cfg.log.progress_every),
                disable=quiet,
            )

            def progress(done: int) -> None:
                bar.update(done - bar.n)
                steps_done(done)
                stop.check()

            running(cfg, engine)
            live = live_view(cfg, log, engine)
            sinks = [Decimate(log, int(cfg.log.every)), metrics]
            if live is not None:
                sinks.append(Decimate(live, int(cfg.log.every) * int(cfg.log.live_every)))
            with bar, handling(stop), live if live is not None else contextlib.nullcontext():
                outcome = engine.run(n_steps, Tee(*sinks), progress)
            summary |= {"status": outcome.status, "message": outcome.message, "steps": outcome.steps}
            if live is not None:
                summary["live"] = live.counts()
            links = link_timing(engine)
            if links:
                summary["link"] = links
                summary["status"], summary["message"] = deadline_status(outcome.status, outcome.message, links)
            retries = getattr(engine.executor, "retries", 0)
            if retries:  # steps redone after a Discard (sim.on_discard=retry), each logged
                summary["retries"] = retries
            dropped = engine.executor.dropped if isinstance(engine.executor, CompiledLoop) else 0
            if dropped:
                summary["records_dropped"] = dropped
                summary["status"], summary["message"] = dropped_status(
                    summary["status"], summary["message"], dropped, outcome.steps
                )
        except KeyboardInterrupt:
            summary |= {"status": "interrupted", "message": "interrupted before the run started"}
        except LogWriteError as exc:
            said = f"{exc}; read_log recovers the complete chunks"
            summary |= {"status": "error", "message": said, "steps": exc.step}
        except ConfigError as exc:  # its message names the key or file and what is wrong
            summary |= {"status": "error", "message": str(exc)}
        except Exception as exc:
            summary |= {"status": "error", "message": f"{type(exc).__name__}: {exc}"}
        finally:
            _ended(summary, summary["steps"], step, start, metrics)
            finish(cfg, log, summary, out_dir)
    return summary


def recorded(cfg: DictConfig, summary: dict[str, Any]) -> dict[str, Any]:
    """The summary as the files keep it: without the wall-clock fields under ``log.reproducible``."""
    return {k: v for k, v in summary.items() if not (cfg.log.reproducible and k in WALL_CLOCK)}


def _close_log(cfg: DictConfig, log: McapLog | None, summary: dict[str, Any], out_dir: Path) -> None:
    """Close the log with the summary (a run that failed before its log opened gets a log of its config).

    A log that cannot be finished (full disk, file-size limit) makes the run an ``error`` saying so.
    """
    try:
        if log is None:
            log = McapLog(out_dir / "run.mcap", (), float(cfg.sim.step), cfg.log.encoding.name)
            log.add_metadata("run", {"config": OmegaConf.to_yaml(cfg), "versions": _versions(), **_git()})
        summary["log_messages"] = log.messages
        log.close(recorded(cfg, summary))
    except OSError as exc:
        if log is not None:
            with contextlib.suppress(OSError):
                log.close()
        said = summary["message"]
        if str(exc) not in said:  # else: the error the run stopped on, which finishing the log met again
            said = "; ".join(filter(None, (said, f"the log could not be finished ({exc})")))
        summary |= {"status": "error", "message": said}


def write_atomically(path: Path, text: str) -> None:
    """``text`` into ``path`` through a temporary file renamed over it: a full disk leaves the old file or none,
    never a part of it; the temporary file is removed when the write fails."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def finish(cfg: DictConfig, log: McapLog | None, summary: dict[str, Any], out_dir: Path) -> None:
    """Close the log, then write ``summary.json``; an I/O error ends in the summary's message, or on stderr."""
    _close_log(cfg, log, summary, out_dir)
    write_summary(cfg, summary, out_dir)


def write_summary(cfg: DictConfig, summary: dict[str, Any], out_dir: Path) -> None:
    """``summary.json``, atomically; an I/O error is a line on stderr (the run's status stays as it is)."""
    try:
        write_atomically(out_dir / "summary.json", json.dumps(recorded(cfg, summary), indent=2) + "\n")
    except OSError as exc:
        console.say(
            f"vafts-sim: cannot write {out_dir / 'summary.json'} ({exc}); status {summary['status']}",
            failed=True,
            stderr=True,
        )
