"""Short probe runs of the stability map (solver/stability/map.py): one point of one axis each,
returning a row: the point's settings, whether it stayed stable (and if not, the step and the
cause), and the error of a quantity with a known answer there.

Probes deliberately go where the scene check refuses (that is what they measure), so they build
their scenes through the schema alone (solver/config/schema.py: structure, defaults) with the
physics limits opened to what the schema allows, and step a Stepper directly. Every probe is
small (at most a few 10^4 cells and a few 10^4 steps), so that the whole map runs in minutes on a
laptop's cores. Lattice units throughout.
"""
from __future__ import annotations

import math

import numpy as np

from .. import analytic, units
from ..calibration.table import a_g_for
from ..config.schema import validate_structure
from ..config.settings import Forcing
from ..coupling.stepper import Stepper
from ..errors import InstabilityError
from ..particles import lubrication
from ..particles.advance import CollisionBudgetError, advance
from ..particles.bed import initial_pour
from ..particles.neighbours import min_gap

# what the schema allows at the most: a probe measures the solver, not the scene check's limits
OPEN_LIMITS = {"tau_min": 0.5 + 1e-9, "mach_max": 0.5, "mach_abort": 1.0}


def scene(d: dict) -> dict:
    d = dict(d)
    d.setdefault("limits", OPEN_LIMITS)
    d.setdefault("run", {"steps": 0})
    return validate_structure(d)


def advance_checked(step: Stepper, steps: int, every: int = 50, on_chunk=None) -> tuple[int | None, str]:
    """Run `steps` steps in chunks, checking the fluid (non-finite, Mach 1) and the spheres
    (non-finite, faster than the lattice speed 1) after each; (failing step or None, cause)."""
    fl = step.fluid
    while fl.time < steps:
        try:
            step(min(every, steps - fl.time), residual=on_chunk is not None)
            fl.check_stability(OPEN_LIMITS["mach_abort"])
        except InstabilityError as exc:
            return exc.step, exc.cause
        except CollisionBudgetError as exc:
            return fl.time, str(exc)
        except ZeroDivisionError as exc:  # numba's checked division: e.g. an explicit update with zero mass
            return fl.time, f"ZeroDivisionError: {exc}"
        sp = step.spheres
        if sp is not None:
            peak = float(np.abs(np.concatenate([sp.v.ravel(), sp.a * sp.w.ravel()])).max())
            if not math.isfinite(peak) or peak > 1.0:
                return fl.time, f"sphere speed {peak:.3g} per step (non-finite or above 1)"
        if on_chunk is not None:
            on_chunk(step)
    return None, ""


def _row(axis: str, point: dict, failed: int | None, cause: str, error: float, measure: str, **extra) -> dict:
    return {"axis": axis, **point, "stable": failed is None, "failed_at_step": -1 if failed is None else int(failed),
            "cause": cause, "measure": measure, "error": float(error) if failed is None else math.nan, **extra}


# ----------------------------------------------------------------------------- fluid alone
def couette(tau: float, collision: str, wall_speed: float, nz: int, viscous_times: float, max_steps: int,
            dtype: str = "float64", axis: str = "tau") -> dict:
    """Impulsively started plane Couette flow: max |u_x - exact| / U at the last step against the
    Fourier series (analytic.couette_startup), and the relative mass drift."""
    nu = units.nu_from_tau(tau)
    steps = int(min(max_steps, math.ceil(viscous_times * nz * nz / nu)))
    sc = scene({"name": "probe_couette", "domain": {"nx": 2, "ny": 2, "nz": nz},
                "walls": {"top": {"velocity": [wall_speed, 0.0]}},
                "fluid": {"nu": nu, "collision": collision, "dtype": dtype}})
    st = Stepper(sc)
    m0 = st.fluid.mass()
    failed, cause = advance_checked(st, steps, every=max(1, steps // 20))
    err, drift = math.nan, math.nan
    if failed is None:
        _, u = st.fluid.macroscopic()
        z = np.arange(nz) + 0.5
        exact = analytic.couette_startup(z, steps, nz, wall_speed, nu)
        err = float(np.abs(u[0].mean(axis=(1, 2)) - exact).max() / wall_speed)
        drift = abs(st.fluid.mass() / m0 - 1.0)
    return _row(axis, {"tau": tau, "collision": collision, "speed": wall_speed, "mach": units.mach(wall_speed),
                       "dtype": dtype, "steps": steps},
                failed, cause, err, "Couette max |u - exact| / U", mass_drift=drift)


def taylor_green(tau: float, collision: str, amplitude: float, n: int, decay: float, max_steps: int,
                 axis: str = "tau") -> dict:
    """2-D Taylor-Green vortex: relative error of the measured decay rate of the velocity
    amplitude against 2 nu k^2, over `decay` e-foldings (or max_steps)."""
    nu = units.nu_from_tau(tau)
    k = 2 * math.pi / n
    rate = analytic.taylor_green_rate(nu, k)
    steps = int(max(20, min(max_steps, math.ceil(decay / rate))))
    sc = scene({"name": "probe_tg", "domain": {"nx": n, "ny": 1, "nz": n}, "boundaries": {"z": "periodic"},
                "fluid": {"nu": nu, "collision": collision},
                "initial": {"kind": "taylor_green", "amplitude": amplitude}})
    st = Stepper(sc)

    def amp():
        _, u = st.fluid.macroscopic()
        return float(np.sqrt((u[0] ** 2 + u[2] ** 2).mean()))

    a0 = amp()
    failed, cause = advance_checked(st, steps, every=max(1, steps // 20))
    err = math.nan
    if failed is None:
        err = math.log(a0 / amp()) / steps / rate - 1.0
    return _row(axis, {"tau": tau, "collision": collision, "speed": amplitude, "mach": units.mach(amplitude),
                       "steps": steps}, failed, cause, abs(err), "Taylor-Green |rate / 2 nu k^2 - 1|")


def poiseuille(tau: float, collision: str, centre_speed: float, nz: int, viscous_times: float, max_steps: int) -> dict:
    """Force-driven channel: max |u - exact| / u_max after viscous_times H^2/nu (steady to 1e-4
    at 1.0); a point that needs more than max_steps is not run (recorded as such)."""
    nu = units.nu_from_tau(tau)
    steps = int(math.ceil(viscous_times * nz * nz / nu))
    g = 8 * nu * centre_speed / nz**2
    point = {"tau": tau, "collision": collision, "speed": centre_speed, "mach": units.mach(centre_speed), "steps": steps}
    if steps > max_steps:
        return _row("tau", point, None, "", math.nan, "Poiseuille max |u - exact| / u_max",
                    note=f"not run: steady needs {steps} steps > {max_steps}")
    sc = scene({"name": "probe_poiseuille", "domain": {"nx": 2, "ny": 2, "nz": nz}, "body_force": [g, 0.0, 0.0],
                "fluid": {"nu": nu, "collision": collision}})
    st = Stepper(sc)
    failed, cause = advance_checked(st, steps, every=max(1, steps // 20))
    err = math.nan
    if failed is None:
        _, u = st.fluid.macroscopic()
        z = np.arange(nz) + 0.5
        err = float(np.abs(u[0].mean(axis=(1, 2)) - analytic.poiseuille(z, nz, g, nu)).max() / centre_speed)
    return _row("tau", point, failed, cause, err, "Poiseuille max |u - exact| / u_max")


# ----------------------------------------------------------------------------- spheres
def ibm_drag(nu: float, a: float, box: float, calibrated_nu: float, forcing: dict, re_p: float,
             relax_times: float) -> dict:
    """Drag of a fixed sphere in a simple cubic array (period round(box a)) at viscosity nu, with
    the input radius calibrated at calibrated_nu: F / (6 pi mu a U K(2a/L)) - 1 (the calibration
    holds at the nu it was made at; solver/calibration/)."""
    from ..calibration.measure import measure_quasi_steady

    f = Forcing.from_section(forcing)
    a_g = a_g_for(a, calibrated_nu, "float64", f)
    L = int(round(box * a))
    m = measure_quasi_steady(a_g, L, a, nu, "float64", f, re_p=re_p, relax_times=relax_times)
    K = analytic.sangani_acrivos_K
    err = m["a"] * float(K(2 * m["a"] / L)) / (a * float(K(2 * a / L))) - 1.0
    ok = math.isfinite(err)
    return _row("tau", {"tau": units.tau_from_nu(nu), "collision": "trt", "a": a, "steps": m["steps"]},
                None if ok else m["steps"], "" if ok else "non-finite drag", err,
                f"array drag / Sangani-Acrivos - 1 (a_g calibrated at nu = {calibrated_nu})")


def float_drift(wall_speed: float, steps: int, nz: int, tau: float) -> dict:
    """float32 against float64 in steady Couette flow over `steps` steps: relative difference of
    the mean velocity (exact: U/2), and each dtype's own error."""
    out = {}
    for dtype in ("float64", "float32"):
        sc = scene({"name": "probe_f32", "domain": {"nx": 2, "ny": 2, "nz": nz},
                    "walls": {"top": {"velocity": [wall_speed, 0.0]}}, "initial": {"kind": "shear"},
                    "fluid": {"nu": units.nu_from_tau(tau), "dtype": dtype}})
        st = Stepper(sc)
        failed, cause = advance_checked(st, steps, every=max(1, steps // 10))
        _, u = st.fluid.macroscopic()
        out[dtype] = (failed, cause, float(u[0].mean()))
    f64, f32 = out["float64"][2], out["float32"][2]
    failed = out["float32"][0] if out["float32"][0] is not None else out["float64"][0]
    return _row("float32", {"speed": wall_speed, "mach": units.mach(wall_speed), "steps": steps, "tau": tau,
                            "probe": "couette"},
                failed, out["float32"][1] or out["float64"][1], abs(f32 / f64 - 1.0),
                "|mean u (float32) / mean u (float64) - 1|", error_float64=abs(f64 / (wall_speed / 2) - 1.0))


def float_settling(steps: int, a: float, box: float, nu: float, re_p: float, forcing: dict) -> dict:
    """float32 against float64 for a sphere settling at Re_p = re_p (density ratio 4) over
    `steps` steps: relative difference of its settling velocity."""
    L = int(round(box * a))
    U, g = _settling_target(4.0, a, L, nu, re_p)
    out = {}
    for dtype in ("float64", "float32"):
        st = Stepper(_settling_scene(4.0, a, L, nu, g, forcing, dtype))
        failed, cause = advance_checked(st, steps, every=100)
        out[dtype] = (failed, cause, _settling_velocity(st, L))
    failed = out["float32"][0] if out["float32"][0] is not None else out["float64"][0]
    return _row("float32", {"speed": U, "mach": units.mach(U), "steps": steps, "tau": units.tau_from_nu(nu),
                            "probe": "settling", "a": a}, failed, out["float32"][1] or out["float64"][1],
                abs(out["float32"][2] / out["float64"][2] - 1.0), "|U (float32) / U (float64) - 1|",
                error_float64=abs(out["float64"][2] / U - 1.0))


def _settling_target(ratio, a, L, nu, re_p):
    """The settling speed U = re_p nu / a of a sphere in a simple cubic array of period L, and the
    gravity whose net weight (rho_p - rho) V g balances its drag 6 pi mu a U K(2a/L) there."""
    U = re_p * nu / a
    K = float(analytic.sangani_acrivos_K(2 * a / L))
    return U, U * 6 * math.pi * nu * a * K / ((ratio - 1.0) * 4 / 3 * math.pi * a**3)


def _settling_scene(ratio, a, L, nu, g, forcing, dtype="float64"):
    return scene({"name": "probe_settling", "domain": {"nx": L, "ny": L, "nz": L}, "boundaries": {"z": "periodic"},
                  "fluid": {"nu": nu, "dtype": dtype},
                  "particles": {"radius": a, "density_ratio": ratio, "gravity": [0.0, 0.0, -g], "balance_weight": True,
                                "ibm": forcing, "spheres": [{"kind": "free", "position": [L / 2 + 0.3, L / 2 - 0.2, L / 2 + 0.1]}]}})


def _settling_velocity(st, L):
    """The sphere's velocity relative to the box-mean fluid velocity (z)."""
    _, u = st.fluid.macroscopic()
    return -(st.spheres.v[0, 2] - float(u[2].mean()))


def _set_scheme(st: Stepper, virtual: bool, internal: bool):
    """The velocity update with or without the virtual-mass terms, and with the rigid-body
    internal-fluid term (effective mass (rho_p - rho) V) or without it (rho_p V, the net weight
    kept: Uhlmann's update without the fluid inside)."""
    sp = st.spheres
    if not virtual:
        sp.set_virtual_inertia(0.0, 0.0)
    if not internal:
        ratio = sp.density_ratio
        sp.m_eff = ratio * sp.volume
        sp.i_eff = 0.4 * sp.a**2 * sp.m_eff
        sp.g = sp.g * (ratio - 1.0) / ratio


def settling(ratio: float, virtual: bool, internal: bool, a: float, box: float, nu: float, re_p: float,
             steps: int, forcing: dict) -> dict:
    """A free sphere settling in a periodic box (a simple cubic array): its velocity relative to
    the fluid after `steps` against the drag balance 6 pi mu a U K(2a/L) = (rho_p - rho) V g."""
    L = int(round(box * a))
    U, g = _settling_target(ratio, a, L, nu, re_p)
    st = Stepper(_settling_scene(ratio, a, L, nu, g, forcing))
    _set_scheme(st, virtual, internal)
    failed, cause = advance_checked(st, steps, every=25)
    err = abs(_settling_velocity(st, L) / U - 1.0) if failed is None else math.nan
    return _row("density_ratio", {"density_ratio": ratio, "virtual_mass": virtual, "internal_fluid": internal,
                                  "probe": "settling", "a": a, "steps": steps},
                failed, cause, err, "settling |U / U_drag-balance - 1|")


def rotation(ratio: float, virtual: bool, internal: bool, a: float, box: float, nu: float, wall_speed: float,
             steps: int, forcing: dict) -> dict:
    """A free sphere midway between walls moving at -+U (H = box a) in the linear profile: its
    spin against gamma / 2 after `steps` (Jeffery; the walls lower it by about 1% at H = 8a)."""
    n = int(round(box * a))
    sc = scene({"name": "probe_rotation", "domain": {"nx": n, "ny": n, "nz": n},
                "walls": {"bottom": {"velocity": [-wall_speed, 0.0]}, "top": {"velocity": [wall_speed, 0.0]}},
                "fluid": {"nu": nu}, "initial": {"kind": "shear"},
                "particles": {"radius": a, "density_ratio": ratio, "ibm": forcing,
                              "spheres": [{"kind": "free", "position": [n / 2, n / 2, n / 2]}]}})
    st = Stepper(sc)
    _set_scheme(st, virtual, internal)
    failed, cause = advance_checked(st, steps, every=25)
    gamma = 2 * wall_speed / n
    err = abs(st.spheres.w[0, 1] / (gamma / 2) - 1.0) if failed is None else math.nan
    return _row("density_ratio", {"density_ratio": ratio, "virtual_mass": virtual, "internal_fluid": internal,
                                  "probe": "rotation", "a": a, "steps": steps},
                failed, cause, err, "rotation |omega_y / (gamma/2) - 1|")


def sphere_speed(speed: float, a: float, box: float, nu: float, steps: int, forcing: dict) -> dict:
    """A prescribed sphere translating at `speed` lattice spacings per step through a periodic
    box: the no-slip residual after forcing, per speed (what the surface leaks)."""
    L = int(round(box * a))
    sc = scene({"name": "probe_speed", "domain": {"nx": L, "ny": L, "nz": L}, "boundaries": {"z": "periodic"},
                "fluid": {"nu": nu},
                "particles": {"radius": a, "ibm": forcing,
                              "spheres": [{"kind": "prescribed", "position": [L / 2, L / 2, L / 2],
                                           "velocity": [speed, 0.0, 0.0]}]}})
    st = Stepper(sc)
    res = []
    failed, cause = advance_checked(st, steps, every=10, on_chunk=lambda s: res.append(s.residual))
    err = float(np.mean(res[len(res) // 2:])) / speed if failed is None else math.nan
    return _row("sphere_speed", {"speed": speed, "mach": units.mach(speed), "a": a, "steps": steps,
                                 "probe": "prescribed"}, failed, cause, err, "no-slip residual / speed")


def collision_speed(speed: float, n: int, steps: int, seed: int) -> dict:
    """n free unit spheres (no fluid) with random velocities of magnitude `speed` per step between
    two walls, event-driven (solver/particles/advance.py): overlaps after every step (must be 0)."""
    rng = np.random.default_rng(seed)
    box = (12.0, 12.0, 12.0)
    x = np.empty((n, 3))
    k = 0
    while k < n:
        q = rng.random(3) * [12.0, 12.0, 10.0] + [0.0, 0.0, 1.0]
        d = x[:k] - q
        d[:, :2] -= 12.0 * np.round(d[:, :2] / 12.0)
        if k == 0 or (d * d).sum(axis=1).min() > 4.0 * 1.001:
            x[k] = q
            k += 1
    v = rng.normal(size=(n, 3))
    v *= speed / np.linalg.norm(v, axis=1)[:, None]
    w = np.zeros_like(v)
    fixed = np.zeros(n, bool)
    overlaps, total, failed, cause = 0, 0, None, ""
    for s in range(steps):
        try:
            total += advance(x, v, w, fixed, 1.0, 1.0, box, 1.0, 0.0, 0.0, 10**6, walls=(True, True))
        except CollisionBudgetError as exc:
            failed, cause = s, str(exc)
            break
        x[:, :2] %= 12.0
        if min_gap(x, fixed, 1.0, box, walls=(True, True)) < -1e-9:
            overlaps += 1
    return _row("sphere_speed", {"speed": speed, "steps": steps, "probe": "collisions"}, failed, cause,
                float(overlaps), "steps with an overlap", collisions=total)


def wall_approach(a: float, gaps, speed: float, nu: float, lateral: float, height: float, forcing: dict) -> list[dict]:
    """A prescribed sphere moving towards the bottom wall at `speed`: the resolved immersed-boundary
    force against Brenner's exact Stokes drag at each gap (in lattice spacings), normalised by its
    ratio at the largest gap so that the box's own effect (periodic images, top wall) drops out."""
    n, nz = int(round(lateral * a)), int(round(height * a))
    # 10 a^2/nu of motion before the first gap, so that its force (the normalisation) is quasi-steady
    z0 = a + max(gaps) + speed * 10 * a * a / nu
    sc = scene({"name": "probe_wall", "domain": {"nx": n, "ny": n, "nz": nz}, "fluid": {"nu": nu},
                "particles": {"radius": a, "ibm": forcing,
                              "spheres": [{"kind": "prescribed", "position": [n / 2, n / 2, z0],
                                           "velocity": [0.0, 0.0, -speed]}]}})
    st = Stepper(sc)
    mu = nu
    rows, ratios = [], []
    targets = sorted(gaps, reverse=True)
    failed, cause = None, ""
    for gap in targets:
        steps = st.fluid.time + int(round((st.spheres.x[0, 2] - a - gap) / speed))
        failed, cause = advance_checked(st, steps, every=50)
        if failed is not None:
            break
        s = st.spheres.x[0, 2] - a
        # F: the fluid's force on the sphere, against its motion (+z)
        ratio = st.F[0, 2] / (6 * math.pi * mu * a * speed * analytic.brenner_wall_factor(1 + s / a))
        ratios.append(ratio)
        rows.append({"gap": float(s), "gap_over_a": float(s / a), "ratio": float(ratio), "steps": st.fluid.time})
    out = []
    for r in rows:
        out.append(_row("lubrication", {"probe": "wall_approach", "a": a, "gap": r["gap"], "gap_over_a": r["gap_over_a"],
                                        "steps": r["steps"]}, None, "",
                        abs(r["ratio"] / ratios[0] - 1.0), "resolved force / Brenner, relative to the largest gap, - 1",
                        force_ratio=r["ratio"]))
    if failed is not None:
        out.append(_row("lubrication", {"probe": "wall_approach", "a": a, "steps": failed}, failed, cause,
                        math.nan, "resolved force / Brenner"))
    return out


def _lubrication_reference(s0, s_end, F, m, c):
    """Time for m dv/dt = F - c(s) v, ds/dt = -v from gap s0 at rest to reach s_end: fine RK4
    with a step well below the relaxation time m / c(s)."""
    t, s, v = 0.0, s0, 0.0
    while s > s_end:
        h = min(0.05, 0.02 * m / max(c(s), 1e-30), 0.02 * (s - s_end + 1e-12) / max(v, 1e-30))
        h = max(h, 1e-6)

        def f(s_, v_):
            return -v_, (F - c(s_) * v_) / m

        k1 = f(s, v)
        k2 = f(s + 0.5 * h * k1[0], v + 0.5 * h * k1[1])
        k3 = f(s + 0.5 * h * k2[0], v + 0.5 * h * k2[1])
        k4 = f(s + h * k3[0], v + h * k3[1])
        s += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        t += h
        if t > 1e8:
            break
    return t


def lubrication_approach(eps: float, delta: float, a: float, nu: float, ratio: float, speed: float) -> dict:
    """A free sphere pushed by a constant force towards a fixed one, with nothing but the radial
    lubrication between them (solver/particles/lubrication.py, implicit, one step = 1): the time
    from gap delta a to gap 2 eps a against the exact solution of the same law (RK4), and the
    smallest gap reached before it (must stay positive). The force drives the pair at `speed`
    at gap 0.1 a, a bed's collision speed scale."""
    rho = 1.0
    m = (ratio - 1.0) * 4 / 3 * math.pi * a**3
    coef = lambda s: lubrication.coefficient(s, a, rho, nu, delta * a, eps * a)  # noqa: E731  (lattice units)
    F = coef(0.1 * a) * speed if 0.1 < delta else coef(0.5 * delta * a) * speed
    s0, s_end = delta * a, 2 * eps * a
    x = np.array([[0.0, 0.0, 0.0], [2 * a + s0, 0.0, 0.0]])
    v = np.zeros((2, 3))
    fixed = np.array([True, False])
    start = np.array([0, 1, 2], dtype=np.int64)
    partners = np.array([1, 0], dtype=np.int64)
    fout = np.zeros((2, 3))
    t, gap_min, failed, cause = 0, s0, None, ""
    while True:
        v[1, 0] -= F / m
        lubrication.apply(x, v, fixed, a, m, rho, nu, delta * a, eps * a, 1.0, 1e9, 1e9, start, partners, fout)
        x[1] += v[1]
        t += 1
        gap = x[1, 0] - 2 * a
        gap_min = min(gap_min, gap)
        if not math.isfinite(gap):
            failed, cause = t, "non-finite gap"
            break
        if gap <= s_end or t > 10**7:
            break
    ref = _lubrication_reference(s0, s_end, F, m, coef)
    err = abs(t / ref - 1.0) if failed is None else math.nan
    return _row("lubrication", {"probe": "approach", "eps": eps, "delta": delta, "a": a, "steps": t,
                                "delta_lattice": delta * a},
                failed, cause, err, "|approach time / exact - 1|", min_gap=float(gap_min),
                kdt_at_eps=float(coef(eps * a) / m))


def pour(restitution: float, friction: float, v_elastic: float, bed: dict, max_collisions: int) -> dict:
    """A small bed poured through vacuum (the generator's own pour, solver/particles/bed.py):
    whether it comes to rest, the collision budget, and the energy balance: the largest rise of
    the total energy (kinetic, rotational, potential; a = m = g = 1) above its running minimum,
    per sphere and m g a (collisions can only take energy out; the symplectic free flight
    changes it by O(g dt v dt))."""
    from ..particles.bed import load_bed_config

    mu = ".inf" if math.isinf(friction) else repr(float(friction))  # YAML's spelling of infinity
    cfg = load_bed_config([f"{k}={v}" for k, v in bed.items()] + [f"pour.restitution={restitution!r}",
                          f"pour.friction={mu}", f"pour.v_elastic={v_elastic!r}"])
    x, fixed, L, W = initial_pour(cfg)
    p = cfg["pour"]
    v, w = np.zeros_like(x), np.zeros_like(x)
    mob = ~fixed
    dt = p["dt"]

    def energy():
        return float((0.5 * (v[mob] ** 2).sum(axis=1) + 0.2 * (w[mob] ** 2).sum(axis=1) + x[mob, 2]).sum())

    e_min = energy()
    gain, most, calm, failed, cause, rest_time = 0.0, 0, 0, None, "", math.nan
    steps = int(p["max_time"] / dt)
    for s in range(steps):
        v[mob, 2] -= dt
        try:
            n = advance(x, v, w, fixed, 1.0, dt, (L, W, np.inf), restitution, friction, v_elastic=v_elastic,
                        max_collisions=max_collisions, walls=(True, False))
        except CollisionBudgetError as exc:
            failed, cause = s, str(exc)
            break
        most = max(most, n)
        e = energy()
        gain = max(gain, e - e_min)
        e_min = min(e_min, e)
        speed = float(np.sqrt((v[mob] ** 2).sum(axis=1)).max())
        calm = calm + 1 if speed < p["rest_speed"] else 0
        if calm >= p["rest_steps"] and math.isnan(rest_time):
            rest_time = (s + 1) * dt
            break
    overlap = min_gap(x, fixed, 1.0, (L, W, np.inf)) < -1e-9
    if overlap and failed is None:
        failed, cause = s, "overlapping spheres"
    return _row("collisions", {"restitution": restitution, "friction": friction, "v_elastic": v_elastic,
                               "steps": s + 1}, failed, cause, gain / int(mob.sum()),
                "energy rise above its running minimum, per sphere (m g a)", at_rest=not math.isnan(rest_time),
                rest_time=rest_time, most_collisions_per_step=most, budget=max_collisions)


def forcing_contact(iterations: int, scaling: str, fraction: float, a: float, nu: float, wall_speed: float,
                    steps: int, a_g_forcing: dict, calibrated_nu: float | None = None, axis: str = "forcing") -> dict:
    """Two fixed spheres touching side by side (gap 0, the supports overlapping: the row sums
    are largest there) in the shear of a moving top wall: the no-slip residual at the end per
    its value at mid-run (above 1: the error mode grows) and per the wall speed. The input
    radius is the calibrated one of a_g_forcing for every variant (the stability question
    does not hinge on the ~0.1 spacing the calibration would change), at calibrated_nu when
    the probe runs at another viscosity (the tau axis: the coupled step near tau = 1/2)."""
    nx, ny, nz = int(round(8 * a)), int(round(4 * a)), int(round(6 * a))
    forcing = {"iterations": iterations, "scaling": scaling, "fraction": fraction}
    sc = scene({"name": "probe_contact", "domain": {"nx": nx, "ny": ny, "nz": nz},
                "walls": {"top": {"velocity": [wall_speed, 0.0]}}, "fluid": {"nu": nu}, "initial": {"kind": "shear"},
                "particles": {"radius": a, "ibm": forcing,
                              "spheres": [{"kind": "fixed", "position": [nx / 2 - a, ny / 2, nz / 2]},
                                          {"kind": "fixed", "position": [nx / 2 + a, ny / 2, nz / 2]}]}})
    st = Stepper(sc, a_g=a_g_for(a, calibrated_nu or nu, "float64", Forcing.from_section(a_g_forcing)))
    res = []
    failed, cause = advance_checked(st, steps, every=10, on_chunk=lambda s: res.append(s.residual))
    growth, level = math.nan, math.nan
    if failed is None:
        growth = res[-1] / res[len(res) // 2]
        level = res[-1] / wall_speed
    return _row(axis, {"iterations": iterations, "scaling": scaling, "fraction": fraction, "a": a, "steps": steps,
                       "tau": units.tau_from_nu(nu), "collision": "trt", "speed": wall_speed, "probe": "contact"},
                failed, cause, level, "no-slip residual / wall speed at the end", residual_growth=growth)
