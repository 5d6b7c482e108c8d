"""Controllers: one protocol for learned policies and heuristics, found by name."""

from mcec.policies.base import Policy, make_policy, register, registered

__all__ = ["Policy", "make_policy", "register", "registered"]
