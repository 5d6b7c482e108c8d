"""A preallocated ring buffer of joint transitions.

Storage is env-major, (C, M, ...): a sample is one ``index_select`` per field (4x faster than
advanced indexing of agent-major storage here), the joint observation O of a centralized critic is
a free view of it, and the agent-major (M, W, ...) views the stacked networks take are transposes
that ``torch.bmm`` reads without a copy.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import torch
from numpy.typing import NDArray
from torch import Tensor


class Batch(NamedTuple):
    """W sampled transitions (O^n, A^n, r^n, O^{n+1}) of Algorithm 1, as agent-major views.

    ``terminated`` is 1.0 where the episode ended by termination (no bootstrap, eq. 22 without the
    gamma term); a time-limit truncation is stored as 0.0, so its next value is bootstrapped.
    """

    obs: Tensor  # (M, W, obs_dim)
    actions: Tensor  # (M, W, act_dim), the actions executed (with exploration noise)
    rewards: Tensor  # (M, W) r_{u_j}
    next_obs: Tensor  # (M, W, obs_dim) the true next observation, also at episode ends
    terminated: Tensor  # (W,) float 0/1
    state: Tensor | None  # (W, state_dim) when critics read the global state
    next_state: Tensor | None  # (W, state_dim)
    discount: Tensor | None = None  # (W,) gamma^h of n-step transitions; None: gamma (n = 1)


class ReplayBuffer:
    """Capacity-C ring buffer; the oldest transitions are overwritten first.

    Sampling is uniform over the stored transitions, drawn from the trainer's own
    ``torch.Generator`` (never the global RNG), so a run and its resumption draw the same batches.
    """

    def __init__(self, capacity: int, num_agents: int, obs_dim: int, act_dim: int,
                 state_dim: int | None, device: torch.device | str = "cpu",
                 discounts: bool = False) -> None:
        self.capacity, self.device = capacity, torch.device(device)
        m, c = num_agents, capacity
        f32: dict[str, Any] = {"dtype": torch.float32, "device": self.device}
        self.obs = torch.zeros(c, m, obs_dim, **f32)
        self.next_obs = torch.zeros(c, m, obs_dim, **f32)
        self.actions = torch.zeros(c, m, act_dim, **f32)
        self.rewards = torch.zeros(c, m, **f32)
        self.terminated = torch.zeros(c, **f32)
        self.state = torch.zeros(c, state_dim, **f32) if state_dim else None
        self.next_state = (
            torch.zeros(c, state_dim, **f32) if state_dim else None
        )
        # Each transition's own discount gamma^h, for n-step transitions (mcec.algos.nstep).
        self.discount = torch.zeros(c, **f32) if discounts else None
        self.ptr = 0
        self.size = 0

    def __len__(self) -> int:
        return self.size

    def add(self, obs: NDArray[np.float32], actions: NDArray[Any], rewards: NDArray[Any],
            next_obs: NDArray[np.float32], terminated: NDArray[np.bool_],
            state: NDArray[np.float32] | None = None,
            next_state: NDArray[np.float32] | None = None,
            discount: NDArray[Any] | None = None) -> None:
        """Store B transitions given env-major: obs/next_obs (B, M, D), actions (B, M, A),
        rewards (B, M), terminated (B,), state/next_state (B, S), discount (B,) where the buffer
        keeps discounts."""
        b = obs.shape[0]
        idx = (self.ptr + torch.arange(b)) % self.capacity
        dev = self.device

        def t(a: NDArray[Any]) -> Tensor:
            return torch.as_tensor(np.asarray(a, dtype=np.float32), device=dev)

        self.obs[idx] = t(obs)
        self.next_obs[idx] = t(next_obs)
        self.actions[idx] = t(actions)
        self.rewards[idx] = t(rewards)
        self.terminated[idx] = t(terminated)
        if self.state is not None and self.next_state is not None:
            if state is None or next_state is None:
                raise ValueError("this buffer stores global states: pass state and next_state")
            self.state[idx] = t(state)
            self.next_state[idx] = t(next_state)
        if (discount is None) != (self.discount is None):
            raise ValueError("pass discount exactly when the buffer keeps discounts (n_step > 1)")
        if self.discount is not None and discount is not None:
            self.discount[idx] = t(discount)
        self.ptr = (self.ptr + b) % self.capacity
        self.size = min(self.size + b, self.capacity)

    def sample(self, batch_size: int, generator: torch.Generator) -> Batch:
        """W transitions drawn uniformly with replacement."""
        if self.size == 0:
            raise ValueError("cannot sample from an empty buffer")
        idx = torch.randint(0, self.size, (batch_size,), generator=generator).to(self.device)

        def take(x: Tensor) -> Tensor:
            return x.index_select(0, idx)

        st = take(self.state) if self.state is not None else None
        nst = take(self.next_state) if self.next_state is not None else None
        return Batch(take(self.obs).transpose(0, 1), take(self.actions).transpose(0, 1),
                     take(self.rewards).transpose(0, 1), take(self.next_obs).transpose(0, 1),
                     take(self.terminated), st, nst,
                     take(self.discount) if self.discount is not None else None)

    def state_dict(self) -> dict[str, Any]:
        """The filled part only (a checkpoint of a young run stays small)."""
        n = self.size
        out: dict[str, Any] = {"ptr": self.ptr, "size": n, "capacity": self.capacity}
        for name in ("obs", "next_obs", "actions", "rewards", "terminated"):
            out[name] = getattr(self, name)[:n].cpu().clone()
        for name in ("state", "next_state", "discount"):
            arr = getattr(self, name)
            out[name] = arr[:n].cpu().clone() if arr is not None else None
        return out

    def load_state_dict(self, d: dict[str, Any]) -> None:
        if int(d["capacity"]) != self.capacity:
            raise ValueError(f"buffer capacity {d['capacity']} does not match {self.capacity}")
        n = int(d["size"])
        for name in ("obs", "next_obs", "actions", "rewards", "terminated"):
            getattr(self, name)[:n] = d[name].to(self.device)
        for name in ("state", "next_state", "discount"):
            arr = getattr(self, name)
            if (arr is None) != (d.get(name) is None):
                raise ValueError(f"buffer field {name!r}: stored and expected presence differ")
            if arr is not None:
                arr[:n] = d[name].to(self.device)
        self.ptr, self.size = int(d["ptr"]), n
