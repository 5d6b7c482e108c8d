"""Controllers by name: the registry's lookup, with the built-in heuristics loaded on first use
(they register themselves with :func:`mcec.policies.base.register`)."""

from __future__ import annotations

from mcec.policies.base import REGISTRY, Policy


def registered() -> list[str]:
    _load_builtin()
    return sorted(REGISTRY)


def make_policy(name: str, **kwargs: object) -> Policy:
    """A registered controller by name (``mcec evaluate --controller NAME``)."""
    _load_builtin()
    if name not in REGISTRY:
        import difflib

        close = difflib.get_close_matches(name, list(REGISTRY), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"unknown controller {name!r}{hint}; known: {sorted(REGISTRY)}")
    policy: Policy = REGISTRY[name](**kwargs)
    return policy


def _load_builtin() -> None:
    import mcec.policies.heuristics  # noqa: F401  (registers the built-in controllers)


def accepted_keys(name: str) -> set[str]:
    """Parameter names controller ``name`` accepts (its config's fields, or its arguments)."""
    import inspect

    policy = make_policy(name)
    cfg = getattr(policy, "config", None)
    if cfg is not None and hasattr(type(cfg), "model_fields"):
        return set(type(cfg).model_fields)
    params = inspect.signature(type(policy)).parameters
    return {k for k, p in params.items() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}
