"""Built-in heuristic controllers; importing this package registers them."""

from mcec.policies.heuristics.floors import IdlePolicy, RandomPolicy

__all__ = ["IdlePolicy", "RandomPolicy"]
