# Root config of vafts-sim. Groups: plant, sensor, controller, outer_loop, engine (with its graph), scenario.
defaults:
  - vafts_schema
  # this file's sim and log first, so that a scenario (e.g. hardware_1khz) can override them
  - _self_
  - plant: omni
  # the device's joint sensing, for graphs with a sensor block (graph=robot, which scenario=real_robot selects)
  - sensor: omni
  - controller: aftsmc
  # a robust modification of the adaptive law (29): none (the paper's), dead_zone, sigma, projection (docs/model.md D30-D32)
  - remedy: none
  # the controller's model error against the plant: none, seeded or fixed (conf/mismatch)
  - mismatch: none
  - outer_loop: none
  # the hardware link and the device behind it (engine=master graph=hil, vafts-device); before engine,
  # whose graph may refer to them
  - link: udp
  - device: emulator
  - engine: native
  # after engine, so that a scenario may choose the graph (Hydra overrides only a group chosen before)
  - scenario: paper_q055
  # experiment=fixed_time: sampled initial states instead of one run (docs/fixed-time.md)
  - experiment: null
  # Hydra's job logging, and a run's outcome lines into its app.log (conf/hydra/job_logging/vafts.yaml)
  - override hydra/job_logging: vafts

sim:
  # communication step [s]: below the stability limit of the paper's gains (docs/model.md, docs/model.md D16)
  step: 2.0e-5
  # horizon [s]; scenarios may override it
  duration: 10.0
  # plant RK4 sub-steps per communication step
  substeps: 1
  # records M(q) as indefinite below this leading-minor value
  minor_tol: 0.0
  # a run whose commanded torque exceeds this [N.m] is stopped as diverged
  torque_abort: 1.0e3
  # an FMU's step that returns Discard: stop (the run ends diverged) or retry (every FMU rolled back to its state
  # before the communication step, the step redone in 2, 4, ... steps of half the size, docs/master.md)
  on_discard: stop
  # retry: at most this many halvings of the step, then the run ends diverged
  max_halvings: 4
  # elementary functions of compiled C: libm (libmvec in SIMD lanes) or sleef (SLEEF's deterministic finz
  # functions: SIMD lanes give scalar lanes' and engine=native's numbers bit for bit, docs/ensemble.md)
  math: libm
  # run the simulation in a supervised child process, so that a crash of native code (an FMU, the compiled core)
  # ends this run as `crashed` with its summary, not the process that launched it (docs/master.md)
  isolate: true

# the ensemble executor of many runs of one graph (experiment=fixed_time, worst_case, sweep; docs/ensemble.md)
ensemble:
  # lanes per vector register: auto = 8 with AVX-512, 4 with AVX2, else 1 (printed at the start); or 8, 4, 1
  width: auto
  # lanes in flight per process; a finished lane's slot takes the next lane between compiled calls
  slots: 256
  # periods of the graph per compiled call
  periods: 2000
  # local: worker processes of this machine; ray: tasks on a Ray cluster (pip install vafts-cosim[cluster])
  backend: local
  # worker processes (local) or shards (ray); null: every core / every CPU of the cluster
  workers: null
  # ray backend: the address of a running cluster (ray://host:10001 or host:6379); null: a local one
  address: null

log:
  # keep one record in `every` communication steps (50 at 2e-5 s: 1 kHz in the log)
  every: 50
  # ros2: ROS 2 messages (sensor_msgs/JointState, geometry_msgs/WrenchStamped, tf2_msgs/TFMessage, a URDF on
  # /robot_description) that Foxglove and ros2 bag read; json: JSON messages with JSON Schemas (docs/master.md)
  encoding: ros2
  # true: leave out of run.mcap and summary.json what differs between identical runs (wall-clock time, git
  # commit, the checkout's path; app.log stays empty), so identical runs give identical files (the pipeline's do)
  reproducible: false
  # a progress bar appears once a run has taken this long [s] (never in multirun children)
  progress_after: 3.0
  # stderr redirected to a file: one progress line every this many seconds [s] instead of the bar's redraws
  progress_every: 10.0
  # the live view (docs/master.md, Live view): the run's channels over the Foxglove WebSocket protocol while it
  # runs; open ws://127.0.0.1:8765 in Foxglove (docs/foxglove-layout.json: the robot, e3, tau3, contact force)
  live: false
  # 127.0.0.1: this machine only; binding beyond it takes an address here (0.0.0.0: every interface)
  live_host: 127.0.0.1
  live_port: 8765
  # 20: 50 records/s of the 1 kHz log
  live_every: 20
  # simulated seconds per wall-clock second: 1.0 is real time (a HIL run is paced by its device whatever this is)
  live_rate: 1.0
  live_wait: 0.0
  # refuse a run whose log (records x bytes per record, before compression) would not fit in the free space of
  # its run directory's file system; false: run anyway
  check_space: true

hydra:
  # vafts-sim --help: this app's page ($APP_CONFIG_GROUPS is Hydra's list of the groups and their options)
  help:
    app_name: vafts-sim
    template: |-
      vafts-sim: simulates the VAC + AFTSMC controller of Gao et al. (Robotica 2024) on a PHANToM Omni,
      natively, over FMUs or over a hardware link, and logs each run to MCAP (ROS 2 messages).

      Usage: vafts-sim [group=option ...] [key=value ...]     one run
             vafts-sim -m key=a,b [other=x,y ...]             a sweep, one run per combination

      == Config groups (group=option) ==
      $APP_CONFIG_GROUPS

      == Examples ==
        vafts-sim                                            the default: scenario=paper_q055 controller=aftsmc, native
        vafts-sim engine=master sim.duration=4               the same over the plant, controller and wall FMUs
        vafts-sim scenario=collision outer_loop=vac          the wall contact with the variable admittance
        vafts-sim -m controller=aftsmc,smc scenario=paper_q050,paper_q055,paper_q065   six runs: Section 5.1
        vafts-sim experiment=fixed_time experiment.samples=1000                         the fixed-time claim

      == Outputs ==
      A run writes run.mcap (its log), summary.json (status, metrics) and app.log (how it ended) into
      outputs/<date>/<time>/; a sweep one directory per job under multirun/<date>/<time>/<job>/.
      vafts-report <that directory> turns them into tables, figures and REPORT.md.

      == More ==
        vafts-sim --cfg job --resolve        the composed config with every value resolved (add key=value to see its effect)
        vafts-sim --hydra-help               Hydra's own flags (--multirun, --config-dir, --info, ...)
      Every key and its valid values: docs/config.md (in an installed wheel: vafts_cosim/docs/config.md).
  callbacks:
    # a multirun ends with one line telling how its jobs ended (vafts_cosim.console)
    sweep_tally:
      _target_: vafts_cosim.console.SweepTally
    # a single run holds its directory (run.lock) from before Hydra writes .hydra/ there (vafts_cosim.rundir)
    run_dir_lock:
      _target_: vafts_cosim.app.RunDirLock
