"""Lid-driven cavity at Re = 100 against Ghia, Ghia & Shin (1982).

Reference: U. Ghia, K. N. Ghia, C. T. Shin (1982), J. Comput. Phys. 48:387, Tables I and II
(Re = 100 columns; a 129 x 129 multigrid solution), in
python/scoursph/data/reference/ghia_1982_re100_{u,v}.csv: u on the vertical and v on the
horizontal centreline.  Scene: config/validation/cavity.yaml (summation density, no-slip dummy
walls, lid 1 m/s, nu = 0.01 m2/s, c0 = 10 U), run at dx = 0.025 and 0.02 m (40 and 50
particles across the cavity).

The SPH velocity is interpolated at Ghia's stations with a Shepard-normalised kernel sum and
averaged over the steady state (t = 10..15 L/U, 11 snapshots), which removes the particle-
noise flicker of weakly compressible SPH, so what is compared is the steady profile.
Tolerance: max deviation < 0.05 U over the interior stations (the wall points are boundary
conditions), the required accuracy.
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG, load_csv, report_order, shepard

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`


@pytest.mark.parametrize("spacing", [0.025, pytest.param(0.02, marks=pytest.mark.slow)])
def test_cavity_centrelines(spacing, record_property):
    gu, gv = load_csv("ghia_1982_re100_u.csv"), load_csv("ghia_1982_re100_v.csv")
    iu = (gu["y"] > 0) & (gu["y"] < 1)
    iv = (gv["x"] > 0) & (gv["x"] < 1)
    sim = scoursph.Simulation(CONFIG / "validation" / "cavity.yaml", overrides=[f"particles.spacing={spacing}"])
    h = sim.params["h"]
    u_sum = np.zeros(iu.sum())
    v_sum = np.zeros(iv.sum())
    times = np.linspace(10.0, 15.0, 11)
    for t in times:
        sim.advance_to(t)
        f = sim.type == 0
        x, y = sim.x[f], sim.y[f]
        u_sum += shepard(x, y, sim.vx[f], zip(np.full(iu.sum(), 0.5), gu["y"][iu]), h)
        v_sum += shepard(x, y, sim.vy[f], zip(gv["x"][iv], np.full(iv.sum(), 0.5)), h)
    du = np.abs(u_sum / len(times) - gu["u"][iu])
    dv = np.abs(v_sum / len(times) - gv["v"][iv])
    report_order("cavity", spacing, max(du.max(), dv.max()), record_property)
    assert du.max() < 0.05, du.round(3)
    assert dv.max() < 0.05, dv.round(3)
