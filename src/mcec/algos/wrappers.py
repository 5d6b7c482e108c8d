"""Training-time transforms of the BSSN env, as wrappers over the vec env, so that the trainer's
loop stays generic over any :class:`mcec.algos.vecenv.VecEnv`.

- :class:`HoverMap`: the env executes ``hover_deadzone(a)``; the buffer stores ``a``.
- :class:`NodeShaping`: ``r + w (gamma Phi(o') - Phi(o))`` per UAV (Ng et al. 1999).
- :class:`Guided`: the first ``n`` envs play a heuristic controller instead of the actor; the
  actor-space action that maps to its command is reported in ``info["actor_actions"]``, which
  the trainer stores in place of the action it sent.

:func:`wrap_for_training` stacks the ones a :class:`TrainConfig` asks for, in this order from
the outside in: Guided, HoverMap, NodeShaping (shaping reads the env's own observations).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from mcec.algos.features import hover_deadzone, hover_preimage, node_potential
from mcec.algos.vecenv import VecEnv
from mcec.config import EnvConfig
from mcec.policies.base import Policy

if TYPE_CHECKING:
    from mcec.algos.config import TrainConfig

StepResult = tuple[NDArray[np.float32], NDArray[Any], NDArray[np.bool_], NDArray[np.bool_],
                   dict[str, Any]]


class VecEnvWrapper:
    """Passes the interface of :class:`VecEnv` (and any other attribute) to ``env``."""

    def __init__(self, env: VecEnv) -> None:
        self.env = env

    def __getattr__(self, name: str) -> Any:
        if name == "env":  # not set yet (copy, pickle): no recursion through it
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def unwrapped(self) -> Any:
        """The innermost env (a heuristic controller reads its simulator state)."""
        env: Any = self.env
        while isinstance(env, VecEnvWrapper):
            env = env.env
        return env

    @property
    def num_envs(self) -> int:
        return self.env.num_envs

    @property
    def num_agents(self) -> int:
        return self.env.num_agents

    @property
    def obs_dim(self) -> int:
        return self.env.obs_dim

    @property
    def state_dim(self) -> int:
        return self.env.state_dim

    @property
    def action_dim(self) -> int:
        return self.env.action_dim

    @property
    def single_observation_space(self) -> spaces.Box[Any]:
        return self.env.single_observation_space

    @property
    def single_action_space(self) -> spaces.Box[Any]:
        return self.env.single_action_space

    def reset(self, seed: Any = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        return self.env.reset(seed=seed)

    def step(self, actions: Any) -> StepResult:
        return self.env.step(actions)


class HoverMap(VecEnvWrapper):
    """The env gets :func:`mcec.algos.features.hover_deadzone` of the action (``||a_xy|| <= d``
    hovers exactly); the caller keeps the action itself (``hover_deadzone`` of the config)."""

    def __init__(self, env: VecEnv, deadzone: float) -> None:
        super().__init__(env)
        self.deadzone = deadzone

    def step(self, actions: Any) -> StepResult:
        return self.env.step(hover_deadzone(actions, self.deadzone))


class NodeShaping(VecEnvWrapper):
    """Adds ``weight (gamma Phi(o') - Phi(o))`` to every UAV's reward, ``Phi`` the potential of
    :func:`mcec.algos.features.node_potential` (minus the distance to the nearest observed node
    below ``full`` of its capacity), 0 after a termination; ``node_shaping`` of the config."""

    def __init__(self, env: VecEnv, env_cfg: EnvConfig, weight: float, full: float,
                 gamma: float) -> None:
        from mcec.sim.observation import observation_layout

        super().__init__(env)
        self.weight, self.full, self.gamma = weight, full, gamma
        self.layout = observation_layout(env_cfg)
        self.relative = env_cfg.observation.node_frame == "relative"
        self.obs: NDArray[np.float32] | None = None

    def shaping(self, obs: NDArray[np.float32], next_obs: NDArray[np.float32],
                term: NDArray[np.bool_]) -> NDArray[np.float64]:
        """(B, M) ``gamma Phi(o') - Phi(o)`` with ``Phi = 0`` after a termination."""
        phi = node_potential(obs, self.layout, self.relative, self.full)
        phi_next = node_potential(next_obs, self.layout, self.relative, self.full) * (
            1.0 - term[:, None])
        return self.gamma * phi_next - phi

    def reset(self, seed: Any = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        self.obs, info = self.env.reset(seed=seed)
        return self.obs, info

    def step(self, actions: Any) -> StepResult:
        assert self.obs is not None, "reset() first"
        next_obs, rewards, term, trunc, info = self.env.step(actions)
        rewards = rewards + self.weight * self.shaping(self.obs, info["final_observation"], term)
        self.obs = next_obs
        return next_obs, rewards, term, trunc, info


class Guided(VecEnvWrapper):
    """The first ``n`` envs play ``controller`` instead of the action sent; ``n`` is an attribute
    the caller may change between steps (the trainer guides every env during its warm-up).
    ``info["actor_actions"]`` is the action sent with those envs' rows replaced by the
    actor-space action (:func:`mcec.algos.features.hover_preimage`) that maps to the
    controller's command: what the buffer stores (``warmup_controller``, ``guided_envs``)."""

    def __init__(self, env: VecEnv, controller: Policy, n: int, deadzone: float) -> None:
        super().__init__(env)
        self.controller, self.n, self.deadzone = controller, n, deadzone
        self.obs: NDArray[np.float32] | None = None

    def reset(self, seed: Any = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        self.obs, info = self.env.reset(seed=seed)
        self.controller.reset(self.unwrapped, np.ones(self.num_envs, dtype=bool))
        return self.obs, info

    def step(self, actions: Any) -> StepResult:
        assert self.obs is not None, "reset() first"
        if self.n:  # the caller's array stays as it sent it
            actions = np.array(actions, dtype=np.float64, copy=True)
            command = self.controller.act(self.obs, self.unwrapped)
            actions[:self.n] = hover_preimage(command[:self.n], self.deadzone)
        next_obs, rewards, term, trunc, info = self.env.step(actions)
        info["actor_actions"] = actions
        done = info["episode_done"]
        if done.any():
            self.controller.reset(self.unwrapped, done)
        self.obs = next_obs
        return next_obs, rewards, term, trunc, info


def wrap_for_training(env: VecEnv, cfg: TrainConfig, env_cfg: EnvConfig | None) -> VecEnv:
    """``env`` with the transforms ``cfg`` asks for (none: ``env`` itself)."""
    if cfg.experimental.node_shaping > 0:
        assert env_cfg is not None  # TrainConfig's rules: node_shaping needs the BSSN env
        x = cfg.experimental
        env = NodeShaping(env, env_cfg, x.node_shaping, x.node_shaping_full, cfg.gamma)
    if cfg.hover_deadzone > 0:
        env = HoverMap(env, cfg.hover_deadzone)
    if cfg.warmup_controller is not None:
        from mcec.policies.registry import make_policy

        env = Guided(env, make_policy(cfg.warmup_controller), cfg.guided_envs,
                     cfg.hover_deadzone)
    return env
