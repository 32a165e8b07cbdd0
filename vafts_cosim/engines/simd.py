"""C kernels over W lanes from CasADi SX functions: one instruction list, scalar or GCC vector types.

The ensemble (vafts_cosim.engines.ensemble) runs many lanes of one composed graph. Instead of
CasADi's C, whose boolean selects and libm calls gcc will not vectorize (docs/ensemble.md), the
kernel is emitted here from the SX function's own instruction list: one local per work slot, one
statement per instruction, every operation a function of ``c/lane_ops.h`` on the lane type ``V``.
At W = 1 ``V`` is ``double`` and every operation is the one CasADi's generated C performs (the
same libm calls, the same order), so a lane gives the fused loop's numbers bit for bit; at W = 4
(AVX2) or 8 (AVX-512) ``V`` is a GCC vector type, the selects are bit masks and sin, cos, exp,
pow, tanh, log and atan2 are glibc's libmvec variants, or under ``sim.math=sleef`` SLEEF's finz
functions at every width, which give the same bits in every lane (vafts_cosim.codegen.mathlib).
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import casadi as ca

from vafts_cosim.codegen.mathlib import cpu_flags
from vafts_cosim.errors import ConfigError

C_DIR = Path(__file__).resolve().parent / "c"
#: lane widths the kernels are built for, by the CPU feature they need (``None``: any x86-64 or other CPU)
WIDTHS = {8: "avx512f", 4: "avx2", 1: None}
#: compiler flags per width: FMA contraction off, so that a vector lane rounds as a scalar one (the remaining
#: differences are libmvec's, a few ulp, and none under sim.math=sleef); -O3 buys about 4 % on the vector kernels,
#: changing no rounding
WIDTH_FLAGS = {
    8: ("-O3", "-mavx512f", "-ffp-contract=off", "-Wl,--no-as-needed", "-lmvec"),
    4: ("-O3", "-mavx2", "-ffp-contract=off", "-Wl,--no-as-needed", "-lmvec"),
    1: ("-ffp-contract=off",),
}

#: CasADi op code -> the call of c/lane_ops.h (arguments in instruction order)
_UNARY = {
    "OP_NEG": "NEG",
    "OP_TWICE": "TWICE",
    "OP_SQ": "SQ",
    "OP_FABS": "FABS",
    "OP_SIGN": "SIGN",
    "OP_NOT": "NOT",
    "OP_SIN": "SIN",
    "OP_COS": "COS",
    "OP_EXP": "EXP",
    "OP_LOG": "LOG",
    "OP_TANH": "TANH",
    "OP_SQRT": "SQRT",
    "OP_FLOOR": "FLOOR",
    "OP_CEIL": "CEIL",
    "OP_ASSIGN": "",
}
_BINARY = {
    "OP_ADD": "ADD",
    "OP_SUB": "SUB",
    "OP_MUL": "MUL",
    "OP_DIV": "DIV",
    "OP_POW": "POW",
    "OP_CONSTPOW": "POW",
    "OP_FMAX": "FMAX",
    "OP_FMIN": "FMIN",
    "OP_LT": "LT",
    "OP_LE": "LE",
    "OP_EQ": "EQ",
    "OP_NE": "NE",
    "OP_AND": "AND",
    "OP_OR": "OR",
    "OP_IF_ELSE_ZERO": "IFZ",
    "OP_ATAN2": "ATAN2",
}


@functools.cache
def _op_names() -> dict[int, str]:
    return {getattr(ca, n): n for n in dir(ca) if n.startswith("OP_")}


def constant(value: float) -> str:
    """A C literal of ``value``, exact (hexadecimal), broadcast to the lane type by ``C()``."""
    if math.isnan(value):
        return "C(NAN)"
    if math.isinf(value):
        return "C(INFINITY)" if value > 0 else "C(-INFINITY)"
    return f"C({value.hex()})"


def kernel(f: ca.Function, name: str) -> str:
    """``static inline void name(const V *i0, ..., V *o0, ...)``: ``f`` on one vector of lanes per element.

    Every input and output is an array of ``V`` (element j of every lane of a block at ``[j]``); the
    body is ``f``'s instruction list in order, so the operations are those of CasADi's own C.
    """
    if not f.is_a("SXFunction"):
        raise TypeError(f"{f.name()} is not an SX function")
    names = _op_names()
    n_w = f.sz_w()
    lines = [f"  V {', '.join(f'a{i}' for i in range(n_w))};"] if n_w else []
    for k in range(f.n_instructions()):
        op = names[f.instruction_id(k)]
        ins, outs = f.instruction_input(k), f.instruction_output(k)
        if op == "OP_INPUT":
            lines.append(f"  a{outs[0]} = i{ins[0]}[{ins[1]}];")
        elif op == "OP_OUTPUT":
            lines.append(f"  o{outs[0]}[{outs[1]}] = a{ins[0]};")
        elif op == "OP_CONST":
            lines.append(f"  a{outs[0]} = {constant(float(f.instruction_constant(k)))};")
        elif op in _UNARY:
            lines.append(f"  a{outs[0]} = {_UNARY[op]}(a{ins[0]});")
        elif op in _BINARY:
            lines.append(f"  a{outs[0]} = {_BINARY[op]}(a{ins[0]}, a{ins[1]});")
        else:
            raise ConfigError(f"the ensemble has no lane kernel for CasADi operation {op} (in {f.name()})")
    args = [f"const VU *restrict i{i}" for i in range(f.n_in())] + [f"VU *restrict o{i}" for i in range(f.n_out())]
    unused = [f"  (void)i{i};" for i in range(f.n_in()) if f.nnz_in(i) == 0]
    body = "\n".join(unused + lines)
    return f"static inline void {name}({', '.join(args)}) {{\n{body}\n}}\n"


def libmvec_available() -> bool:
    """glibc's vector math library can be loaded (x86-64 glibc >= 2.22; tanh and atan2 need 2.35)."""
    import ctypes

    try:
        ctypes.CDLL("libmvec.so.1")
    except OSError:
        return False
    return True


@functools.cache
def usable_widths() -> tuple[int, ...]:
    """The lane widths this machine runs, widest first."""
    flags = cpu_flags()
    return tuple(w for w, need in WIDTHS.items() if need is None or (need in flags and libmvec_available()))


def choose_width(request: str | int) -> int:
    """The lane width: ``auto`` picks the widest this CPU runs (AVX-512 8, AVX2 4, else 1); a number is checked."""
    usable = usable_widths()
    if str(request) == "auto":
        return max(usable)
    try:
        width = int(request)
    except ValueError:
        width = -1
    if width not in WIDTHS:
        raise ConfigError(f"ensemble.width must be auto, 8, 4 or 1, got {request!r}")
    if width not in usable:
        raise ConfigError(
            f"ensemble.width={width} needs the CPU feature {WIDTHS[width]} and glibc's libmvec; this machine runs "
            f"{', '.join(map(str, sorted(usable, reverse=True)))}"
        )
    return width


def width_label(width: int) -> str:
    """``8 lanes (AVX-512)`` for messages."""
    return {8: "8 lanes (AVX-512)", 4: "4 lanes (AVX2)", 1: "1 lane (scalar)"}[width]
