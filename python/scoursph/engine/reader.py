"""Read a run's HDF5 output into xarray: the output file of a closed run, or the frames folder
of one that is still running or was killed."""
from __future__ import annotations

import io
import os
from contextlib import contextmanager
from pathlib import Path

import h5py
import numpy as np
import xarray as xr
import yaml

from ..errors import ScourSphError

FIELD_ORDER = ("x", "y", "vx", "vy", "rho", "p", "type", "id", "sxx", "syy", "szz", "sxy", "gamma_max",
               "porosity")  # soil: only with soil; porosity: only with soil and water


# time series of each rigid body (output_hdf5.c /bodies/<name>/...): units, long_name
BODY_SERIES = {
    "fx": ("N m-1", "x contact force of the soil on the body per unit depth"),
    "fy": ("N m-1", "y contact force of the soil on the body per unit depth"),
    "pressure": ("Pa", "mean contact pressure fy / width (compression positive)"),
    "ux": ("m", "x displacement of the body"),
    "uy": ("m", "y displacement of the body"),
}


def bodies_dataset(times, names, data: dict) -> xr.Dataset:
    """Rigid-body time series as a Dataset over (time, body); data[k] is (time, body)."""
    out = {}
    for k, (units, long_name) in BODY_SERIES.items():
        arr = np.asarray(data[k], float).reshape(len(times), len(names))
        out[k] = xr.Variable(("time", "body"), arr, attrs=dict(units=units, long_name=long_name))
    ds = xr.Dataset(out, coords={"time": np.asarray(times, float), "body": list(names)})
    ds["time"].attrs.update(units="s", long_name="simulated time")
    ds["body"].attrs.update(long_name="rigid body name")
    return ds


def _attrs(obj) -> dict:
    out = {}
    for k, v in obj.attrs.items():
        if isinstance(v, bytes):
            v = v.decode()
        out[k] = v.tolist() if isinstance(v, np.ndarray) else v
    return out


FRAME_HEADER = "header.h5"  # the frames folder's header file (core/output_folder.c)


def frame_files(folder: Path) -> list[Path]:
    """The finished frame files of a frames folder (000000.h5, 000001.h5, ...), in order;
    temporaries (*.tmp) are not among them."""
    return sorted(p for p in Path(folder).glob("*.h5") if p.stem.isdigit())


def _is_frames_folder(p: Path) -> bool:
    return p.is_dir() and (p / FRAME_HEADER).is_file()


def _locate(p: Path) -> Path:
    """The output ``p`` names: an output file or a frames folder; in a directory of outputs,
    its first .h5, else its first frames folder; for a <name>.h5 not written yet, its frames
    folder <name>.frames."""
    if _is_frames_folder(p):
        return p
    if p.is_dir():
        found = sorted(p.glob("*.h5")) or sorted(q for q in p.glob("*.frames") if _is_frames_folder(q))
        if not found:
            raise FileNotFoundError(f"no .h5 output or frames folder in {p}")
        return found[0]
    if not p.exists() and _is_frames_folder(p.with_suffix(".frames")):
        return p.with_suffix(".frames")
    return p


def _folder_view(folder: Path) -> h5py.File:
    """An in-memory HDF5 file holding what the output file combined from a frames folder holds
    besides the particle fields (core/output_folder.c): the header's attributes and objects, a
    /frames/<k> group with the time and step of each finished frame, and every series, each
    frame file's row of it (its datasets outside /frames) stacked in frame order."""
    view = h5py.File(io.BytesIO(), "w")
    with h5py.File(folder / FRAME_HEADER, "r") as h:
        for k, v in h.attrs.items():
            view.attrs[k] = v
        for name in h:
            h.copy(h[name], view, name=name)
    view.create_group("frames")
    view.require_group("diagnostics")
    rows, labels = {}, {}

    def collect(path, obj):
        if isinstance(obj, h5py.Dataset) and not path.startswith("frames/"):
            rows.setdefault(path, []).append(obj[...])
            labels.setdefault(path, dict(obj.attrs))

    for fp in frame_files(folder):
        with h5py.File(fp, "r") as f:
            view["frames"].create_group(fp.stem).attrs.update(f["frames"][fp.stem].attrs)
            f.visititems(collect)
    for path, r in rows.items():
        view.create_dataset(path, data=np.concatenate(r)).attrs.update(labels[path])
    return view


def _times(f) -> np.ndarray:
    """The frame times of the series (/diagnostics/time); none in an output without frames
    (a frames folder killed before its first frame file)."""
    g = f["diagnostics"]
    return g["time"][...] if "time" in g else np.zeros(0)


class Run:
    """An scoursph output: the HDF5 file of a closed run (status completed, unstable: ... or
    interrupted), or the frames folder of a run that is going on or was killed (no status),
    read as the file it would be combined into."""

    def __init__(self, path: str | os.PathLike):
        self.path = _locate(Path(path))
        self._view = _folder_view(self.path) if self.path.is_dir() else None
        with self._file() as f:
            self.attrs = _attrs(f)
            self.frame_names = sorted(f["frames"].keys())
            self.times = np.array([f["frames"][k].attrs["time"] for k in self.frame_names])
        self.config = yaml.safe_load(self.attrs.get("config", "")) or {}

    @contextmanager
    def _file(self):
        """The output's root: the file, or a frames folder's view (its frames without data)."""
        if self._view is not None:
            yield self._view
        else:
            with h5py.File(self.path, "r") as f:
                yield f

    @contextmanager
    def _frame_group(self, name: str):
        """The group /frames/<name> with the frame's particle fields."""
        path = self.path / f"{name}.h5" if self._view is not None else self.path
        with h5py.File(path, "r") as f:
            yield f["frames"][name]

    @property
    def complete(self) -> bool:
        return self.attrs.get("status") == "completed"

    def __len__(self) -> int:
        return len(self.frame_names)

    def frame(self, k: int) -> xr.Dataset:
        """Frame k (negative counts from the end), particles sorted by id."""
        with self._frame_group(self.frame_names[k]) as g:
            ids = g["id"][...]
            order = np.argsort(ids, kind="stable")
            data = {}
            for fld in FIELD_ORDER:
                if fld in g and fld != "id":
                    ds = g[fld]
                    data[fld] = xr.Variable(("particle",), ds[...][order], attrs=_attrs(ds))
            ds = xr.Dataset(data, coords={"particle": ids[order]},
                            attrs={"time": float(g.attrs["time"]), "step": int(g.attrs["step"])})
        ds["particle"].attrs.update(long_name="particle id", units="1")
        return ds

    def frames(self):
        for k in range(len(self)):
            yield self.frame(k)

    def diagnostics(self) -> xr.Dataset:
        with self._file() as f:
            g = f["diagnostics"]
            t = _times(f)
            data = {k: xr.Variable(("time",), g[k][...], attrs=_attrs(g[k])) for k in g if k != "time"}
            tattrs = _attrs(g["time"]) if "time" in g else {}
        ds = xr.Dataset(data, coords={"time": t})
        ds["time"].attrs.update(tattrs)
        return ds

    def bodies(self) -> xr.Dataset | None:
        """Contact force, mean contact pressure and displacement of every rigid body at every
        frame, over (time, body), with each body's width [m] and velocity [m s-1] as
        variables; None when the run has no body."""
        with self._file() as f:
            if "bodies" not in f:
                return None
            names = sorted(f["bodies"].keys(), key=lambda nm: int(f["bodies"][nm].attrs["number"]))
            t = _times(f)
            g = f["bodies"]
            n = min([len(t)] + [len(g[nm][k]) for nm in names for k in BODY_SERIES if k in g[nm]])
            data = {k: np.stack([g[nm][k][:n] if k in g[nm] else np.zeros(0) for nm in names], axis=1)
                    for k in BODY_SERIES}
            width = [float(g[nm].attrs["width"]) for nm in names]
            vel = [list(g[nm].attrs["velocity"]) for nm in names]
        ds = bodies_dataset(t[:n], names, data)
        ds["width"] = xr.Variable(("body",), width, attrs=dict(units="m", long_name="contact width"))
        ds["velocity"] = xr.Variable(("body", "component"), vel,
                                     attrs=dict(units="m s-1", long_name="prescribed velocity"))
        return ds
    def probes(self) -> xr.Dataset:
        """The probes' time series as a (time, probe) dataset: water pressure p, soil stress sxx,
        syy, sxy and porosity, with units; coordinates probe (names from the config), x, y; the
        attribute ``sampling`` says whether a frame holds the values at its time or their time mean
        since the previous frame (output.probe_average)."""
        names = [q["name"] for q in self.config.get("probes", [])]
        with self._file() as f:
            if "probes" not in f:
                raise KeyError(f"{self.path} has no probes (the config lists none)")
            g = f["probes"]
            t = _times(f)
            data = {k: xr.Variable(("time", "probe"), g[k][...], attrs=_attrs(g[k]))
                    for k in g if k not in ("x", "y")}
            rows = len(g["p"]) if "p" in g else 0
            coords = dict(time=("time", t[:rows], {"units": "s", "long_name": "simulated time"}),
                          probe=("probe", names or [f"probe{k}" for k in range(g["x"].shape[0])]),
                          x=("probe", g["x"][...], _attrs(g["x"])), y=("probe", g["y"][...], _attrs(g["y"])))
            sampling = g.attrs.get("sampling", "instantaneous, at the frame time")
        sampling = sampling.decode() if isinstance(sampling, bytes) else str(sampling)
        return xr.Dataset(data, coords=coords, attrs={"source": "scoursph probes", "path": str(self.path),
                                                      "sampling": sampling})

    def gauges(self) -> xr.Dataset:
        """The water-level gauges' time series as a (time, gauge) dataset: level [m], with
        coordinates gauge (names from the config), x, y_lo, y_hi."""
        names = [q["name"] for q in self.config.get("gauges", [])]
        with self._file() as f:
            if "gauges" not in f:
                raise KeyError(f"{self.path} has no gauges (the config lists none)")
            g = f["gauges"]
            t = _times(f)
            lvl = g["level"][...] if "level" in g else np.zeros((0, len(g["x"])))
            coords = dict(time=("time", t[: lvl.shape[0]], {"units": "s", "long_name": "simulated time"}),
                          gauge=("gauge", names or [f"gauge{k}" for k in range(lvl.shape[1])]),
                          **{k: ("gauge", g[k][...], _attrs(g[k])) for k in ("x", "y_lo", "y_hi")})
            labels = _attrs(g["level"]) if "level" in g else {}
            data = dict(level=xr.Variable(("time", "gauge"), lvl, attrs=labels))
        return xr.Dataset(data, coords=coords, attrs={"source": "scoursph gauges", "path": str(self.path)})

    def to_dataset(self) -> xr.Dataset:
        """All frames stacked as (time, particle); particles missing from a frame are NaN."""
        frames = list(self.frames())
        ds = xr.concat(frames, dim="time", join="outer", combine_attrs="drop")
        ds = ds.assign_coords(time=("time", self.times, {"units": "s", "long_name": "simulated time"}))
        ds.attrs.update({k: v for k, v in self.attrs.items() if k != "config"})
        ds.attrs["config"] = self.attrs.get("config", "")
        return ds


def open_run(path: str | os.PathLike) -> Run:
    """Open a run's output (the .h5 file, its directory, or the frames folder <name>.frames of a
    run that is going on or was killed)."""
    return Run(path)


class OutputNotFinished(ScourSphError, ValueError):
    """An output that its run did not close: still being written, killed, interrupted or torn."""


def _finished(status: str | None) -> bool:
    """Whether the engine closed the output: 'completed', or 'unstable: <why>' (closed with the
    state at the stop as its last frame; a study reports such a case as failed, with its
    measurement up to the stop)."""
    return status == "completed" or (status or "").startswith("unstable")


def open_finished(path: str | os.PathLike) -> Run:
    """Open a run's output for measuring: like :func:`open_run`, but an output its run has not
    closed (a frames folder, status 'interrupted', an unreadable file) raises OutputNotFinished
    naming it and the reason."""
    try:
        run = Run(path)
    except (OSError, KeyError) as e:
        raise OutputNotFinished(f"{path}: the output cannot be read ({e}); if a run is still writing "
                                f"it, wait for it to finish") from None
    status = run.attrs.get("status")
    if not _finished(status):
        why = ("no status: its run is still going, or was killed" if status is None
               else f"status {status!r}")
        raise OutputNotFinished(f"{run.path} is not a finished run ({why}); finish it with "
                                f"`scoursph run CONFIG --out {run.path.parent} --resume` and measure the .h5 "
                                f"it leaves")
    return run
