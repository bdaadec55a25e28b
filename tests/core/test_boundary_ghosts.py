"""Mirror (free-slip) and periodic ghost particles (core/boundary_ghosts.c) against the same
neighbour placed by hand.

A free-slip side at x = x_w gives a particle within 2h of it a ghost at 2 x_w - x with the
normal velocity reversed and density and pressure copied (Libersky et al. 1993; Bui et al.
2008).  A periodic axis of length L gives it an image shifted by L.  So the rates of a water
particle next to such a side must be those of the same particle in an open domain with its
mirror image, or its periodic image, put there as a real particle: the pressure term, the
artificial viscosity and the continuity rate all see the same neighbour.  Rates are those of
sph_prepare's initial evaluation.  Tolerance: round-off of a two-particle sum (relative 1e-12).
"""
import pytest

from scoursph._core import ffi, lib

DX, H, RHO0, C0 = 0.01, 0.012, 1000.0, 20.0
L = 0.2                                 # the box: [0, L] x [0, L]
M = RHO0 * DX * DX


def rates(particles, side=lib.SPH_SIDE_OPEN, lo_x=0.0):
    """ax, ay, drho of particle id 0 after sph_prepare; particles: (x, y, vx, vy, rho)."""
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h, p.rho0, p.c0, p.av_alpha, p.av_beta = DX, H, RHO0, C0, 0.3, 0.2
    p.domain_lo[0], p.domain_hi[0], p.domain_hi[1] = lo_x, L, L
    p.side_lo[0] = p.side_hi[0] = side
    assert lib.sph_configure(sim, p) == 0, ffi.string(lib.sph_errmsg(sim))
    assert lib.sph_alloc_particles(sim, len(particles), 0) == 0
    f = {k: lib.sph_field_f64(sim, k.encode()) for k in ("x", "y", "vx", "vy", "rho", "mass")}
    typ = lib.sph_field_i32(sim, b"type")
    for k, (x, y, vx, vy, rho) in enumerate(particles):
        f["x"][k], f["y"][k], f["vx"][k], f["vy"][k], f["rho"][k], f["mass"][k] = x, y, vx, vy, rho, M
        typ[k] = lib.SPH_FLUID
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))
    ids = lib.sph_field_i32(sim, b"id")
    i = next(k for k in range(len(particles)) if ids[k] == 0)
    return tuple(lib.sph_field_f64(sim, name.encode())[i] for name in ("ax", "ay", "drho"))


I = (0.6 * DX, 0.1, -0.4, 0.25, 1004.0)       # 0.6 dx from the side x = 0, moving toward it


def test_free_slip_ghost_is_the_mirror_image():
    ghosted = rates([I], side=lib.SPH_SIDE_FREE_SLIP)
    x, y, vx, vy, rho = I
    by_hand = rates([I, (-x, y, -vx, vy, rho)], lo_x=-L)   # open side further out
    assert ghosted == pytest.approx(by_hand, rel=1e-12, abs=1e-12)
    assert ghosted[0] > 0 and ghosted[2] > 0       # pushed back, compressed: the ghost is there


def test_periodic_image_is_the_shifted_neighbour():
    j = (L - 0.4 * DX, 0.1 + 0.3 * DX, 0.3, -0.1, 1002.0)   # across the periodic side from I
    wrapped = rates([I, j], side=lib.SPH_SIDE_PERIODIC)
    x, y, vx, vy, rho = j
    by_hand = rates([I, (x - L, y, vx, vy, rho)], lo_x=-L)
    assert wrapped == pytest.approx(by_hand, rel=1e-12, abs=1e-12)
    assert wrapped != (0.0, 0.0, 0.0)
