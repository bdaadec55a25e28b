"""The study report: results/report.md with the trend table (case pairs compared over their
members, when the study names pairs), the convergence with spacing (cases differing only in
spacing), the summary table, failed cases and every figure.

The summary table speaks the user's units: lengths in cm (the particle spacing in mm),
dimensionless numbers such as hydraulic gradients to 3 significant figures; results/summary.csv
keeps SI.  Figures are linked relative to the report, so results/ is self-contained (copy it
whole).
"""
from __future__ import annotations

import csv
import datetime as _dt
import os
from pathlib import Path
from typing import Mapping, Sequence

import xarray as xr


SHOWN_UNITS = {"m": ("cm", 100.0)}          # SI unit -> (unit shown, factor)
SHOWN_AS = {"particle_spacing": ("mm", 1000.0), "spacing": ("mm", 1000.0)}   # column -> (unit, factor)
COUNTS = ("particles", "steps")


def _shown(key: str, si_units: str) -> tuple[str, float]:
    """The unit a column is shown in and the factor from SI."""
    return SHOWN_AS.get(key) or SHOWN_UNITS.get(si_units, (si_units, 1.0))


def _cell(key: str, text: str, factor: float) -> str:
    """A summary.csv value as shown: counts as integers, other numbers to 3 significant figures
    after conversion, text as it is."""
    try:
        x = float(text)
    except ValueError:
        return text
    if x != x:
        return "–"
    if key in COUNTS:
        return f"{x:,.0f}"
    return f"{x * factor:#.3g}"


def _table(rows: list[dict], keys: Sequence[str], units: Mapping[str, str]) -> str:
    """The summary as a Markdown table, each numeric column in its shown unit (in its header)."""
    shown = {k: _shown(k, units.get(k, "")) for k in keys}
    head = [k + (f" [{shown[k][0]}]" if shown[k][0] not in ("", "1") else "") for k in keys]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(_cell(k, str(r.get(k, "")), shown[k][1]) for k in keys) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def _resolution(rows: list[dict]) -> str:
    """A sentence with the particle spacing and particle count of the cases."""
    def values(k):
        out = []
        for r in rows:
            try:
                x = float(r.get(k, "nan"))
            except ValueError:
                continue
            if x == x:
                out.append(x)
        return out
    dx, n = values("particle_spacing"), values("particles")
    if not dx or not n:
        return ""
    dxs = ", ".join(f"{1000 * d:.3g}" for d in sorted(set(dx)))
    count = f"{min(n):,.0f}" if min(n) == max(n) else f"{min(n):,.0f} to {max(n):,.0f}"
    return f"Particle spacing {dxs} mm; {count} particles per case (per case in the table)."


def _signed(x: float, factor: float) -> str:
    return "–" if x != x else f"{x * factor:+#.3g}"


def trend_lines(ds: xr.Dataset) -> list[str]:
    """The trend table of a study with case pairs (reduce.compare_cases): per pair and compared
    measure, b - a in the measure's shown unit with its 95 % interval and the verdict, then a
    sentence per row; no lines when the study compares no pairs."""
    if "pair" not in ds.dims:
        return []
    measures = [v[:-len("_verdict")] for v in ds.data_vars if v.endswith("_verdict")]
    members = int(ds.sizes.get("member", 1))
    lines = ["## Trends", "",
             f"Differences b - a of the ensemble means over {members} member(s) per case, with their 95 % "
             "intervals (Welch); a verdict is `not resolved` when the interval contains 0 (or a case has "
             "fewer than 2 completed members).", "",
             "| pair | measure | b - a | 95 % interval | verdict |", "|---|---|---|---|---|"]
    words = []
    for k, label in enumerate(ds["pair"].values):
        b, a = str(ds["pair_b"].values[k]), str(ds["pair_a"].values[k])
        for v in measures:
            unit, f = _shown(v, ds[v].attrs.get("units", ""))
            u = "" if unit in ("", "1") else f" {unit}"
            d, lo, hi = (float(ds[f"{v}_diff{x}"].values[k]) for x in ("", "_lo", "_hi"))
            verdict = str(ds[f"{v}_verdict"].values[k])
            lines.append(f"| {label} | {v} | {_signed(d, f)}{u} | {_signed(lo, f)} to {_signed(hi, f)}{u} | {verdict} |")
            name = ds[v].attrs.get("long_name", v)
            if verdict == "not resolved":
                words.append(f"- {label}: the {name} of {b} and {a} are not told apart "
                             f"(difference {_signed(d, f)}{u}, interval {_signed(lo, f)} to {_signed(hi, f)}{u}).")
            else:
                words.append(f"- {label}: the {name} is {verdict} in {b} than in {a}, by {_signed(d, f)}{u} "
                             f"(interval {_signed(lo, f)} to {_signed(hi, f)}{u}).")
    return lines + [""] + words + [""]


def _spacing_groups(ds: xr.Dataset) -> dict[str, list[str]]:
    """Cases that differ only in spacing, by the values of the other axes; groups of two or more
    cases, each ordered from the coarsest spacing to the finest."""
    if "spacing" not in ds.coords:
        return {}
    others = [a for a in ds.attrs.get("axes", "").split() if a != "spacing"]
    groups: dict[str, list[str]] = {}
    for k, case in enumerate(ds["case"].values):
        key = ", ".join(f"{a} = {ds[a].values[k]}" for a in others) or "all cases"
        groups.setdefault(key, []).append(str(case))
    order = lambda cs: sorted(cs, key=lambda c: -float(ds["spacing"].sel(case=c)))  # noqa: E731
    return {k: order(v) for k, v in groups.items() if len({float(ds["spacing"].sel(case=c)) for c in v}) > 1}


def convergence_lines(ds: xr.Dataset) -> list[str]:
    """The spacing convergence of the scalar measures (cases differing only in spacing): per
    spacing the ensemble mean with its 95 % interval, the relative change to the next finer
    spacing, and whether the finest two agree within their intervals (Welch's interval of their
    difference contains 0); no lines without such cases."""
    from .reduce import STATUS_OK, compared_measures
    from .statistics import welch_difference
    groups = _spacing_groups(ds)
    if not groups or "member" not in ds.dims:
        return []
    ok = ds["member_status"] == STATUS_OK
    lines = ["## Convergence with spacing", ""]
    for key, cases in groups.items():
        lines += [f"Cases {', '.join(cases)} ({key}), coarsest first; the change is to the next finer spacing.", "",
                  "| measure | " + " | ".join(f"{c} (Δd {1000 * float(ds['spacing'].sel(case=c)):.3g} mm)" for c in cases)
                  + " | change, coarsest to finest |", "|---|" + "---|" * (len(cases) + 1)]
        words = []
        for v in compared_measures(ds):
            unit, f = _shown(v, ds[v].attrs.get("units", ""))
            u = "" if unit in ("", "1") else f" {unit}"
            cells, means = [], []
            for c in cases:
                m, lo, hi = (float(ds[f"{v}_{x}"].sel(case=c)) for x in ("mean", "ci_lo", "ci_hi"))
                means.append(m)
                cells.append(f"{m * f:#.3g}{u}" + (f" [{lo * f:#.3g}, {hi * f:#.3g}]" if lo == lo else ""))
            change = ", ".join("–" if not (b == b and b != 0) else f"{100 * (b - a) / abs(b):+.0f} %"
                               for a, b in zip(means[:-1], means[1:]))
            lines.append(f"| {v} | " + " | ".join(cells) + f" | {change} |")
            vals = ds[v].where(ok)
            d = welch_difference(vals.sel(case=cases[-2]).values, vals.sel(case=cases[-1]).values)
            if d["verdict"] == "not resolved" and d["lo"] == d["lo"]:
                words.append(f"- {v}: the finest two spacings agree within their intervals "
                             f"(difference {_signed(d['diff'], f)}{u}, interval {_signed(d['lo'], f)} to "
                             f"{_signed(d['hi'], f)}{u}).")
            elif d["lo"] == d["lo"]:
                words.append(f"- {v}: the finest two spacings differ beyond their intervals "
                             f"(difference {_signed(d['diff'], f)}{u}, interval {_signed(d['lo'], f)} to "
                             f"{_signed(d['hi'], f)}{u}): not converged.")
            else:
                words.append(f"- {v}: no interval (fewer than two completed members per case): convergence not judged.")
        lines += [""] + words + [""]
    return lines


def write_markdown_report(summary_csv: str | os.PathLike, study_nc: str | os.PathLike,
                          figures: Sequence[str | os.PathLike], out_md: str | os.PathLike,
                          study: Mapping) -> Path:
    out = Path(out_md)
    with open(summary_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    with xr.open_dataset(study_nc, engine="h5netcdf") as ds:
        units = {v: ds[v].attrs.get("units", "") for v in ds.variables}
        names = {v: ds[v].attrs.get("long_name", v) for v in ds.variables}
        full = ds.load()
        trends, convergence = trend_lines(full), convergence_lines(full)
    keys = [k for k in (rows[0].keys() if rows else []) if k != "message"]
    failed = [r for r in rows if r["status"] != "completed"]
    lines = [f"# Study {study['name']}", "",
             f"Base scene `{study['scene']}`, design `{study['design']}`, {len(rows)} cases "
             f"({len(rows) - len(failed)} completed, {len(failed)} failed or missing). "
             f"Generated {_dt.datetime.now(_dt.timezone.utc).isoformat(timespec='seconds')} "
             f"from `{summary_csv}` and `{study_nc}`. " + _resolution(rows), "", *trends, *convergence,
             "## Summary", "",
             _table(rows, keys, units), "Columns: " + "; ".join(
                 f"`{k}` {names.get(k, k)}" for k in keys if k in names) + ".", ""]
    lines += ["## Failed or missing cases", ""]
    lines += [f"- **{r['case']}**: {r['status']}: {r.get('message', '')}" for r in failed] or ["None."]
    lines += ["", "## Figures", ""]
    for fig in figures:
        rel = os.path.relpath(fig, out.parent)
        lines += [f"### {Path(fig).stem}", "", f"![{Path(fig).stem}]({rel})", ""]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines))
    return out
