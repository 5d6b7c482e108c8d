"""The configuration: paper defaults, validation with dotted messages, overrides."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pydantic
import pytest

import mcec
from mcec.config import (
    ConfigError,
    EnvConfig,
    apply_overrides,
    build,
    load_env_config,
    load_yaml,
    parse_overrides,
    resolve_preset,
)

PAPER_YAML = Path(__file__).resolve().parents[2] / "configs" / "paper.yaml"


# ----------------------------------------------------------------------------- paper defaults
def test_paper_yaml_equals_code_defaults() -> None:
    assert load_env_config("paper") == EnvConfig()
    assert load_env_config(PAPER_YAML) == EnvConfig()
    assert build(EnvConfig, load_yaml(PAPER_YAML)) == EnvConfig()


def test_every_value_in_paper_yaml_is_the_code_default() -> None:
    # Equality of the models could hide a YAML value equal to a default only after coercion;
    # compare key by key, and make sure the YAML names no section the code lacks.
    data = load_yaml(PAPER_YAML)
    defaults = EnvConfig().model_dump()
    assert set(data) <= set(defaults)
    for section, values in data.items():
        for key, value in values.items():
            assert key in defaults[section], f"{section}.{key}"
            assert value == defaults[section][key], f"{section}.{key}"


def test_named_preset_resolves_to_the_repository_file() -> None:
    assert resolve_preset("paper").read_text() == PAPER_YAML.read_text()


def test_defaults_are_table_1() -> None:
    cfg = EnvConfig()
    assert cfg.scenario.area_size_m == 1000.0
    assert cfg.scenario.num_nodes == 40
    assert cfg.scenario.num_uavs == 3
    assert cfg.scenario.episode_steps == 500
    assert cfg.nodes.capacitor_j == 800.0
    assert (cfg.nodes.initial_energy_min_j, cfg.nodes.initial_energy_max_j) == (100.0, 600.0)
    assert (cfg.nodes.consumption_min_w, cfg.nodes.consumption_max_w) == (0.05, 0.15)
    assert cfg.uav.max_speed_mps == 15.0
    assert cfg.charging.effective_power_w == 15.0
    assert cfg.charging.radius_m == 10.0
    # Section 4.1: lambda > 1 (the largest one-step positive reward) and C >= lambda.
    assert cfg.reward.death_penalty > 1.0
    assert cfg.reward.collision_penalty >= cfg.reward.death_penalty


def test_uavs_start_around_the_centre() -> None:
    env = mcec.make_vec_env(1)
    env.reset(seed=0)
    pos = env.core.state.uav_pos[0]
    cfg = env.cfg
    assert pos.shape == (3, 3)
    np.testing.assert_allclose(pos[:, :2].mean(axis=0), [500.0, 500.0], atol=1e-9)
    np.testing.assert_array_equal(pos[:, 2], cfg.uav.altitude_m)
    # A ring whose neighbours are start_spacing_m = 20 m apart: radius 20 / (2 sin(pi/3)).
    radius = np.hypot(pos[:, 0] - 500.0, pos[:, 1] - 500.0)
    np.testing.assert_allclose(radius, 20.0 / (2.0 * math.sin(math.pi / 3.0)), rtol=1e-12)
    gaps = [np.linalg.norm(pos[j] - pos[k]) for j in range(3) for k in range(j + 1, 3)]
    np.testing.assert_allclose(gaps, 20.0, rtol=1e-12)
    # so nobody starts inside D_safe of a teammate.
    assert min(gaps) > cfg.uav.safe_distance_m


def test_single_uav_starts_exactly_at_the_centre() -> None:
    env = mcec.make_vec_env(1, overrides={"scenario.num_uavs": 1})
    env.reset(seed=0)
    np.testing.assert_array_equal(env.core.state.uav_pos[0], [[500.0, 500.0, 10.0]])


def test_derived_values_are_properties() -> None:
    cfg = EnvConfig()
    # eta_0 = 15 W (H + Delta)^2 / P_t = 15 * 121 / 100.
    assert cfg.charging.gain(cfg.hover_reference_distance_m) == pytest.approx(18.15, rel=1e-12)
    assert cfg.hover_reference_distance_m == 10.0
    assert cfg.uav.tip_speed == pytest.approx(120.0, rel=1e-12)
    assert "tip_speed" not in cfg.uav.model_dump()


def test_config_is_frozen() -> None:
    cfg = EnvConfig()
    with pytest.raises(pydantic.ValidationError):
        cfg.scenario.num_nodes = 80  # type: ignore[misc]


# ----------------------------------------------------------------------------- validation
def test_config_error_is_a_value_error() -> None:
    assert issubclass(ConfigError, ValueError)
    assert mcec.ConfigError is ConfigError


INVALID = [
    ("uav.max_speed_mps", -15.0),
    ("uav.max_speed_mps", 0.0),
    ("charging.effective_power_w", float("nan")),
    ("charging.effective_power_w", float("inf")),
    ("scenario.area_size_m", float("-inf")),
    ("scenario.num_nodes", 0),
    ("scenario.num_uavs", 0),
    ("scenario.num_nodes", "forty"),
    ("scenario.num_nodes", 2.5),
    ("scenario.episode_steps", -1),
    ("scenario.slot_s", 0.0),
    ("scenario.layout", "grid"),
    ("nodes.capacitor_j", -800.0),
    ("nodes.consumption_process", "poisson"),
    ("charging.path_loss_exponent", 1.5),
    ("charging.hover_speed_fraction", 1.5),
    ("reward.death_mode", "sometimes"),
    ("observation.node_frame", "polar"),
]


@pytest.mark.parametrize(("key", "value"), INVALID)
def test_invalid_value_names_the_dotted_field(key: str, value: object) -> None:
    with pytest.raises(ConfigError, match=rf"\b{re.escape(key)}\b"):
        load_env_config("paper", {key: value})


# Cross-field rules: the message must still name a dotted field of the rule.
CROSS_FIELD = [
    ({"charging.radius_m": 2000.0}, "charging.radius_m"),
    ({"charging.radius_m": 1000.0}, "charging.radius_m"),
    ({"scenario.area_size_m": 5.0}, "charging.radius_m"),
    ({"reward.collision_penalty": 1.0}, "reward.collision_penalty"),
    ({"nodes.initial_energy_min_j": 700.0}, "nodes.initial_energy_min_j"),
    ({"nodes.initial_energy_max_j": 900.0}, "nodes.initial_energy_max_j"),
    ({"nodes.consumption_min_w": 0.2}, "nodes.consumption_min_w"),
    ({"uav.min_altitude_m": 60.0}, "uav.min_altitude_m"),
]


@pytest.mark.parametrize(("overrides", "field"), CROSS_FIELD)
def test_cross_field_rule_names_the_dotted_field(overrides: dict[str, float], field: str) -> None:
    with pytest.raises(ConfigError, match=rf"\b{re.escape(field)}\b"):
        load_env_config("paper", overrides)


def test_collision_penalty_below_death_penalty_is_rejected() -> None:
    with pytest.raises(ConfigError, match="collision_penalty"):
        load_env_config("paper", {"reward.collision_penalty": 4.9})
    # C == lambda is allowed (section 4.1: "no smaller than lambda").
    cfg = load_env_config("paper", {"reward.collision_penalty": 5.0})
    assert cfg.reward.collision_penalty == cfg.reward.death_penalty


def test_every_error_is_reported_at_once() -> None:
    with pytest.raises(ConfigError) as exc:
        load_env_config("paper", {"uav.max_speed_mps": -1, "scenario.num_nodes": 0})
    assert "uav.max_speed_mps" in str(exc.value)
    assert "scenario.num_nodes" in str(exc.value)


def test_unknown_key_suggests_the_right_one() -> None:
    with pytest.raises(ConfigError, match=r"scenario\.num_node\b.*scenario\.num_nodes"):
        load_env_config("paper", {"scenario.num_node": 40})


def test_unknown_section_suggests_the_right_one() -> None:
    with pytest.raises(ConfigError, match=r"scenaro.*'scenario'"):
        load_env_config("paper", {"scenaro.num_nodes": 40})


def test_unknown_key_without_a_close_match_is_still_rejected() -> None:
    with pytest.raises(ConfigError, match=r"uav\.warp_drive: unknown key"):
        load_env_config("paper", {"uav.warp_drive": True})


def test_unknown_key_in_a_yaml_file_is_rejected(tmp_path: Path) -> None:
    path = tmp_path / "typo.yaml"
    path.write_text("scenario:\n  num_uav: 3\n")
    with pytest.raises(ConfigError, match=r"scenario\.num_uav\b.*scenario\.num_uavs"):
        load_env_config(path)


def test_unknown_preset_suggests_a_name() -> None:
    with pytest.raises(ConfigError, match="'paper'"):
        load_env_config("papr")


def test_missing_yaml_file_raises_config_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="not found"):
        load_env_config(tmp_path / "absent.yaml")


def test_yaml_that_is_not_a_mapping_is_rejected(tmp_path: Path) -> None:
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_env_config(path)


def test_partial_yaml_keeps_other_defaults(tmp_path: Path) -> None:
    path = tmp_path / "small.yaml"
    path.write_text("scenario:\n  num_nodes: 10\n")
    cfg = load_env_config(path)
    assert cfg.scenario.num_nodes == 10
    assert cfg.model_dump(exclude={"scenario": {"num_nodes"}}) == EnvConfig().model_dump(
        exclude={"scenario": {"num_nodes"}}
    )


# ----------------------------------------------------------------------------- overrides
def test_dotted_overrides_from_python() -> None:
    cfg = load_env_config("paper", {"scenario.num_nodes": 80, "charging.radius_m": 12.5})
    assert cfg.scenario.num_nodes == 80
    assert cfg.charging.radius_m == 12.5
    # nothing else moved
    expected = EnvConfig().model_dump()
    expected["scenario"]["num_nodes"] = 80
    expected["charging"]["radius_m"] = 12.5
    assert cfg.model_dump() == expected


def test_overrides_apply_on_top_of_a_config_object() -> None:
    base = load_env_config("paper", {"scenario.num_uavs": 2})
    cfg = load_env_config(base, {"uav.max_speed_mps": 10.0})
    assert (cfg.scenario.num_uavs, cfg.uav.max_speed_mps) == (2, 10.0)
    assert base.uav.max_speed_mps == 15.0


def test_make_env_and_make_vec_env_take_overrides() -> None:
    assert mcec.make_vec_env(2, overrides={"scenario.num_nodes": 7}).cfg.scenario.num_nodes == 7
    assert mcec.make_env(overrides={"scenario.num_uavs": 2}).possible_agents == ["uav_0", "uav_1"]
    with pytest.raises(ConfigError, match=r"scenario\.num_nodes"):
        mcec.make_vec_env(1, overrides={"scenario.num_node": 7})
    with pytest.raises(ConfigError, match=r"scenario\.num_nodes"):
        mcec.make_env(overrides={"scenario.num_node": 7})


def test_apply_overrides_does_not_mutate_its_input() -> None:
    data = {"scenario": {"num_nodes": 40}}
    out = apply_overrides(data, {"scenario.num_nodes": 5, "nodes.capacitor_j": 1.0})
    assert data == {"scenario": {"num_nodes": 40}}
    assert out == {"scenario": {"num_nodes": 5}, "nodes": {"capacitor_j": 1.0}}


def test_override_through_a_value_is_rejected() -> None:
    with pytest.raises(ConfigError, match=r"scenario\.num_nodes\.x"):
        load_env_config("paper", {"scenario.num_nodes.x": 1})
    with pytest.raises(ConfigError, match="dotted"):
        apply_overrides({}, {"scenario..num_nodes": 1})


def test_parse_overrides_types() -> None:
    parsed = parse_overrides(
        ["a.b=1e-3", "n=80", "x=2.5", "flag=true", "off=false", "mode=random", "xs=[1, 2]"]
    )
    assert parsed == {
        "a.b": 0.001, "n": 80, "x": 2.5, "flag": True, "off": False, "mode": "random",
        "xs": [1, 2],
    }
    assert type(parsed["a.b"]) is float
    assert type(parsed["n"]) is int


def test_parse_overrides_rejects_malformed_items() -> None:
    with pytest.raises(ConfigError, match="key=value"):
        parse_overrides(["scenario.num_nodes"])
    with pytest.raises(ConfigError, match="key=value"):
        parse_overrides(["=3"])


def test_parsed_override_reaches_the_config() -> None:
    cfg = load_env_config("paper", parse_overrides(["nodes.consumption_std_w=1e-3"]))
    assert cfg.nodes.consumption_std_w == 0.001


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ({"charging.effective_power_w": 500.0}, "charging.effective_power_w"),
        ({"uav.safe_distance_m": 50.0}, "uav.start_spacing_m"),
        ({"scenario.num_uavs": True}, "scenario.num_uavs"),
    ],
)
def test_physically_inconsistent_or_mistyped_values_are_rejected(
    override: dict[str, object], field: str
) -> None:
    with pytest.raises(mcec.ConfigError, match=field.replace(".", r"\.")):
        mcec.load_env_config("paper", override)


@pytest.mark.parametrize(("key", "value"), [
    ("scenario.slot_s", 1e-9), ("scenario.area_size_m", 1e300), ("nodes.speed_max_mps", 1e9),
])
def test_physically_absurd_values_are_refused(key: str, value: float) -> None:
    with pytest.raises(ConfigError, match=rf"\b{re.escape(key)}\b"):
        load_env_config("paper", {key: value})


def test_a_charging_radius_reaching_most_of_the_area_warns() -> None:
    with pytest.warns(UserWarning, match="charging.radius_m: 999.0 m, above a quarter"):
        load_env_config("paper", {"charging.radius_m": 999.0})
