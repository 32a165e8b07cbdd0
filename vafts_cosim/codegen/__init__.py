"""C code generation (CasADi) and compilation of C sources into shared libraries, cached by source hash."""

from vafts_cosim.codegen.compile import (
    BufferedFunction,
    CompiledLibrary,
    build_dir,
    c_double_p,
    compile_c,
    compile_functions,
    generate_c,
    work_arrays,
)

__all__ = [
    "BufferedFunction",
    "CompiledLibrary",
    "build_dir",
    "c_double_p",
    "compile_c",
    "compile_functions",
    "generate_c",
    "work_arrays",
]
