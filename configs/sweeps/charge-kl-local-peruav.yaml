# configs/sweeps/charge-kl-local.yaml (the paper's local observation o_j: each UAV's own node
# readings, its position and battery, no teammates) with one set actor per UAV
# (network.set_actor: per_uav), the paper's one actor network per UAV. The shared set actor of
# charge-kl-local cannot tell co-located UAVs apart and flies all three as one stack; separate
# actors can split it, though untrained they play alike (docs/lab-log.md, eleventh round).
#   mcec sweep configs/sweeps/charge-kl-local-peruav.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local-peruav
base: charge-kl-local.yaml
name: charge-kl-local-peruav
description: charge-kl-local with one set actor per UAV (the paper's local observation).
seeds: [0, 1, 2]
train:
  network: {set_actor: per_uav}
