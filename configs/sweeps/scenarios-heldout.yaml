# configs/sweeps/scenarios.yaml's heuristics on held-out node maps (issue 21): every heuristic at
# request_threshold 0.3 (docs/scenarios.md) on each scenario preset, 10 held-out seeds on each of
# 5 held-out maps (layout seeds 1,000,000-1,000,004) and on the preset's own map beside them.
# Descriptive: no hypothesis is tested.
#   mcec sweep configs/sweeps/scenarios-heldout.yaml --workers 2     # about 30 min on 2 cores
#   mcec report runs/sweeps/scenarios-heldout
base: scenarios.yaml
name: scenarios-heldout
description: The heuristics on every scenario preset, on held-out node maps.
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [partition-greedy, kmeans, two-layer, njnp, edf, idle]
