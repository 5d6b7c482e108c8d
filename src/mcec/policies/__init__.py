"""Controllers: one protocol for learned policies and heuristics, found by name."""

from mcec.policies.base import Policy, register
from mcec.policies.registry import accepted_keys, make_policy, registered

__all__ = ["Policy", "accepted_keys", "make_policy", "register", "registered"]
