"""The error a rung of the fidelity ladder carries (config/profiles.yaml; measure in config/ladder.yaml).

A rung sets the resolution a, the viscosity and the direct-forcing iterations. Its hydrodynamic
radius is calibrated in one dilute array (box side 4a, solids fraction 0.065; solver/calibration.py),
so the drag there is right by construction. Inside the bed the spheres are far closer (phi =
0.52-0.58, paper Sec. IV A: about 0.52), and what decides the flow through and over it is the
drag at such packing: few lattice nodes between neighbouring surfaces, and the velocity that
leaks through a surface forced in too few passes, both lower it. The measure: the drag on a
fixed sphere of hydrodynamic radius a in simple cubic arrays of period L = round(box a), in creeping
flow (quasi-steady method of solver/calibration.py), against Sangani & Acrivos (1982, full series
of their Eq. (60)) at the nominal a, F / (6 pi mu a U K(2a/L)) - 1.
"""
from __future__ import annotations

import math
from pathlib import Path

from . import analytic
from .calibration import a_g_for, measure_quasi_steady
from .scene import CONFIG_DIR

LADDER = CONFIG_DIR / "ladder.yaml"


def load_measure(path: Path = LADDER) -> dict:
    from .cases import _validated

    m = _validated(Path(path), "ladder.schema.yaml")
    m.setdefault("variants", [])
    return m


def array_drag_errors(a, nu=0.1, iterations=3, kernel="roma3", dtype="float64", spacing=0.7,
                      boxes=(4.0, 3.0, 7 / 3), re_p=0.01, relax_times=16.0) -> list[dict]:
    """Relative drag error of a calibrated sphere (hydrodynamic radius a) in simple cubic arrays
    of period round(box * a), one row per box (module docstring)."""
    a_g = a_g_for(a, nu, kernel, dtype, iterations=iterations, spacing=spacing)
    rows = []
    for box in boxes:
        L = int(round(box * a))
        m = measure_quasi_steady(a_g, L, a, nu, kernel, dtype, iterations, spacing, re_p=re_p,
                                 relax_times=relax_times)
        K = analytic.sangani_acrivos_K
        err = m["a"] * float(K(2 * m["a"] / L)) / (a * float(K(2 * a / L))) - 1.0
        rows.append({"a": float(a), "nu": float(nu), "iterations": int(iterations), "dtype": dtype, "L": L,
                     "phi": 4 * math.pi / 3 * (a / L) ** 3, "drag_error": err,
                     "residual_over_U": m["residual_over_U"], "steps": m["steps"]})
    return rows


def rung_errors(profiles: dict, measure: dict | None = None, variants: bool = True) -> list[dict]:
    """array_drag_errors for every profile (rungs with the same numerics measured once) and, with
    variants, for the forcing variants of config/ladder.yaml; each row names its rungs."""
    measure = load_measure() if measure is None else measure
    rungs: dict[tuple, list[str]] = {}
    for name, p in profiles.items():
        key = (float(p["a"]), float(p["nu"]), int(p.get("iterations", 3)), p.get("dtype", "float64"))
        rungs.setdefault(key, []).append(name)
    if variants:
        nu0 = next(iter(profiles.values()))["nu"] if profiles else 0.1
        for v in measure["variants"]:
            rungs.setdefault((float(v["a"]), float(nu0), int(v["iterations"]), "float64"), [])
    rows = []
    for (a, nu, it, dtype), names in rungs.items():
        for r in array_drag_errors(a, nu, it, dtype=dtype, boxes=measure["array_box_over_a"],
                                   re_p=measure["re_p"], relax_times=measure["relax_times"]):
            rows.append({"rung": ", ".join(names) if names else "variant", **r})
    return rows


def format_rows(rows: list[dict]) -> str:
    lines = [f"{'rung':14s} {'a':>4s} {'iter':>4s} {'L':>4s} {'phi':>6s} {'drag error':>11s} {'residual/U':>11s}"]
    for r in rows:
        lines.append(f"{r['rung']:14s} {r['a']:4.0f} {r['iterations']:4d} {r['L']:4d} {r['phi']:6.3f} "
                     f"{100 * r['drag_error']:+10.2f}% {100 * r['residual_over_U']:10.1f}%")
    return "\n".join(lines)
