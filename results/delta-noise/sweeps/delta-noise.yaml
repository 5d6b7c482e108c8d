name: delta-noise
grid: []
history: []
runs:
- run_id: maddpg-s0-c53d3fdbc60e
  method: maddpg
  seed: 0
  points:
  - &id001 {}
- run_id: maddpg-s1-e10c3882139b
  method: maddpg
  seed: 1
  points:
  - *id001
- run_id: maddpg-s2-d1e21de968bd
  method: maddpg
  seed: 2
  points:
  - *id001
- run_id: idle-daba4c2dbfb1
  method: idle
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
  name: delta-noise
  description: MCEC-MADDPG trained with the delta reward and non-annealed exploration
    noise, K = 1000, on held-out node maps.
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
    noise:
      kind: gaussian
      sigma_start: 0.3
      sigma_end: 0.3
      anneal_fraction: 0.5
  train_env:
    reward.avg_mode: delta
    reward.avg_weight: 100.0
  controllers: {}
  learned: {}
  pretrained: {}
  tuned:
  - ../tuned/paper-avg_residual_energy_j.yaml
  hypothesis:
    claim: 'MADDPG [delta reward] with exploration noise held at sigma 0.3, trained
      for 1000 episodes on the paper''s setting, learns to charge: on held-out episodes
      it delivers more energy to the nodes than idle (which delivers none).'
    metric: energy_delivered_j
    comparison: maddpg minus idle, paired on the same 50 held-out episodes (5 maps
      x 10 seeds); survival rate and the tuned heuristics beside it, not tested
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
  - idle
  - njnp
  - edf
  - njnp-tuned
  - edf-tuned
  seeds:
  - 0
  - 1
  - 2
  grid: {}
