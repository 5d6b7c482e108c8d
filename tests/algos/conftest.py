"""Fixtures of the trainer tests (helpers in algos_helpers.py)."""

from __future__ import annotations

import pytest
from algos_helpers import TINY_ENV

from mcec.config import EnvConfig, load_env_config


@pytest.fixture
def env_cfg() -> EnvConfig:
    """The paper preset with 20-slot episodes."""
    return load_env_config("paper", TINY_ENV)
