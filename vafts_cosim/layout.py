"""Named, fixed layouts of flat parameter/state/output vectors.

Generated C code and FMUs see flat double arrays; a :class:`Layout` is the single place that
names each slice, so the CasADi functions, the FMU variables and the logs agree by construction.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np


@dataclass(frozen=True)
class Field:
    """One named slice of a flat vector."""

    name: str
    size: int = 1
    unit: str = ""
    description: str = ""


@dataclass(frozen=True)
class Layout:
    """An ordered tuple of fields; offsets follow from the order."""

    fields: tuple[Field, ...]

    @property
    def size(self) -> int:
        return sum(f.size for f in self.fields)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(f.name for f in self.fields)

    @cached_property
    def _slices(self) -> dict[str, tuple[Field, slice]]:
        out, start = {}, 0
        for f in self.fields:
            out[f.name] = (f, slice(start, start + f.size))
            start += f.size
        return out

    def _entry(self, name: str) -> tuple[Field, slice]:
        try:
            return self._slices[name]
        except KeyError:
            raise KeyError(f"unknown field {name!r}; valid fields: {', '.join(self.names)}") from None

    def field(self, name: str) -> Field:
        return self._entry(name)[0]

    def slice(self, name: str) -> slice:
        return self._entry(name)[1]

    def split(self, vec: ca.SX | ca.MX | np.ndarray) -> dict[str, ca.SX | ca.MX | np.ndarray]:
        """Views of ``vec`` by field name (symbolic or numeric)."""
        return {f.name: vec[self.slice(f.name)] for f in self.fields}

    def pack(self, values: Mapping[str, float | Sequence[float]]) -> np.ndarray:
        """Flat vector from a name -> value mapping; every field must be given with its size."""
        unknown = set(values) - set(self.names)
        if unknown:
            raise KeyError(f"unknown fields {sorted(unknown)}; valid fields: {', '.join(self.names)}")
        out = np.empty(self.size)
        for f in self.fields:
            if f.name not in values:
                raise KeyError(f"missing field {f.name!r} ({f.description or f.unit})")
            v = np.atleast_1d(np.asarray(values[f.name], dtype=float)).ravel()
            if v.size == 1 and f.size > 1:
                v = np.full(f.size, v[0])
            if v.size != f.size:
                raise ValueError(f"field {f.name!r} needs {f.size} values, got {v.size}")
            out[self.slice(f.name)] = v
        return out

    def unpack(self, vec: np.ndarray) -> dict[str, np.ndarray]:
        """Inverse of :meth:`pack`, for numeric vectors (or arrays with fields along axis -1)."""
        return {f.name: np.asarray(vec)[..., self.slice(f.name)] for f in self.fields}

    def scalar_names(self) -> list[tuple[str, Field, int]]:
        """``(name, field, index)`` per scalar element: ``k[1]`` .. ``k[10]``, or ``alpha``."""
        out = []
        for f in self.fields:
            for i in range(f.size):
                out.append((f"{f.name}[{i + 1}]" if f.size > 1 else f.name, f, i))
        return out

    def symbol(self, name: str) -> ca.SX:
        return ca.SX.sym(name, self.size)

    def __add__(self, other: Layout) -> Layout:
        """This layout's fields, then ``other``'s (a block's inputs by group; its p: parameters, then settings)."""
        return Layout(self.fields + other.fields)

    def prefixed(self, prefix: str) -> tuple[Field, ...]:
        """The fields renamed ``prefix + name``, for embedding this layout in a larger one."""
        return tuple(Field(prefix + f.name, f.size, f.unit, f.description) for f in self.fields)
