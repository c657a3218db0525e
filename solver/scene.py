"""Load, override and validate a scene (one YAML file = one simulation).

Validation has two layers, both run before any step:
1. structure: the JSON Schema in config/schema/scene.schema.yaml (unknown keys, types, ranges);
2. physics: what the values imply (relaxation time, expected Mach number, memory), in
   `physics_problems`.
Every refusal names the dotted key and what is allowed.
"""
from __future__ import annotations

import copy
import math
import os
import re
from dataclasses import dataclass, asdict
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from . import units
from .errors import SceneError
from .lattice import BYTES_PER_CELL

CONFIG_DIR = Path(__file__).resolve().parent.parent / "config"
SCHEMA_PATH = CONFIG_DIR / "schema" / "scene.schema.yaml"
SCENES_DIR = CONFIG_DIR / "scenes"


class _Loader(yaml.SafeLoader):
    """YAML loader that reads 1e-5 as a number (YAML 1.2), where PyYAML's 1.1 rules need 1.0e-5."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                |\.[0-9_]+(?:[eE][-+][0-9]+)?
                |[-+]?\.(?:inf|Inf|INF)
                |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def read_yaml(text_or_stream):
    return yaml.load(text_or_stream, Loader=_Loader)


def load_schema(path: Path = SCHEMA_PATH) -> dict:
    with open(path) as fh:
        return read_yaml(fh)


# ----------------------------------------------------------------------------- overrides
def parse_override(text: str) -> tuple[str, Any]:
    """'fluid.nu=0.05' -> ('fluid.nu', 0.05); the value is read as YAML ('[1, 2]', 'true', ...)."""
    if "=" not in text:
        raise SceneError(f"--set {text!r}: expected dotted.key=value")
    key, raw = text.split("=", 1)
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise SceneError(f"--set {text!r}: empty key")
    try:
        value = read_yaml(raw) if raw.strip() else ""
    except yaml.YAMLError as exc:
        raise SceneError(f"--set {key}: value {raw!r} is not valid YAML ({exc.problem})") from None
    return key, value


def apply_overrides(scene: dict, overrides: list[str] | None) -> dict:
    """Set dotted keys; a numeric part indexes a list (particles.spheres.0.position=[1, 2, 3])."""
    scene = copy.deepcopy(scene)
    for text in overrides or []:
        key, value = parse_override(text)
        node = scene
        parts = key.split(".")
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            where = ".".join(parts[: i + 1])
            if isinstance(node, list):
                if not (part.isdigit() and int(part) < len(node)):
                    raise SceneError(f"--set {key}: '{'.'.join(parts[:i])}' is a list of {len(node)}; "
                                     f"'{part}' is not an index of it")
                if last:
                    node[int(part)] = value
                else:
                    node = node[int(part)]
                continue
            if not isinstance(node, dict):
                raise SceneError(f"--set {key}: '{'.'.join(parts[:i])}' is not a section")
            if last:
                node[part] = value
            else:
                node = node.setdefault(part, {})
                if not isinstance(node, (dict, list)):
                    raise SceneError(f"--set {key}: '{where}' is not a section")
    return scene


# ----------------------------------------------------------------------------- structure
def _describe_allowed(schema: dict) -> str:
    if "enum" in schema:
        return "one of " + ", ".join(map(str, schema["enum"]))
    bits = []
    if "type" in schema:
        bits.append(str(schema["type"]))
    for k, op in (("exclusiveMinimum", ">"), ("minimum", ">="), ("exclusiveMaximum", "<"), ("maximum", "<=")):
        if k in schema:
            bits.append(f"{op} {schema[k]}")
    return " ".join(bits)


def _format_error(err: jsonschema.ValidationError) -> str:
    path = ".".join(str(p) for p in err.absolute_path)
    where = f"'{path}'" if path else "the scene"
    v = err.validator
    if v == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        keys = ", ".join(f"'{path + '.' if path else ''}{k}'" for k in extra)
        return f"unknown key {keys}; allowed in {where}: {', '.join(allowed)}"
    if v == "required":
        missing = err.message.split("'")[1] if "'" in err.message else err.message
        sub = err.schema.get("properties", {}).get(missing, {})
        desc = f" ({sub['description']})" if "description" in sub else ""
        return f"missing key '{(path + '.') if path else ''}{missing}'{desc}"
    if v == "type":
        return f"{where} must be of type {err.validator_value}, got {err.instance!r}"
    if v == "enum":
        return f"{where} = {err.instance!r} is not allowed; allowed: {', '.join(map(str, err.validator_value))}"
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return f"{where} = {err.instance!r} is out of range; allowed: {_describe_allowed(err.schema)}"
    if v in ("minItems", "maxItems"):
        n = err.schema.get("minItems"), err.schema.get("maxItems")
        return f"{where} must be a list of {n[0]} to {n[1]} items, got {err.instance!r}"
    return f"{where}: {err.message}"


def fill_defaults(instance: dict, schema: dict) -> dict:
    """Insert the schema's defaults for missing keys, recursively (objects given as {} get
    their own defaults filled too)."""
    for key, sub in schema.get("properties", {}).items():
        if key not in instance and "default" in sub:
            instance[key] = copy.deepcopy(sub["default"])
        if isinstance(instance.get(key), dict) and sub.get("type") == "object":
            fill_defaults(instance[key], sub)
        if isinstance(instance.get(key), list) and sub.get("items", {}).get("type") == "object":
            for item in instance[key]:
                if isinstance(item, dict):
                    fill_defaults(item, sub["items"])
    return instance


def validate_structure(scene: Any, schema: dict | None = None) -> dict:
    schema = schema or load_schema()
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(scene), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        raise SceneError([_format_error(e) for e in errors])
    scene = fill_defaults(copy.deepcopy(scene), schema)
    errors = list(validator.iter_errors(scene))  # defaults must be valid too: guards the schema
    if errors:
        raise SceneError([_format_error(e) for e in errors])
    return scene


# ----------------------------------------------------------------------------- physics
@dataclass(frozen=True)
class SceneInfo:
    """What a scene implies, for `check` and for the dataset attributes."""

    cells: int
    steps: int
    tau: float
    tau_minus: float
    magic: float
    mach_expected: float
    mach_source: str
    memory_bytes: int

    def as_dict(self) -> dict:
        return asdict(self)


def _relaxation(scene: dict) -> tuple[float, float, float]:
    tau = units.tau_from_nu(scene["fluid"]["nu"])
    if scene["fluid"]["collision"] == "bgk":
        return tau, tau, units.bgk_magic(tau)
    magic = scene["fluid"]["magic"]
    return tau, units.trt_tau_minus(tau, magic), magic


def expected_speed(scene: dict) -> tuple[float, str]:
    """The largest fluid speed the scene can be expected to reach, and where it comes from."""
    cands = [(0.0, "fluid at rest")]
    walls = scene["boundaries"]["z"] == "walls"
    if walls:
        for side in ("bottom", "top"):
            ux, uy = scene["walls"][side]["velocity"]
            cands.append((math.hypot(ux, uy), f"{side} wall speed"))
    init = scene["initial"]
    if init["kind"] == "taylor_green":
        cands.append((init["amplitude"], "Taylor-Green amplitude"))
    g = scene["body_force"]
    gpar = math.hypot(g[0], g[1])
    if gpar > 0:
        if walls:
            nz, nu = scene["domain"]["nz"], scene["fluid"]["nu"]
            cands.append((gpar * nz**2 / (8 * nu), "Poiseuille centre-line speed g H^2 / (8 nu)"))
        else:
            cands.append((gpar * scene["run"]["steps"], "free acceleration g t of a periodic box"))
    if not walls and abs(g[2]) > 0:
        cands.append((abs(g[2]) * scene["run"]["steps"], "free acceleration g t of a periodic box"))
    from .particles import expected_speed as sphere_speed

    cands.append(sphere_speed(scene))
    return max(cands, key=lambda c: c[0])


def scene_info(scene: dict) -> SceneInfo:
    d = scene["domain"]
    cells = d["nx"] * d["ny"] * d["nz"]
    tau, tau_m, magic = _relaxation(scene)
    speed, source = expected_speed(scene)
    nbytes = BYTES_PER_CELL[scene["fluid"]["dtype"]] * cells + 4 * 8 * cells  # 2 lattices + moments
    if scene.get("particles"):
        nbytes += (3 + 3) * 8 * cells + cells  # force field, u* at the supports, support mask
    return SceneInfo(cells, scene["run"]["steps"], tau, tau_m, magic, units.mach(speed), source, nbytes)


def physics_problems(scene: dict) -> list[str]:
    info = scene_info(scene)
    lim = scene["limits"]
    problems = []
    if info.tau <= lim["tau_min"]:
        nu_min = units.nu_from_tau(lim["tau_min"])
        problems.append(
            f"'fluid.nu' = {scene['fluid']['nu']} gives tau = {info.tau:.6g}, at or below "
            f"limits.tau_min = {lim['tau_min']}; allowed: fluid.nu > {nu_min:.6g}")
    if info.tau_minus <= 0.5 + 1e-12:
        problems.append(f"'fluid.magic' = {info.magic} gives tau_minus = {info.tau_minus:.6g}; allowed: tau_minus > 0.5")
    if info.mach_expected > lim["mach_max"]:
        problems.append(
            f"expected Mach number {info.mach_expected:.3g} ({info.mach_source}) exceeds "
            f"'limits.mach_max' = {lim['mach_max']}; lower the speed or refine the lattice")
    if lim["mach_abort"] < lim["mach_max"]:
        problems.append(f"'limits.mach_abort' = {lim['mach_abort']} is below 'limits.mach_max' = {lim['mach_max']}")
    init = scene["initial"]
    if init["kind"] == "taylor_green":
        d = scene["domain"]
        if scene["boundaries"]["z"] != "periodic":
            problems.append("'initial.kind' = taylor_green needs 'boundaries.z' = periodic")
        if d["nx"] != d["nz"]:
            problems.append(f"'initial.kind' = taylor_green needs nx == nz, got {d['nx']} and {d['nz']}")
    if init["kind"] == "random" and not init["amplitude"] < 0.5:
        problems.append(f"'initial.amplitude' = {init['amplitude']} for random density noise; allowed: < 0.5")
    if init["kind"] == "shear" and scene["boundaries"]["z"] != "walls":
        problems.append("'initial.kind' = shear needs 'boundaries.z' = walls (the profile runs between them)")
    from .particles import scene_problems

    problems.extend(scene_problems(scene))
    avail = _available_memory()
    if avail and info.memory_bytes > 0.8 * avail:
        problems.append(
            f"the domain needs {info.memory_bytes / 2**30:.2f} GiB, more than 80% of the "
            f"{avail / 2**30:.1f} GiB this machine has; shrink 'domain' or use fluid.dtype = float32")
    return problems


def _available_memory() -> int | None:
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return None


# ----------------------------------------------------------------------------- entry points
def resolve_scene_path(name_or_path: str | os.PathLike) -> Path:
    """A path, or the name of a shipped scene in config/scenes/."""
    p = Path(name_or_path)
    if p.exists():
        return p
    shipped = SCENES_DIR / f"{p.name}.yaml" if not p.suffix else SCENES_DIR / p.name
    if shipped.exists():
        return shipped
    raise SceneError(f"scene file {str(name_or_path)!r} not found (shipped scenes: "
                     + ", ".join(sorted(s.stem for s in SCENES_DIR.glob("*.yaml"))) + ")")


def load_scene(source: str | os.PathLike | dict, overrides: list[str] | None = None) -> dict:
    """Read (path or dict), apply --set overrides, validate structure and physics; returns the
    complete scene with defaults filled. Raises SceneError with every problem found."""
    if isinstance(source, dict):
        raw = copy.deepcopy(source)
    else:
        path = resolve_scene_path(source)
        try:
            with open(path) as fh:
                raw = read_yaml(fh)
        except yaml.YAMLError as exc:
            raise SceneError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(raw, dict):
        raise SceneError("a scene must be a YAML mapping of sections")
    raw = apply_overrides(raw, overrides)
    scene = validate_structure(raw)
    problems = physics_problems(scene)
    if problems:
        raise SceneError(problems)
    return scene


def dump_scene(scene: dict) -> str:
    return yaml.safe_dump(scene, sort_keys=False)
