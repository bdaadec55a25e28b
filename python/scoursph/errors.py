"""Exceptions raised by scoursph."""


class ScourSphError(RuntimeError):
    """An error reported by the engine (the message names the function and the value)."""


class ConfigError(ScourSphError, ValueError):
    """A scene configuration is malformed; the message names the key and the reason."""


class SimulationUnstable(ScourSphError):
    """The run went unstable (NaN, density runaway, a particle left the domain)."""
