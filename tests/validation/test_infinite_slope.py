"""Frictional strength of the SPH Drucker-Prager soil on an infinite slope (soil_sph.c),
config/validation/infinite_slope.yaml: a 40 mm layer of the granular-collapse material
(phi = 19.8 deg, c = 0, psi = 0), periodic along the slope, no-slip base, gravity tilted by
the slope angle theta.

Reference (analytical).  In steady plane-strain simple shear of a Drucker-Prager material with
zero dilatancy the plastic strain rate, proportional to the deviator s, must be coaxial with
the imposed shear, so s_xx = s_yy = s_zz = 0 and the shear stress on the failure plane is
tau = sqrt(J2) = alpha_phi |I1| = 3 alpha_phi |sigma_n|.  The layer therefore
  * stays at rest when tan(theta) < 3 alpha_phi (theta_c = 18.4 deg for phi = 19.8 deg), and
  * slides when steeper, with the sliding-block acceleration a = g (sin theta - mu cos theta)
    and mu = 3 alpha_phi = 0.332.
Measurements: the mean soil velocity along the slope every 0.05 s.  At theta = 14 deg the
layer must stay put (mean displacement < 0.2 dx over 0.6 s, max speed < 1 cm/s: the initial
stress is the vertical-gravity geostatic one, so it vibrates elastically at first).  At 24 and
30 deg the friction coefficient recovered from the acceleration fitted over t = 0.3-0.6 s,
mu = (sin theta - a/g)/cos theta, must match 3 alpha_phi within 10 %: the layer is only 16
particles thick and accelerates from an elastic start, and the soil's artificial viscosity adds
a rate-dependent drag of a few per cent, so 10 % is what this resolution can be held to.
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG

G, DX, PHI = 9.81, 0.0025, 19.8


def slope_run(theta_deg, t_end=0.6, sample=0.05):
    th = np.radians(theta_deg)
    sim = scoursph.Simulation(CONFIG / "validation" / "infinite_slope.yaml",
                              [f"gravity=[{float(G * np.sin(th))!r}, {float(-G * np.cos(th))!r}]"])
    soil = sim.type == 3
    x_start = sim.x[soil].mean()
    t, v, vmax = [], [], []
    while sim.time < t_end - 1e-9:
        sim.advance_to(min(t_end, sim.time + sample))
        t.append(sim.time)
        v.append(sim.vx[soil].mean())
        vmax.append(np.abs(np.hypot(sim.vx[soil], sim.vy[soil])).max())
    return np.array(t), np.array(v), np.array(vmax), sim


def mu_dp():
    out = scoursph._core.ffi.new("double[5]")
    scoursph._core.lib.sph_soil_dp_constants(0.84e6, 0.3, PHI, 0.0, 0.0, out)
    return 3.0 * out[2]


def test_slope_below_friction_angle_stays():
    t, v, vmax, sim = slope_run(14.0)
    disp = np.trapezoid(np.concatenate([[0.0], v]), np.concatenate([[0.0], t]))
    assert abs(disp) < 0.2 * DX
    assert vmax.max() < 1e-2


@pytest.mark.parametrize("theta", [24.0, 30.0])
def test_slope_above_friction_angle_slides_with_dp_friction(theta):
    t, v, _, _ = slope_run(theta)
    late = t > 0.3 - 1e-9
    a = np.polyfit(t[late], v[late], 1)[0]
    th = np.radians(theta)
    mu = (np.sin(th) - a / G) / np.cos(th)
    assert a > 0.5
    assert mu == pytest.approx(mu_dp(), rel=0.10)
