"""The root attributes of an HDF5 output (core/output_hdf5.c, write_params) record every member of
struct sph_params, so a run's file holds every parameter its result depends on.

The members are the rows of core/params_table.h (read here as text, independently of the C
build), and the struct the cffi binding was compiled with must have exactly these members;
a member without an attribute, or an attribute with another value than the run used, fails
here.  Attribute names are the member names (ATTR_NAME maps the ones that differ: none so
far), an array member is one 1-D attribute of its length."""
import re

import h5py
import numpy as np
import pytest

import scoursph
from scoursph import _core

from scenes import REPO, footing_scene, seepage_box, tank_scene

TABLE = REPO / "core" / "params_table.h"
ATTR_NAME: dict[str, str] = {}          # member -> attribute, only where they differ
ROW = re.compile(r"^SPH_PARAM\(\s*(int|double)\s*,\s*(\w+)\s*,\s*(\d+)\s*,", re.M)


def header_members():
    """(name, C type, length or None) of every row of params_table.h, in order."""
    text = re.sub(r"/\*.*?\*/", " ", TABLE.read_text(), flags=re.S)
    rows = [(name, ctype, None if n == "1" else int(n)) for ctype, name, n in ROW.findall(text)]
    assert len(rows) == text.count("SPH_PARAM("), "params_table.h: a row this test cannot read"
    return rows


MEMBERS = header_members()


def test_header_parse_matches_the_compiled_struct():
    """The table is what the compiler sees: the binding's struct has the same members, types
    and array lengths, in the same order."""
    fields = _core.ffi.typeof("struct sph_params").fields
    compiled = []
    for name, f in fields:
        t = f.type
        if t.kind == "array":
            compiled.append((name, t.item.cname, t.length))
        else:
            compiled.append((name, t.cname, None))
    assert MEMBERS == compiled
    assert len(MEMBERS) >= 50 and ("soil_substeps", "int", None) in MEMBERS


def run_attrs(cfg, tmp_path):
    sim = scoursph.Simulation(cfg)
    path = sim.run(out=tmp_path)
    with h5py.File(path, "r") as f:
        attrs = {k: f.attrs[k] for k in f.attrs}
    return sim, attrs


def coupled_scene():
    cfg = seepage_box(end=0.001)
    cfg["time"]["soil_substeps"] = 4
    return cfg


SCENES = {
    "water": lambda: tank_scene(spacing=0.05, end=0.01, interval=0.01),
    "coupled": coupled_scene,
    "footing": lambda: footing_scene(end=0.001),
}


@pytest.fixture(scope="module", params=sorted(SCENES))
def scene_run(request, tmp_path_factory):
    sim, attrs = run_attrs(SCENES[request.param](), tmp_path_factory.mktemp(request.param))
    return request.param, sim, attrs


def test_every_member_is_an_attribute(scene_run):
    name, sim, attrs = scene_run
    missing, bad = [], []
    for member, ctype, length in MEMBERS:
        key = ATTR_NAME.get(member, member)
        if key not in attrs:
            missing.append(key)
            continue
        v = np.asarray(attrs[key])
        kind_ok = v.dtype.kind in "iu" if ctype in ("int", "long") else v.dtype.kind == "f"
        if not kind_ok or v.shape != (() if length is None else (length,)):
            bad.append(f"{key}: {v.dtype} {v.shape}, member {ctype}{'' if length is None else [length]}")
    assert not missing, f"{name} scene: sph_params members not written by write_params: {missing}"
    assert not bad, f"{name} scene: attributes of the wrong type or shape: {bad}"


def expected_params(sim):
    """The parameters the engine ran with: sph_params_default, the scene's values
    (Simulation.params) over them, and what sph_configure derives from unset members (api.c)."""
    p = _core.ffi.new("struct sph_params *")
    _core.lib.sph_params_default(p)
    want = {}
    for member, _, length in MEMBERS:
        v = getattr(p, member)
        want[member] = [v[i] for i in range(length)] if length else v
    want.update(sim.params)
    if want["repulsive_r0"] <= 0:
        want["repulsive_r0"] = want["dx"]
    if want["repulsive_d"] <= 0:
        want["repulsive_d"] = 0.025 * want["c0"] * want["c0"]
    return want


def test_attributes_hold_the_run_parameters(scene_run):
    """Every member's attribute holds the value the run used, bitwise."""
    name, sim, attrs = scene_run
    for member, value in expected_params(sim).items():
        key = ATTR_NAME.get(member, member)
        got = np.asarray(attrs[key]).ravel()
        want = np.asarray(value, dtype=got.dtype).ravel()
        assert np.array_equal(got, want), (name, member, got, want)


def test_values_round_trip(scene_run):
    name, sim, attrs = scene_run
    if name == "coupled":
        assert attrs["soil_substeps"] == 4 and attrs["seepage"] == 1 and attrs["soil"] == 1
        assert attrs["seepage_porosity"] == pytest.approx(0.4, rel=1e-15)
        assert attrs["seepage_k"] == pytest.approx(1e-2, rel=1e-15)      # 1 cm/s
    elif name == "water":
        # soil, coupling and stepping members are written in a water scene too (their defaults)
        assert attrs["soil"] == 0 and attrs["seepage"] == 0 and attrs["soil_substeps"] in (0, 1)
        assert "soil_E" in attrs and "water_body_force" in attrs and attrs["n_bodies"] == 0
        assert attrs["n_emitters"] == 0 and attrs["n_outflows"] == 0
    else:
        assert attrs["n_bodies"] == 1 and attrs["soil"] == 1
