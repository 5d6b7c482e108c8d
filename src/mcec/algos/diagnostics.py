"""Why a run does or does not learn: the critic's values against what the policy realises.

:func:`q_calibration` plays the deterministic policy (with its hover map, as evaluation does) and
compares, at every step, each agent's critic value Q_j(x_t, a_t) of the action taken with the
realised discounted return G_j,t = sum_k gamma^k r_j,t+k. A critic that tracks the policy's
value gives ``q_gap`` near 0; one far above the return is overestimating, the failure that lets
an actor chase values that are not there.

Episodes end at the step limit T, where the return is cut: only steps at least
:func:`horizon` before the end count (there gamma^(T - t) < 0.01), unless the episode is too short
for that, when every step counts and the gap includes the cut.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import torch

from mcec.algos.features import hover_deadzone

if TYPE_CHECKING:
    from mcec.algos.learner import Learner
    from mcec.algos.vecenv import VecEnv


def horizon(gamma: float, tol: float = 0.01) -> int:
    """Steps after which gamma^k < ``tol``: the tail a cut return misses is below ``tol`` of a
    reward's weight (90 for gamma = 0.95)."""
    if gamma <= 0.0:
        return 1
    return math.ceil(math.log(tol) / math.log(gamma)) if gamma < 1.0 else 10**9


def discounted_returns(rewards: np.ndarray, gamma: float) -> np.ndarray:
    """(T, ...) rewards -> (T, ...) G_t = sum_{k >= 0} gamma^k r_{t+k}, the return cut at T."""
    out = np.empty_like(rewards, dtype=np.float64)
    acc = np.zeros(rewards.shape[1:])
    for t in range(rewards.shape[0] - 1, -1, -1):
        acc = rewards[t] + gamma * acc
        out[t] = acc
    return out


@torch.no_grad()
def q_calibration(learner: Learner, env: VecEnv, seeds: Sequence[int], gamma: float,
                  deadzone: float, steps: int) -> dict[str, float]:
    """Mean critic value, mean realised return and their difference over the first episode of
    each seed, every agent, and the steps at least :func:`horizon` before the end.

    Returns ``q_eval``, ``return_eval`` and ``q_gap`` (= q_eval - return_eval), in the critic's
    units (eq. 14 rewards).
    """
    obs, info = env.reset(seed=list(seeds))
    state = info.get("state")
    q_rows, r_rows = [], []
    dev = learner.device
    for _ in range(steps):
        act = learner.act(obs)
        o = torch.as_tensor(obs, dtype=torch.float32, device=dev).transpose(0, 1)
        a = torch.as_tensor(act, dtype=torch.float32, device=dev).transpose(0, 1)
        s = None if state is None else torch.as_tensor(state, dtype=torch.float32, device=dev)
        q = learner.critic(*learner.critic_input(o, a, s))[0]  # (M, B)
        obs, rewards, _, _, info = env.step(hover_deadzone(act, deadzone))
        state = info.get("state")
        q_rows.append(q.transpose(0, 1).cpu().numpy())
        r_rows.append(np.asarray(rewards, dtype=np.float64))
        if np.asarray(info["episode_done"]).any():
            break
    q_t, g_t = np.stack(q_rows), discounted_returns(np.stack(r_rows), gamma)  # (T, B, M)
    cut = horizon(gamma)
    keep = slice(0, len(q_t) - cut) if len(q_t) > cut else slice(0, len(q_t))
    q_mean, g_mean = float(q_t[keep].mean()), float(g_t[keep].mean())
    return {"q_eval": q_mean, "return_eval": g_mean, "q_gap": q_mean - g_mean}
