"""The configuration error every loader raises (below the loaders, so that all can import it)."""


class ConfigError(ValueError):
    """An invalid configuration value or key. The message names the dotted field."""
