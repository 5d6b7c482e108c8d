"""Target actions (mcec.envs.target): where each choice flies, the mask, the refusals, and the
vec and TorchRL envs that expose them."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs, step_mdp

from mcec.config import load_env_config
from mcec.envs.target import TargetVecEnv, action_mask, commands, num_choices
from mcec.envs.torchrl import make_torchrl_env

PAPER = load_env_config("paper", {"scenario.episode_steps": 8})
DEPOT = load_env_config("endurance", {"scenario.episode_steps": 8})


def test_choices_fly_to_nodes_depots_or_stay() -> None:
    env = TargetVecEnv(DEPOT, 1)
    env.reset(seed=0)
    s = env.core.controller_state()
    n, m = DEPOT.scenario.num_nodes, DEPOT.scenario.num_uavs
    assert num_choices(DEPOT) == n + 1 + 1
    choice = np.array([[0, n, n + 1]])[:, :m]  # node 0, the depot, stay
    a = commands(s, DEPOT, choice)
    reach = DEPOT.uav_speeds[0] * DEPOT.scenario.slot_s
    for j, goal in ((0, s.node_xy[0, 0]), (1, np.array(DEPOT.depot_positions[0]))):
        delta = goal - s.uav_pos[0, j, :2]
        want = delta / reach / max(1.0, np.linalg.norm(delta) / reach)
        np.testing.assert_allclose(a[0, j, :2], want, rtol=1e-12)
    np.testing.assert_array_equal(a[0, 2], 0.0)  # stay hovers


def test_a_uav_sent_to_a_node_lands_on_it_and_charges_it() -> None:
    env = TargetVecEnv(load_env_config("paper", {"scenario.episode_steps": 20}), 2)
    env.reset(seed=3)
    targets = np.tile(np.array([[4, 9, 17]]), (2, 1))
    for _ in range(9):
        env.step(targets)
    s = env.core.state
    assert np.abs(s.uav_pos[..., :2] - s.node_xy[:, [4, 9, 17]]).max() < 1e-6
    room = (s.alive & (s.energy < env.cfg.nodes.capacitor_j))[:, [4, 9, 17]]
    _, _, _, _, info = env.step(targets)
    charged = info["charging_target"] == np.array([4, 9, 17])
    assert room.any() and (charged == room).all()  # every node with room below its UAV charges


def test_the_mask_hides_dead_nodes_as_the_controller_state_shows_them() -> None:
    env = TargetVecEnv(PAPER, 1)
    _, info = env.reset(seed=0)
    assert info["action_mask"].shape == (1, 3, num_choices(PAPER)) and info["action_mask"].all()
    s = env.core.controller_state()
    dead = dataclasses.replace(s, alive=s.alive.copy())
    dead.alive[0, 5] = False
    mask = action_mask(dead, PAPER)
    assert not mask[0, :, 5].any() and mask[0, :, :5].all() and mask[0, :, -1].all()


@pytest.mark.parametrize("bad, message", [
    (np.full((1, 3), 41), "target action of agent uav_0 in env 0 is 41, outside"),
    (np.array([[0, -1, 0]]), "agent uav_1 in env 0 is -1"),
    (np.zeros((1, 3, 3)), "target actions must have shape"),
    (np.zeros((1, 3)), "must be integers"),
])
def test_bad_choices_are_refused(bad: np.ndarray, message: str) -> None:
    env = TargetVecEnv(PAPER, 1)
    env.reset(seed=0)
    with pytest.raises((ValueError, TypeError), match=message):
        env.step(bad)


def test_torchrl_target_env_matches_the_vec_env() -> None:
    env = make_torchrl_env(2, PAPER, actions="target")
    check_env_specs(env, seed=2)
    vec = TargetVecEnv(PAPER, 2)
    env.set_seed(4)
    td = env.reset()
    _, info = vec.reset(seed=4)
    np.testing.assert_array_equal(td["agents", "action_mask"].numpy(), info["action_mask"])
    rng = np.random.default_rng(0)
    for _ in range(8):
        choice = rng.integers(0, num_choices(PAPER), (2, 3))
        td.set(("agents", "action"), torch.as_tensor(choice))
        td = env.step(td)
        _, r, _, _, info = vec.step(choice)
        np.testing.assert_array_equal(td["next", "agents", "observation"].numpy(),
                                      info["final_observation"])
        np.testing.assert_allclose(td["next", "agents", "reward"].numpy()[..., 0], r, rtol=1e-6)
        td = step_mdp(td)
