# configs/sweeps/charge-kl-local-peruav.yaml (the paper's local observation o_j, one set actor
# per UAV) with the safety filter on (safety.filter, docs/model.md 'Safety filter') for every
# method, in training and on the test seeds. Without it, the per-UAV actors' first lesson was
# the collision penalty (C = 10 per UAV and slot, two orders of magnitude above the energy
# term): they split the stack and stopped charging (docs/lab-log.md, eleventh round). With
# the filter the UAVs cannot collide, so the penalty never fires and what is left to learn is
# the charging. Results: docs/lab-log.md, twelfth round.
#   mcec sweep configs/sweeps/charge-kl-local-peruav-safe.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local-peruav-safe
base: charge-kl-local-peruav.yaml
name: charge-kl-local-peruav-safe
description: charge-kl-local-peruav with the safety filter for every method.
seeds: [0, 1, 2]
env:
  safety.filter: true
