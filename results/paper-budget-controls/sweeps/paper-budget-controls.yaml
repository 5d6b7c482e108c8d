name: paper-budget-controls
grid:
- charging.hover_speed_fraction
- charging.radius_m
history: []
runs:
- run_id: maddpg-s0-f509a8dc934a
  method: maddpg
  seed: 0
  points:
  - &id001
    charging.hover_speed_fraction: 1.0
    charging.radius_m: 30.0
- run_id: maddpg-s1-f2d0acda1c83
  method: maddpg
  seed: 1
  points:
  - *id001
- run_id: idle-a2e25783027c
  method: idle
  seed: null
  points:
  - *id001
- run_id: njnp-aac816594829
  method: njnp
  seed: null
  points:
  - *id001
- run_id: edf-9df52bac3ad3
  method: edf
  seed: null
  points:
  - *id001
- run_id: maddpg-s0-06b6e963ed20
  method: maddpg
  seed: 0
  points:
  - &id002
    charging.hover_speed_fraction: 1.0
    charging.radius_m: 10.0
- run_id: maddpg-s1-4562f554a757
  method: maddpg
  seed: 1
  points:
  - *id002
- run_id: idle-ec6b8c0d4a25
  method: idle
  seed: null
  points:
  - *id002
- run_id: njnp-a8e382070c07
  method: njnp
  seed: null
  points:
  - *id002
- run_id: edf-1aa0350685f5
  method: edf
  seed: null
  points:
  - *id002
- run_id: maddpg-s0-6ee5009df2fc
  method: maddpg
  seed: 0
  points:
  - &id003
    charging.hover_speed_fraction: 0.1
    charging.radius_m: 30.0
- run_id: maddpg-s1-a5bfa6ee0344
  method: maddpg
  seed: 1
  points:
  - *id003
- run_id: idle-35f05c8c9c57
  method: idle
  seed: null
  points:
  - *id003
- run_id: njnp-597eb155bdd2
  method: njnp
  seed: null
  points:
  - *id003
- run_id: edf-7df202725457
  method: edf
  seed: null
  points:
  - *id003
- run_id: maddpg-s0-7a0e1dfc6b27
  method: maddpg
  seed: 0
  points:
  - &id004
    charging.hover_speed_fraction: 0.1
    charging.radius_m: 10.0
- run_id: maddpg-s1-bf11ee1f543f
  method: maddpg
  seed: 1
  points:
  - *id004
- run_id: idle-daba4c2dbfb1
  method: idle
  seed: null
  points:
  - *id004
- run_id: njnp-809a3b2d5214
  method: njnp
  seed: null
  points:
  - *id004
- run_id: edf-323dd86f1940
  method: edf
  seed: null
  points:
  - *id004
spec:
  name: paper-budget-controls
  description: Positive controls for MCEC-MADDPG (charging at any speed, a 30 m radius,
    both) at K = 1000.
  preset: paper
  env: {}
  train:
    episodes: 1000
    eval_interval: 100
    eval_episodes: 16
    checkpoint_interval: 100
    keep_checkpoints: 1
    save_buffer: true
    tensorboard: true
    hand_backward: true
  train_env: {}
  controllers: {}
  learned: {}
  pretrained: {}
  tuned: []
  hypothesis:
    claim: 'In control (c), charging at any speed within a 30 m radius, MCEC-MADDPG
      trained for 1000 episodes learns to charge: it delivers more energy to the nodes
      than idle (which delivers none) on held-out episodes.'
    metric: energy_delivered_j
    comparison: maddpg minus idle per grid point, paired on the same 50 held-out episodes
      (5 maps x 10 seeds); decided on control (c), the other points reported
    test: 'two-sided paired t-interval over the 2 training seeds (per seed: the run''s
      mean minus idle''s mean over the shared episodes)'
    alpha: 0.05
    baseline: idle
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - maddpg
  - idle
  - njnp
  - edf
  seeds:
  - 0
  - 1
  grid:
    charging.hover_speed_fraction:
    - 1.0
    - 0.1
    charging.radius_m:
    - 30.0
    - 10.0
