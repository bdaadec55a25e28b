"""Per-case measurements of a study and their reduction to one dataset (the workflow's
``measure`` and ``reduce`` rules).

Each run (a case's member) becomes an ``xarray.Dataset`` over ``time`` with CF attributes
(``units`` as UDUNITS strings, ``long_name``), the case's axis values as scalar coordinates, and
its run status.  :func:`reduce_cases` stacks them along ``member`` and ``case`` (dims (case,
member, time)) and adds the members' statistics (mean, spread, 95 % intervals of the mean);
:func:`case_means` is the view by case, and :func:`summary_table` gives one tidy row per case; a
run that went unstable or has no measurement is kept with its status (never dropped).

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
from .statistics import BOOTSTRAP_MIN, CONFIDENCE, ensemble_summary, welch_difference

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


def scour(h5: str | os.PathLike, bed_neighbours: int = 3, surface: str = "volume_fraction") -> xr.Dataset:
    """A breakwater scour case (scour.scour_dataset): SD, SW, z_s(x), probe pressures, i_x,
    i_y over time, and SD_max, SW_max, i_x_max, i_y_max.  The case's status and attributes
    (head, countermeasure) are the measurement's own (measure_case sets the status)."""
    from ..measure.scour import scour_dataset
    ds = scour_dataset(h5, bed_neighbours=bed_neighbours, surface=surface)
    keep = {k: ds.attrs[k] for k in ("head", "countermeasure", "spacing", "shoulder_level", "x_caisson", "x_edge",
                                    "overflow_start", "overflow_flux", "breakwater", "surface")}
    ds.attrs = keep
    return ds


QUANTITIES = {  # quantity -> (function, the measure keys it takes)
    "dam_break_front": (lambda h5, reference, **kw: dam_break_front(h5, reference, **kw),
                        ("reference", "error_window", "t_bar")),
    "scour": (scour, ("bed_neighbours", "surface")),
}


def measure_case(h5: str | os.PathLike, run_summary: str | os.PathLike, case: str, values: Mapping,
                 measure: Mapping, study: str = "", member: Mapping | None = None) -> xr.Dataset:
    """The measurement of one run ``case``: the quantity of ``measure`` (the study config's
    section), the run's summary (status, wall time, particles, steps), the axis values as
    coordinates and, for an ensemble member, ``member`` (design.member_settings: its case,
    member number, seed and start-up offset) as attributes."""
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
                    config_hash=config_hash(run.config), axes=" ".join(values), run=case, member=0)
    if member:
        ds.attrs.update(case=member["case"], member=int(member["member"]),
                        member_seed=-1 if member.get("seed") is None else int(member["seed"]),
                        member_startup_offset=float(member.get("startup_offset", 0.0)))
    return ds


def _axis_value(axis: str, v):
    """An axis value for netCDF: numeric axes as float (NaN when the scene has none)."""
    if AXES[axis].numeric:
        return math.nan if v is None else float(v)
    return "" if v is None else str(v)


def _missing(case: str, values: Mapping, why: str, run: str | None = None, member: int = 0) -> xr.Dataset:
    ds = xr.Dataset(attrs=dict(case=case, status="missing", message=why, run=run or case, member=member))
    for a, v in values.items():
        ds.coords[a] = xr.Variable((), _axis_value(a, v), attrs=axis_attrs(a))
    return ds


def _load(path, case: str, values: Mapping, run: str, member: int) -> xr.Dataset:
    if path is None or not Path(path).exists():
        return _missing(case, values, f"no measurement {path}", run, member)
    try:
        with xr.open_dataset(path, engine="h5netcdf") as f:
            return f.load()
    except (OSError, ValueError) as e:
        return _missing(case, values, f"unreadable measurement {path}: {e}", run, member)


def _on_time(ds: xr.Dataset, time) -> xr.Dataset:
    """A member's time series on its case's first member's output times (linear in time; NaN
    outside the member's own): start-up jitter shifts a member's frames against the overtopping."""
    if time is None or "time" not in ds.dims or np.array_equal(ds["time"].values, time.values):
        return ds
    return ds.interp(time=time.values)


def reduce_cases(paths: Mapping[str, str | os.PathLike], cases: Mapping[str, Mapping], study: str = "",
                 runs: Mapping[str, Sequence] | None = None, compare: Sequence[Sequence[str]] = ()) -> xr.Dataset:
    """All runs in one dataset with dims (case, member, time); axes as coordinates over ``case``.

    ``paths`` maps a run to its measurement netCDF, ``runs`` a run to its (case, member) (default:
    each case its one run of the same name); a run without a readable measurement is kept as
    status ``missing``.  ``member_status`` and ``member_message`` are over (case, member), the
    case's ``status`` over case (its one member's, else ``completed`` when every member
    completed, else how many did).
    A member's time series are put on its case's first member's times (_on_time).  Each float
    variable v over member gets the members' statistics (statistics.ensemble_summary) over its
    completed members: v_mean, v_std, v_ci_lo, v_ci_hi and, with 5 or more members,
    v_boot_lo, v_boot_hi.  ``compare``: pairs (b, a) of cases whose differences are added
    (compare_cases)."""
    runs = dict(runs) if runs is not None else {c: (c, 0) for c in cases}
    axes = list(dict.fromkeys(a for v in cases.values() for a in v))
    per_case, refs = [], []
    for case, values in cases.items():
        mine = sorted(((k, r) for r, (c, k) in runs.items() if c == case))
        members, ref_time = [], None
        for k, r in mine:
            ds = _load(paths.get(r), case, values, r, k)
            refs.append(ds)
            d = ds.copy()
            d["member_status"] = _var((), d.attrs.get("status", "missing"), "1", "run status of the member")
            d["member_message"] = _var((), d.attrs.get("message", ""), "1", "diagnostic of a member that stopped")
            d["member_seed"] = _var((), int(ds.attrs.get("member_seed", -1)), "1", "seed of the member's lattice jitter (-1: none)")
            d["member_startup_offset"] = _var((), float(ds.attrs.get("member_startup_offset", 0.0)), "s",
                                              "offset of the member's seepage start-up from the nominal")
            d.attrs = {}
            d = d.drop_vars([a for a in axes if a in d.coords])
            if ref_time is None and "time" in d.dims:
                ref_time = d["time"]
            members.append(_on_time(d, ref_time).expand_dims(member=[k]))
        c = xr.concat(members, dim="member", join="outer", combine_attrs="drop", coords="minimal",
                      compat="override", data_vars="all").expand_dims(case=[case])
        done = int(np.sum(c["member_status"].values == STATUS_OK))
        status = (str(c["member_status"].values.ravel()[0]) if len(mine) == 1 else
                  STATUS_OK if done == len(mine) else f"{done} of {len(mine)} members completed")
        c["status"] = xr.Variable(("case",), [status])
        c["message"] = xr.Variable(("case",), ["; ".join(m for m in c["member_message"].values.ravel().astype(str) if m)])
        for a in axes:  # axes as coordinates over case, the study's values (NaN / "" where a case has none)
            v = _axis_value(a, values[a]) if a in values else \
                next((m.coords[a].values for m in refs[-len(mine):] if a in m.coords), _axis_value(a, None))
            c.coords[a] = xr.Variable(("case",), [v], attrs=axis_attrs(a))
        per_case.append(c)
    out = xr.concat(per_case, dim="case", join="outer", combine_attrs="drop", coords="minimal",
                    compat="override", data_vars="all")
    out["case"].attrs.update(long_name="case id")
    out["member"].attrs.update(long_name="ensemble member", units="1")
    out["status"].attrs.update(units="1", long_name="run status of the case (completed, or how many members did)")
    out["message"].attrs.update(units="1", long_name="diagnostics of members that stopped")
    ref = next((p for p in refs if p.attrs.get("status") not in (None, "missing")), None)
    for k in ("units", "long_name"):
        for v in out.variables:
            src = next((p[v].attrs for p in refs if v in p.variables and p[v].attrs), None)
            if src and k in src:
                out[v].attrs[k] = src[k]
    _add_member_statistics(out)
    compare_cases(out, compare)
    out.attrs.update(study=study, source="scoursph SPH engine", history=_history("reduce"),
                     quantity=ref.attrs.get("quantity", "") if ref is not None else "",
                     cases=" ".join(cases), axes=" ".join(axes), members=int(out.sizes["member"]),
                     confidence=CONFIDENCE)
    return out


STATISTICS = (("mean", "ensemble mean", "member: mean"),
              ("std", "ensemble standard deviation", "member: standard_deviation"),
              ("ci_lo", "lower bound of the 95 % interval of the ensemble mean (Student t)", "member: mean"),
              ("ci_hi", "upper bound of the 95 % interval of the ensemble mean (Student t)", "member: mean"),
              ("boot_lo", "lower bound of the 95 % bootstrap percentile interval of the ensemble mean", "member: mean"),
              ("boot_hi", "upper bound of the 95 % bootstrap percentile interval of the ensemble mean", "member: mean"))
NOT_STATISTICS = ("member_seed", "member_startup_offset")


def is_statistic(name: str) -> bool:
    """Whether a study variable is a members' statistic of another (v_mean, v_std, ...)."""
    return any(name.endswith(f"_{s}") for s, _, _ in STATISTICS)


def _add_member_statistics(ds: xr.Dataset) -> None:
    """v_mean, v_std, v_ci_lo, v_ci_hi (and v_boot_* with 5 or more members) of every numeric
    variable v over member (but the members' own seed and offset), from its completed members."""
    ok = ds["member_status"] == STATUS_OK
    boot = ds.sizes["member"] >= BOOTSTRAP_MIN
    for v in [v for v in ds.data_vars if "member" in ds[v].dims and ds[v].dtype.kind in "fiu" and v not in NOT_STATISTICS]:
        da = ds[v].where(ok).transpose(..., "member")
        flat = da.values.reshape(-1, da.shape[-1])
        rows = [ensemble_summary(x) for x in flat]
        dims = tuple(d for d in da.dims if d != "member")
        for stat, name, method in STATISTICS:
            if stat.startswith("boot") and not boot:
                continue
            vals = np.array([r[stat] for r in rows], float).reshape(da.shape[:-1])
            attrs = dict(units=ds[v].attrs.get("units", ""), cell_methods=method,
                         long_name=f"{ds[v].attrs.get('long_name', v)}, {name}")
            ds[f"{v}_{stat}"] = xr.Variable(dims, vals, attrs=attrs)


NOT_COMPARED = ("run_time", "particles", "steps", "particle_spacing")


def compared_measures(ds: xr.Dataset) -> list[str]:
    """The scalar measures of a study compared between cases: numeric over (case, member), not
    a run's cost or a member's description."""
    return [v for v in ds.data_vars if ds[v].dims == ("case", "member") and ds[v].dtype.kind in "fiu"
            and v not in NOT_COMPARED and not v.startswith("member_")]


def compare_cases(ds: xr.Dataset, pairs: Sequence[Sequence[str]]) -> None:
    """For each pair (b, a), over a dimension ``pair`` labelled "b - a": of every compared
    measure v, v_diff = mean(b) - mean(a) over their completed members, its Welch interval
    v_diff_lo, v_diff_hi (statistics.welch_difference) and v_verdict (higher, lower, not
    resolved)."""
    if not pairs:
        return
    ok = ds["member_status"] == STATUS_OK
    labels = [f"{b} - {a}" for b, a in pairs]
    ds.coords["pair"] = xr.Variable(("pair",), labels, attrs=dict(long_name="case pair b - a"))
    ds.coords["pair_b"] = xr.Variable(("pair",), [b for b, _ in pairs], attrs=dict(long_name="case b of the pair"))
    ds.coords["pair_a"] = xr.Variable(("pair",), [a for _, a in pairs], attrs=dict(long_name="case a of the pair"))
    for v in compared_measures(ds):
        vals = ds[v].where(ok)
        rows = [welch_difference(vals.sel(case=a).values, vals.sel(case=b).values) for b, a in pairs]
        name, units = ds[v].attrs.get("long_name", v), ds[v].attrs.get("units", "")
        ds[f"{v}_diff"] = xr.Variable(("pair",), [r["diff"] for r in rows], attrs=dict(
            units=units, long_name=f"{name}, difference of the ensemble means b - a"))
        for key, bound in (("lo", "lower"), ("hi", "upper")):
            ds[f"{v}_diff_{key}"] = xr.Variable(("pair",), [r[key] for r in rows], attrs=dict(
                units=units, long_name=f"{name}, {bound} bound of the 95 % interval of b - a (Welch)"))
        ds[f"{v}_verdict"] = xr.Variable(("pair",), [r["verdict"] for r in rows], attrs=dict(
            units="1", long_name=f"{name}: b higher, lower or not resolved against a at 95 %"))


def case_means(ds: xr.Dataset) -> xr.Dataset:
    """The study dataset over (case, time) with each member variable replaced by its members'
    mean (v_mean; a member description such as member_status by the first member's) and the
    statistics kept beside it: what the figures, the summary table and the report show for a
    case."""
    if "member" not in ds.dims:
        return ds
    out = ds.copy()
    for v in [v for v in ds.data_vars if "member" in ds[v].dims]:
        if f"{v}_mean" in ds:
            out[v] = ds[f"{v}_mean"].assign_attrs({k: x for k, x in ds[v].attrs.items()})
        else:   # member descriptions (status, seed, ...): the first member's
            out[v] = ds[v].isel(member=0, drop=True)
    return out.drop_dims(["member", "pair"], errors="ignore")


def summary_table(ds: xr.Dataset, summaries: Mapping[str, str | os.PathLike] | None = None) -> list[dict]:
    """One row per case: axis values, status, the scalar measurements (the members' means, with
    their statistics v_std, v_ci_lo, ... when the case has several members) and the run's cost
    (a member's mean)."""
    many = ds.sizes.get("member", 1) > 1
    ds = case_means(ds)
    stats = [s for s, _, _ in STATISTICS if many and s != "mean"]   # v itself is the mean
    ds = ds.drop_vars([v for v in ds.data_vars if is_statistic(v) and not any(v.endswith(f"_{s}") for s in stats)])
    axes = ds.attrs.get("axes", "").split()
    rows = []
    for k, case in enumerate(ds["case"].values):
        row = {"case": str(case)}
        for a in axes:
            v = ds[a].values[k]
            row[a] = v.item() if hasattr(v, "item") else v
        row["status"] = str(ds["status"].values[k])
        for v in ds.data_vars:
            if ds[v].dims == ("case",) and v not in ("status", "message") and not v.startswith("member_") \
                    and ds[v].dtype.kind in "fiu":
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
