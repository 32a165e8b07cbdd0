"""Accuracy, not speed: where the Model Exchange plant under FMPy's CVODE differs from the co-simulation run.

The closed loop of ``tests/test_fmu_me.py`` (paper_q055, AFTSMC, h = 2e-5 s, 3 s, FMI 2.0 ME plant and
controller FMU, ``vafts_cosim.fmu.me_cvode.closed_loop``) against our co-simulation run (engine=master,
RK4 plant), and the parts of the difference, each measured in this run (docs/fmus.md, Model Exchange plant):

* the co-simulation plant's own error: its records against those with 4 RK4 sub-steps per step;
* a converged reference: CVODE at rtol 1e-12 against the co-simulation run;
* CVODE at rtol 1e-8 and 1e-10 with each absolute tolerance (the FMI standard's 0.01 nominal rtol, FMPy
  CVodeSolver's own nominal rtol) and each handling of the samples (a time event, CVODE stopping there;
  FMPy's stepping past and interpolating back);
* the error CVODE makes on one 20 us sample interval alone (from the co-simulation state, with its torque),
  restarted as at every sample: per state its RMS over the run, and the RMS of its means over 0.1 s (the
  bias that does not average out from one interval to the next);
* the closed loop's sensitivity: the largest and the final q difference after q3(0) is moved by 1e-9 rad.

Usage: ``.venv/bin/python benchmarks/me_accuracy.py [--duration S] [--out DIR]`` (about 3 min of CPU for 3 s).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from vafts_cosim.config.compose import load_config
from vafts_cosim.engines.select import simulate
from vafts_cosim.fmu.build import build_fmus
from vafts_cosim.fmu.me import build_me_fmu
from vafts_cosim.fmu.me_cvode import closed_loop, interval_errors
from vafts_cosim.graph.spec import graph_spec

H = 2e-5
#: (rtol, atol rule, time events) of each CVODE run
RUNS = (
    (1e-12, "fmi", True),
    (1e-8, "fmi", True),
    (1e-8, "fmi", False),
    (1e-8, "fmpy", True),
    (1e-8, "fmpy", False),
    (1e-10, "fmi", True),
)


def plant_values(cfg) -> dict[str, float]:
    """The paper graph's plant parameters and start state, as the ME plant names them."""
    values = dict(graph_spec(cfg).blocks[0].parameters)
    for i in (1, 2, 3):
        values[f"q[{i}]"], values[f"qd[{i}]"] = values.pop(f"q0[{i}]"), values.pop(f"qd0[{i}]")
    del values["internal_step"]
    return values


def co_simulation(duration: float, *overrides: str):
    return simulate(load_config(["engine=master", "graph=paper", f"sim.duration={duration}", *overrides]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=3.0)
    parser.add_argument("--out", type=Path, default=None, help="where to build the ME FMU (default: a temp dir)")
    args = parser.parse_args()
    cfg = load_config(["engine=master", "graph=paper", f"sim.duration={args.duration}"])
    me_fmu = build_me_fmu(args.out or Path(tempfile.mkdtemp()))
    controller, values = build_fmus()["controller"], plant_values(cfg)
    cs = co_simulation(args.duration)
    q_cs = cs.signal("plant.q")
    print(f"paper_q055, {args.duration:g} s at h = {H:g} s: max |q - q_CS| [rad] over the run")
    finer = co_simulation(args.duration, "sim.substeps=4").signal("plant.q")
    print(f"  co-simulation, RK4 with 4 sub-steps                      {np.abs(finer - q_cs).max():.2e}")
    for rtol, atol, events in RUNS:
        t0 = time.process_time()
        q = closed_loop(me_fmu, controller, values, graph_spec(cfg).blocks[2].parameters, duration=args.duration,
                        h=H, rtol=rtol, atol=atol, time_events=events)  # fmt: skip
        how = "time events" if events else "step past, interpolate"
        label = f"CVODE rtol {rtol:.0e}, atol {atol}, {how}"
        print(f"  {label:<56} {np.abs(q - q_cs).max():.2e}   ({time.process_time() - t0:.0f} s CPU)")
    x, tau = np.hstack([q_cs, cs.signal("plant.qd")]), cs.signal("controller.tau")
    window = round(0.1 / H)
    for atol in ("fmi", "fmpy"):
        e = interval_errors(me_fmu, values, x, tau, H, rtol=1e-8, atol=atol)
        means = e[: len(e) // window * window].reshape(-1, window, 6).mean(axis=1)
        print(f"one interval, CVODE rtol 1e-8, atol {atol}, per state (q[1..3] rad, qd[1..3] rad/s):")
        print("  RMS                       " + " ".join(f"{v:.1e}" for v in np.sqrt((e**2).mean(0))))
        print("  RMS of its 0.1 s means    " + " ".join(f"{v:.1e}" for v in np.sqrt((means**2).mean(0))))
    q0 = [float(v) for v in cfg.scenario.q0]
    moved = co_simulation(args.duration, f"scenario.q0=[{q0[0]!r},{q0[1]!r},{q0[2] + 1e-9!r}]").signal("plant.q")
    d = np.abs(moved - q_cs).max(axis=1)
    print(f"co-simulation with q3(0) + 1e-9 rad: largest difference {d.max():.2e}, at the end {d[-1]:.2e}")


if __name__ == "__main__":
    main()
