"""CUDA (numba-cuda) kernels of the D3Q19 fluid beside the stream-collide (which
solver/backends/cuda/codegen.py emits from the cell of solver/backends/kernels/trt.py): the pull
of a population from its neighbour that the emitted kernel calls, the moments and the equilibrium,
one thread per cell.

Storage as on the CPU: h[q, z, y, x] = f_q - w_q (deviations from the rest equilibrium, so float32
keeps its round-off relative to the small non-equilibrium part), x contiguous, so the 32 threads
of a warp read and write 32 neighbouring cells of one population (coalesced). The moments follow
the CPU's (solver/backends/cpu/fluid.py::moments) term by term, in float64 registers.
"""
from __future__ import annotations

from numba import cuda, float64

from ..kernels.tables import CX, CY, CZ, FCX, FCY, FCZ, OPP, Q, W  # noqa: F401  (the lattice, as kernels read it)


@cuda.jit(device=True)
def wrap(i, n):
    """i mod n for -n <= i < 2n (a neighbour, or a support node, at most one period out) without
    a branch or the 64-bit integer division of `%` (tens of instructions per access on a GPU)."""
    return i + n * (int(i < 0) - int(i >= n))


@cuda.jit(device=True)
def cell(i, nx, ny):
    """(x, y, z) of flat cell index i, x fastest (the storage order)."""
    return i % nx, (i // nx) % ny, i // (nx * ny)


@cuda.jit(device=True)
def pull(h, q, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty):
    """Pre-collision f_q(x) = f*_q(x - c_q); halfway bounce-back at a wall (z = -1/2 or nz - 1/2)
    with the moving-wall term f_q = f*_{opp q}(x) + 6 w_q c_q . u_w (rho_w = 1)."""
    zs = z - CZ[q]
    if zs < 0 or zs >= nz:
        if z_periodic:
            zs = wrap(zs, nz)
        else:
            if zs < 0:
                corr = 6.0 * W[q] * (FCX[q] * ubx + FCY[q] * uby)
            else:
                corr = 6.0 * W[q] * (FCX[q] * utx + FCY[q] * uty)
            return h[OPP[q], z, y, x] + corr
    return h[q, zs, wrap(y - CY[q], ny), wrap(x - CX[q], nx)]


@cuda.jit(device=True)
def pulled(h, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty, f):
    """The 19 pre-collision populations of a cell into f, and their moments rho - 1 and
    sum_q c_q f_q, summed in the CPU moments kernel's order."""
    drho = 0.0
    jx = 0.0
    jy = 0.0
    jz = 0.0
    for q in range(Q):
        v = pull(h, q, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty)
        f[q] = v
        drho += v
        jx += FCX[q] * v
        jy += FCY[q] * v
        jz += FCZ[q] * v
    return drho, jx, jy, jz


@cuda.jit(device=True)
def force_at(field, use_field, gx, gy, gz, x, y, z):
    """The force density of a cell: the body force, plus the field where one is used."""
    if use_field:
        return gx + field[0, z, y, x], gy + field[1, z, y, x], gz + field[2, z, y, x]
    return gx, gy, gz


@cuda.jit
def moments(h, z_periodic, ubx, uby, utx, uty, gx, gy, gz, use_field, field, rho_out, u_out):
    """rho and u (Guo's half-force shift) of the state the next stream delivers, per cell."""
    nq, nz, ny, nx = h.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    f = cuda.local.array(19, float64)
    drho, jx, jy, jz = pulled(h, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty, f)
    fx, fy, fz = force_at(field, use_field, gx, gy, gz, x, y, z)
    inv = 1.0 / (1.0 + drho)
    rho_out[z, y, x] = 1.0 + drho
    u_out[0, z, y, x] = (jx + 0.5 * fx) * inv
    u_out[1, z, y, x] = (jy + 0.5 * fy) * inv
    u_out[2, z, y, x] = (jz + 0.5 * fz) * inv


@cuda.jit
def equilibrium(rho, u, h_out):
    """h = feq(rho, u) - w, for initial conditions."""
    nq, nz, ny, nx = h_out.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    ux = u[0, z, y, x]
    uy = u[1, z, y, x]
    uz = u[2, z, y, x]
    r = rho[z, y, x]
    usq = ux * ux + uy * uy + uz * uz
    for q in range(Q):
        cu = FCX[q] * ux + FCY[q] * uy + FCZ[q] * uz
        h_out[q, z, y, x] = W[q] * (r - 1.0 + r * (3.0 * cu + 4.5 * cu * cu - 1.5 * usq))
