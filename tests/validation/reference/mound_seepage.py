"""Reference solution of the steady seepage through the breakwater mound of the scour scenes
(scoursph.scene.breakwater; tests/validation/test_scour_seepage.py).

``LaplaceMound``: a finite-volume solution of Laplace's equation for the piezometric head,
div(k grad h) = 0 with k uniform, in the soil of the scene: the mound polygon (and the
widen-and-raise layer), less the rigid impermeable caisson and sheet pile, on the impervious
floor.  Every soil face that borders free water is held at that water's level: the seaside
reservoir's (seaward of the caisson) or the landside basin's (landward of it).  This is the
incompressible, rigid-soil limit that the SPH start-up approaches as its pore pressure diffuses.

Square cells of side ``cell``; a cell belongs to the soil when its centre lies in a soil polygon
and in no solid one.  Heads at cell centres, two-point fluxes between neighbouring soil cells,
a half-cell flux to the head of a neighbouring water cell, none to a solid cell or the floor.
Solved with Jacobi-preconditioned conjugate gradients (numpy only) to a relative residual of
1e-11.  The staircase boundary makes it first order in the cell size; test_scour_seepage.py
holds the probe gradients of the scour cases at 1 mm cells within 2 % of those at 2 mm.
"""
from __future__ import annotations

import math

import numpy as np
from matplotlib.path import Path


class LaplaceSeepage:
    """Head field of the soil cells of ``soil`` polygons less ``solid`` ones (lists of (n, 2)
    vertex arrays [m]), each soil face to a water cell held at ``water_head(X, Y)`` (an array
    function of the cell centres) [m]; ``cell`` [m]."""

    def __init__(self, soil, solid, water_head, cell: float = 0.001):
        self.cell = float(cell)
        x_lo = min(p[:, 0].min() for p in soil) - 2 * cell
        x_hi = max(p[:, 0].max() for p in soil) + 2 * cell
        y_lo = min(p[:, 1].min() for p in soil)
        y_hi = max(p[:, 1].max() for p in soil) + 2 * cell
        self.x0, self.y0 = x_lo, y_lo                                 # the floor: no flux below y_lo
        self.nx, self.ny = math.ceil((x_hi - x_lo) / cell - 1e-9), math.ceil((y_hi - y_lo) / cell - 1e-9)
        self.xc = x_lo + (np.arange(self.nx) + 0.5) * cell
        self.yc = y_lo + (np.arange(self.ny) + 0.5) * cell
        X, Y = np.meshgrid(self.xc, self.yc, indexing="ij")          # (nx, ny)
        pts = np.c_[X.ravel(), Y.ravel()]
        in_soil = np.zeros(len(pts), bool)
        for p in soil:
            in_soil |= Path(p).contains_points(pts)
        in_solid = np.zeros(len(pts), bool)
        for p in solid:
            in_solid |= Path(p).contains_points(pts)
        self.soil = (in_soil & ~in_solid).reshape(self.nx, self.ny)
        self.water = (~in_soil & ~in_solid).reshape(self.nx, self.ny)
        self.water_head = np.asarray(water_head(X, Y), float) * np.ones_like(X)
        self.h = self._solve()

    def _links(self):
        """(axis, offset, soil-soil mask, soil-water mask) of the four neighbour directions."""
        out = []
        for ax in (0, 1):
            for s in (1, -1):
                edge = np.zeros_like(self.soil)                     # no neighbour across the grid's end
                index = [slice(None), slice(None)]
                index[ax] = -1 if s == 1 else 0
                edge[tuple(index)] = True
                nb_soil = np.roll(self.soil, -s, axis=ax) & ~edge
                nb_water = np.roll(self.water, -s, axis=ax) & ~edge
                out.append((ax, s, self.soil & nb_soil, self.soil & nb_water))
        return out

    def _solve(self) -> np.ndarray:
        links = self._links()
        diag = np.zeros(self.soil.shape)
        b = np.zeros(self.soil.shape)
        for ax, s, ss, sw in links:
            diag += ss + 2.0 * sw                                    # half-cell flux to the water
            b += 2.0 * sw * np.roll(self.water_head, -s, axis=ax)

        def apply(h):
            r = diag * h
            for ax, s, ss, _ in links:
                r -= ss * np.roll(h, -s, axis=ax)
            return r

        inv = np.where(self.soil, 1.0 / np.where(diag > 0, diag, 1.0), 0.0)
        h = np.where(self.soil, float(np.mean(self.water_head[self.water])), 0.0)
        r = b - apply(h)
        z = inv * r
        p = z.copy()
        rz, bn = float(np.sum(r * z)), float(np.linalg.norm(b))
        for it in range(20 * (self.nx + self.ny) + 1000):
            ap = apply(p)
            alpha = rz / float(np.sum(p * ap))
            h += alpha * p
            r -= alpha * ap
            if np.linalg.norm(r) < 1e-11 * bn:
                self.iterations = it + 1
                return np.where(self.soil, h, np.nan)
            z = inv * r
            rz, rz_old = float(np.sum(r * z)), rz
            p = z + (rz / rz_old) * p
        raise RuntimeError("LaplaceSeepage: conjugate gradients did not converge")

    def head(self, x: float, y: float) -> float:
        """Head at (x, y), bilinear between the four surrounding cell centres (all soil)."""
        fi, fj = (x - self.x0) / self.cell - 0.5, (y - self.y0) / self.cell - 0.5
        i, j = int(math.floor(fi)), int(math.floor(fj))
        q = self.h[i:i + 2, j:j + 2]
        if q.shape != (2, 2) or not np.isfinite(q).all():
            raise ValueError(f"LaplaceSeepage.head: ({x}, {y}) is not surrounded by soil cells")
        a, c = fi - i, fj - j
        return float((1 - a) * (1 - c) * q[0, 0] + a * (1 - c) * q[1, 0] + (1 - a) * c * q[0, 1] + a * c * q[1, 1])

    def flow(self) -> tuple[float, float]:
        """Seepage per unit k into the soil from the seaside water and out to the landside water
        [m] (equal to the solver's tolerance: the discrete mass balance)."""
        q_in = q_out = 0.0
        for ax, s, _, sw in self._links():
            hw = np.roll(self.water_head, -s, axis=ax)
            f = np.where(sw, 2.0 * (np.nan_to_num(self.h) - hw), 0.0)  # out of the soil, per unit k
            q_in -= float(np.sum(f[f < 0]))
            q_out += float(np.sum(f[f > 0]))
        return q_in, q_out


class LaplaceMound(LaplaceSeepage):
    """The soil of a ``scoursph.scene.breakwater.Breakwater`` (mound, layer; less caisson and sheet
    pile) under the levels ``sea`` (seaward of the caisson) and ``land`` [m]."""

    def __init__(self, bw, sea: float, land: float, cell: float = 0.001):
        self.bw, self.sea, self.land = bw, float(sea), float(land)
        super().__init__([bw.mound()] + ([bw.layer()] if bw.layer() is not None else []),
                         [bw.caisson()] + ([bw.sheet_pile()] if bw.sheet_pile() is not None else []),
                         lambda X, Y: np.where(X < bw.x_caisson_sea, self.sea, self.land), cell)

    def gradients(self) -> dict[str, float]:
        """The probe gradients of the scour issue: i_x = (h(CH1) - h(CH2)) / probe_dx, positive
        when the head falls toward the landside; i_y = (h(CH2) - h(CH3)) / probe_dy, positive when
        it falls toward the surface."""
        pr, bw = self.bw.probes(), self.bw
        h1, h2, h3 = (self.head(*pr[k]) for k in ("CH1", "CH2", "CH3"))
        return dict(i_x=(h1 - h2) / bw.probe_dx, i_y=(h2 - h3) / bw.probe_dy)
