"""Multi-rate stepping of coupled scenes (time.soil_substeps, core/integrator_substeps.c): the
water and the coupling step at the water's limits and the soil's own forces and stress at k
substeps inside each step.  The coupling's checks of test_seepage.py (Darcy, Terzaghi's effective
stress and critical gradient) are run again with 4 substeps against the same references and
tolerances, on a stiff soil (E = 10 MPa, the scour cases'), whose P-wave speed c_p = 91 m/s is 4.6
times the water's c0 = 20 m/s: without substeps the soil's limit 0.25 h / c_p would set the step,
with them the water's 0.25 h / c0 does (checked).  The scour case B1 compares the steady seepage
gradients of its start-up with and without substeps.
"""
import numpy as np
import pytest

import scoursph

from . import test_seepage as ts
from .reference import CONFIG

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

STIFF = ["materials.soil.young_modulus=1.0e+7"]
SUBSTEPS = ["time.soil_substeps=4"]


def test_substeps_lengthen_the_step_to_the_water_limit():
    """The step of the stiff soil: the soil's limit 0.25 h / c_p without substeps, 4 times that
    with 4 (then the water's limit 0.25 h / c0 = 1.5e-4 s and the force limit bind)."""
    one = scoursph.Simulation(CONFIG / "validation" / "seepage_still_water.yaml", overrides=STIFF)
    four = scoursph.Simulation(CONFIG / "validation" / "seepage_still_water.yaml", overrides=STIFF + SUBSTEPS)
    h, c0 = 0.012, 20.0
    assert one.dt_limit < 0.25 * h / 80.0
    assert four.dt_limit == pytest.approx(min(0.25 * h / c0, 4.0 * one.dt_limit), rel=1e-6)


def test_still_water_effective_stress_with_substeps():
    """Reference and tolerances of test_seepage.test_still_water_effective_stress_and_rest:
    s'_yy = -gamma' z at mid-depth within 5 %, the surface still within 0.1 dx after 0.5 s.  The
    free-slip sides image the soil (mirror ghosts), which the substeps move with their sources."""
    sim = scoursph.Simulation(CONFIG / "validation" / "seepage_still_water.yaml",
                              overrides=["materials.soil.permeability.value=1.0"] + STIFF + SUBSTEPS)
    soil = sim.type == 3
    ids0, y0 = sim.id[soil], sim.y[soil]
    top_ids = ids0[y0 > 0.2 - ts.DX]
    start = dict(zip(ids0.tolist(), y0.tolist()))
    sim.advance_to(0.5)
    soil = sim.type == 3
    y, syy, ids = sim.y[soil], sim.syy[soil], sim.id[soil]
    mid = (np.abs(y - 0.095) < 0.004) | (np.abs(y - 0.105) < 0.004)
    assert mid.sum() == 20
    assert syy[mid].mean() == pytest.approx(-ts.GAMMA_PRIME * 0.1, rel=0.05)
    top = np.isin(ids, top_ids)
    moved = np.abs(y[top] - np.array([start[i] for i in ids[top].tolist()]))
    assert moved.max() < 0.1 * ts.DX, moved.max()


def test_no_heave_below_the_critical_gradient_with_substeps():
    """test_seepage.test_no_heave_below_the_critical_gradient with 4 substeps: at 0.8 i_c imposed
    the surface and the bottom move by less than 0.1 dx in 1 s, the gradient stays below i_c and
    the mid-depth effective stress compressive."""
    r = ts.heave_run(0.8, overrides=STIFF + SUBSTEPS)
    assert np.abs(r[:, 1]).max() < 0.1 * ts.DX, r[:, 1]
    assert np.abs(r[:, 5]).max() < 0.1 * ts.DX, r[:, 5]
    assert r[:, 2].max() < ts.I_C, r[:, 2]
    assert np.all(r[:, 3] < 0.0), r[:, 3]


def test_heave_above_the_critical_gradient_with_substeps():
    """test_seepage.test_heave_above_the_critical_gradient with 4 substeps (the column moves, so
    the substeps carry real motion): at 1.2 i_c the surface rises at every 0.1 s sample, by more
    than 0.1 dx in 0.2 s and 1 dx in 1 s, the bottom leaves the screen and the top layer carries no
    effective stress."""
    r = ts.heave_run(1.2, overrides=STIFF + SUBSTEPS)
    t, rise, bottom = r[:, 0], r[:, 1], r[:, 5]
    assert np.all(np.diff(rise) > 0.0), rise
    assert rise[t <= 0.2 + 1e-9][-1] > 0.1 * ts.DX and rise[-1] > ts.DX, rise
    assert bottom[np.argmin(np.abs(t - 0.5))] > 0.5 * ts.DX, bottom
    assert np.abs(r[-3:, 4]).max() < 0.01 * ts.GAMMA_PRIME * ts.L_HEAVE, r[:, 4]


def test_darcy_with_substeps():
    """test_seepage.test_darcy_recovers_the_permeability at k = 0.1 cm/s (the scour cases'
    permeability) with 4 substeps: k = q / i within 5 % of the input, over 1-3 s (the falling
    head's decay rate needs the fixture's 6 s to average the U-tube's slow swing and is left to
    it).  The permeameter is nearly all soil, so here the substeps cost what they save."""
    k, r = ts.darcy_run(0.1, overrides=STIFF + SUBSTEPS, t_end=3.0)
    late = r[:, 0] >= ts.DARCY_FROM - 1e-9
    k_meas = np.mean(r[late, 1] / r[late, 2])
    assert k_meas == pytest.approx(k, rel=0.05), k_meas / k


def test_scour_startup_gradients_with_and_without_substeps(tmp_path):
    """Scour case B1 at dx = 0.01 m, its shipped seepage start-up (no jet), run single-rate and
    with the shipped 4 substeps: the steady gradients under the shoulder (means over the last
    0.2 s) agree within 3 % (both are printed)."""
    from .scour_runs import run_cases, start_up_mean

    runs = run_cases(tmp_path, {f"k{k}": ("B1", ("--set", "scour.overflow_flux=0", "scour.overflow_time=0.05",
                                                 f"scour.soil_substeps={k}")) for k in (1, 4)}, timeout=1200)
    (ix1, iy1), (ix4, iy4) = ((start_up_mean(runs[n], "i_x"), start_up_mean(runs[n], "i_y")) for n in ("k1", "k4"))
    print(f"B1 start-up, single-rate i_x {ix1:.4f} i_y {iy1:.4f}; 4 substeps i_x {ix4:.4f} i_y {iy4:.4f}")
    assert iy1 > 0.1 and ix1 > 0.1, (ix1, iy1)
    assert iy4 == pytest.approx(iy1, rel=0.03), (iy4, iy1)
    assert ix4 == pytest.approx(ix1, rel=0.03), (ix4, ix1)
