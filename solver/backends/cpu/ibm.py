"""numba loops of the immersed boundary (orchestration and the method: solver/ibm.py; the
per-point bodies they inline, shared with the CUDA kernels: solver/backends/kernels/ibm.py).

Lattice node (i, j, k) has its centre at (i + 1/2, j + 1/2, k + 1/2); x and y are periodic; z is
periodic or bounded by walls, in which case nodes beyond the walls are not part of a kernel's
support (it is truncated there).

Work is restricted to the nodes the surface points can reach: a byte mask marks the supports,
the fluid velocity u* is computed at the marked nodes only (pulling the 19 populations of each
node, as the stream of the next step will), and the force field is cleared at the nodes the
previous step marked, not everywhere. Spreading runs in parallel over fixed chunks of z-planes:
points are bucketed by the first plane of their support, each chunk visits the buckets that
can reach its planes and writes only its own planes, so no two threads add to the same node and
the sums are taken in an order that depends on the grid alone (runs are bit-reproducible
whatever the thread count).
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..kernels.ibm import (correct_point, interpolate_at, plane as _plane, sphere_total, spread_point,
                          support_point, surface_point, wrapped as _wrapped)
from ..kernels.tables import FCX as CXF, FCY as CYF, FCZ as CZF
from .fluid import _gather_row

# z-planes per spreading chunk: fixed, so the summation order does not depend on the threads
CHUNK_PLANES = 6
# points per parallel work item where a loop needs small scratch arrays
BLOCK = 512


@njit(cache=True, inline="always")
def _dealt(slot, per, nthreads):
    """The work item (z-chunk or plane) that parallel slot `slot` takes when items are dealt
    round-robin: prange hands each thread a contiguous block of `per` slots, and the bed fills
    the lower planes only, so plane order would leave the upper threads idle (measured: the
    spreading ran at one thread's speed). Items >= the item count are empty slots."""
    return (slot % per) * nthreads + slot // per


@njit(cache=True, parallel=True)
def surface_state(xc, vc, wc, normals, radius, X, Us):
    """Positions X and rigid-body velocities Us = u_p + w_p x (X - x_p) of all surface points,
    sphere-major (the points of sphere s are s*N ... s*N + N - 1)."""
    n = normals.shape[0]
    for s in prange(xc.shape[0]):
        for p in range(n):
            surface_point(s, p, s * n + p, xc, vc, wc, normals, radius, X, Us)


@njit(cache=True, parallel=True)
def support_weights(X, kind, i0, wts):
    """First node index (N, 3) and 1-D kernel weights (N, 3, m) of each point's support,
    m = 3 (Roma) or 4 (Peskin)."""
    for L in prange(X.shape[0]):
        support_point(L, X, kind, i0, wts)


@njit(cache=True)
def bucket_by_plane(i0, m, nz, z_periodic, order, starts):
    """Counting sort of the points by the first z-plane of their support: the points of bucket
    b are order[starts[b]:starts[b+1]], b = i0z mod nz (periodic) or i0z + m - 1 (walls)."""
    nb = starts.shape[0] - 1
    starts[:] = 0
    for L in range(i0.shape[0]):
        b = i0[L, 2] % nz if z_periodic else min(max(i0[L, 2] + m - 1, 0), nb - 1)
        starts[b + 1] += 1
    for b in range(nb):
        starts[b + 1] += starts[b]
    fill = starts[:-1].copy()
    for L in range(i0.shape[0]):
        b = i0[L, 2] % nz if z_periodic else min(max(i0[L, 2] + m - 1, 0), nb - 1)
        order[fill[b]] = L
        fill[b] += 1


@njit(cache=True, parallel=True)
def clear_marked(mask, field, aux, nt):
    """field = 0, aux = 0 and mask = 0 wherever mask is set (the previous step's supports); aux
    holds the scalar fields spread beside the force (none, or the row-sum weights); nt is the
    thread count (the caller's numba.get_num_threads(): calling it here defeats the cache)."""
    nz, ny, nx = mask.shape
    na = aux.shape[0]
    per = (nz + nt - 1) // nt
    for slot in prange(per * nt):
        k = _dealt(slot, per, nt)
        if k >= nz:
            continue
        for j in range(ny):
            for i in range(nx):
                if mask[k, j, i]:
                    mask[k, j, i] = 0
                    field[0, k, j, i] = 0.0
                    field[1, k, j, i] = 0.0
                    field[2, k, j, i] = 0.0
                    for q in range(na):
                        aux[q, k, j, i] = 0.0


@njit(cache=True, parallel=True)
def mark_supports(i0, m, z_periodic, mask):
    """mask = 1 on every node of every support (concurrent stores all write 1: benign)."""
    nz, ny, nx = mask.shape
    n = i0.shape[0]
    for blk in prange((n + BLOCK - 1) // BLOCK):
        ii = np.empty(4, dtype=np.int64)  # per block of points, not per point
        jj = np.empty(4, dtype=np.int64)
        for L in range(blk * BLOCK, min(n, (blk + 1) * BLOCK)):
            _wrapped(i0[L, 0], m, nx, ii)
            _wrapped(i0[L, 1], m, ny, jj)
            for a in range(m):
                k = _plane(i0[L, 2] + a, nz, z_periodic)
                if k < 0:
                    continue
                for b in range(m):
                    for c in range(m):
                        mask[k, jj[b], ii[c]] = 1


@njit(cache=True, parallel=True, boundscheck=False)
def velocity_at_marked(h, mask, z_periodic, uwall, g, u_out, nt):
    """u* = (sum_q c_q f_q + g/2) / rho at the marked nodes, from the populations the next
    stream will deliver there (the row gather of the stream-collide, with halfway bounce-back
    and Ladd's moving-wall term; h stores f - w). The boundary force is not included: u* is the
    velocity the direct forcing corrects. Rows without a mark are skipped; a marked row is
    gathered (contiguous copies) and summed at its marked nodes only."""
    nq, nz, ny, nx = h.shape
    per = (nz + nt - 1) // nt
    for slot in prange(per * nt):
        k = _dealt(slot, per, nt)
        if k >= nz:
            continue
        buf = np.empty((nq, nx), dtype=h.dtype)
        for j in range(ny):
            lo = nx
            hi = -1
            for i in range(nx):
                if mask[k, j, i]:
                    lo = min(lo, i)
                    hi = i
            if hi < 0:
                continue
            _gather_row(h, k, j, buf, z_periodic, uwall)
            # the 19 populations of a node summed in registers (accumulating into row arrays
            # instead costs 8 memory operations per population)
            for i in range(lo, hi + 1):
                if not mask[k, j, i]:
                    continue
                drho = 0.0
                jx = 0.0
                jy = 0.0
                jz = 0.0
                for q in range(nq):
                    f = buf[q, i]
                    drho += f
                    jx += CXF[q] * f
                    jy += CYF[q] * f
                    jz += CZF[q] * f
                inv = 1.0 / (1.0 + drho)
                u_out[0, k, j, i] = (jx + 0.5 * g[0]) * inv
                u_out[1, k, j, i] = (jy + 0.5 * g[1]) * inv
                u_out[2, k, j, i] = (jz + 0.5 * g[2]) * inv


@njit(cache=True, parallel=True, boundscheck=False)
def interpolate(u, aux, i0, wts, z_periodic, out, out_aux):
    """out[L] = sum over the support of u(x) delta(x - X_L), and the same for the scalar fields
    aux (na, nz, ny, nx) into out_aux (N, na), na = 0 or 1: the row sums of the row-sum scaling
    ride along with the interpolation of u* (one pass over the supports instead of two)."""
    nz, ny, nx = u.shape[1], u.shape[2], u.shape[3]
    na = aux.shape[0]
    m = wts.shape[2]
    n = i0.shape[0]
    for blk in prange((n + BLOCK - 1) // BLOCK):
        ii = np.empty(4, dtype=np.int64)  # per block of points, not per point
        jj = np.empty(4, dtype=np.int64)
        kk = np.empty(4, dtype=np.int64)
        for L in range(blk * BLOCK, min(n, (blk + 1) * BLOCK)):
            interpolate_at(L, u, aux, na, i0, wts, m, nx, ny, nz, z_periodic, ii, jj, kk, out, out_aux)


@njit(cache=True, parallel=True, boundscheck=False)
def spread(F, dV, i0, wts, z_periodic, order, starts, field, nt):
    """field(x) += sum_L F_L dV delta(x - X_L), in parallel over chunks of CHUNK_PLANES planes
    (see the module docstring for why this is race-free and reproducible). A field of one
    component receives the point volumes instead, sum_L dV delta(x - X_L) (F is not read): the
    density whose interpolation is the row sum of the spread-interpolate operator."""
    nc = field.shape[0]
    nz, ny, nx = field.shape[1], field.shape[2], field.shape[3]
    m = wts.shape[2]
    nchunks = (nz + CHUNK_PLANES - 1) // CHUNK_PLANES
    per = (nchunks + nt - 1) // nt
    for slot in prange(per * nt):
        ch = _dealt(slot, per, nt)
        if ch >= nchunks:
            continue
        ii = np.empty(4, dtype=np.int64)
        jj = np.empty(4, dtype=np.int64)
        z0 = ch * CHUNK_PLANES
        z1 = min(nz, z0 + CHUNK_PLANES)
        lo = z0 - m + 1
        if z_periodic and z1 - lo > nz:
            lo = z1 - nz
        for kk in range(lo, z1):
            bk = kk % nz if z_periodic else kk + m - 1
            for p in range(starts[bk], starts[bk + 1]):
                spread_point(order[p], F, dV, nc, i0, wts, m, nx, ny, nz, z_periodic, z0, z1, ii, jj, field)


@njit(cache=True, parallel=True)
def correction(Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF):
    """One direct-forcing correction at every point (kernels/ibm.py::correct_point)."""
    for L in prange(Us.shape[0]):
        correct_point(L, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF)


@njit(cache=True, parallel=True)
def sphere_totals(FL, dV, normals, radius, F, T):
    """Force and torque on each sphere: minus the sum of what its points spread."""
    for s in prange(F.shape[0]):
        sphere_total(s, FL, dV, normals, radius, F, T)
