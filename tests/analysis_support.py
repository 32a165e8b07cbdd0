"""Synthetic run logs with known metrics, written with the project's MCAP writer (tests of vafts_cosim.analysis)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from vafts_cosim.config.compose import load_config
from vafts_cosim.log import McapLog

STEP = 1e-3  # s, also the log interval (every = 1)
#: signals of the native engine that the analysis reads, as vectors of three
SIGNALS = (
    "plant.q",
    "plant.qd",
    "plant.ee_position",
    "plant.ee_velocity",
    "wall.force",
    "controller.tau",
    "controller.x_d",
    "controller.xd_d",
    "controller.error",
    "controller.adm_mass",
    "controller.adm_damping",
    "controller.motion_state",
    "controller.adm_velocity",
    "controller.correction",
    "controller.s",
    "controller.theta",
    "controller.error_rate",
    "controller.tau_robust",
    "controller.tau_model",
    "controller.tau_adaptive",
    "controller.tau_contact",
)


def write_run(
    directory: Path,
    overrides: list[str],
    columns: dict[str, np.ndarray],
    status: str = "ok",
    metrics: dict | None = None,
    step: float = STEP,
) -> Path:
    """``directory/run.mcap`` of a run of ``overrides`` whose signals are ``columns`` (name -> N x 3; absent: 0),
    one record every ``step`` seconds, with ``metrics`` in its summary record."""
    cfg = load_config([*overrides, f"sim.step={step}", "log.every=1"])
    n = len(next(iter(columns.values())))
    names = tuple(f"{s}[{i}]" for s in SIGNALS for i in (1, 2, 3))
    rows = np.hstack([columns.get(s, np.zeros((n, 3))) for s in SIGNALS])
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / "run.mcap"
    log = McapLog(path, names, step, cfg.log.encoding.name)
    log.add_metadata("run", {"config": OmegaConf.to_yaml(cfg, resolve=True), "git_commit": "synthetic", "versions": {}})
    log.write(np.arange(n), rows)
    log.close({"status": status, "message": "synthetic", "metrics": metrics or {}})
    return path


def times(duration: float) -> np.ndarray:
    """Sample instants k * STEP up to ``duration``."""
    return np.arange(round(duration / STEP) + 1) * STEP


def tracking_columns(level: float, duration: float = 8.0, settle: float = 2.0) -> dict[str, np.ndarray]:
    """Joint 3: e = 0.1 rad before ``settle``, then a square wave of amplitude ``level``; reference on cos(pi t).

    Joint torque 3: 5 N.m at t = 0, then 0.1 cos(2 pi t) N.m. Joints 1 and 2: zero error.
    """
    t = times(duration)
    k_settle = round(settle / STEP)
    e = np.zeros((len(t), 3))
    e[:k_settle, 2] = 0.1
    e[k_settle:, 2] = level * np.where(np.arange(len(t) - k_settle) % 2 == 0, 1.0, -1.0)
    tau = np.zeros((len(t), 3))
    tau[:, 2] = 0.1 * np.cos(2 * np.pi * t)
    tau[0, 2] = 5.0
    return columns_on_cosine(t, e, tau)


def columns_on_cosine(t: np.ndarray, e: np.ndarray, tau: np.ndarray) -> dict[str, np.ndarray]:
    """The logged columns of error ``e`` and torque ``tau`` at ``t`` about the reference 0.64 + 0.17 cos(pi t)."""
    ref = np.outer(0.64 + 0.17 * np.cos(np.pi * t), np.ones(3))
    ref_v = np.outer(-0.17 * np.pi * np.sin(np.pi * t), np.ones(3))
    return {
        "controller.error": e,
        "controller.tau": tau,
        "plant.q": ref + e,
        "controller.x_d": ref,
        "controller.xd_d": ref_v,
    }


def collision_columns(duration: float = 2.0) -> dict[str, np.ndarray]:
    """A wall along +x: 10 N on [1.0, 1.1) s and 5 N on [1.5, 1.6) s; v_x = 0.2 m/s until 1 s, then
    0.2 - 4 (t - 1) down to -0.4 m/s (reversal at 1.05 s), back to 0 from 1.4 s; damping 10, 30 in contact."""
    t = times(duration)
    k = np.arange(len(t))
    force = np.zeros((len(t), 3))
    force[(k >= 1000) & (k < 1100), 0] = 10.0
    force[(k >= 1500) & (k < 1600), 0] = 5.0
    v = np.zeros((len(t), 3))
    v[:, 0] = np.where(k < 1000, 0.2, np.maximum(0.2 - 4 * (t - 1.0), -0.4))
    v[k >= 1400, 0] = 0.0
    damping = np.full((len(t), 3), 10.0)
    damping[force[:, 0] > 0, 0] = 30.0
    return {
        "wall.force": force,
        "plant.ee_velocity": v,
        "controller.adm_damping": damping,
        "controller.adm_mass": np.full((len(t), 3), 0.5),
        **tracking_columns(0.001, duration, 0.5),
    }
