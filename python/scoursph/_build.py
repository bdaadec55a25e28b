"""cffi builder (out-of-line API mode) for the scoursph C core.

The `cdef` is the public header ``core/scoursph.h`` run through the C preprocessor (it expands
struct sph_params from ``core/params_table.h``), so the compiler checks every declaration
against the C sources it is compiled with.
"""
import os
import shlex
import subprocess
from pathlib import Path

from cffi import FFI

ROOT = Path(__file__).resolve().parents[2]
CORE = ROOT / "core"


def _public_cdef() -> str:
    cc = shlex.split(os.environ.get("CC", "cc"))
    out = subprocess.run([*cc, "-E", "-P", f"-I{CORE}", str(CORE / "scoursph.h")], capture_output=True,
                         text=True, check=True)
    return out.stdout


def _hdf5_flags():
    """Compiler and linker flags of HDF5 from pkg-config, with Debian's layout as fallback."""
    for pkg in ("hdf5", "hdf5-serial"):
        try:
            cflags = subprocess.run(["pkg-config", "--cflags", pkg], capture_output=True, text=True, check=True)
            libs = subprocess.run(["pkg-config", "--libs", pkg], capture_output=True, text=True, check=True)
        except (OSError, subprocess.CalledProcessError):
            continue
        inc = [f[2:] for f in shlex.split(cflags.stdout) if f.startswith("-I")]
        libdirs = [f[2:] for f in shlex.split(libs.stdout) if f.startswith("-L")]
        names = [f[2:] for f in shlex.split(libs.stdout) if f.startswith("-l")]
        return inc, libdirs, names or ["hdf5"]
    return (["/usr/include/hdf5/serial"], ["/usr/lib/x86_64-linux-gnu/hdf5/serial"], ["hdf5"])


ffibuilder = FFI()
ffibuilder.cdef(_public_cdef())
_inc, _libdirs, _libs = _hdf5_flags()
_sources = sorted(str(p.relative_to(ROOT)) for p in CORE.glob("*.c"))
_extra = shlex.split(os.environ.get("SCOURSPH_CFLAGS", ""))
ffibuilder.set_source(
    "scoursph._core",
    '#include "scoursph.h"',
    sources=_sources,
    include_dirs=[str(CORE)] + _inc,
    library_dirs=_libdirs,
    runtime_library_dirs=_libdirs,
    libraries=_libs + ["m"],
    extra_compile_args=["-std=c99", "-O3", "-fopenmp", "-fno-math-errno", "-fno-trapping-math", "-Wall", "-Wextra"] + _extra,
    extra_link_args=["-fopenmp"],
)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
