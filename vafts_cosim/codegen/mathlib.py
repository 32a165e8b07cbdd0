"""``sim.math``: which elementary functions (sin, cos, exp, log, tanh, pow, atan2) compiled C calls.

``libm`` (the default): the platform's libm in scalar code, glibc's libmvec in the ensemble's vector lanes;
they differ by a few ulp per call. ``sleef``: SLEEF's deterministic ``finz`` functions (FMA family) at every
width, which give the same bits in every lane width and on every x86-64 CPU with FMA (docs/ensemble.md,
"SIMD agreement"). The scalar mapping is ``c/sleef_libm.h``, included first in every generated C file of
native blocks (engine=native's fused loop, engine=master's block libraries, the ensemble's kernels).
"""

from __future__ import annotations

import ctypes
import functools
import shutil
import subprocess
from pathlib import Path
from typing import Any

from omegaconf import OmegaConf

from vafts_cosim.errors import ConfigError

#: the values of ``sim.math``
MATHS = ("libm", "sleef")
#: the header mapping libm's names to SLEEF's scalar finz functions
SLEEF_LIBM = Path(__file__).resolve().parent / "c" / "sleef_libm.h"
#: how to install SLEEF (header, pkg-config entry and library)
INSTALL = "apt-get install libsleef-dev (Debian/Ubuntu; the repo's `make install` does it)"


def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (``/proc/cpuinfo``; empty where there is none)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        if line.startswith("flags"):
            return frozenset(line.partition(":")[2].split())
    return frozenset()


@functools.cache
def sleef_flags() -> tuple[str, ...]:
    """The compiler and linker flags of SLEEF (``pkg-config sleef``), checked: the pkg-config entry (libsleef-dev's,
    beside the header), the loadable library and an FMA CPU.

    Raises :class:`~vafts_cosim.errors.ConfigError` with one line naming what is missing."""
    pkg = shutil.which("pkg-config")
    proc = subprocess.run([pkg, "--cflags", "--libs", "sleef"], capture_output=True, text=True) if pkg else None
    if proc is None or proc.returncode != 0:
        raise ConfigError(f"sim.math=sleef: SLEEF is not installed (no pkg-config entry 'sleef'); {INSTALL}")
    try:
        ctypes.CDLL("libsleef.so.3")
    except OSError:
        raise ConfigError(f"sim.math=sleef: SLEEF's library libsleef.so.3 cannot be loaded; {INSTALL}") from None
    if "fma" not in cpu_flags():
        raise ConfigError("sim.math=sleef needs a CPU with FMA (SLEEF's finz functions); this CPU has none")
    return ("-Wl,--no-as-needed", *proc.stdout.split())


def check_math(math: str) -> None:
    """``math`` is a value of :data:`MATHS` whose library this machine has."""
    if math not in MATHS:
        raise ConfigError(f"sim.math must be one of {', '.join(MATHS)}, got {math!r}")
    if math == "sleef":
        sleef_flags()


def with_math(sources: dict[str, str], math: str) -> tuple[dict[str, str], tuple[str, ...]]:
    """``sources`` and the extra compiler flags that make their ``.c`` files call ``math``'s functions.

    ``libm``: unchanged, no flags (the cache keys, hence every library, as before the key existed); ``sleef``:
    :data:`SLEEF_LIBM` beside them and included first in each ``.c`` file, SLEEF's flags and ``VAFTS_SLEEF``
    (which engines/c/lane_ops.h reads)."""
    check_math(math)
    if math == "libm":
        return sources, ()
    out = {k: f'#include "{SLEEF_LIBM.name}"\n{v}' if k.endswith(".c") else v for k, v in sources.items()}
    flags = ("-DVAFTS_SLEEF=1", "-Werror=implicit-function-declaration", *sleef_flags())
    return {**out, SLEEF_LIBM.name: SLEEF_LIBM.read_text()}, flags


def math_of(cfg: Any) -> str:
    """``cfg.sim.math`` as a string (``libm`` for a config without the key)."""
    value = OmegaConf.select(cfg, "sim.math", default="libm")
    return str(getattr(value, "name", value))
