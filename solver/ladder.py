"""The error a rung of the fidelity ladder carries (config/profiles.yaml; measure in config/ladder.yaml).

A rung sets the resolution a, the viscosity and the direct forcing (passes, scaling). Its hydrodynamic
radius is calibrated in one dilute array (box side 4a, solids fraction 0.065; solver/calibration/),
so the drag there is right by construction. Inside the bed the spheres are far closer (phi =
0.52-0.58, paper Sec. IV A: about 0.52), and what decides the flow through and over it is the
drag at such packing: few lattice nodes between neighbouring surfaces, and the velocity that
leaks through a surface forced in too few passes, both lower it. The measure: the drag on a
fixed sphere of hydrodynamic radius a in simple cubic arrays of period L = round(box a), in creeping
flow (quasi-steady method of solver/calibration/), against Sangani & Acrivos (1982, full series
of their Eq. (60)) at the nominal a, F / (6 pi mu a U K(2a/L)) - 1.
"""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

from . import analytic
from .calibration.measure import measure_quasi_steady
from .calibration.table import a_g_for
from .cases import bed_config_overrides, case_scene, get, load_cases, load_profiles
from .config.paths import LADDER
from .config.schema import default_of, fill_defaults, load_schema, validated_file
from .config.settings import Forcing
from .contract.files import write_netcdf
from .coupling.stepper import Stepper
from .particles.bed import generate, load_bed_config
from .scene import load_scene


def load_measure(path: Path = LADDER) -> dict:
    return fill_defaults(validated_file(Path(path), "ladder.schema.yaml"), load_schema("ladder.schema.yaml"))


def array_drag_errors(a, nu, dtype: str, forcing: Forcing, boxes, re_p, relax_times) -> list[dict]:
    """Relative drag error of a calibrated sphere (hydrodynamic radius a) in simple cubic arrays
    of period round(box * a), one row per box (module docstring); the measure's settings are
    config/ladder.yaml's."""
    a_g = a_g_for(a, nu, dtype, forcing)
    rows = []
    for box in boxes:
        L = int(round(box * a))
        m = measure_quasi_steady(a_g, L, a, nu, dtype, forcing, re_p=re_p, relax_times=relax_times)
        K = analytic.sangani_acrivos_K
        err = m["a"] * float(K(2 * m["a"] / L)) / (a * float(K(2 * a / L))) - 1.0
        rows.append({"a": float(a), "nu": float(nu), "iterations": forcing.iterations, "dtype": dtype, "L": L,
                     "scaling": forcing.scaling, "fraction": forcing.fraction,
                     "phi": 4 * math.pi / 3 * (a / L) ** 3, "drag_error": err,
                     "residual_over_U": m["residual_over_U"], "steps": m["steps"]})
    return rows


def rung_errors(profiles: dict, measure: dict | None = None, variants: bool = True) -> list[dict]:
    """array_drag_errors for every profile (rungs with the same numerics measured once) and, with
    variants, for the forcing variants of config/ladder.yaml; each row names its rungs."""
    measure = load_measure() if measure is None else measure
    rungs: dict[tuple, list[str]] = {}
    for name, p in profiles.items():
        dtype = p.get("dtype") or default_of("fluid.dtype")
        rungs.setdefault((float(p["a"]), float(p["nu"]), dtype, Forcing.from_section(p.get("ibm"))), []).append(name)
    if variants and profiles:
        # the variants change the forcing alone: at the first profile's viscosity and precision
        first = next(iter(rungs))
        for v in measure["variants"]:
            rungs.setdefault((float(v["a"]), first[1], first[2], Forcing.from_section(v["ibm"])), [])
    rows = []
    for (a, nu, dtype, forcing), names in rungs.items():
        for r in array_drag_errors(a, nu, dtype, forcing, boxes=measure["array_box_over_a"],
                                   re_p=measure["re_p"], relax_times=measure["relax_times"]):
            rows.append({"rung": ", ".join(names) if names else "variant", **r})
    return rows


def _text_table(columns, rows) -> list[str]:
    """Fixed-width text table: columns are (title, width, format of one row)."""
    lines = [" ".join(f"{t:>{w}s}" if i else f"{t:{w}s}" for i, (t, w, _) in enumerate(columns))]
    for r in rows:
        lines.append(" ".join(f"{f(r):>{w}s}" if i else f"{f(r):{w}s}" for i, (_, w, f) in enumerate(columns)))
    return lines


def format_rows(rows: list[dict]) -> str:
    return "\n".join(_text_table([
        ("rung", 14, lambda r: r["rung"]), ("a", 4, lambda r: f"{r['a']:.0f}"),
        ("iter", 4, lambda r: f"{r['iterations']}"),
        ("scaling", 12, lambda r: "none" if r["scaling"] == "none" else f"{r['scaling']} {r['fraction']:g}"),
        ("L", 4, lambda r: f"{r['L']}"),
        ("phi", 6, lambda r: f"{r['phi']:.3f}"), ("drag error", 11, lambda r: f"{100 * r['drag_error']:+.2f}%"),
        ("residual/U", 11, lambda r: f"{100 * r['residual_over_U']:.1f}%")], rows))


def case_costs(profile_name: str, steps: int = 10, warmup: int = 3, progress=None) -> list[dict]:
    """What every run of config/cases.yaml costs at a profile on this machine: the coupled step is
    timed over `steps` steps (after `warmup`, which includes compilation) once per bed variant (0,
    +1, -1 sphere layers: the grid and the sphere count), on the first case with that variant,
    and multiplied by each case's number of steps. The step's cost does not depend on theta or Re
    beyond the collisions (a small part of the step at every rung, `python -m solver bench`)."""
    prof = get(profile_name, load_profiles(), "profile")
    runs = {n: c for n, c in load_cases().items() if "same_as" not in c}
    heights: dict[int, float] = {}
    per_step: dict[int, tuple[float, str]] = {}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, c in runs.items():
            layers = c["extra_layers"]
            bed = Path(tmp) / f"bed{layers}.nc"
            if layers not in heights:
                ds = generate(load_bed_config(bed_config_overrides(c, prof)), progress=False)
                write_netcdf(ds, bed)
                heights[layers] = float(ds.attrs["bed_height"])
            scene = case_scene(name, profile_name, str(bed), heights[layers])
            if layers not in per_step:
                st = Stepper(load_scene(scene))
                st(warmup)
                t = time.perf_counter()
                st(steps)
                per_step[layers] = ((time.perf_counter() - t) / steps, name)
                if progress:
                    progress(f"{profile_name}: {1e3 * per_step[layers][0]:.1f} ms per step with {layers:+d} layers "
                             f"({len(st.spheres)} spheres, grid {st.fluid.nx}x{st.fluid.ny}x{st.fluid.nz}; timed on {name})")
            sec, timed_on = per_step[layers]
            s = scene["run"]["steps"]
            rows.append({"case": name, "profile": profile_name, "Re_target": c["Re"], "extra_layers": layers,
                         "steps": s, "ms_per_step": 1e3 * sec, "timed_on": timed_on, "hours": s * sec / 3600})
    return rows


def format_costs(rows: list[dict]) -> str:
    lines = _text_table([
        ("case", 22, lambda r: r["case"]), ("Re", 5, lambda r: f"{r['Re_target']:.2f}"),
        ("layers", 6, lambda r: f"{r['extra_layers']:+d}"), ("steps", 9, lambda r: f"{r['steps']}"),
        ("ms/step", 8, lambda r: f"{r['ms_per_step']:.1f}"), ("hours", 8, lambda r: f"{r['hours']:.3g}")], rows)
    total = sum(r["hours"] for r in rows)
    lines.append(f"{len(rows)} runs: {total:.1f} h ({total / 24:.1f} days) on this machine")
    return "\n".join(lines)
