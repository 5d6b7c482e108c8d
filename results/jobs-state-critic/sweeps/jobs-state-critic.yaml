name: jobs-state-critic
grid: []
history: []
runs:
- run_id: mappo-s0-60ddb62ead78
  method: mappo
  seed: 0
  points:
  - &id001 {}
- run_id: mappo-s1-9bdc5a970c40
  method: mappo
  seed: 1
  points:
  - *id001
- run_id: mappo-s2-b8b92e915a7f
  method: mappo
  seed: 2
  points:
  - *id001
- run_id: mappo-joint-obs-s0-f609cb12327f
  method: mappo-joint-obs
  seed: 0
  points:
  - *id001
- run_id: mappo-joint-obs-s1-529271ab8dde
  method: mappo-joint-obs
  seed: 1
  points:
  - *id001
- run_id: mappo-joint-obs-s2-d394646a0ea9
  method: mappo-joint-obs
  seed: 2
  points:
  - *id001
- run_id: idle-a16b6d4f21f6
  method: idle
  seed: null
  points:
  - *id001
- run_id: partition-greedy-c311286e1cb7
  method: partition-greedy
  seed: null
  points:
  - *id001
- run_id: kmeans-83658ab80600
  method: kmeans
  seed: null
  points:
  - *id001
- run_id: two-layer-702176b8a100
  method: two-layer
  seed: null
  points:
  - *id001
- run_id: njnp-99844ce03b1a
  method: njnp
  seed: null
  points:
  - *id001
- run_id: edf-e1166ecc2a08
  method: edf
  seed: null
  points:
  - *id001
- run_id: partition-greedy-tuned-997eda1c5b94
  method: partition-greedy-tuned
  seed: null
  points:
  - *id001
- run_id: kmeans-tuned-9a7a6c277064
  method: kmeans-tuned
  seed: null
  points:
  - *id001
- run_id: two-layer-tuned-4aafb0f78482
  method: two-layer-tuned
  seed: null
  points:
  - *id001
- run_id: njnp-tuned-d954f3a9bf0e
  method: njnp-tuned
  seed: null
  points:
  - *id001
- run_id: edf-tuned-1353e4b59009
  method: edf-tuned
  seed: null
  points:
  - *id001
spec:
  name: jobs-state-critic
  description: MAPPO with job actions, the node scorer, the delivery reward and a
    critic on the global state, against tuned heuristics and the joint-observation
    critic's runs, on stressed under requests, on held-out node maps.
  preset: stressed
  env:
    information.model: requests
  train:
    action_mode: job
    critic_input: state
    features:
      kind: set
    network:
      actor_hidden:
      - 64
    num_envs: 16
    episodes: 800
    gamma: 0.99
    eval_interval: 160
    eval_episodes: 8
    checkpoint_interval: 160
    keep_checkpoints: 1
    torch_threads: 1
    tensorboard: true
    ppo:
      lr: 0.001
      epochs: 4
      delivery_reward: 10.0
      eval_choice: sample
      job_level: 0.55
  train_env: {}
  controllers: {}
  learned: {}
  pretrained:
    mappo-joint-obs:
    - ../../results/jobs-requests/runs/mappo-s0-9d69f603edb8
    - ../../results/jobs-requests/runs/mappo-s1-b2e7073ce123
    - ../../results/jobs-requests/runs/mappo-s2-a525ccc961f3
  tuned:
  - ../tuned/stressed-requests-survival_rate.yaml
  hypothesis:
    claim: MAPPO [job actions, set, delivery reward, state critic], trained from scratch
      for 800 episodes, keeps more nodes alive than the strongest tuned heuristic
      on held-out node maps of stressed under the requests information model.
    metric: survival_rate
    comparison: 'mappo minus the best tuned heuristic on survival rate (chosen by
      the report among the tuned heuristics), paired on the same 50 held-out episodes
      (5 maps x 10 seeds). Secondary, tested the same way: mappo minus mappo-joint-obs
      (jobs-requests'' joint-observation runs of the same seeds, their per-episode
      mean over the 3 seeds), whether the state critic learns faster at the same budget.
      Idle and the default heuristics beside it, not tested.'
    test: 'two-sided paired t-interval over the 3 training seeds (per seed: the run''s
      mean minus the other method''s mean over the shared episodes)'
    alpha: 0.05
    baseline: mappo-joint-obs
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - mappo
  - mappo-joint-obs
  - idle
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
