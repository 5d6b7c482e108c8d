# mcec reproduce --preset paper: Table 1's full budget, K = 5000 episodes of T = 500 slots per
# run, 5 training seeds per learned method, 20 held-out seeds. About 4 hours on 2 idle cores (8 h
# on a shared one) and 4 GB of checkpoints (docs/reproduce.md). An interrupted run continues
# exactly from its last checkpoint (every 250 episodes, replay buffer included).
name: reproduce-paper
description: The paper's evaluation (section 5.2) with the Table 1 training budget.
preset: paper
train:
  actor_lr: 1.0e-4        # Table 1: alpha
  critic_lr: 1.0e-3       # Table 1: beta
  gamma: 0.95
  tau: 0.01
  buffer_size: 100000
  batch_size: 256
  episodes: 5000
  eval_interval: 250
  eval_episodes: 16
  checkpoint_interval: 250
  keep_checkpoints: 1
  save_buffer: true
  tensorboard: true
# Every method also plays 5 held-out node maps (docs/reproduce.md, 'Held-out layouts'); the
# tuned heuristics are those of mcec tune on training seeds and maps (docs/baselines.md).
tuned: ../tuned/paper-avg_residual_energy_j.yaml
eval:
  seeds: 20
  layouts: 5
methods: [maddpg, iddpg, partition-greedy, kmeans, two-layer, njnp, edf, idle, random,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2, 3, 4]
