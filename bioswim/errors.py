"""Errors that bioswim reports to the user as one line, with exit code 2."""


class ConfigError(ValueError):
    """Bad input: an unknown study or key, a value of the wrong type or out of range, malformed YAML."""
