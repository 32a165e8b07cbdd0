# @package _global_
# A sweep over lane keys of the graph (docs/ensemble.md): every lane one run of the graph, all in the ensemble.
#   vafts-sim experiment=sweep 'experiment.axes=["controller.aftsmc.kp=8,10,12","plant.friction.scale=interval(0,2)"]'
# Grid axes (a,b,c or range(...)) are crossed; interval(low,high) axes are sampled together, experiment.samples
# points of experiment.sampler (kind, seed). Results: sweep.csv (one row per lane) and summary.json.
# experiment.record=[0,5] (lane positions, or all) logs those lanes as single runs: lanes/<i>/run.mcap, summary.json.
defaults:
  - fixed_time
  - _self_

experiment:
  name: sweep
  samples: 64
  axes: []
  # max and mean |e| over t >= after [s] (5 s: the paper's real-robot figures, vafts_cosim.paper)
  after: 5.0
  # lane positions to log as single runs (lanes/<i>/: run.mcap every log.every, rosbag2 metadata.yaml, summary.json):
  # a list, or all
  record: []
sim:
  # the single run's limit (conf/config.yaml), not the fixed-time experiment's
  torque_abort: 1.0e3
