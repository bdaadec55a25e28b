"""Bearing capacity of a rough rigid strip footing pushed into Drucker-Prager soil
(rigid_body.c on soil_sph.c; config/validation/bearing_capacity_*.yaml).

Measurement (scoursph.measure.bearing): the footing, B = 0.07 m wide and made of no-slip dummy
particles (rough), moves down at a constant prescribed speed from resting on the surface.  Its
mean contact pressure q = F_y / B (F_y the contact force of the soil on the whole footing,
per unit depth) is sampled every 0.0025 s (cohesive) or 0.005 s (frictional), i.e. every
0.05 mm of settlement s.  "Ultimate" q_u is the mean of q over the samples with
0.1 B <= s <= 0.2 B, the plastic branch of the pressure-settlement curve.  (Prandtl's and the
N_gamma solutions are for a footing on the surface; at 0.1-0.2 B the footing has sunk in by
that much, and the soil beside and above its base adds resistance: the embedment depth effect,
e.g. Brinch Hansen's d_c = 1 + 0.4 D/B, +4 to +8 % here.  It is part of what is measured.)
"""
import functools
import math

import pytest

from scoursph.measure.bearing import CONFIG, cohesive_prandtl, measure, ultimate_pressure

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

B = 0.07


@functools.lru_cache(maxsize=None)
def cohesive(c: float, dx: float = 0.01) -> dict:
    """The cohesive case at cohesion c against Prandtl (scoursph.measure.bearing.cohesive_prandtl: q_u,
    ratio = q_u / ((2 + pi) c), error = |ratio - 1|); at dx = 0.005 m on the half domain (B/2
    on the lattice), at dx = 0.01 m on the full one."""
    return cohesive_prandtl(c, dx)


@pytest.mark.slow
@pytest.mark.parametrize("c", [10e3, 30e3, 100e3], ids=["c10kPa", "c30kPa", "c100kPa"])
def test_cohesive_bearing_capacity_matches_prandtl(c):
    """Reference: Prandtl (1920), q_u = (2 + pi) c for a strip footing on a weightless
    rigid-plastic Tresca soil (the same for a rough and a smooth footing).  With phi = 0 the
    Drucker-Prager model has alpha_phi = 0 and k_c = c: the von Mises cylinder sqrt(J2) = c,
    which in plane strain at plastic flow (deviatoric s_zz = 0) is Tresca with strength c; the
    model then has no tension cut-off (soil_drucker_prager.c), as Tresca has none.

    Scene: rho = 1800 kg/m3, E = 15 MPa, nu = 0.35 (the soil issue's material), gravity 0,
    dx = 0.01 m (B = 7 dx), h = 1.2 dx, footing at 0.02 m/s, layer 0.31 m x 0.15 m, no-slip
    base, symmetric (free-slip) sides.

    Tolerance 10 % (the soil issue's).  Two effects of opposite sign meet in the window: the
    footing sinks in (+4-8 %, see the module docstring), and at B = 7 dx the pressure mobilises
    slowly (the curve still rises through 0.1 B, more so for the softer ratio E/c = 150 at
    100 kPa).  The second one depends on the layer's elastic stiffness, so at this spacing on
    the layer's size too (config/validation/bearing_capacity_cohesive.yaml).
    """
    res = cohesive(c)
    assert not res["half"] and res["prandtl"] == pytest.approx((2 + math.pi) * c, rel=1e-15)
    assert res["ratio"] == pytest.approx(1.0, abs=0.10)


@pytest.mark.slow
@pytest.mark.parametrize("c", [10e3, 30e3, 100e3], ids=["c10kPa", "c30kPa", "c100kPa"])
def test_cohesive_bearing_capacity_converges_to_prandtl(c, record_property):
    """The soil issue asks q_u closer to Prandtl at dx = 0.005 m than at 0.01 m (show convergence).

    What converges to Prandtl's q_u is the capacity of the footing *at the surface*, which is what
    his solution describes.  The window mean above does not: a footing sunk by s is embedded by
    D = s, and on the plastic branch q rises linearly with D/B (Brinch Hansen's depth factor
    1 + 0.4 D/B), so the window mean tends to a value above Prandtl's.  The measure compared
    here is that branch extrapolated to s = 0: the intercept of the least-squares line through
    the samples at 0.1-0.2 B (scoursph.measure.bearing.surface_pressure), over (2 + pi) c.

    At dx = 0.01 m (B = 7 dx) the pressure still mobilises through 0.1 B, more slowly the
    smaller E/c, so the branch's slope is too steep and its intercept too low.  Checks: closer
    to 1 at 0.005 m than at 0.01 m, for each c; and within 3 % at 0.005 m, not closer, since the
    footing's 0.02 m/s and the soil AV add a rate-dependent part the rate-independent solution
    lacks.  The 0.01 m runs are shared with the test above.

    The observed order p = log(e_0.01 / e_0.005) / log 2 of the surface error is reported
    (printed and recorded), not held to a value: Prandtl's solution gives no order for this
    scheme, and the fine error is bounded below by the rate-dependent part just named.
    """
    coarse, fine = cohesive(c), cohesive(c, 0.005)
    e_c, e_f = coarse["surface_error"], fine["surface_error"]
    p = math.log(e_c / e_f) / math.log(0.01 / 0.005) if e_c > 0 and e_f > 0 else float("nan")
    record_property("observed_order", p)
    print(f"bearing capacity c = {c / 1e3:.0f} kPa: surface error {e_c:.4f} (dx 0.01 m) -> {e_f:.4f} (0.005 m), "
          f"observed order {p:.2f}")
    assert fine["half"] and not coarse["half"]
    assert e_f < e_c, f"observed order {p:.2f}: {coarse['surface']} -> {fine['surface']}"
    assert e_f < 0.03, f"{fine['surface']} (observed order {p:.2f})"


def n_q(phi):
    """Prandtl (1920) - Reissner (1924): N_q = e^{pi tan phi} tan^2(45 deg + phi/2)."""
    return math.exp(math.pi * math.tan(phi)) * math.tan(math.pi / 4 + phi / 2) ** 2


def n_gamma_band(phi_deg):
    """N_gamma of Hansen (1970) 1.5 (N_q - 1) tan phi, Meyerhof (1963) (N_q - 1) tan(1.4 phi)
    and Vesic (1973) 2 (N_q + 1) tan phi."""
    phi = math.radians(phi_deg)
    nq = n_q(phi)
    return dict(hansen=1.5 * (nq - 1) * math.tan(phi), meyerhof=(nq - 1) * math.tan(1.4 * phi),
                vesic=2 * (nq + 1) * math.tan(phi))


@pytest.mark.slow
def test_frictional_n_gamma_lies_in_the_classical_band():
    """Reference: q_u = gamma B N_gamma / 2 for a strip footing on cohesionless soil under its
    own weight (Terzaghi 1943), N_gamma from the classical factors for phi = 35 deg, computed
    here: Hansen 33.9, Meyerhof 37.2, Vesic 48.0 (N_q = 33.3).  They are associated-flow
    (or empirical) results for a rough footing, so the soil has psi = phi; the Drucker-Prager alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi) is the plane-strain
    fit to Mohr-Coulomb for associated flow.  With psi = 0 instead the model gives the
    non-associated collapse load, a smooth plateau well below these factors.

    Scene: config/validation/bearing_capacity_frictional.yaml: rho = 1800 kg/m3, g = 9.81, c = 0,
    E = 15 MPa, nu = 0.35, geostatic stress, K0 = 1 - sin(phi), dx = 0.01 m, B = 7 dx, footing
    at 0.01 m/s, layer 1.01 m x 0.25 m.  Measured: N_gamma = 2 q_u/(gamma B), q_u the mean over
    settlement 0.1-0.2 B (module docstring).

    Tolerance: inside [Hansen, Vesic] widened by 10 % at either end, [30.5, 52.8] (the soil
    issue's).  The window mean also holds the embedment: a footing sunk by s carries the
    surcharge gamma s of the soil beside it, gamma s N_q (Terzaghi's superposition), +6.7 to
    +13 in N_gamma over the window, which moves it toward the band's upper end; without it
    (second check) N_gamma must lie inside the band itself.  The pressure is noisy: c = 0
    surface soil beside the footing edges has no strength and is squeezed out in bursts, so
    the pressure stick-slips over the window, and its mean carries that noise.
    """
    phi = 35.0
    band = n_gamma_band(phi)
    assert band["hansen"] == pytest.approx(33.9, abs=0.05) and band["vesic"] == pytest.approx(48.0, abs=0.05)
    lo, hi = min(band.values()), max(band.values())
    res = measure(CONFIG / "bearing_capacity_frictional.yaml", sample=0.005)
    cfg = res["config"]
    gamma = cfg["materials"]["soil"]["density"] * -cfg["gravity"][1]
    n_gamma = 2 * res["q_u"] / (gamma * B)
    assert 0.9 * lo <= n_gamma <= 1.1 * hi, f"N_gamma = {n_gamma:.2f} outside [{0.9 * lo:.1f}, {1.1 * hi:.1f}]"
    # the same window without the surcharge term of the settled footing
    curve = res["curve"]
    q_surface = curve["q"] - gamma * curve["s"] * n_q(math.radians(phi))
    n_gamma_surface = 2 * ultimate_pressure(curve["s"], q_surface, B) / (gamma * B)
    assert lo <= n_gamma_surface <= hi, f"embedment-corrected N_gamma = {n_gamma_surface:.2f}"
