"""CPU (numba) kernels of the D3Q19 fluid: fused pull-stream + TRT/BGK collide, and moments.

Storage convention (shared by every backend): populations are stored as deviations from the
rest equilibrium, h_q = f_q - w_q, in an array h[q, z, y, x] with x contiguous. Storing
deviations keeps float32 round-off relative to the small non-equilibrium part instead of
to w_q (the "zero-centred" storage of lbmpy/waLBerla); rho = 1 + sum_q h_q.

h holds post-collision populations f*(t). One call of `stream_collide` pulls f*(t) from the
neighbours (periodic in x and y; periodic or halfway bounce-back walls in z), which gives the
pre-collision f(t+1); it computes the moments, collides with the two-relaxation-time (TRT)
operator and the Guo et al. (2002) forcing term, and writes f*(t+1) to the second lattice.

Each (z, y) row is first gathered into a small row buffer with contiguous shifted copies, then
collided in loops over x that LLVM vectorizes; memory traffic is one read and one write of each
population per cell update (304 bytes in float64).

Why not Somers' scheme (used in the paper)? Somers' (1993) scheme is a moment-space
(regularized, MRT-like) method without published code; the TRT operator with the Guo forcing is
its open, well-analysed equivalent for this purpose: second order in space, with the wall
location of halfway bounce-back fixed independently of viscosity when Lambda = 3/16 (Ginzburg
& d'Humieres 2003), which is the property that matters for a wall-bounded shear flow.

Kernels here are plain functions of arrays and scalars; orchestration (which kernels, in what
order) lives in solver/fluid.py; solver/backends/cuda/fluid.py holds the same step for a GPU.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..kernels.tables import CX, CY, CZ, FCX, FCY, FCZ, OPP, W  # noqa: F401  (the lattice, as kernels read it)


@njit(inline="always", boundscheck=False)
def bounce_back(h, q, z, y, zs, uwall, buf, lo, hi):
    """buf[q, lo:hi] for a population q whose source plane zs lies beyond a wall: halfway
    bounce-back with Ladd's moving-wall term, f_q(x) = f*_{opp q}(x) + 6 w_q c_q . u_w."""
    k = 0 if zs < 0 else 1
    corr = 6.0 * W[q] * (FCX[q] * uwall[k, 0] + FCY[q] * uwall[k, 1])
    for x in range(lo, hi):
        buf[q, x] = h[OPP[q], z, y, x] + corr


@njit(inline="always", boundscheck=False)
def _gather_row(h, z, y, buf, z_periodic, uwall):
    """Pre-collision populations of row (z, y): f_q(x) = f*_q(x - c_q).

    Halfway bounce-back at a wall (z = -1/2 or z = nz - 1/2) with the moving-wall term of
    Ladd (1994): f_q(x) = f*_{opp q}(x) + 6 w_q rho_w c_q . u_w, rho_w = 1. The wall term
    adds no mass because u_w is tangential and the +/- c pairs cancel.
    """
    nq, nz, ny, nx = h.shape
    for q in range(nq):
        cx = CX[q]
        zs = z - CZ[q]
        if zs < 0 or zs >= nz:
            if z_periodic:
                zs = zs % nz
            else:
                bounce_back(h, q, z, y, zs, uwall, buf, 0, nx)
                continue
        ys = y - CY[q]
        if ys < 0:
            ys += ny
        elif ys >= ny:
            ys -= ny
        src = h[q, zs, ys]
        dst = buf[q]
        if cx == 0:
            for x in range(nx):
                dst[x] = src[x]
        elif cx == 1:
            dst[0] = src[nx - 1]
            for x in range(1, nx):
                dst[x] = src[x - 1]
        else:
            for x in range(nx - 1):
                dst[x] = src[x + 1]
            dst[nx - 1] = src[0]


@njit(inline="always", boundscheck=False)
def _row_moments(buf, drho, ux, uy, uz, fx, fy, fz):
    """rho - 1 and the velocity u = (sum_q c_q f_q + F/2) / rho (Guo et al. 2002, Eq. 19)."""
    nx = buf.shape[1]
    for x in range(nx):
        drho[x] = 0.0
        ux[x] = 0.0
        uy[x] = 0.0
        uz[x] = 0.0
    for q in range(buf.shape[0]):
        b = buf[q]
        cx = FCX[q]
        cy = FCY[q]
        cz = FCZ[q]
        for x in range(nx):
            v = b[x]
            drho[x] += v
            ux[x] += cx * v
            uy[x] += cy * v
            uz[x] += cz * v
    for x in range(nx):
        inv = 1.0 / (1.0 + drho[x])
        ux[x] = (ux[x] + 0.5 * fx[x]) * inv
        uy[x] = (uy[x] + 0.5 * fy[x]) * inv
        uz[x] = (uz[x] + 0.5 * fz[x]) * inv


@njit(inline="always", boundscheck=False)
def _row_force(z, y, g, use_field, field, fx, fy, fz):
    nx = fx.shape[0]
    if use_field:
        for x in range(nx):
            fx[x] = g[0] + field[0, z, y, x]
            fy[x] = g[1] + field[1, z, y, x]
            fz[x] = g[2] + field[2, z, y, x]
    else:
        for x in range(nx):
            fx[x] = g[0]
            fy[x] = g[1]
            fz[x] = g[2]


@njit(inline="always", boundscheck=False)
def _row_state(h, z, y, buf, z_periodic, uwall, g, use_field, field, rows):
    """Gather row (z, y) into buf and put rho - 1, u and F into rows[0:7]."""
    _gather_row(h, z, y, buf, z_periodic, uwall)
    _row_force(z, y, g, use_field, field, rows[4], rows[5], rows[6])
    _row_moments(buf, rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6])


@njit(parallel=True, boundscheck=False)
def stream_collide(h_in, h_out, omega_p, omega_m, z_periodic, uwall, g, use_field, field):
    """One lattice-Boltzmann step h_in -> h_out (post-collision to post-collision).

    TRT (Ginzburg 2005): for each opposite pair (q, qb) with f+- = (f_q +- f_qb)/2,
      f*_q = f_q - omega_p (f+ - feq+) - omega_m (f- - feq-) + (1 - omega_p/2) S+ + (1 - omega_m/2) S-,
    feq the second-order equilibrium w_q rho (1 + 3 c.u + 9/2 (c.u)^2 - 3/2 u^2) and
    S = w_q [3 (c - u) + 9 (c.u) c] . F the Guo forcing term split into even (S+) and odd (S-)
    parts. BGK is the special case omega_m = omega_p.

    g: uniform body-force density (3,); field: a force-density field (3, nz, ny, nx) added
    when use_field is true (the immersed boundary's forcing).
    """
    nq, nz, ny, nx = h_in.shape
    kp = 1.0 - 0.5 * omega_p
    km = 1.0 - 0.5 * omega_m
    for z in prange(nz):
        buf = np.empty((nq, nx), dtype=h_in.dtype)
        rows = np.empty((9, nx))
        drho, ux, uy, uz, fx, fy, fz, usq, uf = rows[0], rows[1], rows[2], rows[3], rows[4], rows[5], rows[6], rows[7], rows[8]
        for y in range(ny):
            _row_state(h_in, z, y, buf, z_periodic, uwall, g, use_field, field, rows)
            for x in range(nx):
                usq[x] = ux[x] * ux[x] + uy[x] * uy[x] + uz[x] * uz[x]
                uf[x] = ux[x] * fx[x] + uy[x] * fy[x] + uz[x] * fz[x]
            # rest population: only even parts
            w0 = W[0]
            b0 = buf[0]
            o0 = h_out[0, z, y]
            for x in range(nx):
                rho = 1.0 + drho[x]
                feq = w0 * (drho[x] - 1.5 * rho * usq[x])
                s = -3.0 * w0 * uf[x]
                o0[x] = b0[x] - omega_p * (b0[x] - feq) + kp * s
            for q in range(1, nq, 2):
                qb = q + 1
                w = W[q]
                cx = FCX[q]
                cy = FCY[q]
                cz = FCZ[q]
                bq = buf[q]
                bb = buf[qb]
                oq = h_out[q, z, y]
                ob = h_out[qb, z, y]
                for x in range(nx):
                    rho = 1.0 + drho[x]
                    cu = cx * ux[x] + cy * uy[x] + cz * uz[x]
                    cf = cx * fx[x] + cy * fy[x] + cz * fz[x]
                    ep = w * (drho[x] + rho * (4.5 * cu * cu - 1.5 * usq[x]))
                    em = 3.0 * w * rho * cu
                    fq = bq[x]
                    fb = bb[x]
                    dp = kp * w * (9.0 * cu * cf - 3.0 * uf[x]) - omega_p * (0.5 * (fq + fb) - ep)
                    dm = km * 3.0 * w * cf - omega_m * (0.5 * (fq - fb) - em)
                    oq[x] = fq + dp + dm
                    ob[x] = fb + dp - dm


@njit(parallel=True, boundscheck=False)
def moments(h, z_periodic, uwall, g, use_field, field, rho_out, u_out):
    """Density and velocity of the pre-collision state that the next stream gives, i.e. the
    macroscopic fields at the time the post-collision h was stored for, advanced by the stream.
    u includes the half-force shift of the Guo scheme, as the collision uses it."""
    nq, nz, ny, nx = h.shape
    for z in prange(nz):
        buf = np.empty((nq, nx), dtype=h.dtype)
        rows = np.empty((7, nx))
        drho, ux, uy, uz = rows[0], rows[1], rows[2], rows[3]
        for y in range(ny):
            _row_state(h, z, y, buf, z_periodic, uwall, g, use_field, field, rows)
            for x in range(nx):
                rho_out[z, y, x] = 1.0 + drho[x]
                u_out[0, z, y, x] = ux[x]
                u_out[1, z, y, x] = uy[x]
                u_out[2, z, y, x] = uz[x]


@njit(parallel=True, boundscheck=False)
def equilibrium(rho, u, h_out):
    """h = feq(rho, u) - w (second-order equilibrium), used for initial conditions."""
    nq, nz, ny, nx = h_out.shape
    for z in prange(nz):
        for y in range(ny):
            for q in range(nq):
                w = W[q]
                cx = FCX[q]
                cy = FCY[q]
                cz = FCZ[q]
                for x in range(nx):
                    ux = u[0, z, y, x]
                    uy = u[1, z, y, x]
                    uz = u[2, z, y, x]
                    r = rho[z, y, x]
                    cu = cx * ux + cy * uy + cz * uz
                    usq = ux * ux + uy * uy + uz * uz
                    h_out[q, z, y, x] = w * (r - 1.0 + r * (3.0 * cu + 4.5 * cu * cu - 1.5 * usq))
