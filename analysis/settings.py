"""The analysis' own settings, config/analysis.yaml, validated against its schema before any
dataset is read (an unknown key, a wrong type or a value out of range is refused, naming it)."""
from __future__ import annotations

import functools
from pathlib import Path

import jsonschema
import yaml

ROOT = Path(__file__).resolve().parent.parent
SETTINGS = ROOT / "config" / "analysis.yaml"
SCHEMA = ROOT / "config" / "schema" / "analysis.schema.yaml"


class SettingsError(ValueError):
    pass


def validated(data: dict, where: str = str(SETTINGS)) -> dict:
    errors = sorted(jsonschema.Draft202012Validator(yaml.safe_load(SCHEMA.read_text())).iter_errors(data),
                    key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        key = ".".join(str(p) for p in e.path) or "(top level)"
        raise SettingsError(f"{where}: {key}: {e.message}")
    return data


@functools.lru_cache(maxsize=None)
def load(path: str = str(SETTINGS)) -> dict:
    return validated(yaml.safe_load(Path(path).read_text()) or {}, path)
