# written by mcec tune: parameters chosen on training seeds and layouts
kind: mcec-tuning
metric: survival_rate
direction: max
preset: bursty
overrides:
  information.model: requests
env:
  scenario:
    area_size_m: 1000.0
    num_nodes: 80
    num_uavs: 3
    episode_steps: 500
    slot_s: 6.4
    layout: fixed
    layout_seed: 0
  nodes:
    capacitor_j: 800.0
    initial_energy_min_j: 100.0
    initial_energy_max_j: 600.0
    consumption_min_w: 0.05
    consumption_max_w: 0.15
    consumption_process: bursty
    burst_factor: 10.0
    burst_start_prob: 0.01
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
seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
layouts:
- 0
- 1
- 2
- 3
- 4
episodes: 1
grid:
  request_threshold:
  - 0.5
  target_level:
  - 0.52
  - 0.55
  - 0.6
  - 0.7
  - 0.8
  - 0.9
  - 0.95
  - 1.0
controllers:
  partition-greedy:
    request_threshold: 0.5
    target_level: 0.6
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
  kmeans:
    request_threshold: 0.5
    target_level: 0.7
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    n_init: 10
    random_state: 0
  two-layer:
    request_threshold: 0.5
    target_level: 0.6
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    period_slots: 25
    balance: true
    n_init: 4
    random_state: 0
    tsp_budget_s: 0.02
  njnp:
    request_threshold: 0.5
    target_level: 0.6
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    preempt: true
  edf:
    request_threshold: 0.5
    target_level: 0.8
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    feasibility: true
table:
- controller: partition-greedy
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.894
  std: 0.03156625684854908
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9117500000000001
  std: 0.03168422803418839
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9335
  std: 0.027599541551945227
  chosen: true
  note: ''
- controller: partition-greedy
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9315000000000001
  std: 0.02757642441785137
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.915
  std: 0.03133915852640043
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.8939999999999999
  std: 0.031159563015981776
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8835000000000001
  std: 0.035842626543698214
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8702500000000001
  std: 0.03812322260828452
  chosen: false
  note: ''
- controller: kmeans
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9152500000000002
  std: 0.02359441519875897
  chosen: false
  note: ''
- controller: kmeans
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9277500000000001
  std: 0.021912686196049316
  chosen: false
  note: ''
- controller: kmeans
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9377500000000001
  std: 0.021649162212191868
  chosen: false
  note: ''
- controller: kmeans
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9392500000000001
  std: 0.02300870509620395
  chosen: true
  note: ''
- controller: kmeans
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.9275
  std: 0.028459602590195053
  chosen: false
  note: ''
- controller: kmeans
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.903
  std: 0.026792856190730067
  chosen: false
  note: ''
- controller: kmeans
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8905
  std: 0.031294356275435316
  chosen: false
  note: ''
- controller: kmeans
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8759999999999999
  std: 0.032226082730658814
  chosen: false
  note: ''
- controller: two-layer
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9407499999999999
  std: 0.02048674285124556
  chosen: false
  note: ''
- controller: two-layer
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9505
  std: 0.02313999100417867
  chosen: false
  note: ''
- controller: two-layer
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9567499999999999
  std: 0.022897564704303288
  chosen: true
  note: ''
- controller: two-layer
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9495000000000001
  std: 0.023549773602620772
  chosen: false
  note: ''
- controller: two-layer
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.9320000000000002
  std: 0.026142271656207278
  chosen: false
  note: ''
- controller: two-layer
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.9085000000000001
  std: 0.027714837991551732
  chosen: false
  note: ''
- controller: two-layer
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8962500000000001
  std: 0.02780787768285257
  chosen: false
  note: ''
- controller: two-layer
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.88575
  std: 0.027780342852088642
  chosen: false
  note: ''
- controller: njnp
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9082500000000002
  std: 0.028750554564305395
  chosen: false
  note: ''
- controller: njnp
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9235
  std: 0.027622639339527865
  chosen: false
  note: ''
- controller: njnp
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9497500000000001
  std: 0.018811972414461194
  chosen: true
  note: ''
- controller: njnp
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9425000000000001
  std: 0.026365755464702503
  chosen: false
  note: ''
- controller: njnp
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.9252500000000002
  std: 0.030979955665901535
  chosen: false
  note: ''
- controller: njnp
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.9027499999999999
  std: 0.03276092277736525
  chosen: false
  note: ''
- controller: njnp
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8895000000000001
  std: 0.03137576732942486
  chosen: false
  note: ''
- controller: njnp
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8789999999999999
  std: 0.031586454084506756
  chosen: false
  note: ''
- controller: edf
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.7025000000000001
  std: 0.0435216343105498
  chosen: false
  note: ''
- controller: edf
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.71825
  std: 0.04249924969325689
  chosen: false
  note: ''
- controller: edf
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.7515
  std: 0.04069234998054027
  chosen: false
  note: ''
- controller: edf
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.80375
  std: 0.03954863319705375
  chosen: false
  note: ''
- controller: edf
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.81525
  std: 0.03372022496112046
  chosen: true
  note: ''
- controller: edf
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.8095
  std: 0.03046828394463023
  chosen: false
  note: ''
- controller: edf
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.79625
  std: 0.03324019726604695
  chosen: false
  note: ''
- controller: edf
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.7812500000000001
  std: 0.0299073825436504
  chosen: false
  note: ''
