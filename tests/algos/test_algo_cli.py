"""`mcec train` end to end with a tiny budget, its resume, and `mcec evaluate --policy`."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from mcec.cli import main

TINY = ["--set", "scenario.episode_steps=20", "--set", "episodes=4", "--set", "num_envs=2",
        "--set", "batch_size=32", "--set", "warmup_steps=40", "--set", "buffer_size=1000",
        "--set", "train.network.actor_hidden=[16,16]", "--set", "network.critic_hidden=[16,16]",
        "--set", "eval_episodes=2", "--set", "checkpoint_interval=2", "--set", "tensorboard=false"]


def test_train_resume_and_evaluate(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    assert main(["train", "--algo", "iddpg", "--seed", "3", "--out", str(out), "--no-progress",
                 *TINY]) == 0
    assert "final evaluation" in capsys.readouterr().out
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["train"]["algo"] == "iddpg" and cfg["train"]["seed"] == 3
    assert cfg["train"]["network"]["actor_hidden"] == [16, 16]
    assert cfg["env"]["scenario"]["episode_steps"] == 20
    assert (out / "metrics.csv").read_text().count("\n") == 5  # header + 4 episodes
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0  # already complete
    assert main(["train", "--out", str(out), *TINY]) == 2  # refuses to overwrite a run
    assert "already holds a run" in capsys.readouterr().err

    ev = tmp_path / "ev"
    assert main(["evaluate", "--policy", str(out), "--set", "scenario.episode_steps=20",
                 "--seeds", "2", "--out", str(ev), "--no-progress"]) == 0
    assert (ev / "summary.csv").is_file()


def test_bad_keys_and_bad_checkpoints_are_clear_errors(tmp_path: Path,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", "--set", "train.actor_lrr=1", "--out", str(tmp_path / "x")]) == 2
    assert "train.actor_lrr: unknown key" in capsys.readouterr().err
    foreign = tmp_path / "foreign.pt"
    foreign.write_bytes(b"junk")
    assert main(["train", "--resume", str(foreign)]) == 2
    assert f"{foreign}: unreadable" in capsys.readouterr().err


@pytest.mark.parametrize("path", sorted((Path(__file__).resolve().parents[2] / "configs"
                                         / "train").glob("*.yaml")), ids=lambda p: p.name)
def test_every_training_config_file_resolves(path: Path) -> None:
    from mcec.commands.train import resolve_configs

    train_cfg, env_cfg = resolve_configs(str(path), {}, {})
    assert train_cfg.episodes > 0 and env_cfg.scenario.num_nodes == 40
    assert env_cfg.observation.global_nodes  # both learn on every node's true energy


@pytest.mark.parametrize(("setting", "names"), [
    ("device=foo", "train.device: 'foo' is not a torch device"),
    ("warmup_controller=nosuch", "train.warmup_controller: unknown controller 'nosuch'"),
    ("buffer_size=1000000000000", "train.buffer_size: 1,000,000,000,000 transitions need"),
    ("batch_size=true", "train.batch_size"),
    ("network.actor_hidden=[100000,100000]", "train.network: actor_hidden [100000, 100000]"),
    ("actor_lr=1e6", "train.actor_lr"),
    ("critic_lr=1e6", "train.critic_lr"),
    ("reward_scale=2", "reward_scale: a retired option"),
    ("network.pointer_temperature=0.5", "network.pointer_temperature: a retired option"),
    ("noise.sigma_start=1e9", "sigma_start"),
])
def test_bad_training_settings_are_one_line_errors(setting: str, names: str, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", "--algo", "maddpg", "--set", setting, "--out",
                 str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert names in err and "Traceback" not in err


def test_cuda_on_a_machine_without_it_is_refused(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str],
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    import torch

    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)  # as on a CPU-only machine
    assert main(["train", "--algo", "maddpg", "--set", "device=cuda", "--set", "episodes=0",
                 "--out", str(tmp_path / "run")]) == 2
    assert "no usable CUDA GPU" in capsys.readouterr().err
