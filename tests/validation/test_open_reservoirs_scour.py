"""Scour case B1 with its levels held by open boundaries (scour.reservoirs = open: buffer bands at
the domain's ends, the shorter water of the open sea_length and land_length) against B1 with the
particle reservoirs (emitter-fed reservoir and basin with weirs), both at the study's spacing
dx = 5 mm through a whole case (0.5 s start-up, 2.0 s overtopping).

Each scene runs as an ensemble of three members whose seepage start-up lasts 0.48, 0.50 and
0.52 s (scour.seepage_time; the time axis of the measurement starts at the overtopping), so that
what the overtopping does is sampled over slightly different start states.  Checked:

* the steady gradients (mean over the last 0.2 s of the start-up, members averaged) agree within
  3 %: i_x (CH1 -> CH2) and i_y (CH2 -> CH3);
* the scour of the open scene lies within the reservoir ensemble's spread: its member mean of
  SD_max and SW_max, and of SD(t) and SW(t) at 90 % of the output times of the overtopping, within
  the reservoir members' mean +- 2 standard deviations, the spread taken at least dx / 2 (SD and
  SW are read from the particle lattice in steps of dx, so a smaller difference is below what
  they resolve).

Six runs of 2.5 s at 5 mm: tens of minutes on 2 cores, so marked long (pytest --long); its
outcome is recorded in docs/validation.md.
"""
import numpy as np
import pytest

from .scour_runs import run_cases, start_up_mean

pytestmark = [pytest.mark.slow, pytest.mark.long]

DX = 0.005
STARTS = (0.48, 0.50, 0.52)         # seepage start-up durations of the members [s]
SCENES = ("particles", "open")


@pytest.fixture(scope="module")
def ensembles(tmp_path_factory):
    runs = {f"{scene}_{t}": ("B1", ("--set", f"scour.spacing={DX}", "--set", f"scour.seepage_time={t}",
                                    "--set", f"scour.reservoirs={scene}"))
            for scene in SCENES for t in STARTS}
    res = run_cases(tmp_path_factory.mktemp("open_reservoirs"), runs, timeout=3600)
    for name, ds in res.items():
        assert ds.attrs["status"] == "completed", name
    return {scene: [res[f"{scene}_{t}"] for t in STARTS] for scene in SCENES}


def _overtopping(ds, var):
    """var over the overtopping's output times (time >= 0), on the time grid of the first member."""
    return ds[var].sel(time=slice(0.0, None))


def within_spread(value, members, dx):
    m, s = np.mean(members, axis=0), np.std(members, axis=0, ddof=1)
    return np.abs(np.asarray(value) - m) <= 2.0 * np.maximum(s, 0.5 * dx)


@pytest.mark.parametrize("var", ["i_x", "i_y"])
def test_steady_gradients_agree(ensembles, var):
    vals = {scene: np.mean([start_up_mean(ds, var) for ds in members]) for scene, members in ensembles.items()}
    print(f"\nsteady {var} at dx = 5 mm, member means: particles {vals['particles']:.4f}, open {vals['open']:.4f}")
    assert vals["open"] == pytest.approx(vals["particles"], rel=0.03), vals


@pytest.mark.parametrize("var", ["SD_max", "SW_max"])
def test_scour_extremes_within_the_reservoir_spread(ensembles, var):
    part = [float(ds[var]) for ds in ensembles["particles"]]
    opn = [float(ds[var]) for ds in ensembles["open"]]
    print(f"\n{var} [cm] at dx = 5 mm: particles {np.round(100 * np.array(part), 2)}, open {np.round(100 * np.array(opn), 2)}")
    assert within_spread(np.mean(opn), part, DX), (part, opn)


@pytest.mark.parametrize("var", ["SD", "SW"])
def test_scour_series_within_the_reservoir_spread(ensembles, var):
    ref = _overtopping(ensembles["particles"][0], var)
    part = np.array([_overtopping(ds, var).interp(time=ref.time).values for ds in ensembles["particles"]])
    opn = np.array([_overtopping(ds, var).interp(time=ref.time).values for ds in ensembles["open"]])
    ok = np.isfinite(part).all(axis=0) & np.isfinite(opn).all(axis=0)
    inside = within_spread(opn[:, ok].mean(axis=0), part[:, ok], DX)
    print(f"\n{var}(t): open member mean within the reservoir spread at {inside.mean():.0%} of {ok.sum()} times")
    assert inside.mean() >= 0.9, inside
