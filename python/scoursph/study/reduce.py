"""Per-case measurements of a study and their reduction to one dataset (the workflow's
``measure`` and ``reduce`` rules).

Each case becomes an ``xarray.Dataset`` over ``time`` with CF attributes (``units`` as UDUNITS
strings, ``long_name``), the case's axis values as scalar coordinates, and its run status.
:func:`reduce_cases` stacks them along ``case`` (dims (case, time)), and :func:`summary_table`
gives one tidy row per case; a case that went unstable or has no measurement is kept with its
status (never dropped).

Dam break (quantity ``dam_break_front``): the surge front Z = z/a against T = t sqrt(g/a) per
frame and its largest relative error against Martin & Moyce (1952), as measure.dam_break.front_error
(each reference point with its error bar in T).
"""
from __future__ import annotations

import csv
import datetime as _dt
import json
import math
import os
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import xarray as xr

from ..measure.dam_break import dambreak_scales, front_error, front_position, load_front_reference
from ..engine.reader import open_finished
from ..scene.config import config_hash
from .design import AXES, axis_attrs

STATUS_OK = "completed"


def _var(dims, data, units, long_name, **extra):
    return xr.Variable(dims, data, attrs=dict(units=units, long_name=long_name, **extra))


def _history(what: str) -> str:
    return f"{_dt.datetime.now(_dt.timezone.utc).isoformat(timespec='seconds')} scoursph {what}"


def dam_break_front(h5: str | os.PathLike, reference: str | os.PathLike, error_window=(0.4, 2.5),
                    t_bar: float = 0.05) -> xr.Dataset:
    """Front of one dam-break run per frame, and its error against the reference CSV (a run that
    is not finished is refused: reader.open_finished)."""
    run = open_finished(h5)
    a, g, x_wall = dambreak_scales(run.config)
    diag = run.diagnostics()
    t = np.asarray(run.times, float)
    front = np.array([front_position(fr["x"].values, fr["type"].values) for fr in run.frames()]) - x_wall
    T, Z = t * math.sqrt(g / a), front / a
    ref_T, ref_Z = load_front_reference(reference)
    err = front_error(T, Z, ref_T, ref_Z, *error_window, t_bar)
    lo, hi = error_window
    ds = xr.Dataset(
        dict(front=_var(("time",), front, "m", "surge front distance from the back wall"),
             Z=_var(("time",), Z, "1", "dimensionless surge front z/a"),
             T=_var(("time",), T, "1", "dimensionless time t sqrt(g/a)"),
             ekin=_var(("time",), diag["ekin"].values, "J m-1", "kinetic energy per unit depth"),
             max_rho_err=_var(("time",), diag["max_rho_err"].values, "1", "maximum relative density deviation"),
             front_error=_var((), err, "1", "max relative front error vs Martin & Moyce",
                              comment=f"measure.dam_break.front_error: reference points {lo:g} <= T <= {hi:g}, "
                                      f"each with its error bar T +- {t_bar:g}")),
        coords=dict(time=_var(("time",), t, "s", "simulated time")))
    ds.attrs.update(column_width=a, reference=str(reference))
    return ds


def scour(h5: str | os.PathLike, bed_neighbours: int = 3) -> xr.Dataset:
    """A breakwater scour case (scour.scour_dataset): SD, SW, z_s(x), probe pressures, i_x,
    i_y over time, and SD_max, SW_max, i_x_max, i_y_max.  The case's status and attributes
    (head, countermeasure) are the measurement's own (measure_case sets the status)."""
    from ..measure.scour import scour_dataset
    ds = scour_dataset(h5, bed_neighbours=bed_neighbours)
    keep = {k: ds.attrs[k] for k in ("head", "countermeasure", "spacing", "shoulder_level", "x_caisson", "x_edge",
                                    "overflow_start", "overflow_flux", "breakwater")}
    ds.attrs = keep
    return ds


QUANTITIES = {  # quantity -> (function, the measure keys it takes)
    "dam_break_front": (lambda h5, reference, **kw: dam_break_front(h5, reference, **kw),
                        ("reference", "error_window", "t_bar")),
    "scour": (scour, ("bed_neighbours",)),
}


def measure_case(h5: str | os.PathLike, run_summary: str | os.PathLike, case: str, values: Mapping,
                 measure: Mapping, study: str = "") -> xr.Dataset:
    """The measurement of one case: the quantity of ``measure`` (the study config's section),
    the run's summary (status, wall time, particles, steps) and the axis values as coordinates."""
    run = open_finished(h5)  # first: an output its run did not close is refused with the reason
    summ = json.loads(Path(run_summary).read_text())
    q = measure["quantity"]
    fn, keys = QUANTITIES[q]
    ds = fn(h5, **{k: measure[k] for k in keys if k in measure})
    for k, units, name in (("wall_s", "s", "wall-clock run time"), ("particles", "1", "number of particles"),
                           ("steps", "1", "time steps taken")):
        ds[{"wall_s": "run_time"}.get(k, k)] = _var((), summ.get(k, math.nan), units, name)
    for a, v in values.items():
        ds.coords[a] = xr.Variable((), _axis_value(a, v), attrs=axis_attrs(a))
    dx = run.config.get("particles", {}).get("spacing", math.nan)
    ds["particle_spacing"] = _var((), float(dx), "m", "particle spacing")
    ds.attrs.update(case=case, study=study, quantity=q, status=summ["status"], message=summ.get("message", ""),
                    source="scoursph SPH engine", history=_history("measure"),
                    config_hash=config_hash(run.config), axes=" ".join(values))
    return ds


def _axis_value(axis: str, v):
    """An axis value for netCDF: numeric axes as float (NaN when the scene has none)."""
    if AXES[axis].numeric:
        return math.nan if v is None else float(v)
    return "" if v is None else str(v)


def _missing(case: str, values: Mapping, why: str) -> xr.Dataset:
    ds = xr.Dataset(attrs=dict(case=case, status="missing", message=why))
    for a, v in values.items():
        ds.coords[a] = xr.Variable((), _axis_value(a, v), attrs=axis_attrs(a))
    return ds


def reduce_cases(paths: Mapping[str, str | os.PathLike], cases: Mapping[str, Mapping], study: str = "") -> xr.Dataset:
    """All cases in one dataset with dims (case, time); axes as coordinates over ``case``.

    ``paths`` maps a case to its measurement netCDF; a case of ``cases`` without one (or with an
    unreadable file) is kept as status ``missing``.  ``status`` and ``message`` are variables
    over ``case``."""
    parts = []
    for case, values in cases.items():
        p = paths.get(case)
        if p is None or not Path(p).exists():
            parts.append(_missing(case, values, f"no measurement {p}"))
            continue
        try:
            with xr.open_dataset(p, engine="h5netcdf") as f:
                parts.append(f.load())
        except (OSError, ValueError) as e:
            parts.append(_missing(case, values, f"unreadable measurement {p}: {e}"))
    axes = list(dict.fromkeys(a for v in cases.values() for a in v))
    stacked = []
    for ds in parts:
        d = ds.copy()
        status, message = d.attrs.get("status", "missing"), d.attrs.get("message", "")
        d["status"] = _var((), status, "1", "run status (completed, or why it stopped)")
        d["message"] = _var((), message, "1", "diagnostic of a run that stopped")
        d.attrs = {}
        d = d.drop_vars([a for a in axes if a in d.coords]).expand_dims(case=[ds.attrs["case"]])
        for a in axes:  # axes as coordinates over case (NaN / "" where a case has no value)
            v = ds.coords[a].values if a in ds.coords else _axis_value(a, None)
            d.coords[a] = xr.Variable(("case",), [v], attrs=axis_attrs(a))
        stacked.append(d)
    out = xr.concat(stacked, dim="case", join="outer", combine_attrs="drop", coords="minimal",
                    compat="override", data_vars="all")
    out["case"].attrs.update(long_name="case id")
    out["status"].attrs.update(units="1", long_name="run status (completed, or why it stopped)")
    out["message"].attrs.update(units="1", long_name="diagnostic of a run that stopped")
    ref = next((p for p in parts if p.attrs.get("status") not in (None, "missing")), None)
    for k in ("units", "long_name"):
        for v in out.variables:
            src = next((p[v].attrs for p in parts if v in p.variables and p[v].attrs), None)
            if src and k in src:
                out[v].attrs[k] = src[k]
    out.attrs.update(study=study, source="scoursph SPH engine", history=_history("reduce"),
                     quantity=ref.attrs.get("quantity", "") if ref is not None else "",
                     cases=" ".join(cases), axes=" ".join(axes))
    return out


def summary_table(ds: xr.Dataset, summaries: Mapping[str, str | os.PathLike] | None = None) -> list[dict]:
    """One row per case: axis values, status, the scalar measurements and the run's cost."""
    axes = ds.attrs.get("axes", "").split()
    rows = []
    for k, case in enumerate(ds["case"].values):
        row = {"case": str(case)}
        for a in axes:
            v = ds[a].values[k]
            row[a] = v.item() if hasattr(v, "item") else v
        row["status"] = str(ds["status"].values[k])
        for v in ds.data_vars:
            if ds[v].dims == ("case",) and v not in ("status", "message"):
                x = ds[v].values[k]
                row[v] = float(x) if np.isfinite(x) else math.nan
        row["particle_steps_per_s"] = (row["particles"] * row["steps"] / row["run_time"]
                                       if row.get("run_time", 0) and row["run_time"] > 0 else math.nan)
        row["message"] = str(ds["message"].values[k])
        rows.append(row)
    return rows


def write_summary_csv(rows: Sequence[dict], path: str | os.PathLike) -> Path:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with p.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    return p


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(p.name + ".tmp")
    ds.to_netcdf(tmp, engine="h5netcdf", invalid_netcdf=False)
    os.replace(tmp, p)
    return p
