# The trade-off of tradeoff.yaml with a learned method that charges: MADDPG with set networks and
# the straight-through pointer (docs/training.md 'Set networks'), over the weight of the worst-off
# node in its reward, beside the heuristics over their request threshold. 60 episodes per run:
# validation selection picks an early checkpoint in the 200-episode runs of the transfer sweeps
# anyway (docs/lab-log.md, fifth round). mcec sweep configs/sweeps/tradeoff-set.yaml --workers 2;
# mcec report runs/sweeps/tradeoff-set draws the scatter.
name: tradeoff-set
description: Average against minimum residual energy, set-network MADDPG by reward weight and heuristics by threshold.
preset: paper
grid:
  reward.min_weight: [0.0, 4.0]
  controller.njnp.request_threshold: [0.3, 0.6, 0.9]
  controller.edf.request_threshold: [0.3, 0.9]
train_env:
  reward.avg_mode: delta
  reward.avg_weight: 100.0
train:
  episodes: 60
  num_envs: 8
  utd_ratio: 0.125
  warmup_steps: 8000
  gamma: 0.99
  actor_lr: 1.0e-5
  eval_interval: 25
  eval_episodes: 16
  checkpoint_interval: 0
  keep_checkpoints: 1
  keep_best: true
  save_buffer: false
  tensorboard: false
  hover_deadzone: 0.1
  warmup_controller: njnp
  guided_envs: 2
  noise: {kind: gaussian, sigma_start: 0.1, sigma_end: 0.05, anneal_fraction: 0.5}
  features: {kind: set}
  network: {actor_head: pointer, pointer_mode: straight_through, pointer_prior: 1.0}
  env_overrides:
    observation.global_nodes: true
    observation.see_teammates: true
eval:
  seeds: 10
  trajectory: false
methods: [maddpg, njnp, edf]
seeds: [0, 1, 2]
