"""The smoke study (config/smoke.yaml) and the two-case scour smoke study
(config/smoke_scour.yaml) from start to finish, each in a copy of the project that has nothing
beside it (isolated_repo), the HTML report, and a study with a case that goes unstable
(reported as failed in the summary, the others finish)."""
import csv

import numpy as np
import pytest
import xarray as xr

from scoursph.study.design import Study

from .conftest import REPO, snakemake, study_config

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`


def read_csv(p):
    with open(p, newline="") as f:
        return list(csv.DictReader(f))


def test_smoke_study_end_to_end(smoke_run, isolated_repo):
    cfg, r = smoke_run.cfg, smoke_run.result
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    res = smoke_run.workdir / "results"
    cases = list(Study(cfg, REPO).cases)
    with xr.open_dataset(res / "study.nc", engine="h5netcdf") as ds:
        assert list(ds["case"].values) == cases
        assert ds["Z"].dims == ("case", "member", "time") and ds.sizes["time"] == 16 and ds.sizes["member"] == 1
        for v in ("front", "Z", "T", "ekin", "max_rho_err", "front_error", "run_time", "particles", "steps"):
            assert "units" in ds[v].attrs and "long_name" in ds[v].attrs, v
        for a in ("spacing", "av_alpha"):
            assert ds[a].dims == ("case",) and ds[a].attrs["units"] in ("m", "1")
        assert ds["spacing"].attrs["units"] == "m"
        assert set(ds["status"].values) == {"completed"}
        assert np.all(np.isfinite(ds["front_error"].values)) and np.all(ds["front_error"].values < 0.2)
        assert np.all(ds["Z"].isel(time=-1).values > 1.5)  # the front moved out
    rows = read_csv(res / "summary.csv")
    assert [r["case"] for r in rows] == cases
    assert all(float(r["run_time"]) > 0 and int(r["particles"]) > 300 for r in rows)
    for name in ("front", "sensitivity", "convergence"):
        assert (res / "figures" / f"{name}.png").stat().st_size > 10_000, name
    md = (res / "report.md").read_text()
    assert "| dx0.04_alpha0.1 |" in md and "figures/front.png" in md
    for c in cases:  # each case's scene can be rerun by hand
        assert (res / "cases" / c / "config.yaml").read_text().startswith(f"# case {c} of study smoke")
        assert not (res / "cases" / c / f"{c}.ckpt").exists()
    assert (res / "logs" / "simulate" / f"{cases[0]}.log").read_text().count("wall time:") == 1
    assert (res / "benchmarks" / "simulate" / f"{cases[0]}.tsv").exists()
    r = snakemake(smoke_run.workdir, cfg, "--report", "results/report.html", repo=isolated_repo)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert (res / "report.html").stat().st_size > 100_000


def test_failed_case_is_listed_in_the_summary(need_snakemake, tmp_path):
    """c0 = 2 v_max: the collapse compresses the water past stop.max_density_error, the engine
    stops the run, and the case stays in study.nc and summary.csv with its diagnostic."""
    cfg = study_config()
    cfg["study"] = dict(cfg["study"], design="cases", axes={},
                        cases={"ok": {"spacing": 0.06}, "too_soft": {"spacing": 0.06, "sound_speed_factor": 2.0}})
    cfg["study"].pop("base")
    r = snakemake(tmp_path, cfg, "results/summary.csv", "results/report.md")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    rows = {r["case"]: r for r in read_csv(tmp_path / "results" / "summary.csv")}
    assert rows["ok"]["status"] == "completed"
    assert rows["too_soft"]["status"] == "unstable"
    assert "max_density_error" in rows["too_soft"]["message"]
    md = (tmp_path / "results" / "report.md").read_text()
    assert "**too_soft**: unstable" in md
    with xr.open_dataset(tmp_path / "results" / "study.nc", engine="h5netcdf") as ds:
        assert list(ds["status"].values) == ["completed", "unstable"]
        assert np.isnan(ds["Z"].sel(case="too_soft", member=0).values[-1])  # stopped early: no later frames


def test_scour_smoke_study_end_to_end(need_snakemake, isolated_repo, tmp_path):
    """The scour pipeline (config/smoke_scour.yaml: cases A and B1 at 0.02 m, 0.3 s, two members
    each): per-run netCDF with the scour series and gradients, study.nc over (case, member, time)
    with the axes as coordinates and the members' statistics, the summary with SD_max, SW_max and
    (i_y)_max and their intervals, every figure and each case's first member's snapshot."""
    cfg = study_config(isolated_repo / "config" / "smoke_scour.yaml", isolated_repo)
    r = snakemake(tmp_path, cfg, repo=isolated_repo)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    res = tmp_path / "results"
    with xr.open_dataset(res / "cases" / "B1_m1" / "measure.nc", engine="h5netcdf") as ds:
        assert ds.attrs["case"] == "B1" and ds.attrs["member"] == 1 and ds.attrs["member_seed"] == 1
        assert ds.attrs["countermeasure"] == "none" and ds.attrs["head"] == 0.05
        assert ds["z_s"].dims == ("time", "x") and ds["p"].dims == ("time", "probe")
        assert list(ds["probe"].values) == ["CH1", "CH2", "CH3", "CH4"]
        assert list(ds["gauge"].values) == ["sea", "land"] and ds["level"].attrs["units"] == "m"
        # the measured head difference of the held levels, 0.05 m on the 0.02 m lattice (0.06 filled)
        assert ds["level_difference"].dims == ("time",)
        assert np.nanmedian(ds["level_difference"].values) == pytest.approx(0.05, abs=0.02)
    with xr.open_dataset(res / "study.nc", engine="h5netcdf") as ds:
        assert list(ds["case"].values) == ["A", "B1"]
        for v in ("SD", "SW", "i_x", "i_y", "SD_max", "SW_max", "i_y_max", "z_s", "p", "run_time", "particles"):
            assert "units" in ds[v].attrs and "long_name" in ds[v].attrs, v
        assert ds["SD"].dims == ("case", "member", "time") and ds.sizes["member"] == 2
        assert ds["SD_mean"].dims == ("case", "time") and ds["SD_max_ci_lo"].dims == ("case",)
        assert ds["SD_max_std"].attrs["cell_methods"] == "member: standard_deviation"
        assert ds["member_startup_offset"].sel(case="B1").values.tolist() == pytest.approx([-0.02, 0.02])
        assert list(ds["head_difference"].values) == [0.0, 0.05]
        assert ds["head_difference"].attrs["units"] == "m"
        assert list(ds["countermeasure"].values) == ["none", "none"]
        assert set(ds["status"].values) == {"completed"}
        assert np.all(np.isfinite(ds["i_y"].values)) and np.all(np.isfinite(ds["SD"].values))
    rows = {r["case"]: r for r in read_csv(res / "summary.csv")}
    assert set(rows) == {"A", "B1"} and all(r["status"] == "completed" for r in rows.values())
    for r in rows.values():
        assert float(r["SD_max"]) >= 0 and float(r["SW_max"]) >= 0 and np.isfinite(float(r["i_y_max"]))
        assert float(r["i_y_max_ci_lo"]) <= float(r["i_y_max"]) <= float(r["i_y_max_ci_hi"])
    for name in ("scour_series", "scour_sd_sw", "gradients", "scour_extremes", "sensitivity", "snapshots/A_m0",
                 "snapshots/B1_m0"):
        assert (res / "figures" / f"{name}.png").stat().st_size > 10_000, name
    md = (res / "report.md").read_text()
    assert "| B1 |" in md and "figures/snapshots/B1_m0.png" in md
