"""Immersed boundary (direct forcing) for rigid spheres (paper Sec. III, second paragraph).

Surface points. Each sphere's surface is a set of N points of near-uniform spacing (0.7 lattice
spacings by default, as in the paper), placed on a golden-angle (Fibonacci) spiral; each point
carries the volume dV = (4 pi a^2 / N) * 1 (Uhlmann 2005: surface element times one lattice
spacing), so that spreading and interpolation are adjoint.

Direct forcing (Uhlmann 2005, with the multi-direct-forcing iterations of Luo et al. 2007):
the fluid velocity u* (Guo's u, without the boundary force) is interpolated to the points with a
regularized delta kernel (3-point kernel of Roma et al. 1999 by default, Peskin's 4-point
kernel selectable); the point force F = 2 rho (U_s - U) that corrects it to the surface velocity
U_s = u_p + w_p x (X - x_p) is spread back with the same kernel as a force density, which the
Guo forcing of the next stream-collide applies (the factor 2: a force density f changes Guo's
velocity by f / (2 rho)). With several iterations the residual is interpolated again from
u* + f / (2 rho) and corrected.

Force and torque on a sphere are minus the sum of what was spread,
F_ibm = -sum_L F_L dV_L and T_ibm = -sum_L (X_L - x_p) x F_L dV_L; for a free sphere the
equations of motion add the rate of change of the momentum of the fluid inside it (rigid-body
approximation, Uhlmann 2005 Eq. (17); Kempe & Froehlich 2012), rho V_p du_p/dt.

Lattice node (i, j, k) has its centre at (i + 1/2, j + 1/2, k + 1/2); periodic in x and y;
nodes beyond the walls in z are not part of the kernel's support (it is truncated there).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange


KERNELS = {"roma3": 0, "peskin4": 1}


def surface_points(a: float, spacing: float = 0.7):
    """Unit normals (N, 3) of N near-uniform points on a sphere of radius a, and dV per point."""
    n = max(12, int(round(4 * math.pi * a * a / spacing**2)))
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z * z)
    phi = math.pi * (3 - math.sqrt(5)) * k
    nrm = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    return nrm, 4 * math.pi * a * a / n


@njit(cache=True, inline="always")
def delta1(r, kind):
    r = abs(r)
    if kind == 0:  # Roma, Peskin & Berger (1999), 3-point
        if r <= 0.5:
            return (1.0 + math.sqrt(1.0 - 3.0 * r * r)) / 3.0
        if r <= 1.5:
            return (5.0 - 3.0 * r - math.sqrt(max(0.0, 1.0 - 3.0 * (1.0 - r) ** 2))) / 6.0
        return 0.0
    # Peskin (2002), 4-point
    if r <= 1.0:
        return (3.0 - 2.0 * r + math.sqrt(1.0 + 4.0 * r - 4.0 * r * r)) / 8.0
    if r <= 2.0:
        return (5.0 - 2.0 * r - math.sqrt(max(0.0, -7.0 + 12.0 * r - 4.0 * r * r))) / 8.0
    return 0.0


@njit(cache=True, parallel=True)
def support_weights(X, kind):
    """First node index (N, 3) and 1-D kernel weights (N, 3, m) of each point's support,
    m = 3 (Roma) or 4 (Peskin); node n has its centre at n + 1/2. The tensor product of the
    three 1-D weights is the 3-D kernel, so 3m delta evaluations serve the m^3 nodes."""
    m = 3 if kind == 0 else 4
    hw = 1.5 if kind == 0 else 2.0
    n = X.shape[0]
    i0 = np.empty((n, 3), dtype=np.int64)
    wts = np.empty((n, 3, m))
    for L in prange(n):
        for d in range(3):
            c = X[L, d] - 0.5
            first = int(math.ceil(c - hw))
            i0[L, d] = first
            for k in range(m):
                wts[L, d, k] = delta1(first + k - c, kind)
    return i0, wts


@njit(cache=True, parallel=True)
def interpolate_w(u, i0, wts, out):
    """out[L] = sum over the support of u(x) delta(x - X_L) (periodic x, y; z truncated)."""
    nz, ny, nx = u.shape[1], u.shape[2], u.shape[3]
    m = wts.shape[2]
    for L in prange(i0.shape[0]):
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        for a in range(m):
            k = i0[L, 2] + a
            if k < 0 or k >= nz:
                continue
            for b in range(m):
                jj = (i0[L, 1] + b) % ny
                wzy = wts[L, 2, a] * wts[L, 1, b]
                for c in range(m):
                    ii = (i0[L, 0] + c) % nx
                    d = wzy * wts[L, 0, c]
                    s0 += d * u[0, k, jj, ii]
                    s1 += d * u[1, k, jj, ii]
                    s2 += d * u[2, k, jj, ii]
        out[L, 0] = s0
        out[L, 1] = s1
        out[L, 2] = s2


@njit(cache=True)
def spread_w(F, dV, i0, wts, field):
    """field(x) += sum_L F_L dV delta(x - X_L) (serial: neighbouring points share nodes)."""
    nz, ny, nx = field.shape[1], field.shape[2], field.shape[3]
    m = wts.shape[2]
    for L in range(i0.shape[0]):
        f0 = F[L, 0] * dV
        f1 = F[L, 1] * dV
        f2 = F[L, 2] * dV
        for a in range(m):
            k = i0[L, 2] + a
            if k < 0 or k >= nz:
                continue
            for b in range(m):
                jj = (i0[L, 1] + b) % ny
                wzy = wts[L, 2, a] * wts[L, 1, b]
                for c in range(m):
                    ii = (i0[L, 0] + c) % nx
                    d = wzy * wts[L, 0, c]
                    field[0, k, jj, ii] += d * f0
                    field[1, k, jj, ii] += d * f1
                    field[2, k, jj, ii] += d * f2


class SphereBoundary:
    """Surface points of a set of equal spheres and the direct-forcing step on a Fluid."""

    def __init__(self, a_g: float, spacing: float = 0.7, kernel: str = "roma3", iterations: int = 1):
        if kernel not in KERNELS:
            raise ValueError(f"kernel {kernel!r}: allowed {', '.join(KERNELS)}")
        self.a_g = float(a_g)
        self.normals, self.dV = surface_points(a_g, spacing)
        self.kind = KERNELS[kernel]
        self.iterations = int(iterations)

    def points(self, x):
        """(n_spheres * N, 3) positions of all surface points; x (n, 3) sphere centres."""
        return (x[:, None, :] + self.a_g * self.normals[None, :, :]).reshape(-1, 3)

    def surface_velocity(self, v, w):
        r = self.a_g * self.normals[None, :, :]
        return (v[:, None, :] + np.cross(w[:, None, :], r)).reshape(-1, 3)

    def force(self, fluid, x, v, w, rho=1.0):
        """Fill fluid.field with the boundary force for the next stream-collide; return the
        hydrodynamic force and torque (n, 3) on the spheres (minus what was spread) and the
        largest no-slip residual |U_s - U| after forcing."""
        fluid.field[:] = 0.0
        X = self.points(x)
        Us = self.surface_velocity(v, w)
        Ustar = np.empty_like(X)
        i0, wts = support_weights(X, self.kind)
        # u* on the whole lattice with the parallel moments kernel (the field is zero), then
        # interpolated to the points
        _, ustar = fluid.macroscopic()
        interpolate_w(ustar, i0, wts, Ustar)
        FL = np.zeros_like(X)
        U = Ustar.copy()
        Uf = np.empty_like(X)
        for _ in range(self.iterations):
            dF = 2.0 * rho * (Us - U)
            FL += dF
            spread_w(dF, self.dV, i0, wts, fluid.field)
            # u = u* + f / (2 rho): interpolating it needs the spread field only
            interpolate_w(fluid.field, i0, wts, Uf)
            U = Ustar + Uf / (2.0 * rho)
        residual = float(np.abs(Us - U).max())
        n = len(x)
        FLs = FL.reshape(n, -1, 3) * self.dV
        F = -FLs.sum(axis=1)
        T = -np.cross(self.a_g * self.normals[None, :, :], FLs).sum(axis=1)
        return F, T, residual

