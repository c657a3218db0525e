"""CPU (numba) kernels of the D3Q19 fluid beside the stream-collide (which
solver/backends/cpu/codegen.py emits from the cell of solver/backends/kernels/trt.py): the row
gather that kernel streams with, the moments and the equilibrium.

Storage convention (shared by every backend): populations are stored as deviations from the
rest equilibrium, h_q = f_q - w_q, in an array h[q, z, y, x] with x contiguous. Storing
deviations keeps float32 round-off relative to the small non-equilibrium part instead of
to w_q (the "zero-centred" storage of lbmpy/waLBerla); rho = 1 + sum_q h_q.

h holds post-collision populations f*(t). Pulling f*(t) from the neighbours (periodic in x and
y; periodic or halfway bounce-back walls in z) gives the pre-collision f(t+1), whose moments the
collision and the immersed boundary use. Each (z, y) row is gathered into a small row buffer
with contiguous shifted copies, then worked on in loops over x that LLVM vectorizes.

Kernels here are plain functions of arrays and scalars; orchestration (which kernels, in what
order) lives in solver/fluid.py; solver/backends/cuda/fluid.py holds the same for a GPU.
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


@njit(parallel=True, boundscheck=False, cache=True)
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


@njit(parallel=True, boundscheck=False, cache=True)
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
