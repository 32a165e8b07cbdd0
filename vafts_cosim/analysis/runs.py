"""Find run directories, load their ``run.mcap`` logs, and say why a file cannot be used.

A run directory is what ``vafts-sim`` writes (``run.mcap``, ``summary.json``, ``.hydra/``); a multirun
directory holds one per job, an ``experiment=sweep`` directory one per recorded lane (``lanes/<i>/``, beside
``sweep.csv``, whose other lanes are listed as skipped). Everything the analysis needs comes from the log: the
channels, the resolved config of the ``run`` metadata record and the status of the ``summary`` record (of
``summary.json`` where the log was never finished). A log that was never finished and has no
``summary.json`` is of a run that was killed (or is still running); ``salvage`` analyses the complete
records of such logs and of interrupted runs. Copies of one run (the same config hash) count once.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import pandas as pd
import yaml
from omegaconf import DictConfig, OmegaConf

from vafts_cosim.log import LogContents, Truncation, load_log
from vafts_cosim.results import LANES_DIR, SWEEP_TABLE, is_lane
from vafts_cosim.results import TABLE as EXPERIMENT_TABLE
from vafts_cosim.rundir import holder

LOG_NAME = "run.mcap"
SUMMARY_NAME = "summary.json"
#: files that mark a directory as a run directory of vafts-sim
RUN_MARKERS = (LOG_NAME, SUMMARY_NAME, ".hydra")
#: status of a run directory whose log was never finished and that has no summary.json
KILLED = "killed"
#: a log whose records end before the horizon its summary reports (cut short after the run ended)
TRUNCATED = "truncated"
MCAP_MAGIC = b"\x89MCAP0\r\n"
#: config subtrees a law never reads, left out of the config hash so that changing them reruns nothing.
#: An SMC run keeps the AFTSMC gains: its analysis evaluates the error after T_max, which they define.
IGNORED_BY_LAW = {"aftsmc": ("controller.smc",)}
#: subtrees an engine never reads: the native engine runs cfg.graph (native blocks, no file paths) but no
#: hardware link or device (whose FMU path would also tie the hash to the checkout's location)
IGNORED_BY_ENGINE = {"native": ("link", "device")}
#: keys of how a run is carried out, not of what it computes (the same records either way; which lanes of an
#: ensemble sweep are logged changes no lane)
IGNORED_ALWAYS = ("sim.isolate", "log.check_space", "experiment.record")
#: channels and vector fields every run must log (one element per joint)
TRACKING_FIELDS = {
    "/joint_states": ("position", "effort"),
    "/reference": ("position", "velocity"),
    "/controller": ("error",),
}
#: channels a run with contact must log in addition
CONTACT_FIELDS = {"/wrench": ("force",), "/end_effector": ("velocity",), "/admittance": ("damping", "mass")}
#: the timing of a run through a hardware link, when it has one (the link figures)
LINK_TOPIC = "/link"
#: the channels the analysis reads (read_log decodes only these)
ANALYSIS_TOPICS = (*TRACKING_FIELDS, *CONTACT_FIELDS, LINK_TOPIC)
#: config keys the analysis reads
CONFIG_KEYS = (
    "scenario.name",
    "scenario.task_space",
    "scenario.q0",
    "scenario.contact.enabled",
    "controller.law",
    "outer_loop.mode",
    "sim.step",
    "sim.duration",
)
LAW_ORDER = {"aftsmc": 0, "smc": 1}
#: statuses of runs whose logs the analysis uses: completed, also when a hardware link missed deadlines
#: (``degraded``: its records are whole, and its timing is what the report shows)
USABLE_STATUSES = ("ok", "degraded")
#: config groups that a run's base name already shows (``scenario_law[_outerloop]``)
NAMED_KEYS = ("scenario", "controller", "outer_loop")
#: config keys whose true value (or, for the mismatch, any kind but none) makes a run an emulation of the real
#: robot rather than a simulation of the paper's model (docs/model.md, Real-robot emulation)
EMULATION_SWITCHES = ("plant.friction.enabled", "plant.end_stops.enabled")
EXACT_MODEL = "none"
#: the native block of the device's sensing: a graph with it is an emulation too (docs/model.md D21-D23)
SENSOR_MODEL = "sensor"
#: the file Hydra writes at the root of a multirun (sweep) directory
SWEEP_MARKER = "multirun.yaml"


def resolved_dict(cfg: DictConfig) -> dict[str, Any]:
    """The config as the run logs it (resolved YAML, enums by name), as plain Python data."""
    return yaml.safe_load(OmegaConf.to_yaml(cfg, resolve=True))


def effective_config(resolved: dict[str, Any]) -> tuple[dict[str, Any], tuple[str, ...]]:
    """``resolved`` without the subtrees its law and engine ignore (IGNORED_BY_LAW, _ENGINE) and the keys of how it
    ran (IGNORED_ALWAYS), and those keys."""
    law, engine = resolved.get("controller", {}).get("law"), resolved.get("engine", {}).get("name")
    ignored = IGNORED_BY_LAW.get(str(law), ()) + IGNORED_BY_ENGINE.get(str(engine), ()) + IGNORED_ALWAYS
    out = json.loads(json.dumps(resolved))
    for key in ignored:
        *parents, leaf = key.split(".")
        node = out
        for p in parents:
            node = node.get(p) or {}  # a parent may be null (a run without an experiment)
        node.pop(leaf, None)
    return out, ignored


def config_sha256(resolved: dict[str, Any]) -> str:
    """SHA-256 of the effective config as canonical JSON: the identity of what a run computed."""
    text = json.dumps(effective_config(resolved)[0], sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def display_path(path: Path) -> str:
    """``path`` relative to the working directory when below it (as tables print it), else absolute."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path.resolve())


@dataclass(frozen=True)
class Skipped:
    """A log the analysis could not use: its path, the kind of problem and the detail."""

    path: Path
    reason: str
    detail: str

    def line(self) -> str:
        """``path: reason (detail)``, as vafts-report prints it."""
        return f"{display_path(self.path)}: {self.reason} ({self.detail})"


@dataclass(eq=False)
class Run:
    """One usable run: its directory, resolved config, summary record and channels."""

    directory: Path
    config: DictConfig
    config_sha256: str
    summary: dict[str, Any]
    provenance: dict[str, Any]
    topics: dict[str, pd.DataFrame]
    name: str = ""
    ignored: tuple[str, ...] = field(default=())
    #: the command-line overrides that composed the run's config, key -> value (Hydra's own left out)
    overrides: dict[str, str] = field(default_factory=dict)
    #: the run's values of the keys swept among the runs analysed together (set by load_runs)
    swept: dict[str, str] = field(default_factory=dict)
    #: what tells the run from others of the same base name: ``key=value, ...`` of swept keys, or ""
    label: str = ""
    #: what could be read of a log that was never finished (analysed with ``salvage``)
    truncation: Truncation | None = None

    @property
    def status(self) -> str:
        """How the run ended: ok, or (salvaged) killed or interrupted."""
        return str(self.summary.get("status"))

    @property
    def law(self) -> str:
        """Inner-loop law: aftsmc or smc."""
        return str(self.config.controller.law)

    @property
    def outer_loop(self) -> str:
        """Outer loop: none, fixed_admittance or vac."""
        return str(self.config.outer_loop.mode)

    @property
    def scenario(self) -> str:
        """Scenario name of the logged config."""
        return str(self.config.scenario.name)

    @property
    def joint_space(self) -> bool:
        """True when the controller works in joint space (x = q)."""
        return str(self.config.scenario.task_space) == "joint"

    @property
    def contact(self) -> bool:
        """True when the scenario has a contact wall."""
        return bool(self.config.scenario.contact.enabled)

    @property
    def q0(self) -> tuple[float, ...]:
        """Initial joint positions [rad]."""
        return tuple(float(v) for v in self.config.scenario.q0)

    @property
    def joints(self) -> int:
        """Number of joints."""
        return len(self.q0)

    @property
    def error_unit(self) -> str:
        """Unit of the tracking error e = x - x_d: rad in joint space, m in Cartesian space."""
        return "rad" if self.joint_space else "m"

    @property
    def emulation(self) -> bool:
        """True when the plant, the controller's model or the graph has the real robot's effects (friction, stops,
        mismatch, the device's sensing)."""
        switches = (bool(OmegaConf.select(self.config, key, default=False)) for key in EMULATION_SWITCHES)
        mismatch = str(OmegaConf.select(self.config, "controller.model.mismatch.kind", default=EXACT_MODEL))
        components = OmegaConf.select(self.config, "graph.components", default=None) or {}
        sensed = any(str(c.get("model")) == SENSOR_MODEL for c in components.values())
        return any(switches) or mismatch != EXACT_MODEL or sensed

    @property
    def sweep_member(self) -> bool:
        """True for a job of a Hydra multirun (its directory's parent holds multirun.yaml) and for a recorded lane
        of an ``experiment=sweep`` (``<sweep>/lanes/<i>``)."""
        return (self.directory.parent / SWEEP_MARKER).is_file() or is_lane(self.directory)

    @property
    def own_figures(self) -> bool:
        """True for a run that gets per-run figures: a single run, or a sweep's job that no other analysed run
        shares its name with (the jobs of ``-m controller=aftsmc,smc scenario=...``, not a sweep over a value)."""
        return not self.sweep_member or self.name == _base_name(self)

    @property
    def tracking(self) -> bool:
        """A Section 5.1 style run: joint-space tracking without contact or outer loop."""
        return self.joint_space and not self.contact and self.outer_loop == "none"

    @cached_property
    def bound(self) -> dict[str, float]:
        """T_s,max, T_e,max, T_max and lambda_min(M) of Theorem 1 for the logged gains."""
        from vafts_cosim.settling import settling_bound

        return settling_bound(self.config)

    @property
    def t_max(self) -> float:
        """T_max [s] of Theorem 1 for the logged gains."""
        return float(self.bound["T_max"])

    @property
    def end(self) -> float:
        """Time of the last logged record [s]."""
        return float(self.topics["/controller"].index[-1])

    @property
    def reaches_t_max(self) -> bool:
        """Whether the log has records at or after T_max (claims about t >= T_max need them)."""
        return self.end >= self.t_max

    def vector(self, topic: str, name: str, n: int | None = None) -> pd.DataFrame:
        """Columns ``name[1] .. name[n]`` of ``topic`` (n: the number of joints)."""
        cols = [f"{name}[{i}]" for i in range(1, (n or self.joints) + 1)]
        return self.topics[topic][cols]

    def sort_key(self) -> tuple[Any, ...]:
        """Tracking runs first, by initial position and law; then contact runs."""
        return (not self.tracking, self.contact, self.q0, LAW_ORDER.get(self.law, 9), self.outer_loop, self.name)


def _json_values(record: dict[str, str]) -> dict[str, Any]:
    """Metadata values are strings, JSON for non-strings: decode those that parse."""
    out: dict[str, Any] = {}
    for key, value in record.items():
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out


def _framing_problem(path: Path) -> Skipped | None:
    """Why ``path`` cannot be an MCAP file at all (empty, or no leading magic), if it cannot."""
    with open(path, "rb") as f:
        head = f.read(len(MCAP_MAGIC))
    if not MCAP_MAGIC.startswith(head):
        return Skipped(path, "not MCAP", "the file does not start with the MCAP magic")
    if len(head) < len(MCAP_MAGIC):
        return Skipped(path, "truncated", f"{len(head)} bytes" if head else "empty file")
    return None


def _summary_file(directory: Path) -> dict[str, Any] | None:
    """The run's summary.json, if it has a readable one."""
    try:
        return json.loads((directory / SUMMARY_NAME).read_text())
    except (OSError, ValueError):
        return None


def _schema_problem(path: Path, cfg: DictConfig, topics: dict[str, pd.DataFrame]) -> Skipped | None:
    """The first config key, channel or field the analysis needs that the log lacks."""
    for key in CONFIG_KEYS:
        if OmegaConf.select(cfg, key, default=None) is None:
            return Skipped(path, "wrong schema", f"the logged config has no {key}")
    n = len(cfg.scenario.q0)
    needed = dict(TRACKING_FIELDS) | (CONTACT_FIELDS if cfg.scenario.contact.enabled else {})
    for topic, fields in needed.items():
        if topic not in topics:
            return Skipped(path, "wrong schema", f"no {topic} channel")
        for name in fields:
            missing = [f"{name}[{i}]" for i in range(1, n + 1) if f"{name}[{i}]" not in topics[topic]]
            if missing:
                return Skipped(path, "wrong schema", f"{topic} lacks {', '.join(missing)}")
    return None


def _ended(path: Path, directory: Path, log: LogContents, salvage: bool) -> dict[str, Any] | Skipped:
    """The run's summary (a finished log's record, else summary.json, else a killed run's), or why it is skipped."""
    if log.truncation is None and "summary" in log.metadata:
        return _json_values(log.metadata["summary"])
    found = _summary_file(directory)
    if found is not None:
        return found
    if log.truncation is None:
        return Skipped(path, "wrong schema", "no 'summary' metadata record")
    running = holder(directory)
    if running is None and directory.parent.name == LANES_DIR:  # a recorded lane: its sweep holds the directory
        running = holder(directory.parent.parent)
    if running is not None:
        return Skipped(path, "running", f"{running} is writing it")
    if not salvage:
        return Skipped(
            path,
            KILLED,
            f"no {SUMMARY_NAME}: stopped before its end; {log.truncation.text()}; `--salvage` analyses them",
        )
    return {"status": KILLED, "message": log.truncation.text()}


def _short_of_horizon(path: Path, log: LogContents, summary: dict[str, Any], salvage: bool) -> dict[str, Any] | Skipped:
    """The summary, or ``truncated`` when the log's records end before the time its summary says the run
    reached (a log cut short after its run wrote ``summary.json``): used only with ``salvage``."""
    horizon = summary.get("sim_time")
    ends = [float(frame.index[-1]) for frame in log.topics.values() if len(frame)]
    if log.truncation is None or not isinstance(horizon, int | float) or not ends:
        return summary
    end = max(ends)
    if end >= horizon - 1e-9 * max(1.0, abs(horizon)):  # the run's last record is always logged
        return summary
    said = (
        f"{SUMMARY_NAME} says {summary.get('status')} at t = {horizon:.4g} s, but the log ends at t = {end:.4g} s; "
        f"{log.truncation.text()}"
    )
    if not salvage:
        return Skipped(path, TRUNCATED, f"{said}; `--salvage` analyses its records")
    return summary | {"status": TRUNCATED, "message": said}


def load_run(directory: Path, salvage: bool = False) -> Run | Skipped:
    """The run logged in ``directory``, or why its log cannot be used.

    Only runs that ended ``ok`` are used; with ``salvage`` also the records of runs cut short (killed,
    interrupted, or a log that could not be finished), which the report marks as such.
    """
    path = directory / LOG_NAME
    if not path.is_file():
        return Skipped(path, "missing", "the run directory has no run.mcap")
    problem = _framing_problem(path)
    if problem is not None:
        return problem
    try:
        log = load_log(path, topics=ANALYSIS_TOPICS)
    except Exception as exc:  # the mcap library raises many types for damaged files
        return Skipped(path, "unreadable", f"{type(exc).__name__}: {exc}")
    meta, topics = log.metadata, log.topics
    if "run" not in meta or "config" not in meta["run"]:
        return Skipped(path, "wrong schema", "no 'run' metadata record with the resolved config")
    summary = _ended(path, directory, log, salvage)
    if isinstance(summary, Skipped):
        return summary
    summary = _short_of_horizon(path, log, summary, salvage)
    if isinstance(summary, Skipped):
        return summary
    cut = log.truncation is not None or summary.get("status") in ("interrupted", KILLED, TRUNCATED)
    if summary.get("status") not in USABLE_STATUSES and not (salvage and cut):
        message = str(summary.get("message", ""))
        if log.truncation is not None:
            message += f"; {log.truncation.text()}"
        return Skipped(path, f"run {summary.get('status')}", message)
    try:
        resolved = yaml.safe_load(meta["run"]["config"])
        cfg = OmegaConf.create(resolved)
    except Exception as exc:
        return Skipped(path, "wrong schema", f"the logged config does not parse: {exc}")
    problem = _schema_problem(path, cfg, topics)
    if problem is not None:
        return problem
    provenance = _json_values({k: v for k, v in meta["run"].items() if k != "config"})
    return Run(
        directory,
        cfg,
        config_sha256(resolved),
        summary,
        provenance,
        topics,
        ignored=effective_config(resolved)[1],
        overrides=recorded_overrides(directory, provenance),
        truncation=log.truncation,
    )


def recorded_overrides(directory: Path, provenance: dict[str, Any]) -> dict[str, str]:
    """key -> value of the overrides a run recorded (runs before they were recorded: ``.hydra/overrides.yaml``)."""
    listed = provenance.get("overrides")
    if listed is None:
        saved = directory / ".hydra" / "overrides.yaml"
        try:
            listed = yaml.safe_load(saved.read_text()) if saved.is_file() else []
        except (OSError, yaml.YAMLError):
            listed = []
    out: dict[str, str] = {}
    for item in listed if isinstance(listed, list) else []:
        key, sep, value = str(item).partition("=")
        key = key.lstrip("+~")
        if sep and not key.startswith("hydra.") and key != "hydra":
            out[key] = value
    return out


def swept_keys(runs: list[Run]) -> list[str]:
    """Keys a multirun declared as swept, then every override key whose value differs among ``runs``."""
    declared = [str(k) for r in runs for k in (r.summary.get("swept") or [])]
    keys = dict.fromkeys(k for r in runs for k in r.overrides)
    varying = [k for k in keys if len({r.overrides.get(k) for r in runs}) > 1]
    return list(dict.fromkeys([*declared, *varying]))


def find_run_dirs(root: Path) -> Iterator[Path]:
    """``root`` if it is a run directory, else every run directory below it, in sorted order, each once.

    Symbolic links to directories are not followed (a link out of the tree, or back into it, or a loop);
    every run is found once, by its real path, before any log is loaded.
    """
    seen: set[str] = set()
    for here, dirs, files in os.walk(root, followlinks=False):
        dirs.sort()
        if any(m in files or m in dirs for m in RUN_MARKERS):
            dirs.clear()
            real = os.path.realpath(here)
            if real not in seen:
                seen.add(real)
                yield Path(here)


def recorded_lanes(sweep: Path) -> list[Path]:
    """The run directories of a sweep's recorded lanes, by lane position."""
    lanes = sweep / LANES_DIR
    found = [d for d in lanes.iterdir() if d.is_dir() and d.name.isdigit()] if lanes.is_dir() else []
    return sorted(found, key=lambda d: int(d.name))


def lane_table(sweep: Path) -> tuple[list[Path], list[Skipped]]:
    """A sweep's recorded lanes (each read as a run), and its lanes the table alone has: each lane that did not
    end ``ok`` as the skipped run it is, the others that were not recorded in one line."""
    path = sweep / SWEEP_TABLE
    try:
        table = pd.read_csv(path, usecols=["status", "message"], keep_default_na=False)
    except (OSError, ValueError, pd.errors.ParserError) as exc:
        return [], [Skipped(path, "unreadable", f"{type(exc).__name__}: {exc}")]
    lanes = recorded_lanes(sweep)
    recorded = {int(d.name) for d in lanes}
    failed = [
        Skipped(path, f"run {row.status}", f"lane {i}: {row.message}")
        for i, row in enumerate(table.itertuples())
        if row.status not in USABLE_STATUSES and i not in recorded
    ]
    rest = sum(1 for i, s in enumerate(table["status"]) if s in USABLE_STATUSES and i not in recorded)
    if rest:
        detail = f"{rest} of {len(table)} lanes ended ok without a log (experiment.record): metrics in the table only"
        failed.append(Skipped(path, "not recorded", detail))
    return lanes, failed


def _base_name(run: Run) -> str:
    """``scenario_law[_outerloop]``: the run's name before it is made unique."""
    return "_".join([run.scenario, run.law] + ([run.outer_loop] if run.outer_loop != "none" else []))


def _distinguish(group: list[Run], swept: list[str]) -> None:
    """Label the runs of one base name by the swept values that differ among them (``key=value, ...``)."""
    keys = [k for k in swept if k not in NAMED_KEYS and len({r.swept.get(k) for r in group}) > 1]
    for run in group:
        run.label = ", ".join(f"{k}={run.swept[k]}" for k in keys)


def _copies(runs: list[Run]) -> tuple[list[Run], list[Skipped]]:
    """One run per config hash (the first in directory order); each other one as a skipped copy of it."""
    first: dict[str, Run] = {}
    copies: list[Skipped] = []
    for run in runs:
        kept = first.setdefault(run.config_sha256, run)
        if kept is not run:
            detail = f"config sha256 {run.config_sha256[:16]} as {display_path(kept.directory)}: counted once"
            copies.append(Skipped(run.directory / LOG_NAME, "copy", detail))
    return list(first.values()), copies


def load_runs(root: Path, salvage: bool = False) -> tuple[list[Run], list[Skipped]]:
    """Usable runs under ``root`` (one per config hash) and the skipped logs, copies included.

    A run is named ``scenario_law[_outerloop]``; runs that share that name get their swept values
    appended (``paper_q055_aftsmc__sim.step=1e-05``), and their directory when even those are equal.
    """
    if not root.exists():
        raise FileNotFoundError(f"{root} does not exist")
    runs: list[Run] = []
    skipped: list[Skipped] = []
    for directory in find_run_dirs(root):
        if (directory / EXPERIMENT_TABLE).is_file():
            continue  # an experiment=fixed_time directory (vafts_cosim.analysis.fixed_time reads it)
        lanes = [directory]
        if (directory / SWEEP_TABLE).is_file():  # an experiment=sweep directory: its recorded lanes are its runs
            lanes, table_only = lane_table(directory)
            skipped += table_only
        for lane in lanes:
            loaded = load_run(lane, salvage)
            (runs if isinstance(loaded, Run) else skipped).append(loaded)
    runs, copies = _copies(runs)
    skipped += copies
    swept = swept_keys(runs)
    groups: dict[str, list[Run]] = {}
    for run in runs:
        run.swept = {k: run.overrides.get(k, "default") for k in swept}
        groups.setdefault(_base_name(run), []).append(run)
    for base, group in groups.items():
        if len(group) == 1:
            group[0].name = base
            continue
        _distinguish(group, swept)
        labels = [r.label for r in group]
        for run in group:
            suffix = run.label.replace(", ", ",")
            if not suffix or labels.count(run.label) > 1:
                where = run.directory.relative_to(root).as_posix().replace("/", "-") if run.directory != root else ""
                suffix = ",".join(s for s in (suffix, where) if s)
            run.name = f"{base}__{suffix}" if suffix else base
    runs.sort(key=Run.sort_key)
    return runs, skipped
