"""Built-in heuristic controllers; importing this package registers them.

Which read what (the ``information`` attribute of each): the floors ``idle`` and ``random`` read
nothing but their own observations ("local"); every other heuristic reads the simulator's true
state ``env.core.state`` ("global"), as the paper's baselines do. See ``docs/baselines.md``.
"""

from mcec.policies.heuristics.common import HeuristicConfig, TargetController
from mcec.policies.heuristics.floors import IdlePolicy, RandomPolicy
from mcec.policies.heuristics.on_demand import EDFConfig, EDFPolicy, NJNPConfig, NJNPPolicy
from mcec.policies.heuristics.two_layer import TwoLayerConfig, TwoLayerPolicy
from mcec.policies.heuristics.zones import KMeansConfig, KMeansPolicy, PartitionGreedyPolicy

PAPER_BASELINES = ("partition-greedy", "kmeans", "two-layer")
"""The heuristics of the paper's section 5.1."""

SCHEDULERS = ("njnp", "edf")
"""On-demand schedulers of the WRSN literature, made multi-UAV."""

FLOORS = ("idle", "random")
"""What doing (almost) nothing achieves."""

BASELINES = PAPER_BASELINES + SCHEDULERS + FLOORS
"""Everything ``mcec evaluate --controller all`` compares, in table order."""

__all__ = [
    "BASELINES",
    "FLOORS",
    "PAPER_BASELINES",
    "SCHEDULERS",
    "EDFConfig",
    "EDFPolicy",
    "HeuristicConfig",
    "IdlePolicy",
    "KMeansConfig",
    "KMeansPolicy",
    "NJNPConfig",
    "NJNPPolicy",
    "PartitionGreedyPolicy",
    "RandomPolicy",
    "TargetController",
    "TwoLayerConfig",
    "TwoLayerPolicy",
]
