# All methods on the stressed preset (configs/stressed.yaml: supply barely meets demand), with the
# quick preset's training budget. Same as `mcec reproduce --preset quick --env stressed`.
name: stressed
description: The paper's comparison on the stressed preset.
preset: stressed
train:
  episodes: 400
  num_envs: 8
  eval_interval: 100
  eval_episodes: 8
  checkpoint_interval: 0
  keep_checkpoints: 1
  save_buffer: false
  tensorboard: true
eval:
  seeds: 10
methods: [maddpg, iddpg, partition-greedy, kmeans, two-layer, njnp, edf, idle, random]
seeds: [0, 1, 2]
