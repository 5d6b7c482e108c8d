"""TrainConfig rejects settings under which nothing would be learned."""

from __future__ import annotations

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
