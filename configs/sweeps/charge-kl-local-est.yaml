# configs/sweeps/charge-kl-local.yaml with two changes that keep the actors' node knowledge
# local but let them tell each other apart (docs/lab-log.md, tenth round): each UAV sees
# its teammates' offsets (observation.see_teammates; without it the shared set actor flies the
# UAVs as one stack), and reads a node's energy as its last reading less the middle of the
# consumption range per slot since (features.energy_estimate, the heuristics' estimate under
# information.model local). Each UAV still knows only the nodes it sensed itself; MADDPG's joint
# critic reads every UAV's memory, IDDPG's only its own. Over 8 seeds each, MADDPG gives
# 733.7 J on the 10 test seeds, IDDPG 726.9 J and the untrained actor 727.0 J (552.2 J under
# charge-kl-local). Results: docs/lab-log.md, eleventh and twelfth rounds. 16 trainings
# of 900-1,650 s each with two at a time (AMD host / Xeon): about 2-3.5 h on 2 cores.
#   mcec sweep configs/sweeps/charge-kl-local-est.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local-est
base: charge-kl-local.yaml
name: charge-kl-local-est
description: charge-kl-local with teammates in view and estimated node energies (local node knowledge).
seeds: [0, 1, 2, 3, 4, 5, 6, 7]
train:
  features: {energy_estimate: true}
  env_overrides:
    observation.see_teammates: true
