"""scoursph: SPH engine and study pipeline for water, soil and water-soil interaction."""
from .errors import ScourSphError, ConfigError, SimulationUnstable
from .config import load_config, resolve_config
from .simulation import Simulation
from .reader import open_run

__all__ = ["ScourSphError", "ConfigError", "SimulationUnstable", "load_config", "resolve_config",
           "Simulation", "open_run"]
__version__ = "0.1.0"
