# MADDPG with set networks, the straight-through pointer, the expected gradient over the nodes
# and set critics that read the node an action flies to (as maddpg-set-target.yaml), with a
# pointer prior that keeps a UAV on the node it is charging until the node is full (the node
# feature 'charging') and weighs a node's energy 8x its distance (docs/lab-log.md, seventh
# round).
# mcec train --config configs/train/maddpg-set-charge.yaml --seed S [--algo iddpg]. The env
# section is the paper preset; the actors read every node's true energy
# (observation.global_nodes) and the teammates' offsets; evaluate with the same observation flags.
scenario:
  num_nodes: 40
train:
  algo: maddpg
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
    reward.avg_mode: delta
    reward.avg_weight: 100.0
