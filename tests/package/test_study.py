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


def test_members_are_runs_with_their_perturbation():
    """study.members = 3: runs <case>_m0..2; a scour scene's start-up spread evenly over its
    nominal +- startup_jitter, the lattice jitter seeded seed + k; a dam break jittered only in
    its lattice (a start-up jitter given for it is refused naming the key); one member: the case
    itself, unperturbed."""
    sc = _scour_study({"quantity": "scour"})
    sc["study"].update(members=3, member_perturbation=dict(startup_jitter=0.02, lattice_jitter=0.1, seed=5))
    st = Study(sc)
    assert list(st.runs) == ["B1_m0", "B1_m1", "B1_m2"] and st.case_of("B1_m2") == "B1"
    starts = [st.scenes[r]["metadata"]["scour"]["overflow_start"] for r in st.runs]
    assert starts == pytest.approx([0.48, 0.50, 0.52])
    assert [st.scenes[r]["particles"]["jitter"] for r in st.runs] == [dict(amplitude=0.1, seed=s) for s in (5, 6, 7)]
    assert st.member_info["B1_m0"] == dict(member=0, seed=5, startup_offset=pytest.approx(-0.02))
    assert st.axis_values("B1_m1") == st.axis_values("B1") and st.scenes["B1_m1"]["name"] == "B1_m1"
    db = Study(study(design="cases", cases={"a": {"spacing": 0.04}}, members=2))
    assert list(db.runs) == ["a_m0", "a_m1"] and db.scenes["a_m1"]["particles"]["jitter"] == dict(amplitude=0.1, seed=1)
    with pytest.raises(ConfigError, match="^study.member_perturbation.startup_jitter: only a scour scene"):
        Study(study(design="cases", cases={"a": {"spacing": 0.04}}, members=2,
                    member_perturbation=dict(startup_jitter=0.01)))
    one = Study(study(design="cases", cases={"a": {"spacing": 0.04}}))
    assert list(one.runs) == ["a"] and "jitter" not in one.scenes["a"]["particles"]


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
    assert ds["Z"].dims == ("case", "member", "time") and list(ds["case"].values) == ["a", "b", "c"]
    assert ds.sizes["member"] == 1 and list(ds["status"].values) == ["completed", "unstable", "missing"]
    assert ds["spacing"].attrs["units"] == "m" and ds["spacing"].values.tolist() == [0.02, 0.01, 0.005]
    assert ds["Z"].attrs["units"] == "1" and math.isnan(ds["Z"].sel(case="b").values[0, -1])
    rows = summary_table(ds)
    assert [r["status"] for r in rows] == ["completed", "unstable", "missing"]
    assert rows[1]["message"] == "boom" and "no measurement" in rows[2]["message"]
    assert rows[0]["particle_steps_per_s"] == 500.0 and math.isnan(rows[2]["front_error"])
    assert not any(k.endswith(("_std", "_ci_lo", "_mean")) for k in rows[0])    # one member: no statistics


def _member(tmp_path, name, k, error, t0=0.0, status="completed", spacing=0.01):
    p = _case(tmp_path, f"{name}_m{k}", spacing, status)
    with xr.open_dataset(p, engine="h5netcdf") as f:
        ds = f.load()
    ds["front_error"] = ((), error, ds["front_error"].attrs)
    ds = ds.assign_coords(time=("time", ds["time"].values + t0, ds["time"].attrs))
    ds["Z"] = ds["Z"] + k
    ds.attrs.update(case=name, member=k, member_seed=k, member_startup_offset=t0)
    return write_netcdf(ds, tmp_path / f"{name}_m{k}.nc")


def test_reduce_stacks_members_with_their_statistics(tmp_path):
    """Three members of case a (front_error 1, 2, 4; Z shifted by k, the last member's frames
    0.05 s later), two of b, one of them unstable: dims (case, member, time), the members on the
    first member's times, mean, std and the t interval over the completed members only, CF
    attributes, the summary's row per case with the statistics."""
    from scoursph.study.statistics import ensemble_summary
    paths = {"a_m0": _member(tmp_path, "a", 0, 1.0), "a_m1": _member(tmp_path, "a", 1, 2.0),
             "a_m2": _member(tmp_path, "a", 2, 4.0, t0=0.05),
             "b_m0": _member(tmp_path, "b", 0, 1.0), "b_m1": _member(tmp_path, "b", 1, 9.0, status="unstable")}
    runs = {"a_m0": ("a", 0), "a_m1": ("a", 1), "a_m2": ("a", 2), "b_m0": ("b", 0), "b_m1": ("b", 1)}
    ds = reduce_cases(paths, {"a": {"spacing": 0.01}, "b": {"spacing": 0.01}}, study="t", runs=runs)
    assert ds["Z"].dims == ("case", "member", "time") and ds.sizes["member"] == 3
    assert list(ds["status"].values) == ["completed", "1 of 2 members completed"]
    assert ds["member_status"].sel(case="b").values.tolist()[:2] == ["completed", "unstable"]
    z2 = ds["Z"].sel(case="a", member=2).values                    # Z = 2 + (t - 0.05) / 0.1 on a's times
    assert z2[1] == pytest.approx(2.5) and math.isnan(z2[0])
    want = ensemble_summary([1.0, 2.0, 4.0])
    got = {s: float(ds[f"front_error_{s}"].sel(case="a")) for s in ("mean", "std", "ci_lo", "ci_hi")}
    assert got == pytest.approx({s: want[s] for s in got})
    assert float(ds["front_error_mean"].sel(case="b")) == 1.0          # the unstable member left out
    assert math.isnan(float(ds["front_error_std"].sel(case="b")))
    assert ds["Z_mean"].dims == ("case", "time") and ds["Z_mean"].attrs["cell_methods"] == "member: mean"
    assert ds["front_error_std"].attrs["cell_methods"] == "member: standard_deviation"
    assert "boot" not in " ".join(ds.data_vars)                        # fewer than 5 members
    rows = summary_table(ds)
    assert rows[0]["front_error"] == pytest.approx(7.0 / 3.0) and rows[0]["front_error_ci_hi"] == pytest.approx(want["ci_hi"])
    assert "front_error_mean" not in rows[0]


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


def test_pairs_compared_with_welch_and_reported_as_trends(tmp_path):
    """compare [[b, a], [c, a]]: b's members clearly above a's (higher), c's overlapping a's
    (not resolved); study.nc over pair with the difference, its Welch interval and the verdict;
    the report opens with the trend table and a sentence per row; an unknown case in compare is
    refused naming the key."""
    from scoursph.study.report import trend_lines
    from scoursph.study.statistics import welch_difference
    errs = {"a": [1.0, 1.2, 1.1], "b": [2.0, 2.2, 2.1], "c": [1.0, 1.3, 1.15]}
    paths, runs = {}, {}
    for c, vals in errs.items():
        for k, e in enumerate(vals):
            paths[f"{c}_m{k}"], runs[f"{c}_m{k}"] = _member(tmp_path, c, k, e), (c, k)
    ds = reduce_cases(paths, {c: {"spacing": 0.01} for c in errs}, study="t", runs=runs, compare=[["b", "a"], ["c", "a"]])
    assert list(ds["pair"].values) == ["b - a", "c - a"]
    want = welch_difference(errs["a"], errs["b"])
    assert float(ds["front_error_diff"][0]) == pytest.approx(want["diff"])
    assert (float(ds["front_error_diff_lo"][0]), float(ds["front_error_diff_hi"][0])) == pytest.approx((want["lo"], want["hi"]))
    assert list(ds["front_error_verdict"].values) == ["higher", "not resolved"]
    assert "run_time_diff" not in ds and "particles_verdict" not in ds           # costs are not compared
    text = "\n".join(trend_lines(ds))
    assert text.startswith("## Trends") and "| b - a | front_error | +1.00 |" in text
    assert "- b - a: the error is higher in b than in a, by +1.00" in text
    assert "- c - a: the error of c and a are not told apart" in text
    assert "| b - a |" not in "\n".join(trend_lines(reduce_cases(paths, {c: {"spacing": 0.01} for c in errs},
                                                                 runs=runs)))
    with pytest.raises(ConfigError, match=r"^study.compare\[0\]: 'X' is not a case"):
        Study(study(design="cases", cases={"a": {"spacing": 0.04}}, compare=[["X", "a"]]))


def _scour_member(tmp_path, case, k, depth):
    t = np.linspace(-0.2, 0.5, 15)
    grow = np.clip(t, 0, None) * depth
    m, one = {"units": "m", "long_name": "scour depth"}, {"units": "1", "long_name": "gradient"}
    ds = xr.Dataset({"SD": (("time",), grow, m), "SW": (("time",), 2 * grow, dict(m, long_name="scour width")),
                     "i_x": (("time",), 0.2 + 0.01 * k + 0 * t, one), "i_y": (("time",), 0.1 + 0.01 * k + 0 * t, one),
                     "SD_max": ((), grow.max(), m), "SW_max": ((), 2 * grow.max(), m),
                     "i_x_max": ((), 0.2 + 0.01 * k, one), "i_y_max": ((), 0.1 + 0.01 * k, one),
                     "run_time": ((), 2.0, {"units": "s", "long_name": "run time"}),
                     "particles": ((), 100, {"units": "1", "long_name": "particles"}),
                     "steps": ((), 10, {"units": "1", "long_name": "steps"})},
                    coords={"time": ("time", t, {"units": "s", "long_name": "time since overtopping"})},
                    attrs=dict(case=case, member=k, status="completed", message="", quantity="scour", study="t"))
    return write_netcdf(ds, tmp_path / f"{case}_m{k}.nc")


def test_scour_figures_draw_means_with_bands_and_error_bars(tmp_path):
    """The scour figures of a study with three members per case: every figure drawn (the bands
    and error bars from the members' intervals), and with one member (no intervals) too."""
    from scoursph.study.plots import study_figures
    for members in (3, 1):
        paths, runs = {}, {}
        for c, depth in (("A", 0.01), ("B1", 0.02)):
            for k in range(members):
                r = f"{c}_m{k}"
                paths[r], runs[r] = _scour_member(tmp_path, c, k, depth * (1 + 0.1 * k)), (c, k)
        nc = write_netcdf(reduce_cases(paths, {"A": {"head_difference": 0.0}, "B1": {"head_difference": 0.05}},
                                       study="t", runs=runs), tmp_path / f"study{members}.nc")
        names = ("scour_series", "scour_sd_sw", "gradients", "scour_extremes")
        out = study_figures(nc, None, {n: tmp_path / f"{n}_{members}.png" for n in names})
        assert len(out) == 4 and all(p.stat().st_size > 10_000 for p in out), out


def test_convergence_with_spacing_in_the_report(tmp_path):
    """Three spacings of one case (3 members each) and one other case: the report's convergence
    table over the three, coarsest first, the relative change to each finer spacing, and the
    verdict on the finest two (agree: their member values overlap)."""
    from scoursph.study.report import convergence_lines
    vals = {"c1": (0.04, [3.0, 3.1, 2.9]), "c2": (0.02, [2.0, 2.1, 1.9]), "c3": (0.01, [1.8, 2.1, 1.8]),
            "other": (0.01, [5.0, 5.0, 5.1])}
    paths, runs = {}, {}
    for c, (dx, errs) in vals.items():
        for k, e in enumerate(errs):
            paths[f"{c}_m{k}"], runs[f"{c}_m{k}"] = _member(tmp_path, c, k, e, spacing=dx), (c, k)
    cases = {c: {"spacing": dx, "av_alpha": 0.3 if c == "other" else 0.1} for c, (dx, _) in vals.items()}
    ds = reduce_cases(paths, cases, runs=runs)
    text = "\n".join(convergence_lines(ds))
    assert text.startswith("## Convergence with spacing") and "Cases c1, c2, c3 (av_alpha = 0.1)" in text
    assert "other" not in text                                   # a case alone at its axis values
    row = next(ln for ln in text.splitlines() if ln.startswith("| front_error |"))
    assert "| 3.00 [" in row and row.endswith("| -50 %, -5 % |"), row  # (2 - 3) / 2, (1.9 - 2) / 1.9
    assert "- front_error: the finest two spacings agree within their intervals" in text
    assert convergence_lines(reduce_cases({"a": _case(tmp_path, "a", 0.02)}, {"a": {"spacing": 0.02}})) == []
