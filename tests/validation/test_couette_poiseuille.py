"""Start-up Couette and Poiseuille flow against their series solutions.

Reference: Morris, Fox & Zhu (1997), J. Comput. Phys. 136:214, Sec. 4.1 (Eqs. 21, 22): gap
L = 1 mm, nu = 1e-6 m2/s, periodic in x; Couette plate speed V0 = 2.5e-5 m/s, Poiseuille body
force F = 1e-4 m/s2 (v_max = F L^2 / 8 nu = 1.25e-5 m/s).

Error norm: the RMS difference over all fluid particles divided by the velocity scale (V0,
v_max), at five times from the early transient to steady state.  Tolerance 3 % at L/dx = 20
and 40, as the issue asks; the laminar term (Morris form) is first order near the dummy walls,
so the error must also fall with resolution (order > 0.8 from L/10 to L/20).
"""
import numpy as np
import pytest

import scoursph

from .reference import CONFIG, report_order

L, NU = 1e-3, 1e-6
TIMES = (0.0225, 0.045, 0.1125, 0.225, 0.6)


def couette_exact(y, t, v0=2.5e-5, terms=200):
    n = np.arange(1, terms + 1)[:, None]
    series = 2 * v0 / (n * np.pi) * (-1.0) ** n * np.sin(n * np.pi * y / L) * np.exp(-NU * n**2 * np.pi**2 * t / L**2)
    return v0 * y / L + series.sum(axis=0)


def poiseuille_exact(y, t, f=1e-4, terms=100):
    k = (2 * np.arange(terms) + 1)[:, None]
    series = 4 * f * L**2 / (NU * np.pi**3 * k**3) * np.sin(np.pi * y * k / L) * np.exp(-(k**2) * np.pi**2 * NU * t / L**2)
    return f / (2 * NU) * y * (L - y) - series.sum(axis=0)


def rms_errors(config, spacing, exact, scale, times=TIMES):
    sim = scoursph.Simulation(CONFIG / "validation" / config, overrides=[f"particles.spacing={spacing}"])
    errs = []
    for t in times:
        sim.advance_to(t)
        fluid = sim.type == 0
        v = sim.vx[fluid]
        errs.append(np.sqrt(np.mean((v - exact(sim.y[fluid], t)) ** 2)) / scale)
        assert np.abs(sim.vy[fluid]).max() < 1e-3 * scale, "flow must stay parallel"
    return np.array(errs)


@pytest.mark.parametrize("spacing", [5e-5, 2.5e-5])
def test_couette_profile(spacing, record_property):
    err = rms_errors("couette.yaml", spacing, couette_exact, 2.5e-5)
    report_order("couette_profile", spacing, err.max(), record_property)
    assert err.max() < 0.03, err


def test_couette_converges(record_property):
    """The transient error falls about first order from L/10 to L/20 (held to order > 0.8).
    Finer than that the error stalls (start-up lag and compressibility at c0 = 10 V0),
    so the order is taken over the first two times, where the wall error dominates."""
    coarse = rms_errors("couette.yaml", 1e-4, couette_exact, 2.5e-5, TIMES[:2])
    fine = rms_errors("couette.yaml", 5e-5, couette_exact, 2.5e-5, TIMES[:2])
    order = np.log(coarse.mean() / fine.mean()) / np.log(1e-4 / 5e-5)
    record_property("observed_order", float(order))
    print(f"Couette L/10 -> L/20: mean RMS error {coarse.mean():.4f} -> {fine.mean():.4f}, observed order {order:.2f}")
    assert order > 0.8, f"observed order {order:.2f}: {coarse} -> {fine}"


@pytest.mark.parametrize("spacing", [5e-5, 2.5e-5])
def test_poiseuille_profile(spacing, record_property):
    times = TIMES[:-1] + (1.0,)
    err = rms_errors("poiseuille.yaml", spacing, poiseuille_exact, 1.25e-5, times)
    report_order("poiseuille_profile", spacing, err.max(), record_property)
    assert err.max() < 0.03, err
