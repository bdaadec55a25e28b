"""Reference solutions of steady seepage under a sheet pile in a permeable layer of depth T on an
impervious base (the sheet-pile validation case, tests/validation/test_seepage_sheetpile.py).

1. ``LaplaceSheetPile``: a finite-volume solution of Laplace's equation for the head,
   div(k grad h) = 0, in the geometry of the SPH scene: the layer 0 < x < L, 0 < y < T with
   no-flux sides and base, a rigid impermeable pile occupying x0 < x < x1, T - d < y < T (x0 = x1
   gives a pile of zero thickness, a barrier between two cell columns), and the soil surface
   y = T held at head h_up left of the pile and h_down right of it.  Square cells of side
   ``cell``, the head at cell centres, two-point fluxes between cells and a half-cell flux to the
   surface head; solved with Jacobi-preconditioned conjugate gradients (numpy only) to a relative
   residual of 1e-11.  Converges about first order in the cell size near the pile (its corners
   are singular); the scene's prism gradient at the 1.25 mm cells of the sheet-pile test lies
   within 0.5 % of the value the cells converge to.

2. ``thin_pile_exit_gradient_mean`` and ``thin_pile_exit_gradient_face``: the closed-form
   solution for a pile of zero thickness and embedment d in an infinitely long layer of depth T,
   by conformal mapping as in Polubarinova-Kochina (1962, Theory of Ground Water Movement,
   Princeton) and Harr (1962, Groundwater and Seepage, McGraw-Hill).  The finite-depth formulas
   below are worked out here and not compared with the books' printed forms; they reduce to
   Harr's infinite-depth result and agree with the finite-volume solver (both tested).  With
   z = x + i Y (Y the depth, pile on x = 0), the map
       g = sinh(pi z / (2T)),  zeta = g^2,  omega^2 = (zeta + lambda^2) / (zeta + 1),
       lambda = sin(pi d / (2T)),
   takes the layer to the upper half omega-plane, the downstream surface to lambda < omega < 1,
   the upstream surface to -1 < omega < -lambda, the pile to |omega| < lambda and the base to
   |omega| > 1; there the complex potential is W = C int d omega / sqrt((omega^2 - lambda^2)
   (omega^2 - 1)) with C = k dh / (2 K(lambda)) (K: complete elliptic integral of the first
   kind, modulus lambda).  The stream function along the downstream surface from the pile to x,
   psi(x) = C F(phi, lambda'), sin^2 phi = (1 - lambda^2 / omega^2) / lambda'^2, lambda'^2 =
   1 - lambda^2 (F: incomplete elliptic integral of the first kind), gives the exit gradient
   i(x) = d psi / dx / k; at the pile face i_E = pi dh / (4 T lambda K(lambda)), which tends to
   Harr's infinite-depth i_E = dh / (pi d) as T / d grows (and i(x) to dh / (pi sqrt(x^2 + d^2))).
   Used here to check the finite-volume solver, and reported next to it.
"""
from __future__ import annotations

import math

import numpy as np

_GL_X, _GL_W = np.polynomial.legendre.leggauss(96)


def elliptic_f(phi: float, k: float) -> float:
    """Incomplete elliptic integral of the first kind F(phi, k) = int_0^phi (1 - k^2 sin^2 t)^-1/2 dt
    (Gauss-Legendre, 96 nodes: the integrand is analytic for k < 1; ~1e-12 for k <= 0.99)."""
    if not 0.0 <= k < 1.0:
        raise ValueError(f"elliptic_f: modulus k = {k} must lie in [0, 1)")
    t = 0.5 * phi * (_GL_X + 1.0)
    return float(0.5 * phi * np.sum(_GL_W / np.sqrt(1.0 - (k * np.sin(t)) ** 2)))


def elliptic_k(k: float) -> float:
    """Complete elliptic integral of the first kind K(k) = F(pi/2, k)."""
    return elliptic_f(0.5 * math.pi, k)


def _omega_surface(x: float, depth: float, lam: float) -> float:
    """omega of the downstream surface point at distance x >= 0 from a thin pile."""
    zeta = math.sinh(math.pi * x / (2.0 * depth)) ** 2
    return math.sqrt((zeta + lam * lam) / (zeta + 1.0))


def thin_pile_stream_function(x: float, depth: float, embedment: float, dh: float) -> float:
    """psi(x) / k [m]: the seepage per unit k leaving the downstream surface between the pile
    (x = 0) and x, for a pile of zero thickness (conformal mapping, module docstring)."""
    lam = math.sin(math.pi * embedment / (2.0 * depth))
    lamc = math.sqrt(1.0 - lam * lam)
    om = _omega_surface(x, depth, lam)
    s2 = min(1.0, max(0.0, (1.0 - lam * lam / (om * om)) / (lamc * lamc)))
    return dh / (2.0 * elliptic_k(lam)) * elliptic_f(math.asin(math.sqrt(s2)), lamc)


def thin_pile_exit_gradient_mean(depth: float, embedment: float, dh: float, width: float) -> float:
    """Mean exit gradient over the first ``width`` of the downstream surface next to a thin pile
    in a layer of finite depth: psi(width) / (k width)."""
    return thin_pile_stream_function(width, depth, embedment, dh) / width


def thin_pile_exit_gradient_face(depth: float, embedment: float, dh: float) -> float:
    """Exit gradient at the downstream face of a thin pile, i_E = pi dh / (4 T lambda K(lambda))
    (-> dh / (pi d), Harr 1962, for T >> d)."""
    lam = math.sin(math.pi * embedment / (2.0 * depth))
    return math.pi * dh / (4.0 * depth * lam * elliptic_k(lam))


class LaplaceSheetPile:
    """Finite-volume head field of the sheet-pile geometry (module docstring, item 1).

    Arguments (SI): ``length`` L and ``depth`` T of the layer [m], the pile's faces ``pile_x0`` <=
    ``pile_x1`` and its ``embedment`` d below the surface [m], the surface heads ``h_up`` (x < x0)
    and ``h_down`` (x > x1) [m], the ``cell`` size [m] (the pile's faces, its tip and T must lie on
    cell faces)."""

    def __init__(self, length, depth, pile_x0, pile_x1, embedment, h_up=1.0, h_down=0.0, cell=0.00125):
        self.L, self.T, self.d, self.cell = float(length), float(depth), float(embedment), float(cell)
        self.x0, self.x1, self.h_up, self.h_down = float(pile_x0), float(pile_x1), float(h_up), float(h_down)
        nx, ny = round(self.L / cell), round(self.T / cell)
        for name, v in (("length", self.L), ("depth", self.T), ("pile_x0", self.x0), ("pile_x1", self.x1),
                        ("embedment", self.d)):
            if abs(v / cell - round(v / cell)) > 1e-6:
                raise ValueError(f"LaplaceSheetPile: {name} = {v} m is not a whole number of cells ({cell} m)")
        self.nx, self.ny = nx, ny
        self.xc = (np.arange(nx) + 0.5) * cell
        self.yc = (np.arange(ny) + 0.5) * cell
        X, Y = np.meshgrid(self.xc, self.yc)                        # (ny, nx)
        in_pile_rows = Y > self.T - self.d
        self.active = ~(in_pile_rows & (X > self.x0) & (X < self.x1))
        a = self.active
        cx = (a[:, :-1] & a[:, 1:]).astype(float)                   # faces between columns
        xf = (np.arange(1, nx)) * cell                              # their x
        barrier = (xf[None, :] >= self.x0 - 1e-12) & (xf[None, :] <= self.x1 + 1e-12) & in_pile_rows[:, :-1]
        cx[barrier] = 0.0
        cy = (a[:-1, :] & a[1:, :]).astype(float)
        cd = np.where(a[-1, :], 2.0, 0.0)                           # half cell to the surface head
        hd = np.where(self.xc < self.x0, self.h_up, self.h_down)
        self._cx, self._cy, self._cd = cx, cy, cd
        self.h = self._solve(hd)

    def _apply(self, h):
        cx, cy = self._cx, self._cy
        out = np.zeros_like(h)
        fx = cx * (h[:, :-1] - h[:, 1:])
        out[:, :-1] += fx
        out[:, 1:] -= fx
        fy = cy * (h[:-1, :] - h[1:, :])
        out[:-1, :] += fy
        out[1:, :] -= fy
        out[-1, :] += self._cd * h[-1, :]
        return np.where(self.active, out, h)

    def _solve(self, hd):
        b = np.zeros((self.ny, self.nx))
        b[-1, :] = self._cd * hd
        diag = np.zeros_like(b)
        diag[:, :-1] += self._cx
        diag[:, 1:] += self._cx
        diag[:-1, :] += self._cy
        diag[1:, :] += self._cy
        diag[-1, :] += self._cd
        diag = np.where(self.active, diag, 1.0)
        h = np.full_like(b, 0.5 * (self.h_up + self.h_down)) * self.active
        r = b - self._apply(h)
        z = r / diag
        p = z.copy()
        rz = float(np.sum(r * z))
        bn = float(np.linalg.norm(b))
        for it in range(20 * (self.nx + self.ny) + 1000):
            ap = self._apply(p)
            alpha = rz / float(np.sum(p * ap))
            h += alpha * p
            r -= alpha * ap
            if np.linalg.norm(r) < 1e-11 * bn:
                self.iterations = it + 1
                return h
            z = r / diag
            rz, rz_old = float(np.sum(r * z)), rz
            p = z + (rz / rz_old) * p
        raise RuntimeError("LaplaceSheetPile: conjugate gradients did not converge")

    def line_mean(self, y: float, xa: float, xb: float) -> float:
        """Mean head along the segment xa < x < xb at height y [m]: over the cell columns whose
        centres lie in it, the head interpolated linearly between the two cell centres that bracket
        y (the surface head above the top centre)."""
        cols = np.nonzero((self.xc > xa) & (self.xc < xb))[0]
        if len(cols) == 0:
            raise ValueError(f"line_mean: no cell column in ({xa}, {xb})")
        j = int(math.floor(y / self.cell - 0.5))
        if not 0 <= j < self.ny:
            raise ValueError(f"line_mean: y = {y} m is outside the cell centres")
        lo = self.h[j, cols]
        if j + 1 < self.ny:
            hi, y_hi = self.h[j + 1, cols], self.yc[j + 1]
            if not (self.active[j, cols].all() and self.active[j + 1, cols].all()):
                raise ValueError(f"line_mean: the segment at y = {y} m touches the pile")
        else:
            hi, y_hi = np.where(self.xc[cols] < self.x0, self.h_up, self.h_down), self.T
        f = (y - self.yc[j]) / (y_hi - self.yc[j])
        return float(np.mean(lo + f * (hi - lo)))

    def surface_exit_gradient(self, xa: float, xb: float) -> float:
        """Mean vertical exit gradient through the surface over the cell columns with centres in
        (xa, xb): the half-cell flux 2 (h_top - h_surface) / cell, per unit k."""
        cols = np.nonzero((self.xc > xa) & (self.xc < xb) & self.active[-1, :])[0]
        hs = np.where(self.xc[cols] < self.x0, self.h_up, self.h_down)
        return float(np.mean(2.0 * (self.h[-1, cols] - hs) / self.cell))

    def flow(self) -> float:
        """Total seepage per unit k leaving the downstream surface [m]."""
        cols = np.nonzero((self.xc > self.x1) & self.active[-1, :])[0]
        return float(np.sum(2.0 * (self.h[-1, cols] - self.h_down)))
