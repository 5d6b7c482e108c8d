"""The one controller protocol that learned policies and heuristics share."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Literal, Protocol, TypeVar, runtime_checkable

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from mcec.envs.vector import BSSNVecEnv

Information = Literal["local", "global"]


@runtime_checkable
class Policy(Protocol):
    """Maps the batched observations to velocity actions for every UAV of every environment.

    ``information`` says what the controller reads: ``"local"`` controllers use only ``obs``
    (eq. 11), as the paper's decentralized actors do; ``"global"`` controllers also read the
    simulator's true state ``env.core.state`` (node energies, positions, consumption), as the
    paper's heuristics do.
    """

    name: str
    information: Information

    def reset(self, env: BSSNVecEnv, mask: NDArray[np.bool_]) -> None:
        """Forget per-episode memory for the environments where ``mask`` is True."""
        ...

    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv) -> NDArray[np.float64]:
        """(B, M, obs_dim) observations -> (B, M, 3) actions in [-1, 1]."""
        ...


PolicyFactory = Callable[..., Any]
_F = TypeVar("_F", bound=PolicyFactory)
_REGISTRY: dict[str, PolicyFactory] = {}


def register(name: str) -> Callable[[_F], _F]:
    """Class decorator: make a controller constructible by name."""

    def deco(factory: _F) -> _F:
        if name in _REGISTRY:
            raise ValueError(f"controller {name!r} is registered twice")
        _REGISTRY[name] = factory
        return factory

    return deco


def registered() -> list[str]:
    _load_builtin()
    return sorted(_REGISTRY)


def make_policy(name: str, **kwargs: object) -> Policy:
    """A registered controller by name (``mcec evaluate --controller NAME``)."""
    _load_builtin()
    if name not in _REGISTRY:
        import difflib

        close = difflib.get_close_matches(name, list(_REGISTRY), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"unknown controller {name!r}{hint}; known: {sorted(_REGISTRY)}")
    policy: Policy = _REGISTRY[name](**kwargs)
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
