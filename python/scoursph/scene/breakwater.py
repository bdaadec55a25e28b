"""Geometry of the caisson-breakwater scour scene (1/200 scale), every dimension a parameter.

The study's mound drawing is not available; the documented default of the scour issue is used:
a trapezoidal sand mound ``mound_height`` = 0.13 m high with slopes 1 : ``slope`` (1.5), whose
crest holds, from the seaside (left, small x) to the landside (right), a ``berm`` = 0.05 m
seaside berm, the caisson (``caisson_width`` 0.10 m x ``caisson_height`` 0.125 m, rigid and
impermeable, resting on the crest) and a ``shoulder`` = 0.06 m landside shoulder ending at the
shoulder edge.  The mound's seaside toe is at x = ``x_toe``; the floor is y = 0.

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

import math
from dataclasses import dataclass, asdict, field

import numpy as np

from ..constants import G
from ..errors import ConfigError
from .config import register_scene_builder

COUNTERMEASURES = ("none", "widen_raise", "widen_raise_sheetpile")


@dataclass
class Breakwater:
    mound_height: float = 0.13      # [m]
    slope: float = 1.5              # horizontal : vertical of both mound slopes [1]
    berm: float = 0.05              # seaside berm width on the crest [m]
    caisson_width: float = 0.10     # [m]
    caisson_height: float = 0.125   # [m]
    shoulder: float = 0.06          # landside shoulder width on the crest [m]
    x_toe: float = 0.3              # seaside toe of the mound [m]
    countermeasure: str = "none"
    layer_thickness: float = 0.01   # widen_raise: soil layer on the shoulder [m]
    layer_widen: float = 0.0        # widen_raise: how far the raised top reaches beyond the edge [m]
                                    # (module docstring: the result depends on it)
    pile_thickness: float = 0.012   # sheet pile [m]
    pile_depth: float | None = None  # below the crest [m]; None: half the mound height
    probe_dx: float = 0.05          # CH1 seaward of CH2 [m]
    probe_dy: float = 0.03          # CH3 above CH2 [m]
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        for k in ("mound_height", "slope", "berm", "caisson_width", "caisson_height", "shoulder",
                  "layer_thickness", "pile_thickness", "probe_dx", "probe_dy"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and v > 0 and np.isfinite(v)):
                raise ValueError(f"breakwater.{k}: must be a finite number > 0, got {v!r}")
        if self.layer_widen < 0:
            raise ValueError(f"breakwater.layer_widen: must be >= 0, got {self.layer_widen!r}")
        if self.x_toe < 0:
            raise ValueError(f"breakwater.x_toe: must be >= 0, got {self.x_toe!r}")
        if self.countermeasure not in COUNTERMEASURES:
            raise ValueError(f"breakwater.countermeasure: {self.countermeasure!r} is not one of "
                             f"{', '.join(COUNTERMEASURES)}")
        if self.pile_depth is None:
            self.pile_depth = 0.5 * self.mound_height
        if not 0 < self.pile_depth <= self.mound_height:
            raise ValueError(f"breakwater.pile_depth: must lie in (0, mound_height = {self.mound_height}], "
                             f"got {self.pile_depth!r}")
        if self.probe_dy >= 0.5 * self.mound_height:
            raise ValueError(f"breakwater.probe_dy: CH3 ({self.probe_dy} m above mid-depth) would leave the mound")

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
SCOUR_DEFAULTS = dict(
    spacing=0.01, h_factor=1.2,
    land_level=0.175,            # landside still-water level [m]
    head=0.05,                   # head difference h: seaside level = land_level + head [m]
    overflow_flux=0.015,         # q of the overtopping jet [m2 s-1]
    fall_height=0.135,           # jet exit height above the shoulder level [m]
    seepage_time=0.5,            # phase 1: seepage start-up before the overflow starts [s], long
                                 # enough with the raised start-up permeability below for the
                                 # issue's steadiness criterion (i_x, i_y change < 5 % over the
                                 # last 0.2 s; checked by tests/validation/test_scour_trends.py)
    overflow_time=2.0,           # phase 2: duration of the overtopping [s]
    startup_factor=5.0,          # phase 1 runs with k x startup_factor until startup_end [s]
    startup_end=0.25,            # (materials.soil.permeability.startup): the pore pressure settles
                                 # factor times faster to the same steady head field
    sea_length=0.15,             # seaside reservoir length beyond the mound toe [m] (= x_toe)
    land_length=0.2,             # landside basin length beyond the mound toe [m]
    reservoir_feed=0.002,        # inflow feeding the seaside reservoir, the excess spills [m2 s-1]
    sound_speed=25.0,            # water c0 [m s-1] (~10 x the jet's impact speed)
    soil_substeps=4,             # soil substeps per water step (multi-rate stepping, time.soil_substeps):
                                 # the soil's P-wave limit 0.25 h / c_p (c_p = 94 m/s at E = 10 MPa) is
                                 # 1 / 3.8 of the water's 0.25 h / c0, so with 4 the water's binds
    soil=dict(density=2008.0, porosity=0.5, permeability=dict(value=0.1, unit="cm/s"), friction_angle=38.0,
              cohesion=0.0, dilatancy_angle=0.0, young_modulus=10e6, poisson_ratio=0.3,
              artificial_viscosity=dict(alpha=0.1, beta=0.1)),
)


def _lattice(v: float, dx: float) -> float:
    """v rounded to the lattice lines k dx."""
    return round(v / dx) * dx


def _lattice_floor(v: float, dx: float) -> float:
    """The lattice line k dx at or below v (v itself when it lies on one)."""
    k = math.floor(v / dx + 1e-9)
    return v if abs(v - k * dx) <= 1e-9 * dx else k * dx


def scour_scene(case: dict) -> dict:
    """Scene config (scene.schema.yaml) of a scour case: ``case`` holds ``breakwater`` (the
    Breakwater parameters) and the run settings of SCOUR_DEFAULTS (any may be given).

    Water: the seaside reservoir is fed by an emitter near the far end and spills over a weir
    outflow whose crest is the seaside level land_level + head; the landside basin spills over
    a weir outflow at the far end whose crest is land_level (each level sits above its crest by
    the small overfall head of what it passes; both levels are taken to the lattice line at or
    below them, where the blocks' surfaces lie).  The overtopping jet is an emitter just landward
    of the caisson's landside face, its outlet fall_height above the shoulder, horizontal at the
    critical velocity of q over a crest, v_c = (g q)^(1/3); it starts after seepage_time.
    The caisson and a sheet pile are rigid wall blocks; the mound (and the widen-and-raise layer)
    saturated soil blocks with geostatic effective stress; probes CH1-CH4 as Breakwater.probes;
    level gauges `sea` and `land` in the reservoir and the basin record the two levels."""
    spec = {**SCOUR_DEFAULTS, **{k: v for k, v in case.items() if k not in ("breakwater", "name")}}
    unknown = sorted(set(spec) - set(SCOUR_DEFAULTS))
    if unknown:
        raise ValueError(f"scour case: unknown key(s) {', '.join(unknown)} (allowed: breakwater, name, "
                         f"{', '.join(SCOUR_DEFAULTS)})")
    soil = {**SCOUR_DEFAULTS["soil"], **case.get("soil", {})}
    if float(spec["startup_factor"]) != 1.0:
        # the raised start-up permeability ends by the overtopping: the default end is cut to a
        # shorter seepage_time, an end given beyond it is refused
        end = float(spec["startup_end"])
        if end > float(spec["seepage_time"]):
            if "startup_end" in case:
                raise ValueError(f"scour.startup_end: the raised start-up permeability must end by the overtopping "
                                 f"(seepage_time = {spec['seepage_time']} s), got {end} s")
            end = float(spec["seepage_time"])
        soil["permeability"] = dict(soil["permeability"], startup=dict(factor=float(spec["startup_factor"]), end=end))
    dx = float(spec["spacing"])
    if not dx > 0:
        raise ValueError(f"scour case: spacing must be > 0, got {dx}")
    bwp = dict(case.get("breakwater", {}))
    bwp.setdefault("x_toe", _lattice(spec["sea_length"], dx))
    bw = Breakwater(**bwp)
    H, g = bw.mound_height, G
    sea, land = spec["land_level"] + spec["head"], spec["land_level"]
    if not H < land <= sea < H + bw.caisson_height:
        raise ValueError(f"scour case: levels must satisfy mound_height < land_level <= seaside level < caisson top "
                         f"({H} < {land} <= {sea} < {H + bw.caisson_height})")
    # the levels as the lattice holds them: a block filled up to a level has its surface (top row
    # + dx/2) on the lattice line at or below it, and the weirs' crests sit there too, so the
    # held levels are the start levels (at dx = 0.01 m 0.175 and 0.225 m become 0.17 and 0.22 m;
    # crests at the nominal levels would let each level rise from its start toward its crest)
    sea_nominal, land_nominal = sea, land
    sea, land = _lattice_floor(sea, dx), _lattice_floor(land, dx)
    if not H < land:
        raise ValueError(f"scour case: at spacing {dx} m the landside level {land_nominal} m lies on the lattice "
                         f"line {land} m, not above the mound ({H} m)")
    x_end = _lattice(bw.x_toe_land + spec["land_length"], dx)
    top = _lattice(H + bw.caisson_height + 0.06, dx)
    mound = bw.mound()
    if bw.sheet_pile() is not None:  # the pile is cut out of the mound (blocks must not overlap)
        p = bw.sheet_pile()
        x0, y0, x1 = p[0, 0], p[0, 1], p[1, 0]
        mound = np.array([[bw.x_toe, 0.0], [bw.x_toe_land, 0.0], [bw.x_edge, H], [x1, H], [x1, y0], [x0, y0],
                          [x0, H], [bw.crest_lo, H]])
    surface_land = bw.layer()
    blocks = [dict(name="mound", material="soil", shape="polygon", vertices=mound.tolist(), saturated=True,
                   geostatic=True, water_level=land)]
    if surface_land is not None:
        blocks.append(dict(name="layer", material="soil", shape="polygon", vertices=surface_land.tolist(),
                           saturated=True, geostatic=True, water_level=land))
    blocks.append(dict(name="caisson", material="wall", shape="polygon", vertices=bw.caisson().tolist()))
    if bw.sheet_pile() is not None:
        blocks.append(dict(name="sheet_pile", material="wall", shape="polygon", vertices=bw.sheet_pile().tolist()))
    # free water: seaside reservoir over the seaside slope and berm up to the caisson
    blocks.append(dict(name="sea", material="water", shape="polygon", hydrostatic=True,
                       vertices=[[0.0, 0.0], [bw.x_toe, 0.0], [bw.crest_lo, H], [bw.x_caisson_sea, H],
                                 [bw.x_caisson_sea, sea], [0.0, sea]]))
    # landside basin over the shoulder (or the layer) and the landside slope
    if surface_land is None:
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
    if not (q >= 0 and np.isfinite(q)):
        raise ValueError(f"scour.overflow_flux: must be a finite number >= 0 (0: no overtopping), got {q!r}")
    emitters = []  # the jet first, then the reservoir feed
    if q > 0:  # q = 0: the same phases without the jet (the mound under seepage alone)
        v_c = (g * q) ** (1.0 / 3.0)                   # critical velocity over a crest
        n_sites = max(1, round(q / (v_c * dx)))
        jet_y = H + bw.caisson_height + 0.5 * n_sites * dx
        if abs((jet_y - H) - spec["fall_height"]) > 2 * dx + 0.5 * n_sites * dx:
            raise ValueError(f"scour case: fall_height {spec['fall_height']} m does not fit the caisson top "
                             f"({H + bw.caisson_height - H} m above the shoulder)")
        emitters.append(dict(name="overflow", position=[bw.x_caisson_land + dx, jet_y], velocity=[v_c, 0.0],
                             flux=q, start=float(spec["seepage_time"])))
    emitters.append(dict(name="sea_feed", position=[2 * dx, sea + 0.03], velocity=[0.0, -0.3],
                         flux=float(spec["reservoir_feed"])))
    # the landside outflow box passes the overflow q with the level about 0.75 y_c above its
    # crest, y_c = (q^2/g)^(1/3) the critical depth (a calibration at dx = 0.01 m;
    # tests/validation/test_scour_trends.py checks that the landside level stays within dx of
    # its start over the whole run): a second box with its crest 0.75 y_c lower takes over when
    # the overtopping starts, so the landside level stays near land_level in both phases (that
    # crest is set from the nominal land_level, the level the calibration used)
    y_c = 0.75 * (q * q / g) ** (1.0 / 3.0)
    outflows = [
        dict(name="sea_weir", lo=[6 * dx, sea], hi=[bw.x_toe - 2 * dx, top]),
        dict(name="land_weir", lo=[x_end - 6 * dx, land], hi=[x_end, top]),
    ]
    if q > 0:
        outflows.append(dict(name="land_weir_overflow", lo=[x_end - 6 * dx, land_nominal - y_c], hi=[x_end, top],
                             start=float(spec["seepage_time"])))
    probes = [dict(name=k, at=list(v)) for k, v in bw.probes().items()]
    # level gauges of the two held levels (their difference is the head difference h), in the
    # middle of the seaside reservoir and of the landside basin beyond the weirs' reach
    g_lo, g_hi = land - 0.05, top - dx
    gauges = [dict(name="sea", x=_lattice(0.5 * bw.x_toe, dx) + 0.5 * dx, y=[g_lo, g_hi]),
              dict(name="land", x=_lattice(0.5 * (bw.x_toe_land + x_end - 6 * dx), dx) + 0.5 * dx, y=[g_lo, g_hi])]
    name = case.get("name", "scour")
    metadata = dict(scour=dict(
        case=name, head=float(spec["head"]), spacing=dx, countermeasure=bw.countermeasure,
        overflow_start=float(spec["seepage_time"]), overflow_time=float(spec["overflow_time"]),
        overflow_flux=q, fall_height=float(spec["fall_height"]), land_level=land, sea_level=sea,
        land_level_nominal=land_nominal, sea_level_nominal=sea_nominal,
        x_caisson=bw.x_caisson_land, x_edge=bw.x_edge_effective, z0=bw.shoulder_level(),
        x_profile=[bw.x_toe, float(surface_land[:, 0].max()) if surface_land is not None else bw.x_toe_land],
        breakwater=bw.as_dict(), probes={k: list(v) for k, v in bw.probes().items()}))
    return dict(
        name=name,
        metadata=metadata,
        domain=dict(lo=[0.0, 0.0], hi=[x_end, top]),
        particles=dict(spacing=dx, h_factor=float(spec["h_factor"])),
        gravity=[0.0, -g],
        materials=dict(
            water=dict(density=1000.0, sound_speed=float(spec["sound_speed"]), xsph=0.01,
                       artificial_viscosity=dict(alpha=0.1, beta=0.0)),
            soil=soil),
        blocks=blocks,
        emitters=emitters,
        outflows=outflows,
        probes=probes,
        gauges=gauges,
        walls=dict(left=dict(type="free_slip"), right=dict(type="free_slip"), bottom=dict(type="no_slip"),
                   top=dict(type="open")),
        time=dict(end=float(spec["seepage_time"]) + float(spec["overflow_time"]),
                  soil_substeps=int(spec["soil_substeps"])),
        output=dict(interval=0.05),
    )


def _build_scour_case(case: dict) -> dict:
    """The registered builder of a config {scour: case} (config.register_scene_builder)."""
    try:
        return scour_scene(case)
    except (ValueError, TypeError) as e:
        msg = str(e)
        key = msg.split(":", 1)[0] if msg.startswith("breakwater.") else "scour"
        raise ConfigError(f"{key}: {msg}") from None


register_scene_builder("scour", _build_scour_case)
