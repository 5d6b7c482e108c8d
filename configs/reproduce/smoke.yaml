# mcec reproduce --preset smoke: the whole pipeline in about a minute on 2 cores (docs/reproduce.md).
# Training is far too short to learn anything: this checks the machinery, not the paper's claims.
# Learned methods train on 100-slot episodes; every method is evaluated on the paper's 500-slot
# episodes. Numbers use YAML floats with a dot (1.0e-3, not 1e-3).
name: reproduce-smoke
description: Smoke test of the paper's evaluation (section 5.2) with a tiny training budget.
preset: paper
train_env:
  scenario.episode_steps: 100
train:
  episodes: 32
  num_envs: 8
  warmup_steps: 800
  batch_size: 128
  buffer_size: 20000
  eval_interval: 16
  eval_episodes: 4
  checkpoint_interval: 0
  keep_checkpoints: 1
  tensorboard: false
eval:
  seeds: 5
methods: [maddpg, iddpg, partition-greedy, kmeans, two-layer, njnp, edf, idle, random]
seeds: [0, 1]
