# The paper comparison of issue 4 with the set-network actor and its charging prior
# (configs/train/maddpg-set-charge.yaml; docs/lab-log.md, seventh round): MADDPG and IDDPG
# trained over 3 seeds, the untrained actor ('prior', MADDPG with 0 episodes) and the heuristics,
# on the same 10 held-out seeds of the paper preset.
#   mcec sweep configs/sweeps/charge.yaml --workers 2     # about 70 min on 2 cores
#   mcec report runs/sweeps/charge
# The learned methods read every node's true energy and their teammates' offsets
# (observation.global_nodes, see_teammates); the heuristics read the state.
name: charge
description: MADDPG and IDDPG with set networks and the charging prior against the heuristics.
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
  actor_lr: 1.0e-5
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
