"""Views of the pair records by particle kind (core/pair_views.c), through the C unit test
core/tests/unit_pair_views.c (the module is internal: core/scoursph.h does not expose it).

The program checks against values worked out by hand (in its comments):
  * the slot source codes src << 3 | ghost << 2 | flip of real and ghost slots and their round trip
    through PAIR_SRC, PAIR_FLIP, PAIR_GHOST;
  * on eight records placed by hand (fluid, soil, wall, screen, repulsive wall, a soil and a wall
    ghost): no view before the first build; each view's pre[] counts and its records (the records
    of its kinds, in record order); the soil view's V = m / rho, porosity 1 - vs_frac rho and
    source codes; the wall view's V = m_w / rho0; pair_views_moved (only the soil loop's view
    takes the records' new positions); pair_views_walls_for_soil (a screen becomes a wall, a
    wall's mass is m_w rho_s0 / rho0, the other records are untouched);
  * on a prepared coupled scene with periodic images and mirror ghosts: every view of the
    coupling's build against the records it was built from.
"""
from c_unit import run_unit


def test_pair_views_unit(tmp_path_factory):
    r = run_unit("unit_pair_views", tmp_path_factory)
    assert r.returncode == 0, r.stdout + r.stderr
    assert " 0 failed" in r.stdout, r.stdout + r.stderr
