"""Helpers of the master tests: configs with a user-declared graph, in-memory sinks, CLI runs."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from cli_support import script
from omegaconf import DictConfig

from vafts_cosim.config.compose import load_config
from vafts_cosim.log import read_log, read_metadata

#: the native blocks in place of the FMUs, for tests that need no FMU
NATIVE = ["engine=master", "graph=paper_native"]
#: paper_q055 with the VAC and a wall the end effector reaches after ~4 ms: the force path is exercised
CONTACT = [
    "scenario=paper_q055",
    "outer_loop=vac",
    "scenario.contact.enabled=true",
    "scenario.contact.offset=0.1125",
    "scenario.contact.stiffness=200",
    "scenario.contact.damping=2",
]


def graph_config(tmp: Path, graph: dict[str, Any], *overrides: str) -> DictConfig:
    """A config whose graph is ``graph``, declared as a user would: a YAML file on Hydra's search path."""
    (tmp / "graph").mkdir(parents=True, exist_ok=True)
    name = graph.setdefault("name", "user")
    (tmp / "graph" / f"{name}.yaml").write_text(yaml.safe_dump(graph))
    return load_config(["engine=master", f"hydra.searchpath=[file://{tmp}]", f"graph={name}", *overrides])


class Capture:
    """A record sink keeping everything it is given."""

    def __init__(self) -> None:
        self.ks: list[np.ndarray] = []
        self.rows: list[np.ndarray] = []

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        self.ks.append(ks.copy())
        self.rows.append(rows.copy())

    def table(self) -> tuple[np.ndarray, np.ndarray]:
        return np.concatenate(self.ks), np.concatenate(self.rows)


def cli(*args: str, cwd: Path, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """``vafts-sim ARGS`` in ``cwd``, its output unbuffered."""
    return script("vafts-sim", *args, cwd=cwd, timeout=timeout, env={"PYTHONUNBUFFERED": "1"})


def run_outputs(run_dir: Path) -> tuple[dict[str, Any], dict[str, Any], dict[str, dict[str, str]]]:
    """(summary.json, channels of run.mcap, its metadata) of a run directory."""
    summary = json.loads((run_dir / "summary.json").read_text())
    return summary, read_log(run_dir / "run.mcap"), read_metadata(run_dir / "run.mcap")
