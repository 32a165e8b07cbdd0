# The paper reproduction: `make reproduce` runs `dvc repro pipelines/dvc.yaml` with .venv/bin on PATH.
# DVC hashes every dependency, parameter and output (dvc.lock) and reruns a stage only when one changed:
#   specs   composes each run of params.yaml against conf/ into pipelines/specs/<run>.yaml (cheap);
#   sim@RUN runs vafts-sim for one run into pipelines/runs/<run>/ (run.mcap, summary.json, .hydra/);
#           it depends on its own spec and the simulation code only, so changing one gain reruns the runs
#           whose effective config contains it;
#   sweep@SWEEP runs one vafts-sim -m multirun (joblib, both cores) into pipelines/runs/<sweep>/<job>/; it
#           depends on the spec of all its jobs and the simulation code;
#           an experiment=fixed_time or worst_case run of sim@ writes fixed_time.csv and summary.json instead of
#           a log (docs/fixed-time.md);
#   report  analyses the logs (the only input) into reports/: tables, figures, REPORT.md.
# Every stage runs at the repository root (wdir: ..). The code dependencies cover each stage's imports
# (tests/test_pipeline.py checks it).
stages:
  specs:
    wdir: ..
    cmd: python -m vafts_cosim.analysis.pipeline --params pipelines/params.yaml --conf conf --out pipelines/specs
    deps:
      - conf
      - vafts_cosim/__init__.py
      - vafts_cosim/analysis/__init__.py
      - vafts_cosim/analysis/pipeline.py
      - vafts_cosim/analysis/runs.py
      - vafts_cosim/blocks
      - vafts_cosim/config
      - vafts_cosim/clock.py
      - vafts_cosim/codegen
      - vafts_cosim/errors.py
      - vafts_cosim/controllers
      - vafts_cosim/layout.py
      - vafts_cosim/log
      - vafts_cosim/graph/__init__.py
      - vafts_cosim/graph/names.py
      - vafts_cosim/models
      - vafts_cosim/paths.py
      - vafts_cosim/results.py
      - vafts_cosim/rundir.py
    # the conf/ files the runs compose, tracked whole, so that `dvc params diff` shows a changed gain or
    # scenario value (tests/test_pipeline.py checks this list against the files each run composes)
    params:
      - pipelines/params.yaml:
          - common
          - runs
          - sweeps
      - conf/config.yaml:
      - conf/plant/omni.yaml:
      - conf/sensor/omni.yaml:
      - conf/controller/aftsmc.yaml:
      - conf/controller/smc.yaml:
      - conf/gains/aftsmc/paper.yaml:
      - conf/gains/aftsmc/hardware_1khz.yaml:
      - conf/gains/smc/baseline.yaml:
      - conf/gains/smc/hardware_1khz.yaml:
      - conf/mismatch/none.yaml:
      - conf/mismatch/seeded.yaml:
      - conf/admittance/default.yaml:
      - conf/outer_loop/none.yaml:
      - conf/outer_loop/fixed_admittance.yaml:
      - conf/outer_loop/vac.yaml:
      - conf/scenario/paper_q050.yaml:
      - conf/scenario/paper_q055.yaml:
      - conf/scenario/paper_q065.yaml:
      - conf/scenario/collision.yaml:
      - conf/scenario/hardware_1khz.yaml:
      - conf/scenario/real_robot.yaml:
      - conf/scenario/real_robot_tuned.yaml:
      - conf/gains/aftsmc/real_robot.yaml:
      - conf/gains/smc/real_robot.yaml:
      - conf/remedy/none.yaml:
      - conf/remedy/real_robot.yaml:
      - conf/experiment/fixed_time.yaml:
      - conf/experiment/worst_case.yaml:
      - conf/engine/native.yaml:
      - conf/graph/paper.yaml:
      - conf/graph/paper_native.yaml:
      - conf/graph/robot.yaml:
      - conf/link/udp.yaml:
      - conf/device/emulator.yaml:
    outs:
      - pipelines/specs:
          cache: false

  sim:
    foreach: ${runs}
    do:
      wdir: ..
      # no .hydra/ in the run directory: Hydra records absolute paths there, and the outputs must be the
      # same in every clone (with common's log.reproducible=true, run.mcap and summary.json are)
      cmd: vafts-sim --config-path $PWD/conf ${common} ${item} hydra.run.dir=pipelines/runs/${key} hydra.output_subdir=null
      deps: &sim_deps
        - pipelines/specs/${key}.yaml
        - vafts_cosim/__init__.py
        - vafts_cosim/observers
        - vafts_cosim/results.py
        - vafts_cosim/app.py
        - vafts_cosim/blocks
        - vafts_cosim/codegen
        - vafts_cosim/config
        - vafts_cosim/clock.py
        - vafts_cosim/console.py
        - vafts_cosim/errors.py
        - vafts_cosim/controllers
        - vafts_cosim/components
        - vafts_cosim/engines
        - vafts_cosim/experiments/__init__.py
        - vafts_cosim/experiments/fixed_time
        - vafts_cosim/experiments/search.py
        - vafts_cosim/experiments/sweep.py
        - vafts_cosim/fmu/__init__.py
        - vafts_cosim/fmu/archive.py
        - vafts_cosim/fmu/catalog.py
        - vafts_cosim/fmu/model_description.py
        - vafts_cosim/fmu/spec.py
        - vafts_cosim/hil/__init__.py
        - vafts_cosim/hil/c
        - vafts_cosim/hil/compiled.py
        - vafts_cosim/hil/protocol.py
        - vafts_cosim/hil/realtime.py
        - vafts_cosim/interrupts.py
        - vafts_cosim/layout.py
        - vafts_cosim/log
        - vafts_cosim/graph
        - vafts_cosim/models
        - vafts_cosim/paper.py
        - vafts_cosim/paths.py
        - vafts_cosim/run.py
        - vafts_cosim/preflight.py
        - vafts_cosim/rundir.py
        - vafts_cosim/settling.py
        - vafts_cosim/stop.py
        - vafts_cosim/supervise.py
      outs:
        - pipelines/runs/${key}

  # a Hydra multirun per sweep; the jobs of the sensitivity and robustness sweeps are ensemble sweeps
  # (experiment=sweep, docs/ensemble.md): runs/<sweep>/<job>/ holds sweep.csv and its recorded lanes, lanes/<i>/
  sweep:
    foreach: ${sweeps}
    do:
      wdir: ..
      cmd: vafts-sim --config-path $PWD/conf -m ${common} ${item} hydra/launcher=joblib hydra.sweep.dir=pipelines/runs/${key} hydra.output_subdir=null
      # the sim stage's dependencies
      deps: *sim_deps
      outs:
        - pipelines/runs/${key}

  # the long-horizon experiment (docs/model.md, Long horizons): the paper loop to divergence or 600 s over q3(0) x step,
  # and each robust adaptive law (D30-D32); long_horizon.json, which the report turns into its section and figure
  long_horizon:
    wdir: ..
    cmd: python -m vafts_cosim.experiments.long_horizon --conf conf --out pipelines/runs/long_horizon ${experiments.long_horizon}
    params:
      - pipelines/params.yaml:
          - experiments
    deps:
      - conf/config.yaml
      - conf/plant
      - conf/sensor
      - conf/controller
      - conf/mismatch
      - conf/outer_loop
      - conf/admittance
      - conf/link
      - conf/device
      - conf/engine
      - conf/graph
      - conf/gains/aftsmc/paper.yaml
      - conf/scenario/paper_q055.yaml
      - conf/remedy/none.yaml
      - conf/remedy/dead_zone.yaml
      - conf/remedy/sigma.yaml
      - conf/remedy/projection.yaml
      - vafts_cosim/__init__.py
      - vafts_cosim/clock.py
      - vafts_cosim/supervise.py
      - vafts_cosim/analysis/__init__.py
      - vafts_cosim/analysis/long_horizon.py
      - vafts_cosim/analysis/verdicts.py
      - vafts_cosim/observers
      - vafts_cosim/results.py
      - vafts_cosim/blocks
      - vafts_cosim/codegen
      - vafts_cosim/config
      - vafts_cosim/errors.py
      - vafts_cosim/controllers
      - vafts_cosim/components
      - vafts_cosim/engines
      - vafts_cosim/experiments/__init__.py
      - vafts_cosim/experiments/fixed_time
      - vafts_cosim/fmu/__init__.py
      - vafts_cosim/fmu/archive.py
      - vafts_cosim/fmu/catalog.py
      - vafts_cosim/fmu/model_description.py
      - vafts_cosim/fmu/spec.py
      - vafts_cosim/hil/__init__.py
      - vafts_cosim/hil/c
      - vafts_cosim/hil/compiled.py
      - vafts_cosim/hil/protocol.py
      - vafts_cosim/interrupts.py
      - vafts_cosim/layout.py
      - vafts_cosim/log
      - vafts_cosim/graph
      - vafts_cosim/models
      - vafts_cosim/paper.py
      - vafts_cosim/paths.py
      - vafts_cosim/settling.py
      - vafts_cosim/stop.py
      - vafts_cosim/experiments/long_horizon.py
    outs:
      - pipelines/runs/long_horizon

  # the gain search on the emulated robot's sensed loop (experiment=tune, docs/model.md D33), its run directory
  # pipelines/tune/<law> (every trial, summary.json) and the result table and the gains file it proposes (and for the
  # AFTSMC its remedy) in reports/tune; conf/gains/<law>/real_robot.yaml and conf/remedy/real_robot.yaml are those
  # files, committed (tests/test_tune.py checks they agree)
  tune_aftsmc:
    wdir: ..
    cmd: vafts-sim experiment=tune controller=aftsmc experiment.tune.report=reports/tune hydra.run.dir=pipelines/tune/aftsmc
      hydra.output_subdir=null log.reproducible=true ${experiments.tune}
    params:
      - pipelines/params.yaml:
          - experiments
    deps:
      - conf/config.yaml
      - conf/plant
      - conf/sensor
      - conf/controller
      - conf/mismatch
      - conf/outer_loop
      - conf/admittance
      - conf/link
      - conf/device
      - conf/engine
      - conf/graph
      - conf/scenario/paper_q055.yaml
      - conf/remedy/none.yaml
      - conf/gains/aftsmc/hardware_1khz.yaml
      - conf/gains/smc/hardware_1khz.yaml
      - conf/scenario/hardware_1khz.yaml
      - conf/scenario/real_robot.yaml
      - conf/remedy/projection.yaml
      - conf/experiment/tune.yaml
      - conf/hydra
      - vafts_cosim/__init__.py
      - vafts_cosim/clock.py
      - vafts_cosim/supervise.py
      - vafts_cosim/analysis/__init__.py
      - vafts_cosim/observers
      - vafts_cosim/results.py
      - vafts_cosim/blocks
      - vafts_cosim/codegen
      - vafts_cosim/config
      - vafts_cosim/errors.py
      - vafts_cosim/controllers
      - vafts_cosim/components
      - vafts_cosim/engines
      - vafts_cosim/experiments/__init__.py
      - vafts_cosim/experiments/fixed_time
      - vafts_cosim/fmu/__init__.py
      - vafts_cosim/fmu/archive.py
      - vafts_cosim/fmu/catalog.py
      - vafts_cosim/fmu/model_description.py
      - vafts_cosim/fmu/spec.py
      - vafts_cosim/hil/__init__.py
      - vafts_cosim/hil/c
      - vafts_cosim/hil/compiled.py
      - vafts_cosim/hil/protocol.py
      - vafts_cosim/interrupts.py
      - vafts_cosim/layout.py
      - vafts_cosim/log
      - vafts_cosim/graph
      - vafts_cosim/models
      - vafts_cosim/paper.py
      - vafts_cosim/paths.py
      - vafts_cosim/settling.py
      - vafts_cosim/stop.py
      - vafts_cosim/experiments/tune.py
      - vafts_cosim/experiments/search.py
      - vafts_cosim/app.py
      - vafts_cosim/preflight.py
      - vafts_cosim/console.py
      - vafts_cosim/run.py
      - vafts_cosim/rundir.py
    outs:
      - pipelines/tune/aftsmc
      - reports/tune/tune_aftsmc_real_robot.md:
          cache: false
      - reports/tune/aftsmc_real_robot.yaml:
          cache: false
      - reports/tune/aftsmc_real_robot_remedy.yaml:
          cache: false

  tune_smc:
    wdir: ..
    cmd: vafts-sim experiment=tune controller=smc experiment.tune.report=reports/tune hydra.run.dir=pipelines/tune/smc
      hydra.output_subdir=null log.reproducible=true ${experiments.tune}
    params:
      - pipelines/params.yaml:
          - experiments
    deps:
      - conf/config.yaml
      - conf/plant
      - conf/sensor
      - conf/controller
      - conf/mismatch
      - conf/outer_loop
      - conf/admittance
      - conf/link
      - conf/device
      - conf/engine
      - conf/graph
      - conf/scenario/paper_q055.yaml
      - conf/remedy/none.yaml
      - conf/gains/aftsmc/hardware_1khz.yaml
      - conf/gains/smc/hardware_1khz.yaml
      - conf/scenario/hardware_1khz.yaml
      - conf/scenario/real_robot.yaml
      - conf/remedy/projection.yaml
      - conf/experiment/tune.yaml
      - conf/hydra
      - vafts_cosim/__init__.py
      - vafts_cosim/clock.py
      - vafts_cosim/supervise.py
      - vafts_cosim/analysis/__init__.py
      - vafts_cosim/observers
      - vafts_cosim/results.py
      - vafts_cosim/blocks
      - vafts_cosim/codegen
      - vafts_cosim/config
      - vafts_cosim/errors.py
      - vafts_cosim/controllers
      - vafts_cosim/components
      - vafts_cosim/engines
      - vafts_cosim/experiments/__init__.py
      - vafts_cosim/experiments/fixed_time
      - vafts_cosim/fmu/__init__.py
      - vafts_cosim/fmu/archive.py
      - vafts_cosim/fmu/catalog.py
      - vafts_cosim/fmu/model_description.py
      - vafts_cosim/fmu/spec.py
      - vafts_cosim/hil/__init__.py
      - vafts_cosim/hil/c
      - vafts_cosim/hil/compiled.py
      - vafts_cosim/hil/protocol.py
      - vafts_cosim/interrupts.py
      - vafts_cosim/layout.py
      - vafts_cosim/log
      - vafts_cosim/graph
      - vafts_cosim/models
      - vafts_cosim/paper.py
      - vafts_cosim/paths.py
      - vafts_cosim/settling.py
      - vafts_cosim/stop.py
      - vafts_cosim/experiments/tune.py
      - vafts_cosim/experiments/search.py
      - vafts_cosim/app.py
      - vafts_cosim/preflight.py
      - vafts_cosim/console.py
      - vafts_cosim/run.py
      - vafts_cosim/rundir.py
    outs:
      - pipelines/tune/smc
      - reports/tune/tune_smc_real_robot.md:
          cache: false
      - reports/tune/smc_real_robot.yaml:
          cache: false

  report:
    wdir: ..
    cmd: vafts-report pipelines/runs --out reports
    deps:
      - pipelines/runs
      - docs/model.md
      - vafts_cosim/__init__.py
      - vafts_cosim/analysis
      - vafts_cosim/blocks
      - vafts_cosim/codegen
      - vafts_cosim/config
      - vafts_cosim/clock.py
      - vafts_cosim/errors.py
      - vafts_cosim/controllers
      - vafts_cosim/layout.py
      - vafts_cosim/log
      - vafts_cosim/graph/__init__.py
      - vafts_cosim/graph/names.py
      - vafts_cosim/models
      - vafts_cosim/observers
      - vafts_cosim/results.py
      - vafts_cosim/paper.py
      - vafts_cosim/paths.py
      - vafts_cosim/rundir.py
      - vafts_cosim/settling.py
    # every file vafts-report writes, listed, so that Table 1 can be DVC metrics and the error curves DVC
    # plots (outputs must not overlap); `dvc metrics show`, `dvc plots show`
    outs:
      - reports/REPORT.md:
          cache: false
      - reports/table1.md:
          cache: false
      - reports/table1.csv:
          cache: false
      - reports/table1.tex:
          cache: false
      - reports/collision.md:
          cache: false
      - reports/collision.csv:
          cache: false
      - reports/collision.tex:
          cache: false
      - reports/collision_velocity.csv:
          cache: false
      - reports/metrics.csv:
          cache: false
      - reports/fixed_time.md:
          cache: false
      - reports/fixed_time.csv:
          cache: false
      - reports/fixed_time.tex:
          cache: false
      - reports/fixed_time_samples.csv:
          cache: false
      - reports/figures:
          cache: false
    metrics:
      - reports/table1.json:
          cache: false
    plots:
      - reports/error_curves:
          cache: false
          x: t
          y: abs_error_3
          x_label: time t [s]
          y_label: joint-3 |e| [rad]
