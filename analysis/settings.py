"""The analysis' own settings, config/analysis.yaml, validated against its schema before any
dataset is read (an unknown key, a wrong type or a value out of range is refused, naming it),
by the same validator as every other config file (solver/config/schema.py)."""
from __future__ import annotations

import functools
from pathlib import Path

from solver.config.paths import CONFIG_DIR
from solver.config.schema import validated_file
from solver.errors import SceneError

SETTINGS = CONFIG_DIR / "analysis.yaml"
SettingsError = SceneError  # a refused settings file is a refused config file


@functools.lru_cache(maxsize=None)
def load(path: str = str(SETTINGS)) -> dict:
    return validated_file(Path(path), "analysis.schema.yaml") or {}
