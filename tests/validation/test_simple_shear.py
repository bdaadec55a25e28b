"""Elastic and plastic simple shear of a Drucker-Prager soil layer (soil_sph.c).

Reference: the soil issue's simple-shear case after Bui, Fukagawa, Sako & Ohno (2008), Int. J.
Numer. Anal. Meth. Geomech. 32:1537: a 30 cm x 30 cm layer, dx = 0.01 m, h = 1.2 dx,
rho = 1800 kg/m3, E = 15 MPa, nu = 0.35, periodic in x, no gravity, sheared by the kinematic
driver v_x = gamma_dot y.  Measured in the central band 0.1 m < y < 0.2 m (clear of the free
top and bottom, where the kernel is truncated).

* Elastic (cohesion 1 GPa, never yields): tau_xy / gamma_xy with gamma_xy = gamma_dot t the
  imposed shear must equal G = E / (2 (1 + nu)) = 5.556 MPa within 2 %.  The SPH velocity
  gradient on a square lattice at h = 1.2 dx sees about 99 % of the imposed gradient (its
  discrete first kernel moment), so the error is ~1 % and set by h/dx, not by dx: it stays the
  same at dx = 0.0075 m (checked too), there is no convergence order to observe.
* Plastic (phi = 30 deg, c = 50 kPa, psi = 0, initial isotropic stress -318 kPa): once on the
  yield surface the stress path must end on sqrt(J2) = k_c - alpha_phi I1 within 2 %, with I1
  the initial -954 kPa (simple shear at psi = 0 keeps I1), after passing the yield strain.
* The nine plastic cases of the issue (phi = 30 deg; c = 0, 50, 100 kPa; isotropic confining
  pressure 5.3, 318, 530 kPa), each sheared to 1.7 times its yield strain: every end point lies
  on the analytical line sqrt(J2) = k_c - alpha_phi I1 within 2 %, and a straight-line fit of
  the three end points (I1, sqrt(J2)) of each cohesion returns alpha_phi and k_c within 2 % of
  the inputs (k_c = 0 for c = 0: |k_c| within 2 % of the largest sqrt(J2) of the fit).  2 % is
  the issue's tolerance; the end points are expected on the line to round-off, since the
  scaling-back return keeps I1 and lands exactly on the surface, and simple shear at psi = 0
  does not change I1.
"""
import math

import numpy as np
import pytest

import scoursph
from scoursph import _core

from scenes import shear_scene

from .reference import CONFIG, report_order

E, NU = 15e6, 0.35
G = E / (2 * (1 + NU))


def central(sim):
    return (sim.y > 0.1) & (sim.y < 0.2)


@pytest.mark.parametrize("spacing", [0.01, 0.0075])
def test_elastic_simple_shear_gives_shear_modulus(spacing, record_property):
    rate, t = 0.01, 0.01
    sim = scoursph.Simulation(CONFIG / "validation" / "simple_shear.yaml",
                              overrides=[f"particles.spacing={spacing}"])
    assert sim.config["kinematics"]["simple_shear_rate"] == rate
    sim.advance_to(t)
    c = central(sim)
    gamma = rate * sim.time                       # imposed engineering shear strain
    g_measured = sim.sxy[c].mean() / gamma
    report_order("simple_shear_G", spacing, abs(g_measured / G - 1), record_property)
    assert g_measured == pytest.approx(G, rel=0.02)
    # uniform in the centre, and the normal stresses stay second order in gamma
    assert np.ptp(sim.sxy[c]) < 1e-3 * abs(sim.sxy[c].mean())
    assert np.abs(sim.sxx[c]).max() < 1e-3 * abs(sim.sxy[c].mean())
    # accumulated strain and gamma_max follow the same SPH velocity gradient
    assert 2 * sim.exy[c].mean() == pytest.approx(gamma, rel=0.02)
    assert sim.gamma_max[c].mean() == pytest.approx(gamma, rel=0.02)


def test_plastic_simple_shear_ends_on_the_yield_surface():
    phi, coh, p0 = 30.0, 50e3, -318e3
    out = _core.ffi.new("double[5]")
    assert _core.lib.sph_soil_dp_constants(E, NU, phi, coh, 0.0, out) == 0
    alpha, kc = out[2], out[3]
    i1_0 = 3 * p0
    target = kc - alpha * i1_0                    # sqrt(J2) on the surface at I1 = I1_0
    gamma_yield = target / G                      # pure shear from an isotropic state
    rate = 1.0
    t_end = 1.7 * gamma_yield / rate
    sim = scoursph.Simulation(shear_scene(rate=rate, friction_angle=phi, cohesion=coh,
                                          initial_stress=[p0, p0, p0, 0.0]))
    sim.advance_to(0.5 * gamma_yield / rate)
    c = central(sim)
    assert sim.sxy[c].mean() < 0.6 * target       # still elastic at half the yield strain
    sim.advance_to(t_end)
    c = central(sim)
    sig = np.stack([sim.sxx[c], sim.syy[c], sim.szz[c], sim.sxy[c]])
    i1 = sig[:3].sum(axis=0)
    dev = sig[:3] - i1 / 3
    sqrt_j2 = np.sqrt(0.5 * (dev**2).sum(axis=0) + sig[3] ** 2)
    assert np.abs(sqrt_j2 / target - 1).max() < 0.02
    assert np.abs(sqrt_j2 / (kc - alpha * i1) - 1).max() < 1e-6   # on the current surface
    assert np.abs(i1 / i1_0 - 1).max() < 0.02
    assert math.isfinite(sim.gamma_max[c].max()) and sim.gamma_max[c].min() > 1.5 * gamma_yield


PHI_CASES, COHESIONS, PRESSURES = 30.0, (0.0, 50e3, 100e3), (5.3e3, 318e3, 530e3)


def dp_constants(phi, coh):
    out = _core.ffi.new("double[5]")
    assert _core.lib.sph_soil_dp_constants(E, NU, phi, coh, 0.0, out) == 0
    return out[2], out[3]


def sheared_end_state(coh, p0):
    """Mean (I1, sqrt(J2)) of the central band after shearing to 1.7 x the yield strain."""
    alpha, kc = dp_constants(PHI_CASES, coh)
    target = kc + alpha * 3 * p0
    rate = 1.0
    sim = scoursph.Simulation(shear_scene(rate=rate, friction_angle=PHI_CASES, cohesion=coh,
                                          initial_stress=[-p0, -p0, -p0, 0.0]))
    sim.advance_to(1.7 * target / G / rate)
    c = central(sim)
    sig = np.stack([sim.sxx[c], sim.syy[c], sim.szz[c], sim.sxy[c]])
    i1 = sig[:3].sum(axis=0)
    dev = sig[:3] - i1 / 3
    return float(i1.mean()), float(np.sqrt(0.5 * (dev**2).sum(axis=0) + sig[3] ** 2).mean())


@pytest.fixture(scope="module")
def nine_cases():
    return {(coh, p0): sheared_end_state(coh, p0) for coh in COHESIONS for p0 in PRESSURES}


@pytest.mark.parametrize("coh", COHESIONS)
def test_plastic_cases_end_on_dp_line_and_fit_its_constants(nine_cases, coh):
    alpha, kc = dp_constants(PHI_CASES, coh)
    pts = np.array([nine_cases[(coh, p0)] for p0 in PRESSURES])
    i1, q = pts[:, 0], pts[:, 1]
    assert np.all(np.abs(q / (kc - alpha * i1) - 1) < 0.02)
    slope, intercept = np.polyfit(i1, q, 1)
    assert -slope == pytest.approx(alpha, rel=0.02)
    if kc > 0:
        assert intercept == pytest.approx(kc, rel=0.02)
    else:
        assert abs(intercept) < 0.02 * q.max()
