"""Build the plant, controller and wall co-simulation FMUs (FMI 2.0 and FMI 3.0) from the CasADi-generated C.

Each FMU holds modelDescription.xml, binaries/<platform>/<id>.so and sources/ with every file needed
to rebuild it elsewhere (API wrapper, core, model hooks, CasADi C, generated header, FMI headers;
FMI 3.0 adds sources/buildDescription.xml). The FMI 2.0 and FMI 3.0 FMUs of a model share the core
and the hooks; only the wrapper (vafts_fmi2.c, vafts_fmi3.c) and the descriptions differ. The SHA-256
of all those inputs plus the compiler and its flags is the FMU's GUID (instantiation token), is named
in ``generationTool`` and is written to resources/build_hash.txt; an FMU whose recorded hash matches
is not rebuilt.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import os
import shutil
import subprocess
import tempfile
import uuid
from dataclasses import dataclass
from pathlib import Path

import fmpy

from vafts_cosim import __version__
from vafts_cosim.codegen.compile import CFLAGS, build_dir, generate_c
from vafts_cosim.fmu.archive import read_member, write_zip
from vafts_cosim.fmu.model_description import build_description, model_description, model_header
from vafts_cosim.fmu.spec import FmuSpec, fmu_specs
from vafts_cosim.paths import fmu_dir

#: codegen flags, plus hidden visibility so that only the fmi2*/fmi3* functions are exported
FMU_CFLAGS = (*CFLAGS, "-fvisibility=hidden")
C_DIR = Path(__file__).resolve().parent / "c"
HASH_FILE = "resources/build_hash.txt"
GUID_PLACEHOLDER = "{00000000-0000-0000-0000-000000000000}"


@dataclass(frozen=True)
class FmiVersion:
    """What differs between the FMI 2.0 and FMI 3.0 FMUs of one model."""

    version: str
    wrapper: str
    headers: tuple[str, ...]
    #: the binaries/ folder of this platform (FMI 2.0 ``linux64``, FMI 3.0 ``x86_64-linux``)
    platform: str
    #: where in the output directory these FMUs go
    subdir: str


FMI2 = FmiVersion(
    "2.0", "vafts_fmi2.c", ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"), fmpy.platform, ""
)
FMI3 = FmiVersion(
    "3.0",
    "vafts_fmi3.c",
    ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"),
    fmpy.platform_tuple,
    "fmi3",
)
VERSIONS = {"2.0": FMI2, "3.0": FMI3}
CORE_FILES = ("vafts_fmu.h", "vafts_log.h", "vafts_core.c")


@functools.cache
def compiler() -> tuple[str, str]:
    """Path and version line of the C compiler (``$CC`` or cc), both part of the build hash."""
    cc = shutil.which(os.environ.get("CC", "cc")) or "cc"
    version = subprocess.run([cc, "--version"], capture_output=True, text=True, check=True).stdout.splitlines()[0]
    return cc, version


def sources(spec: FmuSpec, guid: str, fmi: FmiVersion = FMI2) -> dict[str, str]:
    """File name -> text of everything in the FMU's sources/ directory."""
    out = {name: (C_DIR / name).read_text() for name in (*CORE_FILES, fmi.wrapper, spec.hooks)}
    out |= {name: (Path(fmpy.__file__).parent / "c-code" / name).read_text() for name in fmi.headers}
    out |= generate_c(list(spec.functions), spec.casadi_name)
    out["vafts_model.h"] = model_header(spec, guid)
    if fmi is FMI3:
        out["buildDescription.xml"] = build_description(spec, compiled_files(spec, fmi))
    return out


def compiled_files(spec: FmuSpec, fmi: FmiVersion = FMI2) -> list[str]:
    """The C files to compile, in <SourceFiles> (FMI 3.0: buildDescription.xml) order."""
    return [fmi.wrapper, "vafts_core.c", spec.hooks, f"{spec.casadi_name}.c"]


def generation_tool(digest: str) -> str:
    return f"vafts-cosim {__version__} (vafts_cosim.fmu.build, inputs sha256 {digest})"


def _description(spec: FmuSpec, guid: str, digest: str, fmi: FmiVersion) -> str:
    return model_description(spec, guid, generation_tool(digest), compiled_files(spec, fmi), fmi.version)


def input_digest(spec: FmuSpec, fmi: FmiVersion = FMI2) -> str:
    """SHA-256 over sources, modelDescription (GUID-independent parts), compiler and flags."""
    files = sources(spec, GUID_PLACEHOLDER, fmi)
    md = _description(spec, GUID_PLACEHOLDER, "", fmi)
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(f"{name}\0{files[name]}\0".encode())
    h.update(f"modelDescription.xml\0{md}\0{chr(0).join(compiler())}\0{' '.join(FMU_CFLAGS)}".encode())
    return h.hexdigest()


def recorded_digest(fmu: Path) -> str | None:
    """The input hash recorded in an existing FMU, or None if there is no readable one."""
    text = read_member(fmu, HASH_FILE)
    return text.split()[1] if text and text.startswith("sha256 ") else None


def _stage(spec: FmuSpec, digest: str, tree: Path, fmi: FmiVersion) -> None:
    """Write and compile the unzipped FMU tree of ``spec`` into ``tree``."""
    guid = "{" + str(uuid.UUID(digest[:32])) + "}"
    files = sources(spec, guid, fmi)
    src = tree / "sources"
    src.mkdir(parents=True)
    for name, text in files.items():
        (src / name).write_text(text)
    (tree / "modelDescription.xml").write_text(_description(spec, guid, digest, fmi))
    cc, version = compiler()
    (tree / "resources").mkdir()
    (tree / HASH_FILE).write_text(
        f"sha256 {digest}\ncompiler: {cc} ({version})\nflags: {' '.join(FMU_CFLAGS)}\n"
        f"inputs: modelDescription.xml {' '.join(sorted(files))}\n"
    )
    binary = tree / "binaries" / fmi.platform / f"{spec.model_identifier}{fmpy.sharedLibraryExtension}"
    binary.parent.mkdir(parents=True)
    # relative paths and cwd = sources/, so the binary does not depend on where it was built
    cmd = [cc, *FMU_CFLAGS, "-I.", *compiled_files(spec, fmi), "-o", os.path.relpath(binary, src), "-lm"]
    proc = subprocess.run(cmd, cwd=src, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"compiling {spec.model_identifier} failed ({' '.join(cmd)}):\n{proc.stderr}")


def build_fmu(spec: FmuSpec, out_dir: Path, force: bool = False, fmi: FmiVersion = FMI2) -> Path:
    """Build one FMU into ``out_dir`` (FMI 3.0: its fmi3/) unless one with the same input hash is there."""
    digest = input_digest(spec, fmi)
    target = out_dir / fmi.subdir / f"{spec.model_identifier}.fmu"
    if not force and target.exists() and recorded_digest(target) == digest:
        return target
    cache = build_dir() / "fmu"
    tree = cache / f"{spec.model_identifier}-fmi{fmi.version[0]}-{digest[:16]}"
    if force or not (tree / HASH_FILE).exists():
        cache.mkdir(parents=True, exist_ok=True)
        staging = Path(tempfile.mkdtemp(prefix=f"{spec.model_identifier}-", dir=cache))
        try:
            _stage(spec, digest, staging, fmi)
            shutil.rmtree(tree, ignore_errors=True)
            staging.rename(tree)  # atomic: a concurrent build never sees a half-written tree
        finally:
            shutil.rmtree(staging, ignore_errors=True)
    target.parent.mkdir(parents=True, exist_ok=True)
    write_zip(tree, target)
    return target


def build_fmus(out_dir: Path | None = None, force: bool = False, fmi_version: str = "2.0") -> dict[str, Path]:
    """Build (or reuse) the plant, controller and wall FMUs of ``fmi_version``; keys "plant", "controller", "wall"."""
    out = Path(out_dir) if out_dir is not None else fmu_dir()
    return {key: build_fmu(spec, out, force, VERSIONS[fmi_version]) for key, spec in fmu_specs().items()}


def main(argv: list[str] | None = None) -> None:
    """Console script ``vafts-build-fmus``: the FMI 2.0 FMUs in DIR, the FMI 3.0 ones in DIR/fmi3, the Model
    Exchange plants in DIR/me and DIR/fmi3/me."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--out",
        "--out-dir",
        dest="out",
        type=Path,
        default=None,
        help=f"target directory (default: {fmu_dir()}, where the configs' ${{project:}}/fmus points)",
    )
    parser.add_argument("--force", action="store_true", help="rebuild even if the input hash is unchanged")
    args = parser.parse_args(argv)
    for version in VERSIONS:
        for key, path in build_fmus(args.out, args.force, version).items():
            print(f"{key:10s} FMI {version} {path}  ({recorded_digest(path)[:16]})")
    from vafts_cosim.fmu.me import build_me_fmu  # it builds on this module's compiler and flags

    for version in VERSIONS:
        path = build_me_fmu(args.out if args.out is not None else fmu_dir(), args.force, fmi=version)
        print(f"{'plant':10s} FMI {version} {path}  (Model Exchange, {recorded_digest(path)[:16]})")


if __name__ == "__main__":
    main()
