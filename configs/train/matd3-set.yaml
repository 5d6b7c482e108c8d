# MATD3 with set networks and the straight-through pointer head (docs/training.md, 'Set
# networks'): actors and critics that read every node and teammate as a token, so the policy
# runs on any N and M (docs/beyond.md, 'Transfer across network sizes').
# mcec train --config configs/train/matd3-set.yaml --seed S. The env section is the paper preset;
# the training section sets what differs from the trainer's defaults. The actors read every
# node's true energy (observation.global_nodes) and the teammates' offsets, as the heuristics
# do under information.model: global; evaluate with the same observation flags.
scenario:
  num_nodes: 40
train:
  algo: matd3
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
    reward.avg_mode: delta
    reward.avg_weight: 100.0
