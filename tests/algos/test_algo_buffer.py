"""The replay ring buffer: layout, wrap-around, seeded sampling, state round trip."""

from __future__ import annotations

import numpy as np
import torch

from mcec.algos.buffer import ReplayBuffer


def _add(buf: ReplayBuffer, start: int, b: int) -> None:
    v = np.arange(start, start + b, dtype=np.float32)
    obs = np.broadcast_to(v[:, None, None], (b, 2, 3)).copy()
    buf.add(obs, np.zeros((b, 2, 1)), np.stack([v, -v], 1), obs + 1, v % 2 == 1,
            v[:, None].repeat(4, 1), v[:, None].repeat(4, 1) + 1)


def test_agent_major_layout_and_wrap_around() -> None:
    buf = ReplayBuffer(5, num_agents=2, obs_dim=3, act_dim=1, state_dim=4)
    _add(buf, 0, 3)
    _add(buf, 3, 4)  # 7 transitions into 5 slots: 5 and 6 overwrite 0 and 1
    assert len(buf) == 5 and buf.ptr == 2
    assert buf.obs[:, 0, 0].tolist() == [5, 6, 2, 3, 4]
    assert buf.rewards[:, 1].tolist() == [-5, -6, -2, -3, -4]
    assert buf.terminated.tolist() == [1, 0, 0, 1, 0]
    assert buf.next_state is not None and buf.next_state[:, 0].tolist() == [6, 7, 3, 4, 5]


def test_sampling_is_seeded_and_round_trips() -> None:
    buf = ReplayBuffer(8, num_agents=2, obs_dim=3, act_dim=1, state_dim=None)
    _add(buf, 0, 6)
    a = buf.sample(16, torch.Generator().manual_seed(3))
    b = buf.sample(16, torch.Generator().manual_seed(3))
    assert torch.equal(a.obs, b.obs) and a.state is None
    assert torch.equal(a.rewards[1], -a.obs[1, :, 0])  # agent 1's reward row matches its obs
    assert a.obs.shape == (2, 16, 3) and a.rewards.shape == (2, 16) and a.terminated.shape == (16,)
    assert float(a.obs.max()) <= 5
    other = ReplayBuffer(8, num_agents=2, obs_dim=3, act_dim=1, state_dim=None)
    other.load_state_dict(buf.state_dict())
    c = other.sample(16, torch.Generator().manual_seed(3))
    assert torch.equal(a.next_obs, c.next_obs) and (other.ptr, len(other)) == (6, 6)
