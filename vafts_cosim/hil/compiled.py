"""The compiled real-time pieces of the link (``c/rtlink.c``): built and cached like the generated C, bound by ctypes.

``rtlink.c`` takes its packet layout from :func:`vafts_cosim.hil.protocol.c_header`, so the Python and
C sides of the protocol are one declaration. The ctypes mirror :class:`Link` of the C struct
``vafts_link`` is checked against the library's ``sizeof`` when it loads.
"""

from __future__ import annotations

import ctypes
import functools
from pathlib import Path

from vafts_cosim.codegen import compile_c
from vafts_cosim.hil.protocol import REJECT_REASONS, c_header

C_DIR = Path(__file__).with_name("c")
#: latency histogram bins of 1 us; the last one holds every larger round trip (VAFTS_HIST_BINS)
HIST_BINS = 20001
#: ``vafts_link_step`` status when no valid state arrived for the timeout (VAFTS_LINK_LOST)
LINK_LOST = 1
#: why a link's step failed (the Python step and the compiled core's, master/c/core.c LINK_*): a torque
#: command that is not finite, the device's watchdog or fault flag, no valid state for link.timeout
LINK_DIVERGED, LINK_WATCHDOG, LINK_FAULT, LINK_TIMEOUT = 1, 2, 3, 4

_d3 = ctypes.c_double * 3


class State(ctypes.Structure):
    """``vafts_state``: a received state."""

    _fields_ = (
        ("q", _d3),
        ("qd", _d3),
        ("force", _d3),
        ("time", ctypes.c_double),
        ("nonce", ctypes.c_uint64),
        ("session", ctypes.c_uint32),
        ("sequence", ctypes.c_uint32),
        ("echo", ctypes.c_uint32),
        ("flags", ctypes.c_uint32),
    )


class Link(ctypes.Structure):
    """``vafts_link``: one host link (rtlink.h documents every field)."""

    _fields_ = (
        ("fd", ctypes.c_int32),
        ("session", ctypes.c_uint32),
        ("nonce", ctypes.c_uint64),
        ("sequence", ctypes.c_uint32),
        ("last_state", ctypes.c_uint32),
        ("spin_ns", ctypes.c_int64),
        ("timeout_ns", ctypes.c_int64),
        ("slot0_ns", ctypes.c_int64),
        ("last_valid_ns", ctypes.c_int64),
        ("newest", State),
        ("states", ctypes.c_uint64),
        ("steps", ctypes.c_uint64),
        ("misses", ctypes.c_uint64),
        ("slips", ctypes.c_uint64),
        ("held", ctypes.c_uint64),
        ("unreachable", ctypes.c_uint64),
        ("missed", ctypes.c_uint64),
        ("rejected", ctypes.c_uint64 * len(REJECT_REASONS)),
        ("latency_max", ctypes.c_double),
        ("slack_min", ctypes.c_double),
        ("histogram", ctypes.c_uint32 * HIST_BINS),
    )


class StepResult(ctypes.Structure):
    """``vafts_step_result``: what one step did."""

    _fields_ = (
        ("latency", ctypes.c_double),
        ("slack", ctypes.c_double),
        ("lateness", ctypes.c_double),
        ("miss", ctypes.c_int32),
        ("slip", ctypes.c_int32),
        ("fresh", ctypes.c_int32),
        ("status", ctypes.c_int32),
    )


def sources() -> dict[str, str]:
    """The translation unit, its header and the generated protocol header."""
    return {
        "rtlink.c": (C_DIR / "rtlink.c").read_text(),
        "rtlink.h": (C_DIR / "rtlink.h").read_text(),
        "vafts_link_protocol.h": c_header(),
    }


@functools.cache
def library() -> ctypes.CDLL:
    """``librtlink.so`` (compiled on first use, cached by source hash), with its function signatures."""
    path, _ = compile_c(sources(), "rtlink")
    lib = ctypes.CDLL(str(path))  # CDLL releases the GIL for the duration of each call
    lib.vafts_link_step.argtypes = (
        ctypes.POINTER(Link),
        ctypes.c_double,
        ctypes.c_double,
        ctypes.c_uint32,
        ctypes.POINTER(ctypes.c_double),
        ctypes.c_double,
        ctypes.POINTER(StepResult),
    )
    lib.vafts_link_step.restype = ctypes.c_int32
    lib.vafts_state_check.argtypes = (ctypes.POINTER(Link), ctypes.c_char_p, ctypes.c_size_t)
    lib.vafts_state_check.restype = ctypes.c_int32
    lib.vafts_command_encode.argtypes = (
        ctypes.c_char_p,
        ctypes.c_uint32,
        ctypes.c_uint32,
        ctypes.c_uint64,
        ctypes.c_uint32,
        ctypes.c_double,
        ctypes.POINTER(ctypes.c_double),
    )
    lib.vafts_command_encode.restype = ctypes.c_size_t
    lib.vafts_wait.argtypes = (ctypes.c_int32, ctypes.c_int64, ctypes.c_int64)
    lib.vafts_wait.restype = ctypes.c_int32
    lib.vafts_link_size.restype = ctypes.c_size_t
    if lib.vafts_link_size() != ctypes.sizeof(Link):
        raise RuntimeError(f"{path}: sizeof(vafts_link) {lib.vafts_link_size()} != ctypes mirror {ctypes.sizeof(Link)}")
    return lib
