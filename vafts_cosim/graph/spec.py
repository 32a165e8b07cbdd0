"""The graph of a config as data: blocks, scalar connections, step multiples, limits; checked, never run.

A :class:`GraphSpec` is the one description of a closed loop. Every engine (the fused native loop,
the compiled core, the Python loop), the SSP and container writers, the tests and the benchmark
take their wiring from it. It is built from ``cfg.graph`` without instantiating anything: native
blocks and our own FMUs are read from their :class:`~vafts_cosim.blocks.spec.BlockSpec`, foreign
FMUs from their modelDescription, hardware links from their registered port declaration.

Names are ``block.variable``; a vector base name (``plant.q``) stands for its elements (``q[1]``,
``q[2]``, ...). Every name is checked and errors name the valid options.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from fmpy import read_model_description
from fmpy.model_description import ModelDescription, ModelVariable
from omegaconf import DictConfig, OmegaConf

from vafts_cosim.blocks import BLOCK_FACTORIES, block, by_model_identifier
from vafts_cosim.blocks.spec import BlockSpec
from vafts_cosim.codegen.mathlib import math_of
from vafts_cosim.config.packing import PARAMETER_SOURCES, block_parameters, native_model, robust
from vafts_cosim.errors import ConfigError, WiringError
from vafts_cosim.fmu.catalog import own_fmu, planned_description
from vafts_cosim.graph.links import link_outputs
from vafts_cosim.graph.names import elements, require_name

#: FMU variable types that can be outputs on the master's bus (as float64), by the kind the master reads:
#: FMI 2.0 and FMI 3.0 spellings
BUS_KINDS = {"Real": "Real", "Float64": "Real", "Integer": "Integer", "Int32": "Integer", "Boolean": "Boolean"}
#: the type of a Real port (input or output) by FMI major version
REAL_TYPE = {"2": "Real", "3": "Float64"}


@dataclass(frozen=True)
class GraphBlock:
    """One block of a graph: its kind, ports, feedthrough, step multiple and the values it is given."""

    name: str
    kind: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    #: output -> inputs it depends on at the same instant
    feedthrough: Mapping[str, frozenset[str]]
    #: value of each input while nothing is connected to it
    input_start: tuple[float, ...]
    multiple: int
    #: parameter and start values by variable name, as given to the block
    parameters: Mapping[str, Any]
    #: the declaration of a native block, or of an FMU built from one of our blocks
    spec: BlockSpec | None = None
    path: Path | None = None
    #: kind of each output on the bus: ``Real``, ``Integer`` or ``Boolean`` (FMI 2.0 names; ``Real`` for native
    #: and hardware blocks)
    output_types: tuple[str, ...] = ()
    model_description: ModelDescription | None = None
    link: DictConfig | None = None
    #: a native block's sim.math: the elementary functions of its compiled C (vafts_cosim.codegen.mathlib)
    math: str = "libm"

    def depends(self, output: str) -> frozenset[str]:
        return self.feedthrough.get(output, frozenset())

    @property
    def feeds_through(self) -> bool:
        return any(self.feedthrough.values())


@dataclass(frozen=True)
class Connection:
    """One scalar connection: output ``src_port`` of block ``src`` into input ``dst_port`` of ``dst``."""

    src: int
    src_port: int
    dst: int
    dst_port: int
    delay: int


@dataclass(frozen=True)
class GraphSpec:
    """A checked graph: blocks in declaration order, scalar connections, and per-signal limits."""

    name: str
    blocks: tuple[GraphBlock, ...]
    connections: tuple[Connection, ...]
    #: (block, output index) -> |value| limit declared in the graph's ``limits``
    limits: Mapping[tuple[int, int], float] = field(default_factory=dict)

    @property
    def signals(self) -> tuple[str, ...]:
        """``block.output`` of every output, in block order: the columns of every record."""
        return tuple(f"{b.name}.{o}" for b in self.blocks for o in b.outputs)

    def index(self, name: str) -> int:
        return [b.name for b in self.blocks].index(name)

    def label(self, c: Connection) -> str:
        """``src.output -> dst.input`` for messages."""
        s, d = self.blocks[c.src], self.blocks[c.dst]
        return f"{s.name}.{s.outputs[c.src_port]} -> {d.name}.{d.inputs[c.dst_port]}"

    def roles(self) -> dict[str, list[int]]:
        """Role (``torque_command``) -> record columns of the outputs of our blocks that carry it."""
        out: dict[str, list[int]] = {}
        offset = 0
        for b in self.blocks:
            if b.spec is not None:
                for fname, role in b.spec.roles.items():
                    cols = [offset + i for i in elements(fname, b.outputs)]
                    out.setdefault(role, []).extend(cols)
            offset += len(b.outputs)
        return out

    @property
    def native(self) -> bool:
        """Every block is a native (CasADi) block: the fused native engine can run the graph."""
        return all(b.kind == "native" for b in self.blocks)


def split_name(name: str, blocks: list[str]) -> tuple[str, str]:
    """``block.variable`` -> (block, variable); the block is the text before the first dot."""
    comp, dot, var = name.partition(".")
    if not dot or not var:
        raise ConfigError(f"{name!r} is not `component.variable`")
    require_name("component", comp, blocks)
    return comp, var


def expand(var: str, ports: tuple[str, ...], what: str) -> list[int]:
    """Port indices of ``var`` (a scalar, or a vector base name); unknown names list the valid ones."""
    found = elements(var, ports)
    if not found:
        require_name(what, var, sorted({re.sub(r"\[\d+\]$", "", p) for p in ports}))
    return found


def fmu_path(raw: str, name: str) -> Path:
    """The FMU file of a block: an existing file, or one of our FMUs that a run will build (nothing is built here)."""
    path = Path(raw).expanduser()
    if not path.is_absolute():
        path = Path.cwd() / path
    if path.is_dir():
        raise ConfigError(f"{name}: {path} is a directory, not an FMU file")
    if not path.is_file() and own_fmu(path) is None:
        raise ConfigError(f"{name}: FMU {path} does not exist")
    return path


def fmu_description(path: Path, name: str) -> ModelDescription:
    """The modelDescription of an FMU file; of one of our FMUs not built yet, the one it will have."""
    ours = None if path.exists() else own_fmu(path)
    return read_fmu(path, name) if ours is None else planned_description(*ours)


@functools.lru_cache(maxsize=64)
def _parsed(path: str, mtime_ns: int, size: int) -> ModelDescription:
    """fmpy's parse of an FMU's modelDescription, once per process for a file unchanged since (its time and size)."""
    return read_model_description(path)


def read_fmu(path: Path, name: str) -> ModelDescription:
    """The modelDescription of an FMI 2.0 or 3.0 co-simulation FMU; anything else is a ConfigError naming the file.

    A run reads each FMU's once: its pre-check, its graph and its components share the parse."""
    try:
        st = path.stat()
        md = _parsed(str(path), st.st_mtime_ns, st.st_size)
    except Exception as exc:  # fmpy raises zip, XML and schema errors of every kind here
        raise ConfigError(f"{name}: {path} is not a readable FMU ({type(exc).__name__}: {exc})") from exc
    if md.fmiVersion[:1] not in REAL_TYPE or md.coSimulation is None:
        raise ConfigError(
            f"{name}: {path.name} is not an FMI 2.0 or 3.0 co-simulation FMU (fmiVersion {md.fmiVersion}"
            f"{'' if md.coSimulation else ', no CoSimulation interface: the master steps co-simulation FMUs only, a'}"
            f"{'' if md.coSimulation else ' Model Exchange FMU needs an integrator such as FMPy CVODE'})"
        )
    return md


def settable(v: ModelVariable) -> bool:
    """Parameters, inputs and variables with an exact or approximate start may be set before initialization.

    FMI 2.0 (section 3.2.3) and FMI 3.0 (section 2.4.7.4: Instantiated state) state the same rule."""
    if v.variability == "constant":
        return False
    return v.causality in ("parameter", "input") or v.initial in ("exact", "approx")


def fmu_block(name: str, path: Path, multiple: int, params: dict[str, Any]) -> GraphBlock:
    """An FMU block: Real (Float64) inputs, Real/Integer/Boolean outputs, feedthrough per output from <ModelStructure>.

    FMI 3.0 array variables (with <Dimension>) are not ports: the bus carries scalars."""
    md = fmu_description(path, name)
    variables = {v.name: v for v in md.modelVariables}
    real = REAL_TYPE[md.fmiVersion[0]]
    scalar = [v for v in md.modelVariables if not getattr(v, "dimensions", None)]
    inputs = tuple(v.name for v in scalar if v.causality == "input" and v.type == real)
    outs = [v for v in scalar if v.causality == "output" and v.type in BUS_KINDS]
    for key in params:
        require_name(
            f"settable variable of {path.name} ({name})", key, tuple(n for n, v in variables.items() if settable(v))
        )
    known = frozenset(inputs)
    listed = {u.variable.name: u for u in md.outputs}
    feed = {}
    for v in outs:
        u = listed.get(v.name)
        feed[v.name] = (
            known if u is None or u.dependencies is None else frozenset(d.name for d in u.dependencies) & known
        )
    start = tuple(float(params.get(n, variables[n].start if variables[n].start is not None else 0.0)) for n in inputs)
    ours = by_model_identifier().get(md.coSimulation.modelIdentifier)
    return GraphBlock(
        name=name,
        kind="fmu",
        inputs=inputs,
        outputs=tuple(v.name for v in outs),
        feedthrough=feed,
        input_start=start,
        multiple=multiple,
        parameters=params,
        spec=block(ours) if ours is not None else None,
        path=path,
        output_types=tuple(BUS_KINDS[v.type] for v in outs),
        model_description=md,
    )


def native_block(name: str, spec: BlockSpec, multiple: int, params: dict[str, Any], math: str = "libm") -> GraphBlock:
    """A native block: ports and feedthrough of its declaration; every parameter must be given; its C calls
    ``math``'s functions."""
    start = dict.fromkeys(spec.input_names, 0.0)
    for key, value in params.items():
        require_name(f"parameter or input of native block {name!r}", key, spec.parameter_names + spec.input_names)
        if key in start:
            start[key] = float(value)
    missing = [n for n in spec.parameter_names if n not in params]
    if missing:
        raise ConfigError(f"native block {name!r} needs parameters {', '.join(missing)} (or `parameters_from`)")
    return GraphBlock(
        name=name,
        kind="native",
        inputs=spec.input_names,
        outputs=spec.output_names,
        feedthrough=spec.feedthrough,
        input_start=tuple(start[n] for n in spec.input_names),
        multiple=multiple,
        parameters=params,
        spec=spec,
        output_types=("Real",) * len(spec.output_names),
        math=math,
    )


def _hardware_block(name: str, link: DictConfig | None, multiple: int, params: dict[str, Any]) -> GraphBlock:
    """A device behind a registered link: the plant's ports plus the link's own outputs, no feedthrough."""
    plant = block("plant")
    outputs = plant.output_names + tuple(n for n, _, _ in link_outputs(name, link).scalar_names())
    return GraphBlock(
        name=name,
        kind="hardware",
        inputs=plant.input_names,
        outputs=outputs,
        feedthrough={},
        input_start=tuple(float(params.get(n, 0.0)) for n in plant.input_names),
        multiple=multiple,
        parameters=params,
        output_types=("Real",) * len(outputs),
        link=link,
    )


def _graph_block(name: str, spec: DictConfig, cfg: DictConfig) -> GraphBlock:
    """One block from its config, with the parameters it is given (a parameter set, then explicit values)."""
    if "." in name:
        raise ConfigError(f"component name {name!r} must not contain '.'")
    kind = spec.kind.name
    multiple = int(spec.step_multiple)  # >= 1: a schema range
    for k, f in {"fmu": "path", "native": "model", "hardware": "link"}.items():
        given = spec[f] is not None
        if given != (k == kind):
            need = "needs" if k == kind else "must not set"
            raise ConfigError(f"{name}: a component of kind {kind} {need} `{f}`")
    params: dict[str, Any] = {}
    source = None
    if spec.parameters_from is not None:
        source = str(spec.parameters_from.name if hasattr(spec.parameters_from, "name") else spec.parameters_from)
        require_name("parameter set", source, sorted(PARAMETER_SOURCES))
        params.update(block_parameters(cfg, source, multiple))
    params.update(OmegaConf.to_container(spec.parameters, resolve=True))  # type: ignore[arg-type]
    if kind == "fmu":
        if robust(cfg) and source == "controller":
            raise ConfigError(
                f"{name}: a remedy (controller.remedy.kind) needs the controller as a native block "
                "(graph=paper_native or graph=robot): the controller FMU carries the paper's law (29)"
            )
        return fmu_block(name, fmu_path(spec.path, name), multiple, params)
    if kind == "native":
        model = spec.model.name
        require_name("native model", model, sorted(BLOCK_FACTORIES))
        model = native_model(model, cfg)
        return native_block(name, block(model), multiple, params, math_of(cfg))
    return _hardware_block(name, spec.link, multiple, params)


def _open_values(name: str, value: Any, width: int) -> list[float]:
    """The start values of ``graph.open_inputs.<name>``: one number for every element, or one per element."""
    values = list(value) if OmegaConf.is_list(value) or isinstance(value, list) else [value] * width
    ok = len(values) == width and all(isinstance(x, int | float) and not isinstance(x, bool) for x in values)
    if not ok:
        raise ConfigError(f"graph.open_inputs.{name} = {value!r}: must be a number or {width} numbers (start values)")
    return [float(x) for x in values]


def _compact(block: GraphBlock, listed: list[str]) -> list[str]:
    """``block.input`` for each of ``listed``, a vector's base name where all its elements are listed."""
    out: list[str] = []
    for name in listed:
        base = re.sub(r"\[\d+\]$", "", name)
        whole = base != name and all(block.inputs[i] in listed for i in elements(base, block.inputs))
        label = f"{block.name}.{base if whole else name}"
        if label not in out:
            out.append(label)
    return out


def open_inputs(
    declared: Mapping[str, Any], blocks: list[GraphBlock], driven: Mapping[tuple[int, int], str]
) -> list[GraphBlock]:
    """``blocks`` with the start values of the inputs the graph declares open (``graph.open_inputs``).

    Every input is driven by a connection or declared open: else :class:`WiringError` naming the others, so an
    unwired loop never runs as an open-loop plant.
    """
    names = [b.name for b in blocks]
    starts: dict[tuple[int, int], float] = {}
    for name, value in declared.items():
        comp, var = split_name(str(name), names)
        ci = names.index(comp)
        ports = expand(var, blocks[ci].inputs, f"input of {comp}")
        for port, x in zip(ports, _open_values(str(name), value, len(ports)), strict=True):
            if (ci, port) in driven:
                raise WiringError(
                    f"graph.open_inputs declares {comp}.{blocks[ci].inputs[port]} open, but "
                    f"{driven[(ci, port)]} drives it (remove it there)"
                )
            starts[(ci, port)] = x
    undriven = [
        _compact(b, [n for j, n in enumerate(b.inputs) if (i, j) not in driven and (i, j) not in starts])
        for i, b in enumerate(blocks)
    ]
    if any(undriven):
        named = [n for block in undriven for n in block]
        raise WiringError(
            f"inputs driven by no connection: {', '.join(named)}; connect each in graph.connections, or declare "
            f"it open with its start value in graph.open_inputs (e.g. graph.open_inputs={{{named[0]}: 0.0}})"
        )
    return [
        replace(b, input_start=tuple(starts.get((i, j), x) for j, x in enumerate(b.input_start)))
        for i, b in enumerate(blocks)
    ]


def graph_spec(cfg: DictConfig) -> GraphSpec:
    """The checked graph of ``cfg.graph``: every name, width and connection; nothing is instantiated."""
    g = cfg.graph
    if not g.components:
        raise ConfigError("graph.components is empty: choose a graph (graph=paper, graph=paper_native) or declare one")
    blocks = [_graph_block(name, spec, cfg) for name, spec in g.components.items()]
    names = [b.name for b in blocks]
    connections: list[Connection] = []
    driven: dict[tuple[int, int], str] = {}
    for conn in g.connections:
        (sc, sv), (dc, dv) = split_name(conn.src, names), split_name(conn.dst, names)
        si, di = names.index(sc), names.index(dc)
        src = expand(sv, blocks[si].outputs, f"output of {sc}")
        dst = expand(dv, blocks[di].inputs, f"input of {dc}")
        if len(src) != len(dst):
            raise ConfigError(f"{conn.src} has {len(src)} elements but {conn.dst} has {len(dst)}")
        for so, do in zip(src, dst, strict=True):
            if (di, do) in driven:
                raise ConfigError(f"{dc}.{blocks[di].inputs[do]} is driven twice: {driven[(di, do)]}, {conn.src}")
            driven[(di, do)] = conn.src
            connections.append(Connection(si, so, di, do, int(conn.delay)))
    blocks = open_inputs(g.open_inputs, blocks, driven)
    limits: dict[tuple[int, int], float] = {}
    for lim in g.limits:
        c, v = split_name(lim.signal, names)
        ci = names.index(c)
        for o in expand(v, blocks[ci].outputs, f"output of {c}"):
            limits[(ci, o)] = float(lim.max_abs)
    return GraphSpec(str(g.name), tuple(blocks), tuple(connections), limits)


def check_wiring(cfg: DictConfig) -> None:
    """The wiring check of :func:`graph_spec` alone, for the app's pre-check of every job: any other problem of
    a graph (a missing or broken FMU) is its run's to report, in that run's summary."""
    if cfg.get("experiment") is not None:
        return
    try:
        graph_spec(cfg)
    except WiringError:
        raise
    except Exception:
        return
