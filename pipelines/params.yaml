# The runs of the paper reproduction (pipelines/dvc.yaml), as vafts-sim overrides: `common` applies to
# every run and sweep, then the run's own. Section 5.1: three initial positions with the AFTSMC, the same with
# the classical SMC (Section 5.2), at sim.step = 2e-5 s, below the stability limit 5.49e-5 s of the paper's gains
# (docs/model.md, Step size); Section 6.1 in simulation: the collision with VAC and with constant admittance
# (the collision sweeps below); Section 6.2 on the emulated robot (docs/model.md, Real-robot emulation; never
# hardware), at its 1 kHz servo rate.
# Then the fixed-time verification (docs/fixed-time.md): sampled initial states of the AFTSMC (both switching
# forms) and of the SMC, each classified against T_max, at sim.step = 2e-5 s, and the worst-case search (Optuna over
# batches of lanes of the ensemble) at the sampled experiment's budget of 256 states.
# log.reproducible=true: run.mcap and summary.json hold no wall-clock time, git commit or checkout path, so
# a rerun of an unchanged commit (in any clone) gives the same files, dvc.lock and reports.
common: engine=native log.reproducible=true
runs:
  paper_q050_aftsmc: scenario=paper_q050 controller=aftsmc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  paper_q055_aftsmc: scenario=paper_q055 controller=aftsmc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  paper_q065_aftsmc: scenario=paper_q065 controller=aftsmc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  paper_q050_smc: scenario=paper_q050 controller=smc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  paper_q055_smc: scenario=paper_q055 controller=smc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  paper_q065_smc: scenario=paper_q065 controller=smc outer_loop=none sim.step=2.0e-05 sim.duration=10.0
  real_robot_aftsmc: scenario=real_robot controller=aftsmc outer_loop=none sim.duration=20.0
  real_robot_smc: scenario=real_robot controller=smc outer_loop=none sim.duration=20.0
  # the same robot with the gains tuned on its sensed loop (docs/model.md D33): Figs. 19-22 and the Table 1 analogue
  real_robot_tuned_aftsmc: scenario=real_robot_tuned controller=aftsmc outer_loop=none sim.duration=20.0
  real_robot_tuned_smc: scenario=real_robot_tuned controller=smc outer_loop=none sim.duration=20.0
  fixed_time_aftsmc: experiment=fixed_time experiment.samples=256 controller=aftsmc sim.step=2.0e-05
  fixed_time_aftsmc_printed: experiment=fixed_time experiment.samples=128 controller=aftsmc controller.switching_form=printed sim.step=2.0e-05
  fixed_time_smc: experiment=fixed_time experiment.samples=128 controller=smc sim.step=2.0e-05
  worst_case: experiment=worst_case experiment.search.trials=256 controller=aftsmc sim.step=2.0e-05
# Hydra sweeps (one vafts-sim -m each, into pipelines/runs/<name>): the sensitivity of the emulated robot to the
# friction level (x the estimate of docs/model.md D19) and to the size of the controller's model error (D24),
# logged every 5 ms (the report reads 32 logs; the single runs above log every 1 ms tick). The law changes the graph
# (a Hydra job each); the friction and the mismatch are lanes of one ensemble sweep per law (experiment=sweep,
# docs/ensemble.md), every lane recorded (experiment.record=all: lanes/<i>/, each its single run's log bit for bit).
sweeps:
  real_robot_sensitivity: scenario=real_robot scenario.name=real_robot_sensitivity outer_loop=none sim.duration=20.0
    log.every=5 controller=aftsmc,smc experiment=sweep experiment.record=all
    'experiment.axes=["plant.friction.scale=0,1,2,4","controller.model.mismatch.size=0,0.1,0.2,0.3"]'
  # the collision, VAC and constant admittance: collision_step, the step convergence of the collision metrics;
  # collision_stiffness, collision_damping: the robustness cases, wall stiffness 2000 N/m +-10 % and damping
  # 5 N.s/m +-50 % at 5e-6 s, the step at which REPORT.md reports the collision (its "Step convergence" says
  # why), as ensemble sweeps: a Hydra job per outer loop (a mode of the graph), the wall's values its recorded lanes.
  # log.every=200 logs 5e-6 s runs at 1 ms (the figures); the metrics see every step whatever the log keeps.
  collision_step: scenario=collision controller=aftsmc sim.duration=3.0 log.every=200 outer_loop=vac,fixed_admittance
    sim.step=4.0e-05,2.0e-05,1.0e-05,5.0e-06
  # the collision at a fixed controller period T = h = 2e-5 s with the plant's RK4 step refined (h/n, n sub-steps);
  # with collision_step's 2e-5 s case (n = 1) the fixed-T series of REPORT.md's Collision
  collision_plant_step: scenario=collision controller=aftsmc sim.duration=3.0 log.every=200
    outer_loop=vac,fixed_admittance sim.step=2.0e-05 sim.substeps=2,4,8
  collision_stiffness: scenario=collision controller=aftsmc sim.duration=3.0 log.every=200
    outer_loop=vac,fixed_admittance sim.step=5.0e-06 experiment=sweep experiment.record=all
    'experiment.axes=["scenario.contact.stiffness=1800.0,2200.0"]'
  collision_damping: scenario=collision controller=aftsmc sim.duration=3.0 log.every=200
    outer_loop=vac,fixed_admittance sim.step=5.0e-06 experiment=sweep experiment.record=all
    'experiment.axes=["scenario.contact.damping=2.5,7.5"]'
# the experiments beyond single runs, as their command-line options: the long horizons (stage long_horizon,
# docs/model.md, Long horizons; the three q3(0) x three steps to divergence or 600 s, each remedy at 2e-5 s) and the
# gain search on the emulated robot's sensed loop (stage tune@law, D33: the same budget for both laws)
experiments:
  long_horizon: --duration 600 --starts 0.5 0.55 0.65 --steps 4e-5 2e-5 1e-5 --remedies dead_zone sigma projection
  tune: experiment.search.trials=160 experiment.tune.duration=15
