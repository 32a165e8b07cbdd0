# @package _global_
# The emulated robot of real_robot with gains tuned on its sensed loop, as the paper adjusted its parameters on the
# robot (Section 6.2; docs/model.md D33): conf/gains/{aftsmc,smc}/real_robot.yaml, found by
# `vafts-sim experiment=tune controller=aftsmc|smc` (pipelines/dvc.yaml stages tune_aftsmc, tune_smc), with the robust adaptive
# law that search chose for the AFTSMC (conf/remedy/real_robot.yaml: projection, D32; the SMC has no Theta).
defaults:
  - real_robot
  - override /gains/aftsmc@controller.aftsmc: real_robot
  - override /gains/smc@controller.smc: real_robot
  - override /remedy: real_robot
  - _self_

scenario:
  name: real_robot_tuned
