"""Command line (cli.py), dam-break reductions (measure/dam_break.py), the figure (study/plots.py) and the
benchmark driver (bench/dam_break.py), on scenes small enough to run in seconds."""
import io
import json
import math
import subprocess
import sys

import numpy as np
import pytest
import yaml

import scoursph
from scoursph import cli, reference
from scoursph.bench import common as bench_common
from scoursph.bench import dam_break as bench_dam_break
from scoursph.measure import dam_break
from scoursph.study.plots import plot_dambreak_front

from scenes import DAM_BREAK_YAML, REPO, tank_scene

REF_CSV = reference.path(reference.DAM_BREAK_FRONT)


@pytest.fixture
def tank_yaml(tmp_path):
    p = tmp_path / "tank.yaml"
    p.write_text(yaml.safe_dump(tank_scene(spacing=0.05, end=0.1, interval=0.05)))
    return p


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "scoursph", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=300, stdin=subprocess.DEVNULL)


def test_run_writes_output_and_summary(tank_yaml, tmp_path):
    out = tmp_path / "out"
    r = run_cli("run", tank_yaml, "--out", out, "--set", "time.end=0.05", "--threads", "1")
    assert r.returncode == 0, r.stderr
    h5 = out / "tank.h5"
    assert f"output: {h5}" in r.stdout
    assert "steps:" in r.stdout and "particle-steps/s:" in r.stdout
    run = scoursph.open_run(h5)
    assert run.complete and run.times[-1] == pytest.approx(0.05)
    assert (out / "tank.xdmf").exists() and not (out / "tank.frames").exists()


def test_config_error_exits_2(tank_yaml, tmp_path):
    r = run_cli("run", tank_yaml, "--out", tmp_path, "--set", "particles.spacing=-1")
    assert r.returncode == 2
    assert r.stderr.startswith("config error: particles.spacing")
    assert not list(tmp_path.glob("*.h5*"))


def test_unstable_exits_3_and_names_the_file(tank_yaml, tmp_path):
    # a sound speed of 2 m/s for a 0.3 m column: the collapse compresses the water > 10 %
    r = run_cli("run", tank_yaml, "--out", tmp_path, "--set", "blocks.0.hydrostatic=false",
                "materials.water.sound_speed=2")
    assert r.returncode == 3, r.stderr
    h5 = tmp_path / "tank.h5"
    assert "unstable" in r.stderr and str(h5) in r.stderr
    run = scoursph.open_run(h5)
    assert run.attrs["status"].startswith("unstable")


def test_progress_terminal_and_log_lines():
    st = dict(time=0.25, end=1.0, steps=100, wall=1.0)
    tty = io.StringIO()
    p = cli.Progress(stream=tty, tty=True)
    p(st)
    p(dict(st, time=0.5))
    p.finish()
    text = tty.getvalue()
    assert text.count("\r") == 2 and text.endswith("\n")
    assert "[" in text and "50.0 %" in text and "steps/s" in text and "ETA" in text
    log = io.StringIO()
    p = cli.Progress(stream=log, tty=False)
    for k in range(50):  # many updates within 2 s: one line, plus the final one
        p(dict(st, time=0.01 * k))
    p(dict(st, time=1.0))
    lines = log.getvalue().splitlines()
    assert len(lines) == 2 and "\r" not in log.getvalue() and "100.0 %" in lines[-1]


def test_progress_of_a_resumed_run_counts_from_its_first_report(monkeypatch):
    """A resumed run's first report already carries the checkpoint's steps and time: the rate and
    ETA count from it (no rate yet on that line), not from step 0 at this process's start."""
    clock = iter([0.0, 100.0, 100.0, 110.0])   # init; first report: rebase, then elapsed; later
    monkeypatch.setattr(cli.time, "perf_counter", lambda: next(clock))
    p = cli.Progress(stream=io.StringIO(), tty=False, resumed=True)
    first = p.line(dict(time=0.5, end=1.0, steps=50_000))        # at wall 100 s
    later = p.line(dict(time=0.6, end=1.0, steps=51_000))        # 10 s later: 100 steps/s
    assert "ETA --:--" in first
    assert " 100 steps/s" in later and "ETA 0:40" in later      # 0.4 s left at 0.1 s per 10 s


def test_front_error_and_reference():
    T, Z = dam_break.load_front_reference(REF_CSV)
    assert len(T) == 20 and T[0] == pytest.approx(0.43) and Z[-1] == pytest.approx(5.0)
    assert dam_break.front_error(T, Z, T, Z) == 0.0
    # 10 % ahead everywhere -> 0.1; reference points outside 0.4 <= T <= 2.5 are ignored
    Ts = np.round(np.arange(0.0, 3.0001, 0.01), 6)
    Zr = np.interp(Ts, np.r_[0.0, T], np.r_[1.0, Z])
    Zs = np.where(Ts <= 2.56, 1.1 * Zr, 9.0)
    assert dam_break.front_error(Ts, Zs, T, Z, t_bar=0.0) == pytest.approx(0.1)
    # the +-t_bar error bar in T: a front shifted by 0.03 in T is within the bar, not outside it
    shifted = np.interp(Ts - 0.03, np.r_[0.0, T], np.r_[1.0, Z])
    assert dam_break.front_error(Ts, shifted, T, Z, t_bar=0.05) < 1e-12
    assert dam_break.front_error(Ts, shifted, T, Z, t_bar=0.0) > 0.01
    assert math.isnan(dam_break.front_error([0.1], [1.0], T, Z))


def test_dambreak_front_of_a_run(tmp_path):
    sim = scoursph.Simulation(DAM_BREAK_YAML, overrides=["particles.spacing=0.04", "time.end=0.1",
                                                         "output.interval=0.05"])
    path = sim.run(out=tmp_path)
    T, Z = dam_break.dambreak_front(path)
    a, g = 0.6, 9.81
    assert len(T) == 3 and T == pytest.approx(np.array([0.0, 0.05, 0.1]) * math.sqrt(g / a))
    x = sim.x[sim.type == 0]
    assert Z[-1] == pytest.approx(x.max() / a)
    assert Z[0] == pytest.approx((0.6 - 0.02) / a) and np.all(np.diff(Z) >= 0)
    png = plot_dambreak_front(path, REF_CSV, tmp_path / "front.png")
    assert png.stat().st_size > 10_000
    assert plot_dambreak_front(path, None, tmp_path / "front_packaged.png").stat().st_size > 10_000


def test_bench_small(tmp_path):
    res = bench_dam_break.run_bench(sizes=[400], threads=[1], config=DAM_BREAK_YAML, ref_csv=REF_CSV, window=0.01,
                                    t_full=0.6, seepage=False)
    (t,), (f,) = res["timing"], res["full"]
    assert t["fluid"] == 400 and t["spacing"] == pytest.approx(0.03) and t["particles"] > 400
    assert t["steps"] > 0 and t["particle_steps_per_s"] == pytest.approx(t["particles"] * t["steps"] / t["wall_s"])
    assert f["threads"] == 2 and f["T_end"] == pytest.approx(0.6) and 0 <= f["max_rel_front_error"] < 1
    table = bench_dam_break.format_table(res)
    assert "particle-steps/s" in table and "max rel err" in table
    out = bench_common.write_json(res, tmp_path / "b.json")
    assert json.loads(out.read_text())["timing"][0]["fluid"] == 400


def test_bench_seepage_row(tmp_path):
    """The coupled Darcy permeameter row of the benchmark: counts per phase, speed, k error."""
    r = bench_dam_break.seepage_run(0.01, 1, t_end=0.2)
    assert r["status"] == "ok" and r["water"] > 0 and r["soil"] == 250 and r["steps"] > 0
    assert r["particle_steps_per_s"] == pytest.approx(r["particles"] * r["steps"] / r["wall_s"])
    assert abs(r["k_rel_error"]) < 0.2          # 0.2 s: not yet quasi-steady, but near
    res = dict(window_s=0.01, T_full=0.6, timing=[dict(fluid=400, spacing=0.03, particles=480, threads=1, steps=10,
                                                       wall_s=0.01, particle_steps_per_s=4.8e5, status="ok")],
               full=[], seepage=[r])
    table = bench_dam_break.format_table(res)
    assert "coupled Darcy" in table and "cost/water-only" in table


def test_bench_speed_times_a_coupled_scene(tmp_path):
    """bench_speed's coupled row (the permeameter, water and soil): particles x steps / wall."""
    from scoursph.bench.speed import run_speed, speed_figure, speed_table
    res = run_speed([], [], (1,), 10, coupled_spacings=[0.02])
    (r,) = res["runs"]
    assert r["scene"] == "coupled" and r["status"] == "ok" and r["steps"] == 10
    assert r["particle_steps_per_s"] == pytest.approx(r["particles"] * r["steps"] / r["wall_s"])
    assert "| coupled | 0.02 |" in speed_table(res)
    assert speed_figure(res, tmp_path / "s.png").stat().st_size > 0


def test_soil_bench_keeps_the_fastest_of_its_repeats(tmp_path):
    """bench --soil times each run `repeat` times and keeps the fastest (rows without a rate, an
    unstable run, are not picked); --repeat 0 is refused before any run, naming the option."""
    from scoursph.bench.soil import run_soil_bench

    rows = [dict(particle_steps_per_s=r, tag=k) for k, r in enumerate([2.0e6, None, 3.0e6, 2.5e6])]
    fastest = bench_common.best(rows)
    assert fastest["tag"] == 2 and fastest["repeats"] == 4
    res = run_soil_bench(spacings=[0.01], threads=[1], window=0.002, t_end=0.004, repeat=2)
    (row,) = res["timing"]
    assert res["repeat"] == 2 and len(row["soil_all"]) == len(row["water_all"]) == 2
    assert row["particle_steps_per_s"] == max(row["soil_all"])
    assert row["water"]["particle_steps_per_s"] == max(row["water_all"])
    r = run_cli("bench", "--soil", "--repeat", "0", "--json", tmp_path / "bench.json")
    assert r.returncode == 2 and "--repeat" in r.stderr, r.stderr


def test_scour_bench_times_both_scenes_and_steppings(tmp_path):
    """bench --scour at a coarse spacing and a short window: one row per scene, substep count and
    thread count, particle-steps/s = particles x steps / wall, the case's wall time from the
    simulated rate, the speed-up against the first row (particle reservoirs, single-rate), the
    peer ratio against a peer command's RESULT line; and through the CLI."""
    from scoursph.bench.scour import format_scour_table, run_scour_bench

    peer = "echo 'RESULT {\"particle_steps_per_s\": 1000000.0}'"
    res = run_scour_bench(spacing=0.01, threads=[1], window=0.004, jet_start=0.002, repeat=1, substeps=(1, 4),
                          peer_command=peer)
    one, four, open_one, open_four = res["timing"]
    assert [(r["reservoirs"], r["soil_substeps"]) for r in res["timing"]] == [
        ("particles", 1), ("particles", 4), ("open", 1), ("open", 4)]
    for r in res["timing"]:
        assert r["status"] == "ok" and r["sim_time"] == pytest.approx(0.004)
        assert r["particle_steps_per_s"] == pytest.approx(r["particles"] * r["steps"] / r["wall_s"])
        assert r["case_wall_s"] == pytest.approx(2.5 * r["wall_s"] / r["sim_time"])   # 0.5 + 2.0 s
        assert r["peer_ratio"] == pytest.approx(r["particle_steps_per_s"] / 1e6)
        assert r["scaling"] == pytest.approx(1.0)                                    # one thread count
    assert four["steps"] < one["steps"]          # the outer step is the water's, longer
    assert open_four["particles"] < four["particles"]  # the open boundaries' shorter water
    assert four["speedup"] == pytest.approx(one["wall_s"] / four["wall_s"])
    assert open_four["speedup"] == pytest.approx(one["wall_s"] / open_four["wall_s"])
    assert "speed-up" in format_scour_table(res) and "peer" in format_scour_table(res)
    with pytest.raises(ValueError, match="jet_start"):
        run_scour_bench(window=0.01, jet_start=0.02)
    with pytest.raises(RuntimeError, match="RESULT"):
        run_scour_bench(spacing=0.01, threads=[1], window=0.004, jet_start=0.002, repeat=1, reservoirs=("open",),
                        peer_command="echo no result")
    r = run_cli("bench", "--scour", "--repeat", "0", "--json", tmp_path / "bench.json")
    assert r.returncode == 2 and "--repeat" in r.stderr, r.stderr
