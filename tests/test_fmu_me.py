"""The Model Exchange plant FMU (vafts_cosim.fmu.me): valid, its directional derivatives those of finite
differences, run by FMPy's CVODE in the closed loop with our controller FMU against the co-simulation run,
and refused by our master (which steps co-simulation FMUs only) in one line."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from ctypes import POINTER, c_double
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from master_support import cli

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.select import simulate
from vafts_cosim.errors import ConfigError
from vafts_cosim.fmu.me import build_me_fmu
from vafts_cosim.fmu.me_cvode import INPUTS, STATES, closed_loop, is_fmi3, plant_me
from vafts_cosim.graph.spec import graph_spec

H = 2e-5


@pytest.fixture(scope="module", params=["2.0", "3.0"])
def me_fmu(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The ME plant of each FMI version."""
    return build_me_fmu(tmp_path_factory.mktemp("me"), fmi=request.param)


def plant_values(cfg) -> dict[str, float]:
    """The parameters and start state of the paper graph's plant block, as the ME plant names them."""
    values = dict(graph_spec(cfg).blocks[0].parameters)
    for i in (1, 2, 3):
        values[f"q[{i}]"], values[f"qd[{i}]"] = values.pop(f"q0[{i}]"), values.pop(f"qd0[{i}]")
    del values["internal_step"]  # the integrator is the importer's
    return values


def test_validate_fmu_is_clean(me_fmu):
    assert validate_fmu(str(me_fmu)) == []
    md = read_model_description(str(me_fmu))
    # FMI 3.0 spells it providesDirectionalDerivatives (fmi3InterfaceType.xsd); FMPy 0.3.32 reads only the FMI 2.0 name
    v3 = is_fmi3(me_fmu)
    me = ET.fromstring(zipfile.ZipFile(me_fmu).read("modelDescription.xml")).find("ModelExchange")
    assert md.coSimulation is None and me.get("providesDirectionalDerivative" + ("s" if v3 else "")) == "true"
    assert len(md.derivatives) == 6 and (len(md.eventIndicators) if v3 else md.numberOfEventIndicators) == 6


def test_the_states_nominals_are_declared_and_returned(me_fmu):
    """Each continuous state declares its nominal (an importer scales its absolute tolerance by it), and
    fmi2GetNominalsOfContinuousStates returns those values."""
    md = read_model_description(str(me_fmu))
    declared = {v.name: v.nominal for v in md.modelVariables if v.name in STATES}
    assert declared == {f"q[{i}]": "1.0" for i in (1, 2, 3)} | {f"qd[{i}]": "1.0" for i in (1, 2, 3)}
    plant, _ = plant_me(me_fmu, plant_values(load_config(["engine=master", "graph=paper"])))
    nominals = (c_double * 6)()
    plant.getNominalsOfContinuousStates(nominals, 6)
    assert list(nominals) == [float(declared[n]) for n in STATES]
    plant.terminate()
    plant.freeInstance()


def test_directional_derivatives_are_finite_differences(me_fmu):
    """d[x'; y]/d[x; u] from CasADi's Jacobian against central differences of fmi2GetDerivatives / fmi2GetReal."""
    cfg = load_config(["engine=master", "graph=paper", "plant.end_stops.enabled=true", "plant.friction.enabled=true"])
    plant, refs = plant_me(me_fmu, plant_values(cfg))
    rng = np.random.default_rng(3)
    x = np.array([refs[n].start for n in STATES], float)
    x += rng.uniform(-0.05, 0.05, 6)
    u = rng.uniform(-0.2, 0.2, 6)
    unknowns = ["qd[1]", "qd[2]", "qd[3]", *(f"der(qd[{i}])" for i in (1, 2, 3))]
    unknowns += [f"ee_position[{i}]" for i in (1, 2, 3)] + [f"ee_velocity[{i}]" for i in (1, 2, 3)]
    vr_unknown = [refs[n].valueReference for n in unknowns]
    vr_known = [refs[n].valueReference for n in (*STATES, *INPUTS)]
    plant.setTime(0.3)

    get, set_ = (plant.getFloat64, plant.setFloat64) if is_fmi3(me_fmu) else (plant.getReal, plant.setReal)

    def values(xk: np.ndarray, uk: np.ndarray) -> np.ndarray:
        plant.setContinuousStates(xk.ctypes.data_as(POINTER(c_double)), 6)
        set_([refs[n].valueReference for n in INPUTS], list(uk))
        return np.array(get(vr_unknown))

    base = np.concatenate([x, u])
    eps = 1e-6
    for j in range(12):
        seed = np.zeros(12)
        seed[j] = 1.0
        lo, hi = base - eps * seed, base + eps * seed
        fd = (values(hi[:6].copy(), hi[6:]) - values(lo[:6].copy(), lo[6:])) / (2 * eps)
        values(x.copy(), u)
        dd = np.array(plant.getDirectionalDerivative(vr_unknown, vr_known, list(seed)))
        np.testing.assert_allclose(dd, fd, rtol=1e-6, atol=1e-6 * max(1.0, np.abs(fd).max()))
    plant.terminate()
    plant.freeInstance()


def me_agreement(me_fmu: Path, controller: Path, cfg, q_cs: np.ndarray, rtol: float) -> float:
    """max |q_ME - q_CS| over the run: CVODE with the FMI standard's atol, stopping at every sample."""
    q = closed_loop(
        me_fmu,
        controller,
        plant_values(cfg),
        graph_spec(cfg).blocks[2].parameters,
        duration=float(cfg.sim.duration),
        h=H,
        rtol=rtol,
    )
    return float(np.abs(q - q_cs).max())


@pytest.mark.slow
def test_cvode_closed_loop_equals_the_co_simulation(me_fmu, fmus, fmus3):
    """paper_q055, AFTSMC, h = 2e-5 s, 3 s, with the controller FMU of the same version: within 1e-6 rad at
    rtol 1e-8. The co-simulation plant's own error (RK4, against 4 sub-steps) is far below that, and the
    difference falls with CVODE's tolerance: it is the integrator's (docs/fmus.md, Model Exchange plant)."""
    cfg = load_config(["engine=master", "graph=paper", "sim.duration=3.0"])
    ours = simulate(cfg)
    assert ours.status == "ok"
    q_cs = ours.signal("plant.q")
    finer = simulate(load_config(["engine=master", "graph=paper", "sim.duration=3.0", "sim.substeps=4"]))
    cs_error = float(np.abs(finer.signal("plant.q") - q_cs).max())
    controller = (fmus3 if is_fmi3(me_fmu) else fmus)["controller"]
    errors = {rtol: me_agreement(me_fmu, controller, cfg, q_cs, rtol) for rtol in (1e-8, 1e-10)}
    print(f"max |q_ME - q_CS| over 3 s: {errors}; co-simulation against 4 sub-steps: {cs_error:.2g}")
    assert cs_error < 1e-9
    assert errors[1e-8] < 1e-6 and errors[1e-10] < errors[1e-8] / 10


def test_the_master_refuses_a_model_exchange_fmu(me_fmu):
    with pytest.raises(ConfigError, match=r"VaftsOmniPlantME.fmu is not an FMI 2.0 or 3.0 co-simulation FMU .*steps"):
        graph_spec(load_config(["engine=master", "graph=paper", f"graph.components.plant.path={me_fmu}"]))


@pytest.mark.slow
def test_vafts_sim_refuses_a_model_exchange_fmu_in_one_line(me_fmu, tmp_path):
    proc = cli("engine=master", "graph=paper", f"graph.components.plant.path={me_fmu}", cwd=tmp_path)
    said = [line for line in (proc.stdout + proc.stderr).splitlines() if "Model Exchange" in line]
    assert proc.returncode == 1 and len(said) == 1 and "needs an integrator such as FMPy CVODE" in said[0]
    assert "Traceback" not in proc.stdout + proc.stderr


def test_what_it_does_not_provide_is_refused(me_fmu):
    """FMU states (canGetAndSetFMUstate is false; FMI 3.0: a generated stub) and a wrong array size: an error,
    logged as "function: reason" (vafts_log.h, the co-simulation FMUs' form)."""
    from fmpy.fmi1 import FMICallException

    v3, messages = is_fmi3(me_fmu), []
    plant, _ = plant_me(me_fmu, plant_values(load_config(["engine=master", "graph=paper"])), messages.append)
    with pytest.raises(FMICallException):
        plant.getFMUState() if v3 else plant.getFMUstate()
    dx = (c_double * 5)()
    with pytest.raises(FMICallException):
        (plant.getContinuousStateDerivatives if v3 else plant.getDerivatives)(dx, 5)
    plant.terminate()
    plant.freeInstance()
    out = "\n".join(messages)
    state = "fmi3GetFMUState" if v3 else "fmi2GetFMUstate"
    derivatives = "fmi3GetContinuousStateDerivatives" if v3 else "fmi2GetDerivatives"
    assert f"{state}: not supported by this FMU (see the capability flags)" in out, out
    assert f"{derivatives}: the derivatives array is NULL or its size 5 is not 6" in out, out
