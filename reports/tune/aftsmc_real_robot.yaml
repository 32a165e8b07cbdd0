# aftsmc gains of the emulated robot's sensed loop (scenario=real_robot_tuned), found by
#   vafts-sim experiment=tune controller=aftsmc experiment.search.trials=160 experiment.tune.duration=15
# (docs/model.md D33: tpe on conf/experiment/tune.yaml, objective 0.007116; with remedy=projection (conf/remedy/real_robot.yaml))
kc1:
- 44.78815301414658
- 44.78815301414658
- 44.78815301414658
kc2:
- 59.71753735219544
- 59.71753735219544
- 59.71753735219544
alpha: 0.7
beta: 1.1
eps: 0.3
kp: 0.01488300970829369
k_robust: 0.10194408824821902
a: 0.0
zeta: 2.3333333333333335
eta: 0.75
k1:
- 0.01876663007631466
- 0.01876663007631466
- 0.01876663007631466
k2:
- 0.009145774176049616
- 0.009145774176049616
- 0.009145774176049616
