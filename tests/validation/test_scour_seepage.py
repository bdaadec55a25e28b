"""Steady seepage through the breakwater mound of the scour scenes (config/scour, scoursph.scene.breakwater)
against an independent reference: the finite-volume Laplace solution of the same geometry
(tests/validation/reference/mound_seepage.py).  Its solver is the sheet-pile validation's
(checked there against the conformal-mapping closed form) generalised to polygons; it reproduces
that solver on the sheet-pile layer to round-off (tested below).

The SPH runs are the shipped cases A (h = 0), B1 (h = 5 cm) and D (B1's head with the widened,
raised shoulder and the sheet pile) at the study's spacing dx = 5 mm, without the overtopping
jet (scour.overflow_flux = 0), through the seepage start-up only.  Their probe gradients, mean
over the last 0.2 s before the (absent) overtopping, are compared with the Laplace gradients at
the measured level difference (the head field is linear in it):

* i_x (CH1 - CH2, 5 cm apart along the mound) within 5 %;
* i_y (CH2 - CH3, 3 cm apart vertically) is the small difference of two pore pressures of order
  1 kPa, so it carries the SPH error of the hydrostatic pore pressure: in case A, with no head
  difference, Laplace (and hydrostatics) give i_y = 0, and what the run reads is the still pore
  water's pressure gradient departing from rho g.  The free water of the landside basin carries
  an error of the same size, so it is the weakly compressible water's hydrostatic
  discretisation error, not the coupling's (the still-water validation of the coupling allows
  5 % in the effective stress).  So A's |i_y| is held below 0.015, and the seepage part
  i_y - i_y(A) of B1 and D within 5 % of Laplace.

What this settles for the trend checks (test_scour_trends.py): in this geometry the sheet pile
raises the steady upward gradient under the shoulder above B1's (the flow turns up round the
pile's tip at CH2's depth 3 cm landward of it, though the pile cuts the total seepage), and the
raised layer lowers it.  The three runs use the shipped 0.5 s start-up, with 5 k over its first
0.25 s, on two workers of one thread each.

A and B1 run a second time with the levels held by open boundaries instead of the particle
reservoirs (scour.reservoirs = open, with its shorter water), against the same reference and
tolerances, each against its own A's hydrostatic error; and B1's two scenes against each other:
i_x and the seepage part of i_y within 3 % (the ensembles through a whole case:
test_open_reservoirs_scour.py).
"""
import json

import numpy as np
import pytest

from scoursph.scene.breakwater import Breakwater

from .reference.mound_seepage import LaplaceMound, LaplaceSeepage
from .scour_runs import run_cases, start_up_mean
from .reference.sheetpile import LaplaceSheetPile

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

DX = 0.005
RUNS = ("B1", "D", "A")
OPEN = ("B1", "A")    # also with scour.reservoirs = open: the levels held by open boundaries (run "<case>_open")
CELL = 0.001                    # Laplace cells [m] (against 2 mm: test_laplace_mound_is_balanced_and_converged)


def box(x0, x1, y0, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])


def test_solver_reproduces_the_sheet_pile_reference():
    """On the sheet-pile layer (no-flux sides as solid walls, the pile a solid block through the
    surface) the polygon solver gives the sheet-pile solver's head field and flow to round-off."""
    L, T, x0, x1, d, cell = 0.4, 0.12, 0.19, 0.21, 0.03, 0.0025
    ref = LaplaceSheetPile(L, T, x0, x1, d, h_up=1.0, h_down=0.0, cell=cell)
    lap = LaplaceSeepage([box(0.0, L, 0.0, T)],
                         [box(x0, x1, T - d, T + 0.1), box(-0.1, 0.0, 0.0, 1.0), box(L, L + 0.1, 0.0, 1.0)],
                         lambda X, Y: np.where(X < 0.5 * (x0 + x1), 1.0, 0.0), cell=cell)
    h = lap.h[2:2 + ref.nx, :ref.ny].T            # the polygon grid has two more cells at each side
    assert np.array_equal(np.isfinite(h), ref.active)
    assert np.nanmax(np.abs(h - ref.h)) < 1e-10
    q_in, q_out = lap.flow()
    assert q_in == pytest.approx(ref.flow(), rel=1e-9) and q_out == pytest.approx(q_in, rel=1e-9)


@pytest.mark.parametrize("case,countermeasure,head", [("A", "none", 0.0), ("B1", "none", 0.05),
                                                      ("D", "widen_raise_sheetpile", 0.05)])
def test_laplace_mound_is_balanced_and_converged(case, countermeasure, head):
    """Inflow equals outflow; no head difference gives no gradient; halving the cells (2 mm to
    1 mm) moves the probe gradients by < 2 % (the solution is first order in the cell size)."""
    bw = Breakwater(x_toe=0.15, countermeasure=countermeasure)
    fine, coarse = (LaplaceMound(bw, 0.175 + head, 0.175, cell=c) for c in (CELL, 2 * CELL))
    q_in, q_out = fine.flow()
    assert q_out == pytest.approx(q_in, rel=1e-8, abs=1e-9)   # round-off of ~1e3 faces at heads ~0.2 m
    g, gc = fine.gradients(), coarse.gradients()
    for var in ("i_x", "i_y"):
        if head == 0.0:
            assert abs(g[var]) < 1e-9
        else:
            assert gc[var] == pytest.approx(g[var], rel=0.02), (var, g[var], gc[var])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    args = ("--set", f"scour.spacing={DX}", "--set", "scour.overflow_flux=0", "--set", "scour.overflow_time=0.05")
    runs = {c: (c, args) for c in RUNS}
    runs.update({f"{c}_open": (c, args + ("--set", "scour.reservoirs=open")) for c in OPEN})
    res = run_cases(tmp_path_factory.mktemp("scour_seepage"), runs, timeout=1800)
    for name, ds in res.items():
        assert ds.attrs["status"] == "completed", name
    return res


def laplace(ds):
    """Laplace gradients of the run's geometry at its measured level difference."""
    bw = Breakwater(**json.loads(ds.attrs["breakwater"]))
    dh = start_up_mean(ds, "level_difference")
    return LaplaceMound(bw, 0.175 + dh, 0.175, cell=CELL).gradients(), dh


@pytest.fixture(scope="module")
def compared(runs):
    rows = {}
    for name, ds in runs.items():
        lap, dh = laplace(ds)
        rows[name] = dict(dh=dh, i_x=start_up_mean(ds, "i_x"), i_y=start_up_mean(ds, "i_y"), lap_x=lap["i_x"], lap_y=lap["i_y"])
    for name, r in rows.items():  # the hydrostatic error of the same water: A's, with the same reservoirs
        r["off"] = rows["A_open" if name.endswith("_open") else "A"]["i_y"]
    print("\nsteady seepage at dx = 5 mm against Laplace (i_y seepage part = i_y - i_y(A)):\n" + "\n".join(
        f"  {c:>2}: dh {100 * r['dh']:.2f} cm  i_x {r['i_x']:.4f} / {r['lap_x']:.4f}  "
        f"i_y {r['i_y']:.4f}, seepage part {r['i_y'] - r['off']:.4f} / {r['lap_y']:.4f}" for c, r in rows.items()))
    return rows


@pytest.mark.parametrize("case", ["A", "A_open"])
def test_no_head_difference_gives_only_the_hydrostatic_error(compared, case):
    """A: i_y is the SPH pore pressure's hydrostatic error, |i_y| < 0.015."""
    a = compared[case]
    assert abs(a["i_y"]) < 0.015 and abs(a["i_x"]) < 0.015, a


@pytest.mark.parametrize("case", ["B1", "D", "B1_open"])
def test_horizontal_gradient_against_laplace(compared, case):
    r = compared[case]
    assert r["i_x"] == pytest.approx(r["lap_x"], rel=0.05), r


@pytest.mark.parametrize("case", ["B1", "D", "B1_open"])
def test_upward_gradient_against_laplace(compared, case):
    """The seepage part of i_y (i_y less A's hydrostatic error) within 5 % of Laplace."""
    r = compared[case]
    assert r["i_y"] - r["off"] == pytest.approx(r["lap_y"], rel=0.05), r


@pytest.mark.parametrize("var", ["i_x", "i_y"])
def test_open_boundaries_give_the_particle_reservoirs_gradients(compared, var):
    """B1 with open boundaries against B1 with the particle reservoirs: i_x, and i_y less each
    scene's hydrostatic error (its A's), within 3 %."""
    part, opn = compared["B1"], compared["B1_open"]
    a, b = (part[var], opn[var]) if var == "i_x" else (part[var] - part["off"], opn[var] - opn["off"])
    assert b == pytest.approx(a, rel=0.03), (part, opn)
