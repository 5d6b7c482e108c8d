"""Configuration: typed frozen models, presets and dotted overrides."""

from mcec.config.errors import ConfigError
from mcec.config.loader import (
    apply_overrides,
    available_presets,
    build,
    flatten,
    load_env_config,
    load_yaml,
    parse_overrides,
    resolve_preset,
)
from mcec.config.schema import (
    ChargingConfig,
    DepotConfig,
    EnvConfig,
    InformationConfig,
    NodeConfig,
    ObservationConfig,
    RewardConfig,
    SafetyConfig,
    ScenarioConfig,
    UAVConfig,
)

__all__ = [
    "ChargingConfig",
    "ConfigError",
    "DepotConfig",
    "EnvConfig",
    "InformationConfig",
    "NodeConfig",
    "ObservationConfig",
    "RewardConfig",
    "SafetyConfig",
    "ScenarioConfig",
    "UAVConfig",
    "apply_overrides",
    "available_presets",
    "build",
    "flatten",
    "load_env_config",
    "load_yaml",
    "parse_overrides",
    "resolve_preset",
]
