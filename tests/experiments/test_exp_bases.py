"""Sweep files that extend another (``base:``, mcec.experiments.bases)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
import yaml

from mcec.config import ConfigError, flatten
from mcec.experiments import expand, load_sweep
from mcec.experiments.bases import merge
from mcec.experiments.spec import TRAIN_MAPPING_FIELDS

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "configs" / "sweeps" / "tiny.yaml"


def _ids(path: Path) -> list[str]:
    return [r.run.run_id for r in expand(*load_sweep(path))]


def _write(path: Path, data: dict[str, Any] | str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_child_is_the_same_sweep_as_its_self_contained_copy(tmp_path: Path) -> None:
    tiny = yaml.safe_load(TINY.read_text())
    _write(tmp_path / "base.yaml", tiny)
    child = _write(tmp_path / "child.yaml", {
        "base": "base.yaml", "name": "child",
        "train": {"episodes": 6, "network": {"critic_hidden": [8, 8]}},
        "eval": {"episodes": 2}})
    copy = {**tiny, "name": "copy", "eval": {"seeds": 3, "episodes": 2}}
    copy["train"] = {**tiny["train"], "episodes": 6,
                     "network": {"actor_hidden": [16, 16], "critic_hidden": [8, 8]}}
    assert _ids(child) == _ids(_write(tmp_path / "copy.yaml", copy))
    runs = [r.run for r in expand(*load_sweep(child))]
    learned = [r for r in runs if r.train is not None]
    assert {r.train["episodes"] for r in learned} == {6}  # type: ignore[index]
    assert {tuple(r.train["network"]["actor_hidden"]) for r in learned} == {(16, 16)}  # type: ignore[index]
    assert all(r.env["scenario"]["episode_steps"] == 20 for r in runs)  # the base's env
    spec, _ = load_sweep(child)
    assert spec.name == "child" and spec.methods == ("maddpg", "iddpg", "njnp", "kmeans")


def test_sections_merge_field_by_field_and_lists_are_replaced() -> None:
    base = {"name": "a", "methods": ["maddpg", "njnp"], "seeds": [0, 1],
            "env": {"scenario": {"episode_steps": 20, "num_nodes": 10}},
            "train": {"episodes": 4, "network.actor_hidden": [16, 16],
                      "env_overrides": {"observation": {"global_nodes": True}}},
            "controllers": {"njnp": {"preempt": True}},
            "learned": {"prior": {"algo": "maddpg", "episodes": 0}},
            "grid": {"scenario.num_uavs": [2, 3], "train.batch_size": [16]}}
    child = {"name": "b", "methods": ["maddpg"], "seeds": [2],
             "env": {"scenario.num_nodes": 12},
             "train": {"network": {"actor_hidden": [8, 8]},
                       "env_overrides": {"observation.see_teammates": True}},
             "controllers": {"njnp": {"threshold": 0.5}, "edf": {}},
             "learned": {"prior": {"episodes": 1}},
             "grid": {"scenario.num_uavs": [4]}}
    out = merge(base, child)
    assert out["name"] == "b" and out["methods"] == ["maddpg"] and out["seeds"] == [2]
    assert out["env"] == {"scenario.episode_steps": 20, "scenario.num_nodes": 12}
    assert out["train"] == {"episodes": 4, "network.actor_hidden": [8, 8], "env_overrides": {
        "observation.global_nodes": True, "observation.see_teammates": True}}
    assert out["controllers"] == {"njnp": {"preempt": True, "threshold": 0.5}, "edf": {}}
    assert out["learned"] == {"prior": {"algo": "maddpg", "episodes": 1}}
    assert out["grid"] == {"scenario.num_uavs": [4], "train.batch_size": [16]}
    assert base["train"]["episodes"] == 4 and "edf" not in base["controllers"]  # not mutated


def test_a_chain_of_bases_and_a_relative_preset_of_the_base(tmp_path: Path) -> None:
    preset = yaml.safe_load((ROOT / "configs" / "paper.yaml").read_text())
    _write(tmp_path / "lib" / "my-preset.yaml", preset)
    tiny = {**yaml.safe_load(TINY.read_text()), "preset": "my-preset.yaml"}
    _write(tmp_path / "lib" / "a.yaml", tiny)
    _write(tmp_path / "lib" / "b.yaml", {"base": "a.yaml", "name": "b",
                                          "train": {"episodes": 5}})
    c = _write(tmp_path / "c.yaml", {"base": "lib/b.yaml", "name": "c", "seeds": [0]})
    learned = [r.run for r in expand(*load_sweep(c)) if r.run.train is not None]
    assert len(learned) == 2 and {r.train["episodes"] for r in learned} == {5}  # type: ignore[index]
    paper_tiny = _write(tmp_path / "p.yaml", {**tiny, "preset": "paper", "name": "p",
                                              "train": {**tiny["train"], "episodes": 5},
                                              "seeds": [0]})
    assert _ids(c) == _ids(paper_tiny)  # the preset was found from lib/, two files up the chain


@pytest.mark.parametrize(("files", "message"), [
    ({"c.yaml": "base: missing.yaml\nname: c\n"}, "base: no sweep file"),
    ({"c.yaml": "base: [a.yaml]\nname: c\n"}, "base: a path to a sweep file"),
    ({"c.yaml": "base: a.yaml\nmethods: [njnp]\n", "a.yaml": "name: a\nmethods: [edf]\n"},
     "name: a sweep with a base needs its own name"),
    ({"c.yaml": "base: a.yaml\nname: a\n", "a.yaml": "name: a\nmethods: [edf]\n"},
     "'a' is the base's name"),
    ({"c.yaml": "base: a.yaml\nname: c\n", "a.yaml": "base: c.yaml\nname: a\n"},
     "extend each other in a cycle"),
    ({"c.yaml": "base: a.yaml\nname: c\n", "a.yaml": "name: a\nmethods: [edf]\nseeds: [1]\n"
      "seeds: [2]\n"}, "a.yaml:4: duplicate key 'seeds'"),
])
def test_bad_bases_are_config_errors_naming_the_file(tmp_path: Path, files: dict[str, str],
                                                     message: str) -> None:
    for name, text in files.items():
        _write(tmp_path / name, text)
    with pytest.raises(ConfigError, match=re.escape(message)) as info:
        expand(*load_sweep(tmp_path / "c.yaml"))
    assert "c.yaml" in str(info.value)


def test_the_merged_sweep_is_validated_as_any_other(tmp_path: Path) -> None:
    _write(tmp_path / "a.yaml", "name: a\nmethods: [maddpg]\n")
    _write(tmp_path / "c.yaml", "base: a.yaml\nname: c\ntrain: {batch_siz: 3}\n")
    with pytest.raises(ConfigError, match=re.escape("train.batch_siz: unknown key")):
        expand(*load_sweep(tmp_path / "c.yaml"))


def test_the_shipped_children_stand_for_their_bases_with_the_changed_fields() -> None:
    sweeps = ROOT / "configs" / "sweeps"
    charge = yaml.safe_load((sweeps / "charge.yaml").read_text())
    for name, changes in (("charge-kl", {"actor_lr": 1.0e-4, "prior_kl": 1.0}),
                          ("charge-kl-long", {"actor_lr": 1.0e-4, "prior_kl": 1.0,
                                              "episodes": 176})):
        spec, _ = load_sweep(sweeps / f"{name}.yaml")
        assert spec.train == {**flatten(charge["train"], TRAIN_MAPPING_FIELDS), **changes}
        assert (spec.methods, spec.seeds, spec.train_env) == (
            tuple(charge["methods"]), tuple(charge["seeds"]), charge["train_env"])
