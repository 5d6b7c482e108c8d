"""The loop: what it stores (truncation vs termination), exact resume, run folder contents."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from algos_helpers import tiny_cfg
from gymnasium import spaces

from mcec.algos import Trainer, bssn_factory
from mcec.algos.checkpoint import list_checkpoints, load_checkpoint
from mcec.algos.curves import learning_curves, plot_learning_curves
from mcec.config import EnvConfig


class CountEnv:
    """One agent whose observation is the slot count; env 0 terminates after 3 slots, the others
    are truncated at 5. Same-step autoreset like BSSNVecEnv."""

    num_agents, obs_dim, state_dim, action_dim, episode_steps = 1, 1, 1, 1, 5
    single_observation_space = spaces.Box(-np.inf, np.inf, (1,), np.float32)
    single_action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def __init__(self, n: int) -> None:
        self.num_envs, self.t = n, np.zeros(n)

    def _obs(self) -> np.ndarray:
        return self.t.reshape(-1, 1, 1).astype(np.float32)

    def reset(self, seed: Any = None) -> tuple[np.ndarray, dict[str, Any]]:
        self.t[:] = 0
        return self._obs(), {"state": self._obs()[:, 0]}

    def step(self, actions: Any) -> tuple[Any, ...]:
        self.t += 1
        final = self._obs()
        term = np.zeros(self.num_envs, dtype=bool)
        term[0] = self.t[0] == 3
        trunc = (self.t == 5) & ~term
        done = term | trunc
        self.t[done] = 0
        info = {"final_observation": final, "final_state": final[:, 0], "episode_done": done,
                "state": self._obs()[:, 0],
                "episode": {"episode_reward": np.zeros(self.num_envs),
                            "length": final[:, 0, 0].astype(np.float64)}}
        return self._obs(), np.ones((self.num_envs, 1)), term, trunc, info


def test_truncation_stored_as_bootstrap_and_termination_as_terminal(tmp_path: Path) -> None:
    cfg = tiny_cfg(episodes=2, num_envs=2, eval_interval=0, checkpoint_interval=0,
                   warmup_steps=1000)
    tr = Trainer(cfg, CountEnv, tmp_path / "run")
    tr._round()
    n = len(tr.buffer)
    assert n == 10  # 5 slots x 2 envs, env-major within a slot: rows 2k (env 0), 2k+1 (env 1)
    obs = tr.buffer.obs[:n, 0, 0].numpy()
    nxt = tr.buffer.next_obs[:n, 0, 0].numpy()
    term = tr.buffer.terminated[:n].numpy()
    np.testing.assert_array_equal(obs[0::2], [0, 1, 2, 0, 1])  # env 0 restarts after slot 3
    np.testing.assert_array_equal(nxt[0::2], [1, 2, 3, 1, 2])  # true final obs 3, not reset 0
    np.testing.assert_array_equal(term[0::2], [0, 0, 1, 0, 0])  # cut at the round end: bootstrap
    np.testing.assert_array_equal(nxt[1::2], [1, 2, 3, 4, 5])  # truncated: final obs 5 stored
    np.testing.assert_array_equal(term[1::2], [0, 0, 0, 0, 0])


def test_n_step_transitions_stop_at_termination_and_at_the_round_end(tmp_path: Path) -> None:
    cfg = tiny_cfg(episodes=2, num_envs=2, eval_interval=0, checkpoint_interval=0,
                   warmup_steps=1000, n_step=2, gamma=0.5)
    tr = Trainer(cfg, CountEnv, tmp_path / "run")
    tr._round()
    n, b = len(tr.buffer), tr.buffer
    assert n == 10 and b.discount is not None  # one transition per (env, slot)
    rows = sorted(zip(b.obs[:n, 0, 0].tolist(), b.next_obs[:n, 0, 0].tolist(),
                      b.terminated[:n].tolist(), b.discount[:n].tolist(),
                      b.rewards[:n, 0].tolist(), strict=True))
    # (obs, next obs, terminated, gamma^h, R) with reward 1 per slot: R = 1.5 for h = 2
    env0 = [(0, 2, 0, 0.25, 1.5), (1, 3, 1, 0.25, 1.5), (2, 3, 1, 0.5, 1.0),  # terminated at 3
            (0, 2, 0, 0.25, 1.5), (1, 2, 0, 0.5, 1.0)]  # restarted; cut by the round's end
    env1 = [(0, 2, 0, 0.25, 1.5), (1, 3, 0, 0.25, 1.5), (2, 4, 0, 0.25, 1.5),
            (3, 5, 0, 0.25, 1.5), (4, 5, 0, 0.5, 1.0)]  # truncated at 5: bootstraps
    assert rows == sorted(env0 + env1)


def _final_params(trainer: Trainer) -> dict[str, torch.Tensor]:
    lr = trainer.learner
    out = {}
    for name in ("actor", "critic", "actor_target", "critic_target"):
        for k, v in getattr(lr, name).state_dict().items():
            out[f"{name}.{k}"] = v.clone()
    return out


class Interrupt(Exception):
    pass


@pytest.mark.parametrize("n_step", [1, 3])
def test_resume_is_bit_identical(tmp_path: Path, env_cfg: EnvConfig, n_step: int) -> None:
    """Interrupted mid-round after a checkpoint, resumed from the run folder: the final weights,
    optimizer state and per-episode CSV equal those of the run done in one go."""
    cfg = tiny_cfg(episodes=8, checkpoint_interval=2, noise={"kind": "ou"}, n_step=n_step)
    straight = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "a", env_cfg)
    straight.train()

    calls = {"n": 0, "made": 0}
    base = bssn_factory(env_cfg)

    def flaky(n: int) -> Any:
        env = base(n)
        step = env.step
        calls["made"] += 1
        training = calls["made"] == 1  # the trainer's own env; evaluation makes others

        def boom(actions: Any) -> Any:
            calls["n"] += training
            if training and calls["n"] == 20 * 2 + 7:  # inside round 3
                raise Interrupt
            return step(actions)

        env.step = boom  # type: ignore[method-assign]
        return env

    with pytest.raises(Interrupt):
        Trainer(cfg, flaky, tmp_path / "b", env_cfg).train()
    assert [p.name for p in list_checkpoints(tmp_path / "b" / "checkpoints")] == [
        "ckpt-00000002.pt", "ckpt-00000004.pt"]
    resumed = Trainer.resume(tmp_path / "b")
    assert resumed.episodes == 4 and resumed.learner.num_updates > 0
    resumed.train()

    a, b = _final_params(straight), _final_params(resumed)
    assert a.keys() == b.keys()
    for k in a:
        assert torch.equal(a[k], b[k]), k
    sa, sb = straight.learner.critic_opt.state_dict(), resumed.learner.critic_opt.state_dict()
    for k in sa["state"]:
        assert torch.equal(sa["state"][k]["exp_avg_sq"], sb["state"][k]["exp_avg_sq"])
    assert straight.rng.bit_generator.state == resumed.rng.bit_generator.state

    def rows(p: Path) -> list[dict[str, str]]:
        with (p / "metrics.csv").open() as f:
            return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]

    assert rows(tmp_path / "a") == rows(tmp_path / "b")
    assert len(rows(tmp_path / "a")) == 8


def test_run_folder_holds_config_metrics_eval_and_checkpoints(tmp_path: Path,
                                                              env_cfg: EnvConfig) -> None:
    cfg = tiny_cfg(episodes=4, tensorboard=True, eval_interval=2, keep_checkpoints=1)
    run = tmp_path / "run"
    result = Trainer(cfg, bssn_factory(env_cfg), run, env_cfg).train()
    assert {"survival_rate", "avg_residual_energy_j", "episode_reward"} <= result.keys()
    assert (run / "config.yaml").is_file() and (run / "summary.json").is_file()
    assert list((run / "tb").glob("events.out.tfevents.*"))
    assert [p.name for p in list_checkpoints(run / "checkpoints")] == ["ckpt-00000004.pt"]
    with (run / "eval.csv").open() as f:
        evals = list(csv.DictReader(f))
    assert [int(r["episode"]) for r in evals] == [2, 4]
    with (run / "metrics.csv").open() as f:
        header = next(csv.reader(f))
    for col in ("episode", "episode_reward", "survival_rate", "avg_residual_energy_j",
                "critic_loss", "actor_loss", "q", "sigma", "env_steps"):
        assert col in header
    curves = learning_curves([run], window=2)
    assert len(curves) == 4 and curves["algo"].eq("maddpg").all()
    assert plot_learning_curves([run], tmp_path / "curves.png").stat().st_size > 0


def test_zero_episodes_evaluates_and_saves_the_initial_networks(tmp_path: Path,
                                                               env_cfg: EnvConfig) -> None:
    trainer = Trainer(tiny_cfg(episodes=0), bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    init = {k: v.clone() for k, v in trainer.learner.actor.state_dict().items()}
    final = trainer.train()
    assert final["episode"] == 0 and trainer.env_steps == 0 and trainer.updates == 0
    ckpts = list_checkpoints(tmp_path / "run" / "checkpoints")
    assert len(ckpts) == 1
    saved = load_checkpoint(ckpts[0])["learner"]["actor"]
    assert all(torch.equal(saved[k], v) for k, v in init.items())


def test_short_runs_are_honest(tmp_path: Path, env_cfg: EnvConfig) -> None:
    """Episodes run in whole rounds of num_envs, which the trainer says, and a run with no
    update says so; the configuration (and so the run identity) keeps what was asked."""
    from mcec.algos.config import TrainConfig

    assert TrainConfig(episodes=2, num_envs=8).played_episodes == 8
    assert TrainConfig(episodes=9, num_envs=4).played_episodes == 12
    assert TrainConfig(episodes=0).played_episodes == 0
    assert TrainConfig(episodes=2, num_envs=8).episodes == 2
    cfg = tiny_cfg(episodes=1, num_envs=2, warmup_steps=1000, eval_interval=0,
                   checkpoint_interval=0)
    with pytest.warns(UserWarning, match="plays 2 episodes"):
        trainer = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    with pytest.warns(RuntimeWarning, match="no update ran"):
        trainer.train()
    assert trainer.episodes == 2 and trainer.updates == 0


def test_the_noise_schedule_and_the_update_count(tmp_path: Path, env_cfg: EnvConfig) -> None:
    """sigma falls linearly from sigma_start to sigma_end over anneal_fraction of the run's env
    steps and stays there; updates = floor(utd_ratio x the env steps taken since learning
    started), learning starting once the buffer holds learning_starts transitions."""
    noise = {"kind": "gaussian", "sigma_start": 0.4, "sigma_end": 0.1, "anneal_fraction": 0.5}
    cfg = tiny_cfg(episodes=8, num_envs=2, utd_ratio=0.5, warmup_steps=40, batch_size=32,
                   eval_interval=0, checkpoint_interval=0, noise=noise)
    tr = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    tr.train()
    total = cfg.episodes * env_cfg.scenario.episode_steps  # 160 env steps over both envs
    anneal = 0.5 * total
    with (tmp_path / "run" / "metrics.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8
    for r in rows:
        # the row's sigma is that of the last step of its round, at env_steps - num_envs
        step = int(r["env_steps"]) - cfg.num_envs
        want = 0.4 + (0.1 - 0.4) * min(1.0, step / anneal)
        assert float(r["sigma"]) == pytest.approx(want, abs=1e-6), r["episode"]
    assert float(rows[-1]["sigma"]) == pytest.approx(0.1)
    steps_per_env = tr.env_steps // cfg.num_envs  # 80
    first = -(-cfg.learning_starts // cfg.num_envs)  # the step where the buffer holds 40
    learn_steps = (steps_per_env - first + 1) * cfg.num_envs
    assert tr.learn_steps == learn_steps and tr.updates == int(0.5 * learn_steps) == 61
