# MATD3 with the pointer actor head (docs/lab-log.md, 'Third round'): the configuration that
# learns to charge on the paper preset. mcec train --config configs/train/matd3-pointer.yaml
# --seed S. The env section is the paper preset; the training section sets what differs from
# the trainer's defaults. The actors read every node's true energy (observation.global_nodes), as
# the heuristics do under information.model: global; evaluate with the same observation flags.
scenario:
  num_nodes: 40
train:
  algo: matd3
  episodes: 400
  num_envs: 8
  utd_ratio: 0.125
  warmup_steps: 8000
  gamma: 0.99
  eval_interval: 50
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
  features: {kind: egocentric, k_nearest: 4, k_neediest: 4}
  network: {actor_head: pointer}
  env_overrides:
    observation.global_nodes: true
    observation.see_teammates: true
    reward.avg_mode: delta
    reward.avg_weight: 100.0
