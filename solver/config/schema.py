"""JSON Schema validation of every config file, with refusals that name the key and what is
allowed, and the schemas' defaults filled in: a default lives in a schema and nowhere else
(`default_of` reads one for code that needs it).

Schemas refer to each other by file name (`$ref: scene.schema.yaml#/...`): profiles and ladder
variants name the forcing with the scene schema's own `particles.ibm` section."""
from __future__ import annotations

import copy
import functools
import math
from pathlib import Path
from typing import Any

import jsonschema
from referencing import Registry, Resource

from ..errors import SceneError
from .frozen import thaw
from .paths import SCENE_SCHEMA, SCHEMA_DIR
from ..yamlio import read_yaml_file


@functools.lru_cache(maxsize=None)
def _load(path: str) -> dict:
    return read_yaml_file(path)


def _shared_schema(path: Path | str) -> dict:
    """A schema by path or by file name in config/schema/, the one cached copy: read it, never
    change it (the validation's own look-ups through $ref, which run for every key of a scene)."""
    p = Path(path)
    if not p.is_absolute() and not p.exists():
        p = SCHEMA_DIR / p
    return _load(str(p.resolve()))


def load_schema(path: Path | str = SCENE_SCHEMA) -> dict:
    """A schema by path or by file name in config/schema/ (a fresh copy: callers may change it)."""
    return copy.deepcopy(_shared_schema(path))


@functools.lru_cache(maxsize=None)
def _registry() -> Registry:
    resources = [(p.name, Resource.from_contents(_load(str(p.resolve()))))
                 for p in sorted(SCHEMA_DIR.glob("*.schema.yaml"))]
    return Registry().with_resources(resources)


def _validator(schema: dict) -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(schema, registry=_registry())


def describe_allowed(schema: dict) -> str:
    if "enum" in schema:
        return "one of " + ", ".join(map(str, schema["enum"]))
    bits = []
    if "type" in schema:
        bits.append(str(schema["type"]))
    for k, op in (("exclusiveMinimum", ">"), ("minimum", ">="), ("exclusiveMaximum", "<"), ("maximum", "<=")):
        if k in schema:
            bits.append(f"{op} {schema[k]}")
    return " ".join(bits)


def format_error(err: jsonschema.ValidationError) -> str:
    """One refusal: the dotted key and what the schema allows there."""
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
        return f"{where} = {err.instance!r} is out of range; allowed: {describe_allowed(err.schema)}"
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


def problems(instance: Any, schema: dict, prefix: str = "") -> list[str]:
    """Every refusal of instance by schema, in key order, and every number that is not finite
    where the schema does not allow it (`non_finite`)."""
    errors = sorted(_validator(schema).iter_errors(instance), key=lambda e: list(map(str, e.absolute_path)))
    return [prefix + format_error(e) for e in errors] + [prefix + p for p in non_finite(instance, schema)]


def _resolved(sub: dict, root: dict) -> tuple[dict, dict]:
    """A subschema with its $ref followed (within the schema, '#/...', or into another schema
    file, 'name.schema.yaml#/...'), and the root its own references are relative to."""
    while isinstance(sub, dict) and "$ref" in sub:
        where, _, pointer = sub["$ref"].partition("#")
        if where:
            root = _shared_schema(where)
        node = root
        for part in filter(None, pointer.split("/")):
            node = node[part]
        sub = node
    return (sub if isinstance(sub, dict) else {}), root


def non_finite(instance: Any, schema: dict, path: str = "", root: dict | None = None) -> list[str]:
    """JSON Schema's ranges let NaN through (every comparison with it is false), and infinity
    through any one-sided range: so every number of a config must be finite, NaN never allowed,
    an infinity only where its key's schema says `x-infinite: true` (a friction coefficient,
    'always sticking'). JSON Schema's integers also admit 100.0; a float where the schema wants an
    integer is refused too. Returns the refusals, each naming the key."""
    root = schema if root is None else root
    schema, root = _resolved(schema, root)
    out = []
    if isinstance(instance, float) and math.isfinite(instance) and schema.get("type") == "integer":
        # JSON Schema counts 100.0 as an integer; a count of steps or nodes given so is a slip
        out.append(f"'{path}' = {instance!r} must be an integer (write {int(instance)})" if instance.is_integer()
                   else f"'{path}' = {instance!r} must be an integer")
    elif isinstance(instance, float) and not math.isfinite(instance):
        if math.isnan(instance) or not schema.get("x-infinite"):
            where = f"'{path}'" if path else "the value"
            out.append(f"{where} = {instance!r} is not a finite number; allowed: {describe_allowed(schema) or 'a number'},"
                       f" finite")
    elif isinstance(instance, dict):
        props, extra = schema.get("properties", {}), schema.get("additionalProperties")
        for k, v in instance.items():
            sub = props.get(k, extra if isinstance(extra, dict) else {})
            out += non_finite(v, sub, f"{path}.{k}" if path else str(k), root)
    elif isinstance(instance, list):
        items = schema.get("items")
        for i, v in enumerate(instance):
            out += non_finite(v, items if isinstance(items, dict) else {}, f"{path}.{i}" if path else str(i), root)
    return out


def validate_structure(instance: Any, schema: dict | None = None) -> dict:
    """Validate, fill the defaults, and validate again (the defaults must be valid too: this
    guards the schema); raises SceneError with every problem."""
    schema = load_schema() if schema is None else schema
    found = problems(instance, schema)
    if found:
        raise SceneError(found)
    filled = fill_defaults(copy.deepcopy(instance), schema)
    found = problems(filled, schema)
    if found:
        raise SceneError(found)
    return filled


def validated_file(path: Path, schema_name: str) -> dict:
    """A config file checked against its schema (defaults not filled); refusals name the file."""
    data = read_yaml_file(path)
    found = problems(data, load_schema(schema_name), prefix=f"{Path(path).name}: ")
    if found:
        raise SceneError(found)
    return data


def subschema(dotted: str, schema: dict | None = None) -> dict:
    """The schema of a dotted key ('particles.ibm.iterations') of the scene schema."""
    node = load_schema() if schema is None else schema
    for part in dotted.split("."):
        node = node["properties"][part]
    return node


def default_of(dotted: str, schema: dict | None = None):
    """The schema's default of a dotted key: the one place that default is written."""
    return copy.deepcopy(subschema(dotted, schema)["default"])


def section_defaults(dotted: str, given: dict | None = None) -> dict:
    """A section of the scene ('particles.ibm') with what `given` sets and the schema's
    defaults for the rest, validated."""
    sub = subschema(dotted)
    given = thaw(given or {})  # a loaded scene's section is read-only (config/frozen.py)
    found = problems(given, sub, prefix=f"'{dotted}': ")
    if found:
        raise SceneError(found)
    return fill_defaults(given, sub)
