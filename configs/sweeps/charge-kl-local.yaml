# configs/sweeps/charge-kl.yaml with the paper's local observation (sec. 3.2, o_j: the node
# energies the UAV sensed within its charging range, the latest reading elsewhere; its own
# position and battery; no teammates' positions). The learned methods of charge-kl read every
# node's true energy and their teammates' offsets, which leaves IDDPG's local critic little that
# MADDPG's joint critic adds. Here only the joint critic sees where the teammates are, through
# their observations; the prior's team_closer term is 0. Not yet run (docs/training-log.md, ninth
# round, next steps); about 80 min on 2 cores.
#   mcec sweep configs/sweeps/charge-kl-local.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local
base: charge-kl.yaml
name: charge-kl-local
description: configs/sweeps/charge-kl.yaml with the paper's local observation (no global node energies, no teammates).
train:
  env_overrides:
    observation.global_nodes: false
    observation.see_teammates: false
