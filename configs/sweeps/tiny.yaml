# A tiny sweep for the tests and for trying the machinery: seconds on 2 cores.
name: tiny
description: Two learned methods and two heuristics on 20-slot episodes.
preset: paper
env:
  scenario.episode_steps: 20
train:
  episodes: 4
  num_envs: 2
  warmup_steps: 40
  batch_size: 32
  buffer_size: 2000
  utd_ratio: 0.5
  eval_interval: 0
  eval_episodes: 2
  checkpoint_interval: 0
  tensorboard: false
  network:
    actor_hidden: [16, 16]
    critic_hidden: [16, 16]
eval:
  seeds: 3
methods: [maddpg, iddpg, njnp, kmeans]
seeds: [0, 1]
