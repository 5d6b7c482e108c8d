name: charge-kl-long-heldout
grid: []
history: []
runs:
- run_id: maddpg-s0-d507ae942187
  method: maddpg
  seed: 0
  points:
  - &id001 {}
- run_id: maddpg-s1-8a4dfa16baa3
  method: maddpg
  seed: 1
  points:
  - *id001
- run_id: maddpg-s2-be4f0867a153
  method: maddpg
  seed: 2
  points:
  - *id001
- run_id: prior-s0-257bd5c15426
  method: prior
  seed: 0
  points:
  - *id001
- run_id: prior-s1-7025f75d14dd
  method: prior
  seed: 1
  points:
  - *id001
- run_id: prior-s2-d8eeb40df87e
  method: prior
  seed: 2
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
  name: charge-kl-long-heldout
  description: charge-kl-long's MADDPG variant and its untrained prior against default
    and tuned heuristics on held-out node maps.
  preset: paper
  env: {}
  train:
    episodes: 176
    num_envs: 8
    utd_ratio: 0.125
    warmup_steps: 8000
    gamma: 0.99
    actor_lr: 0.0001
    eval_interval: 12
    eval_episodes: 16
    checkpoint_interval: 100
    keep_checkpoints: 1
    keep_best: true
    save_buffer: false
    tensorboard: false
    hover_deadzone: 0.1
    warmup_controller: njnp
    guided_envs: 2
    target_noise: 0.05
    target_noise_clip: 0.1
    noise.kind: gaussian
    noise.sigma_start: 0.1
    noise.sigma_end: 0.05
    noise.anneal_fraction: 0.5
    features.kind: set
    pointer_gradient: expected
    network.actor_head: pointer
    network.pointer_mode: straight_through
    network.pointer_prior: 1.0
    network.pointer_prior_weights.dist: -0.5
    network.pointer_prior_weights.energy: -4.0
    network.pointer_prior_weights.team_closer: -3.0
    network.pointer_prior_weights.charging: 4.0
    network.critic_readout: target
    env_overrides:
      observation.global_nodes: true
      observation.see_teammates: true
    prior_kl: 1.0
  train_env:
    reward.avg_mode: delta
    reward.avg_weight: 100.0
  controllers: {}
  learned:
    prior:
      algo: maddpg
      episodes: 0
  pretrained: {}
  tuned:
  - ../tuned/paper-avg_residual_energy_j.yaml
  hypothesis:
    claim: The charge-kl-long MADDPG variant (set networks, pointer head with the
      charging prior, KL anchor, NJNP-guided training, global node energies, teammates,
      delta reward), trained on the paper's fixed map, keeps a higher time-averaged
      node energy than the best tuned heuristic on held-out node maps.
    metric: avg_residual_energy_j
    comparison: maddpg minus the tuned heuristic with the highest mean on the held-out
      episodes, paired on the same 50 episodes (5 maps x 10 seeds); the untrained
      prior and the default heuristics beside it
    test: 'two-sided paired t-interval over the 3 training seeds (per seed: the run''s
      mean minus the heuristic''s mean over the shared episodes); survival rate reported
      the same way, not tested'
    alpha: 0.05
  eval:
    seeds: 10
    episodes: 1
    timeseries_episodes: 1
    trajectory: false
    layouts: 5
  methods:
  - maddpg
  - prior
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
