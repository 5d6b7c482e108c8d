name: scenarios-requests-heldout
grid:
- preset
history: []
runs:
- run_id: partition-greedy-73687926a0fd
  method: partition-greedy
  seed: null
  points:
  - &id001
    preset: endurance
- run_id: kmeans-4c04619b8904
  method: kmeans
  seed: null
  points:
  - *id001
- run_id: two-layer-89e25a5ba56f
  method: two-layer
  seed: null
  points:
  - *id001
- run_id: njnp-4663f2bf5467
  method: njnp
  seed: null
  points:
  - *id001
- run_id: edf-a7fce041c77c
  method: edf
  seed: null
  points:
  - *id001
- run_id: idle-cdfa4e832eba
  method: idle
  seed: null
  points:
  - *id001
- run_id: partition-greedy-a946932a8fc0
  method: partition-greedy
  seed: null
  points:
  - &id002
    preset: dense
- run_id: kmeans-4deb7f6e2760
  method: kmeans
  seed: null
  points:
  - *id002
- run_id: two-layer-7b46657e3feb
  method: two-layer
  seed: null
  points:
  - *id002
- run_id: njnp-94ac7a5e3998
  method: njnp
  seed: null
  points:
  - *id002
- run_id: edf-69bf57c77c86
  method: edf
  seed: null
  points:
  - *id002
- run_id: idle-c5f1d6b7f055
  method: idle
  seed: null
  points:
  - *id002
- run_id: partition-greedy-d9592d2d0ce4
  method: partition-greedy
  seed: null
  points:
  - &id003
    preset: scarce
- run_id: kmeans-bd1949897d25
  method: kmeans
  seed: null
  points:
  - *id003
- run_id: two-layer-ea44d64b0dc2
  method: two-layer
  seed: null
  points:
  - *id003
- run_id: njnp-d6b2173c37c2
  method: njnp
  seed: null
  points:
  - *id003
- run_id: edf-1a4e5c3b1190
  method: edf
  seed: null
  points:
  - *id003
- run_id: idle-4ed0147209fc
  method: idle
  seed: null
  points:
  - *id003
- run_id: partition-greedy-19528a319a4b
  method: partition-greedy
  seed: null
  points:
  - &id004
    preset: bursty
- run_id: kmeans-c3254007a898
  method: kmeans
  seed: null
  points:
  - *id004
- run_id: two-layer-6b1fa7840e31
  method: two-layer
  seed: null
  points:
  - *id004
- run_id: njnp-6ed8da7de7d2
  method: njnp
  seed: null
  points:
  - *id004
- run_id: edf-a0646afff26f
  method: edf
  seed: null
  points:
  - *id004
- run_id: idle-4a7ee7ddbd8f
  method: idle
  seed: null
  points:
  - *id004
- run_id: partition-greedy-4c2d76adad71
  method: partition-greedy
  seed: null
  points:
  - &id005
    preset: wide
- run_id: kmeans-88c6b56b632d
  method: kmeans
  seed: null
  points:
  - *id005
- run_id: two-layer-5d7a61056216
  method: two-layer
  seed: null
  points:
  - *id005
- run_id: njnp-2eb6df096b54
  method: njnp
  seed: null
  points:
  - *id005
- run_id: edf-14bc57e2fd6b
  method: edf
  seed: null
  points:
  - *id005
- run_id: idle-37a4c78e07ee
  method: idle
  seed: null
  points:
  - *id005
spec:
  name: scenarios-requests-heldout
  description: The heuristics on every scenario under the requests information model,
    on held-out node maps.
  preset: paper
  env:
    information.model: requests
  train: {}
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
  grid:
    preset:
    - endurance
    - dense
    - scarce
    - bursty
    - wide
