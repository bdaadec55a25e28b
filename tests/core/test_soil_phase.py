"""Soil as a second phase (core/soil_sph.c): allocation only with soil, config checks,
thread independence, the elastic time-step limit, output of the stress fields, and a soil
column at rest under its geostatic stress."""
import math

import h5py
import numpy as np
import pytest

import scoursph
from scoursph import ConfigError
from scoursph import _core
from scoursph.engine.simulation import set_threads

from scenes import box_scene, shear_scene, soil_column

SOIL_FIELDS = ("sxx", "syy", "szz", "sxy", "exx", "eyy", "exy", "gamma_max")


def test_water_scene_allocates_no_soil_arrays():
    sim = scoursph.Simulation(box_scene())
    assert sim.params["soil"] == 0
    for name in SOIL_FIELDS:
        assert _core.lib.sph_field_f64(sim._sim, name.encode()) == _core.ffi.NULL
        with pytest.raises(KeyError, match="not allocated"):
            sim.field(name)
    sim.step(5)   # and it steps as before


def test_soil_scene_allocates_and_sets_the_initial_stress():
    sim = scoursph.Simulation(soil_column())
    for name in SOIL_FIELDS:
        assert sim.field(name).shape == (sim.n,)
    soil = sim.type == 3
    y = sim.y[soil]
    k0 = 1 - math.sin(math.radians(30.0))
    syy = -1800 * 9.81 * (0.2 - y)
    np.testing.assert_allclose(sim.syy[soil], syy, rtol=1e-12)
    np.testing.assert_allclose(sim.sxx[soil], k0 * syy, rtol=1e-12)
    np.testing.assert_allclose(sim.szz[soil], k0 * syy, rtol=1e-12)
    assert np.all(sim.sxy[soil] == 0)


def test_geostatic_column_stays_at_rest():
    """Equilibrium of the momentum equation with no-slip dummy walls below and free-slip mirror
    ghosts at the sides: a column started at its geostatic stress stays at rest (|v| below
    1 mm/s after 0.05 s, ~1800 steps) and keeps s_yy within 6 % of rho g (H - y) of the bed
    stress below the top layers (the free top is the kernel-truncated surface)."""
    sim = scoursph.Simulation(soil_column())
    sim.advance_to(0.05)
    soil = sim.type == 3
    assert sim.diagnostics()["max_speed"] < 1e-3
    y = sim.y[soil]
    c = y < 0.15
    exact = -1800 * 9.81 * (0.2 - y[c])
    assert np.abs(sim.syy[soil][c] - exact).max() < 0.06 * 1800 * 9.81 * 0.2
    assert np.abs(sim.sxy[soil]).max() < 1e-6 * 1800 * 9.81 * 0.2   # symmetric column: no shear


BAD = {
    "nu_half": (lambda c: c["materials"]["soil"].update(poisson_ratio=0.5), "materials.soil.poisson_ratio"),
    "nu_zero": (lambda c: c["materials"]["soil"].update(poisson_ratio=0.0), "materials.soil.poisson_ratio"),
    "phi_90": (lambda c: c["materials"]["soil"].update(friction_angle=90.0), "materials.soil.friction_angle"),
    "phi_negative": (lambda c: c["materials"]["soil"].update(friction_angle=-1.0), "materials.soil.friction_angle"),
    "cohesion_negative": (lambda c: c["materials"]["soil"].update(cohesion=-1.0), "materials.soil.cohesion"),
    "E_zero": (lambda c: c["materials"]["soil"].update(young_modulus=0.0), "materials.soil.young_modulus"),
    "psi_above_phi": (lambda c: c["materials"]["soil"].update(dilatancy_angle=40.0),
                      "materials.soil.dilatancy_angle"),
    "no_soil_material": (lambda c: c["materials"].pop("soil"), "materials.soil"),
    "unknown_key": (lambda c: c["materials"]["soil"].update(young=1.0), "materials.soil.young"),
    "with_water": (lambda c: (c["materials"].update(water=dict(density=1000.0, sound_speed=20.0)),
                              c["blocks"].append(dict(name="w", material="water", shape="rectangle",
                                                      lo=[0.0, 0.3], hi=[0.1, 0.4]))),
                   "materials.soil.porosity"),   # soil with water needs the seepage coupling's porosity
    "summation": (lambda c: c.update(density="summation"), "density"),
    "repulsive": (lambda c: c["walls"].update(bottom=dict(type="repulsive")), "walls.bottom.type"),
    "geostatic_no_gravity": (lambda c: c["blocks"][0].update(geostatic=True), "blocks[0].geostatic"),
    "as_eps_above_1": (lambda c: c["materials"]["soil"].update(artificial_stress=dict(epsilon=2.0)),
                       "materials.soil.artificial_stress.epsilon"),
    "dt_above_elastic_limit": (lambda c: c["time"].update(dt=1e-4), "time.dt"),
    "av_length_zero": (lambda c: c["materials"]["soil"].update(artificial_viscosity=dict(alpha=0.1, length=0.0)),
                       "materials.soil.artificial_viscosity.length"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_soil_config_names_the_key(name):
    cfg = shear_scene()
    cfg["domain"]["hi"][1] = 0.4
    change, key = BAD[name]
    change(cfg)
    with pytest.raises(ConfigError) as e:
        scoursph.Simulation(cfg)
    assert str(e.value).startswith(key), str(e.value)


def test_water_scene_rejects_soil_options():
    cfg = box_scene()
    cfg["kinematics"] = dict(simple_shear_rate=1.0)
    with pytest.raises(ConfigError, match="^kinematics"):
        scoursph.Simulation(cfg)
    cfg = box_scene()
    cfg["output"] = dict(fields=["vx", "sxy"])
    with pytest.raises(ConfigError, match="^output.fields"):
        scoursph.Simulation(cfg)


def shear_scene_cp():
    """P-wave speed sqrt((K + 4G/3)/rho) of shear_scene's soil (E = 15 MPa, nu = 0.35, 1800 kg/m3)."""
    K, G = 15e6 / (3 * (1 - 2 * 0.35)), 15e6 / (2 * 1.35)
    return math.sqrt((K + 4 * G / 3) / 1800)


def test_time_step_has_the_elastic_wave_limit():
    sim = scoursph.Simulation(shear_scene())
    cp = shear_scene_cp()
    assert sim.dt_limit == pytest.approx(0.25 * 0.012 / cp, rel=1e-12)


def test_time_step_has_the_viscous_limit_of_a_fixed_av_length():
    # alpha c_p l / 8 is the 2D viscosity of the AV (Monaghan 2005), 0.125 h^2 / nu its limit;
    # with l = h it never binds (h / (alpha c_p) > 0.25 h / c_p for alpha < 4)
    cp = shear_scene_cp()
    for length, alpha in ((0.012, 0.1), (0.6, 0.5)):
        cfg = shear_scene()
        cfg["materials"]["soil"]["artificial_viscosity"] = dict(alpha=alpha, beta=0.0, length=length)
        sim = scoursph.Simulation(cfg)
        limit = min(0.25 * 0.012 / cp, 0.012 ** 2 / (alpha * cp * length))
        assert sim.dt_limit == pytest.approx(limit, rel=1e-12)
    assert limit < 0.25 * 0.012 / cp


def test_c_core_refuses_bad_soil_params():
    ffi, lib = _core.ffi, _core.lib
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.soil, p.soil_E, p.soil_nu, p.soil_phi, p.soil_c, p.soil_rho = 1, 15e6, 0.6, 30.0, 0.0, 1800.0
    assert lib.sph_configure(sim, p) == lib.SPH_EINVAL
    assert "nu" in ffi.string(lib.sph_errmsg(sim)).decode()
    p.soil_nu, p.soil_rho = 0.3, 0.0
    assert lib.sph_configure(sim, p) == lib.SPH_EINVAL
    assert "soil_rho" in ffi.string(lib.sph_errmsg(sim)).decode()
    p.soil_rho, p.soil_av_length = 1800.0, -1.0
    assert lib.sph_configure(sim, p) == lib.SPH_EINVAL
    assert "soil_av_length" in ffi.string(lib.sph_errmsg(sim)).decode()


def run_with(threads, cfg, steps):
    assert set_threads(threads) == threads
    sim = scoursph.Simulation(cfg)
    sim.step(steps)
    return sim, {k: sim.field(k).copy() for k in ("x", "y", "vx", "vy", "rho", "id") + SOIL_FIELDS}


def test_soil_one_and_two_threads_agree_bitwise(restore_threads):
    # stress-free column moving sideways, settling under gravity: momentum, artificial stress,
    # walls and mirrors all act; 300 steps with a reorder every 10
    cfg = soil_column(geostatic=False, velocity=(0.05, 0.0))
    one_sim, one = run_with(1, cfg, 300)
    _, two = run_with(2, cfg, 300)
    assert one_sim.diagnostics()["max_speed"] > 1e-3
    assert np.abs(one["syy"]).max() > 100.0
    for k in one:
        assert np.array_equal(one[k], two[k]), f"{k} differs between 1 and 2 threads"


def test_soil_output_has_the_stress_fields(tmp_path):
    sim = scoursph.Simulation(shear_scene(end=0.002))
    path = sim.run(out=tmp_path)
    with h5py.File(path) as f:
        fr = f["frames"][sorted(f["frames"])[-1]]
        units = {k: fr[k].attrs["units"] for k in ("sxx", "syy", "szz", "sxy", "gamma_max")}
        units = {k: v.decode() if isinstance(v, bytes) else v for k, v in units.items()}
        assert units == dict(sxx="Pa", syy="Pa", szz="Pa", sxy="Pa", gamma_max="1")
        np.testing.assert_array_equal(fr["sxy"][:], sim.sxy)
        np.testing.assert_allclose(fr["p"][:], -(sim.sxx + sim.syy + sim.szz) / 3, rtol=1e-15, atol=0)
    xdmf = path.with_suffix(".xdmf").read_text()
    for k in ("sxx", "syy", "szz", "sxy", "gamma_max"):
        assert f'Attribute Name="{k}"' in xdmf


def test_water_output_has_no_stress_fields(tmp_path):
    sim = scoursph.Simulation(box_scene(end=0.002))
    path = sim.run(out=tmp_path)
    with h5py.File(path) as f:
        fr = f["frames"][sorted(f["frames"])[-1]]
        assert "sxx" not in fr and "gamma_max" not in fr
    assert "sxx" not in path.with_suffix(".xdmf").read_text()


def test_reader_returns_the_soil_fields(tmp_path):
    sim = scoursph.Simulation(shear_scene(end=0.002))
    ds = scoursph.open_run(sim.run(out=tmp_path)).frame(-1)
    assert ds["sxy"].attrs["units"] == "Pa" and ds["gamma_max"].attrs["units"] == "1"
    assert float(ds["sxy"].max()) > 0


def test_kinetic_energy_counts_the_soil():
    """The diagnostics' kinetic energy is sum m v^2 / 2 over the moving phases, soil included."""
    sim = scoursph.Simulation(soil_column(geostatic=False, velocity=(0.05, 0.0)))
    sim.step(20)
    soil = sim.type == 3
    expect = 0.5 * np.sum(sim.mass[soil] * (sim.vx[soil] ** 2 + sim.vy[soil] ** 2))
    assert expect > 0
    assert sim.diagnostics()["ekin"] == pytest.approx(expect, rel=1e-12)



def test_soil_pressure_is_the_current_mean_stress_every_step():
    """Simulation.p of a soil particle is -I1/3 of its current stress after every step (not
    only when a frame is written)."""
    sim = scoursph.Simulation(soil_column())
    for _ in range(3):
        sim.step(7)
        s = sim.type == 3
        assert np.array_equal(sim.p[s], -(sim.sxx[s] + sim.syy[s] + sim.szz[s]) / 3.0)
        assert sim.p[s].max() > 0.0
