"""Hydrodynamic radius calibration (Ladd 1994; paper Sec. III, third paragraph).

A fixed sphere of input radius a_g sits in a fully periodic cubic box of side L in creeping
flow driven by a uniform body force f. At steady state the drag equals f L^3 exactly (the
momentum balance of the box), and the superficial velocity U is the mean fluid velocity over
the box. The hydrodynamic radius a is the one for which the Sangani & Acrivos (1982) array drag
6 pi mu a U K(2a/L), with the full series of their Eq. (60), equals the measured drag.

Large boxes: the box momentum relaxes on rho L^3 / (6 pi mu a K), 4e5 steps at L = 96, a = 6.
`measure_quasi_steady` starts the fluid at the uniform velocity the expected drag implies, so
the mean momentum is already near its final value; only the flow around the sphere has to
develop, on the viscous time L^2 / (4 pi^2 nu) of the box's slowest shear mode. Since Stokes
drag follows the mean velocity instantaneously on that slower time scale, the pair (IBM force,
box-mean velocity) then gives a through the same relation, at any moment after the local
transient.

The table (config/calibration.yaml) maps (kernel, dtype, nu, a_g) to a; scenes state a, and
`a_g_for` inverts the table by interpolation. A combination that is not in the table is refused
with the command that makes the entry.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import yaml

from . import analytic
from .errors import SceneError
from .fluid import Fluid
from .ibm import SphereBoundary
from .scene import CONFIG_DIR, read_yaml

TABLE = CONFIG_DIR / "calibration.yaml"
CAL_TOL = 2e-3  # secant tolerance of `calibrate` on a


def _run_fixed_sphere(fl, ib, L, steps, residual_last=True, progress=None):
    """A fixed sphere at the centre of the periodic box: `steps` forcings and stream-collides;
    returns the last forcing's force and (when residual_last) its no-slip residual."""
    x = np.full((1, 3), L / 2.0)
    zero = np.zeros((1, 3))
    F, res = np.zeros((1, 3)), None
    for s in range(steps):
        F, _, res = ib.force(fl, x, zero, zero, residual=residual_last and s == steps - 1)
        fl.step()
        if progress and s % 500 == 0:
            progress(s, steps)
    return F, res


def measure(a_g, L, nu=0.1, kernel="roma3", dtype="float64", iterations=3, spacing=0.7, g=1e-6,
            relax_times=6.0, progress=None, scaling="none", fraction=0.9):
    """Run the periodic-array problem to steady state; returns a dict with the hydrodynamic
    radius, the drag, the superficial velocity and the no-slip residual."""
    fl = Fluid((L, L, L), nu, dtype=dtype, z_periodic=True, body_force=(g, 0.0, 0.0), force_field=True)
    ib = SphereBoundary(a_g, spacing=spacing, kernel=kernel, iterations=iterations, scaling=scaling, fraction=fraction)
    # the box's momentum relaxes on tau = rho L^3 / (6 pi mu a K): the fluid mass over the drag
    # coefficient; relax_times of it leave exp(-6) ~ 2.5e-3 of the transient
    tau = L**3 / (6 * math.pi * nu * a_g * float(analytic.sangani_acrivos_K(2 * a_g / L)))
    steps = int(relax_times * tau)
    t0 = time.perf_counter()
    F, res = _run_fixed_sphere(fl, ib, L, steps, progress=progress)
    _, u = fl.macroscopic()
    U = float(u[0].mean())
    drag = g * L**3  # steady-state momentum balance
    return {"a_g": float(a_g), "L": int(L), "nu": float(nu), "kernel": kernel, "dtype": dtype,
            "iterations": int(iterations), "spacing": float(spacing), **_forcing_keys(scaling, fraction),
            "steps": steps,
            "a": analytic.hydrodynamic_radius(drag, L, nu, U), "U": U,
            "drag_ibm_over_fLcube": float(F[0, 0] / drag), "residual_over_U": res / U,
            "wall_time_s": time.perf_counter() - t0}


def measure_quasi_steady(a_g, L, a_expected, nu=0.1, kernel="roma3", dtype="float64", iterations=3,
                         spacing=0.7, re_p=0.01, relax_times=8.0, scaling="none", fraction=0.9):
    """Hydrodynamic radius from the IBM force and the box-mean velocity after relax_times viscous
    times L^2 / (4 pi^2 nu), starting from the uniform velocity that the drag of a sphere of
    radius a_expected implies (see the module docstring). The body force is chosen for the
    particle Reynolds number U a / nu = re_p: creeping flow in any box (a fixed force would give
    U ~ L^3, Re_p ~ 1 at L = 64, and an Oseen-type drag increase of several per cent)."""
    K0 = float(analytic.sangani_acrivos_K(2 * a_expected / L))
    U0 = re_p * nu / a_expected
    g = U0 * 6 * math.pi * nu * a_expected * K0 / L**3
    fl = Fluid((L, L, L), nu, dtype=dtype, z_periodic=True, body_force=(g, 0.0, 0.0), force_field=True)
    u = np.zeros((3, L, L, L))
    c = np.arange(L) + 0.5 - L / 2.0
    r2 = c[:, None, None] ** 2 + c[None, :, None] ** 2 + c[None, None, :] ** 2
    # the mean velocity of the box is U0 with the sphere's interior at rest, as it will be
    u[0] = np.where(r2 > a_g**2, U0 * L**3 / (L**3 - 4 / 3 * math.pi * a_g**3), 0.0)
    fl.initialize(None, u)
    ib = SphereBoundary(a_g, spacing=spacing, kernel=kernel, iterations=iterations, scaling=scaling, fraction=fraction)
    steps = int(relax_times * L * L / (4 * math.pi**2 * nu))
    t0 = time.perf_counter()
    _run_fixed_sphere(fl, ib, L, steps, residual_last=False)
    # the force at the state whose mean velocity is measured (no step after it)
    F, _, res = ib.force(fl, np.full((1, 3), L / 2.0), np.zeros((1, 3)), np.zeros((1, 3)))
    _, u = fl.macroscopic()
    U = float(u[0].mean())
    return {"a_g": float(a_g), "L": int(L), "nu": float(nu), "steps": steps, "U": U, "U_start": U0,
            "a": analytic.hydrodynamic_radius(float(F[0, 0]), L, nu, U), "residual_over_U": res / U,
            "wall_time_s": time.perf_counter() - t0}


def load_table(path: Path = TABLE) -> list[dict]:
    if not Path(path).exists():
        return []
    with open(path) as fh:
        data = read_yaml(fh) or {}
    return data.get("entries", [])


def _forcing_keys(scaling, fraction) -> dict:
    """The table keys of the forcing's scaling: none for plain forcing (entries without them are
    plain), the scaling and its fraction otherwise."""
    return {} if scaling == "none" else {"scaling": scaling, "fraction": float(fraction)}


def _same_forcing(e, kernel, dtype, nu, iterations, spacing, scaling, fraction) -> bool:
    return (e["kernel"] == kernel and e["dtype"] == dtype and math.isclose(e["nu"], nu)
            and e["iterations"] == iterations and math.isclose(e["spacing"], spacing)
            and e.get("scaling", "none") == scaling and math.isclose(e.get("fraction", fraction), fraction))


def add_entry(entry: dict, command: str, path: Path = TABLE) -> None:
    keys = ("kernel", "dtype", "nu", "iterations", "spacing")
    forcing = (entry.get("scaling", "none"), entry.get("fraction", 0.9))
    entries = [e for e in load_table(path)
               if not (_same_forcing(e, *(entry[k] for k in keys), *forcing) and e["a_g"] == entry["a_g"])]
    entries.append({**{k: entry[k] for k in ("kernel", "dtype", "nu", "a_g", "a", "L", "iterations", "spacing")},
                    **_forcing_keys(*forcing), "steps": entry["steps"], "residual_over_U": entry["residual_over_U"],
                    "command": command})
    entries.sort(key=lambda e: (e["kernel"], e["dtype"], e["nu"], e["iterations"], e["spacing"],
                                e.get("scaling", "none"), e.get("fraction", 0.0), e["a_g"]))
    text = ("# Hydrodynamic radius a for input radius a_g (solver/calibration.py); made by the\n"
            "# command stored with each entry. Lattice units.\n")
    Path(path).write_text(text + yaml.safe_dump({"entries": entries}, sort_keys=False))


def calibrate_command(a, nu, kernel, dtype, iterations, spacing, scaling="none", fraction=0.9, box=None) -> str:
    """The `python -m solver calibrate` command line that makes an entry (options at their
    defaults left out)."""
    cmd = f"python -m solver calibrate --a {a} --nu {nu} --kernel {kernel} --dtype {dtype}"
    if box is not None:
        cmd += f" --box {box}"
    if (iterations, spacing) != (3, 0.7):
        cmd += f" --iterations {iterations} --spacing {spacing}"
    if scaling != "none":
        cmd += f" --scaling {scaling} --fraction {fraction}"
    return cmd


def a_g_for(a, nu, kernel="roma3", dtype="float64", iterations=3, spacing=0.7, path: Path = TABLE,
            scaling="none", fraction=0.9) -> float:
    """Input radius that gives hydrodynamic radius a, interpolated linearly in the table between
    entries with the same kernel, dtype, nu, forcing iterations, point spacing and scaling; never
    extrapolated."""
    rows = sorted((e["a"], e["a_g"]) for e in load_table(path)
                  if _same_forcing(e, kernel, dtype, nu, iterations, spacing, scaling, fraction))
    cmd = calibrate_command(a, nu, kernel, dtype, iterations, spacing, scaling, fraction)
    what = f"nu = {nu}, kernel {kernel}, {dtype}, {iterations} iterations, spacing {spacing}"
    if scaling != "none":
        what += f", {scaling} scaling (fraction {fraction})"
    if not rows:
        raise SceneError(f"no hydrodynamic-radius calibration for {what}; make it with: {cmd}")
    ha = np.array([r[0] for r in rows])
    ag = np.array([r[1] for r in rows])
    # an entry is good to the secant tolerance of `calibrate` (2e-3 in a), so a within that of
    # the table's ends takes the end's a_g
    if not (ha[0] - CAL_TOL <= a <= ha[-1] + CAL_TOL):
        raise SceneError(f"hydrodynamic radius a = {a} is outside the calibration table for {what} "
                         f"(calibrated: {', '.join(f'{v:.3f}' for v in ha)}); make it with: {cmd}")
    return float(np.interp(a, ha, ag))


def a_g_for_scene(scene: dict) -> float:
    """a_g for a scene's spheres: its radius, fluid viscosity and dtype, and the forcing of its
    particles.ibm section (what the step builds its boundary with)."""
    p = scene["particles"]
    ibm = p["ibm"]
    return a_g_for(p["radius"], scene["fluid"]["nu"], ibm["kernel"], scene["fluid"]["dtype"],
                   iterations=ibm["iterations"], spacing=ibm["spacing"], scaling=ibm["scaling"],
                   fraction=ibm["fraction"])


def calibrate(a, nu=0.1, kernel="roma3", dtype="float64", box_over_a=4.0, tol=CAL_TOL, log=print,
              iterations=3, spacing=0.7, scaling="none", fraction=0.9):
    """Find a_g whose hydrodynamic radius is a (secant iterations on a - a_g), in a box of side
    ~box_over_a * a; returns the final measurement."""
    L = int(round(box_over_a * a))
    a_g = a - 0.4  # Ladd: a - a_g is typically half a lattice spacing or less
    prev = None
    for _ in range(6):
        m = measure(a_g, L, nu, kernel, dtype, iterations=iterations, spacing=spacing, scaling=scaling,
                    fraction=fraction)
        log(f"a_g = {a_g:.4f}: a = {m['a']:.4f} (L = {L}, {m['steps']} steps, {m['wall_time_s']:.1f} s)")
        if abs(m["a"] - a) < tol:
            return m
        if prev is None:
            new = a_g + (a - m["a"])
        else:
            slope = (m["a"] - prev["a"]) / (m["a_g"] - prev["a_g"])
            new = a_g + (a - m["a"]) / slope
        prev, a_g = m, new
    return m
