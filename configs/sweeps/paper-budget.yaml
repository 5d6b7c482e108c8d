# Issue 28, run 1: the paper's method as specified, at the paper's budget. Written, with its
# hypothesis and seeds, before any of its runs started (2026-12-22).
# MCEC-MADDPG and IDDPG with the trainer's defaults (Table 1: alpha 1e-4, beta 1e-3, gamma 0.95,
# tau 0.01, buffer 1e5, batch 256, MLP actors on eq. 11 observations, velocity actions,
# joint-observation critics for MADDPG and local ones for IDDPG, the eq. 14 reward) for
# K = 5000 episodes of T = 500 slots, 3 training seeds each, on the paper's fixed map.
# Update ratio: the trainer's default utd_ratio = 0.125, one update per 8 transitions (8 envs
# step together, so one update per batched step); Algorithm 1 updates once per step of its
# single env. Every method then plays the same 10 held-out seeds on 5 held-out node maps, and
# the fixed map beside them. Diagnostics per evaluation (eval.csv, TensorBoard): energy
# delivered, the fraction of slots with charging, the distance to the nearest needy node, and
# the critic's Q against the realised discounted return.
#   mcec sweep configs/sweeps/paper-budget.yaml --workers 2   # about 50 min per run on one core
#   mcec report runs/sweeps/paper-budget
name: paper-budget
description: The paper's MCEC-MADDPG and IDDPG, as specified, at K = 5000 episodes, on held-out node maps.
preset: paper
tuned: ../tuned/paper-avg_residual_energy_j.yaml
hypothesis:
  claim: >-
    MCEC-MADDPG as specified, trained for the paper's K = 5000 episodes, learns to charge: its
    held-out survival rate is above that of idle (UAVs that never move, so never charge).
  metric: survival_rate
  comparison: >-
    maddpg minus idle, paired on the same 50 held-out episodes (5 maps x 10 seeds); IDDPG, the
    paper's reported 87.5 % and the best tuned heuristic beside it, not tested
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus idle's
    mean over the shared episodes)
  alpha: 0.05
  baseline: idle
train:
  episodes: 5000
  eval_interval: 250
  eval_episodes: 16
  checkpoint_interval: 250
  keep_checkpoints: 1
  save_buffer: true
  tensorboard: true
  # What these runs trained with (the trainer's default until 2026-12-22, when it became
  # opt-in; equal to the default update to rounding). Added after the runs, to keep their ids.
  hand_backward: true
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [maddpg, iddpg, idle, random, partition-greedy, kmeans, two-layer, njnp, edf,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
