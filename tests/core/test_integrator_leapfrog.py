"""The kick-drift-kick leapfrog (core/integrator_leapfrog.c) and the diagnostics
(core/diagnostics.c) on one water particle alone in the domain.

Alone it has no neighbour, so its density stays rho0, its pressure 0 and its acceleration is
the gravity g.  The leapfrog integrates a constant acceleration exactly, whatever the step:
v(t) = v0 + g t and x(t) = x0 + v0 t + g t^2 / 2 (velocity Verlet is exact for quadratic
trajectories).  The adaptive step is the sound limit 0.25 h / c0 (the force limit
0.25 sqrt(h / |g|) is larger), times cfl.  The diagnostics report the kinetic
energy m |v|^2 / 2 of the water.  Tolerances: round-off of a few hundred steps."""
import math

import pytest

from scoursph._core import ffi, lib

DX, H, G, C0 = 0.01, 0.012, 9.81, 20.0
X0, Y0, V0 = 0.3, 0.8, (0.2, 0.5)


def falling_particle(cfl=1.0):
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.dx, p.h, p.c0, p.cfl = DX, H, C0, cfl
    p.gravity[1] = -G
    p.domain_hi[0] = p.domain_hi[1] = 1.0
    assert lib.sph_configure(sim, p) == 0, ffi.string(lib.sph_errmsg(sim))
    assert lib.sph_alloc_particles(sim, 1, 0) == 0
    f = {k: lib.sph_field_f64(sim, k.encode()) for k in ("x", "y", "vx", "vy", "rho", "mass")}
    f["x"][0], f["y"][0], f["vx"][0], f["vy"][0] = X0, Y0, *V0
    f["rho"][0], f["mass"][0] = 1000.0, 1000.0 * DX * DX
    lib.sph_field_i32(sim, b"type")[0] = lib.SPH_FLUID
    assert lib.sph_prepare(sim) == 0, ffi.string(lib.sph_errmsg(sim))
    return sim


def state(sim):
    """The particle's fields, read after stepping (a reorder replaces the arrays)."""
    return {k: lib.sph_field_f64(sim, k.encode())[0] for k in ("x", "y", "vx", "vy", "rho")}


@pytest.mark.parametrize("cfl", [1.0, 0.37])
def test_free_fall_is_exact(cfl):
    sim = falling_particle(cfl)
    assert lib.sph_step(sim, 200) == 0, ffi.string(lib.sph_errmsg(sim))
    f = state(sim)
    t = lib.sph_time(sim)
    assert lib.sph_step_count(sim) == 200
    # the adaptive step: cfl x the sound limit, the smallest here
    assert 0.25 * H / C0 < 0.25 * math.sqrt(H / G)
    assert t == pytest.approx(200 * cfl * 0.25 * H / C0, rel=1e-12)
    assert f["vx"] == pytest.approx(V0[0], rel=1e-12)
    assert f["vy"] == pytest.approx(V0[1] - G * t, rel=1e-12)
    assert f["x"] == pytest.approx(X0 + V0[0] * t, rel=1e-12)
    assert f["y"] == pytest.approx(Y0 + V0[1] * t - 0.5 * G * t * t, rel=1e-12)
    assert f["rho"] == 1000.0


def test_diagnostics_of_the_falling_particle():
    sim = falling_particle()
    assert lib.sph_step(sim, 50) == 0
    f = state(sim)
    d = ffi.new("struct sph_diag *")
    assert lib.sph_diagnostics(sim, d) == 0
    v2 = f["vx"] ** 2 + f["vy"] ** 2
    assert d.ekin == pytest.approx(0.5 * 1000.0 * DX * DX * v2, rel=1e-14)
    assert d.step == 50 and d.n_particles == 1 and d.n_fluid == 1
    assert d.max_speed == pytest.approx(math.sqrt(v2), rel=1e-12)
    assert d.max_rho_err == 0.0
