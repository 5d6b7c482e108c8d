"""The TorchRL env over the batched core: specs, the vec env's seeding and steps, refusals."""

from __future__ import annotations

import numpy as np
import pytest
import torch

# mcec[torchrl] is installed by the README's set-up: a missing TorchRL fails here, not skips
from mpe2 import simple_spread_v4
from torchrl.envs.utils import check_env_specs, step_mdp

from mcec.envs.pettingzoo_vec import PettingZooVecEnv
from mcec.envs.torchrl import BSSNTorchRLEnv, VecTorchRLEnv, make_torchrl_env
from mcec.envs.vector import make_vec_env
from mcec.sim.core import EPISODE_METRICS

SHORT = {"scenario.episode_steps": 6}


def test_specs_pass_torchrls_check() -> None:
    env = make_torchrl_env(3, "paper", SHORT)
    check_env_specs(env, seed=5)
    assert env.batch_size == torch.Size([3])
    assert env.full_action_spec[("agents", "action")].shape == (3, 3, 3)
    assert env.full_observation_spec[("agents", "observation")].shape == (3, 3, env.obs_dim)
    assert env.full_reward_spec[("agents", "reward")].shape == (3, 3, 1)
    assert env.full_done_spec["done"].shape == (3, 1)


def test_same_episodes_and_steps_as_the_vec_env() -> None:
    """set_seed(s) + reset() starts what BSSNVecEnv.reset(seed=s) starts; the same actions give
    the same observations, rewards, ends and episode summaries."""
    b = 4
    env, vec = make_torchrl_env(b, "paper", SHORT), make_vec_env(b, "paper", SHORT)
    env.set_seed(11)
    td = env.reset()
    obs, info = vec.reset(seed=11)
    np.testing.assert_array_equal(td["agents", "observation"].numpy(), obs)
    np.testing.assert_array_equal(td["state"].numpy(), info["state"])
    rng = np.random.default_rng(0)
    for t in range(6):
        a = rng.uniform(-1.2, 1.2, (b, 3, 3)).astype(np.float32)  # outside [-1, 1]: clipped
        td.set(("agents", "action"), torch.as_tensor(a))
        td = env.step(td)
        _, r, term, trunc, infos = vec.step(a.astype(np.float64))
        nxt = td["next"]
        np.testing.assert_array_equal(nxt["agents", "observation"].numpy(),
                                      infos["final_observation"])
        np.testing.assert_allclose(nxt["agents", "reward"].numpy()[..., 0], r, rtol=1e-6)
        assert nxt["terminated"].squeeze(-1).tolist() == term.tolist()
        assert nxt["truncated"].squeeze(-1).tolist() == trunc.tolist()
        assert nxt["done"].squeeze(-1).tolist() == infos["episode_done"].tolist()
        episode = nxt["episode"].numpy()
        if t < 5:
            assert not infos["episode_done"].any() and (episode == 0).all()
        td = step_mdp(td)
    assert infos["episode_done"].all()
    want = np.stack([infos["episode"][k] for k in EPISODE_METRICS], axis=1)
    np.testing.assert_array_equal(episode, want)
    assert BSSNTorchRLEnv.episode_keys == EPISODE_METRICS


def test_partial_reset_touches_only_the_masked_envs() -> None:
    env = make_torchrl_env(3, "paper", SHORT)
    env.set_seed(0)
    td = env.reset()
    td.set(("agents", "action"), torch.ones(3, 3, 3))
    nxt = step_mdp(env.step(td))
    mask = torch.tensor([[False], [True], [False]])
    nxt.set("_reset", mask)
    before = nxt["agents", "observation"].clone()  # reset() writes into the tensordict given
    out = env.reset(nxt)
    after = out["agents", "observation"]
    assert torch.equal(before[0], after[0]) and torch.equal(before[2], after[2])
    assert not torch.equal(before[1], after[1])
    assert env.core.state.t.tolist() == [1, 0, 1]


@pytest.mark.parametrize("bad, message", [
    (torch.full((2, 3, 3), float("nan")), "action of agent uav_0 in env 0 is not finite"),
    (torch.zeros(2, 3, 2), "actions must have shape"),
])
def test_bad_actions_are_refused_as_the_vec_env_does(bad: torch.Tensor, message: str) -> None:
    env = make_torchrl_env(2, "paper", SHORT)
    td = env.reset()
    with pytest.raises(ValueError, match=message):
        env._step(td.set(("agents", "action"), bad))


def test_any_vec_env_through_the_generic_wrapper() -> None:
    """mpe2's simple_spread (same-step autoreset in its vec adapter) as ordinary TorchRL episodes:
    the step that ends an episode returns its true last observation, the reset the next one's."""
    vec = PettingZooVecEnv([simple_spread_v4.parallel_env(continuous_actions=True, max_cycles=4)
                            for _ in range(2)])
    env = VecTorchRLEnv(vec)
    check_env_specs(env, seed=0)
    env.set_seed(3)
    roll = env.rollout(8, break_when_any_done=False)
    done = roll["next", "done"].squeeze(-1)
    assert done.sum().item() == 4 and done[:, 3].all() and done[:, 7].all()
    lengths = roll["next", "episode"][..., env.episode_keys.index("length")]
    assert (lengths[done] == 4).all() and (lengths[~done] == 0).all()
    # the step after an end starts from the fresh episode, not the ended one's last observation
    assert not torch.equal(roll["next", "agents", "observation"][:, 3],
                           roll["agents", "observation"][:, 4])
