"""Open boundaries of a scene (config key ``open_boundaries``; the engine's open_boundary.c): a
hydrostatic buffer band behind a vertical interface that holds a water level.

Each entry becomes the engine's set-up: the interface x = ``position`` and the floor y =
``bottom`` on lattice lines (domain.lo + i dx, so the band's columns and rows continue the
scene's lattice), the normal into the domain (+x or -x), the band's thickness in kernel
supports 2h rounded up to whole spacings, the level z_s [m] as a constant or a table z(t)
(linear in t, constant beyond its ends), and the buffer's velocity: ``zero`` (a pressure
boundary that holds a level no water passes), ``extrapolated`` (the normal velocity of the
water in front of the interface, so water passes both ways) or ``outflow`` (that velocity where
it points out of the domain: an outlet).  New buffer particles get the mass
rho dx^2 / S of the scene's water at their density.  The engine fills the band to the level
where the blocks leave it empty.
"""
from __future__ import annotations

import math

from ..errors import ConfigError

VELOCITY_CODE = {"zero": 0, "extrapolated": 1, "outflow": 2}


def _on_lattice(value: float, origin: float, dx: float) -> bool:
    q = (value - origin) / dx
    return abs(q - round(q)) < 1e-6


def _level_table(ob: dict, key: str, bottom: float, top: float) -> tuple[list, list]:
    lv = ob["level"]
    t, z = ([0.0], [float(lv)]) if isinstance(lv, (int, float)) else (list(map(float, lv["t"])), list(map(float, lv["z"])))
    if len(t) != len(z):
        raise ConfigError(f"{key}.level: t has {len(t)} points and z {len(z)}; they must pair up")
    if any(b <= a for a, b in zip(t, t[1:])):
        raise ConfigError(f"{key}.level.t: times must increase, got {t}")
    for zj in z:
        if not bottom < zj <= top:
            raise ConfigError(f"{key}.level: {zj:g} m must lie above the band's bottom {bottom:g} m and at or "
                              f"below the domain's top {top:g} m")
    return t, z


def open_boundary_specs(cfg: dict, mass_scale: float) -> list[dict]:
    """The engine's set-up of every open boundary of a resolved scene config, each checked
    against the domain and the lattice (a ConfigError names the key)."""
    specs = []
    dx = cfg["particles"]["spacing"]
    h = cfg["particles"]["h_factor"] * dx
    lo, hi = cfg["domain"]["lo"], cfg["domain"]["hi"]
    normals = {}
    for k, ob in enumerate(cfg.get("open_boundaries", [])):
        key = f"open_boundaries[{k}]"
        if "water" not in cfg["materials"]:
            raise ConfigError(f"{key}: open boundaries hold water levels; the scene needs materials.water")
        nx = float(ob["normal"][0])
        if nx in normals:
            raise ConfigError(f"{key}.normal: open_boundaries[{normals[nx]}] already faces {ob['normal']}; at most "
                              "one band per side")
        normals[nx] = k
        columns = math.ceil(ob["thickness"] * 2.0 * h / dx - 1e-9)
        thickness = columns * dx
        position, bottom = float(ob["position"]), float(ob["bottom"])
        if not _on_lattice(position, lo[0], dx):
            raise ConfigError(f"{key}.position: {position:g} m is not on a lattice line domain.lo[0] + i dx "
                              f"(dx = {dx:g} m)")
        if not _on_lattice(bottom, lo[1], dx):
            raise ConfigError(f"{key}.bottom: {bottom:g} m is not on a lattice line domain.lo[1] + j dx (dx = {dx:g} m)")
        outer = position - nx * thickness
        if min(outer, position) < lo[0] - 1e-9 * dx or max(outer, position) > hi[0] + 1e-9 * dx:
            raise ConfigError(f"{key}: the band x in [{min(outer, position):g}, {max(outer, position):g}] m "
                              f"({columns} columns of {dx:g} m) leaves the domain {lo[0]:g}..{hi[0]:g} m")
        if not lo[1] <= bottom < hi[1]:
            raise ConfigError(f"{key}.bottom: {bottom:g} m lies outside the domain {lo[1]:g}..{hi[1]:g} m")
        t, z = _level_table(ob, key, bottom, hi[1])
        specs.append(dict(name=ob["name"], position=position, nx=nx, thickness=thickness, columns=columns,
                          bottom=bottom, velocity=VELOCITY_CODE[ob["velocity"]], mass_per_rho=dx * dx / mass_scale,
                          t=t, z=z))
    if len(normals) == 2:
        left, right = (cfg["open_boundaries"][normals[v]]["position"] for v in (1.0, -1.0))
        if left >= right:
            raise ConfigError(f"open_boundaries[{normals[-1.0]}].position: the band facing -x ({right:g} m) must lie "
                              f"beyond the one facing +x ({left:g} m), the domain between them")
    return specs
