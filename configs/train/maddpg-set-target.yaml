# MADDPG with set networks, the straight-through pointer, the expected gradient over the nodes
# (pointer_gradient: expected) and set critics that read the node an action flies to
# (network.critic_readout: target): the first configuration whose training improved on its
# untrained actor (docs/lab-log.md, sixth round).
# mcec train --config configs/train/maddpg-set-target.yaml --seed S [--algo iddpg]. The env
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
            critic_readout: target}
  env_overrides:
    observation.global_nodes: true
    observation.see_teammates: true
    reward.avg_mode: delta
    reward.avg_weight: 100.0
