"""`Simulation`: a scene config turned into particles and stepped by the C core."""
from __future__ import annotations

import errno
import json
import os
import time as _time
from pathlib import Path
from typing import Callable, Iterable, Mapping

import numpy as np

from .. import _core
from ..constants import SCREEN, WALL
from ..errors import ConfigError, ScourSphError, SimulationUnstable
from ..scene.builder import body_specs, build_scene, engine_key, flow_specs, open_specs
from ..scene.config import config_hash, dump_config, load_config, resolve_config, section
from .outdir import OutputLock
from .reader import BODY_SERIES, FRAME_HEADER, bodies_dataset, frame_files

ffi, lib = _core.ffi, _core.lib

F64_FIELDS = ("x", "y", "vx", "vy", "rho", "p", "mass", "ax", "ay", "drho", "wall_nx", "wall_ny", "wall_d",
              "sxx", "syy", "szz", "sxy", "exx", "eyy", "exy", "gamma_max",  # soil ones only with soil
              "porosity")  # only with soil and water (seepage)
SOIL_OUTPUT = ["sxx", "syy", "szz", "sxy", "gamma_max"]
I32_FIELDS = ("type", "id", "body", "open_boundary")  # body only with rigid bodies, open_boundary with open boundaries
DT_CONDITIONS = ("sound", "force", "viscous", "elastic")  # the order of sph_dt_limits
SPH_EINVAL, SPH_EUNSTABLE, SPH_EIO = lib.SPH_EINVAL, lib.SPH_EUNSTABLE, lib.SPH_EIO
# the errno values an engine I/O error passes on: the OS's reason a write failed (a stale
# errno of another kind, left by an earlier call that succeeded, would mislead)
OS_WRITE_ERRORS = {errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EROFS, errno.EIO, errno.EACCES}


THREADS_PER_CORE = 4  # more threads than this per core only slow a run down (and enough crash OpenMP)


def check_threads(n: int | None, key: str = "--threads") -> None:
    """Refuse a thread count below 0 or above THREADS_PER_CORE x the cores of this machine
    (ConfigError naming ``key``); None or 0 (keep the count) is checked in OMP_NUM_THREADS."""
    bound = THREADS_PER_CORE * (os.cpu_count() or 1)
    if not n:
        first = os.environ.get("OMP_NUM_THREADS", "").split(",")[0].strip()
        n, key = (int(first), "OMP_NUM_THREADS") if first.isdigit() else (None, key)
    if n is None:
        return
    if n < 0:
        raise ConfigError(f"{key}: {n} threads; give a count >= 1")
    if n > bound:
        raise ConfigError(f"{key}: {n} threads is more than {THREADS_PER_CORE} x the {os.cpu_count()} cores of this "
                          f"machine; give at most {bound}")


def set_threads(n: int | None) -> int:
    """Set the engine's OpenMP thread count (None keeps it; checked by check_threads); returns
    the count in use."""
    if n:
        check_threads(n)
    return int(lib.sph_set_threads(int(n) if n else 0))


def _readable_h5(path: Path) -> bool:
    """Whether ``path`` is a regular file (not a link) that HDF5 opens."""
    import h5py
    if path.is_symlink() or not path.is_file():
        return False
    try:
        with h5py.File(path, "r"):
            return True
    except OSError:
        return False


class CheckpointUnusable(ScourSphError):
    """--resume found checkpoints, but neither the newest nor the previous one can be read."""


ANOTHER_CONFIG = "was written by another config"


class Simulation:
    """A prepared run of one scene.

    ``config`` is a path to a YAML file or a mapping; ``overrides`` are ``key=value`` strings.
    Construction validates everything (config, geometry, the time step) before any output is
    written.  Field views returned by :meth:`field` are zero-copy and valid until the next step.
    """

    def __init__(self, config: str | os.PathLike | Mapping, overrides: Iterable[str] = (),
                 threads: int | None = None):
        check_threads(threads)
        self._lock = None  # the output directory's writer lock while this run holds it (lock_output)
        if isinstance(config, (str, os.PathLike)):
            cfg = load_config(config, overrides)
        else:
            cfg = resolve_config(config, overrides)
        self.config = cfg
        self.params, arrays = build_scene(cfg)
        if threads:
            set_threads(threads)
        self._sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
        if self._sim == ffi.NULL:
            raise MemoryError("sph_create failed")
        p = ffi.new("struct sph_params *")
        lib.sph_params_default(p)
        for k, v in self.params.items():
            if isinstance(v, list):
                arr = getattr(p, k)
                for i, x in enumerate(v):
                    if isinstance(x, list):
                        for j, y in enumerate(x):
                            arr[i][j] = y
                    else:
                        arr[i] = x
            else:
                setattr(p, k, v)
        self._check(lib.sph_configure(self._sim, p), ConfigError)
        self.body_names = []
        for k, b in enumerate(body_specs(cfg), start=1):
            self._check(lib.sph_body_set(self._sim, k, b["name"].encode(), b["velocity"][0], b["velocity"][1],
                                         b["width"]), ConfigError)
            self.body_names.append(b["name"])
        self._body_rows = []   # (time, {name: state}) at every output step of run()
        self.emitters, self.outflows = flow_specs(cfg)
        for k, e in enumerate(self.emitters, start=1):
            self._check(lib.sph_emitter_set(self._sim, k, e["name"].encode(), e["x0"], e["y0"], e["x1"], e["y1"],
                                            e["vx"], e["vy"], e["rho"], e["mass"], e["start"]), ConfigError)
        for k, o in enumerate(self.outflows, start=1):
            self._check(lib.sph_outflow_set(self._sim, k, o["name"].encode(), *o["lo"], *o["hi"], o["start"]), ConfigError)
        self.open_boundaries = open_specs(cfg)
        for k, b in enumerate(self.open_boundaries, start=1):
            self._check(lib.sph_open_boundary_set(self._sim, k, b["name"].encode(), b["position"], b["nx"],
                                                  b["thickness"], b["bottom"], b["velocity"], b["mass_per_rho"]),
                        ConfigError)
            self._check(lib.sph_open_boundary_level(self._sim, k, len(b["t"]), ffi.new("double[]", b["t"]),
                                                    ffi.new("double[]", b["z"])), ConfigError)
        n = len(arrays["x"])
        has_walls = bool(np.any((arrays["type"] == WALL) | (arrays["type"] == SCREEN)))  # dummy walls, screens
        self._check(lib.sph_alloc_particles(self._sim, n, 1 if has_walls else 0))
        for k, v in arrays.items():
            if k.startswith("wall_") and not has_walls:
                continue
            self.field(k)[:] = v
        try:
            self._check(lib.sph_prepare(self._sim), ConfigError)
        except SimulationUnstable as e:
            raise ConfigError(f"<initial state>: {e} (check materials.water.sound_speed and "
                              f"stop.max_density_error)") from None
        probes = cfg.get("probes", [])
        if probes:
            xy = ffi.new("double[]", [c for q in probes for c in q["at"]])
            self._check(lib.sph_set_probes(self._sim, len(probes), xy))
        if section(cfg, "output")["probe_average"]:
            if not probes:
                raise ConfigError("output.probe_average: true needs probes (the scene has none)")
            self._check(lib.sph_set_probe_average(self._sim, 1))
        gauges = cfg.get("gauges", [])
        if gauges:
            xyy = ffi.new("double[]", [c for q in gauges for c in (q["x"], *q["y"])])
            self._check(lib.sph_set_gauges(self._sim, len(gauges), xyy))
        self.wall_time = 0.0          # stepping wall time [s] (earlier attempts of a resumed run included)
        self.wall_before = 0.0        # wall time of earlier attempts of a resumed run [s]
        self.resumed_from_step = None
        self._created = _time.perf_counter()

    # -- engine access -------------------------------------------------------------------
    def _check(self, rc: int, invalid=ScourSphError):
        """Raise the error of an engine call's return code: SimulationUnstable, ``invalid`` for
        a refused argument (as ConfigError, named by its config key: ENGINE_KEYS), else
        ScourSphError; an I/O error carries the OS error (errno) that caused it."""
        if rc == 0:
            return
        err = ffi.errno
        msg = ffi.string(lib.sph_errmsg(self._sim)).decode()
        if rc == SPH_EUNSTABLE:
            raise SimulationUnstable(msg)
        if rc == SPH_EINVAL and invalid is ConfigError:
            key = engine_key(msg)
            raise ConfigError(f"{key}: {msg}" if key else msg)
        if rc == SPH_EIO and err in OS_WRITE_ERRORS:
            msg = f"{msg}: {os.strerror(err)}"
        raise (invalid if rc == SPH_EINVAL else ScourSphError)(msg)

    def field(self, name: str) -> np.ndarray:
        """Zero-copy view of a per-particle field of the real particles."""
        n = int(lib.sph_count(self._sim))
        if name in F64_FIELDS:
            ptr = lib.sph_field_f64(self._sim, name.encode())
            dtype, size = np.float64, 8
        elif name in I32_FIELDS:
            ptr = lib.sph_field_i32(self._sim, name.encode())
            dtype, size = np.int32, 4
        else:
            raise KeyError(f"unknown field {name!r}; fields: {', '.join(F64_FIELDS + I32_FIELDS)}")
        if ptr == ffi.NULL:
            raise KeyError(f"field {name!r} is not allocated in this scene")
        return np.frombuffer(ffi.buffer(ptr, n * size), dtype=dtype)

    def field_or_none(self, name: str) -> np.ndarray | None:
        """Like :meth:`field`, but None for a known field this scene does not allocate."""
        try:
            return self.field(name)
        except KeyError:
            return None

    def __getattr__(self, name):
        if name in F64_FIELDS or name in I32_FIELDS:
            return self.field(name)
        raise AttributeError(name)

    @property
    def n(self) -> int:
        return int(lib.sph_count(self._sim))

    @property
    def time(self) -> float:
        return float(lib.sph_time(self._sim))

    @property
    def steps(self) -> int:
        return int(lib.sph_step_count(self._sim))

    @property
    def dt_limit(self) -> float:
        return float(lib.sph_dt_limit(self._sim))

    @property
    def dt_limits(self) -> dict:
        """The conditions behind :attr:`dt_limit`, {sound, force, viscous, elastic: the step each
        alone allows [s], cfl included; inf where it does not apply} (sph_dt_limits): dt_limit is
        their minimum, bit for bit, so the smallest names the condition that binds."""
        out = ffi.new("double[4]")
        self._check(lib.sph_dt_limits(self._sim, out))
        return dict(zip(DT_CONDITIONS, map(float, out)))

    @property
    def dt(self) -> float:
        """The time step the engine takes next [s]: time.dt when the config fixes it, else
        :attr:`dt_limit` (advance_to shortens the last step before its target time)."""
        return self.params["dt_fixed"] or self.dt_limit

    def output_fields(self) -> list[str]:
        """The per-particle fields a frame of run() writes besides x, y, type and id (always
        written): output.fields, else velocity, density, pressure and this scene's soil stress
        and porosity."""
        default = (["vx", "vy", "rho", "p"] + (SOIL_OUTPUT if self.params["soil"] else [])
                   + (["porosity"] if self.params["seepage"] else []))
        return list(self.config.get("output", {}).get("fields", default))

    def flow_state(self) -> dict:
        """{name: {"count": particles inserted (emitter) or removed (outflow) so far, "flux":
        the emitter's delivered volume flux q = n dx |v| [m2 s-1]}} of every emitter and outflow."""
        out = {}
        st = ffi.new("struct sph_flow_state *")
        for k, e in enumerate(self.emitters, start=1):
            self._check(lib.sph_emitter_state(self._sim, k, st))
            out[e["name"]] = dict(count=int(st.count), flux=float(st.flux))
        for k, o in enumerate(self.outflows, start=1):
            self._check(lib.sph_outflow_state(self._sim, k, st))
            out[o["name"]] = dict(count=int(st.count))
        return out

    def open_boundary_state(self) -> dict:
        """{name: {"inserted", "removed": particles the band made and took so far, "mass_in",
        "mass_out": their mass [kg m-1], "level": z_s now [m]}} of every open boundary."""
        out = {}
        st = ffi.new("struct sph_open_boundary_state *")
        for k, b in enumerate(self.open_boundaries, start=1):
            self._check(lib.sph_open_boundary_state(self._sim, k, st))
            out[b["name"]] = dict(inserted=int(st.inserted), removed=int(st.removed), mass_in=float(st.mass_in),
                                  mass_out=float(st.mass_out), level=float(st.level))
        return out

    def body_state(self, name: str) -> dict:
        """Contact force fx, fy [N m-1] of the soil on rigid body ``name``, its mean contact
        pressure fy / width [Pa] and its displacement ux, uy [m], at the current state."""
        if name not in self.body_names:
            raise KeyError(f"no rigid body {name!r}; bodies: {', '.join(self.body_names) or 'none'}")
        st = ffi.new("struct sph_body_state *")
        self._check(lib.sph_body_state(self._sim, self.body_names.index(name) + 1, st))
        return {k: float(getattr(st, k)) for k in BODY_SERIES}

    @property
    def bodies(self) -> dict:
        """{name: body_state(name)} of every rigid body now."""
        return {nm: self.body_state(nm) for nm in self.body_names}

    @property
    def body_history(self):
        """Body states recorded at every output step of :meth:`run` (the rows written to
        /bodies in the HDF5 output), as an xarray Dataset over (time, body); None without bodies."""
        if not self.body_names:
            return None
        times = [t for t, _ in self._body_rows]
        data = {k: [[row[nm][k] for nm in self.body_names] for _, row in self._body_rows] for k in BODY_SERIES}
        return bodies_dataset(times, self.body_names, data)

    def _record_bodies(self) -> None:
        if self.body_names and not (self._body_rows and self._body_rows[-1][0] == self.time):
            self._body_rows.append((self.time, self.bodies))

    def probe_values(self) -> dict:
        """The probes' values now: {name: {p, sxx, syy, sxy, porosity}} (NaN where a phase is absent)."""
        out = {}
        v = ffi.new("double[5]")
        for k, q in enumerate(self.config.get("probes", [])):
            self._check(lib.sph_probe_values(self._sim, k, v))
            out[q["name"]] = dict(zip(("p", "sxx", "syy", "sxy", "porosity"), list(v)))
        return out

    def gauge_levels(self) -> dict:
        """The gauges' water levels now: {name: level [m]} (core/gauges.c)."""
        v = ffi.new("double *")
        out = {}
        for k, q in enumerate(self.config.get("gauges", [])):
            self._check(lib.sph_gauge_level(self._sim, k, v))
            out[q["name"]] = v[0]
        return out

    def diagnostics(self) -> dict:
        d = ffi.new("struct sph_diag *")
        lib.sph_diagnostics(self._sim, d)
        return {k: getattr(d, k) for k in ("time", "step", "dt", "ekin", "max_rho_err", "max_speed",
                                           "n_particles", "n_fluid")}

    def step(self, n: int = 1) -> None:
        t0 = _time.perf_counter()
        try:
            self._check(lib.sph_step(self._sim, int(n)))
        finally:
            self.wall_time += _time.perf_counter() - t0

    def advance_to(self, t: float, max_steps: int = 0) -> None:
        t0 = _time.perf_counter()
        try:
            self._check(lib.sph_advance_to(self._sim, float(t), int(max_steps)))
        finally:
            self.wall_time += _time.perf_counter() - t0

    # -- running with output -------------------------------------------------------------
    def output_path(self, out_dir: str | os.PathLike | None = None) -> Path:
        base = Path(out_dir) if out_dir is not None else Path("results") / self.config["name"]
        return base / f"{self.config['name']}.h5"

    def frames_path(self, out_dir: str | os.PathLike | None = None) -> Path:
        """The frames folder of a running output (<name>.frames: a header and a file per frame,
        combined into <name>.h5 on close; core/output_folder.c)."""
        return self.output_path(out_dir).with_suffix(".frames")

    def lock_path(self, out_dir: str | os.PathLike | None = None) -> Path:
        """The writer's lock file of the output directory: <name>.lock."""
        return self.output_path(out_dir).with_suffix(".lock")

    def lock_output(self, out_dir: str | os.PathLike | None = None) -> None:
        """Take the exclusive writer's lock of the output directory (creating the directory),
        before any of its other files is opened; OutputBusy (naming the holder's pid) when
        another run holds it.  run() takes it itself when the caller has not."""
        path = self.lock_path(out_dir)
        if self._lock is not None and self._lock.path == path:
            return
        self.unlock_output()
        path.parent.mkdir(parents=True, exist_ok=True)
        lock = OutputLock(path)
        lock.acquire()
        self._lock = lock

    def unlock_output(self) -> None:
        """Release the writer's lock (removing its file), if this run holds one."""
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def checkpoint_path(self, out_dir: str | os.PathLike | None = None) -> Path:
        """The restart checkpoint next to the HDF5 output: <name>.ckpt."""
        return self.output_path(out_dir).with_suffix(".ckpt")

    def previous_checkpoint_path(self, out_dir: str | os.PathLike | None = None) -> Path:
        """The checkpoint before the newest, kept by write_checkpoint: <name>.ckpt.prev."""
        return self.output_path(out_dir).with_suffix(".ckpt.prev")

    def checkpoint_problem(self, path: str | os.PathLike) -> str | None:
        """None if ``path`` is a sound checkpoint of this config, else what is wrong with it
        ("is truncated (...)", "is corrupt (...)", ANOTHER_CONFIG, ...)."""
        why = ffi.new("char[]", 256)
        if lib.sph_checkpoint_verify(str(path).encode(), why, len(why)) != 0:
            return ffi.string(why).decode(errors="replace")
        if self.checkpoint_meta(path).get("config_hash") != config_hash(self.config):
            return ANOTHER_CONFIG
        return None

    def choose_checkpoint(self, out_dir: str | os.PathLike | None = None) -> tuple[Path | None, list[str]]:
        """The checkpoint a resumed run continues from, and warnings about the ones passed over.

        The newest (<name>.ckpt) when it is sound, else the previous (<name>.ckpt.prev), with a
        warning saying what is wrong with the newest.  (None, []) without checkpoints, and
        (None, [why]) when the newest is of another config (the case changed: start afresh).
        Raises CheckpointUnusable, naming the files and the way out, when checkpoints exist but
        none of them can be used."""
        notes = []
        for p in (self.checkpoint_path(out_dir), self.previous_checkpoint_path(out_dir)):
            if not p.exists():
                continue
            why = self.checkpoint_problem(p)
            if why is None:
                return p, notes
            if why == ANOTHER_CONFIG and not notes:
                return None, [f"the checkpoint {p} {why}: starting afresh"]
            notes.append(f"the checkpoint {p} {why}")
        if not notes:
            return None, []
        raise CheckpointUnusable(
            "; ".join(notes) + ", and there is no other to resume from. To start afresh from t = 0, run "
            f"without --resume (this replaces {self.frames_path(out_dir)} and these checkpoints)")

    def _remove_checkpoints(self, out_dir: str | os.PathLike | None) -> None:
        """Remove the checkpoints of the output in ``out_dir`` (and a temporary file a killed
        checkpoint write left)."""
        ckpt = self.checkpoint_path(out_dir)
        for p in (ckpt, self.previous_checkpoint_path(out_dir), Path(str(ckpt) + ".tmp")):
            p.unlink(missing_ok=True)

    def write_checkpoint(self, path: str | os.PathLike, frames: int = 0) -> None:
        """Write the full state to ``path`` atomically (checkpoint.c), the checkpoint it replaces
        kept as path.prev; ``frames`` = frames written."""
        meta = dict(config_hash=config_hash(self.config), frames=int(frames), step=self.steps, time=self.time,
                    stepping_s=self.wall_time, run_wall_s=self.run_wall_s)
        self._check(lib.sph_checkpoint_write(self._sim, str(path).encode(), json.dumps(meta).encode()))

    @staticmethod
    def checkpoint_meta(path: str | os.PathLike) -> dict:
        """The meta data of a checkpoint file ({} if it is not one)."""
        buf = ffi.new("char[]", 65536)
        if lib.sph_checkpoint_meta(str(path).encode(), buf, len(buf)) != 0:
            return {}
        try:
            return json.loads(ffi.string(buf).decode())
        except ValueError:
            return {}

    def read_checkpoint(self, path: str | os.PathLike) -> dict:
        """Replace the state by a checkpoint of the same scene; returns its meta data."""
        buf = ffi.new("char[]", 65536)
        self._check(lib.sph_checkpoint_read(self._sim, str(path).encode(), buf, len(buf)), ConfigError)
        meta = json.loads(ffi.string(buf).decode())
        if meta.get("config_hash") != config_hash(self.config):
            raise ConfigError(f"<checkpoint>: {path} was written by another config (hash {meta.get('config_hash')}, "
                              f"this one {config_hash(self.config)}); remove it to start afresh")
        self.wall_time = float(meta.get("stepping_s", 0.0))
        self.wall_before = float(meta.get("run_wall_s", 0.0))
        self.resumed_from_step = int(meta["step"])
        return meta

    @property
    def run_wall_s(self) -> float:
        """Wall time of this run so far, earlier attempts of a resumed run included [s]."""
        return self.wall_before + _time.perf_counter() - self._created

    def can_resume(self, out_dir: str | os.PathLike | None = None) -> bool:
        """Whether run(resume=True) would continue from a checkpoint: there is a usable one
        (choose_checkpoint), and the frames folder it belongs to holds its frames."""
        try:
            return self._resume_point(out_dir) is not None
        except CheckpointUnusable:
            return False

    def _resume_point(self, out_dir: str | os.PathLike | None) -> Path | None:
        """The checkpoint run(resume=True) continues from, None to start afresh."""
        ckpt, _ = self.choose_checkpoint(out_dir)
        if ckpt is None:
            return None
        frames = int(self.checkpoint_meta(ckpt).get("frames", 0))
        return ckpt if self._output_continuable(out_dir, frames) else None

    def _output_continuable(self, out_dir: str | os.PathLike | None, frames: int) -> bool:
        """Whether the frames folder holds what a checkpoint taken after ``frames`` frames needs:
        a folder (not a link) with a readable header and the files of those frames."""
        folder = self.frames_path(out_dir)
        if folder.is_symlink() or not folder.is_dir() or not _readable_h5(folder / FRAME_HEADER):
            return False
        return all((folder / f"{k:06d}.h5").is_file() for k in range(frames))

    def _has_checkpoint(self, out_dir: str | os.PathLike | None) -> bool:
        return self.checkpoint_path(out_dir).exists() or self.previous_checkpoint_path(out_dir).exists()

    def _open_output(self, path: Path, fields: str, resume: bool) -> int:
        """Open (or, resuming from a checkpoint, continue) the output; returns the frames
        written so far."""
        start = self._resume_point(path.parent) if resume else None
        if start is not None:
            meta = self.read_checkpoint(start)
            folder = self.frames_path(path.parent)
            way_out = f"; to start afresh from t = 0, run without --resume (this replaces {folder} and the checkpoints)"
            try:
                self._check(lib.sph_output_resume(self._sim, str(path).encode(), fields.encode()))
            except ScourSphError as e:
                raise ScourSphError(f"{e}{way_out}") from None
            if len(frame_files(folder)) != int(meta["frames"]):  # a frame file before the checkpoint is damaged
                lib.sph_output_detach(self._sim)
                raise ScourSphError(f"sph_output_resume: '{folder}' is not the frames folder of an scoursph output "
                                    f"that can be continued: the checkpoint follows frame {int(meta['frames']) - 1}, "
                                    f"but not every frame file up to it can be read{way_out}")
            return int(meta["frames"])
        self._remove_checkpoints(path.parent)  # they belong to the output this start replaces
        self._check(lib.sph_output_open(self._sim, str(path).encode(), self._config_yaml().encode(),
                                        fields.encode()))
        self._check(lib.sph_output_frame(self._sim))
        return 1

    def run(self, until: float | None = None, out: str | os.PathLike | None = None, write: bool = True,
            progress: Callable[[dict], None] | None = None, interval: float | None = None,
            checkpoint_every: int = 0, resume: bool = False) -> Path | None:
        """Run to ``until`` (default time.end), writing frames every ``interval`` (default
        output.interval); rigid-body states are recorded in :attr:`body_history` at each frame,
        also without ``write``.

        With ``write`` the HDF5 file (and XDMF sidecar) go to ``out`` (a directory; default
        results/<name>/), under the directory's writer lock (lock_output: a second run into the
        same directory raises OutputBusy before it opens any file there).  If the run goes
        unstable the last state is written as a final frame,
        the file is closed with a status attribute saying why, and SimulationUnstable is raised.

        ``checkpoint_every`` > 0 writes the full state to <name>.ckpt every that many steps
        (after the frames of that step), keeping the one before as <name>.ckpt.prev.
        ``resume`` continues from the newest sound checkpoint of this config when its output
        can be continued (can_resume, choose_checkpoint: a corrupt newest falls back to the
        previous), bitwise as if the run had not stopped, and starts afresh otherwise;
        CheckpointUnusable when checkpoints exist but none can be read.  While running, the
        frames go to the frames folder <name>.frames (frames_path), combined into <name>.h5 on
        close; an interrupted run with checkpoints keeps them and the folder to resume from
        (without, it closes <name>.h5 with status 'interrupted').  A start afresh and a finished
        run (completed or unstable) remove the checkpoints.
        """
        t_end = float(until if until is not None else self.config["time"]["end"])
        if interval is None:
            interval = self.config.get("output", {}).get("interval", t_end)
        interval = float(interval)
        if not interval > 0:
            raise ValueError(f"run: interval = {interval} s must be > 0")
        k = round(self.time / interval) + 1
        own_lock = write and (self._lock is None or self._lock.path != self.lock_path(out))
        if own_lock:
            self.lock_output(out)
        try:
            return self._run(t_end, interval, k, out, write, progress, checkpoint_every, resume)
        finally:
            if own_lock:
                self.unlock_output()

    def _run(self, t_end, interval, k, out, write, progress, checkpoint_every, resume) -> Path | None:
        """run() under the output directory's lock."""
        path = ckpt = None
        if write:
            path = self.output_path(out)
            ckpt = self.checkpoint_path(out)
            path.parent.mkdir(parents=True, exist_ok=True)
            fields = " ".join(self.output_fields())
            k = self._open_output(path, fields, resume)
        self._record_bodies()
        every = int(checkpoint_every) if write else 0
        next_ckpt = (self.steps // every + 1) * every if every else None
        try:
            while self.time < t_end * (1 - 1e-12):
                target = min(k * interval, t_end)
                chunk = min(500, next_ckpt - self.steps) if every else 500
                self.advance_to(target, max_steps=chunk)
                if progress:
                    progress(dict(time=self.time, end=t_end, steps=self.steps, wall=self.wall_time))
                if not self.time < target * (1 - 1e-12):
                    k += 1
                    if write:
                        self._check(lib.sph_output_frame(self._sim))
                    self._record_bodies()
                if every and self.steps >= next_ckpt:
                    self.write_checkpoint(ckpt, frames=k)
                    next_ckpt = (self.steps // every + 1) * every
        except SimulationUnstable as e:
            if write:
                lib.sph_output_frame(self._sim)
                lib.sph_output_close(self._sim, str(e).encode())
                self._remove_checkpoints(out)
            raise
        except BaseException:
            if write and (every or self._has_checkpoint(out)):
                lib.sph_output_detach(self._sim)  # keep the frames folder and the checkpoint to resume
            elif write:
                lib.sph_output_close(self._sim, b"interrupted")
            raise
        if write:
            self._check(lib.sph_output_close(self._sim, b"completed"))
            self._remove_checkpoints(out)
        return path

    def _config_yaml(self) -> str:
        return f"# config_hash: {config_hash(self.config)}\n" + dump_config(self.config)
