name: jobs-long
grid: []
history: []
runs:
- run_id: mappo-s0-cf71c2791dcd
  method: mappo
  seed: 0
  points:
  - &id001 {}
- run_id: mappo-s1-883eb57785cf
  method: mappo
  seed: 1
  points:
  - *id001
- run_id: mappo-s2-c3aeb85617a3
  method: mappo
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
  name: jobs-long
  description: MAPPO with job actions, the node scorer and the delivery reward at
    2,400 episodes (three times jobs-requests' budget), against tuned heuristics on
    stressed under requests, on held-out node maps.
  preset: stressed
  env:
    information.model: requests
  train:
    action_mode: job
    features:
      kind: set
    network:
      actor_hidden:
      - 64
    num_envs: 16
    episodes: 2400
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
  pretrained: {}
  tuned:
  - ../tuned/stressed-requests-survival_rate.yaml
  hypothesis:
    claim: MAPPO [job actions, set, delivery reward], trained from scratch for 2,400
      episodes, keeps more nodes alive than the strongest tuned heuristic on held-out
      node maps of stressed under the requests information model.
    metric: survival_rate
    comparison: 'mappo minus the best tuned heuristic on survival rate (chosen by
      the report among the tuned heuristics), paired on the same 50 held-out episodes
      (5 maps x 10 seeds); idle and the default heuristics beside it, not tested.
      Secondary, descriptive (no test): the validation curve in each run''s eval.csv,
      and the gain over jobs-requests'' 800-episode runs of the same seeds.'
    test: 'two-sided paired t-interval over the 3 training seeds (per seed: the run''s
      mean minus the heuristic''s mean over the shared episodes)'
    alpha: 0.05
    baseline: null
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - mappo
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
