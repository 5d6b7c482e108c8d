# Transfer across network sizes (docs/beyond.md): set-network policies trained once on the paper
# preset (N = 40, M = 3) and evaluated unchanged with N = 40, 80 and 160; the heuristics run at
# each N. The N = 40 point is the paper comparison of issue 4 (MADDPG and IDDPG with the
# same networks). Run it and configs/sweeps/transfer-uavs.yaml into one folder, so that their
# shared trainings are trained once:
#   mcec sweep configs/sweeps/transfer-nodes.yaml --out runs/sweeps/transfer --workers 2
#   mcec sweep configs/sweeps/transfer-uavs.yaml --out runs/sweeps/transfer --workers 2
#   mcec report runs/sweeps/transfer
# 'prior' is MADDPG with 0 episodes: the untrained set actor, whose pointer starts from a
# nearest-neediest prior; the learned methods are measured against it.
name: transfer-nodes
description: Set-network policies trained with N = 40, M = 3, evaluated with N = 40, 80, 160.
preset: paper
grid:
  scenario.num_nodes: [40, 80, 160]
train_env:
  scenario.num_nodes: 40
  scenario.num_uavs: 3
  reward.avg_mode: delta
  reward.avg_weight: 100.0
train:
  episodes: 200
  num_envs: 8
  utd_ratio: 0.125
  warmup_steps: 8000
  gamma: 0.99
  actor_lr: 1.0e-5
  eval_interval: 25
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
  network: {actor_head: pointer, pointer_mode: straight_through, pointer_prior: 1.0}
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
