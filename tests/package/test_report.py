"""The study report (report.py): the summary table in the user's units (scour depth and width
in cm, spacing in mm, gradients to 3 significant figures) and the cases' resolution."""
import csv

import xarray as xr

from scoursph.study.report import write_markdown_report


def test_report_shows_cm_three_figures_and_resolution(tmp_path):
    cases = ["A", "B1"]
    ds = xr.Dataset(
        dict(SD_max=("case", [0.0071, 0.0123], dict(units="m", long_name="maximum scour depth")),
             i_y_max=("case", [0.258765, 0.30012], dict(units="1", long_name="maximum vertical gradient")),
             particle_spacing=("case", [0.005, 0.005], dict(units="m", long_name="particle spacing")),
             particles=("case", [10400, 10412], dict(units="1", long_name="number of particles"))),
        coords=dict(case=cases, head_difference=("case", [0.0, 0.05], dict(units="m", long_name="head"))))
    nc = tmp_path / "study.nc"
    ds.to_netcdf(nc, engine="h5netcdf")
    rows = [dict(case=c, head_difference=f"{h:.6g}", status="completed", SD_max=f"{sd:.6g}",
                 i_y_max=f"{i:.6g}", particle_spacing="0.005", particles=str(n), message="")
            for c, h, sd, i, n in zip(cases, [0.0, 0.05], ds["SD_max"].values, ds["i_y_max"].values,
                                      ds["particles"].values)]
    summary = tmp_path / "summary.csv"
    with summary.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    md = write_markdown_report(summary, nc, [], tmp_path / "report.md",
                               dict(name="t", scene="config/scour/B1.yaml", design="cases")).read_text()
    header = next(line for line in md.splitlines() if line.startswith("| case"))
    assert header == ("| case | head_difference [cm] | status | SD_max [cm] | i_y_max | particle_spacing [mm] "
                      "| particles |")
    assert "| A | 0.00 | completed | 0.710 | 0.259 | 5.00 | 10,400 |" in md
    assert "| B1 | 5.00 | completed | 1.23 | 0.300 | 5.00 | 10,412 |" in md
    assert "Particle spacing 5 mm; 10,400 to 10,412 particles per case" in md
