"""CUDA kernels of the immersed boundary: the same operations as solver/backends/cpu/ibm.py, one
thread per surface point (or per lattice node, or per sphere).

Interpolation is a gather (each point sums its own support) and is deterministic. Spreading is a
scatter: each point adds to the m^3 nodes of its support with atomics, so where supports overlap
the sums are taken in an order that varies from run to run; a spread field then differs from the
CPU's, and between two runs, by round-off only (tests/cuda_sim states the bound). The CPU backend
is bit-reproducible; this one is reproducible to round-off.
"""
from __future__ import annotations

import math

from numba import cuda, float64

from .fluid import cell, pulled, wrap


@cuda.jit(device=True)
def delta1(r, kind):
    """1-D regularized delta (solver/backends/cpu/ibm.py::delta1): kind 0 Roma et al. (1999)
    3-point, kind 1 Peskin (2002) 4-point."""
    r = abs(r)
    if kind == 0:
        if r <= 0.5:
            return (1.0 + math.sqrt(1.0 - 3.0 * r * r)) / 3.0
        if r <= 1.5:
            return (5.0 - 3.0 * r - math.sqrt(max(0.0, 1.0 - 3.0 * (1.0 - r) ** 2))) / 6.0
        return 0.0
    if r <= 1.0:
        return (3.0 - 2.0 * r + math.sqrt(1.0 + 4.0 * r - 4.0 * r * r)) / 8.0
    if r <= 2.0:
        return (5.0 - 2.0 * r - math.sqrt(max(0.0, -7.0 + 12.0 * r - 4.0 * r * r))) / 8.0
    return 0.0


@cuda.jit(device=True)
def plane(k, nz, z_periodic):
    """Plane index of support plane k, or -1 beyond a wall."""
    if z_periodic:
        return wrap(k, nz)
    if k < 0 or k >= nz:
        return -1
    return k


@cuda.jit
def surface_state(xc, vc, wc, normals, radius, X, Us):
    """Positions and rigid-body velocities of the surface points, sphere-major."""
    n = normals.shape[0]
    L = cuda.grid(1)
    if L >= X.shape[0]:
        return
    s = L // n
    p = L - s * n
    r0 = radius * normals[p, 0]
    r1 = radius * normals[p, 1]
    r2 = radius * normals[p, 2]
    X[L, 0] = xc[s, 0] + r0
    X[L, 1] = xc[s, 1] + r1
    X[L, 2] = xc[s, 2] + r2
    Us[L, 0] = vc[s, 0] + wc[s, 1] * r2 - wc[s, 2] * r1
    Us[L, 1] = vc[s, 1] + wc[s, 2] * r0 - wc[s, 0] * r2
    Us[L, 2] = vc[s, 2] + wc[s, 0] * r1 - wc[s, 1] * r0


@cuda.jit
def support_weights(X, kind, i0, wts):
    """First node and 1-D kernel weights of each point's support."""
    L = cuda.grid(1)
    if L >= X.shape[0]:
        return
    m = wts.shape[2]
    hw = 0.5 * m
    for d in range(3):
        c = X[L, d] - 0.5
        first = int(math.ceil(c - hw))
        i0[L, d] = first
        for k in range(m):
            wts[L, d, k] = delta1(first + k - c, kind)


@cuda.jit
def clear_marked(mask, field, aux):
    """field = aux = mask = 0 where mask is set (the previous step's supports)."""
    nz, ny, nx = mask.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    if mask[z, y, x]:
        mask[z, y, x] = 0
        field[0, z, y, x] = 0.0
        field[1, z, y, x] = 0.0
        field[2, z, y, x] = 0.0
        for q in range(aux.shape[0]):
            aux[q, z, y, x] = 0.0


@cuda.jit
def mark_supports(i0, m, z_periodic, mask):
    """mask = 1 on every node of every support (concurrent stores all write 1)."""
    nz, ny, nx = mask.shape
    L = cuda.grid(1)
    if L >= i0.shape[0]:
        return
    for a in range(m):
        k = plane(i0[L, 2] + a, nz, z_periodic)
        if k < 0:
            continue
        for b in range(m):
            j = wrap(i0[L, 1] + b, ny)
            for c in range(m):
                mask[k, j, wrap(i0[L, 0] + c, nx)] = 1


@cuda.jit
def velocity_at_marked(h, mask, z_periodic, ubx, uby, utx, uty, gx, gy, gz, u_out):
    """u* = (sum_q c_q f_q + g/2) / rho at the marked nodes, from the populations the next stream
    delivers there (no boundary force: u* is what the forcing corrects)."""
    nq, nz, ny, nx = h.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    if not mask[z, y, x]:
        return
    f = cuda.local.array(19, float64)
    drho, jx, jy, jz = pulled(h, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty, f)
    inv = 1.0 / (1.0 + drho)
    u_out[0, z, y, x] = (jx + 0.5 * gx) * inv
    u_out[1, z, y, x] = (jy + 0.5 * gy) * inv
    u_out[2, z, y, x] = (jz + 0.5 * gz) * inv


@cuda.jit
def interpolate(u, aux, i0, wts, z_periodic, out, out_aux):
    """out[L] = sum over the support of u delta(x - X_L) (and the scalar aux field alike), in the
    CPU kernel's order of summation."""
    nz, ny, nx = u.shape[1], u.shape[2], u.shape[3]
    na = aux.shape[0]
    m = wts.shape[2]
    L = cuda.grid(1)
    if L >= i0.shape[0]:
        return
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    sa = 0.0
    for a in range(m):
        k = plane(i0[L, 2] + a, nz, z_periodic)
        if k < 0:
            continue
        for b in range(m):
            j = wrap(i0[L, 1] + b, ny)
            wzy = wts[L, 2, a] * wts[L, 1, b]
            for c in range(m):
                i = wrap(i0[L, 0] + c, nx)
                d = wzy * wts[L, 0, c]
                s0 += d * u[0, k, j, i]
                s1 += d * u[1, k, j, i]
                s2 += d * u[2, k, j, i]
                if na > 0:
                    sa += d * aux[0, k, j, i]
    out[L, 0] = s0
    out[L, 1] = s1
    out[L, 2] = s2
    if na > 0:
        out_aux[L, 0] = sa


@cuda.jit
def spread(F, dV, i0, wts, z_periodic, field):
    """field(x) += F_L dV delta(x - X_L) with atomics (module docstring); a one-component field
    receives the point volumes dV delta(x - X_L) instead (F is not read)."""
    nc = field.shape[0]
    nz, ny, nx = field.shape[1], field.shape[2], field.shape[3]
    m = wts.shape[2]
    L = cuda.grid(1)
    if L >= i0.shape[0]:
        return
    if nc == 3:
        f0 = F[L, 0] * dV
        f1 = F[L, 1] * dV
        f2 = F[L, 2] * dV
    else:
        f0 = dV
        f1 = 0.0
        f2 = 0.0
    for a in range(m):
        k = plane(i0[L, 2] + a, nz, z_periodic)
        if k < 0:
            continue
        for b in range(m):
            j = wrap(i0[L, 1] + b, ny)
            wzy = wts[L, 2, a] * wts[L, 1, b]
            for c in range(m):
                i = wrap(i0[L, 0] + c, nx)
                d = wzy * wts[L, 0, c]
                cuda.atomic.add(field, (0, k, j, i), d * f0)
                if nc == 3:
                    cuda.atomic.add(field, (1, k, j, i), d * f1)
                    cuda.atomic.add(field, (2, k, j, i), d * f2)


@cuda.jit
def correction(Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
    """dF = 2 rho s_L (Us - (u* + f / (2 rho))), FL += dF."""
    L = cuda.grid(1)
    if L >= Us.shape[0]:
        return
    c = two_rho * scale[L]
    for d in range(3):
        e = Us[L, d] - (Ustar[L, d] + half_inv_rho * Uf[L, d])
        dF[L, d] = c * e
        FL[L, d] += c * e


@cuda.jit
def sphere_totals(FL, dV, normals, radius, F, T):
    """Force and torque on each sphere (one thread per sphere): minus what its points spread."""
    n = normals.shape[0]
    s = cuda.grid(1)
    if s >= F.shape[0]:
        return
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    t0 = 0.0
    t1 = 0.0
    t2 = 0.0
    for p in range(n):
        L = s * n + p
        g0 = FL[L, 0] * dV
        g1 = FL[L, 1] * dV
        g2 = FL[L, 2] * dV
        r0 = radius * normals[p, 0]
        r1 = radius * normals[p, 1]
        r2 = radius * normals[p, 2]
        f0 += g0
        f1 += g1
        f2 += g2
        t0 += r1 * g2 - r2 * g1
        t1 += r2 * g0 - r0 * g2
        t2 += r0 * g1 - r1 * g0
    F[s, 0] = -f0
    F[s, 1] = -f1
    F[s, 2] = -f2
    T[s, 0] = -t0
    T[s, 1] = -t1
    T[s, 2] = -t2


@cuda.jit
def row_scale(fraction, rows, scale):
    """s_L = fraction / (M 1)_L."""
    L = cuda.grid(1)
    if L < scale.shape[0]:
        scale[L] = fraction / rows[L, 0]
