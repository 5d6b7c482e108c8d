# configs/sweeps/charge-kl-local-peruav-safe.yaml with a pointer prior that also weighs the
# age of each UAV's own reading of a node (+2 x age): each UAV remembers what it sensed, so
# the term differs between UAVs and splits them a little where the charging prior sends all
# three to the same node (untrained: 606.2 J against 596.3 J, 425 against 674 filter
# interventions per episode; configs/sweeps/prior-probe-local.yaml). Results:
# docs/lab-log.md, twelfth round.
#   mcec sweep configs/sweeps/charge-kl-local-peruav-safe-age.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local-peruav-safe-age
base: charge-kl-local-peruav-safe.yaml
name: charge-kl-local-peruav-safe-age
description: charge-kl-local-peruav-safe with a reading-age term in the pointer prior.
seeds: [0, 1, 2]
train:
  network:
    pointer_prior_weights: {dist: -0.5, energy: -4.0, team_closer: -3.0, charging: 4.0, age: 2.0}
