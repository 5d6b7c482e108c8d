# Untrained per-UAV set actors under the paper's o_j with the safety filter
# (configs/sweeps/charge-kl-local-peruav-safe.yaml), with five pointer priors: the charging
# prior, stronger distance terms, and a term for the age of each UAV's own reading. Evaluation
# only (no training): about 80 s on 2 cores. Results: docs/lab-log.md, twelfth round.
#   mcec sweep configs/sweeps/prior-probe-local.yaml --workers 2
#   mcec report runs/sweeps/prior-probe-local
base: charge-kl-local-peruav-safe.yaml
name: prior-probe-local
description: untrained per-UAV actors with other pointer priors, paper's o_j, safety filter.
methods: [prior]
seeds: [0, 1, 2]
grid:
  train.network.pointer_prior_weights:
    - {dist: -0.5, energy: -4.0, team_closer: -3.0, charging: 4.0}
    - {dist: -2.0, energy: -4.0, team_closer: -3.0, charging: 4.0}
    - {dist: -4.0, energy: -4.0, team_closer: -3.0, charging: 4.0}
    - {dist: -0.5, energy: -4.0, team_closer: -3.0, charging: 4.0, age: 2.0}
    - {dist: -0.5, energy: -4.0, team_closer: -3.0, charging: 4.0, age: 4.0}
