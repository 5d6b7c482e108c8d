# Issue 22, the second change of approach: MAPPO started by behaviour cloning of the strongest
# tuned heuristic, tuned Two-Layer, then trained by PPO; compared against Two-Layer itself, as
# the issue's rules ask of a cloned start. Written, with its hypothesis and seeds, before any of
# its runs started (2026-12-22, 15:58 UTC, commit e73f7e4).
# Evidence behind the configuration (exploratory, training seed 0, not committed): tuned
# Two-Layer on stressed under requests charges a node from below 0.5 E_cap to 0.55 E_cap in 3-5
# slots, so it makes about 460 node decisions per episode and never waits (no stay choices in
# 7,376 decisions of 16 episodes). A node scorer cloned from 16 episodes (50 passes, lr 3e-3)
# chose the teacher's node in 57 % of the decisions and kept 80.6 % of the nodes alive on 8
# validation seeds (argmax; 79.6 % sampled), against the teacher's 96 %: the node scorer's
# features (offset, distance, energy, age, dead, nearest teammate) do not carry Two-Layer's
# clusters and tour order, so the clone starts below the teacher, near where MAPPO from scratch
# is at 800 episodes (78.3 %). From 64 episodes (29,369 decisions, 30 passes, lr 3e-3, the
# settings below) it chose the teacher's node in 58 % and kept 83.6 % alive by argmax, 80.5 %
# sampled; so this sweep evaluates by argmax (ppo.eval_choice: mode), unlike jobs-requests,
# whose spread policies played better sampled.
# The method, named by what it changes: MAPPO [job actions, set, delivery reward, cloned from
# two-layer]; the teacher's parameters are configs/tuned/stressed-requests-survival_rate.yaml's
# for two-layer. The first 5 PPO rounds (80 episodes) fit only the critic. Everything else is
# jobs-requests' configuration on stressed: 800 episodes, seeds 0-2, the same 50 held-out
# episodes (5 maps x 10 seeds). mappo-clone-only is the same start with no PPO (episodes: 0),
# the clone itself, for the secondary comparison: does PPO add to the clone?
#   mcec sweep configs/sweeps/jobs-clone.yaml --workers 3
#   mcec report runs/sweeps/jobs-clone
name: jobs-clone
description: MAPPO with job actions, the node scorer and the delivery reward, started by behaviour cloning of tuned Two-Layer, against tuned Two-Layer and the clone alone, on stressed under requests, on held-out node maps.
preset: stressed
env:
  information.model: requests
tuned: [../tuned/stressed-requests-survival_rate.yaml]
learned:
  mappo-clone-only: {algo: mappo, episodes: 0}
hypothesis:
  claim: >-
    MAPPO [job actions, set, delivery reward, cloned from two-layer], started by behaviour
    cloning of tuned Two-Layer and trained for 800 episodes, keeps more nodes alive than tuned
    Two-Layer (the strongest tuned heuristic and the one it cloned) on held-out node maps of
    stressed under the requests information model.
  metric: survival_rate
  comparison: >-
    mappo minus the best tuned heuristic on survival rate (chosen by the report among the tuned
    heuristics; tuned Two-Layer in jobs-requests and jobs-long), paired on the same 50 held-out
    episodes (5 maps x 10 seeds). Secondary, tested the same way: mappo minus mappo-clone-only
    (the cloned start of each seed, no PPO; the per-episode mean over its 3 seeds), whether PPO
    improves on the clone. Idle and the default heuristics beside it, not tested.
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus the
    other method's mean over the shared episodes)
  alpha: 0.05
  baseline: mappo-clone-only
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
  ppo:
    lr: 0.001
    epochs: 4
    delivery_reward: 10.0
    eval_choice: mode
    job_level: 0.55
    clone:
      controller: two-layer
      params: {request_threshold: 0.5, target_level: 0.55, energy_aware: true,
               reserve_fraction: 0.02, resume_level: 0.3, period_slots: 25, balance: true,
               n_init: 4, random_state: 0, tsp_budget_s: 0.02}
      rounds: 4
      epochs: 30
      lr: 0.003
      batch_size: 256
      critic_rounds: 5
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [mappo, mappo-clone-only, idle, partition-greedy, kmeans, two-layer, njnp, edf,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
