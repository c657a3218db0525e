"""Radial lubrication between sphere surfaces closer than delta (paper Eqs. (4)-(5)).

Nguyen & Ladd (2002) correction for the unresolved gap, for equal spheres i, j of radius a:
  F_lub = 3/2 pi rho nu a^2 (1/s - 1/delta) (n . du),   s <= delta,   F_lub = 0 otherwise,
  F_lub,i = F_lub n,  F_lub,j = -F_lub n,   du = u_j - u_i,  s = |x_j - x_i| - 2a.
Below s = eps the coefficient is held at its value at s = eps (saturation for surface roughness
and stability). The paper prints the saturated form as (1/eps - 1/s), which changes sign below
eps; we read it as the saturated value (1/eps - 1/delta), continuous at s = eps, which is what
saturation means. Tangential lubrication is not modelled, as in the paper.

Integration: the force is stiff (relaxation rate 2c/m of the order of 10 per step at s = eps at the
paper's settings), so it is applied implicitly, after the other forces have updated the
velocities. For one pair with coefficient c the normal relative velocity obeys
m d(vn)/dt = (other forces) - 2 c vn (c vn for a fixed partner); backward Euler gives
vn_new = vn / (1 + k dt), k = 2c/m (c/m), applied pair by pair (sequentially, Gauss-Seidel-like;
Nguyen & Ladd solve the coupled set at once). This is unconditionally stable, conserves linear
momentum exactly, and keeps the right overdamped limit: two spheres pushed together by a force
F approach at vn = -F/c even when k dt >> 1 (an exponential of the lubrication alone would let
them stall).
"""
from __future__ import annotations

import math

from numba import njit

from .neighbours import min_image


@njit(cache=True, inline="always")
def coefficient(s, a, rho, nu, delta, eps):
    """c(s) in F_lub = c(s) (n . du): zero beyond delta, saturated below eps (Eq. (5))."""
    if s > delta:
        return 0.0
    return 1.5 * math.pi * rho * nu * a * a * (1.0 / max(s, eps) - 1.0 / delta)


@njit(cache=True, inline="always")
def _kick(v, force_out, i, dv, nx, ny, nz, mass, dt):
    """u_i += dv n, and the mean force m dv / dt along n into force_out."""
    f = mass * dv / dt
    v[i, 0] += dv * nx
    v[i, 1] += dv * ny
    v[i, 2] += dv * nz
    force_out[i, 0] += f * nx
    force_out[i, 1] += f * ny
    force_out[i, 2] += f * nz


@njit(cache=True)
def apply(x, v, fixed, a, mass, rho, nu, delta, eps, dt, Lx, Ly, start, partners, force_out):
    """Implicit lubrication impulses over one step, in place on v. force_out (n, 3) receives
    the mean lubrication force over the step, m dv/dt, for the datasets."""
    n = x.shape[0]
    for i in range(n):
        for k in range(start[i], start[i + 1]):
            j = partners[k]
            if j < i and not fixed[j]:
                continue  # each mobile pair once; mobile-fixed pairs from the mobile side
            if fixed[i]:
                continue
            rx = min_image(x[j, 0] - x[i, 0], Lx)
            ry = min_image(x[j, 1] - x[i, 1], Ly)
            rz = x[j, 2] - x[i, 2]
            r = math.sqrt(rx * rx + ry * ry + rz * rz)
            s = r - 2.0 * a
            c = coefficient(s, a, rho, nu, delta, eps)
            if c == 0.0:
                continue
            nx = rx / r
            ny = ry / r
            nz = rz / r
            if fixed[j]:
                vn = -(v[i, 0] * nx + v[i, 1] * ny + v[i, 2] * nz)
                kdt = c / mass * dt
                _kick(v, force_out, i, vn * kdt / (1.0 + kdt), nx, ny, nz, mass, dt)  # change of u_i . n
            else:
                vn = ((v[j, 0] - v[i, 0]) * nx + (v[j, 1] - v[i, 1]) * ny + (v[j, 2] - v[i, 2]) * nz)
                kdt = 2.0 * c / mass * dt
                half = 0.5 * vn * kdt / (1.0 + kdt)
                _kick(v, force_out, i, half, nx, ny, nz, mass, dt)
                _kick(v, force_out, j, -half, nx, ny, nz, mass, dt)
