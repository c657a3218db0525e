"""The paper's cases (config/cases.yaml) at a fidelity profile (config/profiles.yaml), as scenes.

A case names physics (target Shields and Reynolds numbers, density ratio, collision and
lubrication settings, which bed); a profile names numerics (resolution a, viscosity, domain,
run length, averaging window, precision). The scene they make:
- the nominal shear rate gamma_n = Re nu / a^2 (Re = gamma a^2 / nu, paper Sec. II);
- the top wall speed u0 = gamma_n (H - h_top), h_top = (bed height + a) the bed's top surface,
  so that the free liquid layer above the bed sees gamma_n;
- gravity from the target Shields number with the nominal shear rate,
  g = nu gamma_n / (theta (rho_p/rho - 1) 2a)   (theta = rho nu gamma / (g (rho_p - rho) 2a));
- one layer more or less (B+, B-) raises or lowers H by the layer's thickness, so that the
  liquid layer above the bed keeps its thickness, as in the paper (Sec. IV B).
The shear rate the bed actually sees, gamma0, is measured in the run, and Re and theta are
reported from it (solver/simulation.py).
"""
from __future__ import annotations

import copy
import math
from pathlib import Path

import jsonschema

from .errors import SceneError
from .scene import CONFIG_DIR, _format_error, load_schema, read_yaml

CASES = CONFIG_DIR / "cases.yaml"
PROFILES = CONFIG_DIR / "profiles.yaml"


def _validated(path: Path, schema_name: str) -> dict:
    with open(path) as fh:
        data = read_yaml(fh)
    errors = list(jsonschema.Draft202012Validator(load_schema(CONFIG_DIR / "schema" / schema_name)).iter_errors(data))
    if errors:
        raise SceneError([f"{path.name}: {_format_error(e)}" for e in errors])
    return data


def load_cases(path: Path = CASES) -> dict:
    """Every case with its defaults filled in; `same_as` entries resolve to their case's
    settings (keeping their own figures)."""
    data = _validated(Path(path), "cases.schema.yaml")
    out = {}
    for name, c in data["cases"].items():
        base = c
        if "same_as" in c:
            if c["same_as"] not in data["cases"]:
                raise SceneError(f"cases.yaml: '{name}.same_as' = {c['same_as']!r} is not a case")
            base = {**data["cases"][c["same_as"]], "figures": c.get("figures", [])}
        merged = {**copy.deepcopy(data["defaults"]), **base, "name": name}
        if "same_as" in c:
            merged["same_as"] = c["same_as"]
        for key in ("theta", "Re"):
            if key not in merged:
                raise SceneError(f"cases.yaml: case {name!r} has no '{key}'")
        out[name] = merged
    return out


def load_profiles(path: Path = PROFILES) -> dict:
    return _validated(Path(path), "profiles.schema.yaml")["profiles"]


def profile_forcing(p: dict) -> dict:
    """The direct forcing a profile (or a ladder variant) names, with the defaults of
    profiles.schema.yaml: keyword arguments of SphereBoundary and calibration.a_g_for."""
    return {"iterations": int(p.get("iterations", 3)), "scaling": p.get("scaling", "none"),
            "fraction": float(p.get("fraction", 0.9))}


def get(name: str, table: dict, what: str):
    if name not in table:
        raise SceneError(f"unknown {what} {name!r}; allowed: {', '.join(table)}")
    return table[name]


def bed_config_overrides(case: dict, profile: dict) -> list[str]:
    """--set overrides of config/bed.yaml for the case's bed."""
    return [f"seed={case['bed_seed']}", f"extra_layers={case['extra_layers']}",
            f"L_over_a={profile['L_over_a']}", f"W_over_a={profile['W_over_a']}"]


LAYER_THICKNESS = 1.7  # radii: 44 spheres on 20a x 10a at the bed's phi ~ 0.55


def case_scene(case_name: str, profile_name: str, bed_path: str, bed_height: float) -> dict:
    """The scene of a case at a profile, on the bed dataset at bed_path whose bed height (mean
    centre height of the top spheres, in radii) is bed_height."""
    case = get(case_name, load_cases(), "case")
    prof = get(profile_name, load_profiles(), "profile")
    a, nu = float(prof["a"]), float(prof["nu"])
    nx = round(prof["L_over_a"] * a)
    ny = round(prof["W_over_a"] * a)
    nz = round((prof["H_over_a"] + LAYER_THICKNESS * case["extra_layers"]) * a)
    gamma = case["Re"] * nu / a**2
    h_top = (bed_height + 1.0) * a
    u0 = gamma * (nz - h_top)
    rr = case["density_ratio"]
    g = nu * gamma / (case["theta"] * (rr - 1.0) * 2.0 * a)
    steps = int(math.ceil(prof["run"] / gamma))
    interval = max(1, steps // prof["samples"])
    steps = interval * int(math.ceil(steps / interval))
    snaps = prof.get("snapshots", 0)
    cps = prof.get("checkpoints", 0)
    return {
        "name": f"{case_name}@{profile_name}",
        "description": f"case {case_name} of Derksen (2011) at the {profile_name} profile; targets theta = "
                       f"{case['theta']}, Re = {case['Re']}",
        "domain": {"nx": nx, "ny": ny, "nz": nz},
        "boundaries": {"z": "walls"},
        "walls": {"bottom": {"velocity": [0.0, 0.0]}, "top": {"velocity": [u0, 0.0]}},
        "fluid": {"nu": nu, "dtype": prof.get("dtype", "float64")},
        "particles": {
            "radius": a, "density_ratio": rr, "gravity": [0.0, 0.0, -g],
            "ibm": profile_forcing(prof),
            "bed": {"path": str(bed_path)},
            "collisions": {"enabled": True, "restitution": case["restitution"], "friction": case["friction"]},
            "lubrication": {"enabled": bool(case["lubrication"]), "delta": case["delta"], "eps": case["eps"]},
        },
        "diagnostics": {"profiles": True, "average_from": int(prof["average_from"] / gamma),
                        "snapshot_interval": interval * max(1, steps // interval // snaps) if snaps else 0},
        "checkpoint": {"interval": interval * max(1, steps // interval // cps) if cps else 0},
        "run": {"steps": steps, "shear_rate_nominal": gamma},
        "output": {"interval": interval},
        "limits": {"mach_max": prof.get("mach_max", 0.3)},
    }
