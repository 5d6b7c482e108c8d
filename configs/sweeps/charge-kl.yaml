# The paper comparison of issue 4 with the charging prior, trained anchored to it: configs/sweeps/
# charge.yaml with the actor's loss plus 1.0 x KL(pi || pi_0) to the pointer of the untrained
# actor (prior_kl) and Table 1's actor learning rate, 1e-4 (docs/lab-log.md, eighth round).
# MADDPG and IDDPG over 3 seeds, the untrained actor ('prior') and the heuristics, on the same 10
# held-out seeds of the paper preset.
#   mcec sweep configs/sweeps/charge-kl.yaml --workers 2     # about 80 min on 2 cores
#   mcec report runs/sweeps/charge-kl
base: charge.yaml
name: charge-kl
description: MADDPG and IDDPG with set networks, trained anchored to the charging prior, against the heuristics.
train:
  actor_lr: 1.0e-4
  prior_kl: 1.0
