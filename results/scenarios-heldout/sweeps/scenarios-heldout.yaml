name: scenarios-heldout
grid:
- preset
history: []
runs:
- run_id: partition-greedy-0b7fdff4bd89
  method: partition-greedy
  seed: null
  points:
  - &id001
    preset: endurance
- run_id: kmeans-3a5850a2d4bc
  method: kmeans
  seed: null
  points:
  - *id001
- run_id: two-layer-7aa22f3aeb0c
  method: two-layer
  seed: null
  points:
  - *id001
- run_id: njnp-47d50934d606
  method: njnp
  seed: null
  points:
  - *id001
- run_id: edf-86b7e09c364b
  method: edf
  seed: null
  points:
  - *id001
- run_id: idle-9bbe09dc8535
  method: idle
  seed: null
  points:
  - *id001
- run_id: partition-greedy-a6116c37787c
  method: partition-greedy
  seed: null
  points:
  - &id002
    preset: dense
- run_id: kmeans-0d6ccdf06fb2
  method: kmeans
  seed: null
  points:
  - *id002
- run_id: two-layer-80757887089c
  method: two-layer
  seed: null
  points:
  - *id002
- run_id: njnp-d05c31c3e589
  method: njnp
  seed: null
  points:
  - *id002
- run_id: edf-2b0e2b1d969c
  method: edf
  seed: null
  points:
  - *id002
- run_id: idle-682c3fc9c6b8
  method: idle
  seed: null
  points:
  - *id002
- run_id: partition-greedy-c480e6349a63
  method: partition-greedy
  seed: null
  points:
  - &id003
    preset: scarce
- run_id: kmeans-e94614fab44b
  method: kmeans
  seed: null
  points:
  - *id003
- run_id: two-layer-c8b95c479104
  method: two-layer
  seed: null
  points:
  - *id003
- run_id: njnp-52c64677d6a4
  method: njnp
  seed: null
  points:
  - *id003
- run_id: edf-107c28a1a8cb
  method: edf
  seed: null
  points:
  - *id003
- run_id: idle-98b8815a8424
  method: idle
  seed: null
  points:
  - *id003
- run_id: partition-greedy-1222b2588d50
  method: partition-greedy
  seed: null
  points:
  - &id004
    preset: bursty
- run_id: kmeans-ec6de6e43808
  method: kmeans
  seed: null
  points:
  - *id004
- run_id: two-layer-283e679175b1
  method: two-layer
  seed: null
  points:
  - *id004
- run_id: njnp-ab78e5a81b78
  method: njnp
  seed: null
  points:
  - *id004
- run_id: edf-c12be410cd86
  method: edf
  seed: null
  points:
  - *id004
- run_id: idle-ba9775fd5186
  method: idle
  seed: null
  points:
  - *id004
- run_id: partition-greedy-f11d2ef83898
  method: partition-greedy
  seed: null
  points:
  - &id005
    preset: wide
- run_id: kmeans-2e87e0fd94a1
  method: kmeans
  seed: null
  points:
  - *id005
- run_id: two-layer-9e45b9e54255
  method: two-layer
  seed: null
  points:
  - *id005
- run_id: njnp-6efb3ec482d6
  method: njnp
  seed: null
  points:
  - *id005
- run_id: edf-23f46652c508
  method: edf
  seed: null
  points:
  - *id005
- run_id: idle-07ad0dbf7bb8
  method: idle
  seed: null
  points:
  - *id005
spec:
  name: scenarios-heldout
  description: The heuristics on every scenario preset, on held-out node maps.
  preset: paper
  env: {}
  train:
    episodes: 120
    num_envs: 8
    eval_interval: 40
    eval_episodes: 8
    checkpoint_interval: 0
    keep_checkpoints: 1
    save_buffer: false
    tensorboard: false
  train_env: {}
  controllers:
    partition-greedy:
      request_threshold: 0.3
    kmeans:
      request_threshold: 0.3
    two-layer:
      request_threshold: 0.3
    njnp:
      request_threshold: 0.3
    edf:
      request_threshold: 0.3
  learned: {}
  pretrained: {}
  tuned: []
  hypothesis: null
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - partition-greedy
  - kmeans
  - two-layer
  - njnp
  - edf
  - idle
  seeds:
  - 0
  - 1
  - 2
  grid:
    preset:
    - endurance
    - dense
    - scarce
    - bursty
    - wide
