"""Scour scenes (scoursph.scene.breakwater.scour_scene, config/scour/*.yaml): the five cases build
from their configs with the documented geometry, start hydrostatic and at rest, and bad case
configs fail before any run with the key named."""
import numpy as np
import pytest

import scoursph
from scoursph import ConfigError
from scoursph.constants import SOIL
from scoursph.scene.breakwater import Breakwater, polygon_area, scour_scene

from scenes import REPO

CONFIG = REPO / "config"

CASES = ("A", "B1", "B2", "C", "D")


@pytest.fixture(scope="module")
def sims():
    return {c: scoursph.Simulation(CONFIG / "scour" / f"{c}.yaml") for c in CASES}


def test_cases_build_with_the_documented_geometry(sims):
    dx = 0.01
    mound = polygon_area(Breakwater().mound())
    n_soil = {c: int(np.sum(s.type == 3)) for c, s in sims.items()}
    for c in ("A", "B1", "B2"):
        assert n_soil[c] == pytest.approx(mound / dx**2, rel=0.05)        # the mound, on the lattice
    layer = polygon_area(Breakwater(countermeasure="widen_raise").layer())
    assert n_soil["C"] - n_soil["B1"] == pytest.approx(layer / dx**2, rel=0.25)   # + the raised layer
    assert n_soil["D"] < n_soil["C"]                                         # the pile is cut out of the mound
    walls = {c: int(np.sum(s.type == 1)) for c, s in sims.items()}
    assert walls["D"] > walls["C"]                                           # ... and made of wall particles
    # heads: more seaside water with a larger head difference
    water = {c: int(np.sum(s.type == 0)) for c, s in sims.items()}
    assert water["A"] < water["B1"] < water["B2"]
    for s in sims.values():
        assert set(s.flow_state()) == {"overflow", "sea_feed", "sea_weir", "land_weir", "land_weir_overflow"}
        assert s.flow_state()["overflow"]["flux"] == pytest.approx(0.015, rel=0.1)


def test_probes_start_hydrostatic_under_the_landside_level(sims):
    """CH2 and CH3 lie under the landside shoulder: their pore-water pressure starts at
    rho_w g (land - y) (the saturated mound's start head is the landside level as the lattice
    holds it: 0.17 m at dx = 0.01 m), within 3 %."""
    bw = Breakwater()
    pr = bw.probes()
    vals = sims["B1"].probe_values()
    land = sims["B1"].config["metadata"]["scour"]["land_level"]
    assert land == pytest.approx(0.17) and sims["B1"].config["metadata"]["scour"]["land_level_nominal"] == 0.175
    for name in ("CH2", "CH3"):
        y = pr[name][1]
        assert vals[name]["p"] == pytest.approx(1000 * 9.81 * (land - y), rel=0.03)
        assert vals[name]["porosity"] == pytest.approx(0.5, abs=0.01)


def test_gauges_start_at_the_two_levels(sims):
    """The level gauges sea and land read the filled seaside and landside levels (land 0.175 m,
    sea 0.175 m + h, each filled to the lattice row below it, a multiple of dx) within 0.1 dx."""
    dx = 0.01
    for c, h in (("A", 0.0), ("B1", 0.05), ("B2", 0.075)):
        lv = sims[c].gauge_levels()
        assert lv["land"] == pytest.approx(np.floor(0.175 / dx + 1e-9) * dx, abs=0.1 * dx), c
        assert lv["sea"] == pytest.approx(np.floor((0.175 + h) / dx + 1e-9) * dx, abs=0.1 * dx), c
        # the start-up weirs' crests sit at those levels, so the start levels are the held ones
        crest = {o["name"]: o["lo"][1] for o in sims[c].config["outflows"]}
        assert crest["sea_weir"] == pytest.approx(lv["sea"], abs=0.1 * dx), c
        assert crest["land_weir"] == pytest.approx(lv["land"], abs=0.1 * dx), c


def test_case_runs_stably_and_starts_at_rest():
    """Case B1 stepped for 0.03 s (before the overflow starts): no instability and the soil
    stays put (largest soil displacement below 0.1 dx)."""
    sim = scoursph.Simulation(CONFIG / "scour" / "B1.yaml")
    soil = sim.type == 3
    order = np.argsort(sim.id[soil])
    x0, y0 = sim.x[soil][order].copy(), sim.y[soil][order].copy()
    sim.advance_to(0.03)
    soil = sim.type == 3
    order = np.argsort(sim.id[soil])
    disp = np.hypot(sim.x[soil][order] - x0, sim.y[soil][order] - y0)
    assert disp.max() < 0.1 * 0.01
    assert sim.flow_state()["overflow"]["count"] == 0                       # overflow waits for t = 0.5 s


@pytest.mark.parametrize("override,key", [
    ("scour.spacing=-0.01", "scour"),
    ("scour.colour=red", "scour"),
    ("scour.breakwater.countermeasure=dyke", "breakwater.countermeasure"),
    ("scour.breakwater.slope=0", "breakwater.slope"),
    ("scour.head=0.2", "scour"),
    ("scour.overflow_flux=-0.01", "scour.overflow_flux"),
    ("scour.startup_end=0.8", "scour.startup_end"),                  # beyond the 0.5 s start-up
    ("scour.startup_factor=0.5", "scour.startup_factor"),            # the scour-case schema's bound
    ("scour.land_level=0.135", "landside level 0.135 m lies on the lattice line"),  # 0.13 m at 1 cm
])
def test_bad_case_names_the_key(override, key):
    with pytest.raises(ConfigError, match=key):
        scoursph.Simulation(CONFIG / "scour" / "B1.yaml", [override])


def test_no_overtopping_builds_without_the_jet():
    """overflow_flux = 0: the same scene and phases without the overflow emitter and its weir."""
    sim = scoursph.Simulation(CONFIG / "scour" / "B1.yaml", ["scour.overflow_flux=0"])
    assert set(sim.flow_state()) == {"sea_feed", "sea_weir", "land_weir"}


def test_scour_case_schema_documents_every_key():
    """schemas/scour_case.schema.yaml: every key of the scour section and of its breakwater has a
    type, a description and a default (x_toe and pile_depth: a default depending on other keys,
    described; sea_length and land_length: one default per reservoirs mode, described); every
    number a unit and a lower bound."""
    import jsonschema

    from scoursph.scene.breakwater import scour_case_schema, scour_defaults
    schema = scour_case_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    computed = {"x_toe", "pile_depth"}
    for section in (schema, schema["properties"]["breakwater"]):
        assert "required" in section and section["additionalProperties"] is False
        for key, p in section["properties"].items():
            assert p.get("type") and p.get("description"), key
            if p["type"] in ("number", "integer"):
                assert p.get("unit") and ("minimum" in p or "exclusiveMinimum" in p), key
            if key in ("sea_length", "land_length"):
                modes = schema["properties"]["reservoirs"]["enum"]
                assert "default" not in p and sorted(p["default_by_reservoirs"]) == sorted(modes), key
                assert all(f"{v} m with reservoirs = {m}" in " ".join(p["description"].split())
                           for m, v in p["default_by_reservoirs"].items()), key
                continue
            assert ("default" in p) != (key in computed), key
            if key in computed:
                assert "default" in p["description"], key
    assert scour_defaults()["breakwater"]["countermeasure"] == "none"
    assert scour_defaults()["sea_length"] == schema["properties"]["sea_length"]["default_by_reservoirs"][
        scour_defaults()["reservoirs"]]


def test_bad_case_key_is_a_config_error_of_the_cli(tmp_path, capsys):
    """The command line reports a bad scour key as scenes' errors are: `config error: scour.<key>: ...`."""
    from scoursph import cli
    rc = cli.main(["run", str(CONFIG / "scour" / "B1.yaml"), "--out", str(tmp_path), "--set", "scour.head=-0.1"])
    assert rc == 2
    assert "config error: scour.head: -0.1 is less than the minimum of 0" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_open_reservoirs_hold_the_levels_with_two_bands():
    """scour.reservoirs = open: an open boundary at each end (one kernel support of columns)
    holding the seaside level (extrapolated velocity) and the landside level (an outlet), no feed
    and no weirs, open sides, the water shorter (the schema's open sea_length and land_length):
    the same mound shifted to the new toe, the level gauges between band and toe; the default
    keeps the particle reservoirs.  Water too short for a kernel support between band and toe is
    refused naming the key."""
    over = ["scour.spacing=0.01"]
    base = scoursph.Simulation(REPO / "config" / "scour" / "B1.yaml", over)
    sim = scoursph.Simulation(REPO / "config" / "scour" / "B1.yaml", over + ["scour.reservoirs=open"])
    cfg, meta = sim.config, sim.config["metadata"]["scour"]
    dx = 0.01
    assert "open_boundaries" not in base.config and base.config["walls"]["left"]["type"] == "free_slip"
    assert [e["name"] for e in cfg["emitters"]] == ["overflow"] and cfg.get("outflows", []) == []
    sea, land = cfg["open_boundaries"]
    assert (sea["name"], sea["velocity"], sea["level"]) == ("sea", "extrapolated", meta["sea_level"])
    assert (land["name"], land["velocity"], land["level"]) == ("land", "outflow", meta["land_level"])
    assert sea["position"] == pytest.approx(3 * dx) and land["position"] == pytest.approx(cfg["domain"]["hi"][0] - 3 * dx)
    assert cfg["walls"]["left"]["type"] == cfg["walls"]["right"]["type"] == "open"
    shift = meta["x_profile"][0] - base.config["metadata"]["scour"]["x_profile"][0]
    assert meta["x_profile"][0] == pytest.approx(0.06) and shift == pytest.approx(-0.09)
    assert cfg["domain"]["hi"][0] == pytest.approx(meta["x_profile"][1] + 0.08)
    soil = lambda s_: np.sort(s_.x[s_.type == SOIL])  # noqa: E731 (the mound, moved with its toe)
    assert np.allclose(soil(sim), soil(base) + shift, atol=1e-12)
    assert sim.diagnostics()["n_fluid"] < 0.8 * base.diagnostics()["n_fluid"]
    for g in cfg["gauges"]:
        assert 3 * dx < g["x"] < meta["x_profile"][0] or meta["x_profile"][1] < g["x"] < land["position"], g
    buffer = sim.field("open_boundary")
    assert set(np.unique(buffer)) == {0, 1, 2}
    assert np.all(sim.x[buffer == 1] < 3 * dx) and np.all(sim.x[buffer == 2] > land["position"])
    for key, value in (("sea_length", 0.05), ("land_length", 0.05)):
        with pytest.raises(ConfigError, match=f"scour.{key}: with reservoirs = open .* kernel support"):
            scour_scene(dict(spacing=dx, reservoirs="open", **{key: value}))
