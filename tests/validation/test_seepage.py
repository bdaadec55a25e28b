"""Water-soil coupling (core/coupling_seepage.c) on the classical soil-mechanics checks of the
coupling issue: Darcy permeability and falling head, effective stress under still water, and
Terzaghi's critical gradient.  Soil: rho_sat = 2008 kg/m3, n = 0.4, c = 0, phi = 30 deg,
dx = 0.01 m, h = 0.012 m (the issue's table), so gamma' = (rho_sat - rho_w) g = 9889 N/m3 and
i_c = gamma'/gamma_w = 1.008.  The configs are in config/validation/seepage_*.yaml.  Coarse but
faithful: the permeameter is the issue's 0.5 m column run for 6 s; the other columns are short
(0.1-0.2 m, 10-20 particles) and run 1-1.5 s, which their quasi-steady checks need (pore-pressure
diffusion over a column takes L^2 gamma_w S / k, ~0.3 s for 0.2 m at k = 0.1 cm/s with the
numerical water's storage S ~ 4e-6 Pa-1, ~2 s for 0.5 m).
"""
import math

import numpy as np
import pytest

import scoursph
from scoursph.measure import seepage

from .reference import CONFIG

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

G, RHO_W, RHO_SAT, N = 9.81, 1000.0, 2008.0, 0.4
GAMMA_PRIME = (RHO_SAT - RHO_W) * G
I_C = (RHO_SAT - RHO_W) / RHO_W
DX, H = 0.01, 0.012

# ---------------------------------------------------------------------------------------------
# Darcy: falling-head permeameter (config/validation/seepage_darcy.yaml, the table):
# soil column L = 0.5 m in the right arm (0.11 < x < 0.16, 0.12 < y < 0.62) on a screen, initial
# head difference 0.5 m between the gauges `up` and `down`; seepage.permeameter measures it.
L_SOIL = 0.5
DARCY_T_END, DARCY_EVERY, DARCY_FROM = 6.0, 0.1, 1.0


@pytest.fixture(scope="module", params=[0.1, 0.5, 1.0], ids=lambda k: f"k={k}cm/s")
def darcy(request):
    """One falling-head run per permeability: time series of the Darcy flux and the hydraulic
    gradient at the middle section and of the head difference between the two gauges."""
    return darcy_run(request.param)


def darcy_run(k_cm_s, overrides=(), t_end=DARCY_T_END):
    """The falling-head run of the darcy fixture: (k [m/s], rows of t, q, i, dh every 0.1 s)."""
    sim = scoursph.Simulation(CONFIG / "validation" / "seepage_darcy.yaml",
                              overrides=[f"materials.soil.permeability.value={k_cm_s}", *overrides])
    rows = []
    for t in np.arange(DARCY_EVERY, t_end + 1e-9, DARCY_EVERY):
        sim.advance_to(t)
        r = seepage.permeameter(sim)
        rows.append((sim.time, r["q"], r["i"], r["dh"]))
    return k_cm_s * 0.01, np.array(rows)


def test_darcy_recovers_the_permeability(darcy):
    """Reference: Darcy's law q = k i, the input k (0.1, 0.5, 1 cm/s).  Measured at the middle
    section of the 0.5 m column: q = n v_pore, the mean water velocity relative to the skeleton in a
    band of +-h (the water particles carry the Darcy flux, core/coupling_seepage.c), and
    i = (h_1 - h_2)/0.2 m from the SPH-interpolated pore pressure at probes 0.1 m above and below
    (h = p / gamma_w + y); k = q / i averaged over 1-6 s.  Tolerance 5 %, the issue's: the
    discrete drag is normalised so that the steady balance is Darcy's law exactly, and the probe
    gradient agrees with the SPH pressure force on the water to ~1 % (the lattice error of the
    kernel gradient)."""
    k, r = darcy
    late = r[:, 0] >= DARCY_FROM - 1e-9
    k_meas = np.mean(r[late, 1] / r[late, 2])
    assert k_meas == pytest.approx(k, rel=0.05), (k_meas / k, r[late, 1] / r[late, 2] / k)


def test_falling_head_decays_as_predicted(darcy):
    """Reference: the falling-head solution of this U-tube.  Sample area A = 0.05 m (width, 2D),
    both arms (standpipe areas a1 = a2 = A) free: d(dh)/dt = -q A (1/a1 + 1/a2) = -2 q with
    q = k dh / L, so dh(t) = dh0 exp(-2 k t / L), L = 0.5 m.  Measured: dh from the two level
    gauges (core/gauges.c, recorded every frame), its decay rate from a least-squares fit of
    ln dh over 1-6 s (at k = 0.1 cm/s dh falls only by about 2 k t / L = 2 % in that time, so the
    fit window must span the U-tube's slow level oscillation, which swings the rate over shorter
    windows).  Tolerance 10 %, the issue's.  The solution counts only the head lost in the soil;
    a few % of dh is lost elsewhere (1 - i L / dh: the smoothed ends of the column, the screen and
    the free water), so the decay is a few % slower than 2 k / L."""
    k, r = darcy
    win = r[:, 0] >= DARCY_FROM - 1e-9
    rate = -np.polyfit(r[win, 0], np.log(r[win, 3]), 1)[0]
    assert rate == pytest.approx(2.0 * k / L_SOIL, rel=0.10), rate / (2.0 * k / L_SOIL)


def test_startup_permeability_is_raised_then_restored():
    """materials.soil.permeability.startup {factor: 5, end: 0.7 s} on the permeameter at k =
    0.1 cm/s: Darcy's law with 5 k before end and with k after it (the engine's k switches at
    the evaluation at t >= end), each within the Darcy check's 5 %, over 0.2-0.6 s and 0.9-1.5 s
    (the flux settles to each k within the 0.15 s left out after the start and after end)."""
    k, r = darcy_run(0.1, overrides=["materials.soil.permeability.startup.factor=5",
                                     "materials.soil.permeability.startup.end=0.7"], t_end=1.5)
    ratio = r[:, 1] / r[:, 2] / k
    before = (r[:, 0] > 0.15) & (r[:, 0] < 0.65)
    after = r[:, 0] > 0.85
    assert np.all(np.abs(ratio[before] / 5.0 - 1.0) < 0.05), ratio
    assert np.all(np.abs(ratio[after] - 1.0) < 0.05), ratio


# ---------------------------------------------------------------------------------------------
# Still water over soil (config/validation/seepage_still_water.yaml): soil 0 < y < 0.2


@pytest.mark.parametrize("k_cm_s", [1.0, 1e-3])
def test_still_water_effective_stress_and_rest(k_cm_s):
    """Reference: effective stress s'_yy = -gamma' z under still water (z below the soil surface),
    gamma' = (rho_sat - rho_w) g, whatever k.  Measured after 0.5 s (~3,400 CFL steps; the soil
    starts at its geostatic effective stress): s'_yy at mid-depth z = 0.1 m as the mean of the two
    particle layers bracketing it (the soil model carries an odd-even ripple of a few % of gamma' z
    between successive layers, present in the dry soil column as well, which the two-layer mean
    cancels), and the largest displacement of a surface particle.  Tolerances, the issue's: 5 % on
    the effective stress, 0.1 dx on the surface.  Both ends of the permeability range at the same
    step: at 1e-3 cm/s the explicit drag limit k / (g n) = 2.5e-6 s is 60 times below it."""
    sim = scoursph.Simulation(CONFIG / "validation" / "seepage_still_water.yaml",
                              overrides=[f"materials.soil.permeability.value={k_cm_s}"])
    soil = sim.type == 3
    ids0 = sim.id[soil]
    y0 = dict(zip(ids0.tolist(), sim.y[soil].tolist()))
    top_ids = ids0[sim.y[soil] > 0.2 - DX]
    sim.advance_to(0.5)
    assert sim.diagnostics()["dt"] > 1e-4
    soil = sim.type == 3
    y, syy = sim.y[soil], sim.syy[soil]
    mid = (np.abs(y - 0.095) < 0.004) | (np.abs(y - 0.105) < 0.004)
    assert mid.sum() == 20
    assert syy[mid].mean() == pytest.approx(-GAMMA_PRIME * 0.1, rel=0.05)
    ids = sim.id[soil]
    top = np.isin(ids, top_ids)
    moved = np.abs(y[top] - np.array([y0[i] for i in ids[top].tolist()]))
    assert moved.max() < 0.1 * DX, moved.max()


# ---------------------------------------------------------------------------------------------
# Critical gradient (config/validation/seepage_heave.yaml): soil 0.12 < y < 0.22 on a screen in
# the right arm x in (0.21, 0.26); overflow holds that arm's level at 0.30 m
L_HEAVE, RIGHT_LEVEL = 0.1, 0.30


def heave_run(i_ratio, t_end=1.0, overrides=()):
    """Upward seepage with the reservoir level set for an imposed gradient dh / L = i_ratio i_c.
    Returns (times, surface rise, soil gradient at mid-depth, s'_yy at mid-depth, s'_yy of the top
    layer, rise of the bottom layer, imposed dh / (L i_c) from the reservoir level) every 0.1 s;
    the surface (bottom) is the mean height of the particles of the initial top (bottom) layer."""
    level = RIGHT_LEVEL + i_ratio * I_C * L_HEAVE
    sim = scoursph.Simulation(CONFIG / "validation" / "seepage_heave.yaml", overrides=[
        f"blocks.5.hi=[0.15, {level}]", f"blocks.0.water_level={level}", f"blocks.2.water_level={level}",
        f"blocks.3.water_level=[{RIGHT_LEVEL}, {level}]", *overrides])
    soil = sim.type == 3
    top_ids, bot_ids = sim.id[soil & (sim.y > 0.22 - DX)], sim.id[soil & (sim.y < 0.12 + DX)]
    y_top0, y_bot0 = sim.y[np.isin(sim.id, top_ids)].mean(), sim.y[np.isin(sim.id, bot_ids)].mean()
    rows = []
    for t in np.arange(0.1, t_end + 1e-9, 0.1):
        sim.advance_to(t)
        soil = sim.type == 3
        i = seepage.gradient_between(sim.x, sim.y, sim.p, sim.type, (0.235, 0.145), (0.235, 0.195), H)
        mid = soil & (np.abs(sim.y - 0.17) < 0.011)
        top, bot = np.isin(sim.id, top_ids), np.isin(sim.id, bot_ids)
        res = seepage.water_level(sim.x, sim.y, sim.type, sim.mass, sim.rho, (0.0, 0.15), 0.2, DX)
        rows.append((sim.time, sim.y[top].mean() - y_top0, i, sim.syy[mid].mean(), sim.syy[top].mean(),
                     sim.y[bot].mean() - y_bot0, (res - RIGHT_LEVEL) / (L_HEAVE * I_C)))
    return np.array(rows)


def test_no_heave_below_the_critical_gradient():
    """Reference: Terzaghi, s'_yy(z) = -(gamma' - gamma_w i) z stays compressive for i < i_c.
    Imposed: dh / L = 0.8 i_c between the reservoir and the overflow (the soil itself sees less,
    part of dh being lost outside it).  Checked over 1 s: the surface rises
    by less than 0.1 dx (the issue's bound; the elastic swelling as upward seepage unloads the
    skeleton is ~0.01 dx), the soil's gradient stays below i_c and the mid-depth effective stress
    stays compressive."""
    r = heave_run(0.8)
    assert np.abs(r[:, 1]).max() < 0.1 * DX, r[:, 1]
    assert np.abs(r[:, 5]).max() < 0.1 * DX, r[:, 5]   # the column rests on the screen
    assert r[:, 2].max() < I_C, r[:, 2]
    assert np.all(r[:, 3] < 0.0), r[:, 3]


def test_heave_above_the_critical_gradient():
    """Reference: Terzaghi: above i_c the seepage force exceeds the buoyant weight, the effective
    stress vanishes from the surface down and the column lifts.  Imposed: dh / L = 1.2 i_c.  The
    reservoir is not held (it drains into the space under the rising column; the test checks
    that the imposed gradient stays above 1.1 i_c), so heave is checked over the first second:
    the surface rises at every 0.1 s sample, by more than 0.1 dx within 0.2 s and 1 dx within
    1 s; the bottom layer leaves the screen too (the whole column lifts, > 0.5 dx by 0.5 s), and
    the top layer carries no effective stress (|s'_yy| < 1 % of gamma' L).  While the column
    floats the gradient through it is pinned near i_c (reported over the first 0.3 s, while the
    probes stay in the soil)."""
    r = heave_run(1.2)
    t, rise, bottom = r[:, 0], r[:, 1], r[:, 5]
    assert r[:, 6].min() > 1.1, r[:, 6]
    assert np.all(np.diff(rise) > 0.0), rise
    assert rise[t <= 0.2 + 1e-9][-1] > 0.1 * DX and rise[-1] > DX, rise
    assert bottom[np.argmin(np.abs(t - 0.5))] > 0.5 * DX, bottom
    assert np.abs(r[-3:, 4]).max() < 0.01 * GAMMA_PRIME * L_HEAVE, r[:, 4]
    early = t <= 0.3 + 1e-9
    print(f"heave: soil gradient while floating {r[early, 2].mean() / I_C:.3f} i_c, rise {rise[-1] * 1e3:.1f} mm")
