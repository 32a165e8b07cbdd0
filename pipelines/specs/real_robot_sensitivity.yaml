# Effective config of the pipeline sweep real_robot_sensitivity, written by the specs stage of pipelines/dvc.yaml
# from pipelines/params.yaml and conf/ (do not edit): DVC reruns the sweep when this file changes.
sweep: real_robot_sensitivity
jobs:
- run: real_robot_sensitivity/0
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=0
    controller.model.mismatch.size=0
  config_sha256: e8a1fbb5ce22d7e748df4c822f650d4e8c0b6f0b44e73370d66244ffb65a7ecf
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/1
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=0
    controller.model.mismatch.size=0.1
  config_sha256: 8db70374503569bfc7d0d53a64216d1952419c9afe95d087861450b7b60b55ec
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/2
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=0
    controller.model.mismatch.size=0.2
  config_sha256: 70025933adb0b6330e6e0a9893fe9c61b361e59aac9259e7cd3ca68c5bc8a7bf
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/3
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=0
    controller.model.mismatch.size=0.3
  config_sha256: 7022a572811c3c7b12656dc093b07c23e3d6cbec1ce18bd26b45ebd86ab87c1d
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/4
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=1
    controller.model.mismatch.size=0
  config_sha256: 98295bc827abd9e25e1510b8351f741b91f50918e77ec982d4cfc6a7bad26eb7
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
        enabled: true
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
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/5
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=1
    controller.model.mismatch.size=0.1
  config_sha256: c7e73ff31e05251a24672b06a568c6a2336cb059521942765e08d59fd91d6306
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
        enabled: true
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
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/6
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=1
    controller.model.mismatch.size=0.2
  config_sha256: 5e130cb7c83492c67de0e7f8efbe064297362cfff7fcfd3b9591b046e5fb06d7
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
        enabled: true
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
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/7
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=1
    controller.model.mismatch.size=0.3
  config_sha256: f934fef1ba49901095a12d5d60a22e3fe0d186f0d4756abfb6e437e080c6e008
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
        enabled: true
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
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/8
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=2
    controller.model.mismatch.size=0
  config_sha256: d6a590963669ae3f573339fea6313fcd39a8da64b728d0936d47d4a0c2467354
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/9
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=2
    controller.model.mismatch.size=0.1
  config_sha256: 3abe2fa1852e7582d5ca6633be9a2ac9015823ec529417221228d655587ba34b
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/10
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=2
    controller.model.mismatch.size=0.2
  config_sha256: 7cd8aaa6da9d7811ed2cee4dcec68039ac90aa783fa30723d1448c2bd155d058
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/11
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=2
    controller.model.mismatch.size=0.3
  config_sha256: b158b03825a3afe45234140d468130895e95ca773ccd7538d923032442f88821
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/12
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=4
    controller.model.mismatch.size=0
  config_sha256: c873d3b7eecea772de79fa3b9cc71922413d6df02cfbe518928d70a100479ab7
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/13
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=4
    controller.model.mismatch.size=0.1
  config_sha256: 84de6263ce980b9add34600c385006198a4ff15bf9c560719c01a30b869eebe3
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/14
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=4
    controller.model.mismatch.size=0.2
  config_sha256: 237db406fedffcf4e5ec720a915ed6b845e960b5fd874751ea8a6410c46f699d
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/15
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=aftsmc plant.friction.scale=4
    controller.model.mismatch.size=0.3
  config_sha256: 6b4cc2b81ac45565d505303966c2fdc0b375138d4cd1fd4ef2d844f8ace9acfe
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/16
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=0
    controller.model.mismatch.size=0
  config_sha256: 2b1cfcbd703f6b7bf8beded24f1e6d17470e1a81fc9448d823101433c3272b42
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/17
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=0
    controller.model.mismatch.size=0.1
  config_sha256: 19c6b6f816f41dc7ce3a5ec0c49578f5740a87085f5539036a642c844a3b5599
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/18
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=0
    controller.model.mismatch.size=0.2
  config_sha256: 71e727776cd380b0a7a8b1f5288872c430c585c5ab43474d565a853c7e702ce1
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/19
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=0
    controller.model.mismatch.size=0.3
  config_sha256: b76baeef8da1c1d0a74a693611b572fc852205d64ab6e7e3844c8fae1092a566
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 0.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/20
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=1
    controller.model.mismatch.size=0
  config_sha256: a710e1badc8fc46284ebdc60fd12a1efd5eaa44e7060540b25d0acfe594701b6
  ignored:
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
        enabled: true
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
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/21
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=1
    controller.model.mismatch.size=0.1
  config_sha256: 4897f84a1d269ae0fceaf741bbf590ac3fa1e1151d66637678d76f5a2eb8e458
  ignored:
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
        enabled: true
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
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/22
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=1
    controller.model.mismatch.size=0.2
  config_sha256: a2628088734c89fdd61ea22751646995442ce0e9fa9ebb2209d06efb7fcb45ed
  ignored:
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
        enabled: true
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
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/23
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=1
    controller.model.mismatch.size=0.3
  config_sha256: 721bdf8b4efc2d741178916f32fa325781d4e6e6340a4cdd808c7b4354741902
  ignored:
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
        enabled: true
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
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/24
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=2
    controller.model.mismatch.size=0
  config_sha256: 38f79683ea8e5b162d2045676ecc29c964143d881d4a2dd33690d5b4566facb2
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/25
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=2
    controller.model.mismatch.size=0.1
  config_sha256: 8c30487eb6136d9be823ace6d9ee4d8681d39410e90de53797a8b5378bf25a65
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/26
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=2
    controller.model.mismatch.size=0.2
  config_sha256: 5cbcba0bb457268da2036ef9efae78f4aaa771d44452df048513f31e4e41a0bb
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/27
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=2
    controller.model.mismatch.size=0.3
  config_sha256: 97aed04f72e720f7f8f4ee82eecccc8dff6fdf136a1b2241e5b6fd326176861d
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 2.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/28
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=4
    controller.model.mismatch.size=0
  config_sha256: 0e71a9ea14e0091e6a6f96729c6710314d84192b456e21085ca8393fef82b4e9
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/29
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=4
    controller.model.mismatch.size=0.1
  config_sha256: a3c7993ff0a9a1ed694a4a99ed43616f11683a5e47b3e13bae5bb596ce531561
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.1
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/30
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=4
    controller.model.mismatch.size=0.2
  config_sha256: 590c30d0cf38ce320c35aae92d05f4cdee78808ccd0d8d8facd817bc42232dec
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.2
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
- run: real_robot_sensitivity/31
  command: vafts-sim engine=native log.reproducible=true scenario=real_robot scenario.name=real_robot_sensitivity
    outer_loop=none sim.duration=20.0 log.every=5 controller=smc plant.friction.scale=4
    controller.model.mismatch.size=0.3
  config_sha256: 6220085ba42440657be280e09c9af8925ca0b8faf40a7eb2da6a535e3ce6a7d0
  ignored:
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
        enabled: true
        viscous:
        - 0.002
        - 0.002
        - 0.002
        coulomb:
        - 0.01
        - 0.01
        - 0.01
        velocity: 0.01
        scale: 4.0
      end_stops:
        enabled: true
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
      law: smc
      switching_form: continuous
      adaptation: scalar
      torque_limit:
      - 0.4455
      - 0.4455
      - 0.4455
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
          kind: seeded
          size: 0.3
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
        - 30.0
        - 30.0
        - 30.0
        kc2:
        - 40.0
        - 40.0
        - 40.0
        alpha: 0.7
        beta: 1.1
        eps: 0.3
        kp: 0.3
        k_robust: 0.1
        a: 0.0
        zeta: 2.3333333333333335
        eta: 0.75
        k1:
        - 0.1
        - 0.1
        - 0.1
        k2:
        - 0.003
        - 0.003
        - 0.003
      smc:
        slope:
        - 150.0
        - 150.0
        - 150.0
        kd:
        - 0.6
        - 0.6
        - 0.6
        ks:
        - 0.1
        - 0.1
        - 0.1
        phi: 1.0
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
      name: real_robot_sensitivity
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
    sim:
      step: 0.001
      duration: 20.0
      substeps: 10
      minor_tol: 0.0
      torque_abort: 1000.0
    log:
      every: 5
      encoding: ros2
      reproducible: true
      progress_after: 3.0
    graph:
      name: robot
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
        sensor:
          kind: native
          path: null
          model: sensor
          link: null
          step_multiple: 1
          parameters_from: sensor
          parameters: {}
      connections:
      - src: plant.ee_position
        dst: wall.ee_position
        delay: 0
      - src: plant.ee_velocity
        dst: wall.ee_velocity
        delay: 0
      - src: plant.q
        dst: sensor.q
        delay: 0
      - src: plant.qd
        dst: sensor.qd
        delay: 0
      - src: sensor.q
        dst: controller.q
        delay: 0
      - src: sensor.qd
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
