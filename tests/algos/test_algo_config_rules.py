"""TrainConfig rejects settings under which nothing would be learned."""

from __future__ import annotations

from pathlib import Path

import pytest

from mcec.algos import TrainConfig


def test_a_buffer_that_never_reaches_the_learning_start_is_rejected() -> None:
    with pytest.raises(ValueError, match="buffer_size"):
        TrainConfig(buffer_size=4000, warmup_steps=5000)
    with pytest.raises(ValueError, match="buffer_size"):
        TrainConfig(buffer_size=4, batch_size=2, warmup_steps=0, num_envs=8)
    assert TrainConfig(buffer_size=5000, warmup_steps=5000).learning_starts == 5000


def test_a_critic_without_hidden_layers_is_rejected() -> None:
    # Its action branch joins at the first hidden layer: without one it would ignore actions.
    with pytest.raises(ValueError, match="critic_hidden"):
        TrainConfig(network={"critic_hidden": ()})


def test_nested_env_overrides_add_keys_instead_of_replacing_a_section() -> None:
    from mcec.commands.train import resolve_configs

    base = {"observation.global_nodes": True, "reward.avg_weight": 100.0}
    cfg = TrainConfig(env_overrides={**base, "reward": {"avg_mode": "delta"}})
    assert cfg.env_overrides == {**base, "reward.avg_mode": "delta"}
    path = Path(__file__).resolve().parents[2] / "configs" / "train" / "matd3-set.yaml"
    _, env_cfg = resolve_configs(str(path),
                                 {"env_overrides.observation.see_teammates": False}, {})
    assert env_cfg.observation.global_nodes and not env_cfg.observation.see_teammates
    assert env_cfg.reward.avg_weight == 100.0


def test_egocentric_critics_of_a_set_actor_need_listed_nodes() -> None:
    from mcec.algos import FeatureConfig

    with pytest.raises(ValueError, match="list no node"):
        TrainConfig(features=FeatureConfig(kind="set", critic_view="egocentric", k_nearest=0,
                                           k_neediest=0))
    TrainConfig(features=FeatureConfig(kind="set", k_nearest=0, k_neediest=0))  # set critics


def test_mlp_parameter_count_by_hand() -> None:
    from mcec.algos.guards import mlp_parameters

    assert mlp_parameters([3, 4, 2]) == (3 + 1) * 4 + (4 + 1) * 2


def test_retired_options_are_read_at_their_value_only_and_keep_run_names() -> None:
    from mcec.config.legacy import RETIRED
    from mcec.experiments.spec import RunSpec

    old = {"reward_scale": 1.0, "network": {"pointer_temperature": 1.0, "actor_hidden": [32]},
           "noise": {"ou_theta": 0.15}}
    assert TrainConfig(**old) == TrainConfig(network={"actor_hidden": [32]})
    for dotted, value in RETIRED.items():
        section, _, leaf = dotted.rpartition(".")
        bad: dict[str, object] = {section: {leaf: value * 2}} if section else {leaf: value * 2}
        with pytest.raises(ValueError, match=f"{dotted}: a retired option"):
            TrainConfig(**bad)
    # A folder written when the options existed hashed them in its dump at their value: the
    # identity puts them back, so a dump without them names the same run.
    env = {"scenario": {"episode_steps": 5}}
    now = TrainConfig().model_dump(mode="json")
    before = {**now, "reward_scale": 1.0,
              "network": {**now["network"], "pointer_temperature": 1.0,
                          "critic_readout_scale": 0.05},
              "noise": {**now["noise"], "ou_theta": 0.15}}
    spec = {"method": "maddpg", "seed": 0, "env": env}
    assert RunSpec(**spec, train=now).run_id == RunSpec(**spec, train=before).run_id
    assert RunSpec(**spec, train=now).training_id == RunSpec(**spec, train=before).training_id
    changed = {**before, "noise": {**before["noise"], "ou_theta": 0.3}}
    assert RunSpec(**spec, train=changed).run_id != RunSpec(**spec, train=now).run_id


@pytest.mark.parametrize(("settings", "field"), [
    ({"features": {"kind": "egocentric", "k_nearest": 0, "k_neediest": 0}}, "k_nearest"),
    ({"guided_envs": 2}, "guided_envs"),
    ({"guided_envs": 8, "num_envs": 8, "warmup_controller": "njnp"}, "guided_envs"),
])
def test_feature_and_guide_rules_name_their_field(settings: dict[str, object],
                                                  field: str) -> None:
    with pytest.raises(ValueError, match=field):
        TrainConfig(**settings)
    if field == "k_nearest":
        TrainConfig(features={"kind": "egocentric", "k_nearest": 1, "k_neediest": 0})
    else:
        TrainConfig(guided_envs=7, num_envs=8, warmup_controller="njnp")


def test_moved_options_are_read_from_their_flat_spelling() -> None:
    from mcec.experiments.spec import RunSpec

    flat = TrainConfig(n_step=3, cql_alpha=0.0, node_shaping=1.5)
    assert flat == TrainConfig(experimental={"n_step": 3, "node_shaping": 1.5})
    assert flat.experimental.n_step == 3 and "n_step" not in TrainConfig.model_fields
    with pytest.raises(ValueError, match="n_step: given twice"):
        TrainConfig(n_step=3, experimental={"n_step": 2})
    # Run identities hash them flat: a folder from before the section names the same run.
    env = {"scenario": {"episode_steps": 5}}
    now = flat.model_dump(mode="json")
    before = {k: v for k, v in now.items() if k != "experimental"} | now["experimental"]
    spec = {"method": "maddpg", "seed": 0, "env": env}
    assert RunSpec(**spec, train=now).run_id == RunSpec(**spec, train=before).run_id
