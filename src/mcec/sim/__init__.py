"""The batched simulator core: state, physics, observations, reward."""
