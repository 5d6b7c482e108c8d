"""Checkpoints: round trip, atomic rotation, and clear rejection of bad files."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import CheckpointError, Trainer, bssn_factory, load_checkpoint, save_checkpoint
from mcec.algos.checkpoint import list_checkpoints, resolve_checkpoint
from mcec.algos.vecenv import space_fingerprint
from mcec.config import EnvConfig, load_env_config


@pytest.fixture
def trained(tmp_path: Path, env_cfg: EnvConfig) -> Trainer:
    tr = Trainer(tiny_cfg(episodes=4, eval_interval=0), bssn_factory(env_cfg), tmp_path / "run",
                 env_cfg)
    tr.train()
    return tr


def test_round_trip_restores_everything(trained: Trainer, tmp_path: Path) -> None:
    ckpt = resolve_checkpoint(trained.run_dir)
    payload = load_checkpoint(ckpt, spaces=trained.spaces)
    assert payload["counters"]["episodes"] == 4
    again = Trainer.resume(trained.run_dir)
    for name in ("actor", "critic", "actor_target", "critic_target"):
        a = getattr(trained.learner, name).state_dict()
        b = getattr(again.learner, name).state_dict()
        assert all(torch.equal(a[k], b[k]) for k in a)
    assert again.learner.gen.get_state().equal(trained.learner.gen.get_state())
    assert again.rng.bit_generator.state == trained.rng.bit_generator.state
    assert again.noise.rng.bit_generator.state == trained.noise.rng.bit_generator.state
    assert len(again.buffer) == len(trained.buffer)
    assert torch.equal(again.buffer.obs[: len(again.buffer)],
                       trained.buffer.obs[: len(trained.buffer)])
    assert (again.env_steps, again.updates) == (trained.env_steps, trained.updates)
    assert again.train() == trained.last_eval  # complete: no second evaluation or checkpoint
    assert (trained.run_dir / "eval.csv").read_text().count("\n") == 2


def test_keeps_the_last_k_and_sweeps_temporaries(tmp_path: Path) -> None:
    folder = tmp_path / "ck"
    folder.mkdir()
    (folder / ".ckpt-00000001.pt.tmp-999999").write_bytes(b"partial")
    for ep in range(1, 5):
        save_checkpoint(folder / f"ckpt-{ep:08d}.pt", {"x": torch.ones(2) * ep}, keep=2)
    assert [p.name for p in list_checkpoints(folder)] == ["ckpt-00000003.pt", "ckpt-00000004.pt"]
    assert not list(folder.glob(".*tmp*"))
    assert load_checkpoint(folder / "ckpt-00000004.pt")["x"].tolist() == [4.0, 4.0]


def _bad_files(tmp_path: Path, good: Path) -> dict[str, Path]:
    raw = good.read_bytes()
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(raw[: len(raw) // 2])
    flipped = tmp_path / "flipped.pt"
    data = bytearray(raw)
    mid = len(data) // 2  # inside the stored payload bytes
    data[mid] ^= 0xFF
    flipped.write_bytes(bytes(data))
    foreign = tmp_path / "foreign.pt"
    torch.save({"state_dict": {"w": torch.zeros(3)}}, foreign)
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"not a checkpoint at all" * 10)
    return {"truncated": truncated, "flipped": flipped, "foreign": foreign, "garbage": garbage}


@pytest.mark.parametrize("kind,needle", [("truncated", "unreadable"), ("flipped", "sha256"),
                                         ("foreign", "not an mcec checkpoint"),
                                         ("garbage", "not an mcec checkpoint")])
def test_bad_files_are_rejected_naming_the_file(trained: Trainer, tmp_path: Path, kind: str,
                                                needle: str) -> None:
    good = resolve_checkpoint(trained.run_dir)
    bad = _bad_files(tmp_path, good)[kind]
    with pytest.raises(CheckpointError, match=needle) as err:
        load_checkpoint(bad)
    assert str(bad) in str(err.value)
    load_checkpoint(good)  # the previous checkpoint stays usable


@pytest.mark.parametrize("damage", ["truncated", "empty"])
def test_a_bad_newest_checkpoint_falls_back_to_the_newest_valid_one(trained: Trainer,
                                                                   damage: str) -> None:
    folder = trained.run_dir / "checkpoints"
    older, newest = list_checkpoints(folder)[-2:]
    newest.write_bytes(newest.read_bytes()[:100] if damage == "truncated" else b"")
    with pytest.raises(CheckpointError, match=newest.name):  # named explicitly: refused
        Trainer.resume(newest)
    with pytest.warns(RuntimeWarning, match=f"resuming from {older.name}.*{newest.name}"):
        again = Trainer.resume(trained.run_dir)
    assert again.episodes == 2
    for ckpt in list_checkpoints(folder):  # every checkpoint broken: a clear error
        ckpt.write_bytes(b"")
    with pytest.raises(CheckpointError, match="no checkpoint loads"):
        Trainer.resume(trained.run_dir)


def test_empty_and_incomplete_checkpoints_raise_checkpoint_errors(tmp_path: Path) -> None:
    empty = tmp_path / "empty.pt"
    empty.write_bytes(b"")
    with pytest.raises(CheckpointError, match=r"empty\.pt: unreadable"):
        load_checkpoint(empty)
    hollow = tmp_path / "hollow.pt"
    save_checkpoint(hollow, {})
    with pytest.raises(CheckpointError, match=r"hollow\.pt: not a complete mcec checkpoint"):
        load_checkpoint(hollow, complete=True)
    with pytest.raises(CheckpointError, match=r"hollow\.pt: not a complete mcec checkpoint"):
        Trainer.resume(hollow)


def test_a_run_killed_before_its_first_checkpoint_starts_again(tmp_path: Path,
                                                              env_cfg: EnvConfig) -> None:
    cfg = tiny_cfg(episodes=4, eval_interval=0, checkpoint_interval=0)
    first = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    first.logger.metrics.write([{"episode": 1, "episode_reward": 0.0}])  # a partial log
    assert not list_checkpoints(tmp_path / "run" / "checkpoints")
    with pytest.warns(RuntimeWarning, match="starts again from episode 0"):
        again = Trainer.resume(tmp_path / "run")
    assert again.episodes == 0 and again.cfg == cfg
    assert not (tmp_path / "run" / "metrics.csv").exists()
    again.train()
    fresh = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "fresh", env_cfg)
    fresh.train()
    a = (tmp_path / "run" / "metrics.csv").read_text().splitlines()
    b = (tmp_path / "fresh" / "metrics.csv").read_text().splitlines()
    assert len(a) == len(b) == 5  # header + 4 episodes, as a run started fresh


def test_spaces_mismatch_is_rejected(trained: Trainer) -> None:
    ckpt = resolve_checkpoint(trained.run_dir)
    other = load_env_config("paper", {"scenario.num_nodes": 30, "scenario.episode_steps": 20})
    env = bssn_factory(other)(1)
    with pytest.raises(CheckpointError, match=r"obs_shape: checkpoint \[164\], env \[124\]"):
        load_checkpoint(ckpt, spaces=space_fingerprint(env))


def test_missing_checkpoint(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="no such"):
        load_checkpoint(tmp_path / "nope.pt")
    (tmp_path / "empty").mkdir()
    with pytest.raises(CheckpointError, match="no checkpoint"):
        resolve_checkpoint(tmp_path / "empty")


def test_weights_that_do_not_fit_the_network_are_rejected_naming_the_file(
        trained: Trainer) -> None:
    """A checkpoint of another mcec version (here: one input of the actor's first layer less,
    as a set view with one node feature less gives) fails with the file and the tensor named,
    for evaluation and for resume, instead of torch's traceback."""
    from mcec.algos import load_policy

    ckpt = resolve_checkpoint(trained.run_dir)
    payload = load_checkpoint(ckpt)
    actor = payload["learner"]["actor"]
    name = next(k for k, v in actor.items() if v.ndim == 3)  # a stacked weight (G, in, out)
    actor[name] = actor[name][:, :-1]
    payload["learner"]["actor_target"] = actor
    bad = trained.run_dir / "checkpoints" / "ckpt-00000099.pt"
    save_checkpoint(bad, payload)
    with pytest.raises(CheckpointError, match=rf"{bad.name}: the actor weights do not fit.*{name}"):
        load_policy(bad)
    with pytest.raises(CheckpointError, match=rf"{bad.name}: the actor weights do not fit"):
        Trainer.resume(bad)


def test_a_checkpoint_of_another_run_is_refused(trained: Trainer, tmp_path: Path,
                                                env_cfg: EnvConfig) -> None:
    other = Trainer(tiny_cfg(episodes=2, eval_interval=0, seed=7), bssn_factory(env_cfg),
                    tmp_path / "other", env_cfg)
    other.train()
    foreign = resolve_checkpoint(other.run_dir)
    target = trained.run_dir / "checkpoints" / "ckpt-00000099.pt"
    target.write_bytes(foreign.read_bytes())
    before = (trained.run_dir / "metrics.csv").read_text()
    with pytest.raises(CheckpointError, match=r"not this run's checkpoint.*seed"):
        Trainer.resume(target)
    assert (trained.run_dir / "metrics.csv").read_text() == before  # nothing was cut


def test_a_cut_csv_row_is_dropped_on_resume(trained: Trainer) -> None:
    metrics = trained.run_dir / "metrics.csv"
    metrics.write_text(metrics.read_text() + "3\n")  # a row cut by a full disk
    again = Trainer.resume(trained.run_dir)
    rows = metrics.read_text().splitlines()
    assert len(rows) == 1 + again.episodes and rows[-1].split(",")[0] == str(again.episodes)


def test_divergence_stops_with_a_message(tmp_path: Path, env_cfg: EnvConfig) -> None:
    # The learning rates and reward scale are bounded (1, 1e6), and within the bounds this tiny
    # run stays finite: a reward that turns to NaN stands in for a run that diverges.
    from mcec.algos.guards import TrainingDiverged

    base = bssn_factory(env_cfg)

    def poisoned(n: int) -> Any:
        env = base(n)
        step, calls = env.step, {"n": 0}

        def nan_rewards(actions: Any) -> Any:
            calls["n"] += 1
            obs, rewards, term, trunc, infos = step(actions)
            return obs, rewards * (math.nan if calls["n"] > 30 else 1.0), term, trunc, infos

        env.step = nan_rewards  # type: ignore[method-assign]
        return env

    cfg = tiny_cfg(episodes=8, checkpoint_interval=2, eval_interval=0)
    tr = Trainer(cfg, poisoned, tmp_path / "run", env_cfg)
    with pytest.raises(TrainingDiverged, match=r"not finite .*lower the learning rates"):
        tr.train()
    assert list_checkpoints(tmp_path / "run" / "checkpoints")  # the last good one is kept


@pytest.mark.parametrize("fail", ["fsync", "replace"])
def test_a_failed_write_keeps_the_previous_checkpoint(tmp_path: Path, fail: str,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    path = tmp_path / "ck" / "ckpt-00000001.pt"
    save_checkpoint(path, {"x": torch.ones(2)})
    before = path.read_bytes()

    def broken(*args: object, **kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, fail, broken)
    with pytest.raises(OSError, match="No space left"):
        save_checkpoint(path, {"x": torch.zeros(2)})
    monkeypatch.undo()
    assert path.read_bytes() == before  # the previous checkpoint, intact
    assert load_checkpoint(path)["x"].tolist() == [1.0, 1.0]
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]  # nothing partial


def test_resuming_from_an_older_checkpoint_sets_the_newer_ones_aside(trained: Trainer) -> None:
    folder = trained.run_dir / "checkpoints"
    older, newest = list_checkpoints(folder)[-2:]
    again = Trainer.resume(older)
    assert again.episodes == 2
    assert list_checkpoints(folder)[-1] == older
    assert (folder / f"abandoned-{newest.name}").is_file() and not newest.exists()


def test_a_large_checkpoint_is_archived_as_its_policy_alone(tmp_path: Path) -> None:
    """Over the size limit without its buffer, the checkpoint keeps the actor's weights only:
    it still evaluates, and a resume from it is refused with a one-line error."""
    import numpy as np
    import pytest
    from algos_helpers import TINY_ENV, tiny_cfg

    from mcec.algos import load_policy
    from mcec.algos.checkpoint import CheckpointError, load_checkpoint
    from mcec.algos.ppo import PPOTrainer
    from mcec.algos.resume import bssn_factory
    from mcec.config import load_env_config
    from mcec.envs.vector import BSSNVecEnv
    from mcec.experiments.archive import _without_buffer

    env = load_env_config("paper", TINY_ENV)
    cfg = tiny_cfg(algo="mappo", episodes=2, num_envs=2, eval_interval=2, eval_episodes=1,
                   checkpoint_interval=2)
    PPOTrainer(cfg, bssn_factory(env), tmp_path / "run", env).train()
    src = sorted((tmp_path / "run" / "checkpoints").glob("ckpt-*.pt"))[-1]
    whole = tmp_path / "whole.pt"
    assert _without_buffer(src, whole, 10**9)
    target = tmp_path / "a" / "checkpoints" / src.name
    assert _without_buffer(src, target, whole.stat().st_size - 1)  # too big whole: policy only
    payload = load_checkpoint(target)
    assert payload["policy_only"] and set(payload["learner"]) == {"actor"}
    assert target.stat().st_size < whole.stat().st_size
    pol, ref = load_policy(target, env), load_policy(src, env)
    vec = BSSNVecEnv(env, 2)
    obs, _ = vec.reset(seed=3)
    np.testing.assert_array_equal(pol.act(obs, vec), ref.act(obs, vec))
    from mcec.algos import resume_trainer

    with pytest.raises(CheckpointError, match="archived policy"):
        resume_trainer(target)
    assert not _without_buffer(src, tmp_path / "b" / src.name, 100)  # not even the actor fits
    assert not (tmp_path / "b" / src.name).exists()
