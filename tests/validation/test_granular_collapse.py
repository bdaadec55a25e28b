"""Planar collapse of a Drucker-Prager granular column (soil_sph.c), config/validation/granular_collapse.yaml.

Scene: the aluminium-bar experiment of Bui, Fukagawa, Sako & Ohno (2008), Int. J. Numer. Anal.
Meth. Geomech. 32:1537: L0 = 0.2 m long, H0 = 0.1 m high (a = H0/L0 = 0.5), rho = 2650 kg/m3,
phi = 19.8 deg, c = 0, psi = 0, K = 0.7 MPa, nu = 0.3 (E = 3 K (1 - 2 nu) = 0.84 MPa),
dx = 2.5 mm, h = 1.2 dx, no-slip base, free-slip back wall at x = 0, open right side 0.4 m
beyond the toe, geostatic initial stress (K0 = 1 - sin phi), soil AV alpha = beta = 0.1,
artificial stress epsilon = 0.3.  One run to t = 0.9 s (~50 s on 2 cores) feeds all checks.

Measurements (soil particle centres, nothing interpolated):
* kinetic energy KE = sum m v^2 / 2 over the soil, sampled every 0.02 s; its peak is the
  largest sample (the peak is broad, ~0.14-0.16 s, so sampling misses < 1 % of it).
* L_inf = max x of the soil particles at the end; back height = max y of the soil particles
  in the first two lattice columns (x < 2 dx) at the end.

Checks and tolerances:
(1) The collapse stops: KE(end) < 1e-6 KE_peak (the issue's threshold; the run reaches
    1.2e-6 at 0.88 s and then sits on a floor of 2-5e-7 up to 1.2 s at least), 99 % of the
    particles are slower than 1 mm/s (mean ~5e-5 m/s), the fastest one below 1 cm/s (an
    isolated particle in the thin front tail that vibrates in place, a few mm/s, moving
    < 0.1 mm), and L_inf has not moved over the last 0.1 s (to 0.1 dx).
(2) The back of the column is undisturbed: back height = H0 within 2 dx (the issue's
    tolerance; the top particle centre starts dx/2 below H0 and stays there).
(3) Normalised runout (L_inf - L0)/L0 against the planar law 1.2 a of Lube, Huppert, Sparks &
    Freundt (2005), Phys. Rev. E 72:041301 (small-a branch; numbers from secondary sources
    only, see ../shared/reference/lube_2005_collapse.md), within 25 %.  This FAILS today and
    is an expected failure (strict): the model gives (0.536 - 0.2)/0.2 = 1.68 against 0.60.
    The deposit is a smooth wedge whose surface slope (~15 deg near the back, shallower
    towards a thin tail a few dx thick) is below phi, and the front is set by that tail;
    pure rate-independent Drucker-Prager with c = 0 lets particles that reach the apex
    (zero stress) flow without friction.  The prefactor of the law is material dependent
    (Balmforth & Kerswell 2005), so this is a gap to investigate, not a pass/fail of the law.
Not done here (time): a = 1, the dx/2 convergence of the runout, the failure-surface angle.
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG

L0, H0, DX = 0.2, 0.1, 0.0025
T_END, SAMPLE = 0.9, 0.02


@pytest.fixture(scope="module")
def collapse():
    sim = scoursph.Simulation(CONFIG / "validation" / "granular_collapse.yaml")
    soil = sim.type == 3
    ke, front = [], []
    while sim.time < T_END - 1e-9:
        sim.advance_to(min(T_END, sim.time + SAMPLE))
        m, vx, vy = sim.mass[soil], sim.vx[soil], sim.vy[soil]
        ke.append(0.5 * np.sum(m * (vx * vx + vy * vy)))
        front.append((sim.time, sim.x[soil].max()))
    x, y = sim.x[soil], sim.y[soil]
    return dict(ke=np.array(ke), front=np.array(front), x=x.copy(), y=y.copy(),
                speed=np.hypot(sim.vx[soil], sim.vy[soil]))


def test_collapse_stops(collapse):
    ke = collapse["ke"]
    assert ke[-1] < 1e-6 * ke.max()
    assert np.percentile(collapse["speed"], 99) < 1e-3
    assert collapse["speed"].max() < 1e-2
    t, xf = collapse["front"].T
    late = t > T_END - 0.1 - 1e-9
    assert np.ptp(xf[late]) < 0.1 * DX


def test_back_of_column_undisturbed(collapse):
    x, y = collapse["x"], collapse["y"]
    back = y[x < 2 * DX].max()
    assert abs(back - H0) < 2 * DX


@pytest.mark.xfail(strict=True, reason="runout (L_inf - L0)/L0 = 1.68 against 1.2 a = 0.60 (Lube 2005); "
                                       "see the module docstring")
def test_runout_follows_planar_law(collapse):
    a = H0 / L0
    runout = (collapse["x"].max() - L0) / L0
    assert runout == pytest.approx(1.2 * a, rel=0.25)
