"""Water inflow (emitters) and outflow boxes (emitter.c): delivered flux from the particle count,
particle bookkeeping, thread independence, output with a changing particle count, bad input."""
import numpy as np
import pytest

import scoursph
from scoursph import ConfigError
from scoursph.engine.simulation import set_threads

from scenes import box_scene

pytestmark = pytest.mark.slow  # over ~30 s: left out of `make test-fast`

DX = 0.01


def jet_scene(flux=0.015, speed=1.0, drain=True):
    cfg = box_scene(walls=dict(left="no_slip", right="no_slip", bottom="no_slip", top="open"), density="continuity",
                    lo=(0, 0), hi=(1.0, 0.6), spacing=DX, gravity=(0, -9.81), sound_speed=40.0, end=1.0,
                    blocks=[dict(name="pool", material="water", shape="rectangle", lo=[0, 0], hi=[1.0, 0.05])])
    cfg["emitters"] = [dict(name="jet", position=[0.2, 0.4], velocity=[speed, 0.0], flux=flux)]
    if drain:
        cfg["outflows"] = [dict(name="drain", lo=[0.9, 0.0], hi=[1.0, 0.6])]
    cfg["output"] = dict(interval=0.1)
    return cfg


@pytest.mark.parametrize("flux,speed", [(0.015, 1.0), (0.03, 1.5)])
def test_delivered_flux_from_the_particle_count(flux, speed):
    """q = n dx |v| with n = round(flux / (|v| dx)) sites; the count after time t must be
    the whole layers due, floor(|v| t / dx) n, so N dx^2 / t = q to within one layer."""
    sim = scoursph.Simulation(jet_scene(flux, speed, drain=False))
    n_sites = max(1, round(flux / (speed * DX)))
    sim.advance_to(0.5)
    st = sim.flow_state()["jet"]
    assert st["flux"] == pytest.approx(n_sites * DX * speed, rel=1e-12)
    layers = st["count"] / n_sites
    assert st["count"] % n_sites == 0
    assert abs(layers - speed * sim.time / DX) <= 1.0 + 1e-9
    q_measured = st["count"] * DX * DX / sim.time
    assert q_measured == pytest.approx(st["flux"], abs=n_sites * DX * DX / sim.time)
    assert abs(q_measured / flux - 1) < 0.35          # the rounding of n to whole sites


def test_outflow_removes_and_counts_every_particle():
    sim = scoursph.Simulation(jet_scene())
    n_fluid0 = int(np.sum(sim.type == 0))
    ids0 = set(sim.id.tolist())
    sim.advance_to(0.6)
    st = sim.flow_state()
    n_fluid = int(np.sum(sim.type == 0))
    assert n_fluid == n_fluid0 + st["jet"]["count"] - st["drain"]["count"]
    assert st["drain"]["count"] > 0
    fluid = sim.type == 0
    assert not np.any((sim.x[fluid] >= 0.9) & (sim.y[fluid] <= 0.6))  # none left inside the box
    ids = sim.id
    assert len(set(ids.tolist())) == len(ids)                          # ids stay unique
    new = set(ids.tolist()) - ids0
    assert min(new) > max(ids0)                                        # new ids follow the old ones
    # the jet particles fall under gravity from where they entered
    jet = np.isin(ids, list(new))
    assert np.all(sim.x[jet] > 0.2 - DX)


def test_emitter_one_and_two_threads_agree_bitwise(restore_threads):
    out = []
    for nt in (1, 2):
        set_threads(nt)
        sim = scoursph.Simulation(jet_scene())
        sim.advance_to(0.3)
        o = np.argsort(sim.id)
        out.append(np.stack([sim.x[o], sim.y[o], sim.vx[o], sim.rho[o]]))
    assert out[0].shape == out[1].shape and np.array_equal(out[0], out[1])


def test_output_with_a_changing_particle_count(tmp_path):
    sim = scoursph.Simulation(jet_scene())
    path = sim.run(until=0.3, out=tmp_path)
    run = scoursph.open_run(path)
    counts = [run.frame(k).sizes["particle"] for k in range(len(run))]
    assert len(set(counts)) > 1 and run.complete


@pytest.mark.parametrize("mutate,key", [
    (lambda c: c["emitters"][0].update(velocity=[0.0, 0.0]), "emitters[0].velocity"),
    (lambda c: c["emitters"][0].update(position=[0.2, 0.9]), "emitters[0].position"),
    (lambda c: c["emitters"][0].update(flux=-1.0), "emitters[0].flux"),
    (lambda c: c["outflows"][0].update(hi=[0.8, 0.6]), "outflows[0].hi"),
    (lambda c: c["emitters"][0].update(speed=1.0), "emitters[0]"),
])
def test_bad_flow_config_names_the_key(mutate, key):
    cfg = jet_scene()
    mutate(cfg)
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]")):
        scoursph.Simulation(cfg)


def test_c_core_refuses_bad_emitters():
    from scoursph._core import ffi, lib
    s = ffi.gc(lib.sph_create(), lib.sph_destroy)
    p = ffi.new("struct sph_params *")
    lib.sph_params_default(p)
    p.n_emitters = 1
    assert lib.sph_configure(s, p) == 0
    # a segment of 1.5 dx is not a whole number of spacings; a velocity along the segment
    assert lib.sph_emitter_set(s, 1, b"e", 0.0, 0.0, 0.015, 0.0, 0.0, 1.0, 1000.0, 0.1, 0.0) == lib.SPH_EINVAL
    assert b"whole number" in ffi.string(lib.sph_errmsg(s))
    assert lib.sph_emitter_set(s, 1, b"e", 0.0, 0.0, 0.02, 0.0, 1.0, 0.0, 1000.0, 0.1, 0.0) == lib.SPH_EINVAL
    assert b"cross" in ffi.string(lib.sph_errmsg(s))
    assert lib.sph_emitter_set(s, 2, b"e", 0.0, 0.0, 0.02, 0.0, 0.0, 1.0, 1000.0, 0.1, 0.0) == lib.SPH_EINVAL
    assert lib.sph_emitter_set(s, 1, b"e", 0.0, 0.0, 0.02, 0.0, 0.0, 1.0, 1000.0, 0.1, 0.0) == lib.SPH_OK


def test_scene_without_flows_allocates_nothing():
    sim = scoursph.Simulation(box_scene())
    assert sim.params["n_emitters"] == 0 and sim.params["n_outflows"] == 0
    assert sim.flow_state() == {}


def test_weir_outflow_holds_a_constant_level():
    """A constant-level reservoir as the scour scenes use it: an emitter feeds a tank whose
    right part has an outflow box from the crest level L = 0.25 m up (a weir that swallows
    whatever rises above it).  Once the tank has filled, the level must stay constant (spread
    below dx over 0.4 s) and lie between the crest and the head a free overfall needs to pass
    the inflow q: critical flow over the crest, H = 1.5 y_c with y_c = (q^2/g)^(1/3) (broad-
    crested weir; 3.3 cm for q = 0.01 m2/s), plus one particle layer.  So the level a scene
    holds is L + H(q): a reservoir held at a head sets its crest H(q) lower.  The level is the
    99.5th-percentile surface at 1.6, 1.8 and 2.0 s.
    """
    L, q, g = 0.25, 0.01, 9.81
    cfg = box_scene(walls=dict(left="no_slip", right="no_slip", bottom="no_slip", top="open"), density="continuity",
                    lo=(0, 0), hi=(0.4, 0.5), spacing=DX, gravity=(0, -g), sound_speed=30.0, end=2.0,
                    blocks=[dict(name="tank", material="water", shape="rectangle", lo=[0, 0], hi=[0.4, 0.2])],
                    xsph=0.5)
    cfg["emitters"] = [dict(name="feed", position=[0.06, 0.4], velocity=[0.0, -0.5], flux=q)]
    cfg["outflows"] = [dict(name="weir", lo=[0.3, L], hi=[0.4, 0.5])]
    sim = scoursph.Simulation(cfg)
    levels = []
    for t in (1.6, 1.8, 2.0):
        sim.advance_to(t)
        fluid = (sim.type == 0) & (sim.x > 0.15) & (sim.x < 0.3)
        levels.append(np.percentile(sim.y[fluid], 99.5) + 0.5 * DX)
    assert sim.flow_state()["weir"]["count"] > 0
    head = 1.5 * (q * q / g) ** (1 / 3)
    assert np.ptp(levels) < DX
    for lev in levels:
        assert L <= lev <= L + head + DX


def test_emitter_waits_for_its_start_time():
    cfg = jet_scene(drain=False)
    cfg["emitters"][0]["start"] = 0.2
    sim = scoursph.Simulation(cfg)
    sim.advance_to(0.19)
    assert sim.flow_state()["jet"]["count"] == 0
    sim.advance_to(0.5)
    n_sites = 2
    layers = sim.flow_state()["jet"]["count"] / n_sites
    assert abs(layers - 1.0 * (sim.time - 0.2) / DX) <= 1.0 + 1e-9


def test_outflow_waits_for_its_start_time():
    """An outflow box with a start time removes nothing before it (the lowered landside weir of
    the scour scenes takes over when the overtopping starts), then catches what the jet brings."""
    cfg = jet_scene()
    cfg["outflows"][0]["start"] = 0.45
    sim = scoursph.Simulation(cfg)
    sim.advance_to(0.44)
    assert sim.flow_state()["drain"]["count"] == 0
    n_inside = int(np.sum((sim.type == 0) & (sim.x >= 0.9)))
    assert n_inside > 0                                   # water waiting in the box
    sim.advance_to(0.6)
    assert sim.flow_state()["drain"]["count"] >= n_inside
    with pytest.raises(ConfigError, match=r"outflows\[0\].start"):
        cfg["outflows"][0]["start"] = -1.0
        scoursph.Simulation(cfg)
