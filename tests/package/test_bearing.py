"""The bearing-capacity measurement against Prandtl (scoursph.measure.bearing.cohesive_prandtl,
used by tests/validation/test_bearing_capacity.py and the bench.accuracy case ``bearing``) and the
registry of the accuracy benchmark's cases, in seconds: the half/full domain choice, the
arithmetic of ratio, error and depth correction on a short run, the cases against the grids of
the study schema, and the table and figure of a result with the bearing case in it."""
import math

import numpy as np
import pytest
import yaml

from scoursph.bench import accuracy as bench_accuracy
from scoursph.bench.common import find
from scoursph.errors import ConfigError
from scoursph.measure.bearing import (COHESIVE, PRANDTL_NC, cohesive_prandtl, footing_width, half_domain, half_fits,
                                      surface_pressure)
from scoursph.scene.config import load_config


@pytest.mark.parametrize("dx, half", [(0.01, False), (0.005, True), (0.0025, True), (0.01 / 3, False)])
def test_half_domain_where_half_the_footing_is_on_the_lattice(dx, half):
    cfg = load_config(COHESIVE, [f"particles.spacing={dx!r}"])
    assert half_fits(cfg) is half
    assert footing_width(half_domain(cfg) if half else cfg) == pytest.approx(0.07, rel=1e-12)


def test_spacing_off_the_footing_lattice_is_refused():
    with pytest.raises(ConfigError, match="not on a lattice line"):
        load_config(COHESIVE, ["particles.spacing=0.007"])


def test_cohesive_prandtl_ratio_error_and_depth_correction(restore_threads):
    """A 5x faster push (0.1 m/s to 0.2 B in 0.14 s): the arithmetic on the measured curve, and
    a q_u near Prandtl's (within -5 % and +15 %: the window mean holds the embedment, and the
    faster push adds to the rate-dependent part; test_bearing_capacity.py)."""
    res = cohesive_prandtl(dx=0.01, overrides=["bodies.0.velocity=[0.0, -0.1]", "time.end=0.14"], threads=1)
    assert not res["half"] and res["width"] == pytest.approx(0.07, rel=1e-12)
    assert res["cohesion"] == 30e3 and res["prandtl"] == pytest.approx(PRANDTL_NC * 30e3, rel=1e-15)
    s, q = res["curve"]["s"] / res["width"], res["curve"]["q"]
    win = (s >= 0.1 - 1e-9) & (s <= 0.2 + 1e-9)
    assert win.sum() >= 20
    assert res["q_u"] == pytest.approx(q[win].mean(), rel=1e-12)
    assert res["ratio"] == pytest.approx(res["q_u"] / res["prandtl"], rel=1e-12)
    assert res["error"] == pytest.approx(abs(res["ratio"] - 1), rel=1e-12)
    assert res["depth_corrected"] == pytest.approx(res["ratio"] - 0.4 * s[win].mean(), rel=1e-12)
    assert 0.95 < res["ratio"] < 1.15
    k, q0 = np.polyfit(s[win], q[win] / res["prandtl"], 1)
    assert res["surface"] == pytest.approx(q0, rel=1e-9)
    assert res["surface_error"] == pytest.approx(abs(q0 - 1), rel=1e-9)


def test_surface_pressure_is_the_branch_at_zero_settlement():
    """On an exact line q = q0 (1 + 0.4 s/B) (Brinch Hansen's depth factor) the intercept is q0
    whatever the samples outside the window do; too few samples in the window are refused."""
    B, q0 = 0.07, 150e3
    s = np.linspace(0.0, 0.3, 301) * B
    q = q0 * (1 + 0.4 * s / B)
    q[s < 0.1 * B - 1e-9] = 0.5 * q0   # the elastic branch below the window does not count
    assert surface_pressure(s, q, B) == pytest.approx(q0, rel=1e-12)
    with pytest.raises(ValueError, match="fewer than 2 samples"):
        surface_pressure(s[:50], q[:50], B)


def test_accuracy_cases_match_the_schema_grids():
    """Each case has a grid under bench.accuracy in the study schema and each grid a case: adding
    a case is its function and its grid."""
    schema = yaml.safe_load(open(find(None, "config/schemas/config.schema.yaml")))
    grids = schema["properties"]["bench"]["properties"]["accuracy"]["properties"]
    assert set(grids) == set(bench_accuracy.CASES)
    assert bench_accuracy.CASES["bearing"][0] is bench_accuracy.bearing
    assert bench_accuracy.CASES["darcy"][0] is bench_accuracy.darcy
    dxs = grids["bearing"]["default"]
    assert len(dxs) >= 3
    for dx in dxs:   # every default spacing builds the scene (footing on the lattice)
        load_config(COHESIVE, [f"particles.spacing={dx!r}"])


def test_accuracy_table_and_figure_with_the_bearing_case(tmp_path):
    runs = [dict(spacing=dx, particles=n, steps=10, wall_s=w, error=e, status="ok")
            for dx, n, w, e in [(0.01, 579, 3.0, 0.037), (0.005, 1065, 12.0, 0.077), (0.0025, 4074, 90.0, 0.075)]]
    runs.append(dict(spacing=0.00125, particles=None, steps=None, wall_s=math.nan, error=math.nan,
                     status="unstable: test"))
    ok = runs[:3]
    order = bench_accuracy.observed_order([r["spacing"] for r in ok], [r["error"] for r in ok])
    assert order < 0   # the error against Prandtl grows from 0.01 to 0.005 m (module docstring)
    result = dict(cases=dict(bearing=dict(error_norm=bench_accuracy.CASES["bearing"][1], runs=runs,
                                          observed_order=order)))
    table = bench_accuracy.accuracy_table(result)
    assert table.count("| bearing |") == 4 and "unstable: test" in table
    assert len(bench_accuracy.accuracy_rows(result)) == 4
    png = bench_accuracy.accuracy_figure(result, tmp_path / "a.png")
    assert png.stat().st_size > 0
