"""MAPPO and IPPO from TorchRL's parts: the run folder, exact resume, the policy protocol, the
critics' scope, refusals, and a non-BSSN env."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from algos_helpers import TINY_ENV, tiny_cfg

# mpe2 and TorchRL are installed by the README's set-up: missing, they fail here, not skip
from mpe2 import simple_spread_v4

from mcec.algos import load_policy, make_trainer, resume_trainer
from mcec.algos.config import TrainConfig
from mcec.algos.ppo import PPOTrainer
from mcec.algos.resume import bssn_factory
from mcec.config import load_env_config
from mcec.envs.pettingzoo_vec import PettingZooVecEnv

ENV = load_env_config("paper", TINY_ENV)


def ppo_cfg(algo: str = "mappo", **kw: object) -> TrainConfig:
    base: dict[str, object] = dict(algo=algo, episodes=8, num_envs=2, eval_interval=4,
                                   eval_episodes=2, checkpoint_interval=4, keep_checkpoints=3)
    base.update(kw)
    cfg = tiny_cfg(**base)
    return cfg.model_copy(update={"ppo": cfg.ppo.model_copy(update={"epochs": 2,
                                                                    "minibatches": 2})})


def rows(path: Path) -> list[list[str]]:
    """metrics.csv without its wall-time column (the only one a resume may change)."""
    lines = [ln.split(",") for ln in path.read_text().splitlines()]
    drop = lines[0].index("wall_s")
    return [[v for i, v in enumerate(r) if i != drop] for r in lines]


def test_run_folder_policy_and_dispatch(tmp_path: Path) -> None:
    tr = make_trainer(ppo_cfg(), bssn_factory(ENV), tmp_path / "run", ENV)
    assert isinstance(tr, PPOTrainer)
    final = tr.train()
    run = tmp_path / "run"
    for name in ("config.yaml", "metrics.csv", "eval.csv", "summary.json"):
        assert (run / name).is_file(), name
    assert sorted(p.name for p in (run / "checkpoints").glob("ckpt-*.pt")) == [
        "ckpt-00000004.pt", "ckpt-00000008.pt"]
    header = (run / "metrics.csv").read_text().splitlines()[0].split(",")
    assert {"survival_rate", "energy_delivered_j", "loss_objective", "loss_critic",
            "entropy"} <= set(header)
    assert len((run / "metrics.csv").read_text().splitlines()) == 1 + 8
    assert len((run / "eval.csv").read_text().splitlines()) == 1 + 2
    assert tr.updates == 4 * 2 * 2  # 4 rounds x 2 epochs x 2 minibatches
    # the saved policy is the trainer's deterministic policy, behind the Policy protocol
    pol = load_policy(run, ENV)
    obs = np.random.default_rng(0).uniform(-1, 1, (5, 3, pol.obs_dim)).astype(np.float32)
    np.testing.assert_array_equal(pol.act(obs), tr.policy().act(obs))
    assert np.abs(pol.act(obs)).max() <= 1.0
    assert final["survival_rate"] == pytest.approx(tr.last_eval["survival_rate"])


def test_resume_repeats_the_uninterrupted_run(tmp_path: Path) -> None:
    cfg = ppo_cfg("ippo")
    whole = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "whole", ENV)
    whole.train()
    cut = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "cut", ENV)
    play = cut._round
    calls = {"n": 0}

    def killed_in_round_3() -> object:  # after the checkpoint at episode 4 (2 envs a round)
        calls["n"] += 1
        if calls["n"] == 3:
            play()  # the round's updates happen, then the process dies before logging
            raise KeyboardInterrupt
        return play()

    cut._round = killed_in_round_3  # type: ignore[method-assign]
    with pytest.raises(KeyboardInterrupt):
        cut.train()
    torch.manual_seed(12345)  # the resumed run must restore torch's generator itself
    resumed = resume_trainer(tmp_path / "cut")
    assert isinstance(resumed, PPOTrainer) and resumed.episodes == 4
    resumed.train()
    for k, v in whole.net.state_dict().items():
        assert torch.equal(v, resumed.net.state_dict()[k]), k
    for k, v in whole.critic_net.state_dict().items():
        assert torch.equal(v, resumed.critic_net.state_dict()[k]), k
    assert rows(tmp_path / "whole" / "metrics.csv") == rows(tmp_path / "cut" / "metrics.csv")


def test_mappo_critic_is_centralised_and_ippos_local(tmp_path: Path) -> None:
    """MAPPO's value of UAV j moves with another UAV's observation; IPPO's does not."""
    for algo, joint in (("mappo", True), ("ippo", False)):
        tr = PPOTrainer(ppo_cfg(algo), bssn_factory(ENV), tmp_path / algo, ENV)
        x = torch.rand(1, 3, tr.spec.obs_dim)
        y = x.clone()
        y[0, 2] += 1.0  # only UAV 2's observation changes
        v0, v1 = tr.critic_net(x)[0, 0], tr.critic_net(y)[0, 0]
        assert bool(torch.ne(v0, v1).any()) == joint, algo


def test_mappo_state_critic_reads_the_global_state(tmp_path: Path) -> None:
    """critic_input: state gives each UAV a value of the global state (not of observations),
    trains, resumes to the uninterrupted run's weights, and is named; IPPO ignores it."""
    from mcec.algos.ppo_networks import StateCritic
    from mcec.experiments.names import departures

    cfg = ppo_cfg(critic_input="state")
    tr = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "s", ENV)
    assert isinstance(tr.critic_net, StateCritic)
    m = ENV.scenario.num_uavs
    s = torch.rand(4, tr.spec.state_dim)
    v = tr.critic_net(s)
    assert v.shape == (4, m, 1)
    moved = s.clone()
    moved[:, 0] += 1.0  # node 0's energy
    assert bool(torch.ne(tr.critic_net(moved), v).all())
    assert not torch.equal(v[:, 0], v[:, 1])  # one network per UAV
    tr.train()
    assert tr.updates == 4 * 2 * 2
    resumed = resume_trainer(tmp_path / "s")  # from the last checkpoint, nothing left to play
    assert isinstance(resumed.critic_net, StateCritic)
    for k, w in tr.critic_net.state_dict().items():
        assert torch.equal(w, resumed.critic_net.state_dict()[k]), k
    assert "state critic" in departures(cfg.model_dump(mode="json"))
    ippo = PPOTrainer(ppo_cfg("ippo", critic_input="state"), bssn_factory(ENV), tmp_path / "i",
                      ENV)
    assert not isinstance(ippo.critic_net, StateCritic)
    assert "state critic" not in departures(ippo.cfg.model_dump(mode="json"))


@pytest.mark.parametrize("field, value, name", [
    ("hover_deadzone", 0.1, "hover_deadzone"), ("n_step", 3, "experimental.n_step"),
    ("warmup_controller", "njnp", "warmup_controller")])
def test_off_policy_options_are_refused(field: str, value: object, name: str) -> None:
    with pytest.raises(ValueError, match=f"algo mappo: {name}: options of the off-policy"):
        TrainConfig(algo="mappo", **{field: value})


def test_trains_on_a_non_bssn_env(tmp_path: Path) -> None:
    def spread(n: int) -> PettingZooVecEnv:
        return PettingZooVecEnv([simple_spread_v4.parallel_env(continuous_actions=True,
                                                               max_cycles=10)
                                 for _ in range(n)])

    tr = PPOTrainer(ppo_cfg(episodes=4, eval_interval=0, checkpoint_interval=0), spread,
                    tmp_path / "spread")
    out = tr.train()
    assert tr.episodes == 4 and np.isfinite(out["episode_reward"])
    lengths = [r.split(",")[-1] for r in (tmp_path / "spread" / "metrics.csv").read_text()
               .splitlines()[1:]]
    assert len(lengths) == 4


def test_cli_trains_resumes_evaluates_and_sweeps(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import main
    from mcec.experiments import expand, load_sweep

    out = tmp_path / "run"
    tiny = ["--set", "scenario.episode_steps=20", "--set", "episodes=4", "--set", "num_envs=2",
            "--set", "ppo.epochs=1", "--set", "eval_episodes=2", "--set", "tensorboard=false"]
    assert main(["train", "--algo", "mappo", "--out", str(out), "--no-progress", *tiny]) == 0
    assert "final evaluation" in capsys.readouterr().out
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0  # already complete
    assert main(["evaluate", "--policy", str(out), "--set", "scenario.episode_steps=20",
                 "--seeds", "2", "--out", str(tmp_path / "ev"), "--no-progress"]) == 0
    assert (tmp_path / "ev" / "summary.csv").is_file()
    assert main(["train", "--algo", "ippo", "--set", "hover_deadzone=0.1",
                 "--out", str(tmp_path / "bad")]) == 2
    assert "hover_deadzone: options of the off-policy" in capsys.readouterr().err
    sweep = tmp_path / "s.yaml"
    sweep.write_text("name: s\npreset: paper\nmethods: [mappo, ippo, idle]\nseeds: [0]\n")
    runs = [r for r in expand(*load_sweep(sweep)) if r.run.kind == "learned"]
    assert sorted(r.run.train["algo"] for r in runs) == ["ippo", "mappo"]


def test_target_actions_train_reload_and_are_named(tmp_path: Path) -> None:
    """A masked categorical MAPPO over nodes, depots and stay: it trains, its policy reloads as
    a TargetPolicy acting like the trainer's, and its name says it departs from the paper."""
    from mcec.algos.policy import TargetPolicy
    from mcec.envs.target import TargetVecEnv, num_choices
    from mcec.experiments.names import departures

    cfg = ppo_cfg(action_mode="target")
    tr = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "t", ENV)
    out = tr.train()
    assert out["charging_slot_fraction"] > 0  # sent to nodes, the UAVs charge
    assert tr.spaces["action_bounds"] == f"discrete-{num_choices(ENV)}"
    pol = load_policy(tmp_path / "t", ENV)
    assert isinstance(pol, TargetPolicy)
    env = TargetVecEnv(ENV, 3)
    obs, _ = env.reset(seed=9)
    np.testing.assert_array_equal(pol.act(obs, env), tr.policy().act(obs, env))
    assert departures(cfg.model_dump(mode="json")) == ["target actions"]
    with pytest.raises(ValueError, match="action_mode: target needs algo mappo or ippo"):
        TrainConfig(algo="maddpg", action_mode="target")


def test_job_actions_with_the_node_scorer(tmp_path: Path) -> None:
    """Job actions and the node scorer: uniform at the start, no weight sized by N, trains only
    on decision frames, reloads as a job-keeping TargetPolicy, and is named for both."""
    from mcec.algos.policy import TargetPolicy
    from mcec.algos.ppo_networks import NodeScorer
    from mcec.envs.target import TargetVecEnv, num_choices
    from mcec.experiments.names import departures

    cfg = ppo_cfg(action_mode="job", features={"kind": "set"})
    cfg = cfg.model_copy(update={"ppo": cfg.ppo.model_copy(update={"job_level": 0.8})})
    tr = PPOTrainer(cfg, bssn_factory(ENV), tmp_path / "j", ENV)
    assert tr.env.book is not None and tr.env.book.level == 0.8
    assert isinstance(tr.net, NodeScorer)
    obs = torch.randn(5, ENV.scenario.num_uavs, tr.spec.obs_dim)
    assert tr.net(obs).shape == (5, ENV.scenario.num_uavs, num_choices(ENV))
    assert torch.equal(tr.net(obs), torch.zeros(5, ENV.scenario.num_uavs, num_choices(ENV)))
    n = ENV.scenario.num_nodes
    assert all(n not in p.shape for p in tr.net.parameters())
    out = tr.train()
    assert out["charging_slot_fraction"] > 0
    assert tr.spaces["actions"] == "job"
    pol = load_policy(tmp_path / "j", ENV)
    assert isinstance(pol, TargetPolicy) and pol.jobs and pol.job_level == 0.8
    env = TargetVecEnv(ENV, 3)
    obs_np, _ = env.reset(seed=9)
    np.testing.assert_array_equal(pol.act(obs_np, env), tr.policy().act(obs_np, env))
    assert departures(cfg.model_dump(mode="json")) == ["job actions", "set"]
    with pytest.raises(ValueError, match=r"features\.kind"):
        TrainConfig(algo="mappo", features={"kind": "set"})  # set view: target or job only
