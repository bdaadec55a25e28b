"""Study configs (study.py): designs -> cases, case scenes, errors naming the study key; and
the reduction of case measurements (measure.py) with a missing case kept and listed."""
import math

import numpy as np
import pytest
import xarray as xr

from scoursph.errors import ConfigError
from scoursph.study.reduce import reduce_cases, summary_table, write_netcdf
from scoursph.study.design import Study, case_id, design_cases

from scenes import REPO

SCENE = str(REPO / "config" / "dam_break.yaml")


def study(**s):
    return {"study": dict(dict(name="t", scene=SCENE, set={}), **s), "measure": {"quantity": "dam_break_front"}}


def test_designs():
    ff = design_cases(dict(design="full_factorial", axes={"spacing": [0.02, 0.01], "av_alpha": [0.1, 0.2]}))
    assert list(ff) == ["dx0.02_alpha0.1", "dx0.02_alpha0.2", "dx0.01_alpha0.1", "dx0.01_alpha0.2"]
    oat = design_cases(dict(design="one_at_a_time", base={"spacing": 0.02, "av_alpha": 0.1},
                            axes={"spacing": [0.04, 0.02], "av_alpha": [0.1, 0.3]}))
    assert list(oat) == ["dx0.02_alpha0.1", "dx0.04_alpha0.1", "dx0.02_alpha0.3"]
    named = design_cases(dict(design="cases", cases={"A": {"head_difference": 0.0, "countermeasure": "none"}}))
    assert named == {"A": {"head_difference": 0.0, "countermeasure": "none"}}
    assert case_id({"countermeasure": "widen_raise", "head_difference": 0.05}) == "h0.05_cmwiden_raise"
    with pytest.raises(ConfigError, match="study.base: one_at_a_time needs a base value of av_alpha"):
        design_cases(dict(design="one_at_a_time", base={"spacing": 0.02}, axes={"av_alpha": [0.1]}))


def test_case_scenes_carry_axes_and_settings():
    st = Study(study(design="full_factorial", set={"time.end": 0.3}, axes={"spacing": [0.04], "cfl": [0.5]}))
    sc = st.scenes["dx0.04_cfl0.5"]
    assert sc["name"] == "dx0.04_cfl0.5" and sc["particles"]["spacing"] == 0.04 and sc["time"]["cfl"] == 0.5
    assert sc["time"]["end"] == 0.3
    assert st.axis_values("dx0.04_cfl0.5") == {"spacing": 0.04, "cfl": 0.5}
    st = Study(study(design="cases", cases={"a": {"spacing": 0.04}, "b": {"spacing": 0.04, "av_alpha": 0.3}}))
    assert st.axis_values("a") == {"spacing": 0.04, "av_alpha": 0.1}  # the scene's own value
    assert st.swept_axes() == ["av_alpha"]


def test_scene_refusals_name_the_study_key():
    with pytest.raises(ConfigError, match=r"^study.axes.head_difference: case dx0.04_h0.05: .*scour: unknown key"):
        Study(study(design="full_factorial", axes={"spacing": [0.04], "head_difference": [0.05]}))
    with pytest.raises(ConfigError, match=r"^study.set.time.end: "):
        Study(study(design="full_factorial", set={"time.end": -1}, axes={"spacing": [0.04]}))
    with pytest.raises(ConfigError, match=r"^study.cases.a: case a: .*kernel support"):
        Study(study(design="cases", cases={"a": {"spacing": 0.9}}))  # a kernel wider than the tank


def _case(tmp_path, name, spacing, status="completed", n=3):
    ds = xr.Dataset({"Z": (("time",), np.arange(n, dtype=float), {"units": "1", "long_name": "z/a"}),
                     "front_error": ((), 0.1 * spacing, {"units": "1", "long_name": "error"}),
                     "run_time": ((), 2.0, {"units": "s", "long_name": "run time"}),
                     "particles": ((), 100, {"units": "1", "long_name": "particles"}),
                     "steps": ((), 10, {"units": "1", "long_name": "steps"})},
                    coords={"time": ("time", np.arange(n) * 0.1, {"units": "s", "long_name": "time"}),
                            "spacing": ((), spacing, {"units": "m", "long_name": "particle spacing"})},
                    attrs=dict(case=name, status=status, message="boom" if status != "completed" else "",
                               quantity="dam_break_front"))
    return write_netcdf(ds, tmp_path / f"{name}.nc")


def test_reduce_keeps_failed_and_missing_cases(tmp_path):
    cases = {"a": {"spacing": 0.02}, "b": {"spacing": 0.01}, "c": {"spacing": 0.005}}
    paths = {"a": _case(tmp_path, "a", 0.02), "b": _case(tmp_path, "b", 0.01, "unstable", n=2)}
    ds = reduce_cases(paths, cases, study="t")
    assert ds["Z"].dims == ("case", "time") and list(ds["case"].values) == ["a", "b", "c"]
    assert list(ds["status"].values) == ["completed", "unstable", "missing"]
    assert ds["spacing"].attrs["units"] == "m" and ds["spacing"].values.tolist() == [0.02, 0.01, 0.005]
    assert ds["Z"].attrs["units"] == "1" and math.isnan(ds["Z"].sel(case="b").values[-1])
    rows = summary_table(ds)
    assert [r["status"] for r in rows] == ["completed", "unstable", "missing"]
    assert rows[1]["message"] == "boom" and "no measurement" in rows[2]["message"]
    assert rows[0]["particle_steps_per_s"] == 500.0 and math.isnan(rows[2]["front_error"])


def _scour_study(measure: dict) -> dict:
    return {"study": dict(name="t", scene=str(REPO / "config" / "scour" / "B1.yaml"), design="cases",
                          cases={"B1": {"head_difference": 0.05}}), "measure": measure}


@pytest.mark.parametrize("cfg, key", [
    (_scour_study({"quantity": "scour", "reference": "martin_moyce_1952_front.csv"}), "measure.reference"),
    (_scour_study({"quantity": "scour", "error_window": [0.4, 2.5]}), "measure.error_window"),
    (study(design="cases", cases={"a": {"spacing": 0.04}}) | {"measure": {"quantity": "dam_break_front",
                                                                          "bed_neighbours": 3}},
     "measure.bed_neighbours"),
    (_scour_study({"quantity": "scour", "bed_neighbours": 9}), "measure.bed_neighbours"),
    (_scour_study({"quantity": "erosion"}), "measure.quantity"),
], ids=["scour_reference", "scour_error_window", "dam_break_bed_neighbours", "bed_neighbours_range",
        "unknown_quantity"])
def test_measure_keys_belong_to_their_quantity(cfg, key):
    """The measure section takes the keys of its quantity only; each error names the key."""
    from scoursph.study.design import config_errors
    msg = config_errors(cfg)
    assert msg.startswith(key + ":"), msg


def test_measure_sections_of_both_quantities_are_valid():
    import jsonschema
    import yaml

    from scoursph.study.design import study_schema_text
    valid = jsonschema.Draft202012Validator(yaml.safe_load(study_schema_text())).is_valid
    assert valid(_scour_study({"quantity": "scour", "bed_neighbours": 3}))
    ok = study(design="cases", cases={"a": {"spacing": 0.04}})
    ok["measure"].update(reference="martin_moyce_1952_front.csv", error_window=[0.4, 1.2], t_bar=0.05)
    assert valid(ok)
