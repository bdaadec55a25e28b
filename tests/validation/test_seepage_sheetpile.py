"""Seepage and heave behind a sheet pile (the sheet-pile case of the water-soil coupling issue,
config/validation/seepage_sheetpile.yaml).

Scene: a saturated soil layer of depth T = 0.12 m (n = 0.5, k = 0.1 cm/s, rho_sat = 2008 kg/m3 as
in the other seepage cases, so i_c = (rho_sat - rho_w) / rho_w = 1.008; c = 0, phi = 30 deg) on an
impervious base, 0.42 m long between symmetric side walls, cut at x = 0.20-0.22 m by a rigid
impermeable pile 2 cm thick embedded d = 3 cm (tip at y = 0.09 m).  The upstream level (0.42 m) is
held 25 cm above the downstream one (0.17 m) by a feed emitter and a weir outflow upstream and a
weir outflow downstream; dx = 0.01 m (the issue's), h = 0.012 m.

Measurement (the same for the SPH and the reference): the *prism gradient* next to the pile,
i_p = (mean head along y = T - d over the first b = 2 cm from the pile face - surface head) / d,
the mean vertical gradient through the soil prism d deep (down to the pile tip) and b wide next
to the pile, over which Terzaghi (1943) checks heave (FS = i_c / i_p; his prism is d/2 wide, here
b = 2 dx so the SPH interpolation resolves it).  The exit gradient at the pile face itself is
singular-ish (the corner) and not resolved by a 2.4 cm kernel, hence the average.  SPH: head
h = p / gamma_w + y from the SPH-interpolated pore pressure at 8 points along the segment, the
surface heads at 8 points in the free water 2 cm above the soil surface on each side (the free
water is still, so that is each reservoir's level), mean over the quasi-steady window.  Also
measured: the Darcy flux through the prism, q / k with q the mean vertical velocity of water
minus soil particles in it (its box mean equals the same i_p for the reference, Darcy's law).

Reference: a finite-volume solution of Laplace's equation for the head in exactly this geometry
(tests/validation/reference/sheetpile.py: the finite layer and length, the 2 cm thick pile, the
surface heads), an independent numerical reference, per unit head difference and scaled by the
head difference the SPH run holds.  Its solver is checked here against the closed-form
conformal-mapping solution of a thin pile in a layer of finite depth (Polubarinova-Kochina 1962,
Harr 1962: i_E = pi dh / (4 T lambda K(lambda)), lambda = sin(pi d / 2T), -> dh / (pi d) for deep
layers), which is also reported (printed) for this T and d.

Runs, all on 1 thread to t = 1 s (pore-pressure diffusion over the layer takes ~T^2 gamma_w S /
k = 0.35 s with the numerical water's storage S = 1 / (rho_w c0^2) = 2.5e-6 Pa-1, so the window,
0.5-1.0 s, starts after it; sampled every 0.01 s):
  * ``issue``: the issue's scene.  The reference's i_p for dh = 0.25 m is about twice i_c
    (Terzaghi FS about 0.5), so the soil next to the pile heaves at once and keeps rising, the
    upstream soil sinking and flowing under the tip; its flow directions and heave are checked
    on it.  The geometry changes all the while, so the gradient is not measured here.
  * ``stiff``: the same with rho_sat = 5000 kg/m3 (i_c = 4, FS ~ 1.9): the skeleton stays put
    (< 0.1 dx), and since the steady pore pressure of seepage through a fixed skeleton does not
    depend on its weight, this run measures the exit gradient of the issue's geometry.
  * ``control``: the issue's soil at dh = 0.05 m (i_p ~ 0.41, FS ~ 2.5): no heave, so the heave of
    ``issue`` is the seepage's doing.
"""
import math

import numpy as np
import pytest

import scoursph
from scoursph.measure import seepage

from .reference import CONFIG
from .reference.sheetpile import (LaplaceSheetPile, elliptic_k, thin_pile_exit_gradient_face,
                                  thin_pile_exit_gradient_mean, thin_pile_stream_function)

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

SCENE = CONFIG / "validation" / "seepage_sheetpile.yaml"
DX, K = 0.01, 1e-3                             # the issue's spacing [m], permeability [m s-1]
LENGTH, T, D = 0.42, 0.12, 0.03                # layer length, depth, pile embedment [m]
X_UP, X_DN = 0.20, 0.22                        # upstream and downstream pile faces [m]
B = 0.02                                       # prism width [m]
DH = 0.25                                      # the issue's head difference [m]
T_END, EVERY, WINDOW = 1.0, 0.01, 0.5          # run length, sampling, start of the window [s]
U = (np.arange(8) + 0.5) / 8 * B               # sample offsets from the pile face along the prism


def _levels(dh):
    """Overrides putting the upstream level dh above the downstream one (0.17 m)."""
    up = 0.17 + dh
    return [f"blocks.3.hi=[0.20, {up}]", f"blocks.0.water_level={up}", f"outflows.0.lo=[0.06, {up + 0.005}]",
            f"emitters.0.position=[0.025, {up + 0.02}]"]


def _band_flux(sim, x0, x1, y0, y1):
    """Mean vertical velocity of water minus soil particles in a box [m s-1] (the Darcy flux)."""
    x, y, kind, vy = sim.x, sim.y, sim.type, sim.vy
    box = (x > x0) & (x < x1) & (y > y0) & (y < y1)
    return float(vy[box & (kind == 0)].mean() - vy[box & (kind == 3)].mean())


def run_case(dh=DH, rho_sat=2008.0, dx=DX):
    """One run to T_END at spacing dx (smoothing length 1.2 dx); every EVERY seconds (columns
    COLS): time, surface heads up and down [m], prism gradients down and up (head), prism Darcy
    flux / k down, relative velocity in the bands near the pile up and down [m s-1], mean rise of
    the initial top soil layer next to the pile up and down [m], reservoir levels up and down from
    the volume of free water above y = 0.30 and 0.15 m [m]."""
    sim = scoursph.Simulation(SCENE, overrides=_levels(dh) + [f"materials.soil.density={rho_sat}",
                                                              f"particles.spacing={dx}"], threads=1)
    h = 1.2 * dx
    soil = sim.type == 3
    ids, y0 = sim.id[soil], sim.y[soil]
    top = y0 > T - dx
    near_up = ids[top & (sim.x[soil] > X_UP - B) & (sim.x[soil] < X_UP)]
    near_dn = ids[top & (sim.x[soil] > X_DN) & (sim.x[soil] < X_DN + B)]
    y_start = dict(zip(ids.tolist(), y0.tolist()))

    def rise(sel):
        m = np.isin(sim.id, sel)
        return float(np.mean(sim.y[m] - np.array([y_start[i] for i in sim.id[m].tolist()])))

    def head(xs, y):
        pts = [(float(a), y) for a in xs]
        return float(np.mean(seepage.hydraulic_head(seepage.water_pressure(sim.x, sim.y, sim.p, sim.type, pts, h),
                                                    [y] * len(pts))))

    rows = []
    for t in np.arange(EVERY, T_END + 1e-9, EVERY):
        sim.advance_to(t)
        h_up, h_dn = head(X_UP - U, T + 0.02), head(X_DN + U, T + 0.02)
        i_dn = (head(X_DN + U, T - D) - h_dn) / D
        i_up = (h_up - head(X_UP - U, T - D)) / D
        q_prism = _band_flux(sim, X_DN, X_DN + B, T - D, T) / K
        q_up = _band_flux(sim, X_UP - 0.04, X_UP, 0.06, 0.10)
        q_dn = _band_flux(sim, X_DN, X_DN + 0.04, 0.06, 0.10)
        lvl_up = seepage.water_level(sim.x, sim.y, sim.type, sim.mass, sim.rho, (0.0, X_UP), 0.30, dx)
        lvl_dn = seepage.water_level(sim.x, sim.y, sim.type, sim.mass, sim.rho, (X_DN, LENGTH), 0.15, dx)
        rows.append((sim.time, h_up, h_dn, i_dn, i_up, q_prism, q_up, q_dn, rise(near_up), rise(near_dn), lvl_up,
                     lvl_dn))
    return np.array(rows)


COLS = dict(t=0, h_up=1, h_dn=2, i_dn=3, i_up=4, q_prism=5, q_up=6, q_dn=7, rise_up=8, rise_dn=9, lvl_up=10, lvl_dn=11)


@pytest.fixture(scope="module")
def issue():
    return run_case()


@pytest.fixture(scope="module")
def stiff():
    return run_case(rho_sat=5000.0)


@pytest.fixture(scope="module")
def stiff_fine():
    return run_case(rho_sat=5000.0, dx=DX / 2)


@pytest.fixture(scope="module")
def control():
    return run_case(dh=0.05)


@pytest.fixture(scope="module")
def reference():
    """Prism gradient per unit head difference of the scene's geometry (finite-volume Laplace,
    1.25 mm cells, within 0.5 % of the converged value: reference/sheetpile.py)."""
    fv = LaplaceSheetPile(LENGTH, T, X_UP, X_DN, D, h_up=1.0, h_down=0.0, cell=0.00125)
    return dict(i_dn=fv.line_mean(T - D, X_DN, X_DN + B) / D, i_up=(1.0 - fv.line_mean(T - D, X_UP - B, X_UP)) / D,
                flow=fv.flow())


def _window(r):
    return r[r[:, COLS["t"]] >= WINDOW - 1e-9]


# ---------------------------------------------------------------------------------------------
# the reference


def test_closed_form_tends_to_the_infinite_depth_solution():
    """Harr (1962): for a thin pile in an infinitely deep layer the exit gradient along the
    downstream surface is dh / (pi sqrt(x^2 + d^2)), dh / (pi d) at the face and
    dh asinh(b / d) / (pi b) as the mean over the first b.  The finite-depth closed form must tend
    to these as T / d grows (here 300: within 1e-4), and give the total flow k dh K'/(2 K)."""
    d, dh, b = 0.03, 1.0, 0.02
    assert thin_pile_exit_gradient_face(300 * d, d, dh) == pytest.approx(dh / (math.pi * d), rel=1e-4)
    assert thin_pile_exit_gradient_mean(300 * d, d, dh, b) == pytest.approx(dh * math.asinh(b / d) / (math.pi * b),
                                                                          rel=1e-4)
    lam = math.sin(math.pi * D / (2 * T))
    q_far = thin_pile_stream_function(40 * T, T, D, dh)
    assert q_far == pytest.approx(dh * elliptic_k(math.sqrt(1 - lam**2)) / (2 * elliptic_k(lam)), rel=1e-9)


def test_laplace_solver_matches_the_closed_form_for_a_thin_pile():
    """The finite-volume solver with a pile of zero thickness (a barrier between two cell
    columns) in a layer 7 T long, against the conformal-mapping solution for the scene's T and d:
    the mean exit gradient over the first 2 cm within 2 % at 1.25 mm cells (the error is first
    order in the cell size, from the singular pile tip) and the total flow within 1 %."""
    length = 7 * T
    fv = LaplaceSheetPile(length, T, length / 2, length / 2, D, cell=0.00125)
    exact = thin_pile_exit_gradient_mean(T, D, 1.0, B)
    assert fv.surface_exit_gradient(length / 2, length / 2 + B) == pytest.approx(exact, rel=0.02)
    assert fv.flow() == pytest.approx(thin_pile_stream_function(40 * T, T, D, 1.0), rel=0.01)


# ---------------------------------------------------------------------------------------------
# the SPH runs


def test_levels_are_held(stiff, issue):
    """The feed and the weirs hold the head difference: at every sample of the window the
    difference of the two reservoir levels (volume of free water above a line,
    seepage.water_level) stays within 5 % of the issue's 0.25 m (in the issue's run the sinking
    upstream soil draws on the reservoir and the heave displaces water into the downstream one).
    The difference of the surface heads next to the pile in the stiff run (the dh the reference
    is scaled by) within 5 % on the window mean (the samples scatter about it, as the upstream
    column rings acoustically from the start; mean and range are printed)."""
    for r in (stiff, issue):
        w = _window(r)
        dh = w[:, COLS["lvl_up"]] - w[:, COLS["lvl_dn"]]
        assert np.all(np.abs(dh / DH - 1.0) < 0.05), dh
    w = _window(stiff)
    dh = w[:, COLS["h_up"]] - w[:, COLS["h_dn"]]
    assert dh.mean() == pytest.approx(DH, rel=0.05), dh
    print(f"sheet pile: levels dh {np.mean(w[:, COLS['lvl_up']] - w[:, COLS['lvl_dn']]):.4f} m (stiff), "
          f"{np.mean(_window(issue)[:, COLS['lvl_up']] - _window(issue)[:, COLS['lvl_dn']]):.4f} m (issue); "
          f"surface heads dh {dh.mean():.4f} m, {dh.min():.4f}-{dh.max():.4f} (stiff)")


def test_seepage_is_downward_upstream_and_upward_downstream(issue, stiff):
    """The water velocity relative to the soil (the Darcy flux the water particles carry),
    averaged over a band 4 cm wide next to each face of the pile and 2-6 cm below the initial
    surface, at every sample of the window: downward upstream, upward downstream.  In the
    issue's run (heaving) the means by more than 0.25 k = 0.25 mm/s; in the stiff run the two are
    equal and opposite within 20 % (the reference is antisymmetric about the pile).  The means
    are printed."""
    w = _window(issue)
    q_up, q_dn = w[:, COLS["q_up"]], w[:, COLS["q_dn"]]
    assert np.all(q_up < 0.0) and np.all(q_dn > 0.0), (q_up, q_dn)
    assert q_up.mean() < -0.25 * K and q_dn.mean() > 0.25 * K, (q_up.mean(), q_dn.mean())
    s = _window(stiff)
    assert np.all(s[:, COLS["q_up"]] < 0.0) and np.all(s[:, COLS["q_dn"]] > 0.0)
    assert -s[:, COLS["q_up"]].mean() == pytest.approx(s[:, COLS["q_dn"]].mean(), rel=0.2)
    print(f"sheet pile: Darcy flux next to the pile, issue run {q_up.mean() * 1e3:.2f} / {q_dn.mean() * 1e3:.2f} mm/s,"
          f" stiff run {s[:, COLS['q_up']].mean() * 1e3:.2f} / {s[:, COLS['q_dn']].mean() * 1e3:.2f} mm/s")


def _exit_gradients(run, reference):
    """Window means of the SPH prism gradients (head, flux, upstream head) and the reference's,
    scaled by the run's surface-head difference."""
    w = _window(run)
    dh = float(np.mean(w[:, COLS["h_up"]] - w[:, COLS["h_dn"]]))
    i_head, i_flux, i_up = (float(w[:, COLS[c]].mean()) for c in ("i_dn", "q_prism", "i_up"))
    return dh, i_head, i_flux, i_up, reference["i_dn"] * dh, reference["i_up"] * dh


def test_exit_gradient_against_the_laplace_reference(stiff, reference):
    """Prism gradient next to the pile (module docstring) from the stiff run, mean over the
    window, against the finite-volume reference of the same geometry scaled by the run's head
    difference, within 20 % (the issue's tolerance); both measures: from the pore pressure and
    from the Darcy flux, q / k.  The entrance gradient on the upstream side (the reference is
    antisymmetric about the pile) within 20 % too.  For comparison, the closed-form thin pile in
    this layer at the face and over the first 2 cm is printed with them."""
    dh, i_head, i_flux, i_up, ref, ref_up = _exit_gradients(stiff, reference)
    print(f"sheet pile: dh = {dh:.4f} m; prism gradient SPH {i_head:.3f} (head), {i_flux:.3f} (flux), "
          f"upstream {i_up:.3f}; reference {ref:.3f}; thin-pile closed form at the face "
          f"{thin_pile_exit_gradient_face(T, D, dh):.3f}, mean over 2 cm "
          f"{thin_pile_exit_gradient_mean(T, D, dh, B):.3f}; i_c = 1.008")
    assert i_head == pytest.approx(ref, rel=0.20)
    assert i_flux == pytest.approx(ref, rel=0.20)
    assert i_up == pytest.approx(ref_up, rel=0.20)


@pytest.mark.slow
def test_exit_gradient_at_half_the_spacing(stiff_fine, stiff, reference, record_property):
    """The stiff run at dx = 0.005 m: the same three gradients within 20 % of the reference, and
    each one's ratio to the reference within 5 % of that at dx = 0.01 m.  The test does not ask
    the differences from the reference to shrink with dx, so no order is claimed.  Their cause is
    not identified: the two SPH measures of the same quantity (Darcy flux and head gradient)
    disagree more in the prism than deeper next to the pile or in the permeameter, so it is
    local to the pile and the soil surface; the water's compressibility biases the head
    p / gamma_w + y at the prism's base by a fraction of a millimetre, far too little to
    explain it.  The observed order of each measure's relative difference from the reference,
    p = log(e_0.01 / e_0.005) / log 2, is reported (printed and recorded), not held to a value."""
    coarse = _exit_gradients(stiff, reference)
    fine = _exit_gradients(stiff_fine, reference)
    print("sheet pile, dx = 0.005 m: dh = {:.4f} m; prism gradient SPH {:.3f} (head), {:.3f} (flux), upstream {:.3f};"
          " reference {:.3f}".format(*fine[:5]))
    order = {}
    for name, k, r in (("head", 1, 4), ("flux", 2, 4), ("upstream", 3, 5)):
        e_c, e_f = abs(coarse[k] / coarse[r] - 1.0), abs(fine[k] / fine[r] - 1.0)
        order[name] = math.log(e_c / e_f) / math.log(DX / (DX / 2)) if e_c > 0 and e_f > 0 else float("nan")
        print(f"sheet pile {name}: relative difference from the reference {e_c:.4f} (dx 0.01 m) -> {e_f:.4f} "
              f"(0.005 m), observed order {order[name]:.2f}")
    record_property("observed_order", order)
    for k, name in ((1, "head"), (2, "flux")):
        msg = f"{name}: observed order {order[name]:.2f}"
        assert fine[k] == pytest.approx(fine[4], rel=0.20), msg
        assert fine[k] / fine[4] == pytest.approx(coarse[k] / coarse[4], rel=0.05), msg
    msg = f"upstream: observed order {order['upstream']:.2f}"
    assert fine[3] == pytest.approx(fine[5], rel=0.20), msg
    assert fine[3] / fine[5] == pytest.approx(coarse[3] / coarse[5], rel=0.05), msg


def test_heave_downstream_of_the_pile(issue, stiff, control):
    """Terzaghi's heave: with the issue's numbers the prism gradient is about twice i_c = 1.008,
    so the soil next to the pile downstream rises.  Checked on the initial top layer within 2 cm
    of the pile face: in the issue's run it rises from one 0.05 s sample to the next, by more
    than 0.5 dx by 0.5 s and 1 dx by 1 s, while the upstream surface does not rise (it sinks, the
    soil flowing down and under the pile tip; bound: below +0.1 dx at every sample).  Where
    FS = i_c / i_p exceeds 1 nothing heaves: the same soil at dh = 0.05 m (FS ~ 2.5) and the heavy
    soil at dh = 0.25 m (i_c = 4, FS ~ 1.9) move by less than 0.1 dx on both sides (the bound of
    the still-water case).  The rises at 1 s are printed."""
    rise_dn, rise_up, t = issue[:, COLS["rise_dn"]], issue[:, COLS["rise_up"]], issue[:, COLS["t"]]
    assert np.all(np.diff(rise_dn[4::5]) > 0.0) and rise_dn[0] > 0.0, rise_dn[4::5]   # every 0.05 s
    assert rise_dn[np.argmin(np.abs(t - 0.5))] > 0.5 * DX and rise_dn[-1] > DX, rise_dn
    assert rise_up.max() < 0.1 * DX, rise_up
    for r in (control, stiff):
        rises = r[:, [COLS["rise_dn"], COLS["rise_up"]]]
        assert np.abs(rises).max() < 0.1 * DX, rises
    print(f"sheet pile: heave at 1 s {rise_dn[-1] * 1e3:.1f} mm downstream, {rise_up[-1] * 1e3:.1f} mm upstream; "
          f"control {control[-1, COLS['rise_dn']] * 1e3:.2f} mm, stiff {stiff[-1, COLS['rise_dn']] * 1e3:.2f} mm")
