# configs/sweeps/scenarios-requests.yaml on held-out node maps (issue 21): the heuristics under
# information.model requests, 10 held-out seeds on each of 5 held-out maps and on each preset's
# own map beside them. Descriptive: no hypothesis is tested.
#   mcec sweep configs/sweeps/scenarios-requests-heldout.yaml --workers 2   # minutes on 2 cores
#   mcec report runs/sweeps/scenarios-requests-heldout
base: scenarios-requests.yaml
name: scenarios-requests-heldout
description: The heuristics on every scenario under the requests information model, on held-out node maps.
eval:
  seeds: 10
  layouts: 5
  trajectory: false
