"""Scour measurements on the soil phase: surface profile, scour depth and width, hydraulic gradients.

Definitions (breakwater scour issue; the landside shoulder runs from the caisson's landside face
at ``x_caisson`` to the shoulder edge at ``x_edge``, the initial shoulder level is ``z0``, the
level without any countermeasure layer):

* Soil surface z_s(x), by default the 0.5 level of the kernel soil volume fraction
  (surface_fraction.py, ``volume_fraction``), or (``particle_top``): on a fixed grid x_k, the top
  of the highest bed particle whose centre
  lies in the bin |x_i - x_k| < dx/2, i.e. max(y_i) + dx/2.  With ``bed_neighbours`` = m > 0 a
  soil particle counts as bed only when at least m other soil particles lie within 1.5 dx of
  it, so grains lifted off the bed (in suspension, or a thin splash) do not count, while the
  bed's edges stay sharp (a running mean would round the shoulder edge off and read it as
  scour).  Empty bins are NaN (no soil there).
* Scour depth SD = max over x_caisson <= x <= x_edge of (z0 - z_s(x)), and 0 when the surface
  lies everywhere at or above z0 (a countermeasure layer does not count as negative scour).
  The volume-fraction surface rounds the shoulder edge over about 2h from the start, so there
  each column's drop is taken from min(z0, its level in the first frame) (also for SW).
* Scour width SW = x_edge - (x_k - dx/2), x_k = min{x in [x_caisson, x_edge]: z_s(x) < z0 - dx/2}:
  the horizontal extent of the scour measured from the shoulder edge toward the caisson, to the
  seaward side of the most seaward scoured bin (a bin stands for the dx of bed around its
  centre), at most x_edge - x_caisson; 0 when no bin lies more than dx/2 below z0.
* Piezometric head H = p/(rho_w g) + z and the hydraulic gradient between two points
  i = (H_a - H_b)/|x_a - x_b|, positive when the head falls from a to b.
"""
from __future__ import annotations

import numpy as np

from ..constants import G, SOIL
from .surface_fraction import volume_fraction_surface


def bed_particles(x, y, dx, min_neighbours=3):
    """Mask of soil particles with at least ``min_neighbours`` others within 1.5 dx (the bed)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    r = 1.5 * dx
    cx, cy = np.floor(x / r).astype(np.int64), np.floor(y / r).astype(np.int64)
    cells: dict = {}
    for i, key in enumerate(zip(cx.tolist(), cy.tolist())):
        cells.setdefault(key, []).append(i)
    count = np.zeros(len(x), int)
    for (ix, iy), members in cells.items():
        near = [j for ox in (-1, 0, 1) for oy in (-1, 0, 1) for j in cells.get((ix + ox, iy + oy), ())]
        m, nb = np.array(members), np.array(near)
        d2 = (x[m, None] - x[None, nb]) ** 2 + (y[m, None] - y[None, nb]) ** 2
        count[m] = (d2 <= r * r).sum(axis=1) - 1           # minus the particle itself
    return count >= min_neighbours


def soil_surface(x, y, x_grid, dx, bed_neighbours=3):
    """Surface z_s on ``x_grid`` of soil particles at (x, y) with spacing ``dx`` (module doc)."""
    x, y, xg = np.asarray(x, float), np.asarray(y, float), np.asarray(x_grid, float)
    if dx <= 0:
        raise ValueError(f"dx must be > 0, got {dx}")
    if bed_neighbours and len(x):
        keep = bed_particles(x, y, dx, bed_neighbours)
        x, y = x[keep], y[keep]
    top = np.full(xg.shape, np.nan)
    order = np.argsort(x)
    xs, ys = x[order], y[order]
    lo = np.searchsorted(xs, xg - 0.5 * dx, side="left")
    hi = np.searchsorted(xs, xg + 0.5 * dx, side="left")
    for k, (a, b) in enumerate(zip(lo, hi)):
        if b > a:
            top[k] = ys[a:b].max() + 0.5 * dx
    return top


def _shoulder(x_grid, zs, x_caisson, x_edge):
    xg = np.asarray(x_grid, float)
    if not x_edge > x_caisson:
        raise ValueError(f"x_edge ({x_edge}) must lie landward of x_caisson ({x_caisson})")
    sel = (xg >= x_caisson) & (xg <= x_edge)
    return xg[sel], np.asarray(zs, float)[sel]


def _reference(x_grid, z0, z_ref, x_caisson, x_edge):
    """The level each shoulder column's drop is taken from: z0, or min(z0, z_ref) per column."""
    if z_ref is None:
        return z0
    _, r = _shoulder(x_grid, z_ref, x_caisson, x_edge)
    return np.where(np.isfinite(r), np.fmin(z0, r), z0)


def scour_depth(x_grid, zs, z0, x_caisson, x_edge, z_ref=None):
    """SD: largest drop of z_s below z0 on the shoulder [x_caisson, x_edge] (>= 0) [m]; with
    ``z_ref`` (the surface at the start) the drop of each column is taken from min(z0, z_ref)."""
    _, z = _shoulder(x_grid, zs, x_caisson, x_edge)
    ref = _reference(x_grid, z0, z_ref, x_caisson, x_edge)
    drop = (ref - z)[np.isfinite(z)]
    return float(max(0.0, drop.max())) if drop.size else 0.0


def scour_width(x_grid, zs, z0, x_caisson, x_edge, dx, z_ref=None):
    """SW: extent from the shoulder edge toward the caisson where z_s < z0 - dx/2 (z0, or
    min(z0, z_ref) per column as for scour_depth) [m]."""
    xs, z = _shoulder(x_grid, zs, x_caisson, x_edge)
    ref = _reference(x_grid, z0, z_ref, x_caisson, x_edge)
    scoured = np.isfinite(z) & (z < ref - 0.5 * dx)
    if not scoured.any():
        return 0.0
    return float(min(x_edge - x_caisson, x_edge - (xs[scoured].min() - 0.5 * dx)))


def piezometric_head(p, z, rho_w=1000.0, g=G):
    """H = p/(rho_w g) + z [m] (p gauge pressure [Pa], z elevation [m])."""
    return np.asarray(p, float) / (rho_w * g) + np.asarray(z, float)


def hydraulic_gradient(p_a, z_a, p_b, z_b, distance, rho_w=1000.0, g=G):
    """i = (H_a - H_b)/distance [1], positive when the head falls from point a to point b."""
    if not distance > 0:
        raise ValueError(f"distance must be > 0, got {distance}")
    return (piezometric_head(p_a, z_a, rho_w, g) - piezometric_head(p_b, z_b, rho_w, g)) / distance


# -- a scour run's time series ----------------------------------------------------------
GRADIENT_WINDOW = 0.1   # [s] running mean of the probe gradients before taking (i_y)_max


def running_mean(t, v, window):
    """Centred running mean of v(t) over ``window`` [s] (NaN-aware; the ends use what exists)."""
    t, v = np.asarray(t, float), np.asarray(v, float)
    out = np.full(v.shape, np.nan)
    for k in range(len(t)):
        sel = (np.abs(t - t[k]) <= 0.5 * window + 1e-12) & np.isfinite(v)
        if sel.any():
            out[k] = v[sel].mean()
    return out


SURFACES = ("volume_fraction", "particle_top")


def surfaces(x, y, x_grid, dx, h, bed_neighbours=3) -> dict:
    """Both soil surfaces on x_grid: volume_fraction (surface_fraction.py, the particles' initial
    volume dx^2) and particle_top (soil_surface)."""
    return dict(volume_fraction=volume_fraction_surface(x, y, x_grid, dx, h),
                particle_top=soil_surface(x, y, x_grid, dx, bed_neighbours))


def scour_dataset(h5, bed_neighbours=3, surface="volume_fraction"):
    """The scour issue's per-case measurement of a scour run (a scene built by
    breakwater.scour_scene, whose ``metadata.scour`` names the geometry) as an xarray.Dataset:

    * ``time``: simulated time minus the start of the overtopping (negative in the seepage
      start-up phase); ``x``: the particle columns over the whole mound;
    * ``z_s`` (time, x): the soil surface profile of ``surface``: volume_fraction (the kernel
      soil volume fraction's 0.5 level, surface_fraction.py) or particle_top (soil_surface, bed
      filter ``bed_neighbours``);
    * ``SD``, ``SW`` (time): scour depth and width (scour_depth, scour_width) of that surface,
      and ``SD_<other>``, ``SW_<other>``, ``SD_max_<other>``, ``SW_max_<other>`` of the other
      surface, to compare them;
    * ``p`` (time, probe): the probes' water pressure; ``i_x`` (CH1 -> CH2) and ``i_y``
      (CH2 -> CH3) hydraulic gradients (time);
    * ``level`` (time, gauge) and ``level_difference`` (time): the levels of the seaside
      reservoir and the landside basin (gauges sea, land) and their difference;
    * scalars ``SD_max``, ``SW_max`` (maxima over the overtopping, time >= 0) and ``i_y_max``,
      ``i_x_max`` (maxima over the overtopping of the gradients' running mean over
      GRADIENT_WINDOW, which filters the SPH pressure noise of single frames);
    * the case's parameters (head, countermeasure, spacing, geometry) as attributes."""
    import json

    import xarray as xr

    from ..engine.reader import open_finished

    run = open_finished(h5)
    meta = (run.config.get("metadata") or {}).get("scour")
    if not meta:
        raise ValueError(f"{run.path}: not a scour run (its config has no metadata.scour)")
    dx = float(run.config["particles"]["spacing"])
    x_lo, x_hi = meta["x_profile"]
    lo = float(run.config["domain"]["lo"][0])
    k0, k1 = int(np.floor((x_lo - lo) / dx)), int(np.ceil((x_hi - lo) / dx))
    x_grid = lo + (np.arange(k0, k1) + 0.5) * dx          # the particle columns
    t = np.asarray(run.times, float) - float(meta["overflow_start"])
    if surface not in SURFACES:
        raise ValueError(f"surface must be one of {', '.join(SURFACES)}, got {surface!r}")
    other = next(s_ for s_ in SURFACES if s_ != surface)
    h = float(run.config["particles"].get("h_factor", 1.2)) * dx
    zs_all = {s_: np.full((len(t), len(x_grid)), np.nan) for s_ in SURFACES}
    for k, fr in enumerate(run.frames()):
        soil = fr["type"].values == SOIL
        for s_, z in surfaces(fr["x"].values[soil], fr["y"].values[soil], x_grid, dx, h, bed_neighbours).items():
            zs_all[s_][k] = z
    z0, xc, xe = float(meta["z0"]), float(meta["x_caisson"]), float(meta["x_edge"])
    # volume_fraction reads the shoulder edge rounded by the kernel from the start: each column's
    # drop is taken from its level at the start where that is below z0 (particle_top reads z0 there)
    ref = {s_: zs_all[s_][0] if s_ == "volume_fraction" and len(t) else None for s_ in SURFACES}
    sd_sw = {s_: (np.array([scour_depth(x_grid, z, z0, xc, xe, ref[s_]) for z in zs_all[s_]]),
                  np.array([scour_width(x_grid, z, z0, xc, xe, dx, ref[s_]) for z in zs_all[s_]])) for s_ in SURFACES}
    zs, (SD, SW) = zs_all[surface], sd_sw[surface]

    pr = run.probes()
    n = min(len(t), pr.sizes["time"])
    pos = {name: (float(pr.x.sel(probe=name)), float(pr.y.sel(probe=name))) for name in pr.probe.values}
    p = np.full((len(t), pr.sizes["probe"]), np.nan)
    p[:n] = pr.p.values[:n]
    col = {name: j for j, name in enumerate(pr.probe.values)}

    def grad(a, b):
        (xa, ya), (xb, yb) = pos[a], pos[b]
        return hydraulic_gradient(p[:, col[a]], ya, p[:, col[b]], yb, float(np.hypot(xa - xb, ya - yb)))

    i_x, i_y = grad("CH1", "CH2"), grad("CH2", "CH3")
    over = t >= -1e-9

    def peak(v):
        v = v[over]
        return float(np.nanmax(v)) if np.isfinite(v).any() else np.nan

    i_x_s, i_y_s = running_mean(t, i_x, GRADIENT_WINDOW), running_mean(t, i_y, GRADIENT_WINDOW)

    def var(dims, data, units, long_name, **kw):
        return xr.Variable(dims, data, attrs=dict(units=units, long_name=long_name, **kw))

    how = dict(volume_fraction="the highest level where the kernel soil volume fraction falls through 0.5",
               particle_top=f"top of the highest bed soil particle per column + dx/2; bed: >= {bed_neighbours} "
                            f"soil neighbours within 1.5 dx")
    top = lambda v: max(0.0, float(v[over].max())) if over.any() else np.nan  # noqa: E731
    ds = xr.Dataset(
        dict(z_s=var(("time", "x"), zs, "m", "soil surface elevation", comment=how[surface]),
             SD=var(("time",), SD, "m", "scour depth below the initial shoulder level"),
             SW=var(("time",), SW, "m", "scour width from the shoulder edge toward the caisson"),
             p=var(("time", "probe"), p, "Pa", "pore-water pressure at the probe (gauge)"),
             i_x=var(("time",), i_x, "1", "horizontal hydraulic gradient CH1 -> CH2"),
             i_y=var(("time",), i_y, "1", "vertical hydraulic gradient CH2 -> CH3 (upward)"),
             SD_max=var((), top(SD), "m", "maximum scour depth over the overtopping"),
             SW_max=var((), top(SW), "m", "maximum scour width over the overtopping"),
             i_x_max=var((), peak(i_x_s), "1", "maximum horizontal hydraulic gradient over the overtopping",
                         comment=f"of the running mean over {GRADIENT_WINDOW} s"),
             i_y_max=var((), peak(i_y_s), "1", "maximum vertical hydraulic gradient over the overtopping",
                         comment=f"of the running mean over {GRADIENT_WINDOW} s")),
        coords=dict(time=var(("time",), t, "s", "time since the start of overtopping"),
                    x=var(("x",), x_grid, "m", "horizontal position"),
                    probe=("probe", [str(v) for v in pr.probe.values]),
                    probe_x=var(("probe",), [pos[k][0] for k in pr.probe.values], "m", "probe x"),
                    probe_y=var(("probe",), [pos[k][1] for k in pr.probe.values], "m", "probe y")))
    od, ow = sd_sw[other]
    for name, v, what in ((f"SD_{other}", od, "scour depth"), (f"SW_{other}", ow, "scour width")):
        ds[name] = var(("time",), v, "m", f"{what}, surface {other}", comment=how[other])
        ds[name.replace("_", "_max_", 1)] = var((), top(v), "m", f"maximum {what} over the overtopping, surface {other}")
    ds.attrs["surface"] = surface
    if "gauges" in run.config:  # the held levels and the head difference they give
        gs = run.gauges()
        lv = np.full((len(t), gs.sizes["gauge"]), np.nan)
        m = min(len(t), gs.sizes["time"])
        lv[:m] = gs["level"].values[:m]
        names = [str(v) for v in gs.gauge.values]
        ds["level"] = xr.Variable(("time", "gauge"), lv, attrs=dict(units="m", long_name="water level at the gauge"))
        ds = ds.assign_coords(gauge=("gauge", names))
        ds["gauge"].attrs.update(long_name="level gauge name")
        if {"sea", "land"} <= set(names):
            ds["level_difference"] = var(("time",), lv[:, names.index("sea")] - lv[:, names.index("land")], "m",
                                         "measured head difference, seaside level - landside level")
    ds["probe"].attrs.update(long_name="probe name")
    ds.attrs.update(case=str(meta["case"]), head=float(meta["head"]), countermeasure=str(meta["countermeasure"]),
                    spacing=dx, shoulder_level=z0, x_caisson=xc, x_edge=xe,
                    overflow_start=float(meta["overflow_start"]), overflow_flux=float(meta["overflow_flux"]),
                    breakwater=json.dumps(meta["breakwater"]), source=str(run.path),
                    status=str(run.attrs.get("status", "")))
    return ds
