# mcec reproduce --preset quick: the paper's comparison with 400 training episodes per run
# (8% of Table 1's K = 5000) on the full 500-slot episodes, 3 training seeds, 10 held-out seeds.
# 12-15 min on 2 idle cores, about 27 min on a shared one (docs/reproduce.md). Algorithm
# settings are the trainer's defaults.
name: reproduce-quick
description: The paper's evaluation (section 5.2) with a short training budget.
preset: paper
train:
  episodes: 400
  num_envs: 8
  eval_interval: 100
  eval_episodes: 8
  checkpoint_interval: 0   # only the final one, without the replay buffer: small on disk
  keep_checkpoints: 1
  save_buffer: false
  tensorboard: true
# Every method also plays 5 held-out node maps (docs/reproduce.md, 'Held-out layouts'); the
# tuned heuristics are those of mcec tune on training seeds and maps (docs/baselines.md).
tuned: ../tuned/paper-avg_residual_energy_j.yaml
eval:
  seeds: 10
  layouts: 5
methods: [maddpg, iddpg, partition-greedy, kmeans, two-layer, njnp, edf, idle, random,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
