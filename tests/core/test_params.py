"""Engine parameters (core/params.c, one row each in core/params_table.h): the defaults, and
sph_configure refusing a non-finite value of any double parameter, naming it."""
import math

import pytest

from scoursph._core import ffi, lib

from scenes import REPO


def defaults():
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    return p


def configure(p):
    sim = ffi.gc(lib.sph_create(), lib.sph_destroy)
    rc = lib.sph_configure(sim, p)
    return rc, ffi.string(lib.sph_errmsg(sim)).decode()


def test_defaults_are_the_table_rows():
    """A few defaults as written in params_table.h (water at 1000 kg m-3, c0 20 m/s, h = 1.2 dx,
    the unit box, Morris et al. 1997's beta cap, the (12, 6) repulsive exponents), and zero for
    the optional physics; the defaults are a valid configuration."""
    p = defaults()
    assert (p.dim, p.dx, p.h, p.rho0, p.c0, p.gamma) == (2, 0.01, 0.012, 1000.0, 20.0, 7.0)
    assert list(p.domain_lo) == [0.0] * 3 and list(p.domain_hi) == [1.0] * 3
    assert (p.wall_beta_max, p.repulsive_n1, p.repulsive_n2, p.reorder_every) == (1.5, 12, 6, 10)
    assert p.density_mode == lib.SPH_DENSITY_CONTINUITY and p.side_lo[0] == lib.SPH_SIDE_OPEN
    assert (p.soil, p.seepage, p.n_bodies, p.soil_substeps, p.seepage_k) == (0, 0, 0, 0, 0.0)
    assert configure(p)[0] == 0


FIELDS = dict(ffi.typeof("struct sph_params").fields)
DOUBLES = [name for name, f in FIELDS.items()
           if (f.type.item.cname if f.type.kind == "array" else f.type.cname) == "double"]


@pytest.mark.parametrize("name", DOUBLES)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_non_finite_double_is_refused_naming_it(name, bad):
    p = defaults()
    if FIELDS[name].type.kind == "array":
        getattr(p, name)[1] = bad
        key = f"{name}[1]"
    else:
        setattr(p, name, bad)
        key = name
    rc, msg = configure(p)
    assert rc == lib.SPH_EINVAL
    assert msg.startswith(f"sph_configure: {key} = ") and msg.endswith("must be finite"), msg


def test_every_double_is_covered():
    assert len(DOUBLES) >= 30 and "gravity" in DOUBLES and "seepage_k" in DOUBLES
    assert (REPO / "core" / "params_table.h").read_text().count("SPH_PARAM(double,") == len(DOUBLES)
