"""Generate C for CasADi functions, compile it with the system C compiler, load it back.

The cache key is the SHA-256 of the generated C text and the compiler command, so an unchanged
model never recompiles and any change to a model, option or flag does.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from vafts_cosim.codegen.mathlib import with_math
from vafts_cosim.paths import data_root

#: -fno-math-errno and -fno-semantic-interposition change no result (libm returns the same values, no errno
#: is set; the generated helpers are called directly instead of through the PLT) and make the generated
#: loops faster (docs/performance.md, "Fixed-time experiment")
CFLAGS = ("-O2", "-fno-math-errno", "-fno-semantic-interposition", "-fPIC", "-shared", "-std=c99")
c_double_p = ctypes.POINTER(ctypes.c_double)


def build_dir() -> Path:
    """Root of the build cache: ``$VAFTS_BUILD_DIR``, else ``build/`` of the data root (checkout or user cache)."""
    env = os.environ.get("VAFTS_BUILD_DIR")
    return Path(env) if env else data_root() / "build"


def generate_c(functions: list[ca.Function], name: str, with_header: bool = True) -> dict[str, str]:
    """C source (and header) text of ``functions`` in one translation unit named ``name``."""
    gen = ca.CodeGenerator(
        f"{name}.c", {"with_header": with_header, "casadi_real": "double", "casadi_int": "long long int"}
    )
    for f in functions:
        gen.add(f)
    with tempfile.TemporaryDirectory() as tmp:
        gen.generate(tmp + os.sep)
        out = {f"{name}.c": Path(tmp, f"{name}.c").read_text()}
        if with_header:
            out[f"{name}.h"] = Path(tmp, f"{name}.h").read_text()
    return out


@dataclass(frozen=True)
class CompiledLibrary:
    """A compiled shared library of generated functions, with its sources and hash."""

    path: Path
    source_dir: Path
    digest: str
    names: tuple[str, ...]

    def load(self, name: str) -> ca.Function:
        """The compiled function ``name`` as a CasADi external."""
        if name not in self.names:
            raise KeyError(f"{name!r} not in {self.path.name}; it holds {', '.join(self.names)}")
        return ca.external(name, str(self.path))


def compile_c(
    sources: dict[str, str],
    name: str,
    flags: tuple[str, ...] = (),
    cache: Path | None = None,
    math: str = "libm",
) -> tuple[Path, str]:
    """Compile C ``sources`` (file name -> text; the ``.c`` files are compiled) into a cached shared library whose
    elementary functions are ``math``'s (sim.math, :func:`~vafts_cosim.codegen.mathlib.with_math`).

    The cache key is the SHA-256 of the sources, the compiler and every flag; returns the library's
    path and that digest.
    """
    sources, math_flags = with_math(sources, math)
    cc = shutil.which(os.environ.get("CC", "cc")) or "cc"
    args = (*CFLAGS, *flags, *math_flags)
    key = "\0".join([*(f"{k}\0{v}" for k, v in sorted(sources.items())), cc, *args])
    digest = hashlib.sha256(key.encode()).hexdigest()
    out = (cache or build_dir() / "codegen") / f"{name}-{digest[:16]}"
    lib = out / f"lib{name}.so"
    if not lib.exists():
        out.mkdir(parents=True, exist_ok=True)
        for fname, text in sources.items():  # atomically: a parallel first build reads whole files only
            part = out / f"{fname}.{os.getpid()}.tmp"
            part.write_text(text)
            part.replace(out / fname)
        tmp = out / f"lib{name}.so.{os.getpid()}.tmp"
        c_files = [str(out / f) for f in sources if f.endswith(".c")]
        proc = subprocess.run([cc, *args, *c_files, "-o", str(tmp), "-lm"], capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"compiling {', '.join(c_files)} failed:\n{proc.stderr}")
        tmp.replace(lib)  # atomic: parallel runs never load a half-written library
    return lib, digest


def compile_functions(
    functions: list[ca.Function], name: str, cache: Path | None = None, math: str = "libm"
) -> CompiledLibrary:
    """Generate, compile (unless cached) and return the library holding ``functions``, calling ``math``'s
    elementary functions (sim.math)."""
    lib, digest = compile_c(generate_c(functions, name), name, cache=cache, math=math)
    return CompiledLibrary(path=lib, source_dir=lib.parent, digest=digest, names=tuple(f.name() for f in functions))


def work_arrays(f: ca.Function) -> tuple[ctypes.Array, ...]:
    """The ``arg``, ``res``, ``iw`` and ``w`` work arrays a C loop passes to the generated code of ``f``."""
    return (
        (c_double_p * max(f.sz_arg(), 4))(),
        (c_double_p * max(f.sz_res(), 3))(),
        (ctypes.c_longlong * max(f.sz_iw(), 1))(),
        (ctypes.c_double * max(f.sz_w(), 1))(),
    )


class BufferedFunction:
    """A compiled CasADi function bound to NumPy argument and result buffers, evaluated in place."""

    def __init__(self, f: ca.Function) -> None:
        self.args = [np.zeros(f.nnz_in(i)) for i in range(f.n_in())]
        self.res = [np.zeros(f.nnz_out(i)) for i in range(f.n_out())]
        self._buffer, self._eval = f.buffer()
        for i, a in enumerate(self.args):
            self._buffer.set_arg(i, memoryview(a))
        for i, r in enumerate(self.res):
            self._buffer.set_res(i, memoryview(r))

    def __call__(self) -> None:
        self._eval()
