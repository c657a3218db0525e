"""--set dotted.key=value overrides of a scene or any config mapping."""
from __future__ import annotations

import copy
from typing import Any

from ..errors import SceneError
from ..yamlio import YAMLError, read_yaml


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
    except YAMLError as exc:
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
