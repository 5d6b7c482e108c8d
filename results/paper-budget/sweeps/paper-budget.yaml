name: paper-budget
grid: []
history: []
runs:
- run_id: maddpg-s0-0bc792975ac3
  method: maddpg
  seed: 0
  points:
  - &id001 {}
- run_id: maddpg-s1-8c8f2c41b199
  method: maddpg
  seed: 1
  points:
  - *id001
- run_id: maddpg-s2-e27f600e5ca9
  method: maddpg
  seed: 2
  points:
  - *id001
- run_id: iddpg-s0-683a622466b9
  method: iddpg
  seed: 0
  points:
  - *id001
- run_id: iddpg-s1-175c06f3df21
  method: iddpg
  seed: 1
  points:
  - *id001
- run_id: iddpg-s2-b8f06e8bfd2d
  method: iddpg
  seed: 2
  points:
  - *id001
- run_id: idle-daba4c2dbfb1
  method: idle
  seed: null
  points:
  - *id001
- run_id: random-9a2a73deb814
  method: random
  seed: null
  points:
  - *id001
- run_id: partition-greedy-daca8798ff3e
  method: partition-greedy
  seed: null
  points:
  - *id001
- run_id: kmeans-98d26c40d9d3
  method: kmeans
  seed: null
  points:
  - *id001
- run_id: two-layer-3dfe244ecc9a
  method: two-layer
  seed: null
  points:
  - *id001
- run_id: njnp-809a3b2d5214
  method: njnp
  seed: null
  points:
  - *id001
- run_id: edf-323dd86f1940
  method: edf
  seed: null
  points:
  - *id001
- run_id: partition-greedy-tuned-ec14a16dc6e5
  method: partition-greedy-tuned
  seed: null
  points:
  - *id001
- run_id: kmeans-tuned-bffb4d8e7302
  method: kmeans-tuned
  seed: null
  points:
  - *id001
- run_id: two-layer-tuned-f36f50d6a438
  method: two-layer-tuned
  seed: null
  points:
  - *id001
- run_id: njnp-tuned-256265036e33
  method: njnp-tuned
  seed: null
  points:
  - *id001
- run_id: edf-tuned-3c57192e2e47
  method: edf-tuned
  seed: null
  points:
  - *id001
spec:
  name: paper-budget
  description: The paper's MCEC-MADDPG and IDDPG, as specified, at K = 5000 episodes,
    on held-out node maps.
  preset: paper
  env: {}
  train:
    episodes: 5000
    eval_interval: 250
    eval_episodes: 16
    checkpoint_interval: 250
    keep_checkpoints: 1
    save_buffer: true
    tensorboard: true
  train_env: {}
  controllers: {}
  learned: {}
  pretrained: {}
  tuned:
  - ../tuned/paper-avg_residual_energy_j.yaml
  hypothesis:
    claim: 'MCEC-MADDPG as specified, trained for the paper''s K = 5000 episodes,
      learns to charge: its held-out survival rate is above that of idle (UAVs that
      never move, so never charge).'
    metric: survival_rate
    comparison: maddpg minus idle, paired on the same 50 held-out episodes (5 maps
      x 10 seeds); IDDPG, the paper's reported 87.5 % and the best tuned heuristic
      beside it, not tested
    test: 'two-sided paired t-interval over the 3 training seeds (per seed: the run''s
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
  - iddpg
  - idle
  - random
  - partition-greedy
  - kmeans
  - two-layer
  - njnp
  - edf
  - partition-greedy-tuned
  - kmeans-tuned
  - two-layer-tuned
  - njnp-tuned
  - edf-tuned
  seeds:
  - 0
  - 1
  - 2
  grid: {}
