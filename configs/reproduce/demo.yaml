# mcec reproduce --preset demo (make demo): the shipped policies beside every heuristic, about a
# minute on 2 cores, no training. The policies are the three training seeds of
# results/charge-kl-long-heldout (docs/results.md): "MADDPG [set, pointer, prior, KL,
# guided, deadzone, global obs, teammates, delta reward]", not the paper's method, the strongest
# learned configuration so far. Every method plays the same 5 held-out seeds on 2 held-out node
# maps and on the paper's map; the tuned heuristics are those of mcec tune (docs/baselines.md).
# The report's paired table says how the policies compare with the best tuned heuristic.
name: reproduce-demo
description: The shipped learned policies against the default and tuned heuristics on held-out maps.
preset: paper
tuned: ../tuned/paper-avg_residual_energy_j.yaml
pretrained:
  maddpg-charge-kl-long:
    - ../../results/charge-kl-long-heldout/runs/maddpg-s0-d507ae942187
    - ../../results/charge-kl-long-heldout/runs/maddpg-s1-8a4dfa16baa3
    - ../../results/charge-kl-long-heldout/runs/maddpg-s2-be4f0867a153
eval:
  seeds: 5
  layouts: 2
methods: [maddpg-charge-kl-long, partition-greedy, kmeans, two-layer, njnp, edf, idle,
          partition-greedy-tuned, kmeans-tuned, two-layer-tuned, njnp-tuned, edf-tuned]
