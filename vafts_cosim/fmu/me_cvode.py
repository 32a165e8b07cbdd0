"""The Model Exchange plant in the closed loop as an importer with its own integrator runs it (docs/fmus.md).

FMPy's CVODE (``fmpy.sundials.CVodeSolver``, BDF) integrates VaftsOmniPlantME between the samples of a
co-simulation controller FMU, in the master's Gauss-Seidel order: plant q, q' -> controller -> tau, held over
the sample -> plant. Each sample is a time event (tau jumps there): CVODE stops at it and restarts.
"""

from __future__ import annotations

from collections.abc import Callable
from ctypes import byref, c_double, c_void_p
from pathlib import Path
from typing import Any

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.logging import addLoggerProxy
from fmpy.sundials import CVodeSolver
from fmpy.sundials.cvode import CV_SUCCESS, CVodeSVtolerances
from fmpy.sundials.libraries import sundials_cvode

#: atol = factor * nominal * rtol of each continuous state. "fmi": the FMI standard's absoluteTolerance =
#: nominal * tolerance * 0.01 (FMI 2.0.4 section 2.2.7, attribute nominal);
#: "fmpy": what CVodeSolver sets by itself (nominal * rtol), 100 times looser.
ATOL_FACTORS = {"fmi": 0.01, "fmpy": 1.0}
STATES = tuple(f"q[{i}]" for i in (1, 2, 3)) + tuple(f"qd[{i}]" for i in (1, 2, 3))
TAU = tuple(f"tau[{i}]" for i in (1, 2, 3))
#: the plant's inputs: the controller's torque and the wall's force
INPUTS = TAU + tuple(f"force[{i}]" for i in (1, 2, 3))

_set_stop_time = sundials_cvode.CVodeSetStopTime
_set_stop_time.argtypes, _set_stop_time.restype = [c_void_p, c_double], type(CV_SUCCESS)


def is_fmi3(path: Path) -> bool:
    return read_model_description(str(path)).fmiVersion == "3.0"


def open_fmu(path: Path, name: str, log: Callable[[str], None] | None = None) -> tuple[Any, dict]:
    """The instantiated FMU (FMPy: its Model Exchange interface if it has one) and its variables by name;
    ``log`` receives each message it logs (default: FMPy prints them)."""
    md = read_model_description(str(path))
    me, version3 = md.modelExchange is not None, md.fmiVersion == "3.0"
    cls = {(True, False): FMU2Model, (False, False): FMU2Slave, (True, True): FMU3Model, (False, True): FMU3Slave}
    ident = (md.modelExchange or md.coSimulation).modelIdentifier
    fmu = cls[me, version3](guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=ident, instanceName=name)
    if log is None:
        fmu.instantiate()
    elif version3:
        fmu.instantiate(logMessage=lambda env, status, category, message: log(message.decode()))
    else:
        fmu.instantiate(callbacks=_fmi2_callbacks(log))
    return fmu, {v.name: v for v in md.modelVariables}


def _fmi2_callbacks(log: Callable[[str], None]) -> fmi2CallbackFunctions:
    """FMI 2.0 callbacks whose logger passes each message, formatted by FMPy's C proxy, to ``log``."""
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: log(message.decode()))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    return cb


def set_values(fmu: Any, refs: dict, values: dict[str, float]) -> None:
    """Set each variable by name with the setter of its type."""
    for name, value in values.items():
        v = refs[name]
        if v.type in ("Real", "Float64"):
            (fmu.setFloat64 if v.type == "Float64" else fmu.setReal)([v.valueReference], [float(value)])
        else:
            (fmu.setInt32 if v.type == "Int32" else fmu.setInteger)([v.valueReference], [int(value)])


def initialize(fmu: Any, version3: bool) -> None:
    """Initialization at t = 0 in each version's sequence."""
    if version3:
        fmu.enterInitializationMode(startTime=0.0)
    else:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def plant_me(path: Path, values: dict[str, float], log: Callable[[str], None] | None = None) -> tuple[Any, dict]:
    """The ME plant with ``values`` (parameters, start states q[i], qd[i]) set, in continuous-time mode."""
    version3 = is_fmi3(path)
    plant, refs = open_fmu(path, "plant", log)
    set_values(plant, refs, values)
    initialize(plant, version3)
    plant.updateDiscreteStates() if version3 else plant.newDiscreteStates()
    plant.enterContinuousTimeMode()
    return plant, refs


class MePlant:
    """The ME plant under FMPy's CVODE (BDF) at ``rtol``, atol by ``ATOL_FACTORS[atol]``, its inputs held over
    each interval it is advanced by.

    ``time_events``: CVODE stops at the interval's end (CVodeSetStopTime); False: it steps past it and
    interpolates back, as ``fmpy.simulate_fmu`` does at its communication points. Every interval starts
    with a restart (the inputs may have jumped); an end stop's event (an indicator's root) restarts it
    there too, with no discrete states to update.
    """

    def __init__(
        self, path: Path, values: dict[str, float], rtol: float, atol: str = "fmi", time_events: bool = True
    ) -> None:
        self.version3, self.time_events = is_fmi3(path), time_events
        self.fmu, refs = plant_me(path, values)
        fmu = self.fmu
        self.get, self.set = (fmu.getFloat64, fmu.setFloat64) if self.version3 else (fmu.getReal, fmu.setReal)
        self.vr_y, self.vr_tau = [refs[n].valueReference for n in STATES], [refs[n].valueReference for n in TAU]
        self.solver = CVodeSolver(
            nx=6,
            nz=6,
            get_x=fmu.getContinuousStates,
            set_x=fmu.setContinuousStates,
            get_dx=fmu.getContinuousStateDerivatives if self.version3 else fmu.getDerivatives,
            get_z=fmu.getEventIndicators,
            get_nominals=fmu.getNominalsOfContinuousStates,
            set_time=fmu.setTime,
            input=_NoInput(),
            startTime=0.0,
            relativeTolerance=rtol,
            maxNumSteps=100000,
        )
        # CVodeSolver has set abstol = nominal * rtol (npabstol) and passed it to CVODE, which keeps a copy
        self.solver.npabstol *= ATOL_FACTORS[atol]
        if CVodeSVtolerances(self.solver.cvode_mem, rtol, self.solver.abstol) != CV_SUCCESS:
            raise RuntimeError("CVodeSVtolerances failed")

    def states(self) -> list[float]:
        """x = (q, qd): the plant's outputs q[i], qd[i]."""
        return list(self.get(self.vr_y))

    def set_states(self, x: list[float]) -> None:
        self.fmu.setContinuousStates((c_double * 6)(*x), 6)

    def advance(self, t: float, t_next: float, tau: list[float]) -> None:
        """Integrate from ``t`` to ``t_next`` with the torque ``tau`` held."""
        self.set(self.vr_tau, tau)
        self._restart(t, t_next)
        while t < t_next:
            _, roots, t = self.solver.step(t, t_next)
            self.fmu.setTime(t)
            if roots.any():  # an end stop's kink
                self.fmu.enterEventMode()
                self.fmu.updateDiscreteStates() if self.version3 else self.fmu.newDiscreteStates()
                self.fmu.enterContinuousTimeMode()
                self._restart(t, t_next)

    def _restart(self, t: float, t_next: float) -> None:
        self.solver.reset(t)
        if self.time_events and _set_stop_time(self.solver.cvode_mem, t_next) != CV_SUCCESS:
            raise RuntimeError(f"CVodeSetStopTime({t_next}) failed")

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


class _NoInput:
    """The plant's inputs are set by the loop, not by FMPy's input table."""

    def apply(self, t: float) -> None:
        pass


def closed_loop(
    me_fmu: Path,
    controller: Path,
    plant_values: dict[str, float],
    controller_values: dict[str, float],
    *,
    duration: float,
    h: float,
    **solver: Any,
) -> np.ndarray:
    """q at t = k h of the closed loop (rows k = 0..duration / h), the controller FMU sampled every h, the
    plant an ``MePlant(me_fmu, plant_values, **solver)``."""
    plant = MePlant(me_fmu, plant_values, **solver)
    ctrl, crefs = open_fmu(controller, "controller")
    set_values(ctrl, crefs, controller_values)
    initialize(ctrl, plant.version3)
    cget, cset = (ctrl.getFloat64, ctrl.setFloat64) if plant.version3 else (ctrl.getReal, ctrl.setReal)
    vr_meas, vr_ctau = [crefs[n].valueReference for n in STATES], [crefs[n].valueReference for n in TAU]
    n = round(duration / h)
    q = np.empty((n + 1, 3))
    for k in range(n + 1):
        y = plant.states()
        q[k] = y[:3]
        if k == n:
            break
        cset(vr_meas, y)
        plant.advance(k * h, (k + 1) * h, cget(vr_ctau))
        ctrl.doStep(k * h, h)
    plant.close()
    ctrl.terminate()
    ctrl.freeInstance()
    return q


def interval_errors(
    me_fmu: Path, plant_values: dict[str, float], x: np.ndarray, tau: np.ndarray, h: float, **solver: Any
) -> np.ndarray:
    """CVODE's error on each sample interval alone: from the state x[k] of a reference run with its torque
    tau[k], one interval of h, minus x[k + 1] (rows k = 0..len(x) - 2, the 6 states)."""
    plant = MePlant(me_fmu, plant_values, **solver)
    out = np.empty((len(x) - 1, 6))
    for k in range(len(x) - 1):
        plant.set_states(list(x[k]))
        plant.advance(k * h, (k + 1) * h, list(tau[k]))
        out[k] = np.array(plant.states()) - x[k + 1]
    plant.close()
    return out
