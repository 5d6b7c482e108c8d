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
