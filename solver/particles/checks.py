"""What a scene's spheres imply and what makes them impossible, checked before any step: overlaps,
walls, the box, collisions' requirements, the calibration entry; and the largest
surface speed they can reach (for the Mach check). Imports no compute (tests/architecture)."""
from __future__ import annotations

import os

import numpy as np

from ..calibration.table import a_g_for_scene
from ..config.enums import SphereKind
from ..config.settings import Forcing
from ..errors import SceneError


def expected_speed(scene: dict) -> tuple[float, str]:
    """Largest sphere-surface speed a scene implies: prescribed |u| + a |w|, and for free spheres
    under gravity the Stokes settling velocity (2/9)(rho_p/rho - 1) g a^2 / nu."""
    p = scene.get("particles")
    if not p:
        return 0.0, "no spheres"
    a = p["radius"]
    best = (0.0, "spheres at rest")
    for i, s in enumerate(p.get("spheres") or []):
        if s["kind"] == "fixed":
            continue
        speed = float(np.linalg.norm(s["velocity"]) + a * np.linalg.norm(s["angular_velocity"]))
        if speed > best[0]:
            best = (speed, f"surface speed of particles.spheres[{i}]")
    g = float(np.linalg.norm(p["gravity"]))
    if g > 0 and (p.get("bed") or any(s["kind"] == "free" for s in p["spheres"])):
        us = 2.0 / 9.0 * (p["density_ratio"] - 1.0) * g * a * a / scene["fluid"]["nu"]
        if us > best[0]:
            best = (us, "Stokes settling velocity of the free spheres")
    return best


def scene_problems(scene, bed) -> list[str]:
    """What makes a scene's spheres impossible: overlaps with each other or with the walls,
    centres outside the domain, a missing calibration entry (too light free spheres are the
    measured envelope's: solver/envelope.py). `bed`: the scene's bed dataset as load_scene read it
    (solver/particles/layout.py: read_bed; None where the scene has none or its file is missing)."""
    p = scene.get("particles")
    if not p:
        return []
    problems = []
    d = scene["domain"]
    L = np.array([d["nx"], d["ny"], d["nz"]], dtype=float)
    a = p["radius"]
    walls = scene["boundaries"]["z"] == "walls"
    if bool(p.get("bed")) == bool(p.get("spheres")):
        return problems + ["'particles': give exactly one of 'spheres' (a list) and 'bed' (a bed dataset)"]
    if p.get("bed"):
        path = p["bed"]["path"]
        if not os.path.exists(path):
            return problems + [f"'particles.bed.path' = {path!r}: no such file (make one with python -m solver bed -o {path})"]
        x, kinds, attrs = bed
        for key, n, name in (("L_over_a", L[0], "nx"), ("W_over_a", L[1], "ny")):
            if abs(float(attrs[key]) * a - n) > 1e-6:
                problems.append(f"the bed is {attrs[key]:g} radii long in {name[1]} but 'domain.{name}' = {n:g} is not "
                                f"{attrs[key]:g} x particles.radius = {float(attrs[key]) * a:g}")
        kinds = [SphereKind(k).label for k in kinds]
    else:
        x = np.array([s["position"] for s in p["spheres"]], dtype=float)
        kinds = [s["kind"] for s in p["spheres"]]
    for i, xi in enumerate(x):
        # periodic directions take any coordinate; between walls the sphere must fit
        if walls and not (a - 1e-9 <= xi[2] <= L[2] - a + 1e-9):
            problems.append(f"'particles.spheres[{i}].position' z = {xi[2]:g} puts the sphere through a wall; "
                            f"allowed: {a:g} <= z <= {L[2] - a:g} (radius {a:g}, nz = {L[2]:g})")
    if 2 * a >= min(L[0], L[1]) or (not walls and 2 * a >= L[2]):
        problems.append(f"'particles.radius' = {a:g} does not fit the periodic box (diameter must be below the box side)")
    per = [0, 1] + ([] if walls else [2])
    for i in range(len(x) - 1):
        # one row of the distance matrix at a time: memory O(n), any periodicity
        r = x[i + 1:] - x[i]
        for dim in per:
            r[:, dim] -= L[dim] * np.round(r[:, dim] / L[dim])
        dist = np.sqrt((r**2).sum(axis=1))
        k = int(np.argmin(dist))
        if dist[k] < 2 * a * (1 - 1e-8):
            problems.append(f"'particles.spheres[{i}]' and '[{i + 1 + k}]' overlap: centre distance "
                            f"{dist[k]:.4g} < 2a = {2 * a:g}")
            break
    if p["collisions"]["enabled"] and "prescribed" in kinds:
        problems.append("'particles.collisions.enabled' with prescribed spheres: collisions need free and fixed spheres only")
    if p["collisions"]["enabled"] and not walls:
        problems.append("'particles.collisions.enabled' needs 'boundaries.z' = walls")
    try:
        a_g_for_scene(scene)
    except SceneError as exc:
        problems.extend(f"'particles.radius': {m}" for m in exc.problems)
    return problems


def scene_warnings(scene: dict) -> list[str]:
    """What a runnable scene with spheres should be told: a sphere whose forcing reaches its own
    periodic image (its supports span 2 a_g + m nodes, more than a periodic side), so that its
    surface points force the fluid of their own image too."""
    p = scene.get("particles")
    if not p:
        return []
    try:
        a_g = a_g_for_scene(scene)
    except SceneError:
        return []  # refused elsewhere
    span = 2 * a_g + Forcing.of_scene(scene).delta.support
    d = scene["domain"]
    sides = [("nx", d["nx"]), ("ny", d["ny"])] + ([("nz", d["nz"])] if scene["boundaries"]["z"] == "periodic" else [])
    return [f"'domain.{k}' = {n} is below a sphere's forcing span 2 a_g + m = {span:.3g}: each sphere forces its own "
            f"periodic image" for k, n in sides if n < span]
