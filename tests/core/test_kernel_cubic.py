"""Cubic spline kernel (core/kernel_cubic.c) through its public wrappers.

W(q) = a_d (2/3 - q^2 + q^3/2) for q < 1, a_d (2 - q)^3 / 6 for 1 <= q < 2, 0 beyond;
a_d = 15 / (7 pi h^2) in 2D, 3 / (2 pi h^3) in 3D.
"""
import math

import numpy as np
import pytest

from scoursph._core import lib

HS = (1.0, 0.012, 3.7)


def a2(h):
    return 15.0 / (7.0 * math.pi * h * h)


def a3(h):
    return 3.0 / (2.0 * math.pi * h ** 3)


W = np.vectorize(lambda r, h, dim=2: lib.sph_kernel_w(float(r), float(h), int(dim)), otypes=[float])
DW = np.vectorize(lambda r, h, dim=2: lib.sph_kernel_dwdr(float(r), float(h), int(dim)), otypes=[float])


def gauss_radial(h, dim, n=8):
    """int_0^2h W(r) S_d(r) dr by Gauss-Legendre on [0, h] and [h, 2h] (exact: polynomial pieces)."""
    xg, wg = np.polynomial.legendre.leggauss(n)
    total = 0.0
    for a, b in ((0.0, h), (h, 2.0 * h)):
        r = 0.5 * (b - a) * xg + 0.5 * (b + a)
        shell = 2.0 * math.pi * r if dim == 2 else 4.0 * math.pi * r * r
        total += 0.5 * (b - a) * np.sum(wg * W(r, h, dim) * shell)
    return total


@pytest.mark.parametrize("h", HS)
def test_2d_integrates_to_one_over_the_plane(h):
    # Cartesian midpoint rule over the square [-2h, 2h]^2 that holds the support
    n = 240
    d = 4.0 * h / n
    c = -2.0 * h + (np.arange(n) + 0.5) * d
    X, Y = np.meshgrid(c, c)
    total = np.sum(W(np.hypot(X, Y), h, 2)) * d * d
    assert abs(total - 1.0) < 1e-3
    # and the radial integral, exact up to rounding for the piecewise cubic
    assert gauss_radial(h, 2) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("h", HS)
def test_3d_integrates_to_one(h):
    assert gauss_radial(h, 3) == pytest.approx(1.0, abs=1e-12)
    # Cartesian midpoint rule in a cube of side 4h
    n = 48
    d = 4.0 * h / n
    c = -2.0 * h + (np.arange(n) + 0.5) * d
    X, Y, Z = np.meshgrid(c, c, c)
    total = np.sum(W(np.sqrt(X * X + Y * Y + Z * Z), h, 3)) * d ** 3
    assert abs(total - 1.0) < 1e-3


# q, W / a_d, dW/dr * h / a_d: worked out by hand from the formula
HAND = [
    (0.0, 2.0 / 3.0, 0.0),
    (0.5, 2.0 / 3.0 - 0.25 + 0.0625, -1.0 + 0.375),   # 23/48, -5/8
    (1.0, 1.0 / 6.0, -0.5),
    (1.5, 0.125 / 6.0, -0.125),                        # 1/48, -(0.5)^2/2
    (2.0, 0.0, 0.0),
]


@pytest.mark.parametrize("h", HS)
@pytest.mark.parametrize("q, w_over_a, dw_over_a", HAND)
def test_hand_values_2d(h, q, w_over_a, dw_over_a):
    a = a2(h)
    assert lib.sph_kernel_w(q * h, h, 2) == pytest.approx(a * w_over_a, rel=1e-12, abs=0.0)
    assert lib.sph_kernel_dwdr(q * h, h, 2) == pytest.approx(a / h * dw_over_a, rel=1e-12, abs=0.0)


def test_hand_values_match_formula_fractions():
    # the same values written as the fractions of the formula (guards the table above)
    h = 1.0
    assert lib.sph_kernel_w(0.5, h, 2) == pytest.approx(a2(h) * 23.0 / 48.0, rel=1e-12)
    assert lib.sph_kernel_w(1.5, h, 2) == pytest.approx(a2(h) / 48.0, rel=1e-12)
    assert lib.sph_kernel_w(0.0, h, 3) == pytest.approx(a3(h) * 2.0 / 3.0, rel=1e-12)
    assert lib.sph_kernel_w(1.5, h, 3) == pytest.approx(a3(h) / 48.0, rel=1e-12)


@pytest.mark.parametrize("dim", (2, 3))
@pytest.mark.parametrize("h", HS)
def test_dwdr_matches_central_difference(h, dim):
    r = np.linspace(0.0, 2.0 * h, 201)[1:-1]
    e = 1e-6 * h
    fd = (W(r + e, h, dim) - W(r - e, h, dim)) / (2.0 * e)
    scale = abs(lib.sph_kernel_dwdr(h, h, dim))
    np.testing.assert_allclose(DW(r, h, dim), fd, rtol=0.0, atol=1e-7 * scale)


@pytest.mark.parametrize("dim", (2, 3))
@pytest.mark.parametrize("h", HS)
def test_compact_support(h, dim):
    for q in (2.0, 2.0 + 1e-12, 2.5, 3.0, 10.0, 1e6):
        assert lib.sph_kernel_w(q * h, h, dim) == 0.0
        assert lib.sph_kernel_dwdr(q * h, h, dim) == 0.0
    below = math.nextafter(2.0 * h, 0.0)
    assert lib.sph_kernel_w(below, h, dim) > 0.0
    assert lib.sph_kernel_dwdr(below, h, dim) < 0.0
    r = np.linspace(0.0, 2.0 * h, 101)[1:-1]
    assert np.all(W(r, h, dim) > 0.0) and np.all(np.diff(W(r, h, dim)) < 0.0)
    assert np.all(DW(r, h, dim) < 0.0)


def test_gradient_vector_is_odd():
    # grad_i W_ij = dW/dr(r_ij) x_ij / r_ij must equal -grad_j W_ji for every pair
    rng = np.random.default_rng(7)
    h = 0.012
    for _ in range(500):
        xi, xj = rng.uniform(-0.02, 0.02, 2), rng.uniform(-0.02, 0.02, 2)
        xij, xji = xi - xj, xj - xi
        rij, rji = math.hypot(*xij), math.hypot(*xji)
        gi = lib.sph_kernel_dwdr(rij, h, 2) * xij / rij
        gj = lib.sph_kernel_dwdr(rji, h, 2) * xji / rji
        assert np.array_equal(gi, -gj)
    # and the integral of grad W over the plane vanishes (odd integrand on a symmetric grid)
    n = 200
    d = 4.0 * h / n
    c = -2.0 * h + (np.arange(n) + 0.5) * d
    X, Y = np.meshgrid(c, c)
    R = np.hypot(X, Y)
    F = DW(R, h, 2) / R
    scale = abs(lib.sph_kernel_dwdr(h, h, 2)) * h * h
    assert abs(np.sum(F * X) * d * d) < 1e-9 * scale
    assert abs(np.sum(F * Y) * d * d) < 1e-9 * scale


@pytest.mark.parametrize("dim", (2, 3))
@pytest.mark.parametrize("h", HS)
def test_continuity_at_q1(h, dim):
    a = a2(h) if dim == 2 else a3(h)
    lo, hi = math.nextafter(h, 0.0), math.nextafter(h, math.inf)
    # both branches give a_d / 6 and dW/dr = -a_d / (2h) at q = 1
    for r in (lo, h, hi):
        assert lib.sph_kernel_w(r, h, dim) == pytest.approx(a / 6.0, rel=1e-12)
        assert lib.sph_kernel_dwdr(r, h, dim) == pytest.approx(-0.5 * a / h, rel=1e-12)
    # and nearby (C2 spline: a jump would show at any distance)
    for d in (1e-9, 1e-6):
        w1, w2 = lib.sph_kernel_w(h * (1 - d), h, dim), lib.sph_kernel_w(h * (1 + d), h, dim)
        g1, g2 = lib.sph_kernel_dwdr(h * (1 - d), h, dim), lib.sph_kernel_dwdr(h * (1 + d), h, dim)
        assert abs(w1 - w2) <= 3.0 * d * 0.5 * a
        assert abs(g1 - g2) <= 3.0 * d * a / h
