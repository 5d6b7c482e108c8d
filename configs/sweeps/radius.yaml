# Scalability study the paper defers (end of section 5.1): the effective charging radius (m).
# mcec sweep configs/sweeps/radius.yaml; mcec report runs/sweeps/scaling-radius draws survival rate
# and residual energy against it, per method. Training budget: the quick preset's (400 episodes of
# 500 slots per run). Wall time on 2 cores: docs/reproduce.md.
name: scaling-radius
description: Survival and residual energy against the effective charging radius (m), paper scenario otherwise.
preset: paper
grid:
  charging.radius_m: [5.0, 10.0, 20.0, 40.0]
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
