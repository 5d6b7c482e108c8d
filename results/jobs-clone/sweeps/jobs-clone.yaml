name: jobs-clone
grid: []
history: []
runs:
- run_id: mappo-s0-d508507bd753
  method: mappo
  seed: 0
  points:
  - &id001 {}
- run_id: mappo-s1-bc0fa1892a29
  method: mappo
  seed: 1
  points:
  - *id001
- run_id: mappo-s2-b663825e0aab
  method: mappo
  seed: 2
  points:
  - *id001
- run_id: mappo-clone-only-s0-86c205b78526
  method: mappo-clone-only
  seed: 0
  points:
  - *id001
- run_id: mappo-clone-only-s1-28ccd151a488
  method: mappo-clone-only
  seed: 1
  points:
  - *id001
- run_id: mappo-clone-only-s2-85e54f8aed0d
  method: mappo-clone-only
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
  name: jobs-clone
  description: MAPPO with job actions, the node scorer and the delivery reward, started
    by behaviour cloning of tuned Two-Layer, against tuned Two-Layer and the clone
    alone, on stressed under requests, on held-out node maps.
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
      eval_choice: mode
      job_level: 0.55
      clone:
        controller: two-layer
        params:
          request_threshold: 0.5
          target_level: 0.55
          energy_aware: true
          reserve_fraction: 0.02
          resume_level: 0.3
          period_slots: 25
          balance: true
          n_init: 4
          random_state: 0
          tsp_budget_s: 0.02
        rounds: 4
        epochs: 30
        lr: 0.003
        batch_size: 256
        critic_rounds: 5
  train_env: {}
  controllers: {}
  learned:
    mappo-clone-only:
      algo: mappo
      episodes: 0
  pretrained: {}
  tuned:
  - ../tuned/stressed-requests-survival_rate.yaml
  hypothesis:
    claim: MAPPO [job actions, set, delivery reward, cloned from two-layer], started
      by behaviour cloning of tuned Two-Layer and trained for 800 episodes, keeps
      more nodes alive than tuned Two-Layer (the strongest tuned heuristic and the
      one it cloned) on held-out node maps of stressed under the requests information
      model.
    metric: survival_rate
    comparison: 'mappo minus the best tuned heuristic on survival rate (chosen by
      the report among the tuned heuristics; tuned Two-Layer in jobs-requests and
      jobs-long), paired on the same 50 held-out episodes (5 maps x 10 seeds). Secondary,
      tested the same way: mappo minus mappo-clone-only (the cloned start of each
      seed, no PPO; the per-episode mean over its 3 seeds), whether PPO improves on
      the clone. Idle and the default heuristics beside it, not tested.'
    test: 'two-sided paired t-interval over the 3 training seeds (per seed: the run''s
      mean minus the other method''s mean over the shared episodes)'
    alpha: 0.05
    baseline: mappo-clone-only
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - mappo
  - mappo-clone-only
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
