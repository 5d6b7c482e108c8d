# Transfer across UAV counts (docs/beyond.md): the set-network policies of transfer-nodes.yaml,
# trained once on the paper preset (N = 40, M = 3), evaluated unchanged with M = 2, 3 and 5 UAVs;
# the heuristics run at each M. Its M = 3 runs are transfer-nodes.yaml's N = 40 runs. Run both
# into one folder, so that the trainings are shared:
#   mcec sweep configs/sweeps/transfer-nodes.yaml --out runs/sweeps/transfer --workers 2
#   mcec sweep configs/sweeps/transfer-uavs.yaml --out runs/sweeps/transfer --workers 2
#   mcec report runs/sweeps/transfer
name: transfer-uavs
description: Set-network policies trained with N = 40, M = 3, evaluated with M = 2, 3, 5.
preset: paper
grid:
  scenario.num_uavs: [2, 3, 5]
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
