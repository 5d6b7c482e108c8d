# The paper comparison of issue 4 with the charging prior, trained anchored to it: as
# configs/sweeps/charge.yaml, with the actor's loss plus 1.0 x KL(pi || pi_0) to the pointer of the
# untrained actor (prior_kl) and Table 1's actor learning rate, 1e-4 (docs/training.md, eighth
# round). MADDPG and IDDPG over 3 seeds, the untrained actor ('prior') and the heuristics, on the
# same 10 held-out seeds of the paper preset.
#   mcec sweep configs/sweeps/charge-kl.yaml --workers 2     # about 80 min on 2 cores
#   mcec report runs/sweeps/charge-kl
# The learned methods read every node's true energy and their teammates' offsets
# (observation.global_nodes, see_teammates); the heuristics read the state.
name: charge-kl
description: MADDPG and IDDPG with set networks, trained anchored to the charging prior, against the heuristics.
preset: paper
train_env:
  reward.avg_mode: delta
  reward.avg_weight: 100.0
train:
  episodes: 104
  num_envs: 8
  utd_ratio: 0.125
  warmup_steps: 8000
  gamma: 0.99
  actor_lr: 1.0e-4
  prior_kl: 1.0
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
  noise: {kind: gaussian, sigma_start: 0.1, sigma_end: 0.05, anneal_fraction: 0.5}
  features: {kind: set}
  pointer_gradient: expected
  network: {actor_head: pointer, pointer_mode: straight_through, pointer_prior: 1.0,
            pointer_prior_weights: {dist: -0.5, energy: -4.0, team_closer: -3.0, charging: 4.0},
            critic_readout: target}
  env_overrides:
    observation.global_nodes: true
    observation.see_teammates: true
learned:
  prior: {algo: maddpg, episodes: 0}
eval:
  seeds: 10
  trajectory: false
methods: [maddpg, iddpg, prior, partition-greedy, kmeans, two-layer, njnp, edf]
seeds: [0, 1, 2]
