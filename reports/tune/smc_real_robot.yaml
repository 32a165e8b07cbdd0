# smc gains of the emulated robot's sensed loop (scenario=real_robot_tuned), found by
#   vafts-sim experiment=tune controller=smc experiment.search.trials=160 experiment.tune.duration=15
# (docs/model.md D33: tpe on conf/experiment/tune.yaml, objective 0.00723)
slope:
- 166.78596599317058
- 166.78596599317058
- 166.78596599317058
kd:
- 0.04866313768159097
- 0.04866313768159097
- 0.04866313768159097
ks:
- 0.03068967384933957
- 0.03068967384933957
- 0.03068967384933957
phi: 0.09585320261914262
