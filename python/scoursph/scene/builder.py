"""Build the particles and engine parameters of a scene from a resolved config.

Lattice: particles sit at domain.lo + (i + 1/2) dx, so a block edge on the lattice lines
gives a layer of particles dx/2 inside it.  Domain walls:

* no_slip -- ceil(2h/dx) layers of dummy particles outside the side, each storing the
  normal of the wall surface (into the fluid) and its distance d_B behind it; the bottom
  and top walls also cover the corners when the adjoining side is a particle wall.
* repulsive -- one line of Monaghan (1994) particles dx/2 outside the side at spacing dx/2
  (so fluid at rest sits at the cut-off r0 = dx and feels no force).
* free_slip, periodic -- ghost particles made by the engine every step.

Rigid bodies (``bodies``) are filled on the same lattice with no-slip dummy particles like
wall blocks (normal and distance to the nearest edge), tagged with their body number 1, 2, ...
in the ``body`` field; the engine moves them at the body's velocity.

Soil with water (seepage, core/coupling_seepage.c): materials.soil.density is the saturated
density rho_sat; the skeleton particles carry rho_sat - n rho_w (their dry density) and the water
particles the pore water (they keep rho_w and their volume; inside the soil they move with the
Darcy flux and weigh n of their mass).  A saturated block holds soil (or screen) particles and
water particles on the same lattice points, the water hydrostatic below water_level.  A saturated
block's geostatic stress is the effective stress s'_yy = -(rho_sat - rho_w) g (H - y).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from .config import has_water, is_seepage, schema_defaults, section
from .open_boundaries import open_boundary_specs
from ..constants import (DENSITY_CONTINUITY, DENSITY_SUMMATION, FLUID, SCREEN, SIDE_FREE_SLIP, SIDE_OPEN,
                        SIDE_PERIODIC, SOIL, WALL, WALL_REPULSIVE)
from ..errors import ConfigError
from ..kernel import cubic_norm_2d, cubic_shape

STRESS = ("sxx", "syy", "szz", "sxy")
SIDES = ("left", "right", "bottom", "top")


@dataclass
class ParticleSet:
    x: list = field(default_factory=list)
    y: list = field(default_factory=list)
    vx: list = field(default_factory=list)
    vy: list = field(default_factory=list)
    rho: list = field(default_factory=list)
    mass: list = field(default_factory=list)
    type: list = field(default_factory=list)
    wall_nx: list = field(default_factory=list)
    wall_ny: list = field(default_factory=list)
    wall_d: list = field(default_factory=list)
    stress: list = field(default_factory=list)   # (n, 4) initial stress [Pa], zero but for soil
    body: list = field(default_factory=list)     # rigid body number 1.. of the particle, 0 none

    def add(self, x, y, vx, vy, rho, mass, kind, nx=None, ny=None, d=None, stress=None, body=0):
        n = len(x)
        self.x.append(np.asarray(x, float))
        self.y.append(np.asarray(y, float))
        self.vx.append(np.broadcast_to(np.asarray(vx, float), (n,)))
        self.vy.append(np.broadcast_to(np.asarray(vy, float), (n,)))
        self.rho.append(np.broadcast_to(np.asarray(rho, float), (n,)))
        self.mass.append(np.broadcast_to(np.asarray(mass, float), (n,)))
        self.type.append(np.full(n, kind, np.int32))
        z = np.zeros(n)
        self.wall_nx.append(z if nx is None else np.broadcast_to(np.asarray(nx, float), (n,)))
        self.wall_ny.append(z if ny is None else np.broadcast_to(np.asarray(ny, float), (n,)))
        self.wall_d.append(z if d is None else np.broadcast_to(np.asarray(d, float), (n,)))
        self.stress.append(np.zeros((n, 4)) if stress is None else np.broadcast_to(np.asarray(stress, float), (n, 4)))
        self.body.append(np.full(n, body, np.int32))

    def arrays(self) -> dict:
        out = {}
        for k in ("x", "y", "vx", "vy", "rho", "mass", "type", "wall_nx", "wall_ny", "wall_d"):
            parts = getattr(self, k)
            out[k] = np.concatenate(parts) if parts else np.zeros(0)
        out["type"] = out["type"].astype(np.int32)
        if np.any(out["type"] == SOIL):
            st = np.concatenate(self.stress)
            for k, name in enumerate(STRESS):
                out[name] = np.ascontiguousarray(st[:, k])
        body = np.concatenate(self.body) if self.body else np.zeros(0, np.int32)
        if np.any(body > 0):
            out["body"] = body.astype(np.int32)
        return out


def point_in_polygon(px, py, verts) -> np.ndarray:
    """Even-odd ray casting; points exactly on an edge count by the half-open rule."""
    inside = np.zeros(px.shape, bool)
    v = np.asarray(verts, float)
    xj, yj = v[-1]
    for xi, yi in v:
        cond = (yi > py) != (yj > py)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = (xj - xi) * (py - yi) / (yj - yi) + xi
        inside ^= cond & (px < xc)
        xj, yj = xi, yi
    return inside


def _polygon_of(block) -> np.ndarray:
    if block["shape"] == "rectangle":
        (x0, y0), (x1, y1) = block["lo"], block["hi"]
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)
    return np.asarray(block["vertices"], float)


def _lattice_in(poly, lo, dx):
    """Lattice points lo + (i+1/2) dx inside the polygon."""
    bmin, bmax = poly.min(axis=0), poly.max(axis=0)
    i0 = math.floor((bmin[0] - lo[0]) / dx - 0.5) - 1
    i1 = math.ceil((bmax[0] - lo[0]) / dx - 0.5) + 1
    j0 = math.floor((bmin[1] - lo[1]) / dx - 0.5) - 1
    j1 = math.ceil((bmax[1] - lo[1]) / dx - 0.5) + 1
    ii, jj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1), indexing="xy")
    px = lo[0] + (ii.ravel() + 0.5) * dx
    py = lo[1] + (jj.ravel() + 0.5) * dx
    m = point_in_polygon(px, py, poly)
    return ii.ravel()[m], jj.ravel()[m], px[m], py[m]


def _edge_normals(poly, px, py):
    """Outward normal of the nearest polygon edge and the distance to it, per point."""
    best_d = np.full(px.shape, np.inf)
    nx = np.zeros(px.shape)
    ny = np.zeros(px.shape)
    area = 0.5 * np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1])
    orient = 1.0 if area > 0 else -1.0
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        e = b - a
        L = np.hypot(*e)
        t = np.clip(((px - a[0]) * e[0] + (py - a[1]) * e[1]) / (L * L), 0.0, 1.0)
        d = np.hypot(px - (a[0] + t * e[0]), py - (a[1] + t * e[1]))
        better = d < best_d
        best_d = np.where(better, d, best_d)
        # outward normal of a counter-clockwise polygon is (e_y, -e_x)
        nx = np.where(better, orient * e[1] / L, nx)
        ny = np.where(better, -orient * e[0] / L, ny)
    return nx, ny, best_d


def lattice_kernel_sum(h_factor: float) -> float:
    """dx^2 sum_j W(|x_j|) over an infinite square lattice of spacing dx (the lattice's
    discrete kernel integral, 1 only in the continuum limit)."""
    n = int(math.ceil(2.0 * h_factor)) + 1
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    return float(cubic_norm_2d(h_factor) * cubic_shape(np.hypot(i, j) / h_factor).sum())


def _tait_density(p, rho0, c0, gamma):
    b = rho0 * c0 * c0 / gamma
    return rho0 * (1.0 + p / b) ** (1.0 / gamma)


def sound_speed(cfg) -> float:
    """c0 from the config: given, or sound_speed_factor x expected maximum speed."""
    w = cfg["materials"]["water"]
    g = math.hypot(*cfg["gravity"])
    if "expected_max_speed" in w:
        vmax = w["expected_max_speed"]
    else:
        heights = [(_polygon_of(b)[:, 1].max() - _polygon_of(b)[:, 1].min())
                   for b in cfg["blocks"] if b["material"] == "water"]
        vmax = math.sqrt(2.0 * g * max(heights)) if heights and g > 0 else None
    if "sound_speed" in w:
        c0 = w["sound_speed"]
        if "expected_max_speed" in w and c0 < w["sound_speed_factor"] * vmax:
            raise ConfigError(f"materials.water.sound_speed: c0 = {c0} m/s is below sound_speed_factor "
                              f"({w['sound_speed_factor']}) x expected_max_speed ({vmax} m/s)")
        return float(c0)
    if vmax is None:
        raise ConfigError("materials.water.sound_speed: give sound_speed or expected_max_speed "
                          "(no gravity-driven default without gravity and water blocks)")
    return float(w["sound_speed_factor"] * vmax)


def _mass_scale(cfg) -> float:
    """Summation density: masses rho dx^2 / S make the lattice sum give rho exactly."""
    if cfg["density"] == "summation":
        return lattice_kernel_sum(cfg["particles"]["h_factor"])
    return 1.0


def open_specs(cfg) -> list[dict]:
    """The engine's set-up of the scene's open boundaries (scene.open_boundaries)."""
    return open_boundary_specs(cfg, _mass_scale(cfg))


def has_soil(cfg) -> bool:
    return any(b["material"] == "soil" for b in cfg["blocks"])


def _water(cfg) -> dict:
    """The water material; in a soil scene (no water) the wall particles' density stands in."""
    if "water" in cfg["materials"]:
        return cfg["materials"]["water"]
    return dict(density=cfg["materials"]["soil"]["density"], gamma=7.0, background_pressure=0.0,
                viscosity=0.0, xsph=0.0, sound_speed=1.0, artificial_viscosity={"alpha": 0.0, "beta": 0.0})


PERMEABILITY_UNIT = {"m/s": 1.0, "cm/s": 0.01}


def permeability_m_per_s(cfg) -> float:
    """Hydraulic conductivity k [m s-1] of materials.soil.permeability {value, unit}."""
    k = cfg["materials"]["soil"]["permeability"]
    return float(k["value"]) * PERMEABILITY_UNIT[k["unit"]]


def soil_particle_density(cfg) -> float:
    """Density of the skeleton particles: rho_sat - n rho_w with water in the scene, else rho_s."""
    m = cfg["materials"]["soil"]
    if is_seepage(cfg):
        return m["density"] - m["porosity"] * cfg["materials"]["water"]["density"]
    return m["density"]


def _weight_density(cfg, block) -> float:
    """Density whose weight the skeleton carries: buoyant rho_sat - rho_w in a saturated block,
    the dry rho_sat - n rho_w in a dry block of a seepage scene, else rho_s."""
    if block["saturated"]:
        return cfg["materials"]["soil"]["density"] - cfg["materials"]["water"]["density"]
    return soil_particle_density(cfg)


def soil_initial_stress(cfg, block, poly, py) -> np.ndarray:
    """(n, 4) initial stress of a soil block: initial_stress, or geostatic
    s_yy = -rho g (H - y), s_xx = s_zz = K0 s_yy, K0 = 1 - sin(phi) unless given (rho: the
    weight density of _weight_density; in a saturated block this is the effective stress)."""
    m = cfg["materials"]["soil"]
    out = np.zeros((len(py), 4))
    if "initial_stress" in block:
        out[:] = block["initial_stress"]
    elif block["geostatic"]:
        k0 = m.get("k0", 1.0 - math.sin(math.radians(m["friction_angle"])))
        syy = -_weight_density(cfg, block) * (-cfg["gravity"][1]) * (poly[:, 1].max() - py)
        out[:, 0] = k0 * syy
        out[:, 1] = syy
        out[:, 2] = k0 * syy
    return out


def _water_level(cfg, block, poly, py):
    """Head (free-surface elevation) of the hydrostatic start pressure of a water or saturated
    block at heights py: water_level, linear between [top, bottom] values, or the default."""
    top = poly[:, 1].max()
    if "water_level" in block:
        lv = block["water_level"]
        if isinstance(lv, (int, float)):
            return np.full(py.shape, float(lv))
        bot = poly[:, 1].min()
        return lv[1] + (lv[0] - lv[1]) * (py - bot) / (top - bot)
    return np.full(py.shape, _default_level(cfg, block, poly))


def _default_level(cfg, block, poly) -> float:
    top = poly[:, 1].max()
    if block["material"] == "water":
        return top
    x0, x1 = poly[:, 0].min(), poly[:, 0].max()
    tops = [_polygon_of(w)[:, 1].max() for w in cfg["blocks"] if w["material"] == "water"
            and _polygon_of(w)[:, 0].min() < x1 and _polygon_of(w)[:, 0].max() > x0]
    return max([top] + [t for t in tops if t >= top])


def _add_water(cfg, ps: ParticleSet, block, poly, px, py, vel, c0, msum):
    w = cfg["materials"]["water"]
    dx = cfg["particles"]["spacing"]
    gy = cfg["gravity"][1]
    rho = np.full(px.shape, float(w["density"]))
    if block["hydrostatic"] and gy < 0:
        depth = np.maximum(_water_level(cfg, block, poly, py) - py, 0.0)
        rho = _tait_density(w["density"] * (-gy) * depth, w["density"], c0, w["gamma"])
    ps.add(px, py, vel[0], vel[1], rho, rho * dx * dx / msum, FLUID)


def _fill_blocks(cfg, ps: ParticleSet, c0: float):
    lo = cfg["domain"]["lo"]
    hi = cfg["domain"]["hi"]
    dx = cfg["particles"]["spacing"]
    rho0 = _water(cfg)["density"]
    msum = _mass_scale(cfg)
    owner = {}
    for bi, b in enumerate(cfg["blocks"]):
        poly = _polygon_of(b)
        ii, jj, px, py = _lattice_in(poly, lo, dx)
        if len(px) == 0:
            raise ConfigError(f"blocks[{bi}] ({b['name']}): holds no lattice point at spacing {dx} m")
        for i, j in zip(ii.tolist(), jj.tolist()):
            prev = owner.setdefault((i, j), bi)
            if prev != bi:
                raise ConfigError(f"blocks[{bi}] ({b['name']}): overlaps blocks[{prev}] "
                                  f"({cfg['blocks'][prev]['name']}) near ({lo[0] + (i + .5) * dx:.4g}, "
                                  f"{lo[1] + (j + .5) * dx:.4g}) m")
        vel = b.get("velocity", [0.0, 0.0])
        if b["material"] in ("water", "soil"):
            outside = (px < lo[0]) | (px > hi[0]) | (py < lo[1]) | (py > hi[1])
            if outside.any():
                raise ConfigError(f"blocks[{bi}] ({b['name']}): {b['material']} extends outside the domain "
                                  f"{lo}..{hi}")
        if b["material"] == "soil":
            rs = soil_particle_density(cfg)
            vx = vel[0]
            if "kinematics" in cfg:    # the driver's velocity from the start
                vx = cfg["kinematics"]["simple_shear_rate"] * py
            ps.add(px, py, vx, vel[1], rs, rs * dx * dx, SOIL, stress=soil_initial_stress(cfg, b, poly, py))
        elif b["material"] == "water":
            _add_water(cfg, ps, b, poly, px, py, vel, c0, msum)
        else:
            nx, ny, d = _edge_normals(poly, px, py)
            kind = SCREEN if b["material"] == "screen" else WALL
            ps.add(px, py, vel[0], vel[1], rho0, rho0 * dx * dx / msum, kind, nx, ny, d)
        if b["saturated"]:
            _add_water(cfg, ps, b, poly, px, py, vel, c0, msum)
    return owner


def _fill_bodies(cfg, ps: ParticleSet, owner: dict):
    """Dummy wall particles of each rigid body (body numbers 1, 2, ...); a body must not share a
    lattice point with a block or another body."""
    lo = cfg["domain"]["lo"]
    dx = cfg["particles"]["spacing"]
    rho0 = _water(cfg)["density"]
    m = rho0 * dx * dx / _mass_scale(cfg)
    taken = {ij: f"blocks[{bi}] ({cfg['blocks'][bi]['name']})" for ij, bi in owner.items()}
    for k, b in enumerate(cfg.get("bodies", [])):
        where = f"bodies[{k}] ({b['name']})"
        poly = _polygon_of(b)
        ii, jj, px, py = _lattice_in(poly, lo, dx)
        for i, j in zip(ii.tolist(), jj.tolist()):
            prev = taken.setdefault((i, j), where)
            if prev != where:
                raise ConfigError(f"{where}: overlaps {prev} near ({lo[0] + (i + .5) * dx:.4g}, "
                                  f"{lo[1] + (j + .5) * dx:.4g}) m")
        nx, ny, d = _edge_normals(poly, px, py)
        vel = b["velocity"]
        ps.add(px, py, vel[0], vel[1], rho0, m, WALL, nx, ny, d, body=k + 1)


def body_specs(cfg) -> list[dict]:
    """Name, velocity [m s-1] and contact width [m] of each rigid body, in body-number order."""
    return [dict(name=b["name"], velocity=list(b["velocity"]), width=b["hi"][0] - b["lo"][0])
            for b in cfg.get("bodies", [])]


def flow_specs(cfg) -> tuple[list[dict], list[dict]]:
    """Emitters (segment ends, velocity, density, mass, sites) and outflows (boxes) of a scene.

    An emitter's segment is centred at `position`, normal to `velocity`, with
    n = max(1, round(flux / (|v| dx))) sites: the delivered flux is n dx |v|."""
    dx = cfg["particles"]["spacing"]
    emitters = []
    for k, e in enumerate(cfg.get("emitters", [])):
        vx, vy = e["velocity"]
        speed = math.hypot(vx, vy)
        where = f"emitters[{k}] ({e['name']})"
        if not speed > 0:
            raise ConfigError(f"emitters[{k}].velocity: must be non-zero ({where})")
        if "water" not in cfg["materials"]:
            raise ConfigError(f"emitters[{k}]: emitters need materials.water ({where})")
        n = max(1, round(e["flux"] / (speed * dx)))
        tx, ty = vy / speed, -vx / speed             # along the segment, normal to v
        cx, cy = e["position"]
        half = 0.5 * n * dx
        w = _water(cfg)
        emitters.append(dict(name=e["name"], x0=cx - half * tx, y0=cy - half * ty, x1=cx + half * tx,
                             y1=cy + half * ty, vx=vx, vy=vy, rho=w["density"],
                             mass=w["density"] * dx * dx / _mass_scale(cfg), sites=n, flux=n * dx * speed,
                             start=float(e["start"])))
        lo, hi = cfg["domain"]["lo"], cfg["domain"]["hi"]
        for px, py in ((emitters[-1]["x0"], emitters[-1]["y0"]), (emitters[-1]["x1"], emitters[-1]["y1"])):
            if not (lo[0] <= px <= hi[0] and lo[1] <= py <= hi[1]):
                raise ConfigError(f"emitters[{k}].position: the inlet segment reaches ({px:g}, {py:g}), outside "
                                  f"the domain ({where})")
    # outflow boxes are checked with the config (config.py: non-empty, inside the domain)
    outflows = [dict(name=o["name"], lo=list(o["lo"]), hi=list(o["hi"]), start=float(o["start"]))
                for o in cfg.get("outflows", [])]
    return emitters, outflows


def _side_walls(cfg, ps: ParticleSet):
    lo = cfg["domain"]["lo"]
    hi = cfg["domain"]["hi"]
    dx = cfg["particles"]["spacing"]
    h = cfg["particles"]["h_factor"] * dx
    rho0 = _water(cfg)["density"]
    m = rho0 * dx * dx / _mass_scale(cfg)
    walls = cfg["walls"]
    nl = math.ceil(2.0 * h / dx - 1e-9)
    particle_wall = {s: walls[s]["type"] in ("no_slip", "repulsive") for s in SIDES}
    for side in SIDES:
        kind = walls[side]["type"]
        if kind not in ("no_slip", "repulsive"):
            continue
        vel = walls[side].get("velocity", [0.0, 0.0])
        axis = 1 if side in ("bottom", "top") else 0     # axis normal to the side
        sign = 1.0 if side in ("left", "bottom") else -1.0   # normal into the fluid
        face = (lo if sign > 0 else hi)[axis]
        other = 1 - axis
        a0, a1 = lo[other], hi[other]
        # horizontal walls own the corners next to particle side walls
        ext0 = ext1 = 0.0
        if axis == 1:
            ext0 = nl * dx if particle_wall["left"] else 0.0
            ext1 = nl * dx if particle_wall["right"] else 0.0
        if kind == "no_slip":
            t = np.arange(a0 - ext0 + 0.5 * dx, a1 + ext1, dx)
            t = t[t < a1 + ext1 - 1e-9 * dx]
            for k in range(nl):
                depth = (k + 0.5) * dx
                n = face - sign * depth
                pos = (t, np.full_like(t, n)) if axis == 1 else (np.full_like(t, n), t)
                # nearest point of the wall surface (corners: the corner point)
                sx = np.clip(pos[0], lo[0], hi[0]) if axis == 1 else np.full_like(t, face)
                sy = np.full_like(t, face) if axis == 1 else np.clip(pos[1], lo[1], hi[1])
                ddx, ddy = sx - pos[0], sy - pos[1]
                d = np.hypot(ddx, ddy)
                ps.add(pos[0], pos[1], vel[0], vel[1], rho0, m, WALL, ddx / d, ddy / d, d)
        else:
            t = np.arange(a0 - ext0 - 0.5 * dx, a1 + ext1 + 0.5 * dx + 1e-9 * dx, 0.5 * dx)
            n = face - sign * 0.5 * dx
            pos = (t, np.full_like(t, n)) if axis == 1 else (np.full_like(t, n), t)
            ps.add(pos[0], pos[1], vel[0], vel[1], rho0, m, WALL_REPULSIVE)


SIDE_CODE = {"open": SIDE_OPEN, "no_slip": SIDE_OPEN, "repulsive": SIDE_OPEN,   # particle walls: open to the engine
             "free_slip": SIDE_FREE_SLIP, "periodic": SIDE_PERIODIC}
DENSITY_CODE = {"continuity": DENSITY_CONTINUITY, "summation": DENSITY_SUMMATION}


def soil_params(cfg) -> dict:
    """Engine parameters of the soil (soil = 0 and nothing else without soil blocks)."""
    if not has_soil(cfg):
        return dict(soil=0)
    m = cfg["materials"]["soil"]
    av, ast = m["artificial_viscosity"], m["artificial_stress"]
    kin = cfg.get("kinematics")
    return dict(soil=1, soil_E=m["young_modulus"], soil_nu=m["poisson_ratio"], soil_phi=m["friction_angle"],
                soil_c=m["cohesion"], soil_psi=m["dilatancy_angle"], soil_rho=soil_particle_density(cfg),
                soil_av_alpha=av["alpha"], soil_av_beta=av["beta"],
                soil_av_length=av.get("length", 0.0), soil_as_eps=ast["epsilon"], soil_as_n=ast["n"],
                soil_drive=1 if kin else 0, soil_shear_rate=kin["simple_shear_rate"] if kin else 0.0)


def seepage_params(cfg) -> dict:
    """Engine parameters of the water-soil coupling (seepage = 0 without soil and water)."""
    if not is_seepage(cfg):
        return dict(seepage=0)
    bw = cfg["materials"]["water"].get("body_force", [0.0, 0.0])
    startup = cfg["materials"]["soil"]["permeability"].get("startup", dict(factor=1.0, end=0.0))
    return dict(seepage=1, seepage_porosity=cfg["materials"]["soil"]["porosity"],
                seepage_k=permeability_m_per_s(cfg), water_body_force=[bw[0], bw[1], 0.0],
                seepage_k_startup_factor=float(startup["factor"]), seepage_k_startup_end=float(startup["end"]))


def is_closed(cfg) -> bool:
    """No energy enters the scene: no emitters, outflows, open boundaries, bodies, moving walls, body force or
    kinematic driver (its mechanical energy can only fall; the energy-growth stop applies)."""
    if (cfg.get("emitters") or cfg.get("outflows") or cfg.get("open_boundaries") or cfg.get("bodies")
            or cfg.get("kinematics")):
        return False
    forces = [cfg.get("body_force", [0.0, 0.0])]
    forces += [m.get("body_force", [0.0, 0.0]) for m in cfg.get("materials", {}).values() if isinstance(m, dict)]
    if any(abs(v) > 0 for f in forces for v in f):
        return False
    return not any(abs(v) > 0 for w in cfg["walls"].values() for v in w.get("velocity", [0.0, 0.0]))


# The config key each engine parameter (struct sph_params, build_scene) is made from, so an
# engine error naming a parameter names the user's key.  Also the engine's own words for some
# (``soil E``, ``artificial viscosity``, ``domain axis``).
ENGINE_KEYS = {
    "dx": "particles.spacing", "h": "particles.h_factor", "reorder_every": "particles.reorder_every",
    "rho0": "materials.water.density", "c0": "materials.water.sound_speed", "gamma": "materials.water.gamma",
    "p_background": "materials.water.background_pressure", "nu": "materials.water.viscosity",
    "av_alpha": "materials.water.artificial_viscosity.alpha", "av_beta": "materials.water.artificial_viscosity.beta",
    "artificial": "materials.water.artificial_viscosity", "xsph_eps": "materials.water.xsph",
    "water_body_force": "materials.water.body_force", "gravity": "gravity", "density_mode": "density",
    "cfl": "time.cfl", "dt_fixed": "time.dt", "soil_substeps": "time.soil_substeps",
    "domain_lo": "domain.lo", "domain_hi": "domain.hi", "domain": "domain", "side_lo": "walls", "side_hi": "walls",
    "axis": "walls", "repulsive_d": "repulsive.strength", "repulsive_r0": "repulsive.r0",
    "repulsive_n1": "repulsive.exponents", "repulsive_n2": "repulsive.exponents",
    "wall_beta_max": "no_slip_walls.beta_max", "max_density_error": "stop.max_density_error",
    "max_energy_gain": "stop.max_energy_gain", "n_bodies": "bodies", "n_emitters": "emitters",
    "n_outflows": "outflows", "n_open_boundaries": "open_boundaries",
    "soil_E": "materials.soil.young_modulus", "soil_nu": "materials.soil.poisson_ratio",
    "soil_phi": "materials.soil.friction_angle", "soil_c": "materials.soil.cohesion",
    "soil_psi": "materials.soil.dilatancy_angle", "soil_rho": "materials.soil.density",
    "soil_artificial": "materials.soil.artificial_viscosity",
    "soil_av_alpha": "materials.soil.artificial_viscosity.alpha",
    "soil_av_beta": "materials.soil.artificial_viscosity.beta",
    "soil_av_length": "materials.soil.artificial_viscosity.length",
    "soil_as_eps": "materials.soil.artificial_stress.epsilon", "soil_as_n": "materials.soil.artificial_stress.n",
    "soil_drive": "kinematics", "soil_shear_rate": "kinematics.simple_shear_rate",
    "seepage_porosity": "materials.soil.porosity", "seepage_k": "materials.soil.permeability.value",
    "seepage_k_startup_factor": "materials.soil.permeability.startup.factor",
    "seepage_k_startup_end": "materials.soil.permeability.startup.end",
}
_ENGINE_WORD = re.compile(r"^sph_\w+: (soil )?(\w+)")


def engine_key(message: str) -> str | None:
    """The config key behind an engine error such as ``sph_configure: nu = -nan must be
    finite`` (materials.water.viscosity), from ENGINE_KEYS; None if it names no parameter."""
    m = _ENGINE_WORD.match(message)
    if not m:
        return None
    word = ("soil_" if m.group(1) else "") + m.group(2)
    return ENGINE_KEYS.get(word)


def _jitter(cfg, arr: dict) -> None:
    """particles.jitter: every water and soil particle moved from its lattice site by up to
    amplitude dx in x and in y (uniform, numpy's PCG64 from seed, drawn in particle order); the
    wall particles stay, so the geometry is the same in every realization.  At most dx / 4, a
    particle stays inside its block (its site is dx / 2 inside)."""
    j = cfg["particles"].get("jitter")
    if not j or j["amplitude"] == 0:
        return
    moving = (arr["type"] == FLUID) | (arr["type"] == SOIL)
    off = np.random.default_rng(j["seed"]).uniform(-1.0, 1.0, size=(int(moving.sum()), 2))
    a = j["amplitude"] * cfg["particles"]["spacing"]
    arr["x"][moving] += a * off[:, 0]
    arr["y"][moving] += a * off[:, 1]


def build_scene(cfg) -> tuple[dict, dict]:
    """Engine parameters and particle arrays of a resolved config."""
    dx = cfg["particles"]["spacing"]
    if cfg["time"]["soil_substeps"] > 1 and cfg.get("bodies"):
        raise ConfigError(f"time.soil_substeps: {cfg['time']['soil_substeps']} substeps with rigid bodies are not "
                          "implemented (the substeps do not move the bodies' wall particles)")
    if cfg["time"]["soil_substeps"] > 1 and not is_seepage(cfg):
        raise ConfigError(f"time.soil_substeps: {cfg['time']['soil_substeps']} substeps need a scene with water "
                          "and soil (seepage); a scene of one phase has one time-step limit")
    w = _water(cfg)
    c0 = sound_speed(cfg) if has_water(cfg) else 1.0   # no water: the sound limit is not used
    ps = ParticleSet()
    owner = _fill_blocks(cfg, ps, c0)
    _fill_bodies(cfg, ps, owner)
    _side_walls(cfg, ps)
    arr = ps.arrays()
    if not np.any((arr["type"] == FLUID) | (arr["type"] == SOIL)):
        raise ConfigError("blocks: the scene has no water or soil block")
    _jitter(cfg, arr)
    g = list(cfg["gravity"])
    bf = cfg.get("body_force", [0.0, 0.0])
    # optional sections the config may lack: their schema defaults (config.section)
    av = (w["artificial_viscosity"] if "artificial_viscosity" in w
          else schema_defaults("materials.water.artificial_viscosity"))
    rep, stop = section(cfg, "repulsive"), section(cfg, "stop")
    walls = cfg["walls"]
    params = dict(
        dim=2, dx=dx, h=cfg["particles"]["h_factor"] * dx, rho0=w["density"], c0=c0, gamma=w["gamma"],
        p_background=w["background_pressure"], nu=w["viscosity"], av_alpha=av["alpha"], av_beta=av["beta"],
        xsph_eps=w["xsph"], gravity=[g[0] + bf[0], g[1] + bf[1], 0.0],
        density_mode=DENSITY_CODE[cfg["density"]], cfl=cfg["time"]["cfl"], dt_fixed=cfg["time"].get("dt", 0.0),
        soil_substeps=cfg["time"]["soil_substeps"],
        domain_lo=list(cfg["domain"]["lo"]) + [0.0], domain_hi=list(cfg["domain"]["hi"]) + [1.0],
        side_lo=[SIDE_CODE[walls["left"]["type"]], SIDE_CODE[walls["bottom"]["type"]], 0],
        side_hi=[SIDE_CODE[walls["right"]["type"]], SIDE_CODE[walls["top"]["type"]], 0],
        repulsive_d=rep.get("strength", 0.0), repulsive_r0=rep.get("r0", 0.0),   # 0: the engine's (0.025 c0^2, dx)
        repulsive_n1=rep["exponents"][0], repulsive_n2=rep["exponents"][1],
        wall_beta_max=section(cfg, "no_slip_walls")["beta_max"],
        max_density_error=stop["max_density_error"],
        max_energy_gain=stop["max_energy_gain"] if is_closed(cfg) else 0.0,
        reorder_every=cfg["particles"]["reorder_every"],
        n_bodies=len(cfg.get("bodies", [])),
        n_emitters=len(cfg.get("emitters", [])),
        n_outflows=len(cfg.get("outflows", [])),
        n_open_boundaries=len(cfg.get("open_boundaries", [])),
        **soil_params(cfg),
        **seepage_params(cfg),
    )
    return params, arr
