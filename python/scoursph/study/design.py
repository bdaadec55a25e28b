"""Parameter studies: a study config (config/config.yaml) turned into cases.

A study names a base scene config and the *axes* it varies.  Each axis is a named parameter
with a unit (``AXES``) that maps onto one dotted key of the scene config, so adding an axis is
one entry here and one in the study schema (schemas/study.schema.yaml).  Designs:

* ``full_factorial``: every combination of the axis values;
* ``one_at_a_time``: the ``base`` case, then each axis varied alone around it;
* ``cases``: named cases (e.g. A, B1, B2, C, D of the scour study), each a mapping axis -> value.

A case's id carries its axis values (``dx0.01_alpha0.1``) unless the case is named.  Its scene
config is the base scene with the study-wide ``set`` overrides, then the axis values, then
``name`` = the case id, resolved and validated by the package (config.resolve_config): a bad
value raises :class:`ConfigError` naming the study key, before anything runs.

Ensembles: with ``study.members`` = N > 1 every case runs as N members ``<case>_m<k>``, each an
ordinary run whose scene differs by ``study.member_perturbation`` (:func:`member_settings`): the
seepage start-up of a scour scene spread evenly over its nominal value +- startup_jitter, and the
particles moved off their lattice sites (particles.jitter, seed + k).  With N = 1 the run is the
case itself, unperturbed.
"""
from __future__ import annotations

import itertools
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ..scene.config import apply_overrides, dump_config, load_config, resolve_config, yaml_load
from ..errors import ConfigError


@dataclass(frozen=True)
class Axis:
    """A study axis: the scene key it sets, its unit (UDUNITS), long name and case-id tag;
    ``scour_key``: the key it sets in a scour case config ({scour: ...}, breakwater.scour_scene),
    None where a scour case has no such parameter."""
    key: str
    units: str
    long_name: str
    tag: str
    numeric: bool = True
    scour_key: str | None = None

    def key_in(self, raw: Mapping) -> str:
        """The key this axis sets in the (unresolved) scene config ``raw``."""
        if "scour" in raw:
            if self.scour_key is None:
                raise ConfigError(f"{self.key}: a scour case config has no such parameter")
            return self.scour_key
        return self.key


AXES: dict[str, Axis] = {
    "spacing": Axis("particles.spacing", "m", "particle spacing", "dx", scour_key="scour.spacing"),
    "av_alpha": Axis("materials.water.artificial_viscosity.alpha", "1", "artificial viscosity alpha", "alpha"),
    "sound_speed_factor": Axis("materials.water.sound_speed_factor", "1", "sound speed factor c0 / v_max", "c0f"),
    "cfl": Axis("time.cfl", "1", "CFL factor", "cfl"),
    "xsph": Axis("materials.water.xsph", "1", "XSPH epsilon", "xsph"),
    "head_difference": Axis("scour.head", "m", "head difference seaside - landside", "h", scour_key="scour.head"),
    "countermeasure": Axis("scour.breakwater.countermeasure", "1", "countermeasure", "cm", numeric=False,
                           scour_key="scour.breakwater.countermeasure"),
    "permeability": Axis("materials.soil.permeability", "m s-1", "soil permeability k", "k",
                         scour_key="scour.soil.permeability"),
}


def _fmt(v: Any) -> str:
    return f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else str(v)


def case_id(values: Mapping[str, Any]) -> str:
    """Case id from its axis values, in AXES order: e.g. ``dx0.01_alpha0.1``."""
    return "_".join(AXES[a].tag + _fmt(values[a]) for a in AXES if a in values) or "base"


def design_cases(study: Mapping) -> dict[str, dict]:
    """Ordered mapping case id -> {axis: value} of a validated ``study`` section."""
    design = study["design"]
    axes = study.get("axes", {})
    if design == "cases":
        cases = study.get("cases") or {}
        if not cases:
            raise ConfigError("study.cases: design 'cases' needs at least one named case")
        return {name: dict(v) for name, v in cases.items()}
    if not axes:
        raise ConfigError(f"study.axes: design '{design}' needs at least one axis")
    if design == "full_factorial":
        names = list(axes)
        combos = [dict(zip(names, vals)) for vals in itertools.product(*(axes[a] for a in names))]
    else:  # one_at_a_time
        base = dict(study.get("base") or {})
        missing = [a for a in axes if a not in base]
        if missing:
            raise ConfigError(f"study.base: one_at_a_time needs a base value of {', '.join(missing)}")
        combos = [base] + [dict(base, **{a: v}) for a in axes for v in axes[a] if v != base[a]]
    out: dict[str, dict] = {}
    for c in combos:
        out.setdefault(case_id(c), c)
    return out


def _set_key(cfg: dict, key: str, value: Any) -> dict:
    return apply_overrides(cfg, [f"{key}={json.dumps(value)}"])


def _scene_key_owner(err: ConfigError, values: Mapping[str, Any], settings: Mapping[str, Any], where: str) -> str:
    """The study key to blame for a scene error: the axis or the study-wide `set` entry whose
    scene key (or a parent of it) the message starts with, else `where`."""
    msg = str(err)
    owners = [(AXES[a].key, f"{where}.{a}") for a in values if a in AXES]
    owners += [(k, f"{where}.{a}") for a in values if a in AXES and AXES[a].scour_key
               for k in (AXES[a].scour_key, AXES[a].scour_key.partition(".")[2])]
    owners += [(k, f"study.set.{k}") for k in settings]
    # the longest matching key (or parent of one) wins, so `scour.head` does not take the
    # blame for every `scour: ...` message when `breakwater.countermeasure` matches exactly
    best, best_len = where, 0
    for key, owner in owners:
        while key:
            if msg.startswith(key) and len(key) > best_len:
                best, best_len = owner, len(key)
            key = key.rpartition(".")[0]
    return best


def _perturbation_defaults() -> dict:
    """study.member_perturbation's defaults (the study schema's)."""
    import yaml
    props = yaml.safe_load(study_schema_text())["properties"]["study"]["properties"]["member_perturbation"]
    return {k: v["default"] for k, v in props["properties"].items()}


def member_settings(study: Mapping, k: int, scour: bool, nominal_startup: float | None) -> dict:
    """Member k's perturbation of its case (members > 1): {dotted scene key: value}, and what
    identifies it (member, seed, startup_offset [s]).  Start-up offsets evenly spaced over
    [-startup_jitter, +startup_jitter] (member k of N at -j + 2 j k / (N - 1)); lattice seed
    member_perturbation.seed + k."""
    n = int(study.get("members", 1))
    given = study.get("member_perturbation") or {}
    pert = {**_perturbation_defaults(), **given}
    if n == 1:
        return dict(settings={}, member=0, seed=None, startup_offset=0.0)
    if not scour and "startup_jitter" in given and given["startup_jitter"] > 0:
        raise ConfigError("study.member_perturbation.startup_jitter: only a scour scene has a seepage start-up "
                          "(scour.seepage_time) to jitter; set it to 0 for this scene")
    j = float(pert["startup_jitter"]) if scour else 0.0
    offset = -j + 2.0 * j * k / (n - 1)
    seed = int(pert["seed"]) + k
    jitter = dict(amplitude=float(pert["lattice_jitter"]), seed=seed)
    settings = {"scour.lattice_jitter" if scour else "particles.jitter": jitter}
    if scour and j > 0:
        if offset + nominal_startup <= 0:
            raise ConfigError(f"study.member_perturbation.startup_jitter: {j} s would give member {k} a start-up of "
                              f"{nominal_startup + offset:g} s (nominal {nominal_startup:g} s)")
        settings["scour.seepage_time"] = round(nominal_startup + offset, 12)
    return dict(settings=settings, member=k, seed=seed, startup_offset=offset)


def case_scene(study: Mapping, values: Mapping[str, Any], case: str, root: Path = Path("."),
               member: int = 0) -> tuple[dict, dict]:
    """The resolved, validated scene config of one run (``name`` = its run id) and its member
    description (member_settings without the settings)."""
    base = Path(study["scene"])
    base = base if base.is_absolute() else root / base
    try:
        load_config(base)                 # the base scene itself must be valid
        raw = yaml_load(base.read_text())  # axes and `set` apply to it unresolved (a scour case
    except ConfigError as e:               # config is expanded to its scene only at the end)
        raise ConfigError(f"study.scene: {base}: {e}") from None
    where = "study.cases." + case if study["design"] == "cases" else "study.axes"
    for k, v in (study.get("set") or {}).items():
        raw = _set_key(raw, k, v)
    for a, v in values.items():
        if a not in AXES:
            raise ConfigError(f"{where}.{a}: unknown axis (known: {', '.join(AXES)})")
        try:
            key = AXES[a].key_in(raw)
        except ConfigError as e:
            raise ConfigError(f"{where}.{a}: case {case}: scene {base.name} refuses it: {e}") from None
        if a == "permeability" and "scour" in raw:
            v = {"value": v, "unit": "m/s"}
        raw = _set_key(raw, key, v)
    scour = "scour" in raw
    if scour:
        from ..scene.breakwater import scour_defaults
        nominal = float(raw["scour"].get("seepage_time", scour_defaults()["seepage_time"]))
    m = member_settings(study, member, scour, nominal if scour else None)
    for k, v in m.pop("settings").items():
        raw = _set_key(raw, k, v)
    name = run_id(case, member, int(study.get("members", 1)))
    if scour:
        raw["scour"]["name"] = name
    else:
        raw["name"] = name
    try:
        return resolve_config(raw), m
    except ConfigError as e:
        owner = _scene_key_owner(e, values, study.get("set") or {}, where)
        raise ConfigError(f"{owner}: case {case}: scene {base.name} refuses it: {e}") from None


def run_id(case: str, member: int, members: int) -> str:
    """A run's id: the case's with one member, else <case>_m<k>."""
    return case if members == 1 else f"{case}_m{member}"


class Study:
    """A validated study: its cases and their resolved scene configs."""

    def __init__(self, config: Mapping, root: str | Path = "."):
        self.config = config
        self.root = Path(root)
        s = config["study"]
        self.name = s["name"]
        self.cases = design_cases(s)
        self.axes = list(dict.fromkeys(a for c in self.cases.values() for a in c))
        for a in self.axes:
            if a not in AXES:
                raise ConfigError(f"study.axes.{a}: unknown axis (known: {', '.join(AXES)})")
        self.compare = [list(p) for p in s.get("compare", [])]
        for i, (b, a) in enumerate(self.compare):
            for name in (b, a):
                if name not in self.cases:
                    raise ConfigError(f"study.compare[{i}]: {name!r} is not a case of the study "
                                      f"(cases: {', '.join(self.cases)})")
        self.members = int(s.get("members", 1))
        self.runs: dict[str, tuple[str, int]] = {}     # run id -> (case, member)
        self.scenes, self.member_info = {}, {}
        for c, v in self.cases.items():
            for k in range(self.members):
                r = run_id(c, k, self.members)
                if r in self.runs or (self.members > 1 and r in self.cases):
                    raise ConfigError(f"study.cases.{c}: its member run {r} has the name of another case")
                self.runs[r] = (c, k)
                self.scenes[r], self.member_info[r] = case_scene(s, v, c, self.root, member=k)

    def case_of(self, run: str) -> str:
        """The case a run (an ensemble member) belongs to."""
        return self.runs[run][0]

    def axis_values(self, case: str) -> dict:
        """Every study axis's value in a case (or in the case of a run): its own, else the
        resolved scene's (None if the scene has no such key)."""
        if case not in self.cases:
            case = self.case_of(case)
        out = {}
        for a in self.axes:
            if a in self.cases[case]:
                out[a] = self.cases[case][a]
                continue
            out[a] = self._scene_value(case, a)
        return out

    def _scene_value(self, case: str, axis: str):
        """An axis's value in a case's resolved scene (its first member's; a scour scene's from
        its metadata)."""
        scene, ax = self.scenes[run_id(case, 0, self.members)], AXES[axis]
        paths = [ax.key.split(".")]
        if ax.scour_key and "scour" in (scene.get("metadata") or {}):
            paths.insert(0, ["metadata"] + ax.scour_key.split("."))
        for path in paths:
            node = scene
            for part in path:
                node = node.get(part) if isinstance(node, dict) else None
            if node is not None:
                if isinstance(node, dict) and "value" in node:  # permeability {value, unit}
                    node = node["value"] * (0.01 if node.get("unit") == "cm/s" else 1.0)
                return node
        return None

    def swept_axes(self) -> list[str]:
        """Axes that take more than one value across the cases."""
        return [a for a in self.axes if len({json.dumps(c.get(a)) for c in self.cases.values()}) > 1]

    def figure_names(self) -> list[str]:
        """Figures the plot rule draws (plots.study_figures): every case's time series, the
        sensitivity of the scalar measure to each swept axis, and its convergence with spacing."""
        q = self.config["measure"]["quantity"]
        names = {"dam_break_front": ["front"], "scour": ["scour_series", "scour_sd_sw", "gradients", "scour_extremes"]}[q][:]
        if self.swept_axes():
            names.append("sensitivity")
        if "spacing" in self.swept_axes():
            names.append("convergence")
        return names

    def write_case(self, run: str, path: str | Path) -> Path:
        """Write a run's resolved scene config (rerun by hand: scoursph run PATH)."""
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        case, k = self.runs[run]
        axes = ", ".join(f"{a} = {_fmt(v)} {AXES[a].units}" for a, v in self.cases[case].items())
        member = "" if self.members == 1 else f", member {k} of {self.members} {self.member_info[run]}"
        head = f"# case {case} of study {self.name}: {axes}{member}\n# rerun: python -m scoursph run {p}\n"
        p.write_text(head + dump_config(self.scenes[run]))
        return p


def study_schema_text() -> str:
    """The JSON Schema of a study config (``schemas/study.schema.yaml``, package data)."""
    from importlib import resources
    return resources.files("scoursph").joinpath("schemas/study.schema.yaml").read_text()


_NUMBER = re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$")


def _number(text: Any) -> Any:
    """``text`` as a float when it is a number in exponent form (1e-3, 2.5E4), which YAML 1.1
    loaders (Snakemake's) leave a string; anything else unchanged."""
    return float(text) if isinstance(text, str) and _NUMBER.match(text) else text


def _with_context(errors):
    """Schema errors and, recursively, those of their oneOf/anyOf branches."""
    for e in errors:
        yield e
        yield from _with_context(e.context)


def numbers_from_strings(config: dict, schema_path: str | Path | None = None) -> dict:
    """Turn, in place, the strings of ``config`` that are numbers in exponent form into floats
    where the study schema wants a number (a type error of a string that _number converts), and
    in study.set (scene keys, no schema here); returns config.  A YAML 1.1 loader reads
    ``permeability: [1e-3]`` as ["1e-3"]: this reads it as YAML 1.2 does."""
    import jsonschema
    import yaml

    schema = yaml.safe_load(Path(schema_path).read_text() if schema_path else study_schema_text())
    for e in list(_with_context(jsonschema.Draft202012Validator(schema).iter_errors(config))):
        wanted = e.validator_value if isinstance(e.validator_value, list) else [e.validator_value]
        if e.validator == "type" and e.absolute_path and {"number", "integer"} & set(wanted) \
                and _number(e.instance) is not e.instance:
            *path, last = e.absolute_path
            node = config
            for p in path:
                node = node[p]
            node[last] = _number(e.instance)
    settings = (config.get("study") or {}).get("set") if isinstance(config.get("study"), dict) else None
    if isinstance(settings, dict):
        for k, v in settings.items():
            settings[k] = [_number(x) for x in v] if isinstance(v, list) else _number(v)
    return config


def config_errors(config: Mapping, schema_path: str | Path | None = None) -> str:
    """Every violation of the study schema, each starting with its dotted key."""
    import jsonschema
    import yaml

    from ..scene.config import describe_error

    schema = yaml.safe_load(Path(schema_path).read_text() if schema_path else study_schema_text())
    errs = sorted(jsonschema.Draft202012Validator(schema).iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    return "; ".join(describe_error(e) for e in errs[:5]) or "the config does not match its schema"


def axis_attrs(axis: str) -> dict:
    a = AXES[axis]
    return {"units": a.units, "long_name": a.long_name, "scene_key": a.key}
