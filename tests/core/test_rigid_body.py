"""Rigid bodies moved at a prescribed velocity (core/rigid_body.c): config checks, the rigid
motion, the contact force worked out for a uniform stress state, the /bodies time series in the
HDF5 output and its reader, and that scenes without a body allocate no body array."""
import math

import h5py
import numpy as np
import pytest

import scoursph
from scoursph import _core
from scoursph.errors import ConfigError

from scenes import box_scene, footing_scene


def with_body(cfg, **changes):
    cfg["bodies"][0].update(changes)
    return cfg


@pytest.mark.parametrize("change, key", [
    (lambda c: with_body(c, lo=[0.03, 0.05]), "bodies[0] (footing): overlaps blocks[0] (soil)"),
    (lambda c: with_body(c, hi=[0.02, 0.09]), "bodies[0].hi: must exceed lo"),
    (lambda c: with_body(c, hi=[0.09, 0.08]), "bodies[0].hi: the body is 0.06 m x 0.02 m"),
    (lambda c: with_body(c, lo=[0.035, 0.06]), "bodies[0].lo: x = 0.035 m is not on a lattice line"),
    (lambda c: with_body(c, shape="polygon"), "bodies[0].shape"),
    (lambda c: with_body(c, speed=1.0), "bodies[0].speed: unknown key"),
    (lambda c: with_body(c, velocity=[0.0]), "bodies[0].velocity"),
    (lambda c: dict(c, bodies=c["bodies"] * 2), "bodies: body names must be unique"),
])
def test_bad_body_config_names_the_key(change, key):
    with pytest.raises(ConfigError) as e:
        scoursph.Simulation(change(footing_scene()))
    assert key in str(e.value)


def test_body_in_a_scene_without_soil_is_refused():
    cfg = box_scene(walls="free_slip", density="continuity")
    cfg["bodies"] = [dict(name="footing", shape="rectangle", lo=[0.05, 0.1], hi=[0.1, 0.13])]
    with pytest.raises(ConfigError, match=r"^bodies: .*soil"):
        scoursph.Simulation(cfg)


def test_scenes_without_a_body_allocate_no_body_array():
    cfg = footing_scene()
    del cfg["bodies"]
    sim = scoursph.Simulation(cfg)
    assert sim.params["n_bodies"] == 0
    with pytest.raises(KeyError, match="not allocated"):
        sim.field("body")
    assert sim.bodies == {} and sim.body_history is None
    with pytest.raises(KeyError, match="no rigid body"):
        sim.body_state("footing")


def test_body_moves_rigidly_at_its_velocity():
    v = (0.004, -0.02)
    sim = scoursph.Simulation(footing_scene(velocity=v))
    body = sim.field("body").copy()
    assert set(np.unique(body)) == {0, 1} and np.all(sim.type[body == 1] == 1)   # wall particles
    ids = sim.id[body == 1].copy()
    x0 = dict(zip(ids, sim.x[body == 1].copy()))
    y0 = dict(zip(ids, sim.y[body == 1].copy()))
    sim.step(400)                                         # particles get reordered on the way
    b = sim.field("body") == 1
    assert sorted(sim.id[b]) == sorted(ids)
    t = sim.time
    dxs = sim.x[b] - np.array([x0[i] for i in sim.id[b]])
    dys = sim.y[b] - np.array([y0[i] for i in sim.id[b]])
    # x += v dt each step: exact up to the round-off of 400 additions (~1e-15 m)
    assert np.allclose(dxs, v[0] * t, rtol=0, atol=1e-13) and np.allclose(dys, v[1] * t, rtol=0, atol=1e-13)
    assert np.all(sim.vx[b] == v[0]) and np.all(sim.vy[b] == v[1])
    st = sim.body_state("footing")
    assert st["ux"] == pytest.approx(v[0] * t, rel=1e-12) and st["uy"] == pytest.approx(v[1] * t, rel=1e-12)


def test_contact_force_of_a_uniform_stress_is_its_traction():
    """A soil layer at the uniform isotropic stress -p0, periodic in x, under a body covering
    its whole width: each dummy particle takes the stress of the soil particle it meets, so
    the contact force is the discrete boundary integral sum_i sum_j 2 p0 V_i V_j dW/dy_i over
    soil i below and body j above, which is p0 times the width (the continuum integral of
    dW/dy over a half plane is 1/2) up to the lattice's kernel moment at h = 1.2 dx (the 1 %
    of the simple-shear test).  Everything else balances, so the layer stays at rest and the
    force stays."""
    p0, width = 200e3, 0.12
    cfg = footing_scene(velocity=(0.0, 0.0), width=width)
    cfg["walls"]["left"] = cfg["walls"]["right"] = dict(type="periodic")
    cfg["blocks"][0]["initial_stress"] = [-p0, -p0, -p0, 0.0]
    sim = scoursph.Simulation(cfg)
    st = sim.body_state("footing")
    assert st["fy"] == pytest.approx(p0 * width, rel=0.01)
    assert abs(st["fx"]) < 1e-9 * st["fy"]
    assert st["pressure"] == st["fy"] / width
    sim.step(200)
    later = sim.body_state("footing")
    assert later["fy"] == pytest.approx(st["fy"], rel=1e-6)
    assert sim.diagnostics()["max_speed"] < 1e-6


def test_pushed_footing_loads_the_soil():
    """Pushed down, the footing meets an upward force and the soil below it moves down; the
    horizontal force of this symmetric scene stays a round-off fraction of it."""
    sim = scoursph.Simulation(footing_scene())
    sim.advance_to(0.05)
    st = sim.body_state("footing")
    assert st["fy"] > 0 and st["pressure"] == pytest.approx(st["fy"] / 0.06, rel=1e-15)
    assert abs(st["fx"]) < 1e-3 * st["fy"]
    under = (sim.type == 3) & (np.abs(sim.x - 0.06) < 0.02) & (sim.y > 0.04)
    assert sim.vy[under].mean() < 0


def test_contact_force_is_carried_through_the_soil():
    """Quasi-static vertical equilibrium of the weightless layer: the vertical stress summed
    over a horizontal band of soil, -sum s_yy V_i / (band height), carries the footing's
    contact force F_y (inertia ~ rho v^2, nothing).  The band 0.01-0.05 m holds 4 lattice
    rows; the 2 % allows for particles moving across its edges."""
    sim = scoursph.Simulation(footing_scene())
    sim.advance_to(0.05)
    fy = sim.body_state("footing")["fy"]
    band = (sim.type == 3) & (sim.y > 0.01) & (sim.y < 0.05)
    carried = -(sim.syy[band] * sim.mass[band] / sim.rho[band]).sum() / 0.04
    assert carried == pytest.approx(fy, rel=0.02)


def test_body_time_series_in_the_output_and_the_reader(tmp_path):
    sim = scoursph.Simulation(footing_scene(end=0.02, interval=0.005))
    path = sim.run(out=tmp_path)
    run = scoursph.open_run(path)
    ds = run.bodies()
    assert list(ds["body"].values) == ["footing"]
    t = run.diagnostics()["time"].values
    assert np.array_equal(ds["time"].values, t) and len(t) == 5
    fp = ds.sel(body="footing")
    assert np.allclose(fp["uy"], -0.02 * t, rtol=1e-12, atol=1e-15)
    assert np.array_equal(fp["pressure"], fp["fy"] / 0.06)
    assert fp["pressure"].attrs["units"] == "Pa" and fp["fy"].attrs["units"] == "N m-1"
    assert float(fp["width"]) == 0.06 and list(fp["velocity"].values) == [0.0, -0.02]
    # the same rows as the Simulation recorded, and the last one is the final state
    hist = sim.body_history.sel(body="footing")
    assert np.array_equal(hist["time"], t) and np.array_equal(hist["fy"], fp["fy"])
    assert fp["fy"].values[-1] == sim.body_state("footing")["fy"] and fp["fy"].values[-1] > 0
    with h5py.File(path) as f:
        assert f["bodies/footing"].attrs["number"] == 1 and f.attrs["n_bodies"] == 1


def test_water_output_has_no_bodies(tmp_path):
    sim = scoursph.Simulation(box_scene(walls="free_slip", end=0.002))
    path = sim.run(out=tmp_path)
    assert scoursph.open_run(path).bodies() is None
    with h5py.File(path) as f:
        assert "bodies" not in f and f.attrs["n_bodies"] == 0


def test_c_core_refuses_bad_body_use():
    ffi, lib = _core.ffi, _core.lib
    s = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.n_bodies = 1
    assert lib.sph_configure(s, p) == 0
    assert lib.sph_body_set(s, 1, b"footing", math.nan, 0.0, 0.1) == lib.SPH_EINVAL
    assert b"velocity" in ffi.string(lib.sph_errmsg(s))
    assert lib.sph_body_set(s, 1, b"footing", 0.0, -0.01, 0.1) == 0
    assert lib.sph_alloc_particles(s, 1, 1) == 0
    for k, v in dict(x=0.5, y=0.5, mass=1.0, rho=1000.0).items():
        lib.sph_field_f64(s, k.encode())[0] = v
    assert lib.sph_prepare(s) == lib.SPH_EINVAL          # no soil: bodies act on soil only
    assert b"soil only" in ffi.string(lib.sph_errmsg(s))
    p.n_bodies = 65
    s2 = ffi.gc(lib.sph_create(), lib.sph_destroy)
    assert lib.sph_configure(s2, p) == lib.SPH_EINVAL
