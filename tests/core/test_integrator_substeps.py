"""Multi-rate stepping of coupled scenes (core/integrator_substeps.c: the impulse form of r-RESPA,
Tuckerman, Berne & Martyna 1992, J. Chem. Phys. 97:1990), through the C unit test
core/tests/unit_integrator_substeps.c (the module is internal: core/scoursph.h does not expose it).

On a prepared coupled scene of isolated particles (params.soil_substeps = 4; no neighbours, no
ghosts, so a soil particle's own force af is gravity alone) the program checks against values
worked out by hand (in its comments):
  * integrator_substeps_start: the reference force fbar (kax, kay) = a;
  * integrator_substeps_own_forces: af = a for soil, 0 for water;
  * integrator_substeps_outer_kick: b = kax - (a - af), fbar = b + SUBSTEP_FILTER (af - b),
    v += dt/2 (a - af + fbar) + the drag's dv, kax = fbar;
  * integrator_substeps_soil + integrator_substeps_finish with fbar != af: the k kick-drift-kick
    substeps with the constant af - fbar give the exact v0 + dt (af - fbar) and
    x0 + dt v0 + dt^2/2 (af - fbar) (1e-12 relative); the water does not move; after finish
    kax = a - af + fbar for soil, a for water, and vxh = v; a soil particle that leaves the domain
    in a substep stops the run with SPH_EUNSTABLE.
"""
from c_unit import run_unit


def test_integrator_substeps_unit(tmp_path_factory):
    r = run_unit("unit_integrator_substeps", tmp_path_factory)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 failed" in r.stdout, r.stdout + r.stderr
