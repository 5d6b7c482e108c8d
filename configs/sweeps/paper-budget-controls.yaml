# Issue 28, run 2: positive controls for the paper's method. Written, with its hypothesis and
# seeds, before any of its runs started (2026-12-22).
# MCEC-MADDPG with the trainer's defaults, as in paper-budget.yaml, with one thing made easy:
# (a) charging.hover_speed_fraction 1.0: a UAV charges whenever within the radius, at any speed;
# (b) charging.radius_m 30 (the paper: 10); (c) both. The grid's fourth point is the paper's
# setting at the same budget. K = 1000 episodes, 2 training seeds per point; the sensing radius
# stays eq. 11's 10 m. If MADDPG learns to charge in a control but not in the paper's setting,
# the failure is exploration or credit assignment; if it fails even in (c), look for a bug.
# Every point is evaluated in its own env (the controls change the physics) on 10 held-out
# seeds x 5 held-out maps, beside idle and two heuristics of that env.
#   mcec sweep configs/sweeps/paper-budget-controls.yaml --workers 2   # about 80 min on 2 cores
#   mcec report runs/sweeps/paper-budget-controls
name: paper-budget-controls
description: Positive controls for MCEC-MADDPG (charging at any speed, a 30 m radius, both) at K = 1000.
preset: paper
hypothesis:
  claim: >-
    In control (c), charging at any speed within a 30 m radius, MCEC-MADDPG trained for 1000
    episodes learns to charge: it delivers more energy to the nodes than idle (which delivers
    none) on held-out episodes.
  metric: energy_delivered_j
  comparison: >-
    maddpg minus idle per grid point, paired on the same 50 held-out episodes (5 maps x 10
    seeds); decided on control (c), the other points reported
  test: >-
    two-sided paired t-interval over the 2 training seeds (per seed: the run's mean minus idle's
    mean over the shared episodes)
  alpha: 0.05
  baseline: idle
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
grid:  # easiest first: (c), (a), (b), then the paper's setting
  charging.hover_speed_fraction: [1.0, 0.1]
  charging.radius_m: [30.0, 10.0]
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [maddpg, idle, njnp, edf]
seeds: [0, 1]
