"""Which executor runs a config's graph: one description, three executors of its one Schedule.

* engine=native: the fused loop (vafts_cosim.engines.fused), for graphs of native blocks;
* engine=master: the compiled core (vafts_cosim.engines.compiled) where every block has C entry points
  (FMUs, native blocks, hardware links with ``link.loop=c``: the paced run in one C call), else, or
  with ``engine.compiled=false``, the Python loop (vafts_cosim.engines.python).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from omegaconf import DictConfig, open_dict

from vafts_cosim.codegen.mathlib import math_of
from vafts_cosim.components.instances import instantiate
from vafts_cosim.engines.compiled import CompiledLoop, c_entry_points
from vafts_cosim.engines.python import PythonLoop, RecordSink, Rollback
from vafts_cosim.errors import ConfigError
from vafts_cosim.graph.names import elements
from vafts_cosim.graph.schedule import Schedule, lower
from vafts_cosim.graph.spec import GraphSpec, graph_spec
from vafts_cosim.stop import Outcome, StopPolicy


class Executor(Protocol):
    def run(self, n_steps: int, sink: RecordSink, progress: Callable[[int], None] | None = None) -> Outcome: ...


@dataclass
class Engine:
    """A graph, its schedule and stop policy, and the executor chosen for it."""

    graph: GraphSpec
    schedule: Schedule
    executor: Executor
    name: str

    @property
    def signals(self) -> tuple[str, ...]:
        return self.graph.signals

    @property
    def files(self) -> tuple[str, ...]:
        """FMU files the run executes (hashed into the log's metadata)."""
        return tuple(str(b.path) for b in self.graph.blocks if b.path is not None)

    def run(self, n_steps: int, sink: RecordSink, progress: Callable[[int], None] | None = None) -> Outcome:
        return self.executor.run(n_steps, sink, progress)


def stop_policy(graph: GraphSpec, cfg: DictConfig) -> StopPolicy:
    """The record rules of ``graph`` under ``cfg`` (its limits, ``sim.torque_abort`` on the torque role)."""
    offsets, pos = [], 0
    for b in graph.blocks:
        offsets.append(pos)
        pos += len(b.outputs)
    declared = {offsets[b] + o: v for (b, o), v in graph.limits.items()}
    return StopPolicy.of(graph.signals, declared, graph.roles(), cfg)


def refuse_math(graph: GraphSpec, math: str) -> None:
    """Under sim.math other than libm, engine=master runs graphs of native blocks only: an FMU's binary calls the
    platform's libm, a hardware link's device computes with its own."""
    other = [f"{b.name} ({b.kind})" for b in graph.blocks if b.kind != "native"]
    if math != "libm" and other:
        raise ConfigError(
            f"sim.math={math}: the components {', '.join(other)} cannot honour it (an FMU's binary calls the "
            "platform's libm, a device computes with its own); it runs on graphs of native blocks (engine=native, "
            "engine=master, the ensemble): use sim.math=libm with them"
        )


def make_engine(cfg: DictConfig) -> Engine:
    """The engine of ``cfg`` over ``cfg.graph``, built and checked (components built, not yet running)."""
    if int(cfg.log.every) < 1:
        raise ConfigError(f"log.every must be >= 1, got {cfg.log.every}")
    graph = graph_spec(cfg)
    schedule = lower(graph, cfg.engine.ordering.name)
    policy = stop_policy(graph, cfg)
    h = float(cfg.sim.step)
    if cfg.engine.name.name == "native":
        from vafts_cosim.engines.fused import FusedLoop

        loop = FusedLoop(graph, schedule, h, int(cfg.engine.chunk), policy, math_of(cfg))
        return Engine(graph, schedule, loop, "fused")
    refuse_math(graph, math_of(cfg))
    rollback = None
    if cfg.sim.on_discard.name == "retry":
        Rollback.refusal(graph, schedule)
        rollback = Rollback(int(cfg.sim.max_halvings))
    components = instantiate(graph)
    if bool(cfg.engine.compiled) and c_entry_points(components):
        chunk, ring = int(cfg.engine.chunk), int(cfg.engine.ring)
        return Engine(graph, schedule, CompiledLoop(schedule, components, h, policy, chunk, ring, rollback), "compiled")
    return Engine(graph, schedule, PythonLoop(schedule, components, h, policy, rollback), "python")


@dataclass
class Records:
    """The records of an in-process run (no log): instants, rows of the graph's signals, how it ended."""

    signals: tuple[str, ...]
    step: float
    k: np.ndarray
    rows: np.ndarray
    outcome: Outcome

    @property
    def t(self) -> np.ndarray:
        return self.k * self.step

    @property
    def status(self) -> str:
        return self.outcome.status

    def signal(self, name: str) -> np.ndarray:
        """Columns of ``name`` (``controller.error``: its three elements; ``plant.q[3]``: one)."""
        cols = elements(name, self.signals)
        if not cols:
            raise KeyError(f"no signal {name!r}; signals: {', '.join(self.signals)}")
        return self.rows[:, cols]


class _Keep:
    """A sink keeping the records of the instants k % every == 0, and the last."""

    def __init__(self, every: int) -> None:
        self.every, self.ks, self.rows = every, [], []

    def write(self, ks: np.ndarray, rows: np.ndarray, last: bool = False) -> None:
        keep = ks % self.every == 0
        if last:
            keep[-1] = True
        self.ks.append(ks[keep])
        self.rows.append(rows[keep].copy())


def simulate(cfg: DictConfig, *, step: float | None = None, duration: float | None = None, every: int = 1) -> Records:
    """Run ``cfg`` (its engine and graph) in process and keep its records; ``step``, ``duration`` override ``sim``."""
    cfg = cfg.copy()
    with open_dict(cfg):
        if step is not None:
            cfg.sim.step = float(step)
        if duration is not None:
            cfg.sim.duration = float(duration)
    engine = make_engine(cfg)
    sink = _Keep(every)
    outcome = engine.run(round(float(cfg.sim.duration) / float(cfg.sim.step)), sink)
    n = len(engine.signals)
    ks = np.concatenate(sink.ks) if sink.ks else np.zeros(0, dtype=int)
    rows = np.concatenate(sink.rows) if sink.rows else np.zeros((0, n))
    return Records(engine.signals, float(cfg.sim.step), ks, rows, outcome)
