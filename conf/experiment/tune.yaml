# @package _global_
# The gain search on the emulated robot's sensed loop (docs/model.md D33; docs/ensemble.md):
#   vafts-sim experiment=tune controller=aftsmc|smc
# scenario=real_robot (graph=robot: encoders, velocity estimate, one-tick delay; friction, end stops, 10 % seeded
# mismatch, 1 kHz hold, torques saturated at 0.4455 N.m). Optuna asks `search.batch` trials at a time; every trial
# runs each case (a mismatch seed x a friction level) for `duration`, scored after `settle`, and the batch's trials x
# cases are the lanes of one ensemble call. The objective is the mean over the cases. The best trial and the
# configured (exact-state) gains are then run on the tuning and the held-out seeds, also as lanes. Results in the run
# directory: tune.md (the result table), trials.csv (every trial's point and J), <law>_real_robot.yaml (the gains
# file it proposes; for the AFTSMC also aftsmc_real_robot_remedy.yaml) and summary.json.
defaults:
  - override /scenario: real_robot
  - _self_

experiment:
  name: tune
  search:
    # the same budget for both laws; TPE (multivariate, constant liar) or CMA-ES, seeded
    trials: 160
    batch: 16
    sampler: tpe
    seed: 0
    startup: 24
  tune:
    # the cases a trial averages over, and the held-out seeds that check the chosen gains (never seen in the search)
    seeds: [0, 1, 2]
    held_out_seeds: [10, 11, 12, 13]
    frictions: [1.0, 2.0]
    duration: 15.0
    settle: 5.0
    # the chosen gains are also run for this long on the held-out seeds [s]: longer than the cases, to show Theta
    # settled
    check_duration: 60.0
    # objective J = max|e3| after settle [rad] + saturation_weight x (fraction of ticks after settle with a torque at
    # its limit) + variation_weight x (total variation of tau3 per second after settle [N.m/s]); a trial whose mean
    # saturated fraction exceeds max_saturated pays infeasible_cost x the excess, a diverged case scores diverged_cost
    saturation_weight: 0.01
    variation_weight: 1.0e-4
    max_saturated: 0.01
    infeasible_cost: 1.0
    diverged_cost: 10.0
    # the gains of each law's sliding surface per unit of `surface`: the AFTSMC's scale the paper's Kc1, Kc2
    # (conf/gains/aftsmc/paper.yaml), the SMC's the baseline's slope (conf/gains/smc/baseline.yaml)
    surface:
      aftsmc: {kc1: 1.5, kc2: 2.0}
      smc: {slope: 5.0}
    # the searched gains of each law: name -> [low, high], sampled on a log scale; a name is `surface`, a gain of
    # controller.<law> (a vector gain takes one value on every joint) or a key of controller.remedy
    space:
      aftsmc:
        surface: [1.0, 40.0]
        kp: [0.01, 1.0]
        k_robust: [0.003, 0.3]
        k1: [0.01, 0.3]
        k2: [1.0e-4, 0.03]
        # the bound of the projection (docs/model.md D32): on the sensed loop Theta' = sum rho_i stays large (the
        # velocity estimate's noise keeps |s| up), so an unbounded or leaking Theta grows past the torque limit after
        # the cases' horizon (the sigma-modification did, by 30 s); the projection bounds it by construction
        theta_max: [1.0e-3, 0.1]
      smc:
        surface: [1.0, 40.0]
        kd: [0.01, 1.0]
        ks: [0.003, 0.3]
        phi: [0.01, 3.0]
    # the AFTSMC's robust adaptive law during the search (conf/remedy), whose bound theta_max is searched
    remedy: projection
    report: null
