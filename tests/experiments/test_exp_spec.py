"""Sweep files: loading, validation with dotted paths, expansion, run identity."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest

from mcec.config import ConfigError, load_env_config
from mcec.experiments import expand, load_sweep, reproduce_preset

ROOT = Path(__file__).resolve().parents[2]


def test_tiny_sweep_expands_to_methods_times_seeds(tiny_sweep: Path) -> None:
    spec, base = load_sweep(tiny_sweep)
    runs = expand(spec, base)
    ids = [r.run.run_id for r in runs]
    assert len(ids) == len(set(ids)) == 2 * 2 + 2  # 2 learned x 2 seeds + 2 heuristics
    learned = [r.run for r in runs if r.run.kind == "learned"]
    assert {(r.method, r.seed) for r in learned} == {(m, s) for m in ("maddpg", "iddpg")
                                                     for s in (0, 1)}
    for r in learned:
        assert r.train is not None and r.train["algo"] == r.method and r.train["seed"] == r.seed
        assert r.train["network"]["actor_hidden"] == [16, 16]
        assert r.env["scenario"]["episode_steps"] == 20
        assert re.fullmatch(rf"{r.method}-s{r.seed}-[0-9a-f]{{12}}", r.run_id)
    heur = [r.run for r in runs if r.run.kind == "heuristic"]
    assert all(r.seed is None and r.controller for r in heur)
    assert heur[0].controller is not None and "request_threshold" in heur[0].controller
    assert [r.run.run_id for r in expand(*load_sweep(tiny_sweep))] == ids  # stable identity


def test_identity_follows_method_config_and_seed(write_sweep: Any) -> None:
    base = {r.run.run_id for r in expand(*load_sweep(write_sweep("a")))}
    other_env = {r.run.run_id for r in expand(*load_sweep(
        write_sweep("b", env={"scenario.episode_steps": 21})))}
    assert not base & other_env  # every run's config changed
    other_train = {r.run.run_id for r in expand(*load_sweep(
        write_sweep("c", train={"episodes": 5, "num_envs": 2, "tensorboard": False})))}
    assert len(base & other_train) == 2  # the heuristics do not train: same runs
    assert {r.run.run_id for r in expand(*load_sweep(write_sweep("d", seeds=[0])))} < base


def test_grid_keys_apply_to_the_methods_they_concern(write_sweep: Any) -> None:
    path = write_sweep("g", methods=["maddpg", "njnp"], seeds=[0],
                       grid={"scenario.num_nodes": [10, 20], "train.batch_size": [16, 32],
                             "controller.njnp.preempt": [True, False]})
    runs = expand(*load_sweep(path))
    maddpg = [r for r in runs if r.run.method == "maddpg"]
    njnp = [r for r in runs if r.run.method == "njnp"]
    assert len(maddpg) == 4 and len(njnp) == 4
    assert all(len(r.points) == 2 for r in runs)  # each stands for the values it ignores
    assert {(r.run.env["scenario"]["num_nodes"], r.run.train["batch_size"])  # type: ignore[index]
            for r in maddpg} == {(10, 16), (10, 32), (20, 16), (20, 32)}
    assert {r.run.controller["preempt"] for r in njnp} == {True, False}  # type: ignore[index]


def test_a_preset_grid_gives_each_run_its_scenario(write_sweep: Any) -> None:
    path = write_sweep("s", methods=["njnp"], env={"scenario.episode_steps": 20},
                       grid={"preset": ["scarce", "wide"]})
    runs = expand(*load_sweep(path))
    for r in runs:
        (point,) = r.points
        want = load_env_config(point["preset"], {"scenario.episode_steps": 20})
        assert r.run.env == want.model_dump(mode="json")
    assert len({r.run.run_id for r in runs}) == 2


@pytest.mark.parametrize(("text", "message"), [
    ("name: x\nmetods: [njnp]\n", "metods: unknown key"),
    ("name: x\nmethods: [njpn]\n", "did you mean 'njnp'"),
    ("name: x\nmethods: [njnp]\nenv: {scenario.num_node: 3}\n", "scenario.num_node: unknown key"),
    ("name: x\nmethods: [maddpg]\ntrain: {batch_siz: 3}\n", "train.batch_siz: unknown key"),
    ("name: x\nmethods: [njnp]\nmethods: [edf]\n", "duplicate key 'methods'"),
    ("name: x\nmethods: [maddpg]\nseeds: [1000000]\n", "held out"),
    ("name: x\nmethods: [maddpg]\ntrain: {seed: 3}\n", "train.seed: set by the sweep's seeds"),
    ("name: x\nmethods: [maddpg]\ntrain: {env_overrides: {nodes.capacitor_j: 9.0}}\n",
     "every method must be evaluated on the same environment"),
    ("name: x\nmethods: [kmeans]\ncontrollers: {kmeans: {n_inti: 3}}\n", "n_inti"),
    ("name: x\nmethods: [njnp]\ncontrollers: {edf: {}}\n", "controllers.edf"),
    ("name: x\nmethods: [njnp]\ngrid: {scenario.num_nodes: []}\n",
     "grid.scenario.num_nodes: needs at least one value"),
    ("name: x\nmethods: [njnp]\ngrid: {scenario.num_nodes: [0]}\n",
     "grid point {'scenario.num_nodes': 0}"),
    ("name: x\nmethods: [njnp]\ngrid: {preset: [scarse]}\n", "scarse"),
    ("name: x\nmethods: [njnp]\ngrid: {preset: [3]}\n", "grid.preset: values must be"),
])
def test_invalid_sweeps_are_config_errors(write_sweep: Any, text: str, message: str) -> None:
    path = write_sweep("bad", text=text)
    with pytest.raises(ConfigError, match=re.escape(message)):
        expand(*load_sweep(path))


def test_exponent_numbers_in_a_sweep_are_numbers(write_sweep: Any) -> None:
    """``1e-4`` in a sweep file is 0.0001, as in YAML 1.2 (PyYAML would read a string)."""
    path = write_sweep("expo", text="name: x\nmethods: [maddpg]\ntrain: {actor_lr: 1e-4}\n")
    (run,) = expand(*load_sweep(path))
    assert run.run.train["actor_lr"] == 1e-4


def test_shipped_sweeps_and_presets_are_valid() -> None:
    for name in ("smoke", "quick", "paper"):
        spec, base = load_sweep(reproduce_preset(name))
        runs = expand(spec, base)
        assert {r.run.method for r in runs} >= {"maddpg", "iddpg", "partition-greedy",
                                                "kmeans", "two-layer"}
    spec, _ = load_sweep(reproduce_preset("paper"))
    assert spec.train["episodes"] == 5000 and len(spec.seeds) == 5
    for path in sorted((ROOT / "configs" / "sweeps").glob("*.yaml")):
        assert expand(*load_sweep(path)), path
    nodes = load_sweep(ROOT / "configs" / "sweeps" / "nodes.yaml")[0]
    assert nodes.grid == {"scenario.num_nodes": (20, 40, 80, 160)}


def test_stressed_preset_barely_supplies_the_demand() -> None:
    cfg = load_env_config("stressed")
    paper = load_env_config("paper")
    nodes = cfg.nodes
    demand = cfg.scenario.num_nodes * (nodes.consumption_min_w + nodes.consumption_max_w) / 2
    supply = cfg.scenario.num_uavs * cfg.charging.effective_power_w
    assert demand == pytest.approx(24.0) and supply == 45.0  # the paper: 4 W against 45 W
    assert (cfg.uav, cfg.charging, cfg.reward) == (paper.uav, paper.charging, paper.reward)


def test_identity_neutral_fields_at_their_value_keep_earlier_ids(tiny_sweep: Path) -> None:
    from mcec.config.legacy import MOVED
    from mcec.experiments.spec import IDENTITY_NEUTRAL, RunSpec

    assert (("train", "n_step"), 1) in IDENTITY_NEUTRAL
    run = next(r.run for r in expand(*load_sweep(tiny_sweep)) if r.run.kind == "learned")
    assert run.train is not None and run.train["experimental"]["n_step"] == 1
    # A folder written before n_step existed has no such key in its run.yaml: same identity.
    before = run.model_dump(mode="json")
    del before["train"]["experimental"]["n_step"]
    old = RunSpec.model_validate(before)
    assert old.train is not None and "n_step" not in old.train["experimental"]
    assert (old.run_id, old.training_id) == (run.run_id, run.training_id)
    # Nor one written before the experimental section, with n_step flat (the same run).
    flat = run.model_dump(mode="json")
    flat["train"].update(flat["train"].pop("experimental"))
    assert RunSpec.model_validate(flat).run_id == run.run_id
    # Any other value is another run, and another training.
    three = run.model_copy(update={"train": {**run.train, "experimental": {
        **run.train["experimental"], "n_step": 3}}})
    assert three.run_id != run.run_id and three.training_id != run.training_id
    assert run.train["experimental"]["n_step"] == 1  # the dump the identity reads is unchanged
    # The same for every listed field: at its value it leaves the id, at another it changes it.
    # In the list's order, as the identity removes them (ppo.clone before the ppo section).
    at = run.model_dump(mode="json")
    for path, value in IDENTITY_NEUTRAL:
        if path[0] == "train" and path[1] in MOVED:  # listed where the identity hashes it
            path = ("train", *MOVED[path[1]].split("."))
        node = at
        for key in path[:-1]:
            node = node[key]
        assert node[path[-1]] == value, path  # the default is the neutral value
        del node[path[-1]]
        assert RunSpec.model_validate(at).run_id == run.run_id, path
    per_uav = {**run.train, "network": {**run.train["network"], "set_actor": "per_uav"}}
    other = run.model_copy(update={"train": per_uav})
    assert other.run_id != run.run_id and other.training_id != run.training_id
