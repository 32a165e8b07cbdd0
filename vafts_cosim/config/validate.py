"""Checks of a composed config against the schema's declarations: ranges, lengths, relations, unused keys.

OmegaConf checks keys, types and enum values while it composes; what it cannot know is each
number's valid range and each vector's length, declared once in :mod:`vafts_cosim.config.schema`
(:func:`~vafts_cosim.config.schema.num`, :data:`~vafts_cosim.config.schema.RELATIONS`), nor a key a
``+key=value`` override added that no code reads. :func:`validate` checks those for every composed
config (``load_config``, the app, the sweep pre-check); :func:`config_table` writes the same
declarations as the reference table of docs/config.md (``python -m vafts_cosim.config.validate --write``).
"""

from __future__ import annotations

import argparse
import dataclasses
import difflib
import typing
from collections.abc import Iterator
from enum import Enum
from pathlib import Path
from types import NoneType, UnionType
from typing import Any

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from vafts_cosim.config.schema import RANGE, RELATIONS, REMOVED_KEYS, Config, Range
from vafts_cosim.errors import ConfigError

DOC = Path(__file__).resolve().parents[2] / "docs" / "config.md"
BEGIN, END = "<!-- BEGIN config table: python -m vafts_cosim.config.validate --write -->", "<!-- END config table -->"


def _optional(tp: Any) -> tuple[Any, bool]:
    """(the type without ``None``, whether ``None`` is allowed)."""
    if isinstance(tp, UnionType) or typing.get_origin(tp) is typing.Union:
        args = [a for a in typing.get_args(tp) if a is not NoneType]
        return args[0], len(args) < len(typing.get_args(tp))
    return tp, False


def _fields(schema: type) -> Iterator[tuple[dataclasses.Field, Any, bool]]:
    """(field, type without None, nullable) of a schema dataclass."""
    hints = typing.get_type_hints(schema)
    for f in dataclasses.fields(schema):
        tp, nullable = _optional(hints[f.name])
        yield f, tp, nullable


def _nested(tp: Any) -> tuple[str, type] | None:
    """``("dict" | "list", dataclass)`` for a mapping or list of schema dataclasses, else None."""
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin in (dict, list) and args and dataclasses.is_dataclass(args[-1]):
        return ("dict" if origin is dict else "list"), args[-1]
    return None


def _fmt(value: Any) -> str:
    """A value as the messages show it (lists as plain Python lists)."""
    return repr(_plain(value))


def _plain(value: Any) -> Any:
    """A config value as plain Python (lists for list nodes)."""
    return OmegaConf.to_object(value) if OmegaConf.is_config(value) else value


def _range_problem(key: str, value: Any, rng: Range) -> str | None:
    """Why ``value`` is not in ``rng`` (its interval, length, non-zero), or None when it is."""
    values = list(value) if OmegaConf.is_list(value) or isinstance(value, list) else None
    xs = values if values is not None else [value]
    numbers = all(isinstance(x, int | float) and not isinstance(x, bool) for x in xs)
    ok = (
        numbers
        and (rng.length is None or (values is not None and len(values) == rng.length))
        and all(rng.contains(float(x)) for x in xs)
        and not (rng.nonzero and all(x == 0 for x in xs))
    )
    if ok:
        return None
    what = "must be in" if rng.length is None and not rng.nonzero else "must have"
    why = f" ({rng.why})" if rng.why else ""
    return f"{key} = {_fmt(value)}: {what} {rng.text()}{why}"


def unknown_key(key: str, prefix: str, valid: list[str], what: str) -> str:
    """An unknown key (``what``: why it is one), with the close matches among the valid keys beside it, or what
    became of a key an earlier version had."""
    if key in REMOVED_KEYS:
        return f"{key}: {REMOVED_KEYS[key]}"
    leaf = key.rpartition(".")[2]
    close = difflib.get_close_matches(leaf, valid, n=3, cutoff=0.6)
    hint = f"; did you mean {' or '.join(prefix + c for c in close)}?" if close else ""
    return f"unknown key {key} ({what}{hint}); valid keys at {prefix[:-1] or '<root>'}: {', '.join(valid)}"


#: the root key of Hydra's own config, in a config composed for a run (``return_hydra_config``)
HYDRA_NODE = "hydra"


def _walk(node: DictConfig, schema: type, prefix: str, out: list[str]) -> None:
    """Append the problems of ``node`` (a config of dataclass ``schema`` at ``prefix``) to ``out``."""
    fields = list(_fields(schema))
    valid = sorted(f.name for f, _, _ in fields)
    known = {*valid, *(() if prefix else (HYDRA_NODE,))}  # Hydra's node of a config composed for a run: Hydra's
    out.extend(unknown_key(f"{prefix}{k}", prefix, valid, "no code reads it") for k in node if k not in known)
    for f, tp, _ in fields:
        key = f"{prefix}{f.name}"
        value = node.get(f.name)
        nested = _nested(tp)
        if value is None:
            continue
        if dataclasses.is_dataclass(tp):
            _walk(value, tp, f"{key}.", out)
        elif nested is not None:
            items = value.items() if nested[0] == "dict" else enumerate(value)
            for name, item in items:
                _walk(item, nested[1], f"{key}.{name}.", out)
        elif RANGE in f.metadata:
            problem = _range_problem(key, value, f.metadata[RANGE])
            if problem and OmegaConf.is_interpolation(node, f.name):
                problem += f" (set by {OmegaConf.to_container(node, resolve=False)[f.name]})"
            if problem:
                out.append(problem)


def problems(cfg: DictConfig) -> list[str]:
    """Every range, length, relation and unused-key problem of ``cfg``, as messages naming the key."""
    out: list[str] = []
    _walk(cfg, Config, "", out)
    bad = {p.partition(" ")[0] for p in out}
    for r in RELATIONS:
        if r.smaller in bad or r.larger in bad:
            continue
        a, b = (_plain(OmegaConf.select(cfg, key)) for key in (r.smaller, r.larger))
        if a is not None and b is not None and not r.holds(a, b):
            out.append(f"{r.smaller} = {a!r} must be {r.sign} {r.larger} = {b!r} ({r.why})")
    return out


def validate(cfg: DictConfig) -> DictConfig:
    """``cfg`` if every declared range, length and relation holds and no key is unused; else one ConfigError."""
    try:
        found = problems(cfg)
    except OmegaConfBaseException as exc:  # an interpolation that does not resolve
        raise ConfigError(" ".join(str(exc).split())) from exc
    if found:
        raise ConfigError("; ".join(found))
    return cfg


def _kind(tp: Any, nullable: bool) -> str:
    """The type of a key as docs/config.md names it."""
    if isinstance(tp, type) and issubclass(tp, Enum):
        text = "one of " + ", ".join(f"`{m}`" for m in tp.__members__)
    elif typing.get_origin(tp) is list:
        text = "list of " + {float: "numbers", int: "integers", str: "texts"}.get(typing.get_args(tp)[0], "values")
    elif typing.get_origin(tp) is dict:
        text = "mapping of names to values"
    else:
        text = {float: "number", int: "integer", bool: "`true`, `false`", str: "text"}.get(tp, str(tp))
    return text + (" or `null`" if nullable else "")


def _rows(schema: type, prefix: str) -> Iterator[tuple[str, str, str, str]]:
    """(key, type, valid values, why) of every leaf key of ``schema``, in declaration order."""
    for f, tp, nullable in _fields(schema):
        key = f"{prefix}{f.name}"
        nested = _nested(tp)
        if dataclasses.is_dataclass(tp):
            yield from _rows(tp, f"{key}.")
        elif nested is not None:
            yield from _rows(nested[1], f"{key}.<{'name' if nested[0] == 'dict' else 'i'}>.")
        else:
            rng: Range | None = f.metadata.get(RANGE)
            yield key, _kind(tp, nullable), rng.text() if rng else "", rng.why if rng else ""


def config_table() -> str:
    """The Markdown reference table of every key, then the relations: derived from the schema alone."""
    lines = ["| key | type | valid | why |", "|---|---|---|---|"]
    for key, kind, valid, why in _rows(Config, ""):
        lines.append(f"| `{key}` | {kind} | {valid} | {why} |")
    lines += ["", "| relation | why |", "|---|---|"]
    lines += [f"| `{r.smaller}` {r.sign} `{r.larger}` | {r.why} |" for r in RELATIONS]
    return "\n".join(lines)


def _span(text: str) -> tuple[int, int]:
    """Start and end of the generated part of docs/config.md's text (between its BEGIN and END markers)."""
    return text.index(BEGIN) + len(BEGIN), text.index(END)


def documented(text: str) -> str:
    """The generated part of docs/config.md's text."""
    start, end = _span(text)
    return text[start:end].strip("\n")


def main(argv: list[str] | None = None) -> None:
    """Print the table, or with ``--write`` put it into docs/config.md between the markers."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help=f"update {DOC}")
    if not parser.parse_args(argv).write:
        print(config_table())
        return
    text = DOC.read_text()
    start, end = _span(text)
    DOC.write_text(f"{text[:start]}\n{config_table()}\n{text[end:]}")


if __name__ == "__main__":
    main()
