# Effective config of the pipeline sweep collision_step, written by the specs stage of pipelines/dvc.yaml
# from pipelines/params.yaml and conf/ (do not edit): DVC reruns the sweep when this file changes.
sweep: collision_step
jobs:
- run: collision_step/0
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=4e-05
  config_sha256: 03ca97a034bc56cb9d1fb7ad1b77837a31978583f4b741902322c0583bc0d01a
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 4.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/1
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=2e-05
  config_sha256: b4e3c62b8480d9dfed4fc14d4e1125af524defad19e5f0dfbaa57a7c0159aad8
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 2.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/2
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=1e-05
  config_sha256: e83c75527c230eaf8902a8b6952ad84ed77ef325d25ad1c362fc1266cca66d13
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 1.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/3
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=vac sim.step=5e-06
  config_sha256: 850b8a37309c77a35e55e7ce83e9f98f1def63764cada28e767be64f1033f678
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 5.0e-06
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/4
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=4e-05
  config_sha256: 72a10d45c191934df2e72c015fe19596c29f95a80e7ad2372714f58c9a5a26f9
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 4.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/5
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=2e-05
  config_sha256: 6364ad2c6bbe629fa29cb5f4b6a77424bd825212e09370dd984307707b6dce3d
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 2.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/6
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=1e-05
  config_sha256: 3f6240341120bf17a18f48722a0c5a37350e09b4bc78a825ff743f210f1bcc5f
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 1.0e-05
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
- run: collision_step/7
  command: vafts-sim engine=native log.reproducible=true scenario=collision controller=aftsmc
    sim.duration=3.0 log.every=200 outer_loop=fixed_admittance sim.step=5e-06
  config_sha256: cb9335959c237a653e2a6add3696a88de17cb145ade2b3d513ccc28ceae8eca5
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
    ensemble:
      width: auto
      slots: 256
      periods: 2000
      backend: local
      workers: null
      address: null
    sim:
      step: 5.0e-06
      duration: 3.0
      substeps: 1
      minor_tol: 0.0
      torque_abort: 1000.0
      on_discard: stop
      max_halvings: 4
      math: libm
    log:
      every: 200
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
    experiment: null
    export_ssp: null
