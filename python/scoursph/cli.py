"""Command line: ``scoursph run CONFIG``, ``scoursph check CONFIG`` and ``scoursph bench`` (also
``python -m scoursph``).

Exit codes: 0 done; 1 engine or I/O error, or the output directory is in use by another run
(the config is fine: the same command succeeds once that run has ended); 2 config error; 3 the
run went unstable (the output file is closed with the last state as its final frame); 130
interrupted.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

from .errors import ConfigError, ScourSphError, SimulationUnstable

BUSY = "busy"  # the status of a run refused because another run holds its output directory

LOG_EVERY_S = 2.0  # plain progress lines (not a terminal): at most one per this many wall seconds


def _clock(seconds: float) -> str:
    if seconds != seconds or seconds == float("inf"):
        return "--:--"
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


class Progress:
    """Progress of a run: a bar redrawn in place on a terminal, else a log line every 2 s.

    Rate and ETA count from the start of this process at step 0, time 0; with ``resumed`` (a run
    continued from a checkpoint, whose first report already carries the checkpoint's steps and
    time) from the first report instead, which then shows no rate yet."""

    def __init__(self, stream=None, tty: bool | None = None, width: int = 28, resumed: bool = False):
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty() if tty is None else tty
        self.width = width
        self.t_start = time.perf_counter()
        self.base = None if resumed else (0.0, 0)   # (time, steps) the rate counts from
        self.last_log = -float("inf")
        self.drawn = False

    def line(self, st: dict) -> str:
        t, end, steps = st["time"], st["end"], st["steps"]
        if self.base is None:
            self.base, self.t_start = (t, steps), time.perf_counter()
        (t0, s0), elapsed = self.base, time.perf_counter() - self.t_start
        frac = min(max(t / end, 0.0), 1.0) if end > 0 else 1.0
        done = (t - t0) / end if end > 0 else 1.0
        rate = (steps - s0) / elapsed if elapsed > 0 else 0.0
        eta = elapsed * (1.0 - frac) / done if done > 0 and elapsed > 0 else float("inf")
        text = f"t = {t:.4g} / {end:.4g} s  {100 * frac:5.1f} %  {rate:7.0f} steps/s  ETA {_clock(eta)}"
        if self.tty:
            n = int(round(frac * self.width))
            text = "[" + "#" * n + "." * (self.width - n) + "] " + text
        return text

    def __call__(self, st: dict) -> None:
        now = time.perf_counter()
        if self.tty:
            self.stream.write("\r" + self.line(st) + "\033[K")
            self.drawn = True
        elif now - self.last_log >= LOG_EVERY_S or st["time"] >= st["end"]:
            self.stream.write(self.line(st) + "\n")
            self.last_log = now
        self.stream.flush()

    def finish(self) -> None:
        if self.tty and self.drawn:
            self.stream.write("\n")
            self.stream.flush()
            self.drawn = False


def _write_summary(path, sim, out_dir, status: str, message: str, rc: int, wall: float) -> None:
    """The run's outcome as JSON (the workflow's simulate rule reads it)."""
    import json

    from .engine.outdir import write_atomically

    d = sim.diagnostics() if sim is not None else {}
    out = dict(status=status, message=message, rc=rc, wall_s=wall,
               stepping_s=sim.wall_time if sim is not None else None, steps=sim.steps if sim is not None else 0,
               particles=sim.n if sim is not None else 0, n_fluid=int(d.get("n_fluid", 0)),
               t_end=sim.time if sim is not None else 0.0, output=str(sim.output_path(out_dir)) if sim else None,
               resumed_from_step=getattr(sim, "resumed_from_step", None))
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(p, json.dumps(out, indent=1) + "\n")


def cmd_run(args) -> int:
    rc, sim, status, message = _run(args)
    if args.summary and status != BUSY:  # a refused run leaves the summary to the run it yields to
        wall = sim.run_wall_s if sim is not None else time.perf_counter() - args.t0
        _write_summary(args.summary, sim, args.out, status, message, rc, wall)
    if sim is not None:
        sim.unlock_output()  # after the summary: it belongs to the output the lock guards
    return rc


def _check_run_paths(args) -> None:
    """--out (or results/, where the default results/<name> goes) and --summary's directory,
    checked before the scene is built (engine/paths.py)."""
    from .engine.paths import check_output_dir

    check_output_dir(args.out if args.out else "results", "--out")
    if args.summary:
        try:
            check_output_dir(Path(args.summary).parent, "--summary")
        except ConfigError:
            args.summary = None   # nowhere to write the outcome to
            raise


def _run(args):
    """Run one scene; returns (exit code, simulation or None, status, message)."""
    from .engine.outdir import OutputBusy
    from .engine.simulation import Simulation

    args.t0 = time.perf_counter()
    try:
        _check_run_paths(args)
        sim = Simulation(args.config, overrides=args.set or (), threads=args.threads)
    except ConfigError as e:
        print(f"config error: {e}", file=sys.stderr)
        return 2, None, "config error", str(e)
    try:
        sim.lock_output(args.out)  # before any file of the output directory is looked at
    except OutputBusy as e:
        print(f"error: {e}", file=sys.stderr)
        return 1, None, BUSY, str(e)
    except ScourSphError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1, None, "error", str(e)
    except OSError as e:  # the directory cannot be created (a file in the way, no permission)
        msg = f"--out: cannot create the output directory {sim.output_path(args.out).parent}: {e.strerror}"
        print(f"config error: {msg}", file=sys.stderr)
        return 2, None, "config error", msg
    return _run_locked(args, sim)


def _run_locked(args, sim):
    """_run with the output directory's lock held (cmd_run releases it)."""
    from .engine.simulation import CheckpointUnusable
    path = sim.output_path(args.out)
    print(f"{sim.config['name']}: {sim.n} particles ({int(sim.diagnostics()['n_fluid'])} fluid), "
          f"end time {sim.config['time']['end']:g} s, output {path}", file=sys.stderr)
    resuming = False
    if args.resume:
        try:
            resuming = _report_resume_point(sim, args.out)
        except CheckpointUnusable as e:
            print(f"error: {e}", file=sys.stderr)
            return 1, sim, "error", str(e)
    progress = Progress(resumed=resuming)
    try:
        sim.run(out=args.out, progress=progress, checkpoint_every=args.checkpoint_every, resume=args.resume)
        if sim.resumed_from_step is not None:
            print(f"(resumed from step {sim.resumed_from_step})", file=sys.stderr)
    except SimulationUnstable as e:
        progress.finish()
        print(f"simulation unstable: {e}", file=sys.stderr)
        print(f"the last frame (the state when it stopped) is in {path}", file=sys.stderr)
        return 3, sim, "unstable", str(e)
    except ConfigError as e:
        progress.finish()
        print(f"config error: {e}", file=sys.stderr)
        return 2, sim, "config error", str(e)
    except KeyboardInterrupt:
        progress.finish()
        print(f"interrupted at t = {sim.time:.6g} s; the frames so far are in {path}", file=sys.stderr)
        return 130, sim, "interrupted", ""
    except ScourSphError as e:
        progress.finish()
        print(f"error: {e}", file=sys.stderr)
        return 1, sim, "error", str(e)
    progress.finish()
    wall = sim.run_wall_s
    rate = sim.n * sim.steps / sim.wall_time if sim.wall_time > 0 else float("nan")
    print(f"output: {path}")
    print(f"wall time: {wall:.2f} s ({sim.wall_time:.2f} s stepping), steps: {sim.steps}, "
          f"particle-steps/s: {rate:.3g}")
    return 0, sim, "completed", ""


def _report_resume_point(sim, out) -> bool:
    """Say which checkpoint --resume continues from (warning about any passed over) or why it
    starts afresh; whether it resumes.  CheckpointUnusable when none of them can be read."""
    start, notes = sim.choose_checkpoint(out)
    for note in notes:
        print(f"warning: {note}", file=sys.stderr)
    if start is None:
        return False
    if not sim.can_resume(out):
        print(f"the output of the checkpoint {start} cannot be reopened: starting afresh", file=sys.stderr)
        return False
    previous = " (the previous one)" if start == sim.previous_checkpoint_path(out) else ""
    print(f"resuming from the checkpoint {start}{previous}, step {sim.checkpoint_meta(start).get('step')}",
          file=sys.stderr)
    return True


def _json_safe(x):
    """``x`` with every non-finite float as None (JSON has no inf: a condition that does not apply)."""
    if isinstance(x, dict):
        return {k: _json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_safe(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def _seconds(s: float | None) -> str:
    """A duration: 9.4 s under two minutes, else h:mm:ss or m:ss."""
    if s is None:
        return "--"
    return f"{s:.2g} s" if s < 10 else f"{s:.0f} s" if s < 120 else _clock(s)


def _time_step_line(ts: dict) -> str:
    """The time step, the condition that binds (its formula) and the other conditions' steps."""
    from .engine.preflight import DT_FORMULAS

    def formula(k):   # multi-rate: the soil's limit binds its substep, so the water step allows that many
        more = k == "elastic" and ts["soil_substeps"] > 1
        return DT_FORMULAS[k] + (f" x {ts['soil_substeps']} soil substeps" if more else "")
    others = ", ".join(f"{k} {v:.3g} s" if math.isfinite(v) else f"{k} -"
                       for k, v in ts["limits"].items() if k != ts["limited_by"])
    limit = f"limited by {ts['limited_by']} (cfl {ts['cfl']:g} x {formula(ts['limited_by'])}); {others}"
    if ts["fixed"]:
        return f"{ts['dt']:.4g} s fixed (time.dt); stability limit {ts['dt_limit']:.4g} s, {limit}"
    return f"{ts['dt']:.4g} s, {limit}"


def format_check(report: dict) -> str:
    """The lines ``scoursph check`` prints for a preflight report (engine/preflight.py)."""
    from .scene.config import human

    burst, mem, out, n = report["wall"]["burst"], report["memory"], report["output"], report["particles"]["total"]
    kinds = ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in report["particles"]["by_kind"].items())
    threads = f"{report['threads']} thread" + ("s" if report["threads"] != 1 else "")
    return "\n".join([
        f"{report['name']}: config valid, scene built (not run), {threads}",
        f"particles  {n}: {kinds}",
        f"time step  {_time_step_line(report['time_step'])}",
        f"steps      {report['steps']} to time.end = {report['end']:g} s (estimate: at the initial time step)",
        f"wall time  ~{_seconds(report['wall']['estimate_s'])} stepping on this machine, {threads} (estimate from "
        f"a timed burst of {burst['steps']} steps: {burst['particle_steps_per_s']:.3g} particle-steps/s)",
        f"memory     ~{human(mem['estimate_bytes'], 'B')} (estimate: {mem['bytes_per_particle']} B per particle; "
        f"limit {human(mem['limit_particles'])} particles, limits.max_particles); peak of this check "
        f"{human(mem['peak_rss_bytes'], 'B')}",
        f"output     {out['path']}: {out['frames']} frames x {human(out['bytes_per_frame'], 'B')} = "
        f"{human(out['bytes'], 'B')} (estimate: {n} particles, fields {' '.join(out['fields'])})",
    ])


def cmd_check(args) -> int:
    """Validate a config, build its scene and report what its run will take (engine/preflight.py).
    A config error propagates to main, which prints it and exits 2, as for run."""
    from .engine.preflight import preflight
    from .engine.simulation import Simulation

    sim = Simulation(args.config, overrides=args.set or (), threads=args.threads)
    try:
        report = preflight(sim)
    except SimulationUnstable as e:
        print(f"simulation unstable within the timed burst: {e}", file=sys.stderr)
        return 3
    except ScourSphError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    if args.json:
        import json
        print(json.dumps(_json_safe(dict(report, config=str(args.config))), indent=1))
    else:
        print(format_check(report))
    return 0


def cmd_bench(args) -> int:
    from .bench import common, dam_break
    from .engine.simulation import check_threads

    for n in args.threads:
        check_threads(n)
    if args.scour or args.soil:
        if args.repeat < 1:
            print(f"error: --repeat must be >= 1, got {args.repeat}", file=sys.stderr)
            return 2
        log = lambda m: print(m, file=sys.stderr, flush=True)  # noqa: E731
        if args.scour:
            from .bench import scour as bench_scour
            try:
                result = bench_scour.run_scour_bench(threads=args.threads, repeat=args.repeat, log=log,
                                                     reservoirs=args.scour_reservoirs, substeps=args.scour_substeps,
                                                     peer_command=args.peer_command,
                                                     **({"spacing": args.scour_dx} if args.scour_dx else {}))
            except RuntimeError as e:
                print(f"error: {e}", file=sys.stderr)
                return 1
            table, name = bench_scour.format_scour_table(result), "bench_scour.json"
        else:
            from .bench import soil as bench_soil
            result = bench_soil.run_soil_bench(threads=args.threads, repeat=args.repeat, log=log,
                                               **({"spacings": [args.soil_dx, args.soil_dx / 2]} if args.soil_dx else {}))
            table, name = bench_soil.format_soil_table(result), "bench_soil.json"
        print(table)
        out = common.write_json(result, args.json.replace("bench.json", name))
        print(f"json: {out}")
        return 0
    try:
        result = dam_break.run_bench(sizes=args.sizes, threads=args.threads, quick=args.quick,
                                 config=args.config, ref_csv=args.ref, window=args.window,
                                 t_full=args.t_full, log=lambda m: print(m, file=sys.stderr, flush=True),
                                 partial=lambda res: common.write_json(res, args.json),
                                 seepage=not args.no_seepage)
    except ConfigError as e:
        print(f"config error: {e}", file=sys.stderr)
        return 2
    print(dam_break.format_table(result))
    out = common.write_json(result, args.json)
    print(f"json: {out}")
    return 0


def _version() -> str:
    """The installed distribution's version (pyproject.toml)."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("scoursph")
    except PackageNotFoundError:
        return "unknown (not installed)"


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scoursph", description="SPH engine and study pipeline.")
    ap.add_argument("--version", action="version", version=f"scoursph {_version()}")
    sub = ap.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="run one scene config, writing HDF5 + XDMF output",
                       description="Run a scene config. Output: DIR/<name>.h5 (while running, a file per "
                                   "frame in DIR/<name>.frames/, combined on close) and DIR/<name>.xdmf; DIR "
                                   "defaults to results/<name>.")
    r.add_argument("config", metavar="CONFIG", help="scene YAML (schema: python/scoursph/schemas/scene.schema.yaml)")
    r.add_argument("--out", metavar="DIR", help="output directory (default results/<name>)")
    r.add_argument("--set", metavar="KEY=VALUE", nargs="+", action="extend",
                   help="override a config key, dotted path, value parsed as YAML (e.g. particles.spacing=0.02)")
    r.add_argument("--threads", type=int, metavar="N", help="OpenMP threads (default: OMP_NUM_THREADS or all cores)")
    r.add_argument("--checkpoint-every", type=int, default=0, metavar="N",
                   help="write the full state to DIR/<name>.ckpt every N steps (atomically), keeping the one "
                        "before as DIR/<name>.ckpt.prev (0: never)")
    r.add_argument("--resume", action="store_true",
                   help="continue from DIR/<name>.ckpt when there is one (bitwise as an uninterrupted run; if it "
                        "is corrupt, from DIR/<name>.ckpt.prev with a warning), else start afresh; if neither "
                        "can be read, exit 1 naming them: to start afresh then, run without --resume (a run "
                        "without --resume always starts from t = 0, replacing the output and checkpoints)")
    r.add_argument("--summary", metavar="JSON", help="write the outcome (status, message, exit code, wall time, "
                                                     "steps, particles) to this JSON file, also when the run fails")
    r.set_defaults(func=cmd_run)

    c = sub.add_parser("check", help="validate a config and report what its run will take, without running it",
                       description="Validate a scene config and build its scene (no output written), then print "
                                   "the particles per kind, the time step and the condition that limits it, the "
                                   "steps to time.end, the wall time on this machine (estimated from a timed "
                                   "burst of 20 steps), the memory and the output size (estimates).")
    c.add_argument("config", metavar="CONFIG", help="scene YAML or scour case config")
    c.add_argument("--set", metavar="KEY=VALUE", nargs="+", action="extend", help="override a config key, as for run")
    c.add_argument("--threads", type=int, metavar="N", help="OpenMP threads of the timed burst (as for run)")
    c.add_argument("--json", action="store_true", help="print the report as JSON (infinite limits as null)")
    c.set_defaults(func=cmd_check)

    b = sub.add_parser("bench", help="dam-break speed and accuracy benchmark",
                       description="Dam break (config/dam_break.yaml) at several resolutions, output off: "
                                   "particle-steps/s per thread count over a fixed simulated window, and on "
                                   "2 threads a full run to T = 2.5 with the front error vs Martin & Moyce.")
    b.add_argument("--sizes", type=int, nargs="+", metavar="N_FLUID",
                   help="fluid particle counts (spacing 0.6 m / sqrt(N)); default 3600 14400 57600")
    b.add_argument("--threads", type=int, nargs="+", metavar="N", default=[1, 2], help="thread counts (default 1 2)")
    b.add_argument("--json", metavar="PATH", default="results/bench/bench.json", help="JSON output")
    b.add_argument("--quick", action="store_true", help="only the two smallest sizes (no 57,600-particle runs)")
    b.add_argument("--config", metavar="YAML", help="dam-break config (default config/dam_break.yaml)")
    b.add_argument("--ref", metavar="CSV", help="Martin & Moyce front data "
                                                "(default: the packaged martin_moyce_1952_front.csv)")
    b.add_argument("--window", type=float, default=0.1, metavar="S", help="simulated seconds timed (default 0.1)")
    b.add_argument("--t-full", type=float, default=2.5, metavar="T", help="end of the full run in T = t sqrt(g/a)")
    b.add_argument("--soil", action="store_true",
                   help="the soil benchmark instead: granular collapse at dx and dx/2 (timing vs water at the "
                        "same size, runout vs 1.2 a); JSON next to --json as bench_soil.json")
    b.add_argument("--soil-dx", type=float, metavar="M", help="--soil: the coarser spacing (default 0.0025)")
    b.add_argument("--scour", action="store_true",
                   help="the scour-case benchmark instead: B1 at dx = 5 mm with the particle reservoirs and "
                        "with open boundaries, the wall time of a whole case at that speed; JSON next to --json "
                        "as bench_scour.json")
    b.add_argument("--scour-dx", type=float, metavar="M", help="--scour: the spacing (default 0.005)")
    b.add_argument("--scour-reservoirs", nargs="+", choices=["particles", "open"], default=["particles", "open"],
                   help="--scour: the scenes timed (scour.reservoirs; default both)")
    b.add_argument("--scour-substeps", type=int, nargs="+", default=[4], metavar="K",
                   help="--scour: the soil substep counts timed (scour.soil_substeps; default 4)")
    b.add_argument("--peer-command", metavar="CMD",
                   help="--scour: a shell command timing a peer code, run before and after, printing a line "
                        "'RESULT {json}' with particle_steps_per_s; each row then also gives its ratio to it")
    b.add_argument("--repeat", type=int, default=3, metavar="N",
                   help="--soil, --scour: time each run N times, interleaved, and keep the fastest (default 3)")
    b.add_argument("--no-seepage", action="store_true", help="skip the coupled Darcy permeameter runs")
    b.set_defaults(func=cmd_bench)
    return ap


def main(argv=None) -> int:
    """Run the command of ``argv`` (default sys.argv); returns its exit code.  A config error
    that reaches here (a bad flag of any command) is printed as one and exits 2, as do
    argparse's usage errors."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:
        return e.code if isinstance(e.code, int) else 2
    try:
        return args.func(args)
    except ConfigError as e:
        print(f"config error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
