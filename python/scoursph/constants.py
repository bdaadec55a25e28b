"""Constants the whole package shares: standard gravity and the engine's enumerations.

The particle kinds (the per-particle field ``type``), the codes of the domain sides and of the
density modes are the C enums of core/scoursph.h (``enum sph_kind``, ``enum sph_side``,
``enum sph_density_mode``), read from the cffi extension, so Python and C cannot disagree on a
number: write ``sim.type == SOIL``, never ``sim.type == 3``.
"""
from ._core import lib

G = 9.81   # standard gravity [m s-2]; a scene's gravity is its own key (default (0, -9.81), scene schema)

# particle kinds (field `type`)
FLUID = lib.SPH_FLUID                     # weakly compressible water
WALL = lib.SPH_WALL                       # no-slip dummy wall particle (also the rigid bodies')
WALL_REPULSIVE = lib.SPH_WALL_REPULSIVE   # Monaghan (1994) repulsive boundary particle
SOIL = lib.SPH_SOIL                       # Drucker-Prager soil
SCREEN = lib.SPH_SCREEN                   # permeable screen: a no-slip wall for soil, not seen by water

# what a domain side does in the engine (particle walls are built in Python, scene builder)
SIDE_OPEN = lib.SPH_SIDE_OPEN
SIDE_FREE_SLIP = lib.SPH_SIDE_FREE_SLIP
SIDE_PERIODIC = lib.SPH_SIDE_PERIODIC

# density evolution
DENSITY_CONTINUITY = lib.SPH_DENSITY_CONTINUITY
DENSITY_SUMMATION = lib.SPH_DENSITY_SUMMATION
