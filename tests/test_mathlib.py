"""``sim.math`` (vafts_cosim.codegen.mathlib): libm or SLEEF's deterministic finz functions in compiled C.

With sleef, the ensemble's vector lanes give its scalar lanes' numbers, and a scalar lane gives
``engine=native``'s records, bit for bit; the full 10^3-lane agreement is tests/test_ensemble_simd.py.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest
from test_bad_input import SHORT, clean, one_line, result, script, summary
from test_ensemble import assert_lanes_are_native_runs

from vafts_cosim.app import EXIT_CODES
from vafts_cosim.codegen import mathlib
from vafts_cosim.config.compose import load_config
from vafts_cosim.engines import simd
from vafts_cosim.engines.ensemble import Options, run_lanes
from vafts_cosim.engines.select import make_engine, simulate
from vafts_cosim.errors import ConfigError

SLEEF = ["sim.math=sleef"]
#: SLEEF itself is installed by the repo's set-up (Makefile, .ci/run); a CPU without FMA cannot run its finz functions
needs_sleef = pytest.mark.skipif("fma" not in mathlib.cpu_flags(), reason="no FMA on this CPU (SLEEF's finz)")


def test_an_unknown_math_names_the_valid_ones():
    with pytest.raises(ConfigError, match=r"sim\.math.*libm, sleef"):
        load_config(["sim.math=foo"])


def test_sleef_with_fmu_components_stops_with_one_line_naming_them(fmus):
    cfg = load_config(["graph=paper", "engine=master", *SLEEF])
    with pytest.raises(ConfigError) as err:
        make_engine(cfg)
    assert "\n" not in str(err.value)
    assert re.search(r"components plant \(fmu\), wall \(fmu\), controller \(fmu\) cannot .* libm", str(err.value))


def test_missing_sleef_or_fma_names_what_is_missing_and_the_install(monkeypatch):
    mathlib.sleef_flags.cache_clear()
    monkeypatch.setattr(mathlib.shutil, "which", lambda _: None)
    with pytest.raises(ConfigError, match="apt-get install libsleef-dev"):
        mathlib.check_math("sleef")
    monkeypatch.undo()
    mathlib.sleef_flags.cache_clear()
    monkeypatch.setattr(mathlib, "cpu_flags", lambda: frozenset({"sse2"}))
    with pytest.raises(ConfigError, match="needs a CPU with FMA"):
        mathlib.check_math("sleef")
    mathlib.sleef_flags.cache_clear()


def test_the_seven_functions_are_mapped_alike_in_the_scalar_header_and_the_lane_ops():
    """Parity of the two places naming SLEEF's functions: codegen/c/sleef_libm.h (scalar, engine=native's C and
    width 1) and engines/c/lane_ops.h (the MVEC calls of widths 4 and 8 under VAFTS_SLEEF)."""
    scalar = dict(re.findall(r"#define (\w+) Sleef_finz_(\w+)d1_u10purecfma", mathlib.SLEEF_LIBM.read_text()))
    assert scalar == {f: f for f in ("sin", "cos", "exp", "log", "tanh", "pow", "atan2")}
    ops = (simd.C_DIR / "lane_ops.h").read_text()
    vector = set(re.findall(r"MVEC2?\((\w+)\)\(a", ops))
    assert vector == set(scalar)
    assert {"Sleef_finz_##f##d8_u10avx512f", "Sleef_finz_##f##d4_u10avx2"} <= set(re.findall(r"Sleef_\S+", ops))


@needs_sleef
def test_engine_native_under_sleef_calls_sleef_and_still_converges():
    base = ["graph=paper_native", "engine=native", "sim.duration=0.1"]
    libm, sleef = simulate(load_config(base)), simulate(load_config([*base, *SLEEF]))
    assert libm.outcome.status == sleef.outcome.status == "ok"
    assert not np.array_equal(libm.rows, sleef.rows)  # other functions: the last bits differ
    np.testing.assert_allclose(sleef.rows, libm.rows, rtol=1e-6, atol=1e-9)


@needs_sleef
def test_the_compiled_core_and_the_python_loop_over_native_blocks_call_sleef_alike():
    """engine=master over native blocks compiles each block's C under sim.math too: the compiled core and the
    Python loop (the same block libraries) agree bit for bit, and differ from libm's run in the last bits."""
    base = ["graph=paper_native", "engine=master", "sim.duration=0.05"]
    libm = simulate(load_config(base))
    core = simulate(load_config([*base, *SLEEF]))
    loop = simulate(load_config([*base, *SLEEF, "engine.compiled=false"]))
    assert core.outcome.status == loop.outcome.status == "ok"
    np.testing.assert_array_equal(core.rows, loop.rows)
    assert not np.array_equal(core.rows, libm.rows)
    np.testing.assert_allclose(core.rows, libm.rows, rtol=1e-6, atol=1e-9)


@needs_sleef
@pytest.mark.parametrize("graph", ["paper_native", "robot"])
def test_a_scalar_lane_under_sleef_is_engine_native_under_sleef_bit_for_bit(graph):
    lanes = pd.DataFrame({"scenario.q0[2]": [0.55, 0.6], "controller.aftsmc.kp": [10.0, 12.0]})
    assert_lanes_are_native_runs([f"graph={graph}", "sim.duration=0.02", *SLEEF], lanes)


@needs_sleef
@pytest.mark.parametrize("graph", ["paper_native", "robot"])
def test_vector_lanes_under_sleef_give_the_scalar_lanes_table_bit_for_bit(graph):
    cfg = load_config([f"graph={graph}", "sim.duration=0.05", *SLEEF])
    lanes = pd.DataFrame({"scenario.q0[2]": np.linspace(0.4, 0.7, 9), "scenario.q0[0]": np.linspace(-0.3, 0.3, 9)})
    tables = {
        w: run_lanes(cfg, lanes, options=Options(width=str(w), slots=16, periods=250, workers=1))
        for w in simd.usable_widths()
    }
    for w, table in tables.items():
        pd.testing.assert_frame_equal(table, tables[1], check_exact=True, obj=f"width {w}")


@pytest.mark.slow
def test_vafts_sim_names_the_valid_maths_and_refuses_sleef_with_fmus_in_one_line(tmp_path, fmus):
    bad = script("vafts-sim", "sim.math=foo", cwd=tmp_path)
    clean(bad, EXIT_CODES["error"])
    assert "expected one of [libm, sleef]" in one_line(bad)
    run = tmp_path / "fmu_run"
    proc = script("vafts-sim", "graph=paper", "engine=master", *SLEEF, *SHORT, f"hydra.run.dir={run}", cwd=tmp_path)
    clean(proc, EXIT_CODES["error"])
    line = result(proc)
    assert line.startswith("[error]") and "components plant (fmu), wall (fmu), controller (fmu) cannot honour" in line
    assert summary(run)["status"] == "error"
