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
REGISTRY: dict[str, PolicyFactory] = {}


def register(name: str) -> Callable[[_F], _F]:
    """Class decorator: make a controller constructible by name."""

    def deco(factory: _F) -> _F:
        if name in REGISTRY:
            raise ValueError(f"controller {name!r} is registered twice")
        REGISTRY[name] = factory
        return factory

    return deco
