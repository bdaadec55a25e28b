"""The bad-input corpus: every probe of a bad config, flag or study config exits 2 with
``config error: <key>: <reason>`` naming the user's key, before any particle is made, and no
traceback.  Most probes call ``scoursph.cli.main`` in-process (it must return 2, not raise);
a few run ``python -m scoursph`` to show that nothing but the message reaches the terminal."""
import copy
import shutil
import subprocess
import sys

import pytest
import yaml

from scoursph import cli
from scoursph.errors import ConfigError
from scoursph.scene import config as scene_config
from scoursph.scene.builder import engine_key
from scoursph.study.design import config_errors, numbers_from_strings

from scenes import DAM_BREAK_YAML, REPO

B1 = REPO / "config" / "scour" / "B1.yaml"
WALL_PLATE = ("blocks=[{name: column, material: water, shape: rectangle, lo: [0, 0], hi: [0.6, 0.6]}, "
              "{name: plate, material: wall, shape: rectangle, lo: [1.0, 0.0], hi: [1.01, 0.3]}]")
WALL_WEDGE = ("blocks=[{name: column, material: water, shape: rectangle, lo: [0, 0], hi: [0.6, 0.6]}, "
              "{name: fin, material: wall, shape: polygon, vertices: [[1.0, 0.0], [1.008, 0.0], [1.004, 0.3]]}]")
NAN_VERTEX = "blocks=[{name: column, material: water, shape: polygon, vertices: [[0, 0], [0.6, 0], [.nan, 0.6]]}]"
INF_VERTEX = "blocks=[{name: column, material: water, shape: polygon, vertices: [[0, 0], [.inf, 0], [0.3, 0.6]]}]"

# (id, config, --set overrides, extra flags, the key the message must name)
CASES = [
    # 5: every float finite and within its bounds
    ("end_nan", DAM_BREAK_YAML, ["time.end=.nan"], [], "time.end"),
    ("end_inf", DAM_BREAK_YAML, ["time.end=.inf"], [], "time.end"),
    ("end_minus_inf", DAM_BREAK_YAML, ["time.end=-.inf"], [], "time.end"),
    ("end_negative", DAM_BREAK_YAML, ["time.end=-1"], [], "time.end"),
    ("end_zero", DAM_BREAK_YAML, ["time.end=0"], [], "time.end"),
    ("end_string", DAM_BREAK_YAML, ["time.end=abc"], [], "time.end"),
    ("end_huge_int", DAM_BREAK_YAML, ["time.end=" + "9" * 400], [], "time.end"),
    ("cfl_nan", DAM_BREAK_YAML, ["time.cfl=.nan"], [], "time.cfl"),
    ("cfl_above_max", DAM_BREAK_YAML, ["time.cfl=5"], [], "time.cfl"),
    ("dt_inf", DAM_BREAK_YAML, ["time.dt=.inf"], [], "time.dt"),
    ("interval_nan", DAM_BREAK_YAML, ["output.interval=.nan"], [], "output.interval"),
    ("interval_inf", DAM_BREAK_YAML, ["output.interval=.inf"], [], "output.interval"),
    ("interval_zero", DAM_BREAK_YAML, ["output.interval=0"], [], "output.interval"),
    ("interval_beyond_end", DAM_BREAK_YAML, ["output.interval=5"], [], "output.interval"),
    ("spacing_nan", DAM_BREAK_YAML, ["particles.spacing=.nan"], [], "particles.spacing"),
    ("spacing_inf", DAM_BREAK_YAML, ["particles.spacing=.inf"], [], "particles.spacing"),
    ("spacing_1e400", DAM_BREAK_YAML, ["particles.spacing=1e400"], [], "particles.spacing"),
    ("spacing_bool", DAM_BREAK_YAML, ["particles.spacing=true"], [], "particles.spacing"),
    ("h_factor_nan", DAM_BREAK_YAML, ["particles.h_factor=.nan"], [], "particles.h_factor"),
    ("domain_hi_inf", DAM_BREAK_YAML, ["domain.hi=[.inf, 1.2]"], [], "domain.hi[0]"),
    ("domain_lo_nan", DAM_BREAK_YAML, ["domain.lo=[.nan, 0]"], [], "domain.lo[0]"),
    ("gravity_nan", DAM_BREAK_YAML, ["gravity=[0, .nan]"], [], "gravity[1]"),
    ("water_density_nan", DAM_BREAK_YAML, ["materials.water.density=.nan"], [], "materials.water.density"),
    ("viscosity_nan", DAM_BREAK_YAML, ["materials.water.viscosity=.nan"], [], "materials.water.viscosity"),
    ("viscosity_negative", DAM_BREAK_YAML, ["materials.water.viscosity=-1"], [], "materials.water.viscosity"),
    ("sound_speed_inf", DAM_BREAK_YAML, ["materials.water.sound_speed=.inf"], [], "materials.water.sound_speed"),
    ("alpha_nan", DAM_BREAK_YAML, ["materials.water.artificial_viscosity.alpha=.nan"], [],
     "materials.water.artificial_viscosity.alpha"),
    ("xsph_above_max", DAM_BREAK_YAML, ["materials.water.xsph=2"], [], "materials.water.xsph"),
    ("block_hi_nan", DAM_BREAK_YAML, ["blocks.0.hi=[.nan, 0.6]"], [], "blocks[0].hi[0]"),
    ("block_velocity_inf", DAM_BREAK_YAML, ["blocks.0.velocity=[.inf, 0]"], [], "blocks[0].velocity[0]"),
    ("polygon_vertex_nan", DAM_BREAK_YAML, [NAN_VERTEX], [], "blocks[0].vertices[2][0]"),
    ("polygon_vertex_inf", DAM_BREAK_YAML, [INF_VERTEX], [], "blocks[0].vertices[1][0]"),
    ("density_error_inf", DAM_BREAK_YAML, ["stop.max_density_error=.inf"], [], "stop.max_density_error"),
    ("scour_head_nan", B1, ["scour.head=.nan"], [], "scour.head"),
    ("scour_spacing_inf", B1, ["scour.spacing=.inf"], [], "scour.spacing"),
    ("scour_slope_nan", B1, ["scour.breakwater.slope=.nan"], [], "scour.breakwater.slope"),
    ("scour_seepage_time_inf", B1, ["scour.seepage_time=.inf"], [], "scour.seepage_time"),
    # 6: the particle count and memory estimated before allocating, against limits.max_particles
    ("spacing_1e-4", DAM_BREAK_YAML, ["particles.spacing=1e-4"], [], "particles.spacing: 0.0001 m gives ~36 M"),
    ("spacing_1e-9", DAM_BREAK_YAML, ["particles.spacing=1e-9"], [], "particles.spacing"),
    ("spacing_1e-320", DAM_BREAK_YAML, ["particles.spacing=1e-320"], [], "particles.spacing"),
    ("spacing_smallest_float", DAM_BREAK_YAML, ["particles.spacing=5e-324"], [], "particles.spacing"),
    ("below_own_limit", DAM_BREAK_YAML, ["limits.max_particles=1000"], [], "particles.spacing"),
    ("limit_zero", DAM_BREAK_YAML, ["limits.max_particles=0"], [], "limits.max_particles"),
    ("limit_nan", DAM_BREAK_YAML, ["limits.max_particles=.nan"], [], "limits.max_particles"),
    ("limit_unknown_key", DAM_BREAK_YAML, ["limits.max_memory=1"], [], "limits.max_memory"),
    ("scour_spacing_1e-4", B1, ["scour.spacing=1e-4"], [], "scour.spacing"),
    ("scour_below_own_limit", B1, ["scour.limits.max_particles=100"], [], "scour.spacing"),
    # 7: thread counts
    ("threads_100000", DAM_BREAK_YAML, [], ["--threads", "100000"], "--threads"),
    ("threads_1000", DAM_BREAK_YAML, [], ["--threads", "1000"], "--threads"),
    ("threads_negative", DAM_BREAK_YAML, [], ["--threads", "-1"], "--threads"),
    # 9: the user's key, not an engine field or a generated key
    ("scour_spacing_coarse", B1, ["scour.spacing=0.02"], [], "scour.spacing: spacing 0.02 m is too coarse"),
    ("scour_spacing_coarser", B1, ["scour.spacing=0.04"], [], "scour.spacing"),
    # 10: a wall block next to water at least 2h - dx thick
    ("thin_wall_rectangle", DAM_BREAK_YAML, [WALL_PLATE], [], "blocks[1].hi"),
    ("thin_wall_polygon", DAM_BREAK_YAML, [WALL_WEDGE], [], "blocks[1].vertices"),
    # names that are directories, unknown keys, malformed --set
    ("name_dotdot", DAM_BREAK_YAML, ["name=.."], [], "name"),
    ("name_dot", DAM_BREAK_YAML, ["name=."], [], "name"),
    ("name_slash", DAM_BREAK_YAML, ["name=a/b"], [], "name"),
    ("scour_name_dotdot", B1, ["scour.name=.."], [], "scour.name"),
    ("unknown_key", DAM_BREAK_YAML, ["particles.spcing=0.01"], [], "particles.spcing"),
    ("set_without_value", DAM_BREAK_YAML, ["particles.spacing"], [], "particles.spacing"),
    ("set_bad_yaml", DAM_BREAK_YAML, ["time.end=[1,"], [], "time.end"),
    ("set_bad_index", DAM_BREAK_YAML, ["blocks.5.hi=[1, 1]"], [], "blocks.5"),
    ("periodic_one_side", DAM_BREAK_YAML, ["walls.left.type=periodic"], [], "walls.right.type"),
]


def run_main(capsys, argv):
    rc = cli.main([str(a) for a in argv])
    return rc, capsys.readouterr().err


def assert_config_error(rc, err, key):
    assert rc == 2, err
    assert err.startswith("config error: ") and key in err, err
    assert "Traceback" not in err


@pytest.mark.parametrize("config, sets, flags, key", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_a_config_error_naming_the_key(capsys, tmp_path, config, sets, flags, key):
    argv = ["run", config, "--out", tmp_path / "out", *flags] + (["--set", *sets] if sets else [])
    rc, err = run_main(capsys, argv)
    assert_config_error(rc, err, key)
    assert not (tmp_path / "out").exists(), "nothing may be written"


def test_the_size_message_gives_the_numbers_and_the_way_out(capsys, tmp_path):
    rc, err = run_main(capsys, ["run", DAM_BREAK_YAML, "--out", tmp_path, "--set", "particles.spacing=1e-4"])
    assert_config_error(rc, err, "particles.spacing: 0.0001 m gives ~36 M particles, ~14 GB; limit 4 M "
                                 "(set limits.max_particles to raise it)")
    rc, err = run_main(capsys, ["run", B1, "--out", tmp_path, "--set", "scour.spacing=1e-4"])
    assert_config_error(rc, err, "(set scour.limits.max_particles to raise it)")


def test_the_scene_estimate_is_close_to_the_particles_built():
    """estimate_particles against the builder's count on the shipped scenes (within 2 %)."""
    from scoursph.scene.builder import build_scene
    for path in (DAM_BREAK_YAML, B1, REPO / "config" / "validation" / "seepage_sheetpile.yaml"):
        cfg = scene_config.load_config(path)
        n = len(build_scene(cfg)[1]["x"])
        assert abs(scene_config.estimate_particles(cfg) - n) < 0.02 * n, path


def test_threads_from_the_environment(capsys, tmp_path, monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "100000")
    assert_config_error(*run_main(capsys, ["run", DAM_BREAK_YAML, "--out", tmp_path / "o"]), "OMP_NUM_THREADS")


def test_bench_threads_are_checked(capsys):
    assert_config_error(*run_main(capsys, ["bench", "--soil", "--threads", "100000", "--repeat", "1"]), "--threads")


@pytest.mark.parametrize("where", ["file", "under_file", "proc", "sys", "summary_under_file"])
def test_bad_output_directory(capsys, tmp_path, where):
    f = tmp_path / "a_file"
    f.write_text("x")
    out = {"file": f, "under_file": f / "sub", "proc": "/proc/scoursph_out", "sys": "/sys",
           "summary_under_file": tmp_path / "out"}[where]
    flags = ["--summary", f / "run.json"] if where == "summary_under_file" else []
    rc, err = run_main(capsys, ["run", DAM_BREAK_YAML, "--out", out, *flags])
    assert_config_error(rc, err, "--summary" if flags else "--out")


@pytest.mark.parametrize("text", [b"name: dam\xff\n", b"# caf\xe9\nname: x\n"], ids=["in_value", "in_comment"])
def test_non_utf8_config(capsys, tmp_path, text):
    p = tmp_path / "bad.yaml"
    p.write_bytes(DAM_BREAK_YAML.read_bytes() + text)
    rc, err = run_main(capsys, ["run", p, "--out", tmp_path / "o"])
    assert_config_error(rc, err, "<file>")
    assert "not UTF-8" in err and str(p) in err


@pytest.mark.parametrize("text, key", [("- 1\n- 2\n", "<root>"), (None, "<file>")], ids=["a_list", "missing"])
def test_config_file_that_is_no_scene(capsys, tmp_path, text, key):
    p = tmp_path / "scene.yaml"
    if text is not None:
        p.write_text(text)
    assert_config_error(*run_main(capsys, ["run", p, "--out", tmp_path / "o"]), key)


def test_engine_errors_name_the_config_key(capsys, tmp_path, monkeypatch):
    """The engine's own check (sph_configure: nu = -nan) names materials.water.viscosity through
    ENGINE_KEYS when a value gets past the config checks (here with them switched off)."""
    monkeypatch.setattr(scene_config, "check_finite", lambda *a, **k: None)
    rc, err = run_main(capsys, ["run", DAM_BREAK_YAML, "--out", tmp_path / "o", "--set",
                                "materials.water.viscosity=.nan"])
    assert_config_error(rc, err, "materials.water.viscosity: sph_configure: nu = ")


@pytest.mark.parametrize("message, key", [
    ("sph_configure: nu = -nan must be finite", "materials.water.viscosity"),
    ("sph_configure: gravity[1] = nan must be finite", "gravity"),
    ("sph_prepare: dt_fixed = 1 s exceeds the stability limit", "time.dt"),
    ("sph_configure: soil E must be a finite value > 0 Pa", "materials.soil.young_modulus"),
    ("sph_configure: seepage_k = 0 m/s must be > 0", "materials.soil.permeability.value"),
    ("sph_configure: soil artificial viscosity alpha = -1, beta = 0 must be >= 0",
     "materials.soil.artificial_viscosity"),
    ("sph_step: something else", None),
])
def test_engine_key_table(message, key):
    assert engine_key(message) == key


def study(**cases):
    """The smoke scour study as Snakemake's YAML 1.1 loader reads it, with these cases."""
    cfg = yaml.safe_load((REPO / "config" / "smoke_scour.yaml").read_text())
    cfg["study"]["cases"] = copy.deepcopy(cases) or cfg["study"]["cases"]
    return cfg


def test_study_numbers_in_exponent_form_are_numbers():
    """Snakemake reads `permeability: 1e-3` as the string '1e-3'; the study reads it as 0.001."""
    cfg = yaml.safe_load("study:\n  name: s\n  scene: config/scour/B1.yaml\n  set: {scour.overflow_time: 2e-1}\n"
                         "  design: cases\n  cases:\n    k: {permeability: 1e-3, spacing: 2e-2}\n"
                         "measure: {quantity: scour}\n")
    assert cfg["study"]["cases"]["k"]["permeability"] == "1e-3"
    numbers_from_strings(cfg)
    assert cfg["study"]["cases"]["k"] == {"permeability": 1e-3, "spacing": 0.02}
    assert cfg["study"]["set"] == {"scour.overflow_time": 0.2}
    assert config_errors(cfg) == "the config does not match its schema"   # no violation left


@pytest.mark.parametrize("name", ["..", ".", "a/b", "..\\x", 1], ids=["dotdot", "dot", "slash", "backslash", "int"])
def test_study_case_names_that_are_no_directory_name(name):
    """A case named .. (or with a path separator, or a number) would write outside
    results/cases/ or break the paths: a config error naming study.cases."""
    cfg = study(**{"ok": {"spacing": 0.02}})
    cfg["study"]["cases"][name] = {"spacing": 0.02}
    numbers_from_strings(cfg)
    msg = config_errors(cfg)
    assert msg.startswith("study.cases: the key ") and repr(name) in msg, msg


def test_study_with_string_axis_values_fails_naming_the_key():
    cfg = study(**{"ok": {"spacing": "fine"}})
    numbers_from_strings(cfg)
    assert config_errors(cfg).startswith("study.cases.ok.spacing: 'fine' is not of type 'number'")


@pytest.mark.parametrize("argv, key", [
    (["run", DAM_BREAK_YAML, "--set", "time.end=.nan"], "time.end"),
    (["run", DAM_BREAK_YAML, "--threads", "100000"], "--threads"),
    (["run", DAM_BREAK_YAML, "--out", "/proc/scoursph"], "--out"),
    (["run", B1, "--set", "scour.spacing=0.02"], "scour.spacing"),
], ids=["nan", "threads", "proc", "scour_spacing"])
def test_no_traceback_reaches_the_terminal(tmp_path, argv, key):
    r = subprocess.run([sys.executable, "-m", "scoursph", *map(str, argv)], capture_output=True, text=True,
                       cwd=tmp_path, timeout=120, stdin=subprocess.DEVNULL)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("config error: " + key) and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "results").exists()


@pytest.mark.skipif(shutil.which("strace") is None, reason="needs strace (its fault injection fills the disk)")
def test_full_disk_reports_the_os_error(tmp_path):
    """A full disk (every pwrite64 after the first few fails with ENOSPC, by strace) stops the
    run with the OS's reason in the message and exit 1 (an I/O error; no crash at exit)."""
    r = subprocess.run(["strace", "-f", "-o", "/dev/null", "-e", "trace=pwrite64",
                        "-e", "inject=pwrite64:error=ENOSPC:when=3+", sys.executable, "-m", "scoursph", "run",
                        str(DAM_BREAK_YAML), "--out", str(tmp_path), "--threads", "1", "--set",
                        "particles.spacing=0.04", "time.end=0.05", "output.interval=0.01"],
                       capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert r.returncode == 1, r.stderr
    assert "No space left on device" in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_config_error_is_the_scene_error_class():
    with pytest.raises(ConfigError, match="^time.end: must be a finite number"):
        scene_config.load_config(DAM_BREAK_YAML, ["time.end=.nan"])


def test_version(capsys):
    import scoursph
    assert cli.main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"scoursph {scoursph.__version__}"
