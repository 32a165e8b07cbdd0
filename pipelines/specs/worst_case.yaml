# Effective config of the pipeline run worst_case, written by the specs stage of pipelines/dvc.yaml
# from pipelines/params.yaml and conf/ (do not edit): DVC reruns the run when this file changes.
run: worst_case
command: vafts-sim engine=native log.reproducible=true experiment=worst_case experiment.search.trials=256
  controller=aftsmc sim.step=2.0e-05
config_sha256: 648de542fbee776b0578d5de86714424d39bb5cdffee9684345fa4950bd5b6c6
ignored:
- controller.smc
- link
- device
- sim.isolate
- log.check_space
- experiment.record
config:
  plant:
    k:
    - 0.001798
    - 0.000864
    - 0.000486
    - 0.002766
    - 0.000308
    - 0.002526
    - 0.000652
    - 0.164158
    - 0.09405
    - 0.117294
    disturbance:
      amplitude: 0.05235987755982989
      frequency: 1.0
    link_lengths:
    - 0.135
    - 0.135
    friction:
      enabled: false
      viscous:
      - 0.002
      - 0.002
      - 0.002
      coulomb:
      - 0.01
      - 0.01
      - 0.01
      velocity: 0.01
      scale: 1.0
    end_stops:
      enabled: false
      lower:
      - -0.98
      - 0.0
      - -0.81
      upper:
      - 0.98
      - 1.75
      - 1.25
      stiffness: 1000.0
      damping: 1.0
  sensor:
    counts: 15000
    estimate: true
    cutoff: 19.1
    delay: 1
  controller:
    law: aftsmc
    switching_form: continuous
    adaptation: scalar
    remedy:
      kind: none
      delta: 0.01
      sigma: 0.1
      theta_max: 1.0
    torque_limit:
    - 1000000.0
    - 1000000.0
    - 1000000.0
    model:
      k:
      - 0.001798
      - 0.000864
      - 0.000486
      - 0.002766
      - 0.000308
      - 0.002526
      - 0.000652
      - 0.164158
      - 0.09405
      - 0.117294
      link_lengths:
      - 0.135
      - 0.135
      mismatch:
        kind: none
        size: 0.0
        seed: 0
        direction:
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
        - 1.0
    aftsmc:
      kc1:
      - 1.5
      - 1.5
      - 1.5
      kc2:
      - 2.0
      - 2.0
      - 2.0
      alpha: 0.7
      beta: 1.1
      eps: 0.3
      kp: 10.0
      k_robust: 8.0
      a: 2.0
      zeta: 2.3333333333333335
      eta: 0.75
      k1:
      - 3.0
      - 3.0
      - 3.0
      k2:
      - 3.0
      - 3.0
      - 3.0
  outer_loop:
    mode: none
    params:
      mass: 0.5
      damping: 10.0
      damping_min: 2.0
      damping_max: 40.0
      acc_min: 0.05
      acc_max: 5.0
      force_ref: 1.0
  scenario:
    name: paper_q055
    task_space: joint
    q0:
    - 0.8136724972797564
    - 0.8136724972797564
    - 0.55
    qd0:
    - 0.0
    - 0.0
    - 0.0
    reference:
      offset:
      - 0.6391395720803235
      - 0.6391395720803235
      - 0.6391395720803235
      amplitude:
      - 0.17453292519943295
      - 0.17453292519943295
      - 0.17453292519943295
      omega:
      - 3.141592653589793
      - 3.141592653589793
      - 3.141592653589793
      phase:
      - 0.0
      - 0.0
      - 0.0
    contact:
      enabled: false
      normal:
      - 0.0
      - 0.0
      - 1.0
      offset: 1.0
      stiffness: 0.0
      damping: 0.0
  engine:
    name: native
    ordering: gauss_seidel
    chunk: 2000
    compiled: true
    ring: 16384
  ensemble:
    width: auto
    slots: 256
    periods: 2000
    backend: local
    workers: null
    address: null
  sim:
    step: 2.0e-05
    duration: 10.0
    substeps: 1
    minor_tol: 0.0
    torque_abort: 10000.0
    on_discard: stop
    max_halvings: 4
    math: libm
  log:
    every: 50
    encoding: ros2
    reproducible: true
    progress_after: 3.0
    progress_every: 10.0
    live: false
    live_host: 127.0.0.1
    live_port: 8765
    live_every: 20
    live_rate: 1.0
    live_wait: 0.0
  graph:
    name: paper_native
    components:
      plant:
        kind: native
        path: null
        model: plant
        link: null
        step_multiple: 1
        parameters_from: plant
        parameters: {}
      wall:
        kind: native
        path: null
        model: wall
        link: null
        step_multiple: 1
        parameters_from: wall
        parameters: {}
      controller:
        kind: native
        path: null
        model: controller
        link: null
        step_multiple: 1
        parameters_from: controller
        parameters: {}
    connections:
    - src: plant.ee_position
      dst: wall.ee_position
      delay: 0
    - src: plant.ee_velocity
      dst: wall.ee_velocity
      delay: 0
    - src: plant.q
      dst: controller.q
      delay: 0
    - src: plant.qd
      dst: controller.qd
      delay: 0
    - src: wall.force
      dst: controller.force
      delay: 0
    - src: wall.force
      dst: plant.force
      delay: 0
    - src: controller.tau
      dst: plant.tau
      delay: 0
    limits: []
    open_inputs:
      controller.x_r: 0.0
      controller.xd_r: 0.0
      controller.xdd_r: 0.0
  experiment:
    name: worst_case
    samples: 256
    sampler:
      kind: sobol
      seed: 0
      position:
      - - -0.98
        - 0.98
      - - 0.0
        - 1.75
      - - -0.81
        - 1.25
      velocity:
      - - -2.0
        - 2.0
      - - -2.0
        - 2.0
      - - -2.0
        - 2.0
    point: null
    search:
      trials: 256
      batch: 32
      sampler: tpe
      seed: 0
      startup: null
    axes: []
    tune: null
    after: 0.0
    after_t_max: 1.0
    halvings: 3
    shards: 1
    shard: 0
    worst_logs: 0
    convergence: 16
  export_ssp: null
