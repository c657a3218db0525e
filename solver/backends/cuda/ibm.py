"""CUDA kernels of the immersed boundary: the same operations as solver/backends/cpu/ibm.py, one
thread per surface point (or per lattice node, or per sphere).

Interpolation is a gather (each point sums its own support) and is deterministic. Spreading is a
scatter: each point adds to the m^3 nodes of its support with atomics, so where supports overlap
the sums are taken in an order that varies from run to run; a spread field then differs from the
CPU's, and between two runs, by round-off only (tests/cuda_sim states the bound). The CPU backend
is bit-reproducible; this one is reproducible to round-off.
"""
from __future__ import annotations

from numba import cuda, float64, int64

from ..kernels import ibm as B
from .device import atomic_add, body
from .fluid import cell, pulled

# the per-point bodies, as the CPU loops inline them (solver/backends/kernels/ibm.py)
surface_point = body(B.surface_point)
support_point = body(B.support_point)
support_nodes = body(B.support_nodes)
interpolate_at = body(B.interpolate_at)
spread_point = body(B.spread_point, add=atomic_add)  # the same body, adding with atomics
correct_point = body(B.correct_point)
sphere_total = body(B.sphere_total)


@cuda.jit
def surface_state(xc, vc, wc, normals, radius, X, Us):
    """Positions and rigid-body velocities of the surface points, sphere-major."""
    n = normals.shape[0]
    L = cuda.grid(1)
    if L >= X.shape[0]:
        return
    s = L // n
    surface_point(s, L - s * n, L, xc, vc, wc, normals, radius, X, Us)


@cuda.jit
def support_weights(X, kind, i0, wts):
    """First node and 1-D kernel weights of each point's support."""
    L = cuda.grid(1)
    if L < X.shape[0]:
        support_point(L, X, kind, i0, wts)


@cuda.jit(device=True)
def clear_node(x, y, z, mask, field, aux):
    """field = aux = mask = 0 at node (x, y, z)."""
    mask[z, y, x] = 0
    field[0, z, y, x] = 0.0
    field[1, z, y, x] = 0.0
    field[2, z, y, x] = 0.0
    for q in range(aux.shape[0]):
        aux[q, z, y, x] = 0.0


@cuda.jit(device=True)
def mark_point(L, i0, m, z_periodic, mask):
    """mask = 1 on the nodes of point L's support (concurrent stores all write 1)."""
    nz, ny, nx = mask.shape
    ii = cuda.local.array(4, int64)
    jj = cuda.local.array(4, int64)
    kk = cuda.local.array(4, int64)
    support_nodes(L, i0, m, nx, ny, nz, z_periodic, ii, jj, kk)
    for a in range(m):
        k = kk[a]
        if k < 0:
            continue
        for b in range(m):
            for c in range(m):
                mask[k, jj[b], ii[c]] = 1


@cuda.jit(device=True)
def ustar_node(h, x, y, z, z_periodic, ubx, uby, utx, uty, gx, gy, gz, u_out):
    """u* = (sum_q c_q f_q + g/2) / rho at node (x, y, z), from the populations the next stream
    delivers there (no boundary force: u* is what the forcing corrects)."""
    nq, nz, ny, nx = h.shape
    f = cuda.local.array(19, float64)
    drho, jx, jy, jz = pulled(h, x, y, z, nx, ny, nz, z_periodic, ubx, uby, utx, uty, f)
    inv = 1.0 / (1.0 + drho)
    u_out[0, z, y, x] = (jx + 0.5 * gx) * inv
    u_out[1, z, y, x] = (jy + 0.5 * gy) * inv
    u_out[2, z, y, x] = (jz + 0.5 * gz) * inv


@cuda.jit
def clear_marked(mask, field, aux):
    """field = aux = mask = 0 where mask is set (the previous step's supports)."""
    nz, ny, nx = mask.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    if mask[z, y, x]:
        clear_node(x, y, z, mask, field, aux)


@cuda.jit
def mark_supports(i0, m, z_periodic, mask):
    """mask = 1 on every node of every support."""
    L = cuda.grid(1)
    if L < i0.shape[0]:
        mark_point(L, i0, m, z_periodic, mask)


@cuda.jit
def velocity_at_marked(h, mask, z_periodic, ubx, uby, utx, uty, gx, gy, gz, u_out):
    """u* at the marked nodes (ustar_node)."""
    nq, nz, ny, nx = h.shape
    i = cuda.grid(1)
    if i >= nx * ny * nz:
        return
    x, y, z = cell(i, nx, ny)
    if mask[z, y, x]:
        ustar_node(h, x, y, z, z_periodic, ubx, uby, utx, uty, gx, gy, gz, u_out)


@cuda.jit
def interpolate(u, aux, i0, wts, z_periodic, out, out_aux):
    """out[L] = sum over the support of u delta(x - X_L) (and the scalar aux field alike), in the
    CPU kernel's order of summation (the same body)."""
    nz, ny, nx = u.shape[1], u.shape[2], u.shape[3]
    na = aux.shape[0]
    m = wts.shape[2]
    L = cuda.grid(1)
    if L >= i0.shape[0]:
        return
    ii = cuda.local.array(4, int64)
    jj = cuda.local.array(4, int64)
    kk = cuda.local.array(4, int64)
    interpolate_at(L, u, aux, na, i0, wts, m, nx, ny, nz, z_periodic, ii, jj, kk, out, out_aux)


@cuda.jit
def spread(F, dV, i0, wts, z_periodic, field):
    """field(x) += F_L dV delta(x - X_L) with atomics (module docstring); a one-component field
    receives the point volumes dV delta(x - X_L) instead (F is not read)."""
    nz, ny, nx = field.shape[1], field.shape[2], field.shape[3]
    L = cuda.grid(1)
    if L >= i0.shape[0]:
        return
    ii = cuda.local.array(4, int64)
    jj = cuda.local.array(4, int64)
    spread_point(L, F, dV, field.shape[0], i0, wts, wts.shape[2], nx, ny, nz, z_periodic, 0, nz, ii, jj, field)


@cuda.jit
def correction(Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
    """dF = 2 rho s_L (Us - (u* + f / (2 rho))), FL += dF."""
    L = cuda.grid(1)
    if L < Us.shape[0]:
        correct_point(L, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF)


@cuda.jit
def sphere_totals(FL, dV, normals, radius, F, T):
    """Force and torque on each sphere (one thread per sphere): minus what its points spread."""
    s = cuda.grid(1)
    if s < F.shape[0]:
        sphere_total(s, FL, dV, normals, radius, F, T)


@cuda.jit
def row_scale(fraction, rows, scale):
    """s_L = fraction / (M 1)_L."""
    L = cuda.grid(1)
    if L < scale.shape[0]:
        scale[L] = fraction / rows[L, 0]
