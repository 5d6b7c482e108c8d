# Issue 22, method selection: a policy learned from scratch with job actions, against the tuned
# heuristics, on `stressed` and `bursty` under the requests information model. Written, with its
# hypothesis and seeds, before any of its runs started (2026-12-22).
# Evidence behind the configuration (exploratory probes on stressed, training seed 0, not
# committed; docs/lab-log.md, nineteenth round): MAPPO with job actions and the node scorer
# and eq. 14's reward alone did not move its policy in 480 episodes (gamma 0.95 or 0.995, lr
# 5e-4 or 3e-3: KL per round ~1e-5, training survival flat at the random-job level of 60 %). With
# the delivery reward (ppo.delivery_reward 10) its training survival rose from 60.7 % to 69.2 %
# in 464 episodes and was still rising; the argmax of the still-spread policy played far worse
# than the policy (35.5 % against 63.4 % when sampled, at 304 episodes), so it is evaluated by
# sampling (ppo.eval_choice: sample, seeded).
# The method, named by what it changes: MAPPO [job actions, set, delivery reward]. Learned from
# scratch: uniform start (zero output layers), no heuristic in the loop, its actors read the
# eq. 11 observation under information.model requests (what they sense and what nodes report),
# the same information the heuristics get. Budget: 800 episodes of 500 slots (400k env steps),
# about 20 min per run on one core.
# Baselines: every heuristic at its defaults, and tuned: mcec tune --metric survival_rate on
# training seeds 0-9 x training maps 0-4, under requests, over target_level {0.52, 0.55, 0.6,
# 0.7, 0.8, 0.9, 0.95, 1.0} at request_threshold 0.5 (configs/tuned/*-requests-survival_rate
# .yaml). Earlier passes on the same seeds and maps fixed that grid: request_threshold 0.5, 0.7
# and 0.9 differ by at most 0.002 under requests (a node reports below the env's 0.5 anyway),
# 0.4 is far worse, and survival rises as target_level falls toward 0.5 (Two-Layer on stressed
# 86.8 % at 0.95, 91.3 % at 0.8, 96.5 % at 0.55).
# The job action's release level, ppo.job_level, is set to 0.55, the level the tuning chose
# for the strongest heuristics on stressed, so that the learned method is not held to a rule
# that its baselines are tuned away from.
#   mcec sweep configs/sweeps/jobs-requests.yaml --workers 2
#   mcec report runs/sweeps/jobs-requests
name: jobs-requests
description: MAPPO with job actions, the node scorer and the delivery reward, against tuned heuristics on stressed and bursty under requests, on held-out node maps.
preset: stressed
env:
  information.model: requests
grid:
  preset: [stressed, bursty]
tuned: [../tuned/stressed-requests-survival_rate.yaml, ../tuned/bursty-requests-survival_rate.yaml]
hypothesis:
  claim: >-
    MAPPO [job actions, set, delivery reward], trained from scratch for 800 episodes, keeps more
    nodes alive than the strongest tuned heuristic on held-out node maps, on stressed and on
    bursty under the requests information model.
  metric: survival_rate
  comparison: >-
    mappo minus the best tuned heuristic on survival rate (chosen per grid point by the report
    among the tuned heuristics), paired on the same 50 held-out episodes (5 maps x 10 seeds);
    decided per scenario; idle and the default heuristics beside it, not tested
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus the
    heuristic's mean over the shared episodes)
  alpha: 0.05
train:
  action_mode: job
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
methods: [mappo, idle, partition-greedy, kmeans, two-layer, njnp, edf,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
