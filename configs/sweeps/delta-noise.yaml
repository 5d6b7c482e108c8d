# Issue 28: the smallest change found so far that makes the velocity-action MADDPG learn to charge
# from scratch, tried on the paper's setting. Written, with its hypothesis and seeds, before any
# of its runs started (2026-12-22).
# Evidence behind it (exploratory, results/tiny-explore): on the tiny known-answer task (one UAV,
# one node, charging at any speed within 30 m, T = 50), neither Ornstein-Uhlenbeck noise nor noise
# held at sigma 0.3 made the trainer learn at 200 m (deterministic policy: 0-26 J delivered at the
# end, 3 seeds each); the delta reward (reward.avg_mode delta, avg_weight 100) learned to fill the
# node (488 J) and then lost it again as the noise annealed (1 of 3 seeds kept it); both together
# filled it on 3 of 3 seeds at 200 m and on 1 of 3 (235 J and 40 J for the others) at 1000 m.
# The method: MCEC-MADDPG with the trainer's defaults except (1) the delta reward during training
# (train_env; a departure, named "delta reward") and (2) the exploration noise xi of eq. 16 held
# at sigma 0.3 instead of annealed to 0.05 (the paper gives no noise process; a hyperparameter,
# listed in the Methods table). K = 1000, 3 training seeds, the paper's fixed map; every method
# plays 10 held-out seeds x 5 held-out node maps and the fixed map, in the paper's environment
# (the level reward of eq. 14 for the reported reward).
#   mcec sweep configs/sweeps/delta-noise.yaml --workers 2   # about 12 min per run on one core
#   mcec report runs/sweeps/delta-noise
name: delta-noise
description: MCEC-MADDPG trained with the delta reward and non-annealed exploration noise, K = 1000, on held-out node maps.
preset: paper
tuned: ../tuned/paper-avg_residual_energy_j.yaml
hypothesis:
  claim: >-
    MADDPG [delta reward] with exploration noise held at sigma 0.3, trained for 1000 episodes on
    the paper's setting, learns to charge: on held-out episodes it delivers more energy to the
    nodes than idle (which delivers none).
  metric: energy_delivered_j
  comparison: >-
    maddpg minus idle, paired on the same 50 held-out episodes (5 maps x 10 seeds); survival
    rate and the tuned heuristics beside it, not tested
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus idle's
    mean over the shared episodes)
  alpha: 0.05
  baseline: idle
train_env:
  reward.avg_mode: delta
  reward.avg_weight: 100.0
train:
  episodes: 1000
  eval_interval: 100
  eval_episodes: 16
  checkpoint_interval: 100
  keep_checkpoints: 1
  save_buffer: true
  tensorboard: true
  # What these runs trained with (the trainer's default until 2026-12-22, when it became
  # opt-in; equal to the default update to rounding). Added after the runs, to keep their ids.
  hand_backward: true
  noise: {kind: gaussian, sigma_start: 0.3, sigma_end: 0.3, anneal_fraction: 0.5}
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [maddpg, idle, njnp, edf, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
