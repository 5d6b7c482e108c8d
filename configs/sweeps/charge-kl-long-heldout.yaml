# Issue 21: the charge-kl-long comparison re-measured on held-out node maps against tuned
# heuristics. Written, with its hypothesis, before any of its runs finished (2026-12-22).
# The training is charge-kl-long's, unchanged (the paper's fixed map, layout 0); every method then
# plays the same 10 held-out seeds on 5 held-out maps (layout seeds 1,000,000-1,000,004), and on
# the fixed map beside them. The tuned heuristics come from
# configs/tuned/paper-avg_residual_energy_j.yaml (mcec tune on training seeds 0-9 x training
# maps 0-4; docs/baselines.md).
#   mcec sweep configs/sweeps/charge-kl-long-heldout.yaml --workers 3     # about 80 min on 2 cores
#   mcec report runs/sweeps/charge-kl-long-heldout
base: charge-kl-long.yaml
name: charge-kl-long-heldout
description: charge-kl-long's MADDPG variant and its untrained prior against default and tuned heuristics on held-out node maps.
tuned: ../tuned/paper-avg_residual_energy_j.yaml
hypothesis:
  claim: >-
    The charge-kl-long MADDPG variant (set networks, pointer head with the charging prior, KL
    anchor, NJNP-guided training, global node energies, teammates, delta reward), trained on the
    paper's fixed map, keeps a higher time-averaged node energy than the best tuned heuristic on
    held-out node maps.
  metric: avg_residual_energy_j
  comparison: >-
    maddpg minus the tuned heuristic with the highest mean on the held-out episodes, paired on
    the same 50 episodes (5 maps x 10 seeds); the untrained prior and the default heuristics
    beside it
  test: >-
    two-sided paired t-interval over the 3 training seeds (per seed: the run's mean minus the
    heuristic's mean over the shared episodes); survival rate reported the same way, not tested
  alpha: 0.05
eval:
  seeds: 10
  layouts: 5
  trajectory: false
methods: [maddpg, prior, partition-greedy, kmeans, two-layer, njnp, edf, partition-greedy-tuned,
          kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
seeds: [0, 1, 2]
