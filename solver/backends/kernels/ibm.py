"""Per-point bodies of the immersed boundary, written once (see the package docstring): the
regularized delta, a surface point's position and velocity, its support (first node, weights,
node indices), interpolation at a point, what a point spreads, one direct-forcing correction,
and a sphere's force and torque. The method: solver/ibm.py; the loops: solver/backends/cpu/ibm.py,
ibm_blocks.py and solver/backends/cuda/ibm.py.

Lattice node (i, j, k) has its centre at (i + 1/2, j + 1/2, k + 1/2); x and y are periodic; z is
periodic or bounded by walls, beyond which a support is truncated.
"""
from __future__ import annotations

import math

from numba import njit


@njit(cache=True, inline="always")
def delta1(r, kind):
    """1-D regularized delta: kind 0 the 3-point kernel of Roma, Peskin & Berger (1999),
    kind 1 Peskin's (2002) 4-point kernel."""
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


@njit(cache=True, inline="always")
def surface_point(s, p, L, xc, vc, wc, normals, radius, X, Us):
    """Point p of sphere s (index L = s*N + p, sphere-major): its position X_L = x_s + a n_p and
    rigid-body velocity Us_L = u_s + w_s x (X_L - x_s)."""
    r0 = radius * normals[p, 0]
    r1 = radius * normals[p, 1]
    r2 = radius * normals[p, 2]
    X[L, 0] = xc[s, 0] + r0
    X[L, 1] = xc[s, 1] + r1
    X[L, 2] = xc[s, 2] + r2
    Us[L, 0] = vc[s, 0] + wc[s, 1] * r2 - wc[s, 2] * r1
    Us[L, 1] = vc[s, 1] + wc[s, 2] * r0 - wc[s, 0] * r2
    Us[L, 2] = vc[s, 2] + wc[s, 0] * r1 - wc[s, 1] * r0


@njit(cache=True, inline="always")
def support_point(L, X, kind, i0, wts):
    """First node i0[L] and 1-D kernel weights wts[L] (3, m) of point L's support, m = 3 (Roma)
    or 4 (Peskin): the tensor product of the three 1-D weights is the 3-D kernel, so 3m delta
    evaluations serve the m^3 nodes."""
    m = wts.shape[2]
    hw = 0.5 * m
    for d in range(3):
        c = X[L, d] - 0.5
        first = int(math.ceil(c - hw))
        i0[L, d] = first
        for k in range(m):
            wts[L, d, k] = delta1(first + k - c, kind)


@njit(cache=True, inline="always")
def plane(k, nz, z_periodic):
    """Plane index of support plane k, or -1 beyond a wall."""
    if z_periodic:
        return k % nz
    if k < 0 or k >= nz:
        return -1
    return k


@njit(cache=True, inline="always")
def wrapped(first, m, n, out):
    """out[c] = (first + c) mod n for c < m, without a division per node."""
    v = first % n
    for c in range(m):
        out[c] = v
        v += 1
        if v == n:
            v = 0


@njit(cache=True, inline="always")
def support_nodes(L, i0, m, nx, ny, nz, z_periodic, ii, jj, kk):
    """The node indices of point L's support: columns ii, rows jj and planes kk (kk[a] < 0: a
    plane beyond a wall, not part of the support)."""
    wrapped(i0[L, 0], m, nx, ii)
    wrapped(i0[L, 1], m, ny, jj)
    for a in range(m):
        kk[a] = plane(i0[L, 2] + a, nz, z_periodic)


@njit(cache=True, inline="always")
def interp_point(u, aux, na, L, wts, ii, jj, kk, m):
    """u (3 components) and, when na > 0, aux[0] interpolated at point L over its support nodes
    kk x jj x ii (kk[a] < 0: a plane beyond a wall, not part of the support)."""
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    sa = 0.0
    for a in range(m):
        k = kk[a]
        if k < 0:
            continue
        for b in range(m):
            j = jj[b]
            wzy = wts[L, 2, a] * wts[L, 1, b]
            for c in range(m):
                i = ii[c]
                d = wzy * wts[L, 0, c]
                s0 += d * u[0, k, j, i]
                s1 += d * u[1, k, j, i]
                s2 += d * u[2, k, j, i]
                if na > 0:
                    sa += d * aux[0, k, j, i]
    return s0, s1, s2, sa


@njit(cache=True, inline="always")
def interpolate_at(L, u, aux, na, i0, wts, m, nx, ny, nz, z_periodic, ii, jj, kk, out, out_aux):
    """out[L] = u (3 components) interpolated at point L over its support, and out_aux[L, 0] = aux[0]
    there when na > 0 (ii, jj, kk: scratch for the support's node indices)."""
    support_nodes(L, i0, m, nx, ny, nz, z_periodic, ii, jj, kk)
    s0, s1, s2, sa = interp_point(u, aux, na, L, wts, ii, jj, kk, m)
    out[L, 0] = s0
    out[L, 1] = s1
    out[L, 2] = s2
    if na > 0:
        out_aux[L, 0] = sa


@njit(cache=True, inline="always")
def point_force(F, L, dV, nc):
    """What point L spreads per unit weight: its force times its volume, F_L dV (a 3-component
    field), or its volume dV alone (a one-component field: the row sums' spreading)."""
    if nc == 3:
        return F[L, 0] * dV, F[L, 1] * dV, F[L, 2] * dV
    return dV, 0.0, 0.0


@njit(cache=True, inline="always")
def add(field, c, k, j, i, v):
    """field[c, k, j, i] += v: how a body accumulates into a field shared by points (one writer
    per node on the CPU; a GPU's kernels swap in an atomic add: solver/backends/cuda/device.py)."""
    field[c, k, j, i] += v


@njit(cache=True, inline="always")
def spread_point(L, F, dV, nc, i0, wts, m, nx, ny, nz, z_periodic, k_lo, k_hi, ii, jj, field):
    """What point L spreads onto the planes k_lo <= k < k_hi of its support: F_L dV delta (or dV
    delta onto a one-component field: point_force), weights z, y, x, nodes plane, row, x
    (ii, jj: scratch for the support's columns and rows)."""
    f0, f1, f2 = point_force(F, L, dV, nc)
    wrapped(i0[L, 0], m, nx, ii)
    wrapped(i0[L, 1], m, ny, jj)
    for a in range(m):
        k = plane(i0[L, 2] + a, nz, z_periodic)
        if k < k_lo or k >= k_hi:
            continue
        for b in range(m):
            j = jj[b]
            wzy = wts[L, 2, a] * wts[L, 1, b]
            for c in range(m):
                i = ii[c]
                d = wzy * wts[L, 0, c]
                add(field, 0, k, j, i, d * f0)
                if nc == 3:
                    add(field, 1, k, j, i, d * f1)
                    add(field, 2, k, j, i, d * f2)


@njit(cache=True, inline="always")
def correct_point(L, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
    """One direct-forcing correction at point L: U = u* + f/(2 rho) interpolated,
    dF = 2 rho s_L (Us - U), FL += dF; s_L is the point's scale (1, or 1 / row sum when scaled)."""
    c = two_rho * scale[L]
    for d in range(3):
        e = Us[L, d] - (Ustar[L, d] + half_inv_rho * Uf[L, d])
        dF[L, d] = c * e
        FL[L, d] += c * e


@njit(cache=True, inline="always")
def correct_at(L, first, src, aux, na, i0, wts, m, nx, ny, nz, z_periodic, ii, jj, kk, Us, Ustar, Uf, scale,
               fraction, half_inv_rho, two_rho, FL, dF):
    """One direct-forcing pass at point L, interpolation and correction in one: on the first
    pass src is u*, interpolated into Ustar, with (na > 0) the spread point volumes aux, whose
    interpolation is the row sum (scale = fraction / row sum), and FL starts from 0; on a later
    pass src is the spread force field, interpolated into Uf. Then correct_point."""
    support_nodes(L, i0, m, nx, ny, nz, z_periodic, ii, jj, kk)
    s0, s1, s2, sa = interp_point(src, aux, na, L, wts, ii, jj, kk, m)
    if first:
        Ustar[L, 0] = s0
        Ustar[L, 1] = s1
        Ustar[L, 2] = s2
        if na > 0:
            scale[L] = fraction / sa
        for d in range(3):
            Uf[L, d] = 0.0
            FL[L, d] = 0.0
    else:
        Uf[L, 0] = s0
        Uf[L, 1] = s1
        Uf[L, 2] = s2
    correct_point(L, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF)


@njit(cache=True, inline="always")
def point_moment(L, p, FL, dV, normals, radius):
    """What point L (point p of its sphere) spread, F_L dV, and its moment about the centre,
    (X_L - x_p) x F_L dV."""
    g0 = FL[L, 0] * dV
    g1 = FL[L, 1] * dV
    g2 = FL[L, 2] * dV
    r0 = radius * normals[p, 0]
    r1 = radius * normals[p, 1]
    r2 = radius * normals[p, 2]
    return g0, g1, g2, r1 * g2 - r2 * g1, r2 * g0 - r0 * g2, r0 * g1 - r1 * g0


@njit(cache=True, inline="always")
def sphere_total(s, FL, dV, normals, radius, F, T):
    """Force and torque on sphere s: minus the sum of what its points spread."""
    n = normals.shape[0]
    f0 = f1 = f2 = t0 = t1 = t2 = 0.0
    for p in range(n):
        g0, g1, g2, m0, m1, m2 = point_moment(s * n + p, p, FL, dV, normals, radius)
        f0 += g0
        f1 += g1
        f2 += g2
        t0 += m0
        t1 += m1
        t2 += m2
    F[s, 0] = -f0
    F[s, 1] = -f1
    F[s, 2] = -f2
    T[s, 0] = -t0
    T[s, 1] = -t1
    T[s, 2] = -t2
