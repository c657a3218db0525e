"""Hydrodynamic radius calibration by measurement (Ladd 1994; paper Sec. III, third paragraph).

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

The entries this makes go to the table (solver/calibration/table.py), which scenes read.
"""
from __future__ import annotations

import math
import time

import numpy as np

from .. import analytic
from ..config.settings import Forcing
from ..fluid import Fluid
from ..ibm import SphereBoundary
from .table import CAL_TOL, forcing_keys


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


def measure(a_g, L, nu, dtype: str, forcing: Forcing, g=1e-6, relax_times=6.0, progress=None, backend=None):
    """Run the periodic-array problem to steady state; returns a dict with the hydrodynamic
    radius, the drag, the superficial velocity and the no-slip residual."""
    fl = Fluid((L, L, L), nu, dtype=dtype, z_periodic=True, body_force=(g, 0.0, 0.0), force_field=True,
               backend=backend)
    ib = SphereBoundary(a_g, forcing)
    # the box's momentum relaxes on tau = rho L^3 / (6 pi mu a K): the fluid mass over the drag
    # coefficient; relax_times of it leave exp(-6) ~ 2.5e-3 of the transient
    tau = L**3 / (6 * math.pi * nu * a_g * float(analytic.sangani_acrivos_K(2 * a_g / L)))
    steps = int(relax_times * tau)
    t0 = time.perf_counter()
    F, res = _run_fixed_sphere(fl, ib, L, steps, progress=progress)
    _, u = fl.macroscopic()
    U = float(u[0].mean())
    drag = g * L**3  # steady-state momentum balance
    return {"a_g": float(a_g), "L": int(L), "nu": float(nu), "kernel": forcing.kernel, "dtype": dtype,
            "iterations": forcing.iterations, "spacing": forcing.spacing, **forcing_keys(forcing),
            "steps": steps,
            "a": analytic.hydrodynamic_radius(drag, L, nu, U), "U": U,
            "drag_ibm_over_fLcube": float(F[0, 0] / drag), "residual_over_U": res / U,
            "wall_time_s": time.perf_counter() - t0}


def measure_quasi_steady(a_g, L, a_expected, nu, dtype: str, forcing: Forcing, re_p, relax_times):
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
    ib = SphereBoundary(a_g, forcing)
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


def calibrate(a, nu, dtype: str, forcing: Forcing, box_over_a, tol=CAL_TOL, log=print, backend=None):
    """Find a_g whose hydrodynamic radius is a (secant iterations on a - a_g), in a box of side
    ~box_over_a * a; returns the final measurement."""
    L = int(round(box_over_a * a))
    a_g = a - 0.4  # Ladd: a - a_g is typically half a lattice spacing or less
    prev = None
    for _ in range(6):
        m = measure(a_g, L, nu, dtype, forcing, backend=backend)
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
