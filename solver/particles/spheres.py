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
unstable as rho_p / rho -> 1 (Uhlmann 2005); the stability map measures where
(config/envelope.yaml: density_ratio_min, with and without the scheme below).
The forcing drives the fluid around the surface to the sphere's velocity within one step, so a
change du_p of the sphere's velocity comes back in the next step's force as a reaction -m_s du_p
(m_s, I_s: SphereBoundary.constraint_inertia, a few rho V and rho I; the book's immersed-boundary
chapter gives the measured values). Explicitly that feeds back with a factor of about -m_s / m_e per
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
solver/particles/advance.py). The paper does not state its integrator; this one is first order,
which matches the first-order coupling of the forcing to the fluid step.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..config.enums import SphereKind
from ..config.schema import default_of
from .layout import sphere_list


class Spheres:
    """Positions, velocities and kinds of equal spheres (arrays (n, 3); lattice units)."""

    def __init__(self, a, x, v=None, w=None, kind=None, density_ratio=None, gravity=(0.0, 0.0, 0.0),
                 box=None, z_periodic=False):
        self.a = float(a)
        self.x = np.array(x, dtype=np.float64).reshape(-1, 3)
        n = len(self.x)
        self.v = np.zeros((n, 3)) if v is None else np.array(v, dtype=np.float64).reshape(n, 3)
        self.w = np.zeros((n, 3)) if w is None else np.array(w, dtype=np.float64).reshape(n, 3)
        self.kind = (np.full(n, SphereKind.FREE, dtype=np.int8) if kind is None
                     else np.array([SphereKind.parse(k) for k in kind], dtype=np.int8))
        # left out: the scene schema's particles.density_ratio
        self.density_ratio = float(default_of("particles.density_ratio") if density_ratio is None else density_ratio)
        self.g = np.asarray(gravity, dtype=np.float64)
        self.box = None if box is None else tuple(float(b) for b in box)
        self.z_periodic = bool(z_periodic)
        self.free = self.kind == SphereKind.FREE
        self.obstacle = ~self.free  # what collisions and lubrication treat as immovable
        self.moving = self.kind != SphereKind.FIXED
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
        # du(t) of the last velocity update (module docstring): collisions and lubrication since
        # the forcing before included; its reaction -m_s du is in the forcing's force (recorded,
        # so that analysis can take the resolved force without it)
        self.du = np.zeros_like(self.v)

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
        _accelerate(self.v, self.w, self._v_last, self._w_last, self.du, self.free, np.ascontiguousarray(F),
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
def _accelerate(v, w, v_last, w_last, du, free, F, T, g, dt, m_e, i_e, m_s, i_s):
    """The virtual-mass velocity update of the module docstring, sphere by sphere."""
    for k in range(v.shape[0]):
        if not free[k]:
            continue
        for d in range(3):
            dv = v[k, d] - v_last[k, d]
            dw = w[k, d] - w_last[k, d]
            du[k, d] = dv
            v_last[k, d] = v[k, d]
            w_last[k, d] = w[k, d]
            v[k, d] += (dt * (F[k, d] + m_e * g[d]) + m_s * dv) / (m_e + m_s)
            w[k, d] += (dt * T[k, d] + i_s * dw) / (i_e + i_s)


def from_scene(scene: dict) -> Spheres:
    p = scene["particles"]
    d = scene["domain"]
    x, v, w, kinds = sphere_list(scene)
    return Spheres(p["radius"], x, v, w, kinds, p["density_ratio"], p["gravity"], box=(d["nx"], d["ny"], d["nz"]),
                   z_periodic=scene["boundaries"]["z"] == "periodic")


