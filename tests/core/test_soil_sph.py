"""Soil pair terms (core/soil_sph.c) on two particles, checked against values worked out by
hand from the equations in the file header: the symmetric stress term of the momentum
equation, the Gray, Monaghan & Swift (2001) artificial stress, the Monaghan artificial
viscosity with the P-wave speed, the continuity density rate, and a no-slip dummy wall
particle (stress of the soil particle, velocity extrapolated with beta = min(1.5, 1 + d_B/d_A)).

Two soil particles i = (x0, y0), j = (x0 + r, y0), r = 0.9 dx, both of density rho and mass
m = rho dx^2, open sides, no gravity.  The rates are those of sph_prepare's initial
evaluation.  grad_i W_ij = W'(r) (x_i - x_j)/r = (-W'(r), 0), W' < 0.
"""
import math

import pytest

from scoursph._core import ffi, lib

DX, H, RHO = 0.01, 0.012, 1800.0
E, NU = 15e6, 0.3
X0, Y0 = 0.05, 0.05
R = 0.9 * DX
M = RHO * DX * DX


def pair_sim(*, sxx=0.0, vj=(0.0, 0.0), as_eps=0.0, alpha=0.0, beta=0.0):
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h = DX, H
    p.domain_hi[0] = p.domain_hi[1] = 0.1
    p.soil, p.soil_E, p.soil_nu, p.soil_phi, p.soil_c, p.soil_rho = 1, E, NU, 30.0, 1e9, RHO
    p.soil_av_alpha, p.soil_av_beta, p.soil_as_eps, p.soil_as_n = alpha, beta, as_eps, 2.55
    assert lib.sph_configure(sim, p) == 0, ffi.string(lib.sph_errmsg(sim))
    assert lib.sph_alloc_particles(sim, 2, 0) == 0
    f = {k: lib.sph_field_f64(sim, k.encode()) for k in ("x", "y", "vx", "vy", "rho", "mass", "sxx")}
    typ = lib.sph_field_i32(sim, b"type")
    for k, (x, v) in enumerate([(X0, (0.0, 0.0)), (X0 + R, vj)]):
        f["x"][k], f["y"][k], f["vx"][k], f["vy"][k] = x, Y0, v[0], v[1]
        f["rho"][k], f["mass"][k], f["sxx"][k] = RHO, M, sxx
        typ[k] = lib.SPH_SOIL
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))
    return sim


def rates(sim):
    """(ax, ay, drho) of the particle at X0 (sph_prepare may have reordered them)."""
    x = lib.sph_field_f64(sim, b"x")
    k = 0 if x[0] == X0 else 1
    return tuple(lib.sph_field_f64(sim, n)[k] for n in (b"ax", b"ay", b"drho"))


def dwdr(r):
    return lib.sph_kernel_dwdr(r, H, 2)


def test_tension_pulls_the_pair_together():
    t = 1e4
    ax, ay, drho = rates(pair_sim(sxx=t))
    # a_x = m (2 T / rho^2) * grad_x W = -m 2 T / rho^2 W'(r) > 0: i is pulled towards j
    assert ax == pytest.approx(-M * 2 * t / RHO**2 * dwdr(R), rel=1e-12)
    assert ax > 0 and ay == 0 and drho == 0


def test_artificial_stress_repels_a_pair_in_tension():
    t, eps = 1e4, 0.5
    ax0 = rates(pair_sim(sxx=t))[0]
    ax = rates(pair_sim(sxx=t, as_eps=eps))[0]
    f = lib.sph_kernel_w(R, H, 2) / lib.sph_kernel_w(DX, H, 2)
    r_xx = -eps * t / RHO**2          # principal frame = axes (s_xy = 0), sigma' = T > 0
    assert ax - ax0 == pytest.approx(-M * f**2.55 * 2 * r_xx * dwdr(R), rel=1e-12)
    assert ax - ax0 < 0
    # compression gives no artificial stress (R' = 0 where sigma' <= 0)
    assert rates(pair_sim(sxx=-t, as_eps=eps))[0] == rates(pair_sim(sxx=-t))[0]


def test_artificial_viscosity_uses_the_p_wave_speed():
    u, alpha, beta = 0.1, 0.2, 0.3
    K, G = E / (3 * (1 - 2 * NU)), E / (2 * (1 + NU))
    cp = math.sqrt((K + 4 * G / 3) / RHO)
    ax, _, drho = rates(pair_sim(vj=(-u, 0.0), alpha=alpha, beta=beta))   # j approaches i
    phi = H * (u * -R) / (R * R + 0.01 * H * H)    # h v_ij . x_ij / (r^2 + 0.01 h^2)
    pi = (-alpha * cp * phi + beta * phi * phi) / RHO
    assert ax == pytest.approx(M * pi * dwdr(R), rel=1e-12)
    assert ax < 0                                   # i is pushed away
    # continuity: d rho_i/dt = m v_ij . grad_i W_ij, v_ij = (u, 0): -m u W'(r) > 0 (compression)
    assert drho == pytest.approx(-M * u * dwdr(R), rel=1e-12)
    assert drho > 0
    # separating pairs feel no artificial viscosity
    assert rates(pair_sim(vj=(u, 0.0), alpha=alpha, beta=beta))[0] == 0.0


def wall_sim(*, syy=0.0, vi=(0.0, 0.0), d_b=0.5 * DX):
    """Soil particle at (X0, Y0) above one no-slip wall particle at (X0, Y0 - R), wall normal
    (0, 1), distance d_b behind the wall surface."""
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h = DX, H
    p.domain_hi[0] = p.domain_hi[1] = 0.1
    p.soil, p.soil_E, p.soil_nu, p.soil_phi, p.soil_c, p.soil_rho = 1, E, NU, 30.0, 1e9, RHO
    p.soil_av_alpha = 0.0
    assert lib.sph_configure(sim, p) == 0
    assert lib.sph_alloc_particles(sim, 2, 1) == 0
    f = {k: lib.sph_field_f64(sim, k.encode())
         for k in ("x", "y", "vx", "vy", "rho", "mass", "syy", "wall_ny", "wall_d")}
    typ = lib.sph_field_i32(sim, b"type")
    f["x"][0], f["y"][0], f["vx"][0], f["vy"][0], f["syy"][0] = X0, Y0, vi[0], vi[1], syy
    f["x"][1], f["y"][1], f["wall_ny"][1], f["wall_d"][1] = X0, Y0 - R, 1.0, d_b
    for k in range(2):
        f["rho"][k], f["mass"][k] = RHO, M
    typ[0], typ[1] = lib.SPH_SOIL, lib.SPH_WALL
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))
    return sim


def soil_rates(sim):
    typ = lib.sph_field_i32(sim, b"type")
    k = 0 if typ[0] == lib.SPH_SOIL else 1
    return tuple(lib.sph_field_f64(sim, n)[k] for n in (b"ax", b"ay", b"drho"))


def test_dummy_wall_takes_the_soil_stress():
    t = 1e4
    ax, ay, _ = soil_rates(wall_sim(syy=-t))
    # sigma_wall = sigma_i: a_y = m (2 s_yy / rho^2) W'(r) (x_ij = (0, r)) > 0, pushed off the wall
    assert ay == pytest.approx(M * 2 * -t / RHO**2 * dwdr(R), rel=1e-12)
    assert ay > 0 and ax == 0


def test_dummy_wall_extrapolates_the_velocity():
    u = 0.1
    # d_A = r - d_B = 0.4 dx, beta = 1 + d_B/d_A = 2.25, capped at beta_max = 1.5
    _, _, drho = soil_rates(wall_sim(vi=(0.0, -u)))
    assert drho == pytest.approx(M * 1.5 * -u * dwdr(R), rel=1e-12)
    # d_B = 0.2 dx: d_A = 0.7 dx, beta = 1 + 2/7
    _, _, drho = soil_rates(wall_sim(vi=(0.0, -u), d_b=0.2 * DX))
    assert drho == pytest.approx(M * (1 + 2 / 7) * -u * dwdr(R), rel=1e-12)


def test_free_slip_mirror_negates_the_shear_stress():
    """One soil particle at y = r/2 above a free-slip side at y = 0 sees only its mirror ghost
    at distance r: normal stresses copied (s_yy pushes off the side), s_xy negated (so the
    shear term (s_xy,i + s_xy,g)/rho^2 cancels: no shear traction on a free-slip side)."""
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h = DX, H
    p.domain_hi[0] = p.domain_hi[1] = 0.1
    p.side_lo[1] = lib.SPH_SIDE_FREE_SLIP
    p.soil, p.soil_E, p.soil_nu, p.soil_phi, p.soil_c, p.soil_rho = 1, E, NU, 30.0, 1e9, RHO
    p.soil_av_alpha = 0.0
    assert lib.sph_configure(sim, p) == 0
    assert lib.sph_alloc_particles(sim, 1, 0) == 0
    t, s = 1e4, 3e3
    vals = dict(x=X0, y=0.5 * R, vx=0.2, rho=RHO, mass=M, syy=-t, sxy=s)
    for k, v in vals.items():
        lib.sph_field_f64(sim, k.encode())[0] = v
    lib.sph_field_i32(sim, b"type")[0] = lib.SPH_SOIL
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))
    ax, ay, drho = (lib.sph_field_f64(sim, n)[0] for n in (b"ax", b"ay", b"drho"))
    assert ax == 0.0
    assert ay == pytest.approx(M * 2 * -t / RHO**2 * dwdr(R), rel=1e-12)
    assert drho == 0.0   # tangential velocity copied: no relative velocity
