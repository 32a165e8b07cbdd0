"""``experiment=sweep``: a grid or a seeded sample over lane keys of any native graph, as lanes of the ensemble.

Each axis is one string ``key=values`` of ``experiment.axes``: a lane key (vafts_cosim.engines.ensemble
LANE_KEYS, ``key[i]`` for one element of a list) and values in Hydra's sweep syntax, parsed by Hydra's own
override parser: ``kp=8,10,12`` or ``kp=range(8,13,2)`` (a grid axis), ``kp=interval(5,15)`` (a sampled axis).
The lanes are every combination of the grid axes, crossed with ``experiment.samples`` points of the sampled
axes (``experiment.sampler.kind`` and ``seed``: uniform, Sobol or Latin hypercube over their intervals).
Keys that change the graph's structure are refused with a pointer to Hydra's multirun, which runs those.
Results: ``sweep.csv`` (one row per lane: its values, status, message and metrics) and ``summary.json``;
``experiment.record`` (lane positions, or ``all``) logs those lanes as single runs, ``lanes/<i>/`` each
(``run.mcap`` on ``log.every``'s grid, rosbag2's ``metadata.yaml``, ``summary.json``): what vafts-report reads.
"""

from __future__ import annotations

import itertools
import json
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import IntervalSweep
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf

from vafts_cosim import console
from vafts_cosim.engines.ensemble import MetricSpec, Options, check_columns, lane_config, run_config, run_lanes
from vafts_cosim.engines.simd import width_label
from vafts_cosim.errors import ConfigError
from vafts_cosim.experiments.fixed_time.sampler import unit_design
from vafts_cosim.paper import PAPER_BAND
from vafts_cosim.results import LANES_DIR, SWEEP_TABLE
from vafts_cosim.run import RecordedRun, recorded, run_metadata
from vafts_cosim.rundir import holding

#: ``experiment.record``: every lane
ALL = "all"


def parse_axis(text: str) -> tuple[str, list[Any] | tuple[float, float]]:
    """``key=values`` -> (key, grid values) or (key, (low, high)) of an interval; one-line ConfigError otherwise."""
    key, eq, values = str(text).partition("=")
    key = key.strip()
    if not eq or not key or not values:
        raise ConfigError(f"experiment.axes: {text!r} is not `key=values` (e.g. controller.aftsmc.kp=8,10,12)")
    try:
        (override,) = OverridesParser.create().parse_overrides([f"axis={values}"])
    except HydraException as exc:
        raise ConfigError(f"experiment.axes: {text!r}: {str(exc).splitlines()[0]}") from None
    value = override.value()
    if isinstance(value, IntervalSweep):
        return key, (float(value.start), float(value.end))
    return key, list(override.sweep_iterator()) if override.is_sweep_override() else [value]


def sweep_lanes(x: DictConfig) -> pd.DataFrame:
    """The lane table of a sweep: the grid axes' combinations, each with the sampled axes' points."""
    rows, columns = lane_rows(x)
    return pd.DataFrame(rows, columns=columns)


def lane_rows(x: DictConfig) -> tuple[list[dict[str, Any]], list[str]]:
    """The lanes of a sweep, each ``{key: value}`` with the value as its axis gives it (an integer of a grid stays one,
    as a record's command line prints it), and the keys: the grid axes', then the sampled axes'."""
    axes = [parse_axis(a) for a in x.axes]
    if not axes:
        raise ConfigError(
            "experiment=sweep needs experiment.axes, e.g. 'experiment.axes=[controller.aftsmc.kp=8,10,12]'"
        )
    grid = [(k, v) for k, v in axes if isinstance(v, list)]
    ranges = [(k, v) for k, v in axes if isinstance(v, tuple)]
    keys = [k for k, _ in axes]
    if len(set(keys)) != len(keys):
        raise ConfigError(f"experiment.axes names a key twice: {', '.join(keys)}")
    combos = list(itertools.product(*(v for _, v in grid))) or [()]
    points = np.zeros((1, 0))
    if ranges:
        u = unit_design(x.sampler.kind, int(x.samples), int(x.sampler.seed), len(ranges))
        lo, hi = np.array([v for _, v in ranges]).T
        points = lo + u * (hi - lo)
    rows = [
        dict(zip([k for k, _ in grid], c, strict=True)) | dict(zip([k for k, _ in ranges], p.tolist(), strict=True))
        for c in combos
        for p in points
    ]
    return rows, [k for k, _ in grid] + [k for k, _ in ranges]


def record_positions(value: Any, lanes: int) -> list[int]:
    """The lane positions ``experiment.record`` names (a list of them, or ``all``); one-line ConfigError otherwise."""
    if isinstance(value, str) and value == ALL:
        return list(range(lanes))
    items = list(value) if OmegaConf.is_list(value) or isinstance(value, list | tuple) else [value]
    for v in items:
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < lanes:
            raise ConfigError(
                f"experiment.record: {v!r} is not a lane position of this sweep (0 to {lanes - 1}, or {ALL})"
            )
    if len(set(items)) != len(items):
        raise ConfigError(f"experiment.record names a lane twice: {list(items)}")
    return sorted(items)


def lane_overrides(overrides: Sequence[str], lane: dict[str, Any]) -> list[str]:
    """The command line of a lane's single run: the sweep's overrides but the experiment's, then the lane's values."""
    own = [o for o in overrides if o.lstrip("+~").partition("=")[0].split(".")[0] != "experiment"]
    return own + [f"{key}={value}" for key, value in lane.items()]


def open_records(
    cfg: DictConfig, lanes: Sequence[dict[str, Any]], out_dir: Path, overrides: Sequence[str], swept: Sequence[str]
) -> dict[int, RecordedRun]:
    """The logs of the lanes (:func:`lane_rows`) ``experiment.record`` names, ``out_dir/lanes/<i>/`` each, as their
    single runs'."""
    base = run_config(cfg)
    positions = record_positions(cfg.experiment.record, len(lanes))
    if positions:
        check_columns(base, list(lanes[0]))
    out = {}
    for i in positions:
        lane, keys = lanes[i], [*swept, *lanes[i]]
        out[i] = RecordedRun(
            lane_config(base, lane), out_dir / LANES_DIR / str(i), lane_overrides(overrides, lane), keys
        )
    return out


def close_records(records: dict[int, RecordedRun], table: pd.DataFrame | None, stopped: BaseException | None) -> None:
    """Finish each recorded lane's log with its row of ``table``, or (no table) as the run that ``stopped`` ended."""
    for i, record in records.items():
        if table is not None:
            row = table.iloc[i]
            record.close(str(row.status), str(row.message), int(row.steps))
        else:
            status = "interrupted" if isinstance(stopped, KeyboardInterrupt) else "error"
            record.close(status, f"the sweep stopped: {type(stopped).__name__}: {stopped}", 0)


def run_sweep(
    cfg: DictConfig,
    out_dir: Path,
    *,
    quiet: bool = False,
    overrides: Sequence[str] = (),
    swept: Sequence[str] = (),
) -> dict[str, Any]:
    """Run the sweep of ``cfg`` into ``out_dir`` (sweep.csv, summary.json, the recorded lanes); returns the summary.

    ``overrides``: the command line that composed ``cfg``, and ``swept``: the keys a multirun sweeps, recorded in
    each recorded lane's log as a single run records them.
    """
    with holding(out_dir):
        out_dir.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        x = cfg.experiment
        options = Options.of(cfg)
        rows, columns = lane_rows(x)
        lanes = pd.DataFrame(rows, columns=columns)
        records = open_records(cfg, rows, out_dir, overrides, swept)
        progress = console.progress(
            len(lanes),
            "lane",
            "sweep",
            delay=float(cfg.log.progress_after),
            every=float(cfg.log.progress_every),
            disable=quiet,
        )
        try:
            with progress:
                table = run_lanes(
                    run_config(cfg),
                    lanes,
                    metrics=MetricSpec(PAPER_BAND, float(x.after)),
                    record_lanes={i: r.sink for i, r in records.items()},
                    progress=progress.update,
                    options=options,
                )
        except BaseException as exc:
            close_records(records, None, exc)
            raise
        close_records(records, table, None)
        table.to_csv(out_dir / SWEEP_TABLE, index=False)
        statuses = {str(k): int(v) for k, v in table["status"].value_counts().items()}
        summary: dict[str, Any] = {
            "status": "ok",
            "kind": "sweep",
            "experiment": str(x.name),
            "lanes": len(table),
            "axes": list(x.axes),
            "statuses": statuses,
            "table": SWEEP_TABLE,
            "recorded": sorted(records),
            "wall_time_s": time.perf_counter() - start,
        }
        summary["run"] = run_metadata(cfg, ())
        (out_dir / "summary.json").write_text(json.dumps(recorded(cfg, summary), indent=2, default=float) + "\n")
        return summary


def result_line(summary: dict[str, Any], out_dir: Path, width: int) -> str:
    """One line: the sweep, its lanes per status and its table."""
    parts = ", ".join(f"{k} {v}" for k, v in summary["statuses"].items())
    recorded = len(summary["recorded"])
    logs = f", {recorded} recorded (scalar) into {out_dir / LANES_DIR}" if recorded else ""
    return (
        f"[{summary['status']}] sweep: {summary['lanes']} lanes ({width_label(width)}{logs}) in "
        f"{summary['wall_time_s']:.3g} s; {parts} -> {out_dir / SWEEP_TABLE}"
    )
