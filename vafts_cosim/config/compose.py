"""Composition of ``conf/`` with Hydra outside the app, the schema's resolvers, and readable errors."""

from __future__ import annotations

import contextlib
import functools
import math
import re
import typing
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

import omegaconf._utils
import yaml
from hydra import compose, initialize_config_dir
from hydra.core.config_store import ConfigStore
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override, ValueType
from hydra.errors import ConfigCompositionException, OverrideParseException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import ConfigAttributeError, ConfigKeyError
from yaml.constructor import SafeConstructor
from yaml.resolver import Resolver

from vafts_cosim.config.schema import Config
from vafts_cosim.config.validate import unknown_key, validate
from vafts_cosim.errors import ConfigError
from vafts_cosim.paths import CONF_DIR, data_root

#: OmegaConf's YAML loader (omegaconf 2.3, ``omegaconf._utils.get_yaml_loader``: PyYAML's pure-Python SafeLoader with
#: YAML 1.2's floats and an error on a duplicate key), which :func:`register` replaces by :func:`libyaml_loader`
OMEGACONF_LOADER = omegaconf._utils.get_yaml_loader


@functools.cache
def libyaml_loader() -> type:
    """OmegaConf's YAML loader over libyaml's C parser: OmegaConf's rules (its float resolver, its duplicate-key
    error) on the events of PyYAML's ``CParser``. The same values from every file, the same places in its errors
    (tests/test_config.py); a tenth of the parsing's CPU, about 0.05 s of each composition (docs/performance.md)."""
    from yaml.cyaml import CParser  # only where PyYAML was built with libyaml (register checks)

    rules = OMEGACONF_LOADER()

    class LibyamlLoader(CParser, rules):  # CParser first: its parsing and composing, the rules' constructing
        def __init__(self, stream: str | bytes | IO[Any]) -> None:
            CParser.__init__(self, stream)
            SafeConstructor.__init__(self)
            Resolver.__init__(self)

    return LibyamlLoader


def register() -> None:
    """Register the schema and the ``${deg:x}``, ``${pi:x}``, ``${project:}`` resolvers, and read YAML (ours and
    Hydra's) with :func:`libyaml_loader` where PyYAML has libyaml (idempotent).

    ``${project:}`` is :func:`vafts_cosim.paths.data_root`: the checkout, or the user cache of an installed wheel."""
    if yaml.__with_libyaml__:  # OmegaConf.load looks the loader up at each call
        omegaconf._utils.get_yaml_loader = libyaml_loader
    ConfigStore.instance().store(name="vafts_schema", node=Config)
    OmegaConf.register_new_resolver("deg", lambda x: math.radians(float(x)), replace=True)
    OmegaConf.register_new_resolver("pi", lambda x: math.pi * float(x), replace=True)
    OmegaConf.register_new_resolver("project", lambda: str(data_root()), replace=True)


register()


def valid_keys(full_key: str) -> list[str]:
    """Schema field names beside ``full_key`` (e.g. ``scenario.q_zero`` -> the ScenarioConfig fields)."""
    node: Any = Config
    for part in re.sub(r"\[\d+\]", ".0", full_key).split(".")[:-1]:
        origin = typing.get_origin(node)
        if origin in (dict, list):  # a graph's components by name, its connections by index
            node = typing.get_args(node)[-1]
            continue
        fields = getattr(node, "__dataclass_fields__", {})
        if part not in fields:
            return []
        node = fields[part].type if isinstance(fields[part].type, type) else _field_type(node, part)
    return sorted(getattr(node, "__dataclass_fields__", {}))


def _field_type(node: type, name: str) -> type:
    # dataclass annotations are strings under `from __future__ import annotations`
    return typing.get_type_hints(node)[name]


#: lines of OmegaConf's and Hydra's messages that say nothing to a user of the command line
_NOISE = re.compile(r"^(full_key:|reference_type=|object_type=|To append to your config use)")


def explain(exc: BaseException) -> str:
    """One line: a composition error with its root cause; close matches and the valid keys for an unknown key."""
    chain: list[BaseException] = []
    node: BaseException | None = exc
    while node is not None:
        chain.append(node)
        node = node.__cause__
    text = "\n".join(dict.fromkeys(str(e) for e in chain))
    unknown = any(isinstance(e, ConfigKeyError | ConfigAttributeError) for e in chain) or "ConfigKeyError" in text
    match = re.search(r"full_key: (\S+)", text) or re.search(r"override '([\w.]+)'", text)
    if unknown and match:
        full_key = re.sub(r"\[(\d+)\]", r".\1", match.group(1))
        keys = valid_keys(full_key)
        if keys:
            prefix = full_key.rpartition(".")[0]
            return unknown_key(full_key, f"{prefix}." if prefix else "", keys, "no such key")
    groups: list[list[str]] = []  # a line, or a heading ending in ':' with the indented lines under it
    for raw in text.splitlines():
        line = raw.strip()
        if not line or _NOISE.match(line):
            continue
        if raw[:1] in ("\t", " ") and groups and groups[-1][0].endswith(":"):
            groups[-1].append(re.sub(r"^provider=[^,]*, path=", "", line))
        else:
            groups.append([line])
    return "; ".join(g[0] if len(g) == 1 else f"{g[0]} {', '.join(g[1:])}" for g in groups)


@contextlib.contextmanager
def _apart_from_app() -> Iterator[None]:
    """Set a running Hydra app's global state aside (and back), so that composing works inside the app too.

    A run of ``vafts-sim`` that builds our FMUs on first use composes their default config inside the app.
    """
    app = GlobalHydra.instance().hydra
    GlobalHydra.instance().clear()
    try:
        yield
    finally:
        GlobalHydra.instance().clear()
        if app is not None:
            GlobalHydra.instance().initialize(app)


def load_config(
    overrides: list[str] | None = None, *, config_dir: Path = CONF_DIR, config_name: str = "config"
) -> DictConfig:
    """Compose ``conf/config.yaml`` (or ``config_name`` in ``config_dir``) with Hydra overrides, outside the
    app's composition (tests, scripts, builds, the app's pre-check), and check it (vafts_cosim.config.validate)."""
    with _apart_from_app(), initialize_config_dir(config_dir=str(config_dir), version_base="1.3"), readable():
        cfg = compose(config_name=config_name, overrides=list(overrides or []))
    return validate(cfg)


@contextlib.contextmanager
def readable() -> Iterator[None]:
    """Hydra's composition errors (a bad key or option, YAML it cannot read, an override it cannot parse) as one
    :class:`~vafts_cosim.errors.ConfigError` line each: :func:`load_config`'s and the app's single run's."""
    try:
        yield
    except ConfigCompositionException as exc:
        raise ConfigError(explain(exc)) from exc
    except yaml.YAMLError as exc:
        raise ConfigError(yaml_problem(exc)) from exc
    except OverrideParseException as exc:
        raise ConfigError(override_problem(exc)) from exc


def yaml_problem(exc: yaml.YAMLError) -> str:
    """One line for a config file YAML cannot read (a syntax error, a duplicate key): the file, line and problem."""
    if not isinstance(exc, yaml.MarkedYAMLError) or exc.problem_mark is None:
        return f"a config file is not valid YAML: {' '.join(str(exc).split())}"
    mark = exc.problem_mark
    context = f"{exc.context}: " if exc.context else ""
    return f"{mark.name}:{mark.line + 1}:{mark.column + 1}: not valid YAML ({context}{exc.problem})"


def override_problem(exc: OverrideParseException) -> str:
    """One line for a command-line override Hydra's grammar cannot parse: the override and the parser's word."""
    first = str(exc).strip().splitlines()[0] if str(exc).strip() else "cannot be parsed"
    return (
        f"override {exc.override!r} cannot be parsed: {first} (quote values with spaces or brackets; "
        "https://hydra.cc/docs/advanced/override_grammar/basic/)"
    )


def _searchpath(overrides: list[str], parsed: list[Override], extra: list[str]) -> list[str]:
    """``overrides`` with ``extra`` search-path entries put before those of a ``hydra.searchpath=`` override."""
    given = next((o for o in parsed if o.get_key_element() == "hydra.searchpath"), None)
    entries = [*extra, *(given.value() if given is not None else [])]
    quoted = ",".join("'" + str(e).replace("'", "\\'") + "'" for e in entries)
    kept = [line for line in overrides if given is None or line != given.input_line]
    return [*kept, f"hydra.searchpath=[{quoted}]"]


def check_overrides(
    overrides: list[str],
    *,
    config_dir: Path = CONF_DIR,
    config_name: str = "config",
    extra_dir: Path | None = None,
    check: Callable[[DictConfig], None] | None = None,
) -> None:
    """Compose each value of the command line once, so a wrong key or value fails before any job starts.

    Sweeps are checked one value at a time beside the fixed overrides, which include Hydra's own
    (``hydra.searchpath``, a launcher); ``extra_dir`` is ``--config-dir``, a search-path entry before
    those of ``hydra.searchpath`` as Hydra puts it. Raises :class:`~vafts_cosim.errors.ConfigError`
    naming the key and its valid keys, values or range. ``check`` sees every composed trial too (the app's
    wiring check, vafts_cosim.graph.spec.check_wiring, a layer above this one).
    """
    try:
        parsed = OverridesParser.create().parse_overrides(overrides)
    except OverrideParseException as exc:
        raise ConfigError(override_problem(exc)) from exc
    fixed = [o.input_line for o in parsed if not o.is_sweep_override()]
    if extra_dir is not None:
        if not extra_dir.is_dir():
            raise ConfigError(f"--config-dir {extra_dir} is not a directory")
        fixed = _searchpath(fixed, parsed, [f"file://{extra_dir.resolve()}"])
    listed = (ValueType.SIMPLE_CHOICE_SWEEP, ValueType.CHOICE_SWEEP, ValueType.RANGE_SWEEP)  # not interval, glob
    trials = [fixed] + [
        [*fixed, f"{o.get_key_element()}={value}"]
        for o in parsed
        if o.value_type in listed and not o.is_hydra_override()
        for value in o.sweep_string_iterator()
    ]
    for trial in trials:
        cfg = load_config(trial, config_dir=config_dir, config_name=config_name)
        if check is not None:
            check(cfg)
