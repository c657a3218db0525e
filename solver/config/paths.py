"""Where the project's configuration lives (config/ at the repository root)."""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CONFIG_DIR = REPO / "config"
SCHEMA_DIR = CONFIG_DIR / "schema"
SCENES_DIR = CONFIG_DIR / "scenes"
SCENE_SCHEMA = SCHEMA_DIR / "scene.schema.yaml"
CASES = CONFIG_DIR / "cases.yaml"
PROFILES = CONFIG_DIR / "profiles.yaml"
LADDER = CONFIG_DIR / "ladder.yaml"
BED_DEFAULTS = CONFIG_DIR / "bed.yaml"
CALIBRATION_TABLE = CONFIG_DIR / "calibration.yaml"
