"""Reductions of water-soil (seepage) runs: water pressure at probe points, hydraulic head and
gradient, reservoir levels, Darcy flux.

All functions take plain particle arrays (x, y, values, type, mass, rho), so they work on a live
:class:`~scoursph.Simulation` (``sim.x`` ...) as on a frame read back from HDF5.  Units SI: p [Pa],
head [m], gradient [1], flux [m s-1].

Hydraulic head h = p / gamma_w + y (Darcy's law q = -k grad h); the hydraulic gradient between
two points, i = (h_1 - h_2) / |x_1 - x_2|, is positive from the higher head to the lower.
"""
from __future__ import annotations

import math
import numpy as np

from ..constants import FLUID, G, SOIL
from ..kernel import shepard


def water_pressure(x, y, p, kind, points, h: float) -> np.ndarray:
    """Water (pore) pressure [Pa] interpolated from the water particles at each point."""
    m = np.asarray(kind) == FLUID
    return shepard(np.asarray(x)[m], np.asarray(y)[m], np.asarray(p)[m], points, h)


def hydraulic_head(p, y, rho_w: float = 1000.0, g: float = G):
    """Hydraulic head h = p / (rho_w g) + y [m]."""
    return np.asarray(p) / (rho_w * g) + np.asarray(y)


def hydraulic_gradient(head_1, head_2, distance: float):
    """i = (h_1 - h_2) / distance [1] between two probes a distance apart [m]."""
    if not distance > 0:
        raise ValueError(f"hydraulic_gradient: distance = {distance} m must be > 0")
    return (np.asarray(head_1) - np.asarray(head_2)) / distance


def gradient_between(x, y, p, kind, point_1, point_2, h: float, rho_w: float = 1000.0,
                     g: float = G) -> float:
    """Hydraulic gradient from point_1 to point_2 from the SPH-interpolated water pressure."""
    pr = water_pressure(x, y, p, kind, [point_1, point_2], h)
    heads = hydraulic_head(pr, [point_1[1], point_2[1]], rho_w, g)
    return float(hydraulic_gradient(heads[0], heads[1], math.dist(point_1, point_2)))


def water_level(x, y, kind, mass, rho, x_range, y_ref: float, dx: float) -> float:
    """Free-surface level of a reservoir x_range[0] < x < x_range[1] [m]: y_ref plus the volume
    of its water above y_ref over its width, a particle straddling y_ref (within dx/2) counted
    by the fraction above, so the level moves smoothly as water crosses y_ref."""
    x, y = np.asarray(x), np.asarray(y)
    m = (np.asarray(kind) == FLUID) & (x > x_range[0]) & (x < x_range[1])
    vol = np.asarray(mass)[m] / np.asarray(rho)[m]
    frac = np.clip((y[m] - y_ref) / dx + 0.5, 0.0, 1.0)
    return float(y_ref + (vol * frac).sum() / (x_range[1] - x_range[0]))


def darcy_flux(y, vy, kind, y_section: float, half_width: float, x_range=(-math.inf, math.inf), x=None):
    """Darcy flux q = mean vertical water velocity minus mean soil velocity in the band
    |y - y_section| < half_width [m s-1] (water particles carry the flux relative to the skeleton,
    core/coupling_seepage.c); positive upward."""
    y, vy, kind = np.asarray(y), np.asarray(vy), np.asarray(kind)
    band = np.abs(y - y_section) < half_width
    if x is not None:
        band &= (np.asarray(x) > x_range[0]) & (np.asarray(x) < x_range[1])
    w, s = band & (kind == FLUID), band & (kind == SOIL)
    if not w.any():
        raise ValueError(f"darcy_flux: no water particle within {half_width} m of y = {y_section} m")
    return float(vy[w].mean() - (vy[s].mean() if s.any() else 0.0))


def probe_gradient(probes, upper: str, lower: str, rho_w: float = 1000.0, g: float = G):
    """Hydraulic gradient i = (h_upper - h_lower) / distance between two named probes of a
    run.probes() dataset, over time (an xarray DataArray, units 1)."""
    a, b = probes.sel(probe=upper), probes.sel(probe=lower)
    dist = math.hypot(float(a.x) - float(b.x), float(a.y) - float(b.y))
    if not dist > 0:
        raise ValueError(f"probe_gradient: probes {upper} and {lower} are at the same point")
    i = ((a.p / (rho_w * g) + float(a.y)) - (b.p / (rho_w * g) + float(b.y))) / dist
    i.attrs = dict(units="1", long_name=f"hydraulic gradient {upper} -> {lower}")
    return i.drop_vars([v for v in ("probe", "x", "y") if v in i.coords])


def head_difference(gauges, upstream: str, downstream: str):
    """Head difference [m] between two water-level gauges of a run (``run.gauges()``, a
    (time, gauge) dataset): level(upstream) - level(downstream), a time series with units.  In
    still water both free surfaces are at atmospheric pressure, so the difference of their
    levels is the difference of hydraulic head that drives the seepage between them."""
    d = gauges["level"].sel(gauge=upstream) - gauges["level"].sel(gauge=downstream)
    d = d.drop_vars([c for c in ("gauge", "x", "y_lo", "y_hi") if c in d.coords])
    d.attrs = dict(units="m", long_name=f"head difference {upstream} - {downstream}")
    return d.rename("head_difference")


def permeameter(sim, soil_block: str = "soil", probes=("upper", "lower"), gauges=("up", "down")) -> dict:
    """State of a permeameter run now (config/validation/seepage_darcy.yaml): the downward Darcy
    flux q at the middle section of the soil block (the mean water velocity relative to the
    skeleton, n (v_w - v_s), in a band of +-h over the block's width), the hydraulic gradient i
    between the two probes (SPH-interpolated pore pressure, i = (h_1 - h_2) / distance, h =
    p / gamma_w + y), the measured permeability k = q / i [m s-1] and the head difference dh
    between the two gauges [m] (NaN without them)."""
    cfg = sim.config
    block = next(b for b in cfg["blocks"] if b["name"] == soil_block)
    at = {p["name"]: p["at"] for p in cfg.get("probes", [])}
    h = sim.params["h"]
    y_mid = 0.5 * (block["lo"][1] + block["hi"][1])
    q = -darcy_flux(sim.y, sim.vy, sim.type, y_mid, h, (block["lo"][0], block["hi"][0]), sim.x)
    i = gradient_between(sim.x, sim.y, sim.p, sim.type, at[probes[0]], at[probes[1]], h)
    lv = sim.gauge_levels()
    dh = lv[gauges[0]] - lv[gauges[1]] if all(g in lv for g in gauges) else math.nan
    return dict(q=q, i=i, k=q / i, dh=dh)
