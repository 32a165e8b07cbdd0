# Effective config of the pipeline sweep collision_step, written by the specs stage of pipelines/dvc.yaml
# from pipelines/params.yaml and conf/ (do not edit): DVC reruns the sweep when this file changes.
sweep: collision_step
jobs:
- run: collision_step/0
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=4e-05
  config_sha256: d8ed87e786dada04d494d77bc4f9aabe5649777414b145ee88f5fb3e9123afc0
  ignored:
  - controller.smc
  - link
  - device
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
      mode: vac
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 4.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/1
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=2e-05
  config_sha256: 0dd69bf29ed9cc3abc2deea4406daae29410e9fd093ea769e4552c5500ae035d
  ignored:
  - controller.smc
  - link
  - device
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
      mode: vac
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 2.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/2
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=1e-05
  config_sha256: b29349636a4795e2e8dcba361b36168bb5f53bdfc6e808bb04502a25689e4e1b
  ignored:
  - controller.smc
  - link
  - device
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
      mode: vac
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 1.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/3
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=5e-06
  config_sha256: 5ea1f3355f929cd27a912cbbc0f2b317fc2c47dd53dfd6645890c26b8dbbe3d3
  ignored:
  - controller.smc
  - link
  - device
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
      mode: vac
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 5.0e-06
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/4
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=4e-05
  config_sha256: cf4ee0e67d56a8bc531dd7c4513cde77227668bcbcf31578cb8060a7a650401d
  ignored:
  - controller.smc
  - link
  - device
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
      mode: fixed_admittance
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 4.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/5
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=2e-05
  config_sha256: 15e90fa042af0422601e7b4714ad5ceaa497f31de00d48b21c279d4393fd0cb0
  ignored:
  - controller.smc
  - link
  - device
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
      mode: fixed_admittance
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 2.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/6
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=1e-05
  config_sha256: 274e30d5dbdebea4d8cb50addfdf4003b959f4580abb04c3e9616069f8911432
  ignored:
  - controller.smc
  - link
  - device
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
      mode: fixed_admittance
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 1.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
- run: collision_step/7
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=5e-06
  config_sha256: 469250c7c50493d380d299563467b232d27e2e508a17be206dfe004096eb5e19
  ignored:
  - controller.smc
  - link
  - device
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
      mode: fixed_admittance
      params:
        mass: 0.5
        damping: 10.0
        damping_min: 2.0
        damping_max: 40.0
        acc_min: 0.05
        acc_max: 5.0
        force_ref: 1.0
    scenario:
      name: collision
      task_space: cartesian
      q0:
      - 0.8136724972797564
      - 0.8136724972797564
      - 0.8136724972797564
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
        enabled: true
        normal:
        - 1.0
        - 0.0
        - 0.0
        offset: -0.1
        stiffness: 2000.0
        damping: 5.0
    engine:
      name: native
      ordering: gauss_seidel
      chunk: 2000
      compiled: true
      ring: 16384
    sim:
      step: 5.0e-06
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 200
      encoding: ros2
      reproducible: true
      progress_after: 3.0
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
    experiment: null
    export_ssp: null
