"""Shared trainings: learned runs of a sweep that differ only in their evaluation env are
trained once and evaluated on every env (the transfer sweep of docs/beyond.md)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from mcec.cli import main
from mcec.config import ConfigError
from mcec.config.legacy import MOVED
from mcec.experiments import load_results
from mcec.experiments.expand import expand, load_sweep
from mcec.experiments.runner import schedule

TRANSFER = {
    "grid": {"scenario.num_nodes": [6, 12], "scenario.num_uavs": [2, 3]},
    "train_env": {"scenario.num_nodes": 6, "scenario.num_uavs": 2},
    "methods": ["matd3", "njnp"], "seeds": [0],
}
SET_TRAIN = {"features": {"kind": "set"},
             "network": {"actor_head": "pointer", "actor_hidden": [8], "critic_hidden": [8],
                         "set_embed": [4]},
             "env_overrides": {"observation.global_nodes": True}}


def _sweep(write_sweep: Any, **changes: Any) -> Path:
    data = yaml.safe_load(Path(write_sweep("base")).read_text())
    data["train"].update(SET_TRAIN)
    data.update(TRANSFER, **changes)
    return Path(write_sweep("transfer", text=yaml.safe_dump(data, sort_keys=False)))


def test_runs_that_differ_only_in_the_eval_env_share_one_training(write_sweep: Any) -> None:
    spec, base = load_sweep(_sweep(write_sweep))
    runs = [r.run for r in expand(spec, base)]
    learned = [r for r in runs if r.kind == "learned"]
    assert len(learned) == 4 and len({r.run_id for r in learned}) == 4
    assert {r.shared_training for r in learned} == {learned[0].training_id}
    assert all(r.shared_training is None for r in runs if r.kind == "heuristic")
    # a run that shares nothing keeps the identity it had before the field existed
    alone = learned[0].model_copy(update={"shared_training": None})
    data = alone.model_dump(mode="json")
    del data["shared_training"]
    for flat, dotted in MOVED.items():  # options moved into a section are hashed flat
        section, leaf = dotted.split(".")
        data["train"][flat] = data["train"][section].pop(leaf)
    for section in {dotted.split(".")[0] for dotted in MOVED.values()}:
        assert data["train"].pop(section) == {}, section  # made only of moved options
    del data["train"]["n_step"]  # identity-neutral at 1 (IDENTITY_NEUTRAL, test_exp_spec.py)
    del data["train"]["features"]["energy_estimate"]  # and at False
    del data["train"]["network"]["set_actor"]  # and at "shared"
    del data["train"]["action_mode"]  # and at "velocity"
    del data["train"]["ppo"]  # and at PPOConfig's defaults
    del data["eval"]["layouts"]  # and at 0
    del data["pretrained"]  # and at None
    data["train"]["reward_scale"] = 1.0  # retired options count at their value (RETIRED)
    data["train"]["network"].update(pointer_temperature=1.0, critic_readout_scale=0.05)
    data["train"]["noise"]["ou_theta"] = 0.15
    text = json.dumps(data, sort_keys=True, separators=(",", ":"))
    assert alone.digest == hashlib.sha256(text.encode()).hexdigest()[:12]
    # sharing follows from the other runs of the sweep: it must not change a run's identity
    assert learned[0].digest == alone.digest
    # the first run of each training is scheduled before the second of any
    mixed = [*learned, *[r.model_copy(update={"shared_training": "other"}) for r in learned]]
    assert [r.shared_training for r in schedule(mixed)][:2] == [learned[0].training_id, "other"]


def test_a_shared_training_runs_once_and_every_env_evaluates_it(
        write_sweep: Any, tmp_path: Path) -> None:
    path = _sweep(write_sweep)
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out), "--backend", "serial"]) == 0
    trained = list((out / "trained").iterdir())
    assert len(trained) == 1 and (trained[0] / "trained").is_file()
    df = load_results(out)
    mat = df[df["method"] == "matd3"]
    assert len(mat) == 4 and set(mat["status"]) == {"done"}
    assert set(zip(mat["scenario.num_nodes"], mat["scenario.num_uavs"], strict=True)) == {
        (6, 2), (12, 2), (6, 3), (12, 3)}
    for p in mat["path"]:
        link = Path(p) / "train"
        assert link.is_symlink() and link.resolve() == (trained[0] / "train").resolve()
        done = json.loads((Path(p) / "done").read_text())
        assert done["train_s"] >= 0
    # one of the four trained (nonzero time), the others reused it
    walls = sorted(json.loads((Path(p) / "done").read_text())["train_s"] for p in mat["path"])
    assert walls[:3] == [0.0, 0.0, 0.0] and walls[3] > 0
    assert main(["sweep", str(path), "--out", str(out), "--backend", "serial"]) == 0


def test_named_learned_variants_train_their_own_configuration(write_sweep: Any) -> None:
    path = _sweep(write_sweep, methods=["matd3", "prior", "njnp"],
                  learned={"prior": {"algo": "matd3", "episodes": 0,
                                     "network.pointer_mode": "straight_through"}})
    spec, base = load_sweep(path)
    runs = [r.run for r in expand(spec, base)]
    prior = [r for r in runs if r.method == "prior"]
    assert len(prior) == 4 and all(r.kind == "learned" for r in prior)
    assert all(r.train is not None and r.train["algo"] == "matd3" and r.train["episodes"] == 0
               and r.train["network"]["pointer_mode"] == "straight_through"
               and r.train["features"]["kind"] == "set" for r in prior)
    trained = [r for r in runs if r.method == "matd3"]
    assert trained[0].train is not None and trained[0].train["episodes"] == 4
    assert {r.shared_training for r in prior} != {r.shared_training for r in trained}


@pytest.mark.parametrize(("learned", "match"), [
    ({"prior": {"episodes": 0}}, "needs algo"),
    ({"prior": {"algo": "ppo"}}, "needs algo"),
    ({"njnp": {"algo": "matd3"}}, "name of a heuristic"),
    ({"other": {"algo": "matd3"}}, "not among"),
    ({"prior": {"algo": "matd3", "seed": 3}}, "seeds"),
])
def test_bad_learned_variants_are_named(write_sweep: Any, learned: dict[str, Any],
                                        match: str) -> None:
    path = _sweep(write_sweep, methods=["prior", "njnp"], learned=learned)
    spec, base = load_sweep(path)
    with pytest.raises(ConfigError, match=match):
        expand(spec, base)


def test_a_variant_adds_env_overrides_to_the_sweep_s(write_sweep: Any) -> None:
    path = _sweep(write_sweep, methods=["matd3", "prior"],
                  learned={"prior": {"algo": "matd3", "episodes": 0,
                                     "env_overrides": {"observation": {"see_teammates": True}}}})
    spec, base = load_sweep(path)
    prior = next(r.run for r in expand(spec, base) if r.run.method == "prior")
    assert prior.train is not None
    assert prior.train["env_overrides"] == {"observation.global_nodes": True,
                                            "observation.see_teammates": True}
    assert prior.env["observation"]["global_nodes"] and prior.env["observation"]["see_teammates"]
