# written by mcec tune: parameters chosen on training seeds and layouts
kind: mcec-tuning
metric: survival_rate
direction: max
preset: stressed
overrides:
  information.model: requests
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
    target_level: 0.55
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    n_init: 10
    random_state: 0
  two-layer:
    request_threshold: 0.5
    target_level: 0.55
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
    target_level: 0.55
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    preempt: true
  edf:
    request_threshold: 0.5
    target_level: 0.7
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    feasibility: true
table:
- controller: partition-greedy
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9305
  std: 0.02324387613496893
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9363333333333334
  std: 0.024325364457887792
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9378333333333334
  std: 0.020974690503636907
  chosen: true
  note: ''
- controller: partition-greedy
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9236666666666667
  std: 0.019874892147342105
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.8958333333333333
  std: 0.017757659393067015
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.867
  std: 0.021884048177287715
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8515
  std: 0.022124288168981317
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8331666666666666
  std: 0.024192749237039145
  chosen: false
  note: ''
- controller: kmeans
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.935
  std: 0.024281045302822785
  chosen: false
  note: ''
- controller: kmeans
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9448333333333335
  std: 0.019983695167870193
  chosen: true
  note: ''
- controller: kmeans
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9416666666666668
  std: 0.020619652471058077
  chosen: false
  note: ''
- controller: kmeans
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9295
  std: 0.019211349867170217
  chosen: false
  note: ''
- controller: kmeans
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.8991666666666664
  std: 0.017516594011383523
  chosen: false
  note: ''
- controller: kmeans
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.873
  std: 0.019889148581387715
  chosen: false
  note: ''
- controller: kmeans
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8590000000000001
  std: 0.020881916142172087
  chosen: false
  note: ''
- controller: kmeans
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8433333333333334
  std: 0.0199204768222399
  chosen: false
  note: ''
- controller: two-layer
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9644999999999999
  std: 0.015040572491154652
  chosen: false
  note: ''
- controller: two-layer
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9646666666666667
  std: 0.014827045216133577
  chosen: true
  note: ''
- controller: two-layer
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9610000000000001
  std: 0.015099819043531356
  chosen: false
  note: ''
- controller: two-layer
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9404999999999998
  std: 0.020203752373688523
  chosen: false
  note: ''
- controller: two-layer
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.9133333333333333
  std: 0.01977767586409065
  chosen: false
  note: ''
- controller: two-layer
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.8826666666666667
  std: 0.02213389475560399
  chosen: false
  note: ''
- controller: two-layer
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8675
  std: 0.024929037608776104
  chosen: false
  note: ''
- controller: two-layer
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8539999999999999
  std: 0.02035957935850662
  chosen: false
  note: ''
- controller: njnp
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.9453333333333334
  std: 0.021239910236346873
  chosen: false
  note: ''
- controller: njnp
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.9518333333333334
  std: 0.019437235463125403
  chosen: true
  note: ''
- controller: njnp
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.9501666666666666
  std: 0.017291845954320113
  chosen: false
  note: ''
- controller: njnp
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.9283333333333332
  std: 0.019047619047619056
  chosen: false
  note: ''
- controller: njnp
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.9016666666666664
  std: 0.022335313142016328
  chosen: false
  note: ''
- controller: njnp
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.8781666666666667
  std: 0.022264769359877187
  chosen: false
  note: ''
- controller: njnp
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.8596666666666667
  std: 0.026263966158357466
  chosen: false
  note: ''
- controller: njnp
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.8460000000000001
  std: 0.02458499072010161
  chosen: false
  note: ''
- controller: edf
  candidate: 0
  params: '{"request_threshold": 0.5, "target_level": 0.52}'
  n: 50
  mean: 0.8
  std: 0.04476570399276944
  chosen: false
  note: ''
- controller: edf
  candidate: 1
  params: '{"request_threshold": 0.5, "target_level": 0.55}'
  n: 50
  mean: 0.8295
  std: 0.04663294457006095
  chosen: false
  note: ''
- controller: edf
  candidate: 2
  params: '{"request_threshold": 0.5, "target_level": 0.6}'
  n: 50
  mean: 0.8353333333333335
  std: 0.05493141466829629
  chosen: false
  note: ''
- controller: edf
  candidate: 3
  params: '{"request_threshold": 0.5, "target_level": 0.7}'
  n: 50
  mean: 0.8495
  std: 0.04685125059739262
  chosen: true
  note: ''
- controller: edf
  candidate: 4
  params: '{"request_threshold": 0.5, "target_level": 0.8}'
  n: 50
  mean: 0.8246666666666667
  std: 0.03535373560622968
  chosen: false
  note: ''
- controller: edf
  candidate: 5
  params: '{"request_threshold": 0.5, "target_level": 0.9}'
  n: 50
  mean: 0.7846666666666665
  std: 0.03844187531556932
  chosen: false
  note: ''
- controller: edf
  candidate: 6
  params: '{"request_threshold": 0.5, "target_level": 0.95}'
  n: 50
  mean: 0.7661666666666666
  std: 0.039246372797722064
  chosen: false
  note: ''
- controller: edf
  candidate: 7
  params: '{"request_threshold": 0.5, "target_level": 1.0}'
  n: 50
  mean: 0.7460000000000001
  std: 0.04474163674874799
  chosen: false
  note: ''
