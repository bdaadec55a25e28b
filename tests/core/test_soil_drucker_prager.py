"""Drucker-Prager soil stress update (core/soil_drucker_prager.c) through its public wrappers.

REF: Bui, Fukagawa, Sako & Ohno (2008), Lagrangian meshfree particles method (SPH) for large
deformation and failure flows of geomaterial using elastic-plastic soil constitutive model,
Int. J. Numer. Anal. Meth. Geomech. 32:1537 (BFSO 2008): plane strain, tension positive,

    f = sqrt(J2) + alpha_phi I1 - k_c,
    alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),  k_c = 3 c / sqrt(9 + 12 tan^2 phi),
    dsigma/dt = Jaumann + 2G e + K tr(eps) I - lambda_dot [3K alpha_psi I + (G/sqrt(J2)) s],
    lambda_dot = [3 alpha_phi K tr(eps) + (G/sqrt(J2)) s:eps] / (9 alpha_phi alpha_psi K + G),

followed by tension cracking and stress scaling back.  Stress arrays are {s_xx, s_yy, s_zz,
s_xy} [Pa], strain rates {e_xx, e_yy, e_xy} [s-1], spin w_xy = (dvx/dy - dvy/dx)/2 [s-1].
"""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scoursph._core import ffi, lib

E, NU = 15e6, 0.35                     # Young's modulus [Pa], Poisson's ratio [1]
TOL = 1e-9                             # relative yield tolerance, as SOIL_DP_TOL in the C header
EPS = np.finfo(float).eps


# ---- thin wrappers ---------------------------------------------------------------------------

def _b(a):
    return ffi.from_buffer("double[]", a)


def constants(phi, c, psi=0.0, e=E, nu=NU):
    out = np.zeros(5)
    assert lib.sph_soil_dp_constants(e, nu, phi, c, psi, _b(out)) == lib.SPH_OK
    return dict(zip(("K", "G", "alpha_phi", "k_c", "alpha_psi"), out))


def yield_f(sig, phi, c, psi=0.0):
    return lib.sph_soil_dp_yield(E, NU, phi, c, psi, _b(np.asarray(sig, dtype=float)))


def rate(sig, d, spin, phi, c, psi=0.0):
    out, lam = np.zeros(4), ffi.new("double *")
    sig, d = np.asarray(sig, dtype=float), np.asarray(d, dtype=float)
    assert lib.sph_soil_dp_rate(E, NU, phi, c, psi, _b(sig), _b(d), spin, _b(out), lam) == lib.SPH_OK
    return out, lam[0]


def update(sig, d, spin, dt, phi, c, psi=0.0):
    s = np.array(sig, dtype=float)
    d = np.asarray(d, dtype=float)
    assert lib.sph_soil_dp_update(E, NU, phi, c, psi, _b(s), _b(d), spin, dt) == lib.SPH_OK
    return s


def do_return(sig, phi, c):
    s, applied = np.array(sig, dtype=float), ffi.new("int *")
    assert lib.sph_soil_dp_return(E, NU, phi, c, 0.0, _b(s), applied) == lib.SPH_OK
    return s, applied[0]


def crack(sig, phi, c):
    s, applied = np.array(sig, dtype=float), ffi.new("int *")
    assert lib.sph_soil_dp_tension_crack(E, NU, phi, c, 0.0, _b(s), applied) == lib.SPH_OK
    return s, applied[0]


def invariants(sig):
    """I1 and sqrt(J2) of {s_xx, s_yy, s_zz, s_xy}, J2 = s:s/2 with s_xy counted twice."""
    i1 = sig[0] + sig[1] + sig[2]
    dev = np.array([sig[0], sig[1], sig[2]]) - i1 / 3.0
    return i1, math.sqrt(0.5 * float(dev @ dev) + sig[3] ** 2)


def scale(sig, phi, c):
    """max(k_c, |I1|, 1 Pa): the scale of the relative yield tolerance."""
    return max(constants(phi, c)["k_c"], abs(invariants(sig)[0]), 1.0)


def on_surface(phi, c, p, direction, psi=0.0):
    """Stress with mean -p [Pa] and deviator along `direction`, scaled onto f = 0."""
    k = constants(phi, c, psi)
    d = np.array(direction, dtype=float)
    d[:3] -= d[:3].sum() / 3.0
    q_dir = invariants(d)[1]
    sig = d * (k["k_c"] + 3.0 * k["alpha_phi"] * p) / q_dir
    sig[:3] -= p
    return sig


stress_component = st.floats(-1e6, 1e6, allow_nan=False)
stress_state = st.tuples(stress_component, stress_component, stress_component, stress_component)
friction = st.floats(5.0, 45.0)
cohesion = st.floats(0.0, 1e5)


# ---- constants ----------------------------------------------------------------------------

def test_derived_constants_by_hand():
    """BFSO 2008 constants for E = 15 MPa, nu = 0.35, phi = 30 deg, c = 50 kPa, worked by hand:
    K = 15e6 / (3 * 0.3) = 16.6667 MPa, G = 15e6 / 2.7 = 5.5556 MPa; tan 30 = 1/sqrt(3), so
    9 + 12 tan^2 = 13, alpha_phi = (1/sqrt 3)/sqrt 13 = 1/sqrt 39 = 0.160128, k_c = 150e3/sqrt 13
    = 41602.5 Pa.  With psi = phi, alpha_psi = alpha_phi; with phi = 0, k_c = c.
    Tolerance 1e-13 relative: closed forms, only round-off separates them."""
    k = constants(30.0, 50e3)
    assert k["K"] == pytest.approx(16666666.666666667, rel=1e-13)
    assert k["G"] == pytest.approx(5555555.555555556, rel=1e-13)
    assert k["alpha_phi"] == pytest.approx(1.0 / math.sqrt(39.0), rel=1e-13)
    assert k["alpha_phi"] == pytest.approx(0.16012815380508713, rel=1e-13)
    assert k["k_c"] == pytest.approx(150e3 / math.sqrt(13.0), rel=1e-13)
    assert k["k_c"] == pytest.approx(41602.51471689219, rel=1e-13)
    assert k["alpha_psi"] == 0.0
    assert constants(30.0, 50e3, psi=30.0)["alpha_psi"] == pytest.approx(k["alpha_phi"], rel=1e-13)
    k0 = constants(0.0, 50e3)
    assert k0["alpha_phi"] == 0.0 and k0["k_c"] == pytest.approx(50e3, rel=1e-15)


@pytest.mark.parametrize("e, nu, phi, c, psi", [
    (0.0, 0.3, 30, 0, 0), (-1e6, 0.3, 30, 0, 0), (math.inf, 0.3, 30, 0, 0), (math.nan, 0.3, 30, 0, 0),
    (1e7, 0.0, 30, 0, 0), (1e7, 0.5, 30, 0, 0), (1e7, -0.1, 30, 0, 0),
    (1e7, 0.3, -1, 0, 0), (1e7, 0.3, 90, 0, 0), (1e7, 0.3, math.nan, 0, 0),
    (1e7, 0.3, 30, -1.0, 0), (1e7, 0.3, 30, math.inf, 0),
    (1e7, 0.3, 30, 0, -1), (1e7, 0.3, 30, 0, 31), (1e7, 0.3, 0, 0, 1),
])
def test_invalid_parameters_are_rejected(e, nu, phi, c, psi):
    """Ranges of the header: E > 0 finite, nu in (0, 0.5), phi in [0, 90) deg, c >= 0, psi in [0, phi]."""
    out = np.zeros(5)
    sig = np.array([-1e5, -1e5, -1e5, 0.0])
    d = np.zeros(3)
    assert lib.sph_soil_dp_constants(e, nu, phi, c, psi, _b(out)) == lib.SPH_EINVAL
    assert lib.sph_soil_dp_update(e, nu, phi, c, psi, _b(sig), _b(d), 0.0, 1e-3) == lib.SPH_EINVAL
    assert lib.sph_soil_dp_return(e, nu, phi, c, psi, _b(sig), ffi.NULL) == lib.SPH_EINVAL
    assert math.isnan(lib.sph_soil_dp_yield(e, nu, phi, c, psi, _b(sig)))
    assert list(sig) == [-1e5, -1e5, -1e5, 0.0]


def test_bad_step_and_null_arrays_are_rejected():
    sig, d = np.zeros(4), np.zeros(3)
    assert lib.sph_soil_dp_update(E, NU, 30, 1e4, 0, _b(sig), _b(d), 0.0, -1e-3) == lib.SPH_EINVAL
    assert lib.sph_soil_dp_update(E, NU, 30, 1e4, 0, _b(sig), _b(d), 0.0, math.nan) == lib.SPH_EINVAL
    assert lib.sph_soil_dp_update(E, NU, 30, 1e4, 0, ffi.NULL, _b(d), 0.0, 1e-3) == lib.SPH_EINVAL
    assert lib.sph_soil_dp_constants(E, NU, 30, 1e4, 0, ffi.NULL) == lib.SPH_EINVAL
    assert math.isnan(lib.sph_soil_max_shear_strain(ffi.NULL))


# ---- elastic response -----------------------------------------------------------------------

def test_elastic_pure_shear_step():
    """From zero stress (inside the surface since c > 0), a pure shear rate gives
    ds_xy = 2 G e_xy dt and no normal stress (Hooke's law, BFSO 2008 with lambda_dot = 0).
    Tolerance: a few ulps (1e-14 relative), the C code evaluates the same product."""
    exy, dt = 1e-2, 1e-3
    k = constants(30.0, 50e3)
    sig = update([0.0, 0.0, 0.0, 0.0], [0.0, 0.0, exy], 0.0, dt, 30.0, 50e3)
    assert sig[3] == pytest.approx(2.0 * k["G"] * exy * dt, rel=1e-14)
    assert sig[3] == pytest.approx(111.11111111111111, rel=1e-14)   # 2 * 5.5556e6 * 1e-5
    assert list(sig[:3]) == [0.0, 0.0, 0.0]


def test_elastic_oedometric_step_by_hand():
    """Constrained compression e_xx dt = -1e-4, e_yy = e_zz = 0 from p = 100 kPa: by hand
    ds_xx = (K + 4G/3) e dt = 24.0741 MPa * -1e-4 = -2407.407 Pa and ds_yy = ds_zz = Lame
    lambda e dt = (K - 2G/3) e dt = 12.963 MPa * -1e-4 = -1296.296 Pa (s_zz is loaded too:
    plane strain).  Tolerance 1e-12 relative: round-off of one step."""
    sig = update([-1e5, -1e5, -1e5, 0.0], [-1e-2, 0.0, 0.0], 0.0, 1e-2, 30.0, 0.0)
    ds = sig - np.array([-1e5, -1e5, -1e5, 0.0])
    assert ds[0] == pytest.approx(-2407.4074074074074, rel=1e-12)
    assert ds[1] == pytest.approx(-1296.2962962962963, rel=1e-12)
    assert ds[2] == pytest.approx(-1296.2962962962963, rel=1e-12)
    assert ds[3] == 0.0


@pytest.mark.parametrize("d", [(1e-3, 1e-3, 0.0), (-2e-3, 5e-4, 0.0), (-1e-3, -3e-3, 4e-4),
                               (3e-3, 0.0, -1e-3)])
def test_elastic_volumetric_step(d):
    """Inside the surface, ds = [K tr(eps) delta + 2G e] dt per component, e = eps - tr/3 I
    with e_zz = -tr/3 (3D deviator of the plane-strain rate): BFSO 2008 with lambda_dot = 0.
    The start (p = 300 kPa, c = 100 kPa) is far inside for these 1e-6 strain increments.
    Tolerance: 1e-12 relative to the increment (round-off of sigma + dt rate at 3e5 Pa is
    ~1e-10 Pa, the increments are ~10 Pa); 1e-11 relative on dI1 = 3 K tr dt (three of them)."""
    k = constants(30.0, 1e5)
    s0 = np.array([-3e5, -3e5, -3e5, 0.0])
    dt = 1e-3
    exx, eyy, exy = d
    tr = exx + eyy
    want = np.array([
        k["K"] * tr + 2 * k["G"] * (exx - tr / 3),
        k["K"] * tr + 2 * k["G"] * (eyy - tr / 3),
        k["K"] * tr + 2 * k["G"] * (-tr / 3),
        2 * k["G"] * exy,
    ]) * dt
    assert yield_f(s0, 30.0, 1e5) < 0
    ds = update(s0, d, 0.0, dt, 30.0, 1e5) - s0
    np.testing.assert_allclose(ds, want, rtol=0, atol=1e-12 * np.abs(want).max() + 1e-9)
    assert ds[:3].sum() == pytest.approx(3 * k["K"] * tr * dt, rel=1e-11)   # dI1 = 3 K tr dt


# ---- Jaumann rotation -------------------------------------------------------------------------

def test_jaumann_single_step_by_hand():
    """Pure spin w_xy = 0.1 s-1, no strain rate, dt = 1e-3 on {-100, -300, -150, 50} kPa (far
    inside: c = 1 MPa).  Jaumann terms of BFSO 2008 in 2D: ds_xx = 2 s_xy w dt = +10 Pa,
    ds_yy = -10 Pa, ds_zz = 0, ds_xy = w (s_yy - s_xx) dt = -20 Pa.  I1 is unchanged and J2
    changes only at second order: the Euler step grows the in-plane deviator (a, s_xy),
    a = (s_xx - s_yy)/2, by exactly 4 w^2 dt^2 (a^2 + s_xy^2) = 500 Pa^2 (of J2 = 1.33e10 Pa^2).
    Tolerances: 1e-9 Pa on the increments (round-off at 3e5 Pa is 6e-11 Pa); 1e-6 relative on
    the 500 Pa^2 (round-off of J2 ~ 1e10 * 1e-16 = 1e-6 Pa^2)."""
    s0 = np.array([-100e3, -300e3, -150e3, 50e3])
    assert yield_f(s0, 30.0, 1e6) < 0
    s1 = update(s0, [0.0, 0.0, 0.0], 0.1, 1e-3, 30.0, 1e6)
    np.testing.assert_allclose(s1 - s0, [10.0, -10.0, 0.0, -20.0], rtol=0, atol=1e-9)
    i10, q0 = invariants(s0)
    i11, q1 = invariants(s1)
    assert i11 == i10
    a = (s0[0] - s0[1]) / 2
    dj2 = (q1 - q0) * (q1 + q0)
    assert dj2 == pytest.approx(4 * 0.1 ** 2 * 1e-6 * (a * a + s0[3] ** 2), rel=1e-6)
    assert dj2 == pytest.approx(500.0, rel=1e-6)


def test_jaumann_integrates_to_a_rigid_rotation():
    """Many small pure-spin steps rotate the stress as a rigid body: a velocity field with
    w_xy = -Omega is a counter-clockwise rotation at rate Omega, and the stress becomes
    R(Omega t) sigma_0 R^T, s_zz unchanged.  Forward Euler on this rotation (angular rate
    2 Omega for the deviator) has relative error ~ (2 Omega)^2 t dt / 2 = 1e-4 here
    (Omega = 1 s-1, t = 0.5 s, dt = 1e-4 s), so the tolerance is 2e-4 of |sigma_0|; I1 is
    kept to round-off (each step adds +x and -x)."""
    s = np.array([-100e3, -300e3, -150e3, 50e3])
    s0 = s.copy()
    omega, dt, n = 1.0, 1e-4, 5000
    for _ in range(n):
        s = update(s, [0.0, 0.0, 0.0], -omega, dt, 30.0, 1e6)
    th = omega * dt * n
    r = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    m = r @ np.array([[s0[0], s0[3]], [s0[3], s0[1]]]) @ r.T
    want = np.array([m[0, 0], m[1, 1], s0[2], m[0, 1]])
    np.testing.assert_allclose(s, want, rtol=0, atol=2e-4 * np.abs(s0).max())
    assert invariants(s)[0] == pytest.approx(invariants(s0)[0], rel=1e-12)
    assert s[2] == s0[2]


# ---- return corrections -------------------------------------------------------------------

@settings(max_examples=400, deadline=None)
@given(stress_state, friction, cohesion)
def test_return_lands_on_or_inside_the_surface(sig, phi, c):
    """After the two BFSO 2008 corrections f <= 1e-9 max(k_c, |I1|, 1 Pa): scaling puts
    sqrt(J2) = k_c - alpha_phi I1 up to round-off (~1e-16 relative), and the apex I1 = k_c/alpha
    up to the round-off of summing stresses of 1e6 Pa (~1e-10 Pa, below the 1e-9 Pa floor).
    Without cracking, scaling keeps I1 to round-off: 1e-14 (~45 ulps) of sum |s_aa|."""
    s0 = np.array(sig)
    s1, applied = do_return(s0, phi, c)
    assert yield_f(s1, phi, c) <= TOL * scale(s1, phi, c)
    if not applied & lib.SPH_SOIL_DP_CRACKED:
        assert abs(invariants(s1)[0] - invariants(s0)[0]) <= 1e-14 * (np.abs(s0[:3]).sum() + 1.0)
    if applied & lib.SPH_SOIL_DP_SCALED:
        assert yield_f(s1, phi, c) >= -TOL * scale(s1, phi, c)   # on, not inside
    if applied == 0:
        assert s1.tobytes() == s0.tobytes()


@settings(max_examples=200, deadline=None)
@given(stress_state, friction, cohesion, st.floats(0.0, 0.999999))
def test_states_inside_are_returned_unchanged(sig, phi, c, u):
    """A state with f < 0 is left bit for bit as it was (neither correction applies).  The
    state is a random one with its deviator scaled to a fraction u of the distance to the
    surface, at a compressive mean stress (so that an inside exists)."""
    s = np.array(sig)
    p = abs(s[:3].sum()) / 3.0 + 1.0
    k = constants(phi, c)
    s[:3] -= s[:3].sum() / 3.0
    q = invariants(s)[1]
    if q > 0:
        s *= u * (k["k_c"] + 3 * k["alpha_phi"] * p) / q
    s[:3] -= p
    f = yield_f(s, phi, c)
    if f < 0:
        s1, applied = do_return(s, phi, c)
        assert applied == 0
        assert s1.tobytes() == s.tobytes()


@settings(max_examples=300, deadline=None)
@given(stress_state, friction, cohesion)
def test_tension_cracking_alone(sig, phi, c):
    """Cracking (BFSO 2008) shifts the normal stresses equally to I1 = k_c/alpha_phi when
    -alpha_phi I1 + k_c < 0 and leaves s_xy bit for bit; it leaves the state alone otherwise.
    Tolerance on the new I1: 1e-14 of sum |s_aa| + k_c/alpha (round-off of the shift)."""
    s0 = np.array(sig)
    k = constants(phi, c)
    apex = k["k_c"] / k["alpha_phi"]
    s1, applied = crack(s0, phi, c)
    assert s1[3] == s0[3]
    if -k["alpha_phi"] * invariants(s0)[0] + k["k_c"] < 0:
        assert applied == 1
        assert invariants(s1)[0] == pytest.approx(apex, abs=1e-14 * (np.abs(s0[:3]).sum() + apex) + 1e-12)
        d0, d1 = s0[:3] - s0[:3].mean(), s1[:3] - s1[:3].mean()
        np.testing.assert_allclose(d1, d0, rtol=0, atol=1e-14 * np.abs(s0[:3]).sum() + 1e-12)
    else:
        assert applied == 0 and s1.tobytes() == s0.tobytes()


def test_hydrostatic_tension_maps_to_the_apex():
    """Hydrostatic tension 100 kPa, phi = 30 deg, c = 50 kPa: beyond the apex
    I1 = k_c/alpha_phi = 3 c / tan(phi) = 259.808 kPa, so cracking brings each normal stress
    to c cot(phi) = 50e3 sqrt(3) = 86602.54 Pa; J2 = 0, so scaling does nothing.  With shear
    added, cracking keeps s_xy, then scaling (r = 0 at the apex) removes it.
    Tolerance 1e-12 relative: round-off."""
    s1, applied = do_return([1e5, 1e5, 1e5, 0.0], 30.0, 50e3)
    assert applied == lib.SPH_SOIL_DP_CRACKED
    np.testing.assert_allclose(s1, [50e3 * math.sqrt(3)] * 3 + [0.0], rtol=1e-12, atol=1e-9)
    s2, applied = crack([1e5, 2e5, 1e5, 3e4], 30.0, 50e3)
    assert applied == 1 and s2[3] == 3e4
    assert invariants(s2)[0] == pytest.approx(150e3 * math.sqrt(3), rel=1e-12)
    s3, applied = do_return([1e5, 2e5, 1e5, 3e4], 30.0, 50e3)
    assert applied == lib.SPH_SOIL_DP_CRACKED | lib.SPH_SOIL_DP_SCALED
    np.testing.assert_allclose(s3, [50e3 * math.sqrt(3)] * 3 + [0.0], rtol=1e-12, atol=1e-9)
    # cohesionless: no tension at all, the apex is the stress-free state
    s4, _ = do_return([1e5, 1e5, 1e5, 0.0], 30.0, 0.0)
    np.testing.assert_allclose(s4, 0.0, atol=1e-10)


def test_phi_zero_has_no_tension_cutoff():
    """phi = 0 (alpha_phi = 0): the surface sqrt(J2) = c is a cylinder with no apex, so
    tension cracking is not applied (documented in the header) and only scaling acts; a
    hydrostatic tension of 1 GPa stays, a deviator beyond c is scaled to sqrt(J2) = c."""
    s, applied = do_return([1e9, 1e9, 1e9, 0.0], 0.0, 1e4)
    assert applied == 0 and list(s) == [1e9, 1e9, 1e9, 0.0]
    s, applied = do_return([2e5, 0.0, 1e5, 5e4], 0.0, 1e4)
    assert applied == lib.SPH_SOIL_DP_SCALED
    i1, q = invariants(s)
    assert q == pytest.approx(1e4, rel=1e-12) and i1 == pytest.approx(3e5, rel=1e-15)


# ---- plastic flow ---------------------------------------------------------------------------

DIRS = [(0.0, 0.0, 0.0, 1.0), (1.0, -1.0, 0.0, 0.5), (0.3, -0.7, 0.2, -0.4), (-1.0, 0.5, 0.5, 0.0)]


@pytest.mark.parametrize("direction", DIRS)
@pytest.mark.parametrize("phi, c, psi", [(30.0, 50e3, 0.0), (20.0, 0.0, 0.0), (40.0, 1e4, 15.0)])
def test_plastic_rate_is_consistent(direction, phi, c, psi):
    """On the surface, the BFSO 2008 rate satisfies the consistency condition
    df/dt = s:dsigma/(2 sqrt J2) + alpha_phi tr(dsigma) = 0 (with s, not s-dot, in the
    numerator of lambda_dot; the Jaumann terms drop out of it exactly).  Its volumetric part
    is 3K tr(eps) - 9 K alpha_psi lambda_dot.  Strain rate: loading shear + compression, spin
    0.3 s-1.  Tolerance 1e-10 of the elastic rate scale G |eps|: round-off only."""
    k = constants(phi, c, psi)
    sig = on_surface(phi, c, 2e5, direction, psi)
    assert rate(sig, [0, 0, 0], 0.0, phi, c, psi)[1] == 0.0   # at rest: nothing flows
    dev = sig.copy()
    dev[:3] -= sig[:3].sum() / 3
    # strain rate along the deviator (loading) plus a small compression
    d = np.array([dev[0], dev[1], dev[3]]) / invariants(dev)[1] * 1e-3 + np.array([-1e-4, -1e-4, 0.0])
    ds, lam = rate(sig, d, 0.3, phi, c, psi)
    assert lam > 0
    q = invariants(sig)[1]
    df = (dev[:3] @ ds[:3] + 2 * dev[3] * ds[3]) / (2 * q) + k["alpha_phi"] * ds[:3].sum()
    assert abs(df) <= 1e-10 * k["G"] * np.abs(d).max()
    tr = d[0] + d[1]
    assert ds[:3].sum() == pytest.approx(3 * k["K"] * tr - 9 * k["K"] * k["alpha_psi"] * lam, rel=1e-10)


@pytest.mark.parametrize("direction", DIRS)
def test_plastic_step_stays_on_the_surface_and_keeps_i1(direction):
    """A loading, deviatoric-only strain rate (e_xx = -e_yy, e_xy) on a state exactly on the
    surface (phi = 30 deg, c = 50 kPa, p = 200 kPa, psi = 0): after soil_dp_update the state
    is on the surface within 1e-9 relative (the return removes the O(dt^2) drift of the
    explicit step), and I1 is unchanged: the elastic volumetric rate is 0 and the plastic rate
    with psi = 0 is deviatoric.  Tolerance on I1: 1e-14 relative (round-off of 100 steps at
    6e5 Pa).  Unloading (reversed rate) is elastic: lambda_dot = 0 and f falls below 0."""
    phi, c = 30.0, 50e3
    k = constants(phi, c)
    sig = on_surface(phi, c, 2e5, direction)
    i1_0 = invariants(sig)[0]
    dev = sig.copy()
    dev[:3] -= i1_0 / 3
    n = np.array([dev[0] - dev[1], dev[1] - dev[0], 2 * dev[3]])   # deviatoric in-plane, s:d > 0
    d = n / np.abs(n).max() * 1e-2 + np.array([0.0, 0.0, 1e-3])
    assert rate(sig, d, 0.0, phi, c)[1] > 0
    s = sig
    for _ in range(100):
        s = update(s, d, 5e-3, 1e-3, phi, c)
        assert abs(yield_f(s, phi, c)) <= TOL * scale(s, phi, c)
        assert invariants(s)[0] == pytest.approx(i1_0, rel=1e-14)
    # elastic trial of one step would have gone outside: the plastic part did act
    trial = sig + 1e-3 * np.array([2 * k["G"] * d[0], 2 * k["G"] * d[1], 0.0, 2 * k["G"] * d[2]])
    assert yield_f(trial, phi, c) > 1e-6 * scale(sig, phi, c)
    ds, lam = rate(sig, -d, 0.0, phi, c)
    assert lam == 0.0
    assert yield_f(sig + 1e-3 * ds, phi, c) < 0


def test_apex_is_elastic():
    """At the apex (J2 = 0, on the surface) the flow direction s/sqrt(J2) is undefined; the
    rate is then elastic (lambda_dot = 0, header) and the return brings the state back:
    compression from the apex goes inside, tension is cut off back to the apex."""
    k = constants(30.0, 50e3)
    apex = np.array([k["k_c"] / k["alpha_phi"] / 3] * 3 + [0.0])
    _, lam = rate(apex, [1e-3, 0.0, 2e-3], 0.0, 30.0, 50e3)
    assert lam == 0.0
    s = update(apex, [-1e-3, -1e-3, 0.0], 0.0, 1e-3, 30.0, 50e3)
    assert yield_f(s, 30.0, 50e3) < 0
    s = update(apex, [1e-3, 1e-3, 1e-4], 0.0, 1e-3, 30.0, 50e3)
    np.testing.assert_allclose(s, apex, rtol=1e-12, atol=1e-9)
    # a round-off deviator (sqrt(J2) = 1e-7 Pa < tol = 1e-9 I1) does not define a flow direction
    near = apex + np.array([0.0, 0.0, 0.0, 1e-7])
    assert 0 < yield_f(near, 30.0, 50e3) <= TOL * scale(near, 30.0, 50e3)
    assert rate(near, [0.0, 0.0, 1e-3], 0.0, 30.0, 50e3)[1] == 0.0
    near[3] = 1e-3                      # 1e-3 Pa > tol = 2.6e-4 Pa is a direction: it flows
    assert rate(near, [0.0, 0.0, 1e-3], 0.0, 30.0, 50e3)[1] > 0.0


# ---- simple shear at a material point --------------------------------------------------------

def simple_shear(p0, c, phi=30.0, psi=0.0, gamma_factor=3.0, steps_per_yield=200):
    """Integrate soil_dp_update for simple shear vx = gamma_dot y (e_xy = w_xy = gamma_dot/2)
    from sigma = -p0 I to gamma = gamma_factor * gamma_y, gamma_y = (k_c + 3 alpha p0)/G the
    elastic estimate of the yield strain.  Returns the path: shear strain, stress [n, 4]."""
    k = constants(phi, c, psi)
    gamma_y = (k["k_c"] + 3 * k["alpha_phi"] * p0) / k["G"]
    gdot = 1.0
    dt = gamma_y / steps_per_yield / gdot
    n = int(round(gamma_factor * steps_per_yield))
    s = np.array([-p0, -p0, -p0, 0.0])
    d = np.array([0.0, 0.0, gdot / 2])
    sd, dd = _b(s), _b(d)
    path = np.empty((n + 1, 4))
    path[0] = s
    for i in range(n):
        assert lib.sph_soil_dp_update(E, NU, phi, c, psi, sd, dd, gdot / 2, dt) == lib.SPH_OK
        path[i + 1] = s
    return gdot * dt * np.arange(n + 1), path, gamma_y


CASES = [(p0, c) for c in (0.0, 50e3, 100e3) for p0 in (5.3e3, 318e3, 530e3)]


@pytest.mark.parametrize("p0, c", CASES)
def test_simple_shear_path_reaches_the_yield_line(p0, c):
    """Material-point version of the simple-shear validation (BFSO 2008 model, E = 15 MPa,
    nu = 0.35, phi = 30 deg): the shear stress first grows elastically, s_xy = G gamma (to
    1 % while gamma < 0.9 gamma_y: the spin adds a second-order normal-stress difference),
    yields at sqrt(J2) = k_c - alpha_phi I1 and stays there: the final state is on the line
    within 2 % (it is in fact within round-off, the return scales onto it).  With tr(eps) = 0
    and psi = 0, I1 stays -3 p0 (1e-12 relative)."""
    k = constants(30.0, c)
    gamma, path, gamma_y = simple_shear(p0, c)
    elastic = gamma < 0.9 * gamma_y
    np.testing.assert_allclose(path[elastic, 3], k["G"] * gamma[elastic], rtol=1e-2)
    i1, q = invariants(path[-1])
    line = k["k_c"] - k["alpha_phi"] * i1
    assert q == pytest.approx(line, rel=0.02)
    assert i1 == pytest.approx(-3 * p0, rel=1e-12)
    qs = np.array([invariants(s)[1] for s in path])
    onset = gamma[np.argmax(qs >= line * (1 - 1e-9))]
    assert onset == pytest.approx(gamma_y, rel=0.02)


def test_simple_shear_fit_recovers_the_drucker_prager_line():
    """Least squares of sqrt(J2) = k_c(c) - alpha_phi I1 over the nine final states (three p0
    per cohesion, one alpha for all) recovers alpha_phi = 1/sqrt(39) and k_c = 3c/sqrt(13)
    within 2 % (for c = 0: |k_c| within 2 % of the smallest yield strength of that group), as
    the simple-shear validation reads the D-P line off the stress paths."""
    rows, rhs = [], []
    for p0, c in CASES:
        _, path, _ = simple_shear(p0, c, steps_per_yield=50)
        i1, q = invariants(path[-1])
        onehot = [1.0 if c == cc else 0.0 for cc in (0.0, 50e3, 100e3)]
        rows.append([-i1] + onehot)
        rhs.append(q)
    sol, *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    assert sol[0] == pytest.approx(1.0 / math.sqrt(39.0), rel=0.02)
    assert sol[2] == pytest.approx(3 * 50e3 / math.sqrt(13.0), rel=0.02)
    assert sol[3] == pytest.approx(3 * 100e3 / math.sqrt(13.0), rel=0.02)
    q_min_c0 = min(q for (p0, c), q in zip(CASES, rhs) if c == 0.0)
    assert abs(sol[1]) <= 0.02 * q_min_c0


def test_dilatant_simple_shear_climbs_the_yield_line():
    """With psi = 10 deg and no volume change allowed (simple shear), plastic dilatancy raises
    the mean pressure: dI1/dt = -9 K alpha_psi lambda_dot < 0 (BFSO 2008), so the state climbs
    the yield line; every plastic state lies on it within 1e-9 relative, and a straight-line fit
    through the path recovers alpha_phi and k_c within 2 % (c = 50 kPa, p0 = 318 kPa)."""
    k = constants(30.0, 50e3, 10.0)
    _, path, _ = simple_shear(318e3, 50e3, psi=10.0, gamma_factor=6.0)
    inv = np.array([invariants(s) for s in path])
    plastic = inv[:, 0] < -3 * 318e3 * (1 + 1e-9)
    assert plastic.sum() > 100
    assert np.all(np.diff(inv[plastic, 0]) < 0)
    f = inv[plastic, 1] + k["alpha_phi"] * inv[plastic, 0] - k["k_c"]
    assert np.all(np.abs(f) <= TOL * np.maximum(np.abs(inv[plastic, 0]), k["k_c"]))
    slope, intercept = np.polyfit(inv[plastic, 0], inv[plastic, 1], 1)
    assert -slope == pytest.approx(k["alpha_phi"], rel=0.02)
    assert intercept == pytest.approx(k["k_c"], rel=0.02)


# ---- maximum shear strain -------------------------------------------------------------------

def test_max_shear_strain_by_hand():
    """gamma_max = sqrt((e_xx - e_yy)^2 + (2 e_xy)^2): pure shear e_xy = 0.01 gives 0.02; the
    same pure shear along the principal axes (e_xx = -e_yy = 0.01) also 0.02; uniaxial
    e_xx = 0.01 gives 0.01; (0.03, -0.01, 0.015) gives sqrt(0.04^2 + 0.03^2) = 0.05."""
    g = lambda e: lib.sph_soil_max_shear_strain(_b(np.array(e, dtype=float)))  # noqa: E731
    assert g([0.0, 0.0, 0.01]) == pytest.approx(0.02, rel=1e-15)
    assert g([0.01, -0.01, 0.0]) == pytest.approx(0.02, rel=1e-15)
    assert g([0.01, 0.0, 0.0]) == pytest.approx(0.01, rel=1e-15)
    assert g([0.03, -0.01, 0.015]) == pytest.approx(0.05, rel=1e-15)
    assert g([0.0, 0.0, 0.0]) == 0.0
