"""Geometry of the caisson-breakwater scour scene (1/200 scale), every dimension a parameter.

The study's mound drawing is not available; the documented default of the scour issue is used:
a trapezoidal sand mound ``mound_height`` = 0.13 m high with slopes 1 : ``slope`` (1.5), whose
crest holds, from the seaside (left, small x) to the landside (right), a ``berm`` = 0.05 m
seaside berm, the caisson (``caisson_width`` 0.10 m x ``caisson_height`` 0.125 m, rigid and
impermeable, resting on the crest) and a ``shoulder`` = 0.06 m landside shoulder ending at the
shoulder edge.  The mound's seaside toe is at x = ``x_toe``; the floor is y = 0.

Every parameter and its default is in the scour-case schema (schemas/scour_case.schema.yaml,
the ``breakwater`` section); the scene of a case is built by :func:`scour_scene` from its geometry
(:func:`scour_solids`: mound, layer, caisson, sheet pile), its water (:func:`scour_water`: the
two reservoirs, the jet, the feed and the weirs) and its instruments (:func:`scour_instruments`:
probes and level gauges).

Countermeasures: ``widen_raise`` adds a soil layer ``layer_thickness`` (0.01 m) thick on the
landside surface: the shoulder is raised by it, and its face runs at 1 : ``slope`` down to the
floor, parallel to the landside slope and 1.5 cm landward of it, so the mound is widened by
``slope`` x ``layer_thickness`` at every height.  ``layer_widen`` (default 0) extends the raised
shoulder's top beyond the old edge.  The study gives only the layer's 1.0 cm, so the default
adds no width of its own.  The scour depends on that choice: the overtopping jet (q = 0.015 m2/s
leaving the caisson at the critical velocity v_c = (g q)^(1/3) = 0.53 m/s, z_f = 0.135 m above
the shoulder) reaches the shoulder level x_j = v_c sqrt(2 z_f / g) = 0.088 m from the caisson,
2.8 cm beyond the 6 cm shoulder, and a widening that brings the new edge toward that point puts
the jet on the layer, which it dents.  A widening of 7 cm reaches the jet's landing point plus
the whirlpool scale R = g^(-1/4) q^(1/2) z_f^(1/4) = 0.042 m of the scour issue; docs/scour-cases.md
("Widening sensitivity") compares the scour over the range of widenings.
``widen_raise_sheetpile`` adds a rigid impermeable sheet pile ``pile_thickness`` (0.012 m)
thick below the caisson's landside edge, its landside face flush with that edge, reaching
``pile_depth`` (default half the mound height) below the crest.

Probes (default of the issue): CH2 under the landside shoulder at mid-depth of the mound (x at
the middle of the shoulder), CH1 ``probe_dx`` (0.05 m) seaward of CH2, CH3 ``probe_dy``
(0.03 m) above CH2, CH4 under the seaside berm at the same depth as CH2.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, asdict, field
from typing import Mapping, NamedTuple

import numpy as np

from ..constants import G
from ..errors import ConfigError
from .config import (check_finite, fill_defaults, package_schema, register_scene_builder, schema_errors,
                     validate)


def scour_case_schema() -> dict:
    """The JSON Schema of a scour case's ``scour:`` section (schemas/scour_case.schema.yaml)."""
    return package_schema("scour_case")


def scour_defaults() -> dict:
    """Every key of a scour case at its default (the schema's), as a new dict; ``breakwater``
    without x_toe and pile_depth, whose defaults depend on other keys; sea_length and
    land_length those of the default reservoirs (_fill_reservoir_lengths)."""
    return _fill_reservoir_lengths(fill_defaults(scour_case_schema(), {}))


def _fill_reservoir_lengths(spec: dict) -> dict:
    """sea_length and land_length, where not given, at the schema's default for the case's
    reservoirs (``default_by_reservoirs``: the particle reservoirs need room for the feed and the
    weirs, the open boundaries only their band and some clear water)."""
    props = scour_case_schema()["properties"]
    for key in ("sea_length", "land_length"):
        spec.setdefault(key, props[key]["default_by_reservoirs"][spec["reservoirs"]])
    return spec


def _breakwater_schema() -> dict:
    return scour_case_schema()["properties"]["breakwater"]


def _default(key: str):
    return _breakwater_schema()["properties"][key].get("default")


COUNTERMEASURES = tuple(_breakwater_schema()["properties"]["countermeasure"]["enum"])


@dataclass
class Breakwater:
    """The geometry; the defaults and bounds of its parameters are the scour-case schema's
    (``breakwater`` section, units there).  ``x_toe`` None: the scour scene's default at the
    default spacing (sea_length on the lattice); ``pile_depth`` None: half the mound height."""
    mound_height: float = _default("mound_height")
    slope: float = _default("slope")
    berm: float = _default("berm")
    caisson_width: float = _default("caisson_width")
    caisson_height: float = _default("caisson_height")
    shoulder: float = _default("shoulder")
    x_toe: float | None = None
    countermeasure: str = _default("countermeasure")
    layer_thickness: float = _default("layer_thickness")
    layer_widen: float = _default("layer_widen")     # (module docstring: the result depends on it)
    pile_thickness: float = _default("pile_thickness")
    pile_depth: float | None = None
    probe_dx: float = _default("probe_dx")
    probe_dy: float = _default("probe_dy")
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        given = {k: v for k, v in self.as_dict().items() if v is not None}
        errors = schema_errors(_breakwater_schema(), given, ["breakwater"])
        if errors:
            raise ConfigError("; ".join(errors[:5]))
        check_finite(given, ["breakwater"])
        if self.x_toe is None:
            d = scour_defaults()
            self.x_toe = _lattice(d["sea_length"], d["spacing"])
        if self.pile_depth is None:
            self.pile_depth = 0.5 * self.mound_height
        if not self.pile_depth <= self.mound_height:
            raise ConfigError(f"breakwater.pile_depth: must lie in (0, mound_height = {self.mound_height}], "
                              f"got {self.pile_depth!r}")
        if self.probe_dy >= 0.5 * self.mound_height:
            raise ConfigError(f"breakwater.probe_dy: CH3 ({self.probe_dy} m above mid-depth) would leave the mound")

    # -- key positions -----------------------------------------------------------------
    @property
    def crest_lo(self) -> float:
        return self.x_toe + self.slope * self.mound_height

    @property
    def x_caisson_sea(self) -> float:
        return self.crest_lo + self.berm

    @property
    def x_caisson_land(self) -> float:
        return self.x_caisson_sea + self.caisson_width

    @property
    def x_edge(self) -> float:
        """The landside shoulder edge (end of the crest)."""
        return self.x_caisson_land + self.shoulder

    @property
    def x_toe_land(self) -> float:
        return self.x_edge + self.slope * self.mound_height

    # -- polygons (counter-clockwise vertices) -------------------------------------------
    def mound(self) -> np.ndarray:
        H = self.mound_height
        return np.array([[self.x_toe, 0.0], [self.x_toe_land, 0.0], [self.x_edge, H], [self.crest_lo, H]])

    def caisson(self) -> np.ndarray:
        H, x0, x1 = self.mound_height, self.x_caisson_sea, self.x_caisson_land
        return np.array([[x0, H], [x1, H], [x1, H + self.caisson_height], [x0, H + self.caisson_height]])

    def layer(self) -> np.ndarray | None:
        """The widen-and-raise soil layer, or None: ``layer_thickness`` on the shoulder from the
        caisson to the new edge ``layer_widen`` beyond the old one (at the old edge by default),
        and a face at 1 : slope parallel to the landside slope down to the floor (so the slope
        is covered too, and the mound is wider by slope x layer_thickness + layer_widen)."""
        if self.countermeasure == "none":
            return None
        H, t, s = self.mound_height, self.layer_thickness, self.slope
        x_top = self.x_edge_effective
        x_floor = x_top + s * (H + t)
        return _ccw(np.array([[self.x_caisson_land, H], [self.x_edge, H], [self.x_toe_land, 0.0],
                              [x_floor, 0.0], [x_top, H + t], [self.x_caisson_land, H + t]]))

    @property
    def x_edge_effective(self) -> float:
        """The shoulder edge the scour width is measured from (moved by a widening layer)."""
        return self.x_edge + (self.layer_widen if self.countermeasure != "none" else 0.0)

    def sheet_pile(self) -> np.ndarray | None:
        if self.countermeasure != "widen_raise_sheetpile":
            return None
        H, x1 = self.mound_height, self.x_caisson_land
        x0, y0 = x1 - self.pile_thickness, H - self.pile_depth
        return np.array([[x0, y0], [x1, y0], [x1, H], [x0, H]])

    def probes(self) -> dict[str, tuple[float, float]]:
        y2 = 0.5 * self.mound_height
        x2 = self.x_caisson_land + 0.5 * self.shoulder
        x4 = self.crest_lo + 0.5 * self.berm
        return {"CH1": (x2 - self.probe_dx, y2), "CH2": (x2, y2), "CH3": (x2, y2 + self.probe_dy),
                "CH4": (x4, y2)}

    def shoulder_level(self) -> float:
        """The initial shoulder level z0 of the scour measurements (without the layer)."""
        return self.mound_height

    def as_dict(self) -> dict:
        d = asdict(self)
        d.pop("extra")
        return d


def _ccw(v: np.ndarray) -> np.ndarray:
    return v if polygon_area(v) > 0 else v[::-1].copy()


def polygon_area(v: np.ndarray) -> float:
    """Shoelace area of a polygon (positive when counter-clockwise) [m2]."""
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def draw(bw: Breakwater, path, water_levels: tuple[float, float] | None = None):
    """Figure of the geometry (mound, caisson, countermeasures, probes, water levels) to ``path``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fig, ax = plt.subplots(figsize=(9, 3.2))
    ax.add_patch(Polygon(bw.mound(), closed=True, fc="#d9c38f", ec="k", lw=0.8, label="mound (sand)"))
    if bw.layer() is not None:
        ax.add_patch(Polygon(bw.layer(), closed=True, fc="#b8945a", ec="k", lw=0.8, label="raised shoulder layer"))
    ax.add_patch(Polygon(bw.caisson(), closed=True, fc="0.6", ec="k", lw=0.8, label="caisson"))
    if bw.sheet_pile() is not None:
        ax.add_patch(Polygon(bw.sheet_pile(), closed=True, fc="k", ec="k", lw=0.8, label="sheet pile"))
    for name, (x, y) in bw.probes().items():
        ax.plot(x, y, "o", ms=4, color="tab:red")
        ax.annotate(name, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=8)
    if water_levels:
        sea, land = water_levels
        ax.plot([0, bw.x_caisson_sea], [sea, sea], color="tab:blue", lw=1, label="water levels")
        ax.plot([bw.x_caisson_land, bw.x_toe_land + 0.2], [land, land], color="tab:blue", lw=1)
    ax.set_xlim(bw.x_toe - 0.1, bw.x_toe_land + 0.1)
    ax.set_ylim(0, bw.mound_height + bw.caisson_height + 0.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"breakwater geometry, countermeasure: {bw.countermeasure}")
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


# -- the scour scene ---------------------------------------------------------------------
class Levels(NamedTuple):
    """The two still-water levels of a scour case [m]: as the lattice holds them (the block
    surfaces and the weirs' crests, on the lattice line at or below the nominal level) and nominal."""
    sea: float
    land: float
    sea_nominal: float
    land_nominal: float


class Box(NamedTuple):
    """The scene's domain [0, x_end] x [0, top] [m] and its spacing dx [m]."""
    x_end: float
    top: float
    dx: float


def _lattice(v: float, dx: float) -> float:
    """v rounded to the lattice lines k dx."""
    return round(v / dx) * dx


def _lattice_floor(v: float, dx: float) -> float:
    """The lattice line k dx at or below v (v itself when it lies on one)."""
    k = math.floor(v / dx + 1e-9)
    return v if abs(v - k * dx) <= 1e-9 * dx else k * dx


def resolve_scour_case(case: Mapping) -> dict:
    """A scour case's ``scour:`` section validated against its schema (ConfigError naming
    ``scour.<key>``), with the schema's defaults filled in and the start-up permeability of the
    soil set: ``soil`` is the default soil with the given soil's keys over it, and, with
    startup_factor != 1, its permeability gets ``startup`` {factor, end}, the end cut to
    seepage_time unless startup_end was given (a given end beyond seepage_time is refused)."""
    schema = scour_case_schema()
    validate(schema, dict(case), ["scour"])
    check_finite(dict(case), ["scour"])
    spec = _fill_reservoir_lengths(fill_defaults(schema, copy.deepcopy(dict(case))))
    soil = {**copy.deepcopy(schema["properties"]["soil"]["default"]), **spec["soil"]}
    if float(spec["startup_factor"]) != 1.0:
        # the raised start-up permeability ends by the overtopping: the default end is cut to a
        # shorter seepage_time, an end given beyond it is refused
        end = float(spec["startup_end"])
        if end > float(spec["seepage_time"]):
            if "startup_end" in case:
                raise ConfigError(f"scour.startup_end: the raised start-up permeability must end by the overtopping "
                                  f"(seepage_time = {spec['seepage_time']} s), got {end} s")
            end = float(spec["seepage_time"])
        soil["permeability"] = dict(soil["permeability"], startup=dict(factor=float(spec["startup_factor"]), end=end))
    spec["soil"] = soil
    return spec


def scour_breakwater(spec: Mapping) -> Breakwater:
    """The Breakwater of a resolved case (x_toe by default sea_length on the lattice)."""
    bwp = dict(spec["breakwater"])
    bwp.setdefault("x_toe", _lattice(spec["sea_length"], float(spec["spacing"])))
    try:
        return Breakwater(**bwp)
    except ConfigError as e:
        raise ConfigError(f"scour.{e}") from None


def scour_levels(spec: Mapping, bw: Breakwater) -> Levels:
    """The seaside level land_level + head and the landside level land_level, nominal and as the
    lattice holds them.  A block filled up to a level has its surface (top row + dx/2) on the
    lattice line at or below it, and the weirs' crests sit there too, so the held levels are
    the start levels (at dx = 0.01 m 0.175 and 0.225 m become 0.17 and 0.22 m; crests at the
    nominal levels would let each level rise from its start toward its crest)."""
    dx = float(spec["spacing"])
    H = bw.mound_height
    sea, land = spec["land_level"] + spec["head"], spec["land_level"]
    if not H < land <= sea < H + bw.caisson_height:
        key = "land_level" if not H < land or not land < H + bw.caisson_height else "head"
        raise ConfigError(f"scour.{key}: the levels must satisfy mound_height < land_level <= seaside level "
                          f"(land_level + head) < caisson top ({H} < {land} <= {sea} < {H + bw.caisson_height})")
    held_sea, held_land = _lattice_floor(sea, dx), _lattice_floor(land, dx)
    if not H < held_land:
        raise ConfigError(f"scour.land_level: at spacing {dx} m the landside level {land} m lies on the lattice "
                          f"line {held_land} m, not above the mound ({H} m)")
    return Levels(sea=held_sea, land=held_land, sea_nominal=sea, land_nominal=land)


def scour_box(spec: Mapping, bw: Breakwater) -> Box:
    """The domain: land_length beyond the landside toe, 6 cm above the caisson top, on the lattice."""
    dx = float(spec["spacing"])
    return Box(x_end=_lattice(bw.x_toe_land + spec["land_length"], dx),
               top=_lattice(bw.mound_height + bw.caisson_height + 0.06, dx), dx=dx)


def scour_solids(bw: Breakwater, lv: Levels) -> list[dict]:
    """The blocks of soil and walls: the mound (the sheet pile cut out of it) and the
    widen-and-raise layer, saturated soil with geostatic effective stress below the landside
    level; the caisson and the sheet pile, rigid wall blocks."""
    H = bw.mound_height
    mound = bw.mound()
    if bw.sheet_pile() is not None:  # the pile is cut out of the mound (blocks must not overlap)
        p = bw.sheet_pile()
        x0, y0, x1 = p[0, 0], p[0, 1], p[1, 0]
        mound = np.array([[bw.x_toe, 0.0], [bw.x_toe_land, 0.0], [bw.x_edge, H], [x1, H], [x1, y0], [x0, y0],
                          [x0, H], [bw.crest_lo, H]])
    blocks = [dict(name="mound", material="soil", shape="polygon", vertices=mound.tolist(), saturated=True,
                   geostatic=True, water_level=lv.land)]
    if bw.layer() is not None:
        blocks.append(dict(name="layer", material="soil", shape="polygon", vertices=bw.layer().tolist(),
                           saturated=True, geostatic=True, water_level=lv.land))
    blocks.append(dict(name="caisson", material="wall", shape="polygon", vertices=bw.caisson().tolist()))
    if bw.sheet_pile() is not None:
        blocks.append(dict(name="sheet_pile", material="wall", shape="polygon", vertices=bw.sheet_pile().tolist()))
    return blocks


def scour_water(spec: Mapping, bw: Breakwater, lv: Levels, box: Box) -> tuple[list, list, list, list]:
    """(water blocks, emitters, outflows, open boundaries) of a case.

    With ``reservoirs: open`` the seaside water over the seaside slope and berm and the landside
    water over the shoulder and the landside slope reach the domain's ends, where an open boundary
    (a hydrostatic buffer band one kernel support thick, scene.open_boundaries) holds each level
    on its lattice line: the seaside band's buffer velocity extrapolated (the seepage enters
    through it), the landside band's an outlet's (the overtopping leaves through it, and the
    waves the jet raises in the basin do not draw water back in).  With ``reservoirs: particles`` the seaside reservoir over the
    seaside slope and berm up to the caisson is fed by an emitter
    near the far end and spills over a weir outflow whose crest is the seaside level; the
    landside basin over the shoulder (or the layer) and the landside slope spills over a weir
    outflow at the far end whose crest is the landside level (each level sits above its crest
    by the small overfall head of what it passes).  The overtopping jet is an emitter just
    landward of the caisson's landside face, its outlet fall_height above the shoulder,
    horizontal at the critical velocity of q over a crest, v_c = (g q)^(1/3); it starts after
    seepage_time (overflow_flux = 0: no jet)."""
    H, dx, x_end, top = bw.mound_height, box.dx, box.x_end, box.top
    sea, land = lv.sea, lv.land
    open_ends = spec["reservoirs"] == "open"
    if open_ends:
        _check_bands_fit(spec, bw, box)
    else:
        _check_weir_fits(spec, bw, dx)
    blocks = [dict(name="sea", material="water", shape="polygon", hydrostatic=True,
                   vertices=[[0.0, 0.0], [bw.x_toe, 0.0], [bw.crest_lo, H], [bw.x_caisson_sea, H],
                             [bw.x_caisson_sea, sea], [0.0, sea]])]
    if bw.layer() is None:
        land_poly = [[bw.x_caisson_land, H], [bw.x_edge, H], [bw.x_toe_land, 0.0], [x_end, 0.0], [x_end, land],
                     [bw.x_caisson_land, land]]
    else:
        t = bw.layer_thickness
        x_top = bw.x_edge_effective
        x_floor = x_top + bw.slope * (H + t)
        land_poly = [[bw.x_caisson_land, H + t], [x_top, H + t], [x_floor, 0.0], [x_end, 0.0], [x_end, land],
                     [bw.x_caisson_land, land]]
    blocks.append(dict(name="land", material="water", shape="polygon", hydrostatic=True, vertices=land_poly))
    q = float(spec["overflow_flux"])
    emitters = []  # the jet first, then the reservoir feed
    if q > 0:  # q = 0: the same phases without the jet (the mound under seepage alone)
        v_c = (G * q) ** (1.0 / 3.0)                   # critical velocity over a crest
        n_sites = max(1, round(q / (v_c * dx)))
        jet_y = H + bw.caisson_height + 0.5 * n_sites * dx
        if abs((jet_y - H) - spec["fall_height"]) > 2 * dx + 0.5 * n_sites * dx:
            raise ConfigError(f"scour.fall_height: {spec['fall_height']} m does not fit the caisson top "
                              f"({H + bw.caisson_height - H} m above the shoulder)")
        emitters.append(dict(name="overflow", position=[bw.x_caisson_land + dx, jet_y], velocity=[v_c, 0.0],
                             flux=q, start=float(spec["seepage_time"])))
    if open_ends:
        return blocks, emitters, [], _open_ends(spec, lv, box)
    emitters.append(dict(name="sea_feed", position=[2 * dx, sea + 0.03], velocity=[0.0, -0.3],
                         flux=float(spec["reservoir_feed"])))
    # the landside outflow box passes the overflow q with the level about 0.75 y_c above its
    # crest, y_c = (q^2/g)^(1/3) the critical depth (a calibration at dx = 0.01 m;
    # tests/validation/test_scour_trends.py checks that the landside level stays within dx of
    # its start over the whole run): a second box with its crest 0.75 y_c lower takes over when
    # the overtopping starts, so the landside level stays near land_level in both phases (that
    # crest is set from the nominal land_level, the level the calibration used)
    y_c = 0.75 * (q * q / G) ** (1.0 / 3.0)
    outflows = [
        dict(name="sea_weir", lo=[6 * dx, sea], hi=[bw.x_toe - 2 * dx, top]),
        dict(name="land_weir", lo=[x_end - 6 * dx, land], hi=[x_end, top]),
    ]
    if q > 0:
        outflows.append(dict(name="land_weir_overflow", lo=[x_end - 6 * dx, lv.land_nominal - y_c], hi=[x_end, top],
                             start=float(spec["seepage_time"])))
    return blocks, emitters, outflows, []


def _band(spec: Mapping, dx: float) -> float:
    """Width of an open boundary's band: ceil(2h / dx) columns, one kernel support."""
    return math.ceil(2.0 * float(spec["h_factor"]) - 1e-9) * dx


def _open_ends(spec: Mapping, lv: Levels, box: Box) -> list:
    """The open boundaries of ``reservoirs: open``: a band (_band) at each end of the domain,
    above its floor, holding the seaside level (extrapolated velocity) and the landside level
    (an outlet)."""
    band = _band(spec, box.dx)
    return [dict(name="sea", position=band, normal=[1, 0], bottom=0.0, level=lv.sea, velocity="extrapolated"),
            dict(name="land", position=box.x_end - band, normal=[-1, 0], bottom=0.0, level=lv.land,
                 velocity="outflow")]


def _check_bands_fit(spec: Mapping, bw: Breakwater, box: Box) -> None:
    """With open boundaries the water between each band and the mound's toe must be at least one
    kernel support (2h) long, so that no soil particle is within reach of a buffer particle."""
    dx = box.dx
    band, support = _band(spec, dx), 2.0 * float(spec["h_factor"]) * dx
    sides = [("sea_length" if "x_toe" not in spec["breakwater"] else "breakwater.x_toe", bw.x_toe - band),
             ("land_length", box.x_end - band - bw.x_toe_land)]
    for key, clear in sides:
        if clear < support - 1e-9:
            raise ConfigError(f"scour.{key}: with reservoirs = open the water between the open boundary's band "
                              f"({band:g} m at spacing {dx:g} m) and the mound's toe is {clear:.3g} m long, less than "
                              f"a kernel support 2h = {support:.3g} m: lengthen it to at least {band + support:.3g} m "
                              f"or use a finer spacing")


def _check_weir_fits(spec: Mapping, bw: Breakwater, dx: float) -> None:
    """The seaside weir box spans the reservoir floor from 6 dx past the feed at the left wall
    to 2 dx before the mound's toe (so the feed and the slope stay clear of it): the spacing
    must leave it a length, x_toe > 8 dx, else the scene would have an empty outflow box."""
    if bw.x_toe - 2 * dx > 6 * dx:
        return
    key = "spacing" if "x_toe" not in spec["breakwater"] else "breakwater.x_toe"
    raise ConfigError(f"scour.{key}: spacing {dx:g} m is too coarse for the seaside weir: its outflow box runs "
                      f"from 6 dx to 2 dx before the mound's toe (x_toe = {bw.x_toe:g} m here), so the scene "
                      f"needs x_toe > 8 dx: a spacing below about sea_length / 8 = {spec['sea_length'] / 8:.3g} m")


def scour_instruments(spec: Mapping, bw: Breakwater, lv: Levels, box: Box) -> tuple[list, list]:
    """(probes, gauges): probes CH1-CH4 as Breakwater.probes; level gauges ``sea`` and ``land``
    of the two held levels (their difference is the head difference h), in the middle of the
    seaside water before the toe and of the landside water beyond the toe, clear of the feed and
    the weirs' reach or of the open boundaries' bands."""
    dx = box.dx
    probes = [dict(name=k, at=list(v)) for k, v in bw.probes().items()]
    g_lo, g_hi = lv.land - 0.05, box.top - dx
    # between the seaside band (or the feed) and the toe; between the toe and the band (or the weir)
    sea_from, land_to = (_band(spec, dx), box.x_end - _band(spec, dx)) if spec["reservoirs"] == "open" \
        else (0.0, box.x_end - 6 * dx)
    gauges = [dict(name="sea", x=_lattice(0.5 * (sea_from + bw.x_toe), dx) + 0.5 * dx, y=[g_lo, g_hi]),
              dict(name="land", x=_lattice(0.5 * (bw.x_toe_land + land_to), dx) + 0.5 * dx, y=[g_lo, g_hi])]
    return probes, gauges


def scour_scene(case: Mapping) -> dict:
    """Scene config (scene.schema.yaml) of a scour case: ``case`` is the ``scour:`` section
    (schemas/scour_case.schema.yaml: the run settings and ``breakwater``, the Breakwater
    parameters; any may be given, the others take the schema's defaults).

    The blocks are the solids (scour_solids) then the water (scour_water); emitters and
    outflows from scour_water, probes and gauges from scour_instruments; ``metadata.scour``
    records the case for the measurement (scour.scour_dataset).  A bad case raises ConfigError
    naming ``scour.<key>``."""
    spec = resolve_scour_case(case)
    dx = float(spec["spacing"])
    bw = scour_breakwater(spec)
    lv = scour_levels(spec, bw)
    box = scour_box(spec, bw)
    water, emitters, outflows, open_ends = scour_water(spec, bw, lv, box)
    probes, gauges = scour_instruments(spec, bw, lv, box)
    surface_land = bw.layer()
    name = spec["name"]
    metadata = dict(scour=dict(
        case=name, head=float(spec["head"]), spacing=dx, countermeasure=bw.countermeasure,
        overflow_start=float(spec["seepage_time"]), overflow_time=float(spec["overflow_time"]),
        overflow_flux=float(spec["overflow_flux"]), fall_height=float(spec["fall_height"]), land_level=lv.land,
        sea_level=lv.sea, land_level_nominal=lv.land_nominal, sea_level_nominal=lv.sea_nominal,
        x_caisson=bw.x_caisson_land, x_edge=bw.x_edge_effective, z0=bw.shoulder_level(),
        x_profile=[bw.x_toe, float(surface_land[:, 0].max()) if surface_land is not None else bw.x_toe_land],
        breakwater=bw.as_dict(), probes={k: list(v) for k, v in bw.probes().items()}))
    return dict(
        name=name,
        metadata=metadata,
        domain=dict(lo=[0.0, 0.0], hi=[box.x_end, box.top]),
        particles=dict(spacing=dx, h_factor=float(spec["h_factor"]),
                       **({"jitter": dict(spec["lattice_jitter"])} if spec["lattice_jitter"]["amplitude"] > 0 else {})),
        gravity=[0.0, -G],
        materials=dict(
            water=dict(density=1000.0, sound_speed=float(spec["sound_speed"]), xsph=0.01,
                       artificial_viscosity=dict(alpha=0.1, beta=0.0)),
            soil=spec["soil"]),
        blocks=scour_solids(bw, lv) + water,
        emitters=emitters,
        outflows=outflows,
        **({"open_boundaries": open_ends} if open_ends else {}),
        probes=probes,
        gauges=gauges,
        # open ends: the bands take the water out past the domain's sides, which must not reflect it
        walls=dict(left=dict(type="open" if open_ends else "free_slip"),
                   right=dict(type="open" if open_ends else "free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=float(spec["seepage_time"]) + float(spec["overflow_time"]),
                  soil_substeps=int(spec["soil_substeps"])),
        output=dict(interval=0.05),
        **({"limits": dict(spec["limits"])} if spec.get("limits") else {}),
    )


# the scene keys taken from the case: their errors name the case's keys
register_scene_builder("scour", scour_scene, {"particles.spacing": "spacing", "particles.h_factor": "h_factor",
                                              "limits.max_particles": "limits.max_particles"})
