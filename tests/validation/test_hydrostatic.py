"""Water at rest in a tank, for each wall type.

Reference: hydrostatics, p = rho0 g (H - y) with H the initial water depth (0.3 m).

* no-slip dummy walls (Adami et al. 2012 wall pressure) and free-slip mirror walls: every
  particle deeper than 0.1 H within 3 % of rho0 g H, as the issue asks (near the free surface
  a relative error of a small pressure means nothing; the absolute error there is bounded by
  the same 3 % of rho0 g H).
* Monaghan (1994) repulsive walls leave the kernel truncated at the wall, so single particles
  near it carry pressure noise of order 15 %; what they must get right is the column's
  weight: the least-squares line p(depth) over the interior (2h from every wall, deeper than
  0.1 H) has slope rho0 g and intercept 0 within 3 % (of rho0 g and rho0 g H).

In every case no fluid particle may cross a wall, and the tank must come to rest: after 2 s
(many acoustic periods H/c0 and about two sloshing periods) the kinetic energy is below 1e-6 of
the column's potential energy rho0 g H^2 W / 2 and no particle moves faster than 1 % of
sqrt(2 g H), a bound that a wall treatment losing stability (a pairwise wall pressure, for
one) exceeds by orders of magnitude.
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG, report_order

H, G, RHO0, WIDTH = 0.3, 9.81, 1000.0, 0.4

WALLS = {
    "no_slip": [],
    "free_slip_sides": ["walls.left.type=free_slip", "walls.right.type=free_slip"],
    "repulsive": [f"walls.{s}.type=repulsive" for s in ("left", "right", "bottom")],
}


def settle(spacing, walls):
    sim = scoursph.Simulation(CONFIG / "validation" / "hydrostatic.yaml",
                              overrides=[f"particles.spacing={spacing}"] + WALLS[walls])
    ekin = []
    for t in (0.25, 0.5, 1.0, 1.5, 2.0):
        sim.advance_to(t)
        fluid = sim.type == 0
        x, y = sim.x[fluid], sim.y[fluid]
        assert y.min() > 0.0 and x.min() > 0.0 and x.max() < WIDTH, "a particle crossed a wall"
        ekin.append(sim.diagnostics()["ekin"])
    assert ekin[-1] < 1e-6 * RHO0 * G * H**2 * WIDTH / 2, ekin
    speed = np.hypot(sim.vx[fluid], sim.vy[fluid]).max()
    assert speed < 0.01 * np.sqrt(2 * G * H), speed
    return sim, x, y, sim.p[fluid]


@pytest.mark.parametrize("walls", ["no_slip", "free_slip_sides"])
@pytest.mark.parametrize("spacing", [0.02, 0.01])
def test_hydrostatic_pressure(spacing, walls, record_property):
    sim, x, y, p = settle(spacing, walls)
    deep = (H - y) > 0.1 * H
    err = np.abs(p - RHO0 * G * (H - y))[deep] / (RHO0 * G * H)
    report_order(f"hydrostatic_{walls}", spacing, err.max(), record_property)
    assert err.max() < 0.03, err.max()


def test_hydrostatic_repulsive_walls():
    sim, x, y, p = settle(0.01, "repulsive")
    h = sim.params["h"]
    inner = ((H - y) > 0.1 * H) & (y > 2 * h) & (x > 2 * h) & (x < WIDTH - 2 * h)
    slope, intercept = np.polyfit(H - y[inner], p[inner], 1)
    assert abs(slope / (RHO0 * G) - 1) < 0.03, slope
    assert abs(intercept / (RHO0 * G * H)) < 0.03, intercept
