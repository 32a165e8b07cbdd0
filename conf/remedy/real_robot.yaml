# @package controller.remedy
# the AFTSMC's robust adaptive law on the emulated robot's sensed loop (docs/model.md D32, D33), found by
#   vafts-sim experiment=tune controller=aftsmc experiment.search.trials=160 experiment.tune.duration=15
defaults:
  - none
  - _self_

kind: projection
theta_max: 0.004343844701085059
