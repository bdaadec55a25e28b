"""Tait equation of state (core/eos_tait.c): p = B [(rho/rho0)^gamma - 1], B = rho0 c0^2 / gamma."""
import numpy as np
import pytest

from scoursph._core import lib

P = lib.sph_eos_tait_pressure
RHO = lib.sph_eos_tait_density

# (rho, rho0, c0, gamma, p) with p worked out by hand
HAND = [
    (1000.0, 1000.0, 20.0, 7.0, 0.0),                       # reference density: no pressure
    (1100.0, 1000.0, 10.0, 7.0, 1e5 / 7.0 * 0.9487171),    # 1.1^7 = 1.9487171, B = 1e5/7
    (900.0, 1000.0, 10.0, 7.0, -1e5 / 7.0 * 0.5217031),    # 0.9^7 = 0.4782969 (tension)
    (1010.0, 1000.0, 20.0, 7.0, 4e5 / 7.0 * 0.0721353521),  # 1.01^7 = 1.0721353521..., B = 4e5/7
    (1100.0, 1000.0, 10.0, 2.0, 10500.0),                   # B = 5e4, 1.21 - 1 = 0.21 (pow branch)
    (1001.0, 1000.0, 10.0, 1.0, 100.0),                     # gamma = 1: p = c0^2 (rho - rho0)
    (1.2, 1.0, 3.0, 1.4, 9.0 / 1.4 * (1.2 ** 1.4 - 1.0)),  # non-integer exponent
]


@pytest.mark.parametrize("rho, rho0, c0, gamma, p", HAND)
def test_hand_values(rho, rho0, c0, gamma, p):
    assert P(rho, rho0, c0, gamma) == pytest.approx(p, rel=1e-9, abs=1e-9)


def test_b_is_rho0_c0_squared_over_gamma():
    # dp/drho at rho0 is c0^2 for any gamma (B gamma / rho0 = c0^2)
    for gamma in (1.0, 2.0, 7.0):
        e = 1e-4
        dp = (P(1000.0 + e, 1000.0, 15.0, gamma) - P(1000.0 - e, 1000.0, 15.0, gamma)) / (2 * e)
        assert dp == pytest.approx(225.0, rel=1e-7)
    # the limit of large compression grows as B (rho/rho0)^gamma
    assert P(2000.0, 1000.0, 10.0, 7.0) == pytest.approx(1e5 / 7.0 * 127.0, rel=1e-12)


@pytest.mark.parametrize("gamma", (1.0, 2.0, 7.0))
def test_inverse_round_trips(gamma):
    rho0, c0 = 1000.0, 20.0
    for rho in np.linspace(0.9 * rho0, 1.1 * rho0, 41):
        assert RHO(P(rho, rho0, c0, gamma), rho0, c0, gamma) == pytest.approx(rho, rel=1e-12)
    b = rho0 * c0 * c0 / gamma
    for p in np.linspace(-0.5 * b, 2.0 * b, 41):
        assert P(RHO(p, rho0, c0, gamma), rho0, c0, gamma) == pytest.approx(p, rel=1e-10, abs=1e-9 * b)
    assert RHO(0.0, rho0, c0, gamma) == rho0
