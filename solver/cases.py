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
reported from it (solver/contract/measures.py).
"""
from __future__ import annotations

import copy
import math

from .config.catalogue import PHYSICS_KEYS, load_cases, load_profiles  # noqa: F401  (the config readers, re-exported)
from .errors import SceneError

def get(name: str, table: dict, what: str):
    if name not in table:
        raise SceneError(f"unknown {what} {name!r}; allowed: {', '.join(table)}")
    return table[name]


def bed_config_overrides(case: dict, profile: dict) -> list[str]:
    """--set overrides of config/bed.yaml for the case's bed."""
    return [f"seed={case['bed_seed']}", f"extra_layers={case['extra_layers']}",
            f"L_over_a={profile['L_over_a']}", f"W_over_a={profile['W_over_a']}"]


LAYER_THICKNESS = 1.7  # radii: 44 spheres on 20a x 10a at the bed's phi ~ 0.55


def run_window(case: dict, prof: dict) -> tuple[float, float]:
    """(start of the averages, run length) in time steps, each the larger of its two time scales:
    the start max(average_from / gamma, average_from_viscous a^2/nu), the window after it
    max((run - average_from) / gamma, window_viscous a^2/nu). The paper: "It then takes
    approximately 30 a^2/nu (~ 4/gamma0 with the default computational settings) for the liquid
    momentum to penetrate down to the granular bed" (Sec. IV A); at Re 0.6 that is 18/gamma, so a
    length in 1/gamma alone would average before the flow has reached the bed."""
    a, nu = float(prof["a"]), float(prof["nu"])
    gamma = case["Re"] * nu / a**2
    t_visc = a * a / nu
    start = max(prof["average_from"] / gamma, prof["average_from_viscous"] * t_visc)
    window = max((prof["run"] - prof["average_from"]) / gamma, prof["window_viscous"] * t_visc)
    return start, start + window


def run_steps(case: dict, prof: dict) -> tuple[int, int]:
    """(steps, sampling interval) of a case at a profile: the run length of run_window, in whole
    sampling intervals of the profile's samples over it."""
    steps = int(math.ceil(run_window(case, prof)[1]))
    interval = max(1, steps // prof["samples"])
    return interval * int(math.ceil(steps / interval)), interval


def scaled_window_steps(case: dict, prof: dict, factor: float) -> int:
    """Steps of a run whose averaging window is `factor` times the profile's (run_window), in
    whole sampling intervals of the profile's run (config/trade.yaml's window_factor)."""
    start, end = run_window(case, prof)
    _, interval = run_steps(case, prof)
    return interval * int(math.ceil((start + factor * (end - start)) / interval))


# the keys of a profile that say how long a run is and how it is sampled (in 1/gamma and a^2/nu,
# so they carry over between resolutions)
LENGTH_KEYS = ("run", "average_from", "average_from_viscous", "window_viscous", "samples", "snapshots", "checkpoints")


def with_lengths(prof: dict, other: dict) -> dict:
    """`prof`'s numerics (resolution, box, forcing, precision) run for `other`'s lengths: the
    trade of resolution at a fixed run length (config/trade.yaml's lengths_of)."""
    return {**copy.deepcopy(prof), **{k: copy.deepcopy(other[k]) for k in LENGTH_KEYS}}


def case_profile(profile_name: str, lengths_of: str | None = None) -> dict:
    """A profile of config/profiles.yaml, with the run lengths of `lengths_of` where given."""
    profiles = load_profiles()
    prof = get(profile_name, profiles, "profile")
    return with_lengths(prof, get(lengths_of, profiles, "profile")) if lengths_of else prof


def case_scene(case_name: str, profile_name: str, bed_path: str, bed_height: float,
               lengths_of: str | None = None) -> dict:
    """The scene of a case at a profile, on the bed dataset at bed_path whose bed height (mean
    centre height of the top spheres, in radii) is bed_height; with `lengths_of`, for the run
    lengths of that profile instead of its own."""
    case = get(case_name, load_cases(), "case")
    prof = case_profile(profile_name, lengths_of)
    a, nu = float(prof["a"]), float(prof["nu"])
    nx = round(prof["L_over_a"] * a)
    ny = round(prof["W_over_a"] * a)
    nz = round((prof["H_over_a"] + LAYER_THICKNESS * case["extra_layers"]) * a)
    gamma = case["Re"] * nu / a**2
    h_top = (bed_height + 1.0) * a
    u0 = gamma * (nz - h_top)
    rr = case["density_ratio"]
    g = nu * gamma / (case["theta"] * (rr - 1.0) * 2.0 * a)
    steps, interval = run_steps(case, prof)
    snaps = prof["snapshots"]
    cps = prof["checkpoints"]
    return {
        "name": f"{case_name}@{profile_name}" + (f",lengths={lengths_of}" if lengths_of else ""),
        "description": f"case {case_name} of Derksen (2011) at the {profile_name} profile; targets theta = "
                       f"{case['theta']}, Re = {case['Re']}",
        "domain": {"nx": nx, "ny": ny, "nz": nz},
        "boundaries": {"z": "walls"},
        "walls": {"bottom": {"velocity": [0.0, 0.0]}, "top": {"velocity": [u0, 0.0]}},
        "fluid": {"nu": nu, **_given(prof, "dtype")},
        "particles": {
            "radius": a, "density_ratio": rr, "gravity": [0.0, 0.0, -g],
            "ibm": copy.deepcopy(prof.get("ibm", {})),
            "bed": {"path": str(bed_path)},
            "collisions": {"enabled": True, "restitution": case["restitution"], "friction": case["friction"]},
            "lubrication": {"enabled": bool(case["lubrication"]), "delta": lubrication_delta(case, prof),
                            "eps": case["eps"]},
        },
        "diagnostics": {"profiles": True, "average_from": int(run_window(case, prof)[0]),
                        "snapshot_interval": interval * max(1, steps // interval // snaps) if snaps else 0},
        "checkpoint": {"interval": interval * max(1, steps // interval // cps) if cps else 0,
                       "keep_final": bool(cps and prof.get("keep_final_checkpoint", False))},
        "run": {"steps": steps, "shear_rate_nominal": gamma},
        "output": {"interval": interval},
        "limits": _given(prof, "mach_max"),
    }


def lubrication_delta(case: dict, prof: dict) -> float:
    """The case's lubrication cutoff delta (radii), raised to the profile's lubrication_delta_min
    lattice spacings where it sets one. The paper switches lubrication off where "the LBM can
    accurately account for the hydrodynamic interaction between the spheres (typically if
    s > Delta)" and uses "delta = 0.2a" at a = 6, i.e. 1.2 spacings (Sec. III); on a coarse grid
    the same 0.2a falls below the gap the lattice resolves, so that gaps in between would get
    neither resolved nor modelled lubrication."""
    if "lubrication_delta_min" not in prof:
        return case["delta"]
    return max(float(case["delta"]), prof["lubrication_delta_min"] / float(prof["a"]))


def _given(prof: dict, key: str) -> dict:
    """{key: value} where the profile sets the scene key, {} where the scene schema's default holds."""
    return {key: prof[key]} if key in prof else {}
