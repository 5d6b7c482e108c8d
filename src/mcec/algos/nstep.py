"""n-step transitions for the replay buffer (``TrainConfig.n_step``).

With n > 1 the buffer stores (o_t, a_t, R_t, o_{t+h}, terminated, gamma^h) instead of one step,
where R_t = sum_{k<h} gamma^k r_{t+k} and h = n, or fewer where the episode ended (terminated or
truncated) first; eq. 22's target becomes z = s R_t + gamma^h (1 - terminated) Q'(O_{t+h}, ...).
A long flight to a needy node then pays within the transition that starts it, instead of reaching
the critic only through n rounds of one-step bootstrapping (Sutton & Barto 2018, sec. 7.1; n = 3
in Rainbow, Hessel et al. 2018, and n = 5 in D4PG, Barth-Maron et al. 2018). The stored actions
are the behaviour policy's, so the return is that of the exploring policy for h - 1 steps: the
uncorrected n-step return those agents use, biased toward the behaviour policy as n grows.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Transition:
    """Transitions of some envs, env-major: obs/next_obs (K, M, D), actions (K, M, A), rewards
    (K, M), terminated (K,) bool, state/next_state (K, S) or None. ``next_obs`` is the true next
    observation (the final one where an env ended). For n-step transitions, rewards are the
    discounted sums R and ``discount`` is gamma^h (K,)."""

    obs: NDArray[np.float32]
    actions: NDArray[np.float64]
    rewards: NDArray[np.float64]
    next_obs: NDArray[np.float32]
    terminated: NDArray[np.bool_]
    state: NDArray[np.float32] | None = None
    next_state: NDArray[np.float32] | None = None
    discount: NDArray[np.float64] | None = None


@dataclass(frozen=True)
class Step(Transition):
    """One batched env step of all B envs, and ``done`` (B,): termination or truncation (the env
    resets after it)."""

    done: NDArray[np.bool_] = field(kw_only=True)


class NStepAccumulator:
    """Turns batched one-step transitions into n-step ones, env by env.

    :meth:`push` takes step t and returns the transitions complete at t: for every env, the one
    that started n - 1 steps earlier and, where the env's episode ended at t, also every later
    start of that episode (with h < n). No transition spans two episodes. :meth:`flush` cuts the
    rest at a round's end.
    """

    def __init__(self, n: int, gamma: float, num_envs: int) -> None:
        if n < 1:
            raise ValueError(f"n_step must be at least 1, got {n}")
        self.n, self.gamma, self.num_envs = n, gamma, num_envs
        self._steps: deque[Step] = deque(maxlen=n)
        self._pending: deque[NDArray[np.bool_]] = deque(maxlen=n)

    @property
    def pending(self) -> int:
        """How many (env, start) pairs wait for their horizon."""
        return int(sum(p.sum() for p in self._pending))

    def push(self, step: Step) -> list[Transition]:
        if step.done.shape != (self.num_envs,):
            raise ValueError(f"done has shape {step.done.shape}, expected ({self.num_envs},)")
        self._steps.append(step)
        self._pending.append(np.ones(self.num_envs, dtype=bool))
        out = []
        ages = len(self._steps)
        for i, pending in enumerate(self._pending):
            h = ages - i  # steps from this start to step t, inclusive
            due = pending & (step.done | (h == self.n))
            if due.any():
                out.append(self._transition(i, h, due))
                pending &= ~due
        return out

    def flush(self) -> list[Transition]:
        """Every pending transition, cut at the last step pushed (the trainer's round resets the
        envs there, a truncation, so each bootstraps from its last next observation)."""
        out = []
        ages = len(self._steps)
        for i, pending in enumerate(self._pending):
            if pending.any():
                out.append(self._transition(i, ages - i, pending.copy()))
                pending[:] = False
        self._steps.clear()
        self._pending.clear()
        return out

    def _transition(self, start: int, h: int, envs: NDArray[np.bool_]) -> Transition:
        steps = list(self._steps)[start:]
        first, last = steps[0], steps[-1]
        ret = np.zeros_like(first.rewards[envs], dtype=np.float64)
        for k, s in enumerate(steps):
            ret += self.gamma**k * s.rewards[envs]
        return Transition(
            obs=first.obs[envs], actions=first.actions[envs], rewards=ret,
            next_obs=last.next_obs[envs], terminated=last.terminated[envs],
            state=None if first.state is None else first.state[envs],
            next_state=None if last.next_state is None else last.next_state[envs],
            discount=np.full(int(envs.sum()), self.gamma**h))
