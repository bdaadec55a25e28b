"""Water at rest in a tank with no-slip dummy walls (Adami et al. 2012 wall pressure).

Reference: hydrostatics, p = rho0 g (H - y) with H the initial water depth (0.3 m).
Tolerance: 3 % of rho0 g H over every particle deeper than 0.1 H, as the issue asks (near the
free surface the relative error of a small pressure is not meaningful; the absolute error
there is bounded by the same 3 % of rho0 g H).  No fluid particle may cross a wall, and the
kinetic energy must decay after the initial acoustic transient.
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG

H, G, RHO0 = 0.3, 9.81, 1000.0


@pytest.mark.parametrize("spacing", [0.02, 0.01])
def test_hydrostatic_pressure(spacing):
    sim = scoursph.Simulation(CONFIG / "validation" / "hydrostatic.yaml",
                              overrides=[f"particles.spacing={spacing}"])
    ekin = []
    for t in (0.25, 0.5, 1.0, 1.5, 2.0):
        sim.advance_to(t)
        fluid = sim.type == 0
        x, y = sim.x[fluid], sim.y[fluid]
        assert y.min() > 0.0 and x.min() > 0.0 and x.max() < 0.4, "a particle crossed a wall"
        ekin.append(sim.diagnostics()["ekin"])
    p = sim.p[fluid]
    deep = (H - y) > 0.1 * H
    err = np.abs(p - RHO0 * G * (H - y))[deep] / (RHO0 * G * H)
    assert err.max() < 0.03, err.max()
    # settles: the kinetic energy at the end is well below its early transient level
    assert ekin[-1] < 0.5 * max(ekin[:2]), ekin
    speed = np.hypot(sim.vx[fluid], sim.vy[fluid]).max()
    assert speed < 0.01 * np.sqrt(2 * G * H), speed
    assert deep.sum() > 0
