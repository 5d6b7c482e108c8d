train:
  algo: mappo
  seed: 0
  critic_input: joint-obs
  actor_lr: 0.0001
  critic_lr: 0.001
  gamma: 0.99
  n_step: 1
  tau: 0.01
  buffer_size: 100000
  batch_size: 256
  episodes: 2400
  num_envs: 16
  warmup_steps: 5000
  utd_ratio: 0.125
  grad_clip_norm: 0.5
  action_reg: 0.001
  reward_scale: 1.0
  bc_alpha: null
  pointer_gradient: deterministic
  cql_alpha: 0.0
  prior_kl: 0.0
  critic_warmup_updates: 0
  policy_delay: 2
  target_noise: 0.2
  target_noise_clip: 0.5
  hover_deadzone: 0.0
  warmup_controller: null
  guided_envs: 0
  node_shaping: 0.0
  node_shaping_full: 0.9
  action_mode: job
  ppo:
    lr: 0.001
    clip_epsilon: 0.2
    gae_lambda: 0.95
    epochs: 4
    minibatches: 4
    entropy_coef: 0.01
    critic_coef: 1.0
    init_log_std: 0.0
    delivery_reward: 10.0
    job_level: 0.55
    eval_choice: sample
  features:
    kind: set
    energy_estimate: false
    k_nearest: 4
    k_neediest: 4
    critic: true
    critic_view: same
  network:
    actor_hidden:
    - 64
    critic_hidden:
    - 64
    - 64
    activation: relu
    share_parameters: false
    set_actor: shared
    final_layer_init: 0.003
    actor_head: mlp
    pointer_temperature: 1.0
    pointer_mode: soft
    pointer_prior: 1.0
    pointer_prior_weights:
      dist: -1.0
      energy: -1.0
      team_closer: -1.0
    set_embed:
    - 32
    critic_readout: pool
    critic_readout_scale: 0.05
  noise:
    kind: gaussian
    sigma_start: 0.3
    sigma_end: 0.05
    anneal_fraction: 0.5
    ou_theta: 0.15
  eval_interval: 320
  eval_episodes: 8
  checkpoint_interval: 320
  keep_checkpoints: 1
  keep_best: false
  save_buffer: true
  tensorboard: true
  device: cpu
  torch_threads: 1
  hand_backward: false
  env_overrides: {}
env:
  scenario:
    area_size_m: 1000.0
    num_nodes: 120
    num_uavs: 3
    episode_steps: 500
    slot_s: 6.4
    layout: fixed
    layout_seed: 0
  nodes:
    capacitor_j: 800.0
    initial_energy_min_j: 100.0
    initial_energy_max_j: 600.0
    consumption_min_w: 0.1
    consumption_max_w: 0.3
    consumption_process: ou
    burst_factor: 4.0
    burst_start_prob: 0.005
    burst_mean_slots: 25.0
    consumption_reversion_s: 600.0
    consumption_std_w: 0.02
    revive_on_charge: false
    data_rate_kbps: 2.0
    mobility: static
    speed_min_mps: 0.2
    speed_max_mps: 1.0
  charging:
    effective_power_w: 15.0
    radius_m: 10.0
    radii_m: null
    path_loss_exponent: 2.0
    delta_m: 1.0
    transmit_power_w: 100.0
    hover_speed_fraction: 0.1
    harvester: linear
    harvest_saturation_w: 15.0
    harvest_midpoint_w: 7.5
    harvest_slope_per_w: 0.4
    channel: free_space
    channel_draw: random
    fading: none
    hover_jitter_m: 0.0
  uav:
    max_speed_mps: 15.0
    speeds_mps: null
    altitude_m: 10.0
    altitude_mode: fixed
    min_altitude_m: 5.0
    max_altitude_m: 50.0
    battery_j: 1080000.0
    safe_distance_m: 10.0
    start_spacing_m: 20.0
    weight_n: 20.0
    air_density: 1.225
    rotor_radius_m: 0.4
    rotor_disc_area_m2: 0.503
    blade_angular_velocity: 300.0
    rotor_solidity: 0.05
    fuselage_drag_ratio: 0.6
    induced_power_correction: 0.1
    profile_drag_coefficient: 0.012
  depots:
    positions_m: null
    mode: recharge
    recharge_power_w: 100.0
    swap_time_s: 120.0
    radius_m: 10.0
  safety:
    filter: false
    margin_m: 0.5
  reward:
    avg_weight: 1.0
    avg_mode: level
    death_penalty: 5.0
    collision_penalty: 10.0
    death_mode: event
    min_weight: 0.0
    fairness_weight: 0.0
    throughput_weight: 0.0
    lifetime_weight: 0.0
  observation:
    sensing_radius_m: 10.0
    global_nodes: false
    share_memory: false
    see_teammates: false
    node_frame: relative
  information:
    model: requests
    request_threshold: 0.5
    report_delay_slots: 0
    report_loss: 0.0
