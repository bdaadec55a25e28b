"""Water-soil coupling (core/coupling_seepage.c): the semi-implicit seepage drag against the
analytic relaxation of two interpenetrating continua, momentum conservation, allocation only in
scenes with both phases, config checks naming the key (thread independence: test_determinism)."""
import math

import numpy as np
import pytest

import scoursph
from scoursph import ConfigError, _core
from scoursph.measure import seepage

from scenes import box_scene, seepage_box, shear_scene, soil_column, still_water_over_soil

RHO_W, RHO_SAT, N, G = 1000.0, 2008.0, 0.4, 9.81
RHO_S = RHO_SAT - N * RHO_W      # skeleton particles carry the dry density


def drag_rate(k):
    """Relaxation rate of u = v_w - v_s of a uniform mixture (per unit volume the water, mass
    rho_w, feels n gamma_w u / k; the skeleton, mass rho_s, the opposite):
    lambda = (n gamma_w / k)(1/rho_w + 1/rho_s)."""
    return N * RHO_W * G / k * (1.0 / RHO_W + 1.0 / RHO_S)


def mean_velocities(sim):
    w, s = sim.type == 0, sim.type == 3
    return sim.vx[w].mean(), sim.vx[s].mean()


@pytest.mark.parametrize("k_cm_s", [1.0, 1e-3])
def test_drag_relaxes_to_darcy_at_the_cfl_step(k_cm_s):
    """Reference: a uniform saturated box, periodic on both axes, the water driven by a body
    force b (its pore water feels n b per unit mass, the skeleton nothing else): the relative
    velocity obeys du/dt = n b - lambda u, so u(t) = (n b / lambda)(1 - exp(-lambda t)), and the
    total momentum grows as n rho_w b t per unit volume.  Measured: the mean water and soil
    velocities at the adaptive CFL step (dt ~ 1.5e-4 s).  At k = 1 cm/s, lambda dt = 0.09: each
    kick (tau = dt/2) is a backward-Euler step, whose decay rate ln(1 + lambda tau) / tau is
    lambda (1 - lambda tau / 2), 2.3 % slow, so u lags the exact curve by 1.3 % at t = 1/lambda and
    0.3 % at 3/lambda: u within 2 % there, and within 0.2 % at 10/lambda, where the lag has died
    out and only the (exact) steady state is left.  At k = 1e-3 cm/s, lambda dt = 90 (the
    explicit limit k/(g n) = 2.5e-6 s is 60 times below the step): u must sit at its steady value
    from the first steps and stay there (within 1e-3: the steady state of the pairwise solve is
    exact), with no growth over 500 steps."""
    k = k_cm_s * 0.01
    b = 1.0
    sim = scoursph.Simulation(seepage_box(k_cm_s=k_cm_s, body_force=(b, 0.0)))
    lam = drag_rate(k)
    u_inf = N * b / lam
    mass_w = sim.mass[sim.type == 0].sum()
    assert sim.dt_limit > 1e-4                       # the CFL step, not the explicit drag limit
    if k_cm_s >= 1.0:
        for t, tol in ((1.0 / lam, 0.02), (3.0 / lam, 0.02), (10.0 / lam, 0.002)):
            sim.advance_to(t)
            vw, vs = mean_velocities(sim)
            assert (vw - vs) == pytest.approx(u_inf * (1 - math.exp(-lam * sim.time)), rel=tol)
    else:
        assert sim.dt_limit * lam > 50
        for n in (5, 500):
            sim.step(n)
            vw, vs = mean_velocities(sim)
            assert (vw - vs) == pytest.approx(u_inf, rel=1e-3)
    # momentum gained = n rho_w b t per unit volume, all of it from the body force
    p = np.sum(sim.mass * sim.vx)
    assert p == pytest.approx(N * mass_w * b * sim.time, rel=1e-9)


def test_momentum_is_conserved_to_round_off():
    """Reference: without gravity, walls or body forces, every exchange in a periodic box is a
    pair value applied with opposite signs (water pressure, artificial viscosity, soil stress, the
    pore-pressure share and the implicit drag), so the total momentum of water plus soil cannot
    change.  Measured: sum m v over 1000 steps from random velocities of both phases.  Tolerance:
    round-off, 1e-12 of sum m |v| (the sums in each step add ~1e-16 relative errors)."""
    sim = scoursph.Simulation(seepage_box(k_cm_s=0.1))
    rng = np.random.default_rng(7)
    sim.vx[:] = rng.normal(0.0, 0.02, sim.n)
    sim.vy[:] = rng.normal(0.0, 0.02, sim.n)
    scale = np.sum(sim.mass * np.hypot(sim.vx, sim.vy))
    p0 = np.array([np.sum(sim.mass * sim.vx), np.sum(sim.mass * sim.vy)])
    sim.step(1000)
    p1 = np.array([np.sum(sim.mass * sim.vx), np.sum(sim.mass * sim.vy)])
    assert sim.diagnostics()["max_speed"] > 1e-4    # it still moves
    assert np.abs(p1 - p0).max() < 1e-12 * scale, (p1 - p0, scale)


COUPLING_FIELDS = ("porosity",)


@pytest.mark.parametrize("scene", [box_scene, soil_column, shear_scene], ids=["water", "dry_soil", "shear"])
def test_single_phase_scenes_have_no_coupling_arrays(scene):
    """Water-only and dry-soil scenes pay nothing: seepage = 0, no coupling state, no field."""
    sim = scoursph.Simulation(scene())
    assert sim.params["seepage"] == 0
    for name in COUPLING_FIELDS:
        assert _core.lib.sph_field_f64(sim._sim, name.encode()) == _core.ffi.NULL
        with pytest.raises(KeyError, match="not allocated"):
            sim.field(name)
    sim.step(3)


def test_coupled_scene_has_porosity_and_dry_skeleton_density():
    """A saturated block: soil and water particles on the same lattice points; the skeleton
    carries rho_sat - n rho_w, the water sees the soil's porosity inside the layer and 1 well
    above it."""
    sim = scoursph.Simulation(still_water_over_soil())
    soil, water = sim.type == 3, sim.type == 0
    np.testing.assert_allclose(sim.rho[soil], RHO_S, rtol=1e-12)
    ps = {(round(x, 6), round(y, 6)) for x, y in zip(sim.x[soil], sim.y[soil])}
    pw = {(round(x, 6), round(y, 6)) for x, y in zip(sim.x[water], sim.y[water])}
    assert ps <= pw
    por = sim.porosity[water]
    yw = sim.y[water]
    np.testing.assert_allclose(por[yw < 0.17], N, rtol=1e-9)
    np.testing.assert_allclose(por[yw > 0.25], 1.0, rtol=0, atol=0)
    np.testing.assert_allclose(sim.porosity[soil], N, rtol=1e-9)


def _soil_water(**soil):
    cfg = still_water_over_soil()
    cfg["materials"]["soil"].update(soil)
    return cfg


BAD = {
    "no_porosity": (lambda c: c["materials"]["soil"].pop("porosity"), "materials.soil.porosity"),
    "no_permeability": (lambda c: c["materials"]["soil"].pop("permeability"), "materials.soil.permeability"),
    "porosity_one": (lambda c: c["materials"]["soil"].update(porosity=1.0), "materials.soil.porosity"),
    "k_zero": (lambda c: c["materials"]["soil"]["permeability"].update(value=0.0),
               "materials.soil.permeability.value"),
    "k_unit": (lambda c: c["materials"]["soil"]["permeability"].update(unit="m/day"),
               "materials.soil.permeability.unit"),
    "saturated_water": (lambda c: c["blocks"][1].update(saturated=True), "blocks[1].saturated"),
    "level_on_wall": (lambda c: c["blocks"].append(dict(name="w", material="wall", shape="rectangle",
                                                         lo=[0.0, 0.4], hi=[0.02, 0.44], water_level=0.5)),
                      "blocks[2].water_level"),
    "kinematics": (lambda c: c.update(kinematics=dict(simple_shear_rate=1.0)), "kinematics"),
    "outflow_outside": (lambda c: c.update(outflows=[dict(name="o", lo=[0.0, 0.4], hi=[0.2, 0.5])]), "outflows[0]"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_seepage_config_names_the_key(name):
    cfg = _soil_water()
    change, key = BAD[name]
    change(cfg)
    with pytest.raises(ConfigError) as e:
        scoursph.Simulation(cfg)
    assert str(e.value).startswith(key), str(e.value)


def test_screen_and_water_body_force_need_soil_and_water():
    cfg = box_scene()
    cfg["blocks"].append(dict(name="mesh", material="screen", shape="rectangle", lo=[0.0, 0.0], hi=[0.05, 0.03]))
    with pytest.raises(ConfigError, match=r"^blocks\[1\].material"):
        scoursph.Simulation(cfg)
    cfg = box_scene()
    cfg["materials"]["water"]["body_force"] = [1.0, 0.0]
    with pytest.raises(ConfigError, match="^materials.water.body_force"):
        scoursph.Simulation(cfg)


def test_permeability_unit_is_converted_to_m_per_s():
    a = scoursph.Simulation(_soil_water(permeability=dict(value=0.1, unit="cm/s")))
    b = scoursph.Simulation(_soil_water(permeability=dict(value=1e-3, unit="m/s")))
    assert a.params["seepage_k"] == pytest.approx(1e-3, rel=1e-15)
    assert b.params["seepage_k"] == pytest.approx(1e-3, rel=1e-15)


def test_c_core_refuses_soil_and_water_without_seepage():
    ffi, lib = _core.ffi, _core.lib
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.soil, p.soil_E, p.soil_nu, p.soil_phi, p.soil_c, p.soil_rho = 1, 1e6, 0.3, 30.0, 0.0, 1608.0
    p.seepage, p.seepage_porosity, p.seepage_k = 1, 1.5, 1e-3
    assert lib.sph_configure(sim, p) == lib.SPH_EINVAL
    assert "seepage_porosity" in ffi.string(lib.sph_errmsg(sim)).decode()
    p.seepage_porosity, p.seepage_k = 0.4, 0.0
    assert lib.sph_configure(sim, p) == lib.SPH_EINVAL
    assert "seepage_k" in ffi.string(lib.sph_errmsg(sim)).decode()


def test_probes_are_recorded_every_frame_and_read_as_time_by_probe(tmp_path):
    """Probes (core/probes.c): every output frame appends the SPH-interpolated water pressure and
    soil stress at named points; run.probes() gives a (time, probe) dataset with units.  In still
    water over soil at rest (the start state), the water pressure at a probe is hydrostatic
    rho_w g (0.4 m - y) within 3 % (the Shepard interpolation of a linear field on a lattice),
    s_yy in the soil is -gamma' (0.2 m - y) within 5 % of gamma' x 0.2 m, and the hydraulic
    gradient between two probes of still water is 0 within 0.02."""
    cfg = still_water_over_soil(end=0.01)
    cfg["probes"] = [dict(name="CH1", at=[0.05, 0.3]), dict(name="CH2", at=[0.05, 0.15]),
                     dict(name="CH3", at=[0.05, 0.05])]
    cfg["output"] = dict(interval=0.005)
    sim = scoursph.Simulation(cfg)
    now = sim.probe_values()
    path = sim.run(out=tmp_path)
    ds = scoursph.open_run(path).probes()
    assert ds.p.dims == ("time", "probe") and ds.sizes["time"] == 3
    assert list(ds.probe.values) == ["CH1", "CH2", "CH3"]
    assert ds.p.attrs["units"] == "Pa" and ds.syy.attrs["units"] == "Pa" and ds.x.attrs["units"] == "m"
    first = ds.isel(time=0)
    assert float(first.p.sel(probe="CH2")) == pytest.approx(now["CH2"]["p"], rel=1e-12)
    for name, y in (("CH1", 0.3), ("CH2", 0.15), ("CH3", 0.05)):
        assert float(first.p.sel(probe=name)) == pytest.approx(RHO_W * G * (0.4 - y), rel=0.03)
    assert math.isnan(float(first.syy.sel(probe="CH1")))          # no soil there
    gp = (RHO_SAT - RHO_W) * G
    for name, y in (("CH2", 0.15), ("CH3", 0.05)):
        assert abs(float(first.syy.sel(probe=name)) + gp * (0.2 - y)) < 0.05 * gp * 0.2
    i = seepage.probe_gradient(ds, "CH2", "CH3")
    assert i.dims == ("time",) and np.abs(i.values).max() < 0.02
