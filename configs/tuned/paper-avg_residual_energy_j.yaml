# written by mcec tune: parameters chosen on training seeds and layouts
kind: mcec-tuning
metric: avg_residual_energy_j
direction: max
preset: paper
overrides: {}
env:
  scenario:
    area_size_m: 1000.0
    num_nodes: 40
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
    model: global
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
  - 0.85
  - 0.9
  - 0.95
  - 0.97
  - 0.98
  - 0.99
  resume_level:
  - 0.3
  - 0.5
controllers:
  partition-greedy:
    request_threshold: 0.97
    target_level: 1.0
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
  kmeans:
    request_threshold: 0.97
    target_level: 1.0
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    n_init: 10
    random_state: 0
  two-layer:
    request_threshold: 0.98
    target_level: 1.0
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    period_slots: 25
    balance: true
    n_init: 4
    random_state: 0
    tsp_budget_s: 0.02
  njnp:
    request_threshold: 0.97
    target_level: 1.0
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    preempt: true
  edf:
    request_threshold: 0.9
    target_level: 1.0
    energy_aware: true
    reserve_fraction: 0.02
    resume_level: 0.3
    feasibility: true
table:
- controller: partition-greedy
  candidate: 0
  params: '{"request_threshold": 0.85, "resume_level": 0.3}'
  n: 50
  mean: 702.5709328111491
  std: 3.9907526546410113
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 1
  params: '{"request_threshold": 0.85, "resume_level": 0.5}'
  n: 50
  mean: 702.5709328111491
  std: 3.9907526546410113
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 2
  params: '{"request_threshold": 0.9, "resume_level": 0.3}'
  n: 50
  mean: 716.8978236157984
  std: 4.181149043201724
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 3
  params: '{"request_threshold": 0.9, "resume_level": 0.5}'
  n: 50
  mean: 716.8978236157984
  std: 4.181149043201724
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 4
  params: '{"request_threshold": 0.95, "resume_level": 0.3}'
  n: 50
  mean: 730.2859298707995
  std: 4.667914967128564
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 5
  params: '{"request_threshold": 0.95, "resume_level": 0.5}'
  n: 50
  mean: 730.2859298707995
  std: 4.667914967128564
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 6
  params: '{"request_threshold": 0.97, "resume_level": 0.3}'
  n: 50
  mean: 732.5329956247867
  std: 5.1390731148703175
  chosen: true
  note: ''
- controller: partition-greedy
  candidate: 7
  params: '{"request_threshold": 0.97, "resume_level": 0.5}'
  n: 50
  mean: 732.5329956247867
  std: 5.1390731148703175
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 8
  params: '{"request_threshold": 0.98, "resume_level": 0.3}'
  n: 50
  mean: 729.4369859379987
  std: 6.51869841619955
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 9
  params: '{"request_threshold": 0.98, "resume_level": 0.5}'
  n: 50
  mean: 729.4369859379987
  std: 6.51869841619955
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 10
  params: '{"request_threshold": 0.99, "resume_level": 0.3}'
  n: 50
  mean: 662.555727207179
  std: 44.814271936584156
  chosen: false
  note: ''
- controller: partition-greedy
  candidate: 11
  params: '{"request_threshold": 0.99, "resume_level": 0.5}'
  n: 50
  mean: 662.555727207179
  std: 44.814271936584156
  chosen: false
  note: ''
- controller: kmeans
  candidate: 0
  params: '{"request_threshold": 0.85, "resume_level": 0.3}'
  n: 50
  mean: 704.9602942736727
  std: 4.13005519162268
  chosen: false
  note: ''
- controller: kmeans
  candidate: 1
  params: '{"request_threshold": 0.85, "resume_level": 0.5}'
  n: 50
  mean: 704.9602942736727
  std: 4.13005519162268
  chosen: false
  note: ''
- controller: kmeans
  candidate: 2
  params: '{"request_threshold": 0.9, "resume_level": 0.3}'
  n: 50
  mean: 719.419032424047
  std: 4.377121596226116
  chosen: false
  note: ''
- controller: kmeans
  candidate: 3
  params: '{"request_threshold": 0.9, "resume_level": 0.5}'
  n: 50
  mean: 719.419032424047
  std: 4.377121596226116
  chosen: false
  note: ''
- controller: kmeans
  candidate: 4
  params: '{"request_threshold": 0.95, "resume_level": 0.3}'
  n: 50
  mean: 732.8365685814075
  std: 4.7993602547183025
  chosen: false
  note: ''
- controller: kmeans
  candidate: 5
  params: '{"request_threshold": 0.95, "resume_level": 0.5}'
  n: 50
  mean: 732.8365685814075
  std: 4.7993602547183025
  chosen: false
  note: ''
- controller: kmeans
  candidate: 6
  params: '{"request_threshold": 0.97, "resume_level": 0.3}'
  n: 50
  mean: 734.8546446188468
  std: 6.4224506658410885
  chosen: true
  note: ''
- controller: kmeans
  candidate: 7
  params: '{"request_threshold": 0.97, "resume_level": 0.5}'
  n: 50
  mean: 734.8546446188468
  std: 6.4224506658410885
  chosen: false
  note: ''
- controller: kmeans
  candidate: 8
  params: '{"request_threshold": 0.98, "resume_level": 0.3}'
  n: 50
  mean: 728.4806489678272
  std: 12.66599570844749
  chosen: false
  note: ''
- controller: kmeans
  candidate: 9
  params: '{"request_threshold": 0.98, "resume_level": 0.5}'
  n: 50
  mean: 728.4806489678272
  std: 12.66599570844749
  chosen: false
  note: ''
- controller: kmeans
  candidate: 10
  params: '{"request_threshold": 0.99, "resume_level": 0.3}'
  n: 50
  mean: 688.3248871041906
  std: 27.48719649205617
  chosen: false
  note: ''
- controller: kmeans
  candidate: 11
  params: '{"request_threshold": 0.99, "resume_level": 0.5}'
  n: 50
  mean: 688.3248871041906
  std: 27.48719649205617
  chosen: false
  note: ''
- controller: two-layer
  candidate: 0
  params: '{"request_threshold": 0.85, "resume_level": 0.3}'
  n: 50
  mean: 703.5618628681799
  std: 3.653171615737998
  chosen: false
  note: ''
- controller: two-layer
  candidate: 1
  params: '{"request_threshold": 0.85, "resume_level": 0.5}'
  n: 50
  mean: 703.5618628681799
  std: 3.653171615737998
  chosen: false
  note: ''
- controller: two-layer
  candidate: 2
  params: '{"request_threshold": 0.9, "resume_level": 0.3}'
  n: 50
  mean: 717.5697299522644
  std: 3.9106710780673457
  chosen: false
  note: ''
- controller: two-layer
  candidate: 3
  params: '{"request_threshold": 0.9, "resume_level": 0.5}'
  n: 50
  mean: 717.5697299522644
  std: 3.9106710780673457
  chosen: false
  note: ''
- controller: two-layer
  candidate: 4
  params: '{"request_threshold": 0.95, "resume_level": 0.3}'
  n: 50
  mean: 731.5193952292691
  std: 4.003209532403304
  chosen: false
  note: ''
- controller: two-layer
  candidate: 5
  params: '{"request_threshold": 0.95, "resume_level": 0.5}'
  n: 50
  mean: 731.5193952292691
  std: 4.003209532403304
  chosen: false
  note: ''
- controller: two-layer
  candidate: 6
  params: '{"request_threshold": 0.97, "resume_level": 0.3}'
  n: 50
  mean: 735.7043733263656
  std: 4.924296703538933
  chosen: false
  note: ''
- controller: two-layer
  candidate: 7
  params: '{"request_threshold": 0.97, "resume_level": 0.5}'
  n: 50
  mean: 735.7043733263656
  std: 4.924296703538933
  chosen: false
  note: ''
- controller: two-layer
  candidate: 8
  params: '{"request_threshold": 0.98, "resume_level": 0.3}'
  n: 50
  mean: 736.6217302049041
  std: 4.5058802652522685
  chosen: true
  note: ''
- controller: two-layer
  candidate: 9
  params: '{"request_threshold": 0.98, "resume_level": 0.5}'
  n: 50
  mean: 736.6217302049041
  std: 4.5058802652522685
  chosen: false
  note: ''
- controller: two-layer
  candidate: 10
  params: '{"request_threshold": 0.99, "resume_level": 0.3}'
  n: 50
  mean: 734.3561562006569
  std: 5.323484678580959
  chosen: false
  note: ''
- controller: two-layer
  candidate: 11
  params: '{"request_threshold": 0.99, "resume_level": 0.5}'
  n: 50
  mean: 734.3561562006569
  std: 5.323484678580959
  chosen: false
  note: ''
- controller: njnp
  candidate: 0
  params: '{"request_threshold": 0.85, "resume_level": 0.3}'
  n: 50
  mean: 704.9186126714088
  std: 3.7003951001772712
  chosen: false
  note: ''
- controller: njnp
  candidate: 1
  params: '{"request_threshold": 0.85, "resume_level": 0.5}'
  n: 50
  mean: 704.9186126714088
  std: 3.7003951001772712
  chosen: false
  note: ''
- controller: njnp
  candidate: 2
  params: '{"request_threshold": 0.9, "resume_level": 0.3}'
  n: 50
  mean: 719.6053147732468
  std: 3.794811598738411
  chosen: false
  note: ''
- controller: njnp
  candidate: 3
  params: '{"request_threshold": 0.9, "resume_level": 0.5}'
  n: 50
  mean: 719.6053147732468
  std: 3.794811598738411
  chosen: false
  note: ''
- controller: njnp
  candidate: 4
  params: '{"request_threshold": 0.95, "resume_level": 0.3}'
  n: 50
  mean: 733.1376920694411
  std: 4.149773143305133
  chosen: false
  note: ''
- controller: njnp
  candidate: 5
  params: '{"request_threshold": 0.95, "resume_level": 0.5}'
  n: 50
  mean: 733.1376920694411
  std: 4.149773143305133
  chosen: false
  note: ''
- controller: njnp
  candidate: 6
  params: '{"request_threshold": 0.97, "resume_level": 0.3}'
  n: 50
  mean: 735.7399351428187
  std: 4.808486006978935
  chosen: true
  note: ''
- controller: njnp
  candidate: 7
  params: '{"request_threshold": 0.97, "resume_level": 0.5}'
  n: 50
  mean: 735.7399351428187
  std: 4.808486006978935
  chosen: false
  note: ''
- controller: njnp
  candidate: 8
  params: '{"request_threshold": 0.98, "resume_level": 0.3}'
  n: 50
  mean: 731.3230204440498
  std: 8.710349937024207
  chosen: false
  note: ''
- controller: njnp
  candidate: 9
  params: '{"request_threshold": 0.98, "resume_level": 0.5}'
  n: 50
  mean: 731.3230204440498
  std: 8.710349937024207
  chosen: false
  note: ''
- controller: njnp
  candidate: 10
  params: '{"request_threshold": 0.99, "resume_level": 0.3}'
  n: 50
  mean: 705.6411384285093
  std: 15.886460565922201
  chosen: false
  note: ''
- controller: njnp
  candidate: 11
  params: '{"request_threshold": 0.99, "resume_level": 0.5}'
  n: 50
  mean: 705.6411384285093
  std: 15.886460565922201
  chosen: false
  note: ''
- controller: edf
  candidate: 0
  params: '{"request_threshold": 0.85, "resume_level": 0.3}'
  n: 50
  mean: 687.283170993963
  std: 6.306691130856301
  chosen: false
  note: ''
- controller: edf
  candidate: 1
  params: '{"request_threshold": 0.85, "resume_level": 0.5}'
  n: 50
  mean: 687.283170993963
  std: 6.306691130856301
  chosen: false
  note: ''
- controller: edf
  candidate: 2
  params: '{"request_threshold": 0.9, "resume_level": 0.3}'
  n: 50
  mean: 698.5299690744744
  std: 6.767536959989714
  chosen: true
  note: ''
- controller: edf
  candidate: 3
  params: '{"request_threshold": 0.9, "resume_level": 0.5}'
  n: 50
  mean: 698.5299690744744
  std: 6.767536959989714
  chosen: false
  note: ''
- controller: edf
  candidate: 4
  params: '{"request_threshold": 0.95, "resume_level": 0.3}'
  n: 50
  mean: 696.263148034396
  std: 6.029503120489666
  chosen: false
  note: ''
- controller: edf
  candidate: 5
  params: '{"request_threshold": 0.95, "resume_level": 0.5}'
  n: 50
  mean: 696.263148034396
  std: 6.029503120489666
  chosen: false
  note: ''
- controller: edf
  candidate: 6
  params: '{"request_threshold": 0.97, "resume_level": 0.3}'
  n: 50
  mean: 684.7178996720914
  std: 5.5662646053906295
  chosen: false
  note: ''
- controller: edf
  candidate: 7
  params: '{"request_threshold": 0.97, "resume_level": 0.5}'
  n: 50
  mean: 684.7178996720914
  std: 5.5662646053906295
  chosen: false
  note: ''
- controller: edf
  candidate: 8
  params: '{"request_threshold": 0.98, "resume_level": 0.3}'
  n: 50
  mean: 679.4653908028289
  std: 5.823532991178538
  chosen: false
  note: ''
- controller: edf
  candidate: 9
  params: '{"request_threshold": 0.98, "resume_level": 0.5}'
  n: 50
  mean: 679.4653908028289
  std: 5.823532991178538
  chosen: false
  note: ''
- controller: edf
  candidate: 10
  params: '{"request_threshold": 0.99, "resume_level": 0.3}'
  n: 50
  mean: 675.0273832978733
  std: 5.9532535201982535
  chosen: false
  note: ''
- controller: edf
  candidate: 11
  params: '{"request_threshold": 0.99, "resume_level": 0.5}'
  n: 50
  mean: 675.0273832978733
  std: 5.9532535201982535
  chosen: false
  note: ''
