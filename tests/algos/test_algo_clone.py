"""The behaviour-cloning start (ppo.clone, mcec.algos.clone): the teacher's state read as
choices, the job env's mask, the decisions kept, the fit, and the trainer's use of it."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from algos_helpers import TINY_ENV, tiny_cfg

from mcec.algos import clone as bc
from mcec.algos.config import TrainConfig
from mcec.algos.ppo import PPOTrainer
from mcec.algos.ppo_config import CloneConfig
from mcec.algos.ppo_networks import actor_net
from mcec.algos.resume import bssn_factory
from mcec.algos.vecenv import AgentSpec
from mcec.config import ConfigError, load_env_config
from mcec.envs.target import JobBook, num_choices
from mcec.experiments.names import departures

ENV = load_env_config("paper", TINY_ENV)
NJNP = CloneConfig(controller="njnp", params={"request_threshold": 0.9}, rounds=1, epochs=3,
                   batch_size=16)


def clone_cfg(clone: CloneConfig = NJNP, **kw: object) -> TrainConfig:
    cfg = tiny_cfg(algo="mappo", action_mode="job", features={"kind": "set"}, episodes=4,
                   num_envs=2, eval_interval=4, eval_episodes=2, checkpoint_interval=2, **kw)
    return cfg.model_copy(update={"ppo": cfg.ppo.model_copy(update={
        "epochs": 2, "minibatches": 2, "clone": clone})})


def test_teacher_state_reads_as_choices() -> None:
    """A target node is that node, a return the nearest depot, neither is stay."""
    env = load_env_config("endurance", {**TINY_ENV,
                                        "depots.positions_m": [[100.0, 100.0], [900.0, 900.0]]})
    n, k = env.scenario.num_nodes, num_choices(env)
    depots = np.asarray(env.depot_positions, dtype=np.float64).reshape(-1, 2)
    assert depots.shape[0] >= 2, "the case needs two depots"
    pos = np.zeros((1, 3, 3))
    pos[0, 2, :2] = depots[1] + 1.0  # UAV 2 next to depot 1
    ctl = SimpleNamespace(target=np.array([[7, -1, -1]]),
                          returning=np.array([[False, False, True]]))
    state = SimpleNamespace(uav_pos=pos)
    got = bc.teacher_choices(ctl, state, env)  # type: ignore[arg-type]
    np.testing.assert_array_equal(got, [[7, k - 1, n + 1]])


def test_mask_closes_the_teammates_nodes_as_the_job_env_does() -> None:
    """held_mask equals JobBook.mask for free UAVs whose teammates hold the same nodes."""
    from mcec.sim.core import BatchedCore

    core = BatchedCore(ENV, 2)
    core.seed([3, 4])
    core.reset()
    state = core.controller_state()
    n = ENV.scenario.num_nodes
    choice = np.array([[0, 5, n], [2, 2, 7]])  # env 1: UAVs 0 and 1 on node 2
    got = bc.held_mask(state, ENV, choice)
    for j in range(3):
        book = JobBook(ENV, 2)
        held = choice.copy()
        held[:, j] = -1  # UAV j free, its teammates busy on their choices
        book.job[:] = np.where(held < n, held, -1)
        np.testing.assert_array_equal(got[:, j], book.mask(state)[:, j], err_msg=f"UAV {j}")
    assert not got[0, 0, 5] and got[0, 1, 5]  # UAV 1's own node stays open to it


def test_collect_keeps_job_decisions_and_fit_learns_them() -> None:
    jobs = bc.collect(NJNP, ENV, 2, [11], jobs=True)
    every = bc.collect(NJNP, ENV, 2, [11], jobs=False)
    m, steps = ENV.scenario.num_uavs, ENV.scenario.episode_steps
    assert len(every) == 2 * m * steps  # target actions: every UAV decides every slot
    assert 0 < len(jobs) < len(every)  # a held node is one decision
    assert bool(jobs.mask[torch.arange(len(jobs)), jobs.choice].all())
    assert jobs.obs.shape == (len(jobs), m, every.obs.shape[-1])
    assert 0.0 <= jobs.teacher["survival_rate"] <= 1.0
    nets = []
    for _ in range(2):
        torch.manual_seed(0)  # the same initial weights: the fit's own seed does the rest
        net = actor_net(clone_cfg(), AgentSpec(m, jobs.obs.shape[-1], num_choices(ENV), 0), ENV)
        stats = bc.fit(net, jobs, NJNP.model_copy(update={"epochs": 100, "lr": 1e-2}), seed=5)
        nets.append(net)
    uniform = float(torch.log(jobs.mask.sum(-1).double()).mean())  # the untrained policy's loss
    assert stats["loss"] < 0.5 * uniform
    assert stats["accuracy_before"] < 0.2 and stats["accuracy_after"] > 0.5
    assert stats["accuracy_after"] == pytest.approx(bc.accuracy(nets[1], jobs))
    for a, b in zip(nets[0].parameters(), nets[1].parameters(), strict=True):
        assert torch.equal(a, b)  # the seed fixes the fit


def test_trainer_clones_then_fits_the_critic_alone(tmp_path: Path) -> None:
    """The cloned start is the policy PPO starts from, written to clone.json; the
    critic_rounds leave the actor at it; a resume does not clone again; the run is named."""
    cfg = clone_cfg(NJNP.model_copy(update={"critic_rounds": 2}))
    tr = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "c", ENV)
    start = {k: v.clone() for k, v in tr.net.state_dict().items()}
    stats = json.loads((tmp_path / "c" / "clone.json").read_text())
    assert stats["accuracy_after"] > stats["accuracy_before"]
    assert {"examples", "loss", "teacher_survival_rate"} <= set(stats)
    critic0 = {k: v.clone() for k, v in tr.critic_net.state_dict().items()}
    tr.train()  # 4 episodes = 2 rounds of 2 envs, both critic-only
    for k, v in tr.net.state_dict().items():
        assert torch.equal(v, start[k]), k
    assert any(not torch.equal(v, critic0[k]) for k, v in tr.critic_net.state_dict().items())
    untrained = PPOTrainer(clone_cfg(None), bssn_factory(ENV), tmp_path / "u", ENV)
    assert not torch.equal(untrained.net(torch.zeros(1, 3, tr.spec.obs_dim)),
                           tr.net(torch.zeros(1, 3, tr.spec.obs_dim)))
    assert not (tmp_path / "u" / "clone.json").exists()
    calls = {"n": 0}
    real = bc.collect

    def counted(*a: object, **k: object) -> bc.Demonstrations:
        calls["n"] += 1
        return real(*a, **k)  # type: ignore[arg-type]

    bc.collect = counted  # type: ignore[assignment]
    try:
        resumed = PPOTrainer.resume(tmp_path / "c")
    finally:
        bc.collect = real  # type: ignore[assignment]
    assert calls["n"] == 0 and resumed.episodes == 4
    names = departures(cfg.model_dump(mode="json"))
    assert names == ["job actions", "set", "cloned from njnp"]


@pytest.mark.parametrize("update, field", [
    ({"action_mode": "velocity", "features": {"kind": "raw"}}, "ppo.clone: clones"),
    ({"ppo": {"clone": {"controller": "njpn"}}}, "ppo.clone.controller: unknown controller"),
])
def test_clone_config_errors_name_the_field(update: dict[str, object], field: str) -> None:
    base = {"algo": "mappo", "action_mode": "job", "features": {"kind": "set"},
            "ppo": {"clone": {"controller": "njnp"}}}
    with pytest.raises(ValueError, match=field):
        TrainConfig(**{**base, **update})


def test_clone_refuses_a_controller_without_targets_and_bad_params() -> None:
    with pytest.raises(ConfigError, match=r"ppo\.clone\.controller: 'random' keeps no per-UAV"):
        bc.collect(CloneConfig(controller="random"), ENV, 1, [0], jobs=True)
    one_line = r"^ppo\.clone: .*ppo\.clone\.params\.target_levle: unknown key[^\n]*$"
    with pytest.raises(ConfigError, match=one_line):
        bc.collect(CloneConfig(controller="njnp", params={"target_levle": 0.5}), ENV, 1, [0],
                   jobs=True)
