# Issue 22, the first change of approach after the budget question: MAPPO's critic on the global
# state instead of the three UAVs' joint observation. Written, with its hypothesis and seeds,
# before any of its runs started (2026-12-22, 15:26 UTC, commit 9ee3a86).
# Evidence behind it: jobs-requests (800 episodes) and jobs-long (2,400) trained MAPPO [job
# actions, set, delivery reward] with critics on the joint observation, which under `requests`
# holds only what the UAVs sensed and what nodes reported; held-out survival 78.3 % and 86.3 %
# against tuned Two-Layer's 96.9 % (-18.6 and -10.6 points). docs/lab-log.md, twenty-first round:
# two budget measurements of one direction are made, so the next attempt changes the approach.
# A critic is used only in training (centralised training, decentralised execution); Yu et al.
# 2022 (MAPPO) give it the environment's state. The actors are unchanged: they read eq. 11 under
# `requests`, as the heuristics do. The method, named by what it changes: MAPPO [job actions,
# set, delivery reward, state critic].
# Everything else is jobs-requests' configuration on stressed: 800 episodes, seeds 0-2, the same
# 50 held-out episodes (5 maps x 10 seeds), tuned heuristics from
# configs/tuned/stressed-requests-survival_rate.yaml. The joint-observation runs of
# jobs-requests play the same episodes from their committed folders (mappo-joint-obs, not
# trained again), for the secondary comparison.
#   mcec sweep configs/sweeps/jobs-state-critic.yaml --workers 3
#   mcec report runs/sweeps/jobs-state-critic
name: jobs-state-critic
description: MAPPO with job actions, the node scorer, the delivery reward and a critic on the global state, against tuned heuristics and the joint-observation critic's runs, on stressed under requests, on held-out node maps.
preset: stressed
env:
  information.model: requests
tuned: [../tuned/stressed-requests-survival_rate.yaml]
pretrained:
  mappo-joint-obs:
    - ../../results/jobs-requests/runs/mappo-s0-9d69f603edb8
    - ../../results/jobs-requests/runs/mappo-s1-b2e7073ce123
    - ../../results/jobs-requests/runs/mappo-s2-a525ccc961f3
hypothesis:
  claim: >-
    MAPPO [job actions, set, delivery reward, state critic], trained from scratch for 800
    episodes, keeps more nodes alive than the strongest tuned heuristic on held-out node maps of
    stressed under the requests information model.
  metric: survival_rate
  comparison: >-
    mappo minus the best tuned heuristic on survival rate (chosen by the report among the tuned
    heuristics), paired on the same 50 held-out episodes (5 maps x 10 seeds). Secondary, tested
    the same way: mappo minus mappo-joint-obs (jobs-requests' joint-observation runs of the same
    seeds, their per-episode mean over the 3 seeds), whether the state critic learns faster at
    the same budget. Idle and the default heuristics beside it, not tested.
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus the
    other method's mean over the shared episodes)
  alpha: 0.05
  baseline: mappo-joint-obs
train:
  action_mode: job
  critic_input: state
  features: {kind: set}
  network: {actor_hidden: [64]}
  num_envs: 16
  episodes: 800
  gamma: 0.99
  eval_interval: 160
  eval_episodes: 8
  checkpoint_interval: 160
  keep_checkpoints: 1
  torch_threads: 1
  tensorboard: true
  ppo: {lr: 0.001, epochs: 4, delivery_reward: 10.0, eval_choice: sample, job_level: 0.55}
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [mappo, mappo-joint-obs, idle, partition-greedy, kmeans, two-layer, njnp, edf,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
