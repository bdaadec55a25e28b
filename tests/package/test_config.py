"""Scene configuration (python/scoursph/config.py, scene.py, and the checks sph_configure /
sph_prepare make): every bad input is a ConfigError that names the offending key, raised
before any output is written."""
import copy
from pathlib import Path

import pytest
import yaml

import scoursph
from scoursph import ConfigError, load_config, resolve_config

from scenes import DAM_BREAK_YAML, REPO, tank_scene


def assert_rejected(tmp_path, cfg, *names, overrides=()):
    """Simulation(cfg).run(out) raises ConfigError naming every string in `names`, and leaves
    no file behind.  Returns the message."""
    out = tmp_path / "out"
    with pytest.raises(ConfigError) as info:
        scoursph.Simulation(cfg, overrides).run(out=out)
    msg = str(info.value)
    for name in names:
        assert name in msg, f"{name!r} not named in: {msg}"
    assert not out.exists() or not any(out.iterdir()), f"output written: {list(out.rglob('*'))}"
    leftovers = [p for p in tmp_path.rglob("*") if p.is_file() and p.parent.name != "cfg"]
    assert leftovers == []
    return msg


def mutated(fn):
    cfg = tank_scene()
    fn(cfg)
    return cfg


def test_tank_scene_is_valid(tmp_path):
    # the base of the cases below runs and writes its output
    path = scoursph.Simulation(tank_scene()).run(out=tmp_path / "out")
    assert path.exists()


BAD = {
    "unknown_top_level_key": (lambda c: c.update(colour="blue"), ["colour", "unknown key"]),
    "unknown_nested_key": (lambda c: c["walls"]["left"].update(typo="x"), ["walls.left.typo", "unknown key"]),
    "spacing_wrong_type": (lambda c: c["particles"].update(spacing="a"), ["particles.spacing"]),
    "spacing_negative": (lambda c: c["particles"].update(spacing=-0.01), ["particles.spacing"]),
    "spacing_zero": (lambda c: c["particles"].update(spacing=0), ["particles.spacing"]),
    "density_zero": (lambda c: c["materials"]["water"].update(density=0), ["materials.water.density"]),
    "unknown_wall_type": (lambda c: c["walls"]["left"].update(type="sticky"), ["walls.left.type", "sticky"]),
    "periodic_one_side_left": (lambda c: c["walls"]["left"].update(type="periodic"),
                               ["walls.left", "walls.right", "periodic"]),
    "periodic_one_side_top": (lambda c: c["walls"]["top"].update(type="periodic"),
                              ["walls.bottom", "walls.top", "periodic"]),
    "overlapping_blocks": (lambda c: c["blocks"].append(dict(name="second", material="water", shape="rectangle",
                                                             lo=[0.2, 0.2], hi=[0.5, 0.4])),
                           ["blocks[1]", "second", "blocks[0]", "column", "overlap"]),
    "water_outside_domain": (lambda c: c["blocks"].append(dict(name="spill", material="water", shape="rectangle",
                                                               lo=[0.8, 0.1], hi=[1.3, 0.3])),
                             ["blocks[1]", "spill", "outside the domain"]),
    "water_entirely_outside": (lambda c: c["blocks"].append(dict(name="far", material="water", shape="rectangle",
                                                                 lo=[2.0, 0.1], hi=[2.5, 0.3])),
                               ["blocks[1]", "far", "outside the domain"]),
    "interval_above_end": (lambda c: c["output"].update(interval=0.5), ["output.interval", "time.end"]),
    "missing_time": (lambda c: c.pop("time"), ["'time'", "required"]),
    "missing_water_density": (lambda c: c["materials"]["water"].pop("density"),
                              ["materials.water", "'density'", "required"]),
    "polygon_without_vertices": (lambda c: c["blocks"].append(dict(name="wedge", material="water",
                                                                   shape="polygon")),
                                 ["blocks[1].vertices", "wedge"]),
    "polygon_two_vertices": (lambda c: c["blocks"].append(dict(name="wedge", material="water", shape="polygon",
                                                               vertices=[[0.5, 0.1], [0.6, 0.1]])),
                             ["blocks[1].vertices"]),
    "unknown_output_field": (lambda c: c["output"].update(fields=["rho", "vorticity"]), ["output.fields"]),
    "cfl_too_large": (lambda c: c["time"].update(cfl=5), ["time.cfl"]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_config_is_rejected_naming_the_key(tmp_path, case):
    fn, names = BAD[case]
    assert_rejected(tmp_path, mutated(fn), *names)


def test_fixed_dt_above_stability_limit(tmp_path):
    """time.dt = 0.01 s against a limit of 0.25 h / c0 ~ 2e-4 s.  The engine catches it in
    sph_prepare, but its message names its own parameter `dt_fixed`, not the config key
    `time.dt` (config.py promises messages that start with the dotted key)."""
    cfg = mutated(lambda c: c["time"].update(dt=0.01))
    msg = assert_rejected(tmp_path, cfg, "exceeds the stability limit")
    assert "time.dt" in msg, f"the config key time.dt is not named in: {msg}"


def test_domain_thinner_than_the_kernel_support(tmp_path):
    """A 0.1 m high domain with h = 0.06 m (2h = 0.12 m) is rejected, naming domain.hi."""
    def thin(c):
        c["domain"]["hi"] = [1.0, 0.1]
        c["blocks"][0]["hi"] = [0.3, 0.1]
    msg = assert_rejected(tmp_path, mutated(thin), "kernel support")
    assert "domain.hi" in msg, f"the config key domain.hi is not named in: {msg}"


def test_fixed_dt_below_the_limit_is_accepted(tmp_path):
    sim = scoursph.Simulation(tank_scene())
    ok = mutated(lambda c: c["time"].update(dt=0.5 * sim.dt_limit))
    scoursph.Simulation(ok)


def test_malformed_yaml_file(tmp_path):
    cfgdir = tmp_path / "cfg"
    cfgdir.mkdir()
    bad = cfgdir / "bad.yaml"
    bad.write_text("name: tank\ndomain: {lo: [0, 0], hi: [1.0, 0.5]\nparticles: {spacing: 0.05}\n")
    with pytest.raises(ConfigError) as info:
        load_config(bad)
    msg = str(info.value)
    assert "bad.yaml" in msg and "not valid YAML" in msg and "line" in msg
    assert_rejected(tmp_path, bad, "bad.yaml")


def test_config_file_that_is_not_a_mapping(tmp_path):
    cfgdir = tmp_path / "cfg"
    cfgdir.mkdir()
    (cfgdir / "list.yaml").write_text("- 1\n- 2\n")
    assert_rejected(tmp_path, cfgdir / "list.yaml", "mapping")


def test_missing_config_file(tmp_path):
    with pytest.raises(ConfigError, match="nosuch.yaml"):
        load_config(tmp_path / "nosuch.yaml")


# --set key=value overrides: (override, names in the message)
BAD_SET = {
    "wrong_type": ("particles.spacing=abc", ["particles.spacing"]),
    "negative": ("particles.spacing=-0.05", ["particles.spacing"]),
    "unknown_key": ("particles.spaceing=0.05", ["particles.spaceing", "unknown key"]),
    "no_equals": ("particles.spacing", ["particles.spacing", "key=value"]),
    "bad_enum": ("walls.top.type=lid", ["walls.top.type", "lid"]),
    # the value is parsed as YAML; malformed YAML raises yaml.YAMLError, not ConfigError
    "malformed_yaml_value": ("time.end=[0.1,", ["time.end"]),
    # descending into a scalar: TypeError ('float' object does not support item assignment)
    "into_a_scalar": ("time.end.x=1", ["time.end"]),
    # list index out of range: IndexError
    "list_index_out_of_range": ("blocks.5.name=x", ["blocks"]),
    # list index that is not a number: ValueError from int()
    "list_index_not_a_number": ("blocks.first.name=x", ["blocks"]),
}


@pytest.mark.parametrize("case", sorted(BAD_SET))
def test_bad_set_override(tmp_path, case):
    override, names = BAD_SET[case]
    cfgdir = tmp_path / "cfg"
    cfgdir.mkdir()
    path = cfgdir / "tank.yaml"
    path.write_text(yaml.safe_dump(tank_scene()))
    assert_rejected(tmp_path, path, *names, overrides=[override])
    assert_rejected(tmp_path, tank_scene(), *names, overrides=[override])


def test_set_override_applies():
    cfg = resolve_config(tank_scene(), ["particles.spacing=0.025", "blocks.0.hi=[0.2, 0.2]", "walls.top.type=no_slip"])
    assert cfg["particles"]["spacing"] == 0.025
    assert cfg["blocks"][0]["hi"] == [0.2, 0.2]
    assert cfg["walls"]["top"]["type"] == "no_slip"


def test_shipped_dam_break_loads_with_defaults():
    cfg = load_config(DAM_BREAK_YAML)
    assert cfg["name"] == "dam_break"
    assert cfg["particles"]["h_factor"] == 1.2
    assert cfg["density"] == "continuity"
    # defaults of keys the file leaves out
    assert cfg["particles"]["reorder_every"] == 10
    assert cfg["materials"]["water"]["gamma"] == 7
    assert cfg["materials"]["water"]["background_pressure"] == 0
    assert cfg["materials"]["water"]["sound_speed_factor"] == 10
    # resolving is idempotent
    assert resolve_config(copy.deepcopy(cfg)) == cfg


def test_defaults_filled_when_absent():
    raw = tank_scene()
    assert "h_factor" not in raw["particles"] and "density" not in raw and "gravity" not in raw
    cfg = resolve_config(raw)
    assert cfg["particles"]["h_factor"] == 1.2
    assert cfg["density"] == "continuity"
    assert cfg["gravity"] == [0.0, -9.81]
    assert cfg["time"]["cfl"] == 1.0
    assert cfg["materials"]["water"]["viscosity"] == 0
    assert cfg["materials"]["water"]["xsph"] == 0
    assert cfg["blocks"][0]["hydrostatic"] is True
    assert raw == tank_scene(), "resolve_config must not modify its input"
    # and the engine gets h = h_factor dx
    sim = scoursph.Simulation(raw)
    assert sim.params["h"] == pytest.approx(1.2 * 0.05)


@pytest.mark.parametrize("value, why", [(4, "water and soil"), (0, "minimum"), (17, "maximum"), (2.5, "integer")])
def test_soil_substeps_refused_where_they_do_not_apply(tmp_path, value, why):
    """time.soil_substeps: an integer 1..16, and more than 1 only in a scene with water and soil
    (the tank is water only)."""
    msg = assert_rejected(tmp_path, mutated(lambda c: c["time"].update(soil_substeps=value)), "time", "soil_substeps")
    assert why in msg, msg


def test_soil_substeps_refused_with_rigid_bodies(tmp_path):
    """Multi-rate stepping does not move rigid bodies' wall particles in its substeps: refused,
    in the config and in the C core (which names the parameter)."""
    from scenes import footing_scene
    cfg = footing_scene(end=0.01, interval=0.002)
    cfg["time"]["soil_substeps"] = 2
    with pytest.raises(ConfigError, match="soil_substeps.*rigid bodies"):
        scoursph.Simulation(cfg)
    from scoursph import _core
    ffi, lib = _core.ffi, _core.lib
    s = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.soil, p.seepage, p.soil_E, p.soil_nu, p.soil_rho = 1, 1, 1e7, 0.3, 1500.0
    p.seepage_porosity, p.seepage_k, p.n_bodies, p.soil_substeps = 0.5, 1e-3, 1, 4
    assert lib.sph_configure(s, p) == lib.SPH_EINVAL
    assert b"soil_substeps" in ffi.string(lib.sph_errmsg(s)) and b"rigid bodies" in ffi.string(lib.sph_errmsg(s))
    p.n_bodies, p.seepage = 0, 0
    assert lib.sph_configure(s, p) == lib.SPH_EINVAL
    assert b"seepage" in ffi.string(lib.sph_errmsg(s))
    p.seepage, p.soil_substeps = 1, 17
    assert lib.sph_configure(s, p) == lib.SPH_EINVAL
    p.soil_substeps = 16
    assert lib.sph_configure(s, p) == 0


def test_startup_permeability_refused_when_out_of_range(tmp_path):
    """materials.soil.permeability.startup: factor >= 1 and end >= 0 (schema, naming the key), in
    the C core too; a scour case's raised start-up must end by the overtopping."""
    from scoursph.scene.breakwater import scour_scene
    cfg = load_config(REPO / "config" / "scour" / "B1.yaml")
    cfg["materials"]["soil"]["permeability"]["startup"] = dict(factor=0.5, end=0.1)
    assert_rejected(tmp_path, cfg, "permeability", "factor")
    with pytest.raises(ValueError, match="startup_end"):
        scour_scene(dict(head=0.05, seepage_time=0.4, startup_factor=5.0, startup_end=0.5))
    from scoursph import _core
    ffi, lib = _core.ffi, _core.lib
    s = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.soil, p.seepage, p.soil_E, p.soil_nu, p.soil_rho = 1, 1, 1e7, 0.3, 1500.0
    p.seepage_porosity, p.seepage_k, p.seepage_k_startup_factor = 0.5, 1e-3, 0.5
    assert lib.sph_configure(s, p) == lib.SPH_EINVAL
    assert b"seepage_k_startup_factor" in ffi.string(lib.sph_errmsg(s))
    p.seepage_k_startup_factor, p.seepage_k_startup_end = 4.0, -1.0
    assert lib.sph_configure(s, p) == lib.SPH_EINVAL
    assert b"seepage_k_startup_end" in ffi.string(lib.sph_errmsg(s))
    p.seepage_k_startup_end = 0.2
    assert lib.sph_configure(s, p) == 0
