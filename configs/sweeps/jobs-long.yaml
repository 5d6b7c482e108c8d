# Issue 22, the budget question: the configuration of jobs-requests.yaml on `stressed`, trained
# three times as long. Written, with its hypothesis and seeds, before any of its runs started
# (2026-12-22, 12:40 UTC).
# Evidence behind it: in jobs-requests (800 episodes, 3 seeds) MAPPO [job actions, set, delivery
# reward] reached 78.3 % held-out survival on stressed against tuned Two-Layer's 96.9 %
# (-18.6 points [-19.6, -17.6]). One exploratory seed trained longer (results/jobs-long-probe,
# not pre-registered, stopped at 1,600 episodes) was still rising by about 2 points per 320
# episodes: 77.9 % (800), 81.3 % (1,280), 83.6 % (1,600). This sweep asks where the curve ends
# at 2,400 episodes, with 3 seeds and intervals; nothing else in the configuration changes.
# The training seeds are the same 0-2 as jobs-requests (the same runs, continued longer in
# effect), and the held-out episodes are the same 5 maps x 10 seeds.
# Budget: 2,400 episodes of 500 slots (1.2M env steps), about 45-60 min per run on one core,
# three times the issue's 20-minute budget: a measurement of the curve, not a method choice.
#   mcec sweep configs/sweeps/jobs-long.yaml --workers 3
#   mcec report runs/sweeps/jobs-long
name: jobs-long
description: MAPPO with job actions, the node scorer and the delivery reward at 2,400 episodes (three times jobs-requests' budget), against tuned heuristics on stressed under requests, on held-out node maps.
preset: stressed
env:
  information.model: requests
tuned: [../tuned/stressed-requests-survival_rate.yaml]
hypothesis:
  claim: >-
    MAPPO [job actions, set, delivery reward], trained from scratch for 2,400 episodes, keeps
    more nodes alive than the strongest tuned heuristic on held-out node maps of stressed under
    the requests information model.
  metric: survival_rate
  comparison: >-
    mappo minus the best tuned heuristic on survival rate (chosen by the report among the tuned
    heuristics), paired on the same 50 held-out episodes (5 maps x 10 seeds); idle and the
    default heuristics beside it, not tested. Secondary, descriptive (no test): the validation
    curve in each run's eval.csv, and the gain over jobs-requests' 800-episode runs of the same
    seeds.
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus the
    heuristic's mean over the shared episodes)
  alpha: 0.05
train:
  action_mode: job
  features: {kind: set}
  network: {actor_hidden: [64]}
  num_envs: 16
  episodes: 2400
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
methods: [mappo, idle, partition-greedy, kmeans, two-layer, njnp, edf,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
