"""Scene configuration: load YAML, apply ``--set`` overrides, validate, fill defaults.

Every error is a :class:`ConfigError` whose message starts with the dotted key it concerns.
Validation is complete before any C call, so a bad config never starts a run or writes output.
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from importlib import resources
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

import jsonschema
import yaml

from ..errors import ConfigError

_SCHEMAS: dict[str, dict] = {}


class YamlLoader(yaml.SafeLoader):
    """Safe YAML loader that reads 1e-6 as a number (YAML 1.2), not as a string (YAML 1.1)."""


YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$""", re.X),
    list("-+0123456789"),
)


def yaml_load(text: str):
    return yaml.load(text, Loader=YamlLoader)


def package_schema(name: str) -> dict:
    """The JSON Schema ``schemas/<name>.schema.yaml`` of the package (read once; do not modify it)."""
    if name not in _SCHEMAS:
        _SCHEMAS[name] = yaml_load(resources.files("scoursph").joinpath(f"schemas/{name}.schema.yaml").read_text())
    return _SCHEMAS[name]


def scene_schema() -> dict:
    """The JSON Schema of a scene (``schemas/scene.schema.yaml``)."""
    return package_schema("scene")


def dotted_key(path: Iterable) -> str:
    """The dotted key of a path in a config: ``blocks[0].lo``."""
    parts = []
    for p in path:
        parts.append(f"[{p}]" if isinstance(p, int) else ("." + str(p) if parts else str(p)))
    return "".join(parts) or "<root>"


def describe_error(err: jsonschema.ValidationError, prefix: Iterable = ()) -> str:
    """A schema violation as ``dotted.key: what is wrong`` (the key behind ``prefix``, the path
    of the validated section in its config)."""
    path = list(prefix) + list(err.absolute_path)
    if err.validator == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        keys = ", ".join(dotted_key(path + [e]) for e in extra)
        return f"{keys}: unknown key (allowed here: {', '.join(allowed)})"
    if err.validator == "required":
        return f"{dotted_key(path)}: {err.message}"
    if "propertyNames" in err.relative_schema_path or "propertyNames" in err.schema_path:
        what = err.schema.get("description", "a valid key here")
        return f"{dotted_key(path)}: the key {err.instance!r} is refused, it must be {what} ({err.message})"
    if err.validator == "enum":
        return f"{dotted_key(path)}: {err.instance!r} is not one of {err.validator_value}"
    return f"{dotted_key(path)}: {err.message}"


def schema_errors(schema: Mapping, instance: Any, prefix: Iterable = ()) -> list[str]:
    """Every violation of ``schema`` by ``instance`` (a config section at the path ``prefix``),
    shallowest first, each as ``dotted.key: what is wrong``."""
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(instance),
                    key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    return [describe_error(e, prefix) for e in errors]


def validate(schema: Mapping, instance: Any, prefix: Iterable = ()) -> None:
    """Raise ConfigError with the first five violations of ``schema`` (see schema_errors)."""
    errors = schema_errors(schema, instance, prefix)
    if errors:
        raise ConfigError("; ".join(errors[:5]))


def check_finite(node: Any, prefix: Iterable = ()) -> None:
    """Raise ConfigError naming the first number in ``node`` that is NaN or infinite, or an
    integer too large for a float (the engine computes in doubles)."""
    if isinstance(node, float) and not math.isfinite(node):
        raise ConfigError(f"{dotted_key(prefix)}: must be a finite number, got {node!r}")
    if isinstance(node, int) and not isinstance(node, bool) and abs(node) > 2 ** 1023:
        raise ConfigError(f"{dotted_key(prefix)}: a {len(str(abs(node)))}-digit integer is too large for a "
                          f"number the engine can hold")
    items = node.items() if isinstance(node, Mapping) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        check_finite(v, [*prefix, k])


def _resolve_ref(schema: Mapping, root: Mapping) -> Mapping:
    if "$ref" in schema:
        ref = schema["$ref"].split("/")[-1]
        schema = {**root["$defs"][ref], **{k: v for k, v in schema.items() if k != "$ref"}}
    return schema


def fill_defaults(schema: Mapping, node: Any, root: Mapping | None = None) -> Any:
    """Insert the schema's defaults into the dicts of ``node`` (recursively, following $ref
    into ``root``, the whole schema, by default ``schema``); returns the node."""
    root = schema if root is None else root
    schema = _resolve_ref(schema, root)
    if isinstance(node, dict):
        for k, sub in schema.get("properties", {}).items():
            if k not in node and "default" in sub:
                node[k] = copy.deepcopy(sub["default"])
            if k in node:
                node[k] = fill_defaults(sub, node[k], root)
    elif isinstance(node, list) and isinstance(schema.get("items"), dict):
        return [fill_defaults(schema["items"], v, root) for v in node]
    return node


def schema_defaults(key: str, schema: Mapping | None = None) -> dict:
    """The defaults of the section at the dotted ``key`` (e.g. ``stop``, ``materials.water.
    artificial_viscosity``) of a scene (or of ``schema``): what a config that has the section
    but none of its keys gets.  Read where the resolved config may lack the section itself."""
    root = scene_schema() if schema is None else schema
    node = root
    for part in key.split("."):
        node = _resolve_ref(node, root).get("properties", {})[part]
    return fill_defaults(node, {}, root)


def section(cfg: Mapping, key: str) -> Mapping:
    """The section at the dotted ``key`` of a resolved scene config (its schema defaults
    filled), or its defaults (schema_defaults) when the config has no such section."""
    node = cfg
    for part in key.split("."):
        if not isinstance(node, Mapping) or part not in node:
            return schema_defaults(key)
        node = node[part]
    return node


def apply_overrides(cfg: dict, overrides: Iterable[str]) -> dict:
    """Apply ``key.sub=value`` strings (value parsed as YAML) to a config dict."""
    cfg = copy.deepcopy(cfg)
    for item in overrides or ():
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected key=value")
        key, text = item.split("=", 1)
        key = key.strip()
        try:
            value = yaml_load(text)
        except yaml.YAMLError as e:
            raise ConfigError(f"{key}: --set value {text!r} is not valid YAML ({e.problem})") from None
        parts = key.split(".")
        node = cfg
        for depth, p in enumerate(parts):
            where = ".".join(parts[: depth + 1])
            last = depth == len(parts) - 1
            if isinstance(node, list):
                if not (p.isdigit() and int(p) < len(node)):
                    raise ConfigError(f"{where}: --set index {p!r} is not one of 0..{len(node) - 1}")
                if last:
                    node[int(p)] = value
                else:
                    node = node[int(p)]
            elif isinstance(node, dict):
                if last:
                    node[p] = value
                else:
                    node = node.setdefault(p, {})
            else:
                raise ConfigError(f"{where}: --set cannot descend into the value {node!r}")
    return cfg


def _check_semantics(cfg: dict) -> None:
    lo, hi = cfg["domain"]["lo"], cfg["domain"]["hi"]
    for a, axis in enumerate("xy"):
        if not hi[a] > lo[a]:
            raise ConfigError(f"domain.hi: {axis} = {hi[a]} must exceed domain.lo {axis} = {lo[a]}")
    dx = cfg["particles"]["spacing"]
    support = 2.0 * cfg["particles"]["h_factor"] * dx
    for a, axis in enumerate("xy"):
        if not hi[a] - lo[a] > support:
            raise ConfigError(f"domain.hi: the domain's {axis} extent {hi[a] - lo[a]} m must exceed the kernel "
                              f"support 2 h = {support} m")
    walls = cfg["walls"]
    for a, (s0, s1) in enumerate((("left", "right"), ("bottom", "top"))):
        p0, p1 = walls[s0]["type"] == "periodic", walls[s1]["type"] == "periodic"
        if p0 != p1:
            raise ConfigError(f"walls.{s0 if not p0 else s1}.type: a periodic axis needs both "
                              f"walls.{s0} and walls.{s1} periodic")
        if p0:
            n = (hi[a] - lo[a]) / dx
            if not math.isfinite(n) or abs(n - round(n)) > 1e-6:
                raise ConfigError(f"particles.spacing: the periodic length {hi[a] - lo[a]} m is not a "
                                  f"whole number of spacings {dx} m")
    for i, b in enumerate(cfg["blocks"]):
        where = f"blocks[{i}] ({b['name']})"
        if b["shape"] == "rectangle":
            for k in ("lo", "hi"):
                if k not in b:
                    raise ConfigError(f"blocks[{i}].{k}: a rectangle needs lo and hi ({where})")
            if not all(b["hi"][a] > b["lo"][a] for a in range(2)):
                raise ConfigError(f"blocks[{i}].hi: must exceed lo on both axes ({where})")
            if "vertices" in b:
                raise ConfigError(f"blocks[{i}].vertices: a rectangle takes lo and hi, not vertices")
        else:
            if "vertices" not in b:
                raise ConfigError(f"blocks[{i}].vertices: a polygon needs vertices ({where})")
            if "lo" in b or "hi" in b:
                raise ConfigError(f"blocks[{i}]: a polygon takes vertices, not lo/hi")
    check_size(cfg)
    _check_soil(cfg)
    _check_bodies(cfg)
    _check_wall_blocks(cfg)
    for i, o in enumerate(cfg.get("outflows", [])):
        if not all(o["hi"][a] > o["lo"][a] for a in range(2)):
            raise ConfigError(f"outflows[{i}].hi: must exceed lo on both axes ({o['name']})")
        if not all(lo[a] <= o["lo"][a] and o["hi"][a] <= hi[a] for a in range(2)):
            raise ConfigError(f"outflows[{i}]: {o['name']} must lie inside the domain {lo}..{hi}")
    pnames = [q["name"] for q in cfg.get("probes", [])]
    dup = sorted({n for n in pnames if pnames.count(n) > 1})
    if dup:
        raise ConfigError(f"probes: probe names must be unique (repeated: {', '.join(dup)})")
    for i, q in enumerate(cfg.get("probes", [])):
        if not all(lo[a] <= q["at"][a] <= hi[a] for a in range(2)):
            raise ConfigError(f"probes[{i}].at: {q['name']} at {q['at']} lies outside the domain {lo}..{hi}")
    gnames = [q["name"] for q in cfg.get("gauges", [])]
    dup = sorted({n for n in gnames if gnames.count(n) > 1})
    if dup:
        raise ConfigError(f"gauges: gauge names must be unique (repeated: {', '.join(dup)})")
    for i, q in enumerate(cfg.get("gauges", [])):
        if not q["y"][1] > q["y"][0]:
            raise ConfigError(f"gauges[{i}].y: {q['name']}: the top {q['y'][1]} must lie above the bottom {q['y'][0]}")
        if not (lo[0] <= q["x"] <= hi[0] and lo[1] <= q["y"][0] and q["y"][1] <= hi[1]):
            raise ConfigError(f"gauges[{i}]: {q['name']} (x {q['x']}, y {q['y']}) lies outside the domain {lo}..{hi}")
    names = [b["name"] for b in cfg["blocks"]]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ConfigError(f"blocks: block names must be unique (repeated: {', '.join(sorted(dup))})")
    t = cfg["time"]
    out = cfg.get("output", {})
    if "interval" in out and out["interval"] > t["end"]:
        raise ConfigError(f"output.interval: {out['interval']} s exceeds time.end = {t['end']} s")


BYTES_PER_PARTICLE = 400  # peak memory of a run per particle [B] (measured: dam break, 64 k to 243 k particles)


def _polygon_area(vertices) -> float:
    """Signed area of a polygon [m2] (shoelace formula)."""
    return 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(vertices, vertices[1:] + vertices[:1]))


def _block_area(b: Mapping) -> float:
    if b["shape"] == "rectangle":
        return (b["hi"][0] - b["lo"][0]) * (b["hi"][1] - b["lo"][1])
    return abs(_polygon_area(b["vertices"]))


def estimate_particles(cfg: Mapping) -> float:
    """The particle count of a resolved config, estimated from its geometry before any particle
    is made: every block and body's area / dx^2 (twice for saturated blocks: soil and pore
    water), and the layers of the particle walls along the domain sides.  Particles that
    emitters add while running are not counted.  A float (inf for a spacing too fine to count)."""
    dx = float(cfg["particles"]["spacing"])
    lo, hi = cfg["domain"]["lo"], cfg["domain"]["hi"]
    area = sum(_block_area(b) * (2 if b.get("saturated") else 1) for b in cfg["blocks"])
    area += sum((b["hi"][0] - b["lo"][0]) * (b["hi"][1] - b["lo"][1]) for b in cfg.get("bodies", []))
    layers = math.ceil(2.0 * cfg["particles"]["h_factor"] - 1e-9)
    walls = 0.0
    for side, length in (("left", hi[1] - lo[1]), ("right", hi[1] - lo[1]),
                         ("bottom", hi[0] - lo[0]), ("top", hi[0] - lo[0])):
        kind = cfg["walls"][side]["type"]
        walls += (layers * (length + 2 * layers * dx) * dx if kind == "no_slip"
                  else 2 * length * dx if kind == "repulsive" else 0.0)
    if dx * dx == 0.0:   # a spacing so fine its square underflows
        return math.inf
    return (area + walls) / dx / dx


def human(x: float, unit: str = "") -> str:
    """A count or size, about two significant digits, with a decimal prefix: 36 M, 9.1 GB,
    360 MB; beyond the peta range an exponent (3.6e17)."""
    if not math.isfinite(x) or x >= 1e15:
        return f"{x:.2g} {unit}".replace("e+", "e").rstrip()
    for prefix, scale in (("T", 1e12), ("G", 1e9), ("M", 1e6), ("k", 1e3), ("", 1.0)):
        if x >= scale or scale == 1.0:
            v = x / scale
            return f"{v:.0f} {prefix}{unit}".rstrip() if v >= 10 else f"{v:.2g} {prefix}{unit}".rstrip()


def check_size(cfg: Mapping) -> None:
    """Refuse a config whose estimated particle count (estimate_particles) exceeds
    limits.max_particles, naming particles.spacing with the count and the memory it would take,
    so a too fine spacing fails at once instead of after minutes of allocation."""
    n = estimate_particles(cfg)
    limit = section(cfg, "limits")["max_particles"]
    if n <= limit:
        return
    dx = cfg["particles"]["spacing"]
    count = (f"~{human(n)} particles, ~{human(n * BYTES_PER_PARTICLE, 'B')}" if math.isfinite(n)
             else "more particles than can be counted")
    raise ConfigError(f"particles.spacing: {dx:.3g} m gives {count}; limit {human(limit)} "
                      f"(set limits.max_particles to raise it)")


def has_water(cfg: Mapping) -> bool:
    """Water blocks, or saturated soil / screen blocks (their pore water)."""
    return any(b["material"] == "water" or b["saturated"] for b in cfg["blocks"])


def is_seepage(cfg: Mapping) -> bool:
    """Soil and water in one scene: they interact (core/coupling_seepage.c)."""
    return any(b["material"] == "soil" for b in cfg["blocks"]) and has_water(cfg)


def _check_seepage(cfg: dict) -> None:
    """Scenes with soil and water: porosity, permeability, screens, saturated blocks."""
    mats = cfg["materials"]
    seep = is_seepage(cfg)
    if seep:
        for k in ("porosity", "permeability"):
            if k not in mats["soil"]:
                raise ConfigError(f"materials.soil.{k}: needed when the scene has soil and water (seepage coupling)")
        if "kinematics" in cfg:
            raise ConfigError("kinematics: the kinematic soil driver is not for scenes with soil and water")
    elif "body_force" in mats.get("water", {}):
        raise ConfigError("materials.water.body_force: acts only in scenes with soil and water")
    for i, b in enumerate(cfg["blocks"]):
        if b["material"] == "screen" and not seep:
            raise ConfigError(f"blocks[{i}].material: a screen holds soil back and lets water through; "
                              f"the scene needs soil and water ({b['name']})")
        if b["saturated"] and b["material"] not in ("soil", "screen"):
            raise ConfigError(f"blocks[{i}].saturated: only soil and screen blocks take saturated "
                              f"({b['name']} is {b['material']})")
        if "water_level" in b and not (b["material"] == "water" or b["saturated"]):
            raise ConfigError(f"blocks[{i}].water_level: only water and saturated blocks take water_level")
    if not seep and "porosity" in cfg.get("output", {}).get("fields", []):
        raise ConfigError("output.fields: porosity exists only in scenes with soil and water")


def _check_soil(cfg: dict) -> None:
    """Soil blocks, their material and options; soil with water (seepage)."""
    mats = cfg["materials"]
    kinds = {b["material"] for b in cfg["blocks"]}
    if has_water(cfg) and "water" not in mats:
        raise ConfigError("materials.water: water blocks (and saturated blocks) need materials.water")
    if "soil" in kinds and "soil" not in mats:
        raise ConfigError("materials.soil: soil blocks need materials.soil")
    _check_seepage(cfg)
    if "soil" not in kinds and "kinematics" in cfg:
        raise ConfigError("kinematics: the kinematic driver moves soil, and the scene has no soil block")
    if "soil" in mats:
        m = mats["soil"]
        if m["dilatancy_angle"] > m["friction_angle"]:
            raise ConfigError(f"materials.soil.dilatancy_angle: {m['dilatancy_angle']} deg exceeds "
                              f"friction_angle = {m['friction_angle']} deg")
    if "soil" in kinds:
        if cfg["density"] != "continuity":
            raise ConfigError("density: soil needs the continuity density (got summation)")
        for side in ("left", "right", "bottom", "top"):
            if cfg["walls"][side]["type"] == "repulsive":
                raise ConfigError(f"walls.{side}.type: repulsive walls are not implemented for soil")
    for i, b in enumerate(cfg["blocks"]):
        for k in ("geostatic", "initial_stress"):
            if b["material"] != "soil" and b.get(k):
                raise ConfigError(f"blocks[{i}].{k}: only soil blocks take {k} ({b['name']} is {b['material']})")
        if b["geostatic"] and "initial_stress" in b:
            raise ConfigError(f"blocks[{i}].initial_stress: give geostatic or initial_stress, not both")
        if b["geostatic"] and not cfg["gravity"][1] < 0:
            raise ConfigError(f"blocks[{i}].geostatic: the geostatic stress needs gravity with g_y < 0")
    soil_fields = {"sxx", "syy", "szz", "sxy", "gamma_max"}
    bad = sorted(soil_fields & set(cfg.get("output", {}).get("fields", []))) if "soil" not in kinds else []
    if bad:
        raise ConfigError(f"output.fields: {', '.join(bad)} exist only in scenes with soil")


def _vertices(b: Mapping) -> list:
    """A block's outline: its polygon's vertices, or a rectangle's four corners."""
    if b["shape"] == "rectangle":
        (x0, y0), (x1, y1) = b["lo"], b["hi"]
        return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    return [list(v) for v in b["vertices"]]


def least_width(vertices) -> float:
    """The least width of a polygon's convex hull [m] (over its edges, the farthest vertex
    from the edge's line): a rectangle's shorter side; a non-convex polygon gets its hull's."""
    pts = sorted(map(tuple, vertices))
    cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])  # noqa: E731
    hull = []
    for part in (pts, pts[::-1]):   # Andrew's monotone chain, lower then upper half
        start = len(hull)
        for p in part:
            while len(hull) >= start + 2 and cross(hull[-2], hull[-1], p) <= 0:
                hull.pop()
            hull.append(p)
        hull.pop()
    width = math.inf
    for a, b in zip(hull, hull[1:] + hull[:1]):
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        if length > 0:
            width = min(width, max(abs(cross(a, b, p)) / length for p in hull))
    return width if math.isfinite(width) else 0.0


def _segment_distance(p, q, r, s) -> float:
    """Distance between the segments pq and rs (0 where they cross)."""
    def point(a, b, c):   # distance from c to the segment ab
        ex, ey = b[0] - a[0], b[1] - a[1]
        ll = ex * ex + ey * ey
        t = 0.0 if ll == 0 else min(1.0, max(0.0, ((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / ll))
        return math.hypot(c[0] - a[0] - t * ex, c[1] - a[1] - t * ey)

    def side(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    if side(p, q, r) * side(p, q, s) < 0 and side(r, s, p) * side(r, s, q) < 0:
        return 0.0
    return min(point(p, q, r), point(p, q, s), point(r, s, p), point(r, s, q))


def _outline_distance(a: list, b: list) -> float:
    """Least distance between the outlines of two polygons [m]."""
    return min(_segment_distance(p, q, r, s) for p, q in zip(a, a[1:] + a[:1]) for r, s in zip(b, b[1:] + b[:1]))


def _check_wall_blocks(cfg: dict) -> None:
    """A wall block in a scene with free water (water blocks or emitters) must keep the water
    on its two sides apart: water particles sit dx/2 from its faces, so a wall thinner than
    2h - dx lets water see water through it within the kernel support 2h, and water leaks
    into it.  The thickness is the block's least width (least_width).  A wall against soil (a
    sheet pile in a mound) is the soil's boundary and is not checked: its pore water is the
    seepage coupling's."""
    if not (any(b["material"] == "water" for b in cfg["blocks"]) or cfg.get("emitters")):
        return
    dx = cfg["particles"]["spacing"]
    support = 2.0 * cfg["particles"]["h_factor"] * dx
    need = support - dx
    soil = [_vertices(b) for b in cfg["blocks"] if b["material"] == "soil"]
    for i, b in enumerate(cfg["blocks"]):
        if b["material"] != "wall":
            continue
        width = least_width(_vertices(b))
        if width >= need * (1 - 1e-9) or any(_outline_distance(_vertices(b), s) < dx for s in soil):
            continue
        key = "hi" if b["shape"] == "rectangle" else "vertices"
        layers = math.ceil(need / dx - 1e-9)
        raise ConfigError(f"blocks[{i}].{key}: the wall block {b['name']} is {width:.4g} m thick; water on its "
                          f"sides would see through it (kernel support 2h = {support:.4g} m): it needs at "
                          f"least 2h - dx = {need:.4g} m ({layers} particle layers at spacing {dx:g} m)")


def _check_bodies(cfg: dict) -> None:
    """Rigid bodies: on soil only, thick enough to hide the soil behind them, on the lattice
    (so their particles fill exactly the width used for the mean pressure); overlaps with
    blocks are found when the particles are built (builder.py)."""
    bodies = cfg.get("bodies", [])
    if not bodies:
        return
    kinds = {b["material"] for b in cfg["blocks"]}
    if "soil" not in kinds:
        raise ConfigError("bodies: rigid bodies act on soil only, and the scene has no soil block")
    if "water" in kinds:
        raise ConfigError("bodies: the contact of rigid bodies with water is not implemented (the scene "
                          "has water blocks)")
    dx = cfg["particles"]["spacing"]
    support = 2.0 * cfg["particles"]["h_factor"] * dx
    lo_d = cfg["domain"]["lo"]
    names = [b["name"] for b in bodies]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise ConfigError(f"bodies: body names must be unique (repeated: {', '.join(sorted(dup))})")
    for i, b in enumerate(bodies):
        where = f"bodies[{i}] ({b['name']})"
        size = [b["hi"][a] - b["lo"][a] for a in range(2)]
        if not all(s > 0 for s in size):
            raise ConfigError(f"bodies[{i}].hi: must exceed lo on both axes ({where})")
        if min(size) < support * (1 - 1e-9):
            raise ConfigError(f"bodies[{i}].hi: the body is {size[0]:.6g} m x {size[1]:.6g} m; it must be at "
                              f"least the kernel support 2h = {support:.6g} m on both axes, else soil sees "
                              f"through it ({where})")
        for k in ("lo", "hi"):
            for a, axis in enumerate("xy"):
                n = (b[k][a] - lo_d[a]) / dx
                if abs(n - round(n)) > 1e-6:
                    raise ConfigError(f"bodies[{i}].{k}: {axis} = {b[k][a]} m is not on a lattice line "
                                      f"domain.lo + k dx (dx = {dx} m); a body's edges must be, so its "
                                      f"particles fill exactly its width ({where})")


# -- configs that a scene is built from ------------------------------------------------
# A config {key: {...}} holding one registered key (and nothing else) is not a scene: its scene
# is built from that section by the builder registered for the key (e.g. "scour", a breakwater
# scour case: scene/breakwater.py registers it), then validated like any scene.  The builders
# register themselves, so this module knows none of them.
SCENE_BUILDERS: dict[str, Callable[[dict], dict]] = {}
SCENE_KEYS: dict[str, dict[str, str]] = {}   # builder key -> {scene key: key of its section}


def register_scene_builder(key: str, build: Callable[[dict], dict], scene_keys: Mapping[str, str] = ()) -> None:
    """Build the scene of a config {key: section} with ``build(section)`` (a dict); ``build``
    raises ConfigError naming the key (``key.sub: ...``) when the section is bad.
    ``scene_keys`` maps the scene keys copied from the section to their keys in it
    (``particles.spacing`` -> ``spacing``), so an error the scene's checks find names the
    user's key (``key.spacing``)."""
    SCENE_BUILDERS[key] = build
    SCENE_KEYS[key] = dict(scene_keys)


def _expand(cfg: Mapping) -> Mapping:
    """The scene of a config holding a registered key; any other config as it is."""
    key = next((k for k in SCENE_BUILDERS if k in cfg), None)
    if key is None:
        return cfg
    extra = sorted(set(cfg) - {key})
    if extra:
        raise ConfigError(f"{key}: unknown key in a scene config with {', '.join(extra)} (a {key} case config "
                          f"holds only the key '{key}', its scene is built from it)")
    section = cfg[key]
    if not isinstance(section, Mapping):
        raise ConfigError(f"{key}: must be a mapping, got {type(section).__name__}")
    try:
        return SCENE_BUILDERS[key](dict(section))
    except ConfigError:
        raise
    except (ValueError, TypeError) as e:
        raise ConfigError(f"{key}: {e}") from None


def resolve_config(cfg: Mapping, overrides: Iterable[str] = ()) -> dict:
    """Validate a config mapping (after overrides) and return it with all defaults filled.
    Every number must be finite (NaN passes no range check, so it is refused first)."""
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"<root>: a scene config must be a mapping, got {type(cfg).__name__}")
    cfg = apply_overrides(dict(cfg), overrides)
    builder = next((k for k in SCENE_BUILDERS if k in cfg), None)
    cfg = _expand(cfg)  # e.g. a breakwater scour case {scour: ...} (config/scour/*.yaml) to its scene
    try:
        return _resolve_scene(cfg)
    except ConfigError as e:
        if builder is None:
            raise
        raise ConfigError(_builder_message(builder, str(e))) from None


def _resolve_scene(cfg: Mapping) -> dict:
    """A scene config validated (finite numbers, schema, semantics) with its defaults filled."""
    check_finite({k: v for k, v in cfg.items() if k != "metadata"})
    schema = scene_schema()
    validate(schema, cfg)
    cfg = fill_defaults(schema, copy.deepcopy(cfg))
    _check_semantics(cfg)
    return cfg


def _builder_message(builder: str, msg: str) -> str:
    """An error in the scene a builder made, in the keys of the user's config: a scene key the
    builder takes from its section (SCENE_KEYS) becomes that ``builder.key``; any other names
    a generated part, so the message says that the scene built from ``builder`` refused it."""
    keys = SCENE_KEYS.get(builder, {})
    for scene_key in sorted(keys, key=len, reverse=True):
        if msg.startswith(scene_key + ":"):
            rest = msg[len(scene_key):]
            for k, own in keys.items():
                rest = rest.replace(k, f"{builder}.{own}")
            return f"{builder}.{keys[scene_key]}{rest}"
    return f"{builder}: the scene built from it is refused: {msg}"


def load_config(path: str | Path, overrides: Iterable[str] = ()) -> dict:
    """Read a YAML scene config, apply overrides, validate it and fill defaults."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise ConfigError(f"<file>: cannot read config {path}: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise ConfigError(f"<file>: {path} is not UTF-8 text (byte 0x{e.object[e.start]:02x} at offset "
                          f"{e.start})") from None
    try:
        cfg = yaml_load(text)
    except yaml.YAMLError as e:
        raise ConfigError(f"<file>: {path} is not valid YAML: {e}") from None
    return resolve_config(cfg, overrides)


def config_hash(cfg: Mapping) -> str:
    """Stable short hash of a resolved config."""
    return hashlib.sha256(json.dumps(cfg, sort_keys=True).encode()).hexdigest()[:16]


def dump_config(cfg: Mapping) -> str:
    return yaml.safe_dump(dict(cfg), sort_keys=False)
