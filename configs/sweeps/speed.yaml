# Scalability study the paper defers (end of section 5.1): the UAV flight speed V_max (m/s).
# mcec sweep configs/sweeps/speed.yaml; mcec report runs/sweeps/scaling-speed draws survival rate
# and residual energy against it, per method. Training budget: the quick preset's (400 episodes of
# 500 slots per run). Wall time on 2 cores: docs/reproduce.md.
name: scaling-speed
description: Survival and residual energy against the UAV flight speed V_max (m/s), paper scenario otherwise.
preset: paper
grid:
  uav.max_speed_mps: [5.0, 10.0, 15.0, 20.0]
train:
  episodes: 400
  num_envs: 8
  eval_interval: 100
  eval_episodes: 8
  checkpoint_interval: 0
  keep_checkpoints: 1
  save_buffer: false
  tensorboard: false
eval:
  seeds: 10
  trajectory: false
methods: [maddpg, iddpg, partition-greedy, kmeans, two-layer, njnp, edf]
seeds: [0, 1, 2]
