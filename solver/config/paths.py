"""The project's configuration files, by name, in the folder solver.config_root finds (config/ in a
checkout, the shipped copy in a wheel, or $DERKSEN_CONFIG)."""
from __future__ import annotations

from ..config_root import CONFIG_DIR, REPO

__all__ = ["REPO", "CONFIG_DIR", "SCHEMA_DIR", "SCENES_DIR", "SCENE_SCHEMA", "CASES", "PROFILES", "LADDER",
           "BED_DEFAULTS", "CALIBRATION_TABLE"]

SCHEMA_DIR = CONFIG_DIR / "schema"
SCENES_DIR = CONFIG_DIR / "scenes"
SCENE_SCHEMA = SCHEMA_DIR / "scene.schema.yaml"
CASES = CONFIG_DIR / "cases.yaml"
PROFILES = CONFIG_DIR / "profiles.yaml"
LADDER = CONFIG_DIR / "ladder.yaml"
BED_DEFAULTS = CONFIG_DIR / "bed.yaml"
CALIBRATION_TABLE = CONFIG_DIR / "calibration.yaml"
