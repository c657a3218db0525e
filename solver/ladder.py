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
from .run.loop import run_scene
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


ONEILL_DRAG = 1.7005   # F / (6 pi mu a^2 gamma), sphere touching a plane wall in shear (O'Neill 1968)
GCB_TORQUE = 0.944     # T / (4 pi mu a^3 gamma), the same sphere (Goldman, Cox & Brenner 1967)


def wall_shear_errors(a, nu, dtype: str, forcing: Forcing, box_over_a, wall_speed_over_a, viscous_times) -> dict:
    """Drag and torque errors of a fixed calibrated sphere (hydrodynamic radius a) resting on the
    bottom wall, centre at z = a, in the linear shear of a cubic periodic box of side box_over_a a
    whose top wall moves: F_x / (1.7005 * 6 pi mu a^2 gamma) - 1 and T_y / (0.944 * 4 pi mu a^3
    gamma) - 1, after viscous_times a^2/nu from the linear profile (the measure's settings
    are config/ladder.yaml's `wall`). Unbounded-shear references: the box's own effect is in
    every rung's number alike."""
    n = int(round(box_over_a * a))
    u0 = wall_speed_over_a * a
    gamma = u0 / n
    steps = int(math.ceil(viscous_times * a * a / nu))
    scene = {"name": f"ladder_wall_a{a:g}", "domain": {"nx": n, "ny": n, "nz": n}, "boundaries": {"z": "walls"},
             "walls": {"top": {"velocity": [u0, 0.0]}}, "fluid": {"nu": nu, "dtype": dtype}, "initial": {"kind": "shear"},
             "particles": {"radius": float(a), "ibm": forcing.as_section(),
                           "spheres": [{"kind": "fixed", "position": [n / 2, n / 2, float(a)]}]},
             "run": {"steps": steps}, "output": {"interval": max(1, steps // 20)}}
    t = time.perf_counter()
    ds = run_scene(load_scene(scene), progress=False)
    wall = time.perf_counter() - t
    F = float(ds.force.sel(component="x").values[-1, 0])
    T = float(ds.torque.sel(component="y").values[-1, 0])
    F_half = float(ds.force.sel(component="x").values[len(ds.time) // 2, 0])
    return {"a": float(a), "nu": float(nu), "iterations": forcing.iterations, "dtype": dtype, "scaling": forcing.scaling,
            "fraction": forcing.fraction, "box": n, "steps": steps,
            "drag_error": F / (ONEILL_DRAG * 6 * math.pi * nu * a * a * gamma) - 1.0,
            "torque_error": T / (GCB_TORQUE * 4 * math.pi * nu * a**3 * gamma) - 1.0,
            # how far from steady: the drag's change over the second half of the run
            "drag_drift": F / F_half - 1.0, "wall_s": wall}


def _rungs(profiles: dict, measure: dict, variants: bool) -> dict:
    """{(a, nu, dtype, forcing): [profile names]}: the distinct numerics of the profiles and, with
    variants, of config/ladder.yaml's forcing variants (at the first profile's nu and dtype)."""
    rungs: dict[tuple, list[str]] = {}
    for name, p in profiles.items():
        dtype = p.get("dtype") or default_of("fluid.dtype")
        rungs.setdefault((float(p["a"]), float(p["nu"]), dtype, Forcing.from_section(p.get("ibm"))), []).append(name)
    if variants and profiles:
        first = next(iter(rungs))
        for v in measure["variants"]:
            rungs.setdefault((float(v["a"]), first[1], first[2], Forcing.from_section(v["ibm"])), [])
    return rungs


def wall_errors(profiles: dict, measure: dict | None = None, variants: bool = True, progress=None) -> list[dict]:
    """wall_shear_errors for every distinct rung (as rung_errors), each row naming its rungs."""
    measure = load_measure() if measure is None else measure
    rows = []
    for (a, nu, dtype, forcing), names in _rungs(profiles, measure, variants).items():
        r = {"rung": ", ".join(names) if names else "variant", **wall_shear_errors(a, nu, dtype, forcing, **measure["wall"])}
        rows.append(r)
        if progress:
            progress(format_wall_rows([r]).splitlines()[-1])
    return rows


def format_wall_rows(rows: list[dict]) -> str:
    return "\n".join(_text_table([*RUNG_COLUMNS,
        ("box", 4, lambda r: f"{r['box']}"), ("drag error", 11, lambda r: f"{100 * r['drag_error']:+.2f}%"),
        ("torque error", 13, lambda r: f"{100 * r['torque_error']:+.2f}%"),
        ("drift", 7, lambda r: f"{100 * r['drag_drift']:+.2f}%"), ("wall s", 7, lambda r: f"{r['wall_s']:.0f}")], rows))


def rung_errors(profiles: dict, measure: dict | None = None, variants: bool = True) -> list[dict]:
    """array_drag_errors for every profile (rungs with the same numerics measured once) and, with
    variants, for the forcing variants of config/ladder.yaml; each row names its rungs."""
    measure = load_measure() if measure is None else measure
    rows = []
    # the variants change the forcing alone: at the first profile's viscosity and precision
    for (a, nu, dtype, forcing), names in _rungs(profiles, measure, variants).items():
        for r in array_drag_errors(a, nu, dtype, forcing, boxes=measure["array_box_over_a"],
                                   re_p=measure["re_p"], relax_times=measure["relax_times"]):
            rows.append({"rung": ", ".join(names) if names else "variant", **r})
    return rows


RUNG_COLUMNS = (  # what names a rung's numerics in the ladder's tables
    ("rung", 14, lambda r: r["rung"]), ("a", 4, lambda r: f"{r['a']:.0f}"),
    ("iter", 4, lambda r: f"{r['iterations']}"),
    ("scaling", 12, lambda r: "none" if r["scaling"] == "none" else f"{r['scaling']} {r['fraction']:g}"),
)


def _text_table(columns, rows, markdown: bool = False) -> list[str]:
    """Fixed-width text table (or, with markdown, a pipe table for the book): columns are (title,
    width, format of one row)."""
    if markdown:
        return ["| " + " | ".join(t for t, _, _ in columns) + " |", "|" + "---|" * len(columns),
                *("| " + " | ".join(f(r) for _, _, f in columns) + " |" for r in rows)]
    lines = [" ".join(f"{t:>{w}s}" if i else f"{t:{w}s}" for i, (t, w, _) in enumerate(columns))]
    for r in rows:
        lines.append(" ".join(f"{f(r):>{w}s}" if i else f"{f(r):{w}s}" for i, (_, w, f) in enumerate(columns)))
    return lines


def format_rows(rows: list[dict], markdown: bool = False) -> str:
    return "\n".join(_text_table([*RUNG_COLUMNS,
        ("L", 4, lambda r: f"{r['L']}"),
        ("phi", 6, lambda r: f"{r['phi']:.3f}"), ("drag error", 11, lambda r: f"{100 * r['drag_error']:+.2f}%"),
        ("residual/U", 11, lambda r: f"{100 * r['residual_over_U']:.1f}%")], rows, markdown))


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
