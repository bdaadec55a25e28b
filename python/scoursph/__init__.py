"""scoursph: SPH engine and study pipeline for water, soil and water-soil interaction."""
import os as _os

# OpenMP threads that wait at a barrier spin for a while before sleeping.  libgomp's default
# (300,000 spins) is fastest on an idle machine but makes two-thread runs 5-50x slower when
# another job shares the cores (a workflow running cases side by side).  A short spin keeps
# most of the idle speed and loses little under load.  Set before the engine (and libgomp)
# is loaded; an explicit OMP_WAIT_POLICY or GOMP_SPINCOUNT in the environment wins.
if "OMP_WAIT_POLICY" not in _os.environ and "GOMP_SPINCOUNT" not in _os.environ:
    _os.environ["GOMP_SPINCOUNT"] = "10000"
# numpy's OpenBLAS starts one thread per core that spins after each BLAS call, against the
# engine's OpenMP threads; the package's linear algebra is on small arrays, so one BLAS thread
# (unless OPENBLAS_NUM_THREADS is set; it takes effect only where numpy is not loaded yet).
_os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
from .errors import ScourSphError, ConfigError, SimulationUnstable
from .scene.config import load_config, resolve_config
from .engine.simulation import Simulation
from .engine.reader import open_run

__all__ = ["ScourSphError", "ConfigError", "SimulationUnstable", "load_config", "resolve_config",
           "Simulation", "open_run"]
__version__ = "0.1.0"
