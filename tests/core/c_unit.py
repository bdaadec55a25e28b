"""Build and run the C unit tests of core/tests/unit_*.c: standalone programs that include the
core's internal headers (sim.h and a module's own) and call functions that core/scoursph.h, and so
the Python package, does not expose.

The core's C files are compiled once per session into object files (core_objects); each unit test
is then one compile of its own file and a link against them (run_unit).  Flags: -std=c99 -O1
-fopenmp -Wall -Wextra, HDF5's from scoursph._build._hdf5_flags (pkg-config, Debian's layout as
fallback), -lm; the compiler is $CC (default cc), as for the package's build.
"""
import os
import shlex
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CORE = REPO / "core"
UNIT_DIR = CORE / "tests"
CFLAGS = ["-std=c99", "-O1", "-fopenmp", "-Wall", "-Wextra"]

_objects = None  # (object files, link flags) of this session's core build


def _hdf5_flags():
    """(include dirs, library dirs, library names) of HDF5, as the package's build finds them."""
    from scoursph._build import _hdf5_flags as flags
    return flags()


def _cc():
    return shlex.split(os.environ.get("CC", "cc"))


def _compile(args, cwd):
    r = subprocess.run(_cc() + args, cwd=cwd, capture_output=True, text=True, timeout=600,
                       stdin=subprocess.DEVNULL)
    assert r.returncode == 0, f"compile failed: {' '.join(_cc() + args)}\n{r.stdout}{r.stderr}"


def core_objects(tmp_path_factory):
    """The core's C files compiled once per session: (object files, link flags)."""
    global _objects
    if _objects is None:
        out = tmp_path_factory.mktemp("c_unit_core")
        inc, libdirs, libs = _hdf5_flags()
        sources = sorted(CORE.glob("*.c"))
        _compile(["-c", *CFLAGS, f"-I{CORE}", *[f"-I{d}" for d in inc], *map(str, sources)], cwd=out)
        objs = [out / (p.stem + ".o") for p in sources]
        link = ["-fopenmp", *[f"-L{d}" for d in libdirs], *[f"-Wl,-rpath,{d}" for d in libdirs],
                *[f"-l{n}" for n in libs], "-lm"]
        _objects = (objs, link)
    return _objects


def run_unit(name, tmp_path_factory, timeout=300):
    """Compile core/tests/<name>.c against the core objects and run it (OMP_NUM_THREADS=1 unless
    set): the CompletedProcess, with the program's output in stdout and stderr."""
    objs, link = core_objects(tmp_path_factory)
    out = tmp_path_factory.mktemp(name)
    exe = out / name
    inc = _hdf5_flags()[0]
    _compile([*CFLAGS, f"-I{CORE}", *[f"-I{d}" for d in inc], "-o", str(exe), str(UNIT_DIR / f"{name}.c"),
              *map(str, objs), *link], cwd=out)
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    return subprocess.run([str(exe)], cwd=out, capture_output=True, text=True, timeout=timeout, env=env,
                          stdin=subprocess.DEVNULL)
