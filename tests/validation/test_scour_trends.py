"""The breakwater scour cases (config/scour/{A,B1,B2,C,D}.yaml, scoursph.scene.breakwater) run as
shipped, at the CI-sized spacing dx = 0.01 m (0.5 s of seepage start-up, 2.0 s of overtopping),
against the trends the study found in both its experiment and its SPH (the scour issue):

* SD_max and SW_max grow with the head difference h: A (0) < B1 (5 cm) < B2 (7.5 cm);
* the countermeasures C (widened, raised shoulder) and D (C + sheet pile) lower SD_max below B1;
* the sheet pile narrows the scour: SW_max(D) < SW_max(C);
* (i_y)_max, the upward hydraulic gradient under the shoulder, is lower for C and D than for
  B1 and lower for A than for B1.

The reference is the study's qualitative result, so the checks are orderings.  At dx = 0.01 m
the soil surface moves in steps of about one particle (1 cm) and the study's differences are
fractions of that (SD_max +0.28 cm from A to B1 and +0.03 cm from B1 to B2; SW_max +0.4 and
+1.2 cm), so an ordering counts as shown only when it holds by more than the resolution's
noise: Delta d/4 for SD and SW, and 0.02 for the gradients (their scatter in the steady
seepage phase).  The engine is deterministic, so each outcome is repeatable; the orderings this
resolution does not reproduce are strict xfails whose reasons say why (the assertion message
and the module fixture's table print the values of the run; a change that makes one pass shows
up as XPASS).  The one ordering that a single particle decides differently between machines is
a non-strict xfail.  The cases, and B1 without the overtopping jet (the mound under seepage
alone), run two at a time on one thread each, with the shipped 4 soil substeps per step.
"""
import numpy as np
import pytest

from scoursph.scene.breakwater import Breakwater
from scoursph.engine.reader import open_run

from .scour_runs import run_cases, start_up_mean

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

CASES = ("A", "B1", "B2", "C", "D")
# the five cases as shipped, and B1's seepage without the overtopping (same phases, no jet)
RUNS = {**{c: (c, ()) for c in CASES}, "B1_no_jet": ("B1", ("--set", "scour.overflow_flux=0"))}
DX = 0.01
TOL = {"SD_max": 0.25 * DX, "SW_max": 0.25 * DX, "i_y_max": 0.02, "i_y_seepage": 0.02}   # [m], [1]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    res = run_cases(tmp_path_factory.mktemp("scour"), RUNS)  # the sixth run fills the last pair's idle slot
    print("\nscour cases at dx = 0.01 m:\n" + "\n".join(
        f"  {c:>2}: SD_max {100 * float(d.SD_max):5.2f} cm  SW_max {100 * float(d.SW_max):5.2f} cm  "
        f"i_y_max {float(d.i_y_max):6.3f}  i_x_max {float(d.i_x_max):6.3f}  i_y seepage {seepage_iy(d):6.3f}"
        for c, d in res.items()))
    return res


def seepage_iy(ds) -> float:
    """i_y at the end of the steady seepage phase (mean over its last 0.2 s)."""
    return start_up_mean(ds, "i_y")


def value(runs, case, var):
    return seepage_iy(runs[case]) if var == "i_y_seepage" else float(runs[case][var])


def lower(runs, var, low, high):
    """low's var lies below high's by more than the resolution's noise."""
    a, b = value(runs, low, var), value(runs, high, var)
    assert a < b - TOL[var], f"{var}: {low} = {a:.4g} is not below {high} = {b:.4g} by {TOL[var]}"


def test_cases_complete_with_steady_seepage_before_overtopping(runs):
    """Phase 1 reaches a steady seepage: i_x and i_y under the shoulder change by less than 5 %
    (or 0.01) over the last 0.2 s before the overtopping starts (the issue's criterion)."""
    for case, ds in runs.items():
        assert ds.attrs["status"] == "completed", case
        phase1 = ds.sel(time=slice(-0.2 - 1e-9, 0.0))
        for var in ("i_x", "i_y"):
            v = phase1[var].values
            assert abs(v[-1] - v[0]) < max(0.01, 0.05 * abs(v[-1])), (case, var, v)


def test_without_the_jet_the_mound_stands_under_the_seepage(runs):
    """B1's head difference alone (scour.overflow_flux = 0, the same 0.5 + 2.0 s): the landside
    slope (1 : 1.5, 33.7 deg against phi = 38 deg, so a factor of safety tan(phi)/tan(beta) = 1.17
    without seepage) stands under the seepage, and the scour of the cases is the jet's: SD_max
    below dx/4 and no scour width."""
    ds = runs["B1_no_jet"]
    assert ds.attrs["status"] == "completed"
    assert float(ds.SD_max) < 0.25 * DX and float(ds.SW_max) == 0.0, (float(ds.SD_max), float(ds.SW_max))


def test_landside_level_is_held_during_the_overtopping(runs):
    """The lowered landside weir takes over at the overtopping: the landside level (99th
    percentile of the water between the mound's landside toe and the weir, 2 cm from each, +
    dx/2) stays within dx of its start over the whole run, in every case."""
    for case, ds in runs.items():
        run = open_run(ds.attrs["source"])
        x_toe = Breakwater(**run.config["metadata"]["scour"]["breakwater"]).x_toe_land
        levels = []
        for k in range(0, len(run), 5):
            fr = run.frame(k)
            x_weir = run.config["domain"]["hi"][0] - 6 * DX
            w = (fr["type"].values == 0) & (fr["x"].values > x_toe + 0.02) & (fr["x"].values < x_weir - 0.02)
            levels.append(np.percentile(fr["y"].values[w], 99) + 0.5 * DX)
        assert max(abs(lv - levels[0]) for lv in levels) <= DX + 1e-9, (case, np.round(levels, 4))


# Why some orderings are not reproduced at dx = 0.01 m: SW_max and the steady gradients move
# little from one change of the run to the next, but SD_max and (i_y)_max are single events at
# this spacing.  SD_max is set by single particles leaving or refilling the edge column (SD(t)
# jumps by about one particle and falls back), and (i_y)_max by the jet's pressure swings at CH3
# during the overtopping, so which orderings of these two hold at this spacing changes with any
# change of the run.  They are checks of the pipeline at this spacing, not of the trends (those
# are read from the 5 mm ensembles, docs/scour-cases.md).  At this spacing the 1 cm layer and
# the 1.2 cm pile are one particle each.
SD_EVENT = ("expected: SD_max ordered as the study found; not met at dx = 0.01 m, where SD_max is one or "
            "two particles leaving or refilling the edge column, a single event of about one particle (1 cm), "
            "while the study's differences between the cases are fractions of a centimetre")
SW_EVENT = ("expected: the sheet pile narrows the scour, SW_max(D) < SW_max(C); not met at dx = 0.01 m, where "
            "SW_max moves in 1 cm steps and the 1.2 cm pile is one particle wide, so the narrowing stays below "
            "one step")
GRADIENT_CM = ("expected: the countermeasures lower (i_y)_max below B1's; not met at dx = 0.01 m: the jet's "
               "pressure over the one-particle raised layer reaches CH3, and for D the steady seepage alone "
               "gives a higher i_y than B1's in the Laplace solution of the mound (the flow turns up round the "
               "pile's tip at CH2; test_scour_seepage.py)")
SD_MACHINE = ("expected: SD_max grows from B1 to B2; at dx = 0.01 m SD_max is a single event that lands a "
              "particle apart between runs and between machines, so the ordering holds on some and not on "
              "others; not strict (docs/scour-cases.md, 'Run to run')")


def xfail(reason, strict=True):
    return pytest.mark.xfail(strict=strict, reason=reason)


@pytest.mark.parametrize("var,low,high", [
    ("SW_max", "A", "B1"), ("SW_max", "B1", "B2"),
    pytest.param("SD_max", "A", "B1", marks=xfail(SD_EVENT)),
    pytest.param("SD_max", "B1", "B2", marks=xfail(SD_MACHINE, strict=False)),
], ids=lambda v: str(v))
def test_scour_grows_with_the_head_difference(runs, var, low, high):
    lower(runs, var, low, high)


@pytest.mark.parametrize("case", [pytest.param("C", marks=xfail(SD_EVENT)), "D"])
def test_countermeasures_lower_the_scour_depth(runs, case):
    lower(runs, "SD_max", case, "B1")


@xfail(SW_EVENT)
def test_sheet_pile_narrows_the_scour(runs):
    lower(runs, "SW_max", "D", "C")


@pytest.mark.parametrize("case", ["A", pytest.param("C", marks=xfail(GRADIENT_CM)),
                                  pytest.param("D", marks=xfail(GRADIENT_CM))])
def test_upward_gradient_is_lower_without_head_or_with_countermeasures(runs, case):
    """(i_y)_max over the overtopping (running mean over 0.1 s), as the issue defines it."""
    lower(runs, "i_y_max", case, "B1")


def test_steady_seepage_gradient_is_lower_without_head(runs):
    """i_y in the steady seepage before the overtopping (no jet), where it is the seepage's own:
    without the head difference it is lower.  The countermeasures are not checked here: in the
    Laplace solution of the mound (reference/mound_seepage.py, test_scour_seepage.py) the raised
    layer lowers the steady i_y under the shoulder by less than this module's 0.02 noise, and
    the sheet pile raises it, since the seepage turns up round the pile's tip at CH2."""
    lower(runs, "i_y_seepage", "A", "B1")
