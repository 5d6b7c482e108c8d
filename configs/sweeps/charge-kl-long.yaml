# configs/sweeps/charge-kl.yaml trained for 176 episodes instead of 104 (docs/lab-log.md, ninth
# round): does MADDPG keep rising where IDDPG declines? The exploration noise anneals over the
# first half of the episodes, 88 here.
#   mcec sweep configs/sweeps/charge-kl-long.yaml --workers 2     # about 2 h on 2 cores
#   mcec report runs/sweeps/charge-kl-long
base: charge-kl.yaml
name: charge-kl-long
description: configs/sweeps/charge-kl.yaml with 176 training episodes.
train:
  episodes: 176
