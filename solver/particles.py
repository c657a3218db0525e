"""Sphere state and the Newton-Euler update of the free spheres (paper Sec. III, second paragraph).

Every sphere has the hydrodynamic radius a. Kinds: fixed (at rest), prescribed (moves with
constant given velocities), free (moved by the fluid, its net weight and, in a bed, lubrication
and collisions).

Equations of motion of a free sphere, with the immersed-boundary force F_ibm and torque T_ibm
(minus what the surface points spread) and the rigid-body approximation of the fluid inside the
sphere (Uhlmann 2005, Eq. (17); Kempe & Froehlich 2012): the fluid inside moves with the sphere,
so the rate of change of its momentum, rho V du_p/dt, is part of the hydrodynamic force, and
  (rho_p - rho) V du_p/dt = F_ibm + F_other + (rho_p - rho) V g,
  (rho_p - rho) I' dw_p/dt = T_ibm,              I' = (2/5) a^2 (moment of inertia per mass),
with V = 4/3 pi a^3. The effective mass m_e = (rho_p - rho) V makes the explicit coupling
unstable as rho_p / rho -> 1, hence limits.density_ratio_min (1.2 after Uhlmann 2005).
The forcing drives the fluid around the surface to the sphere's velocity within one step, so a
change du_p of the sphere's velocity comes back in the next step's force as a reaction -m_s du_p
(m_s, I_s: SphereBoundary.constraint_inertia, about 2-3 rho V and 3-5 rho I at a = 4-6 with
three plain forcing passes or one row-sum-scaled pass). Explicitly that feeds back with a factor of about -m_s / m_e per
step, and the spin of a sphere at the paper's density ratio 4 (a = 4) oscillates with growing
amplitude (x1.2 per step; tests/validation/test_sphere_motion.py).
We use the virtual-mass scheme of Schwarz, Kempe & Froehlich (2015, J. Comput. Phys. 281,
591): the same term is added on both sides, implicitly on the left and with the previous
step's velocity change on the right,
  (m_e + m_s) du(t+1) = dt [F_ibm(t) + m_e g] + m_s du(t),   du(t) = u(t) - u(t-1),
(and likewise for w with I_s), which cancels the reaction, is stable for any density ratio
the explicit scheme is not, and changes nothing at steady state. The sphere's momentum differs
from the sum of the forces by m_s du(t) at any time, which vanishes when the motion is steady.

Integration: symplectic (semi-implicit) Euler with the fluid time step (Hairer, Lubich & Wanner,
Geometric Numerical Integration, 2nd ed. 2006, Sec. VI.3), u(t+1) as above, then positions over
the step with u(t+1), in straight lines (or event-driven with collisions,
solver/collisions.py). The paper does not state its integrator; this one is first order,
which matches the first-order coupling of the forcing to the fluid step.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

KINDS = {"fixed": 0, "prescribed": 1, "free": 2}


class Spheres:
    """Positions, velocities and kinds of equal spheres (arrays (n, 3); lattice units)."""

    def __init__(self, a, x, v=None, w=None, kind=None, density_ratio=4.0, gravity=(0.0, 0.0, 0.0),
                 box=None, z_periodic=False):
        self.a = float(a)
        self.x = np.array(x, dtype=np.float64).reshape(-1, 3)
        n = len(self.x)
        self.v = np.zeros((n, 3)) if v is None else np.array(v, dtype=np.float64).reshape(n, 3)
        self.w = np.zeros((n, 3)) if w is None else np.array(w, dtype=np.float64).reshape(n, 3)
        self.kind = (np.full(n, KINDS["free"], dtype=np.int8) if kind is None
                     else np.array([KINDS[k] if isinstance(k, str) else k for k in kind], dtype=np.int8))
        self.density_ratio = float(density_ratio)
        self.g = np.asarray(gravity, dtype=np.float64)
        self.box = None if box is None else tuple(float(b) for b in box)
        self.z_periodic = bool(z_periodic)
        self.free = self.kind == KINDS["free"]
        self.obstacle = ~self.free  # what collisions and lubrication treat as immovable
        self.moving = self.kind != KINDS["fixed"]
        self.v[~self.moving] = 0.0
        self.w[~self.moving] = 0.0
        self.volume = 4.0 / 3.0 * math.pi * self.a**3
        # effective (excess) mass and moment of inertia per unit fluid density: see the module
        # docstring for why the fluid inside the sphere is taken off
        self.m_eff = (self.density_ratio - 1.0) * self.volume
        self.i_eff = 0.4 * self.a**2 * self.m_eff
        self.m_virtual = 0.0
        self.i_virtual = 0.0
        self._v_last = self.v.copy()
        self._w_last = self.w.copy()

    def set_virtual_inertia(self, m_s: float, i_s: float):
        """The forcing's constraint mass and moment of inertia (see the module docstring)."""
        self.m_virtual = float(m_s)
        self.i_virtual = float(i_s)

    def __len__(self):
        return len(self.x)

    def net_weight(self) -> np.ndarray:
        """Total net weight (rho_p - rho) V g of the free spheres (fluid density 1)."""
        return self.m_eff * self.g * int(self.free.sum())

    def accelerate(self, F, T, dt=1.0):
        """Velocity update of the free spheres with the hydrodynamic force and torque F, T (per
        sphere, from the forcing at the present velocities) and the net weight, with the
        virtual-mass terms of the module docstring (u(t) - u(t-1) includes what collisions and
        lubrication changed since the last forcing)."""
        _accelerate(self.v, self.w, self._v_last, self._w_last, self.free, np.ascontiguousarray(F),
                    np.ascontiguousarray(T), self.g, float(dt), self.m_eff, self.i_eff, self.m_virtual,
                    self.i_virtual)

    def move(self, dt=1.0):
        """Straight-line motion of the moving spheres over dt (no collisions)."""
        m = self.moving
        self.x[m] += dt * self.v[m]
        self.wrap()

    def wrap(self):
        """Centres back into the periodic box (x, y; z too when it is periodic)."""
        if self.box is None:
            return
        for d in range(3 if self.z_periodic else 2):
            self.x[:, d] %= self.box[d]


@njit(cache=True)
def _accelerate(v, w, v_last, w_last, free, F, T, g, dt, m_e, i_e, m_s, i_s):
    """The virtual-mass velocity update of the module docstring, sphere by sphere."""
    for k in range(v.shape[0]):
        if not free[k]:
            continue
        for d in range(3):
            dv = v[k, d] - v_last[k, d]
            dw = w[k, d] - w_last[k, d]
            v_last[k, d] = v[k, d]
            w_last[k, d] = w[k, d]
            v[k, d] += (dt * (F[k, d] + m_e * g[d]) + m_s * dv) / (m_e + m_s)
            w[k, d] += (dt * T[k, d] + i_s * dw) / (i_e + i_s)


def read_bed(path, a: float):
    """Centres (lattice units) and kinds of a bed dataset's spheres (positions stored in radii;
    fixed spheres stay fixed, the others are free), and the bed's attributes."""
    import xarray as xr

    with xr.open_dataset(path) as ds:
        x = np.column_stack([ds.x.values, ds.y.values, ds.z.values]) * a
        kinds = np.where(ds.fixed.values.astype(bool), KINDS["fixed"], KINDS["free"]).astype(np.int8)
        attrs = dict(ds.attrs)
    return x, kinds, attrs


def sphere_list(scene: dict):
    """(positions, velocities, angular velocities, kinds) of the scene's spheres."""
    p = scene["particles"]
    if p.get("bed"):
        x, kinds, _ = read_bed(p["bed"]["path"], p["radius"])
        z = np.zeros_like(x)
        return x, z, z.copy(), kinds
    sph = p["spheres"]
    return ([s["position"] for s in sph], [s["velocity"] for s in sph], [s["angular_velocity"] for s in sph],
            [s["kind"] for s in sph])


def from_scene(scene: dict) -> Spheres:
    p = scene["particles"]
    d = scene["domain"]
    x, v, w, kinds = sphere_list(scene)
    return Spheres(p["radius"], x, v, w, kinds, p["density_ratio"], p["gravity"], box=(d["nx"], d["ny"], d["nz"]),
                   z_periodic=scene["boundaries"]["z"] == "periodic")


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


def scene_problems(scene: dict) -> list[str]:
    """What makes a scene's spheres impossible: overlaps with each other or with the walls,
    centres outside the domain, too light free spheres, a missing calibration entry."""
    p = scene.get("particles")
    if not p:
        return []
    from .calibration import a_g_for_scene
    from .errors import SceneError

    problems = []
    d = scene["domain"]
    L = np.array([d["nx"], d["ny"], d["nz"]], dtype=float)
    a = p["radius"]
    walls = scene["boundaries"]["z"] == "walls"
    if bool(p.get("bed")) == bool(p.get("spheres")):
        return problems + ["'particles': give exactly one of 'spheres' (a list) and 'bed' (a bed dataset)"]
    if p.get("bed"):
        import os

        path = p["bed"]["path"]
        if not os.path.exists(path):
            return problems + [f"'particles.bed.path' = {path!r}: no such file (make one with python -m solver bed -o {path})"]
        x, kinds, attrs = read_bed(path, a)
        for key, n, name in (("L_over_a", L[0], "nx"), ("W_over_a", L[1], "ny")):
            if abs(float(attrs[key]) * a - n) > 1e-6:
                problems.append(f"the bed is {attrs[key]:g} radii long in {name[1]} but 'domain.{name}' = {n:g} is not "
                                f"{attrs[key]:g} x particles.radius = {float(attrs[key]) * a:g}")
        kinds = ["free" if k == KINDS["free"] else "fixed" for k in kinds]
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
    if "free" in kinds and p["density_ratio"] <= scene["limits"]["density_ratio_min"]:
        problems.append(f"'particles.density_ratio' = {p['density_ratio']:g} with free spheres; allowed: > "
                        f"limits.density_ratio_min = {scene['limits']['density_ratio_min']:g} (explicit coupling "
                        f"is unstable for lighter spheres)")
    try:
        a_g_for_scene(scene)
    except SceneError as exc:
        problems.extend(f"'particles.radius': {m}" for m in exc.problems)
    return problems
