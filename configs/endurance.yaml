# Scenario 'endurance' (docs/scenarios.md): UAVs with a realistic battery must return to a depot.
# 100 Wh (360 kJ) for a 2 kg airframe (the propulsion model's W = 20 N) against 168 W of hover power
# plus the 100 W transmitter: about 22 minutes of charging work, a third of the 53-minute episode.
# One depot at the centre recharges at 100 W (about 1C). 160 nodes make the energy budget bind:
# with 40 nodes even one battery per UAV suffices.
# Numbers use YAML floats with a dot (1.0e-3, not 1e-3).
scenario:
  area_size_m: 1000.0
  num_nodes: 160                # endurance (paper: 40)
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
charging:
  effective_power_w: 15.0
  radius_m: 10.0
  path_loss_exponent: 2.0
  delta_m: 1.0
  transmit_power_w: 100.0
  hover_speed_fraction: 0.1
uav:
  max_speed_mps: 15.0
  altitude_m: 10.0
  altitude_mode: fixed
  min_altitude_m: 5.0
  max_altitude_m: 50.0
  battery_j: 360000.0           # endurance (paper: 1080000.0)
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
  positions_m: [[500.0, 500.0]]  # endurance: one depot at the centre (paper: none)
  mode: recharge
  recharge_power_w: 100.0
  swap_time_s: 120.0
  radius_m: 10.0
reward:
  avg_weight: 1.0
  avg_mode: level
  death_penalty: 5.0
  collision_penalty: 10.0
  death_mode: event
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
