"""`scoursph run` against what a demanding user does to an output directory (issue 27): a second
run into the same --out, symbolic links planted at the names of the run's temporary files, and
measurements of outputs that are not finished."""
import fcntl
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

import scoursph
from scoursph.engine.reader import OutputNotFinished, open_finished
from scoursph.study.reduce import measure_case

from scenes import DAM_BREAK_YAML, REPO, assert_bitwise, run_state

SMALL = ["particles.spacing=0.04", "time.end=0.05", "output.interval=0.01"]


def scoursph_run(*args, over=SMALL, wait=True):
    cmd = [sys.executable, "-m", "scoursph", "run", str(DAM_BREAK_YAML), "--threads", "1",
           *map(str, args), "--set", *over]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120, stdin=subprocess.DEVNULL)


# -- a second writer ---------------------------------------------------------------------
def test_second_run_into_a_busy_output_is_refused_and_the_first_completes(tmp_path):
    """The second run is refused (exit 1, naming the directory and the first run's pid) before
    it opens any file: the first run's frames are not touched and it ends readable and
    completed."""
    out = tmp_path / "o"
    long_run = ["particles.spacing=0.02", "time.end=1.5", "output.interval=0.05"]  # outlasts the second's start
    first = scoursph_run("--out", out, "--checkpoint-every", "50", over=long_run, wait=False)
    first_frame = out / "dam_break.frames" / "000000.h5"
    deadline = time.time() + 60
    while not first_frame.exists() and time.time() < deadline and first.poll() is None:
        time.sleep(0.01)
    assert first.poll() is None, "the first run ended before the second could start"
    second = scoursph_run("--out", out, "--resume", "--summary", out / "run.json", over=long_run)
    still_running = first.poll() is None
    _, err = first.communicate(timeout=120)
    assert first.returncode == 0, err
    assert still_running, "the first run ended before the second was refused"
    assert second.returncode == 1, second.stderr
    assert f"{out} is in use by another run (pid {first.pid} on " in second.stderr
    assert "Traceback" not in second.stderr
    assert not (out / "run.json").exists(), "the refused run wrote no summary over the first's"
    run = open_finished(out / "dam_break.h5")
    assert run.complete and run.times[-1] == pytest.approx(1.5)
    assert not (out / "dam_break.lock").exists(), "a finished run removes its lock file"


def test_held_lock_leaves_every_file_untouched(tmp_path):
    """Under a held lock the refused run truncates, renames and writes nothing."""
    out = tmp_path / "o"
    out.mkdir()
    (out / "dam_break.frames").mkdir()
    files = {n: f"{n} of the first run".encode()
             for n in ("dam_break.frames/header.h5", "dam_break.frames/000000.h5", "dam_break.xdmf", "dam_break.ckpt")}
    for n, b in files.items():
        (out / n).write_bytes(b)
    with open(out / "dam_break.lock", "a+") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        lock.write("4242 somehost\n")
        lock.flush()
        r = scoursph_run("--out", out, "--resume", "--checkpoint-every", "20")
    assert r.returncode == 1 and "pid 4242 on somehost" in r.stderr, r.stderr
    assert {n: (out / n).read_bytes() for n in files} == files
    assert sorted(p.name for p in out.iterdir()) == ["dam_break.ckpt", "dam_break.frames", "dam_break.lock",
                                                     "dam_break.xdmf"]
    assert sorted(p.name for p in (out / "dam_break.frames").iterdir()) == ["000000.h5", "header.h5"]


def test_stale_lock_file_of_a_killed_run_does_not_block(tmp_path):
    """The kernel drops the lock of a dead run: a lock file left behind is no obstacle."""
    out = tmp_path / "o"
    out.mkdir()
    (out / "dam_break.lock").write_text("999999 gone\n")
    r = scoursph_run("--out", out)
    assert r.returncode == 0, r.stderr


# -- measuring an output that is not finished ------------------------------------------------
def _summary(path, status="completed"):
    path.write_text(json.dumps(dict(status=status, message="", wall_s=1.0, particles=1, steps=1)))
    return path


def _measure(h5, summary):
    ref = REPO / "python" / "scoursph" / "data" / "reference" / "martin_moyce_1952_front.csv"
    return measure_case(h5, summary, "c", {}, {"quantity": "dam_break_front", "reference": str(ref)})


class Stop(Exception):
    pass


def _stop_at(step):
    def progress(st):
        if st["steps"] >= step:
            raise Stop
    return progress


def test_measure_refuses_an_output_that_is_not_finished(tmp_path):
    """A stopped run's frames folder (no status), an interrupted one and an unreadable output
    are refused with the reason; a completed one is measured."""
    sim = scoursph.Simulation(DAM_BREAK_YAML, SMALL)
    with pytest.raises(Stop):
        sim.run(out=tmp_path / "killed", checkpoint_every=20, progress=_stop_at(60))
    with pytest.raises(OutputNotFinished, match=r"dam_break\.frames is not a finished run.*no status"):
        _measure(tmp_path / "killed" / "dam_break.h5", _summary(tmp_path / "s.json"))

    sim = scoursph.Simulation(DAM_BREAK_YAML, SMALL)
    with pytest.raises(Stop):
        sim.run(out=tmp_path / "interrupted", progress=_stop_at(60))
    with pytest.raises(OutputNotFinished, match="status 'interrupted'"):
        _measure(tmp_path / "interrupted" / "dam_break.h5", _summary(tmp_path / "s.json"))

    bad = tmp_path / "torn" / "dam_break.h5"
    bad.parent.mkdir()
    bad.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 100)
    with pytest.raises(OutputNotFinished, match="cannot be read"):
        _measure(bad, _summary(tmp_path / "s.json"))

    scoursph.Simulation(DAM_BREAK_YAML, SMALL).run(out=tmp_path / "done")
    ds = _measure(tmp_path / "done" / "dam_break.h5", _summary(tmp_path / "s.json"))
    assert ds.attrs["status"] == "completed" and ds.sizes["time"] == 6


def test_workflow_measure_script_reports_an_unfinished_output(tmp_path):
    """workflow/scripts/measure.py exits 1 with the reason in its log, no traceback."""
    sim = scoursph.Simulation(DAM_BREAK_YAML, SMALL)
    with pytest.raises(Stop):
        sim.run(out=tmp_path, checkpoint_every=20, progress=_stop_at(60))
    ref = REPO / "python" / "scoursph" / "data" / "reference" / "martin_moyce_1952_front.csv"
    driver = tmp_path / "driver.py"
    driver.write_text(f"""
import runpy, types
sm = types.SimpleNamespace(
    log=[{str(tmp_path / 'measure.log')!r}],
    input=types.SimpleNamespace(h5={str(tmp_path / 'dam_break.h5')!r}, summary={str(_summary(tmp_path / 's.json'))!r},
                                keys=lambda: ["h5", "summary"]),
    output=types.SimpleNamespace(nc={str(tmp_path / 'measure.nc')!r}),
    params=types.SimpleNamespace(values={{}}, measure={{"quantity": "dam_break_front", "reference": {str(ref)!r}}},
                                 member={{"case": "c", "member": 0, "seed": None, "startup_offset": 0.0}}),
    wildcards=types.SimpleNamespace(case="c"), config={{"study": {{"name": "t"}}}})
runpy.run_path({str(REPO / 'workflow' / 'scripts' / 'measure.py')!r}, init_globals={{"snakemake": sm}})
""")
    r = subprocess.run([sys.executable, str(driver)], capture_output=True, text=True, timeout=60)
    log = (tmp_path / "measure.log").read_text()
    assert r.returncode == 1, log
    assert "not a finished run" in log and "Traceback" not in log
    assert not (tmp_path / "measure.nc").exists()


# -- symbolic links at the names of temporary files -------------------------------------------
def test_symlinks_at_temporary_names_are_not_followed(tmp_path):
    """Links planted at the frames folder's name, at <name>.h5.tmp, <name>.ckpt.tmp,
    <name>.xdmf.tmp and the summary's .tmp, and inside a frames folder at the names of its
    temporary and frame files, are replaced, not followed: their targets keep their bytes and
    the run completes."""
    victims = {}

    def plant(link, name):
        victim = tmp_path / f"victim_{name.replace('/', '_')}"
        victim.write_bytes(b"precious " + name.encode())
        link.symlink_to(victim)
        victims[victim] = victim.read_bytes()

    for name in ("dam_break.frames", "dam_break.h5.tmp", "dam_break.ckpt.tmp", "dam_break.xdmf.tmp", "run.json.tmp"):
        (tmp_path / "o").mkdir(exist_ok=True)
        plant(tmp_path / "o" / name, name)
    inside = tmp_path / "p" / "dam_break.frames"
    inside.mkdir(parents=True)
    for name in ("header.h5.tmp", "000000.h5.tmp", "000001.h5", "header.h5"):
        plant(inside / name, name)
    for out in (tmp_path / "o", tmp_path / "p"):
        r = scoursph_run("--out", out, "--checkpoint-every", "20", "--summary", out / "run.json")
        assert r.returncode == 0, r.stderr
        assert open_finished(out / "dam_break.h5").complete
        assert json.loads((out / "run.json").read_text())["status"] == "completed"
    assert {v: v.read_bytes() for v in victims} == victims


def test_resume_does_not_open_a_symlinked_frames_folder(tmp_path):
    """A frames folder that is a link is not continued (its target is left alone)."""
    sim = scoursph.Simulation(DAM_BREAK_YAML, SMALL)
    with pytest.raises(Stop):
        sim.run(out=tmp_path, checkpoint_every=20, progress=_stop_at(60))
    folder = tmp_path / "dam_break.frames"
    victim = tmp_path / "elsewhere"
    folder.rename(victim)
    folder.symlink_to(victim)
    before = {p.name: p.read_bytes() for p in victim.iterdir()}
    again = scoursph.Simulation(DAM_BREAK_YAML, SMALL)
    assert not again.can_resume(tmp_path)
    again.run(out=tmp_path, checkpoint_every=20, resume=True)
    assert again.resumed_from_step is None and {p.name: p.read_bytes() for p in victim.iterdir()} == before


# -- a kill at any write of the output (issue 27 item 1) ----------------------------------------
# The calls by which a run changes its output directory; a kill (SIGKILL, injected by strace on
# entry to the call, so the call does not happen) at any of them must leave every finished frame
# readable and a --resume that ends bitwise as the uninterrupted run.
OUTPUT_CALLS = ("pwrite64", "write", "fsync", "fdatasync", "ftruncate", "rename", "renameat", "renameat2", "unlink",
                "unlinkat", "mkdir", "mkdirat", "rmdir")
SEEPAGE_SMALL = ["particles.spacing=0.02", "time.end=0.02", "output.interval=0.005"]
KILL_CASES = {  # config, overrides, --checkpoint-every; kill points (_kill_points): spread over the run,
    # in combining, at each step of closing (the same code for every scene, so once)
    "water": (DAM_BREAK_YAML, SMALL, 20, 4, 1, True),
    "coupled": (REPO / "config" / "validation" / "seepage_darcy.yaml", SEEPAGE_SMALL, 20, 5, 1, False),
}


def _run_argv(config, over, out, every):
    return [sys.executable, "-m", "scoursph", "run", str(config), "--out", str(out), "--threads", "1",
            "--checkpoint-every", str(every), "--set", *over]


def _output_calls(log: str, out) -> list[tuple[str, int, str]]:
    """(call, its invocation number in the run's process, the traced line) of every call of
    the strace log that names a path under ``out``; numbered as strace counts for when=N (per
    call and process, every invocation)."""
    lines = [ln.split(None, 1) for ln in log.splitlines() if ln.strip()]
    main = next(pid for pid, rest in lines if str(out) in rest)
    counts, calls = {}, []
    for pid, rest in lines:
        m = re.match(r"(\w+)\(", rest)
        if pid != main or not m:
            continue
        name = m.group(1)
        counts[name] = counts.get(name, 0) + 1
        if str(out) in rest:
            calls.append((name, counts[name], rest))
    return calls


def _evenly(seq, n):
    """n items of seq evenly apart, its first and last among them."""
    return [seq[round(i * (len(seq) - 1) / max(n - 1, 1))] for i in range(n)] if seq and n else []


def _kill_points(calls, spread, closing, close_steps):
    """`spread` calls evenly over the run; the renames that put the header and the first frame
    file into place (a folder with a header and no frame, then one frame); in its close (after the last frame file is renamed
    into place) `closing` of the writes that combine the frames and, with `close_steps`, the
    first call of each other kind on each kind of file before and after the combined file is
    renamed into place (its flush and rename, the sidecar's rewrite, removing the folder's
    header, frame files and folder, the checkpoints and the lock; calls that fail with ENOENT
    change nothing and are left out)."""
    last_frame = max(k for k, (_, _, line) in enumerate(calls) if re.search(r"rename\(.*\.frames/\d+\.h5\.tmp", line))
    tail = calls[last_frame + 1:]
    firsts, combined = {}, False
    for c in tail if close_steps else []:
        if c[0] not in ("pwrite64", "write") and "ENOENT" not in c[2]:
            firsts.setdefault((combined, c[0], re.sub(r"\d+", "N", c[2].split(",")[0])), c)
        combined = combined or bool(re.match(r'rename\("[^"]*\.h5\.tmp"', c[2]))
    first = [c for c in calls if re.search(r"rename\(.*\.frames/(header|000000)\.h5\.tmp", c[2])]
    chosen = (_evenly(calls, spread) + first + _evenly([c for c in tail if c[0] == "pwrite64"], closing)
              + list(firsts.values()))
    return sorted(set(chosen), key=calls.index)


def _h5_contents(path):
    """Every object of an HDF5 file: datasets as (dtype, shape, bytes), and every attribute."""
    import h5py

    def attrs(obj):
        return {k: np.asarray(v).tobytes() for k, v in obj.attrs.items()}

    out = {}
    with h5py.File(path, "r") as f:
        out["/"] = attrs(f)
        f.visititems(lambda k, v: out.__setitem__(k, (v.dtype.str, v.shape, v[...].tobytes(), attrs(v))
                                                  if isinstance(v, h5py.Dataset) else attrs(v)))
    return out


def _check_killed_output(out, name, ref_h5):
    """What a kill left: every frame file there opens and holds its frame as the uninterrupted
    run wrote it, and open_run reads them; a combined file there is the whole uninterrupted
    one.  Returns a word for what was there."""
    import h5py
    from scoursph.engine.reader import frame_files

    folder, final = out / f"{name}.frames", out / f"{name}.h5"
    ref = _h5_contents(ref_h5)
    files = frame_files(folder) if folder.is_dir() else []
    for fp in files:
        with h5py.File(fp, "r") as f:
            group = f["frames"][fp.stem]
            for ds in group:
                assert group[ds][...].tobytes() == ref[f"frames/{fp.stem}/{ds}"][2], (fp, ds)
    if final.exists():
        assert _h5_contents(final) == ref, "a combined output file that is not whole"
        return "combined"
    if (folder / "header.h5").exists():
        run, diag = scoursph.open_run(out), scoursph.open_run(ref_h5).diagnostics().isel(time=slice(0, len(files)))
        assert run.path == folder and len(run) == len(files) and run.attrs.get("status") is None
        assert run.diagnostics().identical(diag) or not files and run.diagnostics().sizes["time"] == 0
        return f"{len(files)} frames"
    return "no output yet"


@pytest.mark.skipif(shutil.which("strace") is None, reason="needs strace (its fault injection kills the run)")
@pytest.mark.parametrize("case", list(KILL_CASES))
def test_kill_at_any_output_write_keeps_frames_and_resumes_bitwise(tmp_path, case, restore_threads):
    """Kill `scoursph run --checkpoint-every N` (SIGKILL from strace) at output calls spread
    over a short run and its close: after each kill every frame file there is readable and
    bitwise as written by the uninterrupted run, and --resume ends with the same output file
    (every dataset and attribute) and the same final state as that run, its directory left
    with only the file and the sidecar.  SCOURSPH_KILL_ALL=1 kills at every output call."""
    config, over, every, spread, closing, close_steps = KILL_CASES[case]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    ref_out, log = tmp_path / "ref", tmp_path / "strace.log"
    traced = subprocess.run(["strace", "-f", "-qq", "-y", "-o", str(log), "-e", "trace=" + ",".join(OUTPUT_CALLS),
                             *_run_argv(config, over, ref_out, every)], capture_output=True, text=True, env=env,
                            timeout=120, stdin=subprocess.DEVNULL)
    assert traced.returncode == 0, traced.stderr
    ref = scoursph.Simulation(config, over, threads=1)
    name = ref.config["name"]
    ref.run(out=tmp_path / "ref_state", checkpoint_every=every)
    calls = _output_calls(log.read_text(), ref_out)
    points = calls if os.environ.get("SCOURSPH_KILL_ALL") else _kill_points(calls, spread, closing, close_steps)
    outcomes = []
    for k, (call, n, line) in enumerate(points):
        out = tmp_path / f"kill{k}"
        r = subprocess.run(["strace", "-f", "-qq", "-o", "/dev/null", "-e", f"trace={call}",
                            "-e", f"inject={call}:signal=SIGKILL:when={n}", *_run_argv(config, over, out, every)],
                           capture_output=True, text=True, env=env, timeout=120, stdin=subprocess.DEVNULL)
        assert r.returncode in (-signal.SIGKILL, 0), f"{call} #{n}: {r.stderr}"
        left = _check_killed_output(out, name, ref_out / f"{name}.h5") if r.returncode else "not reached"
        again = scoursph.Simulation(config, over, threads=1)
        again.run(out=out, checkpoint_every=every, resume=True)
        assert _h5_contents(out / f"{name}.h5") == _h5_contents(ref_out / f"{name}.h5"), f"{call} #{n}: {line}"
        assert_bitwise(run_state(ref), run_state(again))
        assert sorted(p.name for p in out.iterdir()) == [f"{name}.h5", f"{name}.xdmf"], f"{call} #{n}"
        outcomes.append(f"{call} #{n} ({line[:90]}): {left}; resumed from step {again.resumed_from_step}")
    print(f"\n{case}: {len(points)} of {len(calls)} output calls\n" + "\n".join(outcomes))
