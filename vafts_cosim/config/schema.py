"""Structured-config schema of ``conf/``: every key, its type, its enum values, and each number's valid range.

Registered as ``vafts_schema`` (vafts_cosim.config.compose) and merged under every composed config,
so a wrong key, type or enum value fails at start with OmegaConf's message naming the valid
options. Every numeric key declares its interval (and a vector its length) here, once, with
:func:`num`; :mod:`vafts_cosim.config.validate` checks them and the cross-key :data:`RELATIONS` after
composition, and writes the table of docs/config.md from them. Values live in the YAML files only
(``MISSING`` here), never in code.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, make_dataclass
from enum import Enum
from functools import cached_property
from typing import Any

from omegaconf import MISSING

from vafts_cosim.blocks import BLOCK_FACTORIES
from vafts_cosim.blocks.spec import MAX_SUBSTEPS
from vafts_cosim.clock import TICK
from vafts_cosim.codegen.mathlib import MATHS
from vafts_cosim.controllers.admittance import OUTER_LOOPS
from vafts_cosim.controllers.controller import ADAPTATIONS, CTRL_PARAMS, INNER_LAWS
from vafts_cosim.controllers.robust import REMEDIES
from vafts_cosim.controllers.sliding import SWITCHING_FORMS
from vafts_cosim.controllers.task_space import TASK_SPACES
from vafts_cosim.models.contact import WALL_PARAMS
from vafts_cosim.models.omni import PLANT_PARAMS, PLANT_STATE

Law = Enum("Law", {k: k for k in INNER_LAWS})
TaskSpaceName = Enum("TaskSpaceName", {k: k for k in TASK_SPACES})
SwitchingForm = Enum("SwitchingForm", {k: k for k in SWITCHING_FORMS})
Adaptation = Enum("Adaptation", {k: k for k in ADAPTATIONS})
Remedy = Enum("Remedy", {k: k for k in REMEDIES})
OuterLoopMode = Enum("OuterLoopMode", {k: k for k in OUTER_LOOPS})
EngineName = Enum("EngineName", {"native": "native", "master": "master"})
#: master orderings: Gauss-Seidel resolves each instant in dependency order, Jacobi reads one snapshot
Ordering = Enum("Ordering", {"gauss_seidel": "gauss_seidel", "jacobi": "jacobi"})
EnsembleBackend = Enum("EnsembleBackend", {"local": "local", "ray": "ray"})
OnDiscard = Enum("OnDiscard", {"stop": "stop", "retry": "retry"})
#: the elementary functions of compiled C (vafts_cosim.codegen.mathlib)
MathLib = Enum("MathLib", {k: k for k in MATHS})
#: samplers of the fixed-time experiment (vafts_cosim.experiments.fixed_time.sampler)
#: sampler kinds of experiment.sampler: independent uniform draws, a scrambled Sobol sequence, a Latin hypercube
KINDS = ("uniform", "sobol", "lhs")
#: names of the six design coordinates, in order (``experiment.point`` uses them as keys)
COORDINATES = ("q1", "q2", "q3", "qd1", "qd2", "qd3")
SamplerKind = Enum("SamplerKind", {k: k for k in KINDS})
ComponentKind = Enum("ComponentKind", {"fmu": "fmu", "native": "native", "hardware": "hardware"})
#: native CasADi blocks (vafts_cosim.blocks): the only models a config can create
NativeModel = Enum("NativeModel", {k: k for k in BLOCK_FACTORIES})
#: parameter sets filled from the resolved config, one per native block (vafts_cosim.config.packing)
ParameterSource = Enum("ParameterSource", {k: k for k in BLOCK_FACTORIES})
#: message encoding of run.mcap (vafts_cosim.log): ROS 2 CDR with standard types, or JSON with JSON Schemas
LogEncoding = Enum("LogEncoding", {"ros2": "ros2", "json": "json"})

#: key of a field's :class:`Range` in its dataclass metadata
RANGE = "range"
_INTERVAL = re.compile(r"^([(\[])\s*(\S+)\s*,\s*(\S+)\s*([)\]])$")


@dataclass(frozen=True)
class Range:
    """Valid values of a numeric key: an interval such as ``(0, inf)`` or ``[0, 1]`` (``inf`` only where a
    bracket includes it; NaN never), for a vector also its length and whether it may be all zeros."""

    interval: str
    length: int | None = None
    nonzero: bool = False
    #: where the bound comes from: the paper's equation, or what the code divides by
    why: str = ""

    @cached_property
    def _bounds(self) -> tuple[float, float, bool, bool]:
        m = _INTERVAL.match(self.interval)
        if m is None:
            raise ValueError(f"not an interval: {self.interval!r}")
        return float(m.group(2)), float(m.group(3)), m.group(1) == "[", m.group(4) == "]"

    def contains(self, x: float) -> bool:
        """Whether ``x`` lies in the interval (NaN never does)."""
        lo, hi, lo_closed, hi_closed = self._bounds
        if math.isnan(x):
            return False
        return (lo < x or (lo_closed and x == lo)) and (x < hi or (hi_closed and x == hi))

    def text(self) -> str:
        """How docs and errors state the range: the interval, then length and non-zero for vectors."""
        parts = [self.interval if self.length is None else f"{self.length} elements in {self.interval}"]
        if self.nonzero:
            parts.append("not all zero")
        return ", ".join(parts)


def num(interval: str, length: int | None = None, *, nonzero: bool = False, why: str = "", default: Any = MISSING):
    """A numeric (or vector) schema field with its valid :class:`Range`."""
    return field(default=default, metadata={RANGE: Range(interval, length, nonzero, why)})


#: per-joint vectors have one element per joint of the plant
JOINTS = PLANT_STATE.field("q").size


@dataclass
class DisturbanceConfig:
    amplitude: float = num("[0, inf)", why="(52): d(t) = amplitude sin(2 pi frequency t)")
    frequency: float = num("[0, inf)", why="(52)")


@dataclass
class FrictionConfig:
    """Joint friction b q' + F_c tanh(q'/v_s) (docs/model.md D19); ``scale`` multiplies b and F_c (sweeps)."""

    enabled: bool = MISSING
    viscous: list[float] = num("[0, inf)", PLANT_PARAMS.field("friction_viscous").size, why="docs/model.md D19")
    coulomb: list[float] = num("[0, inf)", PLANT_PARAMS.field("friction_coulomb").size, why="docs/model.md D19")
    velocity: float = num("(0, inf)", why="docs/model.md D19: v_s of tanh(q'/v_s)")
    scale: float = num("[0, inf)", why="docs/model.md D19")


@dataclass
class EndStopConfig:
    """Spring-damper end stops on (q1, q2, q3 - q2) (docs/model.md D20)."""

    enabled: bool = MISSING
    lower: list[float] = num("(-inf, inf)", PLANT_PARAMS.field("stop_lower").size, why="docs/model.md D20 [rad]")
    upper: list[float] = num("(-inf, inf)", PLANT_PARAMS.field("stop_upper").size, why="docs/model.md D20 [rad]")
    stiffness: float = num("[0, inf)", why="docs/model.md D20: a stop pushes, never pulls")
    damping: float = num("[0, inf)", why="docs/model.md D20")


@dataclass
class PlantConfig:
    k: list[float] = num("(0, inf)", PLANT_PARAMS.field("k").size, why="k1..k10 of (49)-(51)")
    disturbance: DisturbanceConfig = field(default_factory=DisturbanceConfig)
    link_lengths: list[float] = num("(0, inf)", PLANT_PARAMS.field("link_lengths").size, why="l1, l2 [m]")
    friction: FrictionConfig = field(default_factory=FrictionConfig)
    end_stops: EndStopConfig = field(default_factory=EndStopConfig)


@dataclass
class SensorConfig:
    """The device's joint sensing, the parameters of a graph's sensor block (docs/model.md D21-D23)."""

    counts: int = num("[0, inf)", why="docs/model.md D21: encoder counts per revolution; 0: exact positions")
    estimate: bool = MISSING
    cutoff: float = num("[0, inf)", why="docs/model.md D22: f_c [Hz] of the velocity filter; 0: the raw difference")
    delay: int = num("[0, 1]", why="docs/model.md D23: servo ticks")


@dataclass
class AftsmcGains:
    kc1: list[float] = num("(0, inf)", CTRL_PARAMS.field("kc1").size, why="(21); lambda_max(Kc1 K_a) > 0 in (30)")
    kc2: list[float] = num("(0, inf)", CTRL_PARAMS.field("kc2").size, why="(21); lambda_max(Kc2) > 0 in (30)")
    alpha: float = num("(0, 1)", why="(22): 0 < alpha < 1")
    beta: float = num("(1, inf)", why="(21): beta > 1")
    eps: float = num("(0, 1)", why="(22): 0 < eps < 1")
    kp: float = num("(0, inf)", why="(28): Kp > 0")
    k_robust: float = num("[0, inf)", why="(28): K >= Theta_0 >= 0")
    a: float = num("[0, inf)", why="(28)-(29): layer e^(-a t); 0 holds it (hardware_1khz)")
    zeta: float = num("(1, inf)", why="(27): zeta > 1")
    eta: float = num("(0, 1)", why="(27): 0 < eta < 1")
    k1: list[float] = num("(0, inf)", CTRL_PARAMS.field("k1").size, why="(27): K1 positive diagonal")
    k2: list[float] = num("(0, inf)", CTRL_PARAMS.field("k2").size, why="(27): K2 positive diagonal")


@dataclass
class SmcGains:
    slope: list[float] = num("(0, inf)", CTRL_PARAMS.field("smc_lambda").size, why="a stable sliding surface")
    kd: list[float] = num("[0, inf)", CTRL_PARAMS.field("smc_kd").size)
    ks: list[float] = num("[0, inf)", CTRL_PARAMS.field("smc_ks").size)
    phi: float = num("[0, inf)", why="boundary layer; 0: sign switching")


#: how the controller's model parameters depart from controller.model.k (docs/model.md D24)
MismatchKind = Enum("MismatchKind", {"none": "none", "seeded": "seeded", "fixed": "fixed"})


@dataclass
class MismatchConfig:
    """Relative error e of the controller's k1..k10: 0, size * U(-1, 1) drawn from seed, or size * direction."""

    kind: MismatchKind = MISSING
    size: float = num("(-1, 1)", why="D24: with |direction_i| <= 1, |e_i| < 1 keeps every k_i (1 + e_i) > 0")
    seed: int = num("[0, inf)", why="D24: numpy default_rng seed")
    direction: list[float] = num("[-1, 1]", CTRL_PARAMS.field("model_k").size, why="D24")


@dataclass
class ModelConfig:
    k: list[float] = num("(0, inf)", CTRL_PARAMS.field("model_k").size, why="as plant.k")
    link_lengths: list[float] = num(
        "(0, inf)", CTRL_PARAMS.field("model_link_lengths").size, why="as plant.link_lengths"
    )
    mismatch: MismatchConfig = field(default_factory=MismatchConfig)


@dataclass
class RemedyConfig:
    """A robust modification of the adaptive law (29), ``remedy=...`` (docs/model.md D30-D32); none: the paper's."""

    kind: Remedy = MISSING
    delta: float = num("(0, inf)", why="docs/model.md D30: dead zone on |s_i|")
    sigma: float = num("(0, inf)", why="docs/model.md D31: leakage rate [1/s]")
    theta_max: float = num("(0, inf)", why="docs/model.md D32: projection bound [N.m]")


@dataclass
class ControllerConfig:
    law: Law = MISSING
    switching_form: SwitchingForm = MISSING
    adaptation: Adaptation = MISSING
    remedy: RemedyConfig = field(default_factory=RemedyConfig)
    torque_limit: list[float] = num("(0, inf)", CTRL_PARAMS.field("torque_limit").size, why="saturation [N.m]")
    model: ModelConfig = field(default_factory=ModelConfig)
    aftsmc: AftsmcGains = field(default_factory=AftsmcGains)
    smc: SmcGains = field(default_factory=SmcGains)


@dataclass
class AdmittanceConfig:
    mass: float = num("(0, inf)", why="(6): M_d positive")
    damping: float = num("(0, inf)", why="(6): B_d positive")
    damping_min: float = num("[0, inf)", why="(12)")
    damping_max: float = num("(0, inf)", why="(12)")
    acc_min: float = num("[0, inf)", why="Fig. 4")
    acc_max: float = num("(0, inf)", why="(12)-(13) divide by it")
    force_ref: float = num("[0, inf)")


@dataclass
class OuterLoopConfig:
    mode: OuterLoopMode = MISSING
    params: AdmittanceConfig = field(default_factory=AdmittanceConfig)


@dataclass
class ReferenceConfig:
    offset: list[float] = num("(-inf, inf)", JOINTS)
    amplitude: list[float] = num("(-inf, inf)", JOINTS)
    omega: list[float] = num("(-inf, inf)", JOINTS)
    phase: list[float] = num("(-inf, inf)", JOINTS)


@dataclass
class ContactConfig:
    enabled: bool = MISSING
    normal: list[float] = num("(-inf, inf)", WALL_PARAMS.field("normal").size, nonzero=True, why="normalised")
    offset: float = num("(-inf, inf)")
    stiffness: float = num("[0, inf)")
    damping: float = num("[0, inf)")


@dataclass
class ScenarioConfig:
    name: str = MISSING
    task_space: TaskSpaceName = MISSING
    q0: list[float] = num("(-inf, inf)", JOINTS)
    qd0: list[float] = num("(-inf, inf)", JOINTS)
    reference: ReferenceConfig = field(default_factory=ReferenceConfig)
    contact: ContactConfig = field(default_factory=ContactConfig)


@dataclass
class SimConfig:
    step: float = num(f"[{TICK:g}, inf)", why="the log's time resolution: instant k is stamped round(k step / 1 ns)")
    duration: float = num("(0, inf)")
    substeps: int = num(f"[1, {MAX_SUBSTEPS}]", why="MAX_SUBSTEPS of the plant sub-stepping rule")
    minor_tol: float = num("[0, inf)")
    torque_abort: float = num("(0, inf]", why="inf: never")
    on_discard: OnDiscard = MISSING
    max_halvings: int = num("[1, 30]", why="sim.on_discard=retry: halvings of the step before the run stops")
    # run the simulation in a supervised child process: a crash of native code ends the run as `crashed`
    isolate: bool = MISSING
    # sin, cos, exp, log, tanh, pow, atan2 of compiled C: libm (libmvec in SIMD lanes) or SLEEF's finz, the same
    # bits at every lane width (docs/ensemble.md, "SIMD agreement")
    math: MathLib = MISSING


@dataclass
class ConnectionConfig:
    """``src`` output to ``dst`` input, ``component.variable``; a vector base name connects all its elements."""

    src: str = MISSING
    dst: str = MISSING
    # base steps by which dst sees src late; > 0 breaks a direct-feedthrough cycle
    delay: int = num("[0, inf)", default=0)


#: the paced exchange of a udp link: compiled (vafts_cosim/hil/c/rtlink.c) or the Python baseline loop
LinkLoop = Enum("LinkLoop", {"c": "c", "python": "python"})


@dataclass
class HardwareLinkConfig:
    """Transport of a hardware-link component; ``protocol`` names a registered link (components.hardware)."""

    protocol: str = MISSING
    address: str = MISSING
    port: int = num("[0, 65535]", why="UDP port; 0: any free port (vafts-device)")
    timeout: float = num("(0, inf)")
    # seconds the link waits at start for the device's first state (the device may still be starting)
    connect_timeout: float = num("(0, inf)")
    # SCHED_FIFO priority of the master's loop while the link is open (0: leave the scheduler alone)
    priority: int = num("[0, 99]", why="SCHED_FIFO 1..99; 0: leave the scheduler alone")
    # CPUs the master's loop is pinned to while the link is open (a list of ids; null: leave the affinity alone).
    # Untyped: OmegaConf 2.3 cannot merge an interpolation (a graph's `cpus: ${link.cpus}`) into a typed
    # list field; vafts_cosim.hil.realtime checks the value.
    cpus: Any = None
    # busy-wait this long [s] before each slot starts (after sleeping to an absolute deadline)
    spin: float = num("[0, 0.001)", why="less than a 1 ms slot")
    # the loop's CPUs never halt while it sleeps (a SCHED_IDLE spinner per CPU, cpu_dma_latency 0)
    keep_awake: bool = MISSING
    loop: LinkLoop = MISSING
    # a run whose fraction of missed steps (deadline missed or slipped) exceeds this ends `degraded`
    max_miss_fraction: float = num("[0, 1]", why="a fraction of the steps")


#: what the device emulator serves: the plant FMU (through fmpy) or the in-process CasADi plant
DevicePlant = Enum("DevicePlant", {"fmu": "fmu", "native": "native"})


@dataclass
class FaultConfig:
    """Link faults the device emulator injects (vafts_cosim.hil.device), each direction alike."""

    loss: float = num("[0, 1]", why="a probability")
    delay: float = num("[0, inf)")
    jitter: float = num("[0, inf)")
    # seconds after the first enabling command (a pulled cable); null: never
    disconnect_after: float | None = num("[0, inf)", default=None)
    seed: int = num("[0, inf)")


@dataclass
class DeviceConfig:
    """The device behind a hardware link: its limits and watchdog; for the emulator also plant and faults."""

    plant: DevicePlant = MISSING
    fmu: str = MISSING
    period: float = num("(0, inf)")
    window: float = num("[0, 1)", why="a fraction of the period")
    watchdog: float = num("(0, inf)")
    torque_limit: list[float] = num("(0, inf)", JOINTS)
    # SCHED_FIFO priority of the emulator's loop (0: leave the scheduler alone)
    priority: int = num("[0, 99]", why="as link.priority")
    # CPUs the emulator's loop is pinned to (null: leave the affinity alone)
    cpus: list[int] | None = num("[0, inf)", why="CPU numbers", default=None)
    # the emulated plant has the Omni's mechanical end stops (plant.end_stops, docs/model.md D20)
    end_stops: bool = MISSING
    # busy-wait this long [s] before each servo tick (after sleeping to an absolute deadline; at most half a period)
    spin: float = num("[0, inf)")
    # as link.keep_awake, for the emulator's loop
    keep_awake: bool = MISSING
    faults: FaultConfig = field(default_factory=FaultConfig)


#: keys of an earlier version that a config may still carry: what became of each (its error says so in one line)
REMOVED_KEYS = {
    "device.loop": "removed: the emulator's servo loop is C only (vafts_cosim/hil/c/rtlink.c), injected faults "
    "included; delete the key",
}


@dataclass
class ComponentConfig:
    """One block of the graph: an FMU by path, a native CasADi model, or a hardware link."""

    kind: ComponentKind = MISSING
    path: str | None = None
    model: NativeModel | None = None
    link: HardwareLinkConfig | None = None
    # the block steps every `step_multiple` base steps (multi-rate); 1 = every step
    step_multiple: int = num("[1, inf)", default=1)
    # parameter set computed from the resolved config, applied before `parameters`
    parameters_from: ParameterSource | None = None
    # start values and parameters by variable name
    parameters: dict[str, Any] = field(default_factory=dict)


@dataclass
class LimitConfig:
    """A run stops as diverged when ``|signal|`` exceeds ``max_abs`` (``component.variable``, base names allowed)."""

    signal: str = MISSING
    max_abs: float = num("[0, inf]")


@dataclass
class GraphConfig:
    name: str = MISSING
    components: dict[str, ComponentConfig] = field(default_factory=dict)
    connections: list[ConnectionConfig] = field(default_factory=list)
    limits: list[LimitConfig] = field(default_factory=list)
    # inputs no connection drives, by `component.variable` (a vector base name for all its elements), with the
    # start value each holds (a number, or one per element); any other undriven input stops the run at start
    open_inputs: dict[str, Any] = field(default_factory=dict)


@dataclass
class EngineConfig:
    name: EngineName = MISSING
    ordering: Ordering = MISSING
    # steps per compiled call (native) or per call of the compiled core (master)
    chunk: int = num("[1, inf)")
    # engine=master: run in the compiled core where every block has C entry points
    compiled: bool = True
    # engine=master, a graph with a hardware link: records the paced run buffers for the logger
    ring: int = num("[1, inf)", default=16384)


@dataclass
class EnsembleConfig:
    """The ensemble executor (docs/ensemble.md): lanes of one native graph, W per vector, in shards."""

    # lanes per vector: auto (the widest this CPU runs: 8 with AVX-512, 4 with AVX2, else 1), or "8", "4", "1"
    width: str = MISSING
    # lanes in flight per process (a finished lane's slot is refilled between compiled calls)
    slots: int = num("[1, inf)")
    # periods of the graph per compiled call (progress, Ctrl-C and records are handled between calls)
    periods: int = num("[1, inf)")
    backend: EnsembleBackend = MISSING
    # worker processes of the local backend, shards of the ray backend (null: every core / every CPU of the cluster)
    workers: int | None = num("[1, inf)", default=None)
    # the Ray cluster to join (ray backend; null: start a local one)
    address: str | None = None


@dataclass
class LogConfig:
    every: int = num("[1, inf)")
    encoding: LogEncoding = MISSING
    # true: no wall-clock time, git commit or checkout path in the files (identical runs, identical files)
    reproducible: bool = MISSING
    # seconds of wall time before a progress bar appears (never in multirun children)
    progress_after: float = num("[0, inf]", why="inf: never")
    # seconds between the progress lines of a run whose stderr is a file, not a terminal
    progress_every: float = num("(0, inf]", why="inf: none")
    # true: serve the run's channels live over the Foxglove WebSocket protocol (vafts_cosim.log.live)
    live: bool = MISSING
    # the live view's address: 127.0.0.1 (this machine only) unless set; 0.0.0.0 offers it to the network
    live_host: str = MISSING
    live_port: int = num("[0, 65535]", why="0: a free port")
    # one record of every live_every logged ones goes to the view
    live_every: int = num("[1, inf)")
    # simulated seconds per wall-clock second of the view (1: real time); inf: as fast as the run goes
    live_rate: float = num("(0, inf]", why="inf: not paced")
    # seconds the run waits, before its first record, for a client subscribed to every channel
    live_wait: float = num("[0, inf)")
    # refuse a run whose log would not fit in the free space of its directory (vafts_cosim.preflight)
    check_space: bool = MISSING


@dataclass
class SamplerConfig:
    """Seeded design over [q1, q2, q3 - q2] x [q1', q2', q3'] (vafts_cosim.experiments.fixed_time.sampler)."""

    kind: SamplerKind = MISSING
    seed: int = num("[0, inf)", why="numpy.random.default_rng")
    # [low, high] per coordinate, checked by vafts_cosim.experiments.fixed_time.sampler (three pairs, low <= high)
    position: list[list[float]] = MISSING
    velocity: list[list[float]] = MISSING


#: one state of the sampled box, as fractions 0..1 of each range (keys: COORDINATES)
PointConfig = make_dataclass(
    "PointConfig", [(c, float, num("[0, 1]", why="fraction of the sampled range")) for c in COORDINATES]
)


SearchSampler = Enum("SearchSampler", {"cmaes": "cmaes", "tpe": "tpe"})


@dataclass
class SearchConfig:
    """The worst-case search (docs/fixed-time.md): Optuna over one initial state of the box, in batches of lanes."""

    trials: int = num("[1, inf)")
    # trials asked at once, run as lanes of one ensemble call
    batch: int = num("[1, inf)")
    sampler: SearchSampler = MISSING
    seed: int = num("[0, inf)")
    # TPE's random trials before it models the space (null: Optuna's default, 10)
    startup: int | None = num("[1, inf)", default=None)


@dataclass
class TuneSpace:
    """The searched gains of each law (experiment=tune): name -> [low, high], sampled on a log scale."""

    aftsmc: dict[str, list[float]] = field(default_factory=dict)
    smc: dict[str, list[float]] = field(default_factory=dict)


@dataclass
class TuneConfig:
    """The gain search on the emulated robot's sensed loop (experiment=tune, docs/model.md D33)."""

    # mismatch seeds x friction levels of the cases a trial averages over; the held-out seeds check the result
    seeds: list[int] = num("[0, inf)", why="controller.model.mismatch.seed of each case")
    held_out_seeds: list[int] = num("[0, inf)", why="mismatch seeds the search never sees")
    frictions: list[float] = num("[0, inf)")
    duration: float = num("(0, inf)", why="each case's horizon [s]")
    settle: float = num("[0, inf)", why="D33: the measures start at t = settle [s]")
    check_duration: float = num("(0, inf)", why="the held-out check's longer horizon [s]")
    saturation_weight: float = num("[0, inf)", why="D33: w_s")
    variation_weight: float = num("[0, inf)", why="D33: w_v")
    max_saturated: float = num("[0, 1]", why="D33: the constraint on the fraction at the torque limit")
    infeasible_cost: float = num("[0, inf)", why="D33: w_inf")
    diverged_cost: float = num("[0, inf)", why="D33: the score of a diverged case")
    # the gains of each law's sliding surface per unit of the searched `surface`
    surface: dict[str, dict[str, float]] = field(default_factory=dict)
    space: TuneSpace = field(default_factory=TuneSpace)
    # the AFTSMC's robust adaptive law during the search (conf/remedy: none, dead_zone, sigma, projection)
    remedy: Remedy = MISSING
    # also write the result table and the gains files here (the pipeline: reports/tune); null: the run directory only
    report: str | None = None


@dataclass
class ExperimentConfig:
    """The fixed-time experiment (docs/fixed-time.md): sampled initial states, each classified."""

    name: str = MISSING
    samples: int = num("[1, inf)")
    sampler: SamplerConfig = field(default_factory=SamplerConfig)
    point: PointConfig | None = None
    # the worst-case search instead of a sample (experiment=worst_case)
    search: SearchConfig | None = None
    # experiment=sweep (vafts_cosim.experiments.sweep): `key=values` per axis, in Hydra's sweep syntax
    axes: list[str] = field(default_factory=list)
    # experiment=tune (vafts_cosim.experiments.tune): the gain search of the sensed loop, with `search`
    tune: TuneConfig | None = None
    # experiment=sweep: max and mean |e| over the records with t >= after [s]
    after: float = num("[0, inf)", default=0.0)
    # experiment=sweep: the lane positions whose runs are logged (lanes/<i>/run.mcap), a list or `all`
    record: Any = field(default_factory=list)
    after_t_max: float = num("[1, inf)", why="D29: a settling after T_max must be seen")
    halvings: int = num("[0, inf)", why="D29: reruns down to sim.step / 2^halvings")
    shards: int = num("[1, inf)")
    shard: int = num("[0, inf)")
    worst_logs: int = num("[0, inf)")
    convergence: int = num("[0, inf)")


@dataclass
class Config:
    plant: PlantConfig = field(default_factory=PlantConfig)
    sensor: SensorConfig = field(default_factory=SensorConfig)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    outer_loop: OuterLoopConfig = field(default_factory=OuterLoopConfig)
    scenario: ScenarioConfig = field(default_factory=ScenarioConfig)
    engine: EngineConfig = field(default_factory=EngineConfig)
    ensemble: EnsembleConfig = field(default_factory=EnsembleConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    log: LogConfig = field(default_factory=LogConfig)
    graph: GraphConfig = field(default_factory=GraphConfig)
    link: HardwareLinkConfig = field(default_factory=HardwareLinkConfig)
    device: DeviceConfig = field(default_factory=DeviceConfig)
    # experiment=fixed_time (docs/fixed-time.md): sampled initial states instead of one run
    experiment: ExperimentConfig | None = None
    # write the master graph as an SSP 1.0 file at this path instead of running
    export_ssp: str | None = None


@dataclass(frozen=True)
class Relation:
    """``smaller <= larger`` (``strict``: ``<``) between two numeric keys, element by element for vectors."""

    smaller: str
    larger: str
    why: str
    strict: bool = False

    @property
    def sign(self) -> str:
        return "<" if self.strict else "<="

    def holds(self, a: Any, b: Any) -> bool:
        """Whether the relation holds for the values ``a``, ``b`` (numbers, or vectors of one length)."""
        pairs = zip(a, b, strict=True) if isinstance(a, list) else [(a, b)]
        return all(x < y if self.strict else x <= y for x, y in pairs)


#: cross-key rules, checked with the ranges (vafts_cosim.config.validate)
RELATIONS = (
    Relation("sim.step", "sim.duration", "a run has round(duration / step) >= 1 steps"),
    Relation("outer_loop.params.damping_min", "outer_loop.params.damping", "(12): B_min <= B_f"),
    Relation("outer_loop.params.damping", "outer_loop.params.damping_max", "(12): B_f <= B_max"),
    Relation("outer_loop.params.acc_min", "outer_loop.params.acc_max", "Fig. 4: x''_min <= x''_max"),
    Relation("plant.end_stops.lower", "plant.end_stops.upper", "docs/model.md D20", strict=True),
    Relation("experiment.shard", "experiment.shards", "the shards are numbered from 0", strict=True),
)
