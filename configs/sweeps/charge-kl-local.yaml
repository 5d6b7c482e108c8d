# configs/sweeps/charge-kl.yaml with the paper's local observation (sec. 3.2, o_j: the node
# energies the UAV sensed within its charging range, the latest reading elsewhere; its own
# position and battery; no teammates' positions), over 6 training seeds. The learned methods of
# charge-kl read every node's true energy and their teammates' offsets, which leaves IDDPG's
# local critic little that MADDPG's joint critic adds; here only the joint critic sees where the
# teammates are, through their observations. What it shows instead (docs/lab-log.md, tenth
# round): the shared set actor cannot tell UAVs apart once they stand on the same spot, and the
# charging prior sends all three to the same first node, so they fly as one stack. 12 trainings
# of about 1,350 s each with two at a time: about 2 h 20 min on 2 cores (it ran as two sweeps
# side by side, seeds 0-2 and 3-5, in 2 h 9 min).
#   mcec sweep configs/sweeps/charge-kl-local.yaml --workers 2
#   mcec report runs/sweeps/charge-kl-local
base: charge-kl.yaml
name: charge-kl-local
description: configs/sweeps/charge-kl.yaml with the paper's local observation (no global node energies, no teammates), 6 training seeds.
seeds: [0, 1, 2, 3, 4, 5]
train:
  env_overrides:
    observation.global_nodes: false
    observation.see_teammates: false
