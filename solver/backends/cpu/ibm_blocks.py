"""numba kernels of the immersed boundary on per-sphere blocks: the CPU's forcing step (the
method: solver/ibm.py; the point-by-point kernels it replaces, kept as the reference and for the
constraint inertia: ibm.py beside this file).

The surface points of a sphere reach only the nodes of a box around it, at most
(ceil(2 a_g) + m)^3 nodes (m the kernel's support). A step:

1. `points_and_boxes`, in parallel over spheres: surface positions and velocities, support
   indices and weights, the box of each sphere (the smallest that holds its supports) and its
   points sorted by the first plane of their support, each point computed into a slot in that
   order: the kernels below read and write a point in its slot, so that the points a plane
   visits lie side by side in memory, not scattered over the sphere's.
2. The spheres sorted by the first plane of their box (the reference's bucket_by_plane, a box
   being a support of bn planes), and `cover_rows` (serial) the x-range of every lattice row
   the boxes cover.
3. `prepare_slabs`, in parallel over slabs of a few z-planes (`slab_width`): the force field and
   spread volumes cleared on the ranges the previous step covered, the point volumes spread
   (row-sum scaling), and u* computed on the covered ranges, written as records of four doubles
   a node (u*'s components and the node's spread volume).
4. `correct`, in parallel over spheres: u* (and the spread volumes) interpolated at the points
   straight from the records (later passes: from the spread force field), the correction
   computed, force and torque summed.
5. `spread_slabs`, in parallel over slabs: the corrections spread, each slab by one thread from
   the points of the spheres whose box reaches it, a point once per slab (not once per plane).

The 3-point kernel's interpolation and spreading (`_interp3`, `_spread3`) are unrolled on
unsigned flat indices (numba tests a signed index for wrap-around at every access); other kernels
take the general loops. Same products and order either way. u*'s moments (four nodes at a time),
the first pass's interpolation (a node's record, its four values at a time) and the spreading
onto a support row of three (three nodes at a time) run in the lanes of vector instructions
(vector.py), each lane the scalar operations in their order: the same bits.

Four parallel regions a step for one forcing pass (two more per further pass), each with the
work of its points; no whole-grid scan, and a sphere that has not moved (a glued one) keeps its
points. Interpolation sums a point's support in the reference kernel's order; a node's spread
force is summed sphere by sphere (spheres in the order of their box's first plane, then index;
a sphere's points by their support's first plane) instead of in the order of the points' first
plane, and the weights come from another formula of the same kernel, so the forcing differs
from the reference's by round-off. No sum depends on the thread count or the slab width:
spheres are independent, and each plane is written by one thread in an order fixed by the
positions alone (tests/unit/backends/test_ibm_blocks.py).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..kernels.tables import CX, CY, CZ
from .fluid import _gather_row, bounce_back
from ..kernels.ibm import delta1, interp_point, point_force, sphere_total, surface_point
from .ibm import _dealt
from .vector import WIDTH, interp_records, spread_lanes1, spread_lanes3, ustar_records0, ustar_records1


def block_size(radius: float, m: int) -> int:
    """Edge of the block that holds every support of a sphere of input radius `radius`: the first
    support index of a point at X is ceil(X - 1/2 - m/2), so over X in [x - a_g, x + a_g] the first
    indices span at most ceil(2 a_g) + 1 values; one more for the round-off of X."""
    return int(math.ceil(2.0 * radius)) + m + 1


@njit(cache=True, parallel=True, boundscheck=False)
def points_and_boxes(xc, vc, wc, normals, radius, kind, bn, X, Us, i0, wts, origin, extent, porder, pstart, last_state,
                     nt):
    """Per sphere (parallel): X, Us = u_p + w_p x (X - x_p), first support index and 1-D weights of
    every point (the reference's surface_state; the weights of its support_weights, the 3-point
    kernel's from one square root per direction, `_weights`), the box origin and extent, each
    point stored in a slot of its sphere's n, the slots in the order of the point's support's
    first plane (stably): slot q holds point porder[q] (L = s n + p), slots pstart[s, l] ..
    pstart[s, l + 1] - 1 the points whose support starts at box plane l (the spreading visits a
    plane's points only, and finds them side by side in memory). X, Us, i0 and wts are by slot,
    as is everything the kernels after this one compute per point. A sphere whose position and
    velocities equal those of the previous call (last_state, (ns, 9); a glued sphere) keeps what
    that call computed. Returns the number of spheres with a non-finite position or a box wider
    than bn: those are left out (extent 0)."""
    ns = xc.shape[0]
    n = normals.shape[0]
    m = wts.shape[2]
    hw = 0.5 * m
    bad = 0
    for t in prange(nt):
        for s in range(t, ns, nt):
            same = extent[s, 0] > 0
            for d in range(3):
                same = same and xc[s, d] == last_state[s, d] and vc[s, d] == last_state[s, 3 + d] \
                    and wc[s, d] == last_state[s, 6 + d]
                last_state[s, d] = xc[s, d]
                last_state[s, 3 + d] = vc[s, d]
                last_state[s, 6 + d] = wc[s, d]
            if same:
                continue
            # the first planes first (the sort needs them all): X_z as surface_point makes it
            lo2 = 1 << 62
            hi2 = -(1 << 62)
            finite = True
            for p in range(n):
                fz, _, ok = _first_plane(xc[s, 2], radius, normals[p, 2], hw)
                finite = finite and ok
                lo2 = min(lo2, fz)
                hi2 = max(hi2, fz)
            origin[s, 2] = lo2
            if not finite or hi2 - lo2 + m > bn:
                extent[s, 0] = extent[s, 1] = extent[s, 2] = 0
                bad += 1
                continue
            # counting sort of the sphere's points by their support's first box plane; each point
            # computed straight into its slot
            for l in range(bn + 1):
                pstart[s, l] = 0
            for p in range(n):
                pstart[s, _first_plane(xc[s, 2], radius, normals[p, 2], hw)[0] - lo2 + 1] += 1
            for l in range(bn):
                pstart[s, l + 1] += pstart[s, l]
            lo0 = lo1 = 1 << 62
            hi0 = hi1 = -(1 << 62)
            for p in range(n):
                l = _first_plane(xc[s, 2], radius, normals[p, 2], hw)[0] - lo2
                q = s * n + pstart[s, l]
                pstart[s, l] += 1
                porder[q] = s * n + p
                surface_point(s, p, q, xc, vc, wc, normals, radius, X, Us)
                for d in range(3):
                    first, c, ok = _first_index(X[q, d], hw)
                    finite = finite and ok
                    i0[q, d] = first
                    _weights(first - c, kind, m, wts, q, d)
                lo0 = min(lo0, i0[q, 0])
                lo1 = min(lo1, i0[q, 1])
                hi0 = max(hi0, i0[q, 0])
                hi1 = max(hi1, i0[q, 1])
            for l in range(bn, 0, -1):
                pstart[s, l] = pstart[s, l - 1]
            pstart[s, 0] = 0
            e0, e1, e2 = hi0 - lo0 + m, hi1 - lo1 + m, hi2 - lo2 + m
            origin[s, 0] = lo0
            origin[s, 1] = lo1
            if not finite or e0 > bn or e1 > bn:
                extent[s, 0] = extent[s, 1] = extent[s, 2] = 0
                bad += 1
                continue
            extent[s, 0] = e0
            extent[s, 1] = e1
            extent[s, 2] = e2
    return bad


@njit(cache=True, inline="always")
def _first_index(x, hw):
    """The first support index of a point at coordinate x, the offset c = x - 1/2 its weights are
    taken from, and whether x is finite (if not, c = 0 and the index is any: the caller refuses
    the sphere)."""
    c = x - 0.5
    ok = abs(c) < 1e15
    if not ok:
        c = 0.0
    return int(math.ceil(c - hw)), c, ok


@njit(cache=True, inline="always")
def _first_plane(xz, radius, nz, hw):
    """_first_index of the height xz + radius nz (surface_point's X_z, the same operations)."""
    return _first_index(xz + radius * nz, hw)


@njit(cache=True)
def cover_rows(origin, extent, nx, z_periodic, rows):
    """rows[0, k, j] .. rows[1, k, j]: the x-range of lattice row (k, j) that the boxes cover
    (the whole row where a box wraps around x); an uncovered row has rows[0] >= rows[1]. Expects
    every row uncovered (prepare_planes leaves the previous step's so)."""
    nz, ny = rows.shape[1], rows.shape[2]
    for s in range(origin.shape[0]):
        ex = extent[s, 0]
        if ex == 0:
            continue
        ox = origin[s, 0] % nx
        lo, hi = (ox, ox + ex) if ox + ex <= nx else (0, nx)
        for lz in range(extent[s, 2]):
            k = origin[s, 2] + lz
            if z_periodic:
                k = k % nz
            elif k < 0 or k >= nz:
                continue
            for ly in range(extent[s, 1]):
                j = (origin[s, 1] + ly) % ny
                rows[0, k, j] = min(rows[0, k, j], lo)
                rows[1, k, j] = max(rows[1, k, j], hi)


@njit(cache=True, inline="always")
def _weights(r0, kind, m, wts, L, d):
    """wts[L, d, k] = delta(r0 + k), k < m: the 1-D kernel weights of a support whose first node is
    at r0 (in (-m/2 - 1, -m/2]) from the point. The 3-point kernel of Roma et al. (1999) from one
    square root: with x = r0 + 1 in (-1/2, 1/2], delta(x) = (1 + S)/3, S = sqrt(1 - 3 x^2), and its
    outer branch (5 - 3|r| - sqrt(1 - 3 (1 - |r|)^2))/6 at r = x -+ 1 is (2 +- 3x - S)/6 with the same
    S (delta1's values to round-off); Peskin's 4-point kernel through delta1."""
    if kind == 0:
        x = r0 + 1.0
        S = math.sqrt(max(0.0, 1.0 - 3.0 * x * x))
        wts[L, d, 0] = (2.0 + 3.0 * x - S) / 6.0
        wts[L, d, 1] = (1.0 + S) / 3.0
        wts[L, d, 2] = (2.0 - 3.0 * x - S) / 6.0
    else:
        for k in range(m):
            wts[L, d, k] = delta1(r0 + k, kind)


@njit(cache=True, inline="always")
def _spread_plane(K, F, dV, i0, wts, pstart, n, origin, extent, order, starts, z_periodic, bn, field):
    """field[:, K] += what the points spread onto plane K: the spheres whose box covers K in bucket
    order (first plane, then index), a sphere's points by their support's first plane (then
    index), i.e. in the order of their slots (points_and_boxes; F, i0, wts by slot). field has 3
    components (F the point forces, spread as F dV) or one (the point volumes dV, F not read)."""
    nc, nz, ny, nx = field.shape
    m = wts.shape[2]
    nd = min(bn, nz) if z_periodic else bn
    for d in range(nd - 1, -1, -1):
        b = (K - d) % nz if z_periodic else K + bn - 1 - d
        for p in range(starts[b], starts[b + 1]):
            s = order[p]
            ez = extent[s, 2]
            l = K - origin[s, 2]
            if z_periodic:
                l = l % nz
            elif l < 0:
                continue
            oxw = origin[s, 0] % nx
            oyw = origin[s, 1] % ny
            while l < ez:
                # the points whose support has plane l of the box: first planes l - m + 1 .. l
                for lz in range(max(0, l - m + 1), min(l, bn - 1) + 1):
                    a = l - lz
                    for q in range(pstart[s, lz], pstart[s, lz + 1]):
                        L = s * n + q
                        f0, f1, f2 = point_force(F, L, dV, nc)
                        j = oyw + i0[L, 1] - origin[s, 1]
                        while j >= ny:
                            j -= ny
                        i = oxw + i0[L, 0] - origin[s, 0]
                        while i >= nx:
                            i -= nx
                        wz = wts[L, 2, a]
                        for bb in range(m):
                            wzy = wz * wts[L, 1, bb]
                            ii = i
                            for c in range(m):
                                dd = wzy * wts[L, 0, c]
                                field[0, K, j, ii] += dd * f0
                                if nc == 3:
                                    field[1, K, j, ii] += dd * f1
                                    field[2, K, j, ii] += dd * f2
                                ii += 1
                                if ii == nx:
                                    ii = 0
                            j += 1
                            if j == ny:
                                j = 0
                if not z_periodic:
                    break
                l += nz


def slab_width(nz: int, bn: int, z_periodic: bool, nt: int) -> int:
    """Planes per slab of the spreading (0: plane by plane). A slab's thread visits the spheres
    whose box may reach it by the box's first plane, unwrapped from the slab's first plane less
    bn - 1, so a node at plane K meets each sphere at most once (within the bn planes below K) as
    long as a box is no taller than a periodic side (bn <= nz); a box that is taller spreads
    plane by plane. About four slabs a thread keep the threads balanced where the bed fills the
    lower planes only; a slab of w planes visits a point of m planes (w + m - 1) / w times."""
    if z_periodic and bn > nz:
        return 0
    return max(2, min(8, nz // (4 * max(nt, 1))))


@njit(cache=True, inline="always")
def _wrap3(v, n):
    """The three indices v, v + 1, v + 2 mod n of a support (v >= 0), as unsigned integers: numba
    checks a signed index for wrap-around at every access, an unsigned one not."""
    while v >= n:
        v -= n
    v1 = v + 1 if v + 1 < n else 0
    v2 = v1 + 1 if v1 + 1 < n else 0
    return np.uint64(v), np.uint64(v1), np.uint64(v2)


@njit(cache=True, inline="always")
def _spread3(L, K0, K1, kb, ix, jy, f0, f1, f2, nc, wts, wf, ny, nx, ff):
    """The 3-point kernel's spreading of one point onto planes K0 <= K < K1 of the flat field ff
    (nc, nz ny nx): the reference's products and order (weights z, y, x; nodes plane, row, x).
    Where the point's three x-nodes and the one after them lie in the row (no wrap-around), a row
    of three takes one vector operation per component (vector.py; wf: the weights flat), the
    same products and sums node by node."""
    u0, u1, u2 = _wrap3(ix, nx)
    j0, j1, j2 = _wrap3(jy, ny)
    unx = np.uint64(nx)
    lanes = u0 + np.uint64(3) < unx
    wx = np.uint64(L) * np.uint64(9)  # wts[L, 0, 0] in the flat weights (3 x 3 a point)
    for a in range(3):
        K = kb + a
        if K < K0 or K >= K1:
            continue
        wz = wts[L, 2, a]
        rk = np.uint64(K) * np.uint64(ny)
        for b in range(3):
            j = j0 if b == 0 else (j1 if b == 1 else j2)
            wzy = wz * wts[L, 1, b]
            r = (rk + j) * unx
            if lanes:
                if nc == 3:
                    spread_lanes3(ff, r + u0, wf, wx, wzy, f0, f1, f2)
                else:
                    spread_lanes1(ff, r + u0, wf, wx, wzy, f0, f1, f2)
                continue
            for c in range(3):
                q = r + (u0 if c == 0 else (u1 if c == 1 else u2))
                dd = wzy * wts[L, 0, c]
                ff[0, q] += dd * f0
                if nc == 3:
                    ff[1, q] += dd * f1
                    ff[2, q] += dd * f2


@njit(cache=True, inline="always")
def _spread_slab(K0, K1, F, dV, i0, wts, pstart, n, origin, extent, order, starts, z_periodic, bn, field,
                 ff, ii, jj):
    """field[:, K0:K1] += what the points spread there, a node's terms in the order of the plane
    kernel (_spread_plane): spheres by their box's first plane (unwrapped from K0 - bn + 1) and
    index, a sphere's points by their support's first plane and index (their slots). Each point
    is visited once per slab instead of once per plane. field has 3 components (F dV) or one
    (dV); ff is its flat view."""
    nc, nz, ny, nx = field.shape
    m = wts.shape[2]
    wf = wts.reshape(wts.size)
    for bu in range(K0 - bn + 1, K1):
        b = bu % nz if z_periodic else bu + bn - 1
        for p in range(starts[b], starts[b + 1]):
            s = order[p]
            if extent[s, 0] == 0:
                continue
            # the box's first plane seen from this slab (between walls: the plane itself; the
            # lowest bucket also holds any box that starts further below)
            base = bu if z_periodic else origin[s, 2]
            lzlo = max(0, K0 - base - m + 1)
            lzhi = min(bn - 1, K1 - base - 1)
            if lzlo > lzhi:
                continue
            oxw = origin[s, 0] % nx
            oyw = origin[s, 1] % ny
            for q in range(pstart[s, lzlo], pstart[s, lzhi + 1]):
                L = s * n + q
                f0, f1, f2 = point_force(F, L, dV, nc)
                ix = oxw + i0[L, 0] - origin[s, 0]
                jy = oyw + i0[L, 1] - origin[s, 1]
                kb = base + i0[L, 2] - origin[s, 2]
                if m == 3:
                    if nc == 3:
                        _spread3(L, K0, K1, kb, ix, jy, f0, f1, f2, 3, wts, wf, ny, nx, ff)
                    else:
                        _spread3(L, K0, K1, kb, ix, jy, f0, f1, f2, 1, wts, wf, ny, nx, ff)
                    continue
                _run_from(ix, m, nx, ii)
                _run_from(jy, m, ny, jj)
                for a in range(m):
                    K = kb + a
                    if K < K0 or K >= K1:
                        continue
                    wz = wts[L, 2, a]
                    for bb in range(m):
                        wzy = wz * wts[L, 1, bb]
                        j = jj[bb]
                        for c in range(m):
                            dd = wzy * wts[L, 0, c]
                            field[0, K, j, ii[c]] += dd * f0
                            if nc == 3:
                                field[1, K, j, ii[c]] += dd * f1
                                field[2, K, j, ii[c]] += dd * f2


@njit(cache=True, inline="always")
def _spread_into(K0, K1, w, F, dV, i0, wts, pstart, n, origin, extent, order, starts, z_periodic, bn, field,
                 ff, ii, jj):
    """field[:, K0:K1] += what the points spread there: a slab at once (w > 0), or plane by plane
    (w = 0, a periodic side too short for slabs: slab_width)."""
    if w > 0:
        _spread_slab(K0, K1, F, dV, i0, wts, pstart, n, origin, extent, order, starts, z_periodic, bn,
                     field, ff, ii, jj)
    else:
        for K in range(K0, K1):
            _spread_plane(K, F, dV, i0, wts, pstart, n, origin, extent, order, starts, z_periodic, bn, field)


@njit(cache=True, parallel=True, boundscheck=False)
def spread_slabs(F, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn, field, w, nt):
    """field += the point forces F spread, in parallel over slabs of w planes (slab_width; w = 0:
    single planes), each written by one thread. Every w gives the same sums, bit for bit."""
    nc, nz, ny, nx = field.shape
    n = i0.shape[0] // max(origin.shape[0], 1)
    ff = field.reshape(nc, nz * ny * nx)
    W = max(w, 1)
    nslab = (nz + W - 1) // W
    per = (nslab + nt - 1) // nt
    for slot in prange(per * nt):
        S = _dealt(slot, per, nt)
        if S >= nslab:
            continue
        ii = np.empty(4, dtype=np.int64)
        jj = np.empty(4, dtype=np.int64)
        _spread_into(S * W, min(nz, S * W + W), w, F, dV, i0, wts, pstart, n, origin, extent, order, starts,
                     z_periodic, bn, field, ff, ii, jj)


@njit(cache=True, parallel=True, boundscheck=False)
def prepare_slabs(h, prev, cur, field, aux, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn,
                  uwall, g, ustar, w, nt):
    """Per slab of w planes (parallel; slab_width, w = 0: single planes): field and aux cleared on
    the row ranges the previous step covered (prev, left uncovered for the next step's
    cover_rows), the point volumes spread onto aux (when it has a component: row-sum scaling),
    and u* = (sum_q c_q f_q + g/2) / rho on the row ranges this step covers (cur), from the
    populations the next stream delivers (the reference's velocity_at_marked, same arithmetic, in
    contiguous loops along the row). u* is written as records, ustar (nz, ny, nx, 4): a node's
    three components and its spread volume (0.0 without aux) side by side, so that the first
    pass interpolates the four in the lanes of one vector (`correct`)."""
    nq, nz, ny, nx = h.shape
    na = aux.shape[0]
    n = i0.shape[0] // max(origin.shape[0], 1)
    af = aux.reshape(na, nz * ny * nx)
    W = max(w, 1)
    nslab = (nz + W - 1) // W
    per = (nslab + nt - 1) // nt
    for slot in prange(per * nt):
        S = _dealt(slot, per, nt)
        if S >= nslab:
            continue
        K0, K1 = S * W, min(nz, S * W + W)
        for K in range(K0, K1):
            for j in range(ny):
                lo, hi = prev[0, K, j], prev[1, K, j]
                if lo < hi:
                    prev[0, K, j] = nx
                    prev[1, K, j] = 0
                    field[0, K, j, lo:hi] = 0.0
                    field[1, K, j, lo:hi] = 0.0
                    field[2, K, j, lo:hi] = 0.0
                    for q in range(na):
                        aux[q, K, j, lo:hi] = 0.0
        if na > 0:
            ii = np.empty(4, dtype=np.int64)
            jj = np.empty(4, dtype=np.int64)
            # (the point forces are not read for a one-component field: any 2-D float array)
            _spread_into(K0, K1, w, wts[:, 0], dV, i0, wts, pstart, n, origin, extent, order, starts,
                         z_periodic, bn, aux, af, ii, jj)
        buf = np.empty((nq, nx), dtype=h.dtype)
        for K in range(K0, K1):
            _ustar_plane(h, K, cur, buf, z_periodic, uwall, g, ustar, aux, af)


@njit(cache=True, inline="always")
def _ustar_plane(h, K, cur, buf, z_periodic, uwall, g, ustar, aux, af):
    """u* and the spread volumes as records on the row ranges of plane K that this step covers
    (prepare_slabs; af: aux flat)."""
    nq, nz, ny, nx = h.shape
    na = aux.shape[0]
    rows = buf.reshape(nq * nx)
    rec = ustar.reshape(ustar.size)
    for j in range(ny):
        lo, hi = cur[0, K, j], cur[1, K, j]
        if lo >= hi:
            continue
        # a wide range: the fluid's row gather (contiguous copies); a narrow one, its nodes
        if 2 * (hi - lo) >= nx:
            _gather_row(h, K, j, buf, z_periodic, uwall)
        else:
            _gather_range(h, K, j, lo, hi, buf, z_periodic, uwall)
        # each node's moments, its populations summed in the order q = 0..18: WIDTH nodes at a
        # time in the lanes of vectors (vector.py), the rest of the range one by one (_moments_at)
        base = (K * ny + j) * nx
        i = lo
        while i + WIDTH <= hi:
            if na > 0:
                ustar_records1(rows, nx, i, rec, 4 * (base + i), af[0], base + i, g[0], g[1], g[2])
            else:
                ustar_records0(rows, nx, i, rec, 4 * (base + i), rec, 0, g[0], g[1], g[2])  # (vol not read)
            i += WIDTH
        for t in range(i, hi):
            r, mx, my, mz = _moments_at(buf, t)
            inv = 1.0 / (1.0 + r)
            ustar[K, j, t, 0] = (mx + 0.5 * g[0]) * inv
            ustar[K, j, t, 1] = (my + 0.5 * g[1]) * inv
            ustar[K, j, t, 2] = (mz + 0.5 * g[2]) * inv
            ustar[K, j, t, 3] = aux[0, K, j, t] if na > 0 else 0.0


@njit(cache=True, inline="always")
def _moments_at(buf, i):
    """rho - 1 and the momentum sum_q c_q f_q of node i of a gathered row, each sum over q = 0..18
    in that order with the zero-velocity terms kept (0.0 * f), so that every result, signed zeros
    included, is that of the loop sum over q (acc += c_q f, from 0.0) with the lattice's tables
    (tests/unit/backends/test_ibm_blocks.py checks both); written out, the four sums stay in
    registers instead of an accumulator row per q."""
    f0 = buf[0, i]
    f1 = buf[1, i]
    f2 = buf[2, i]
    f3 = buf[3, i]
    f4 = buf[4, i]
    f5 = buf[5, i]
    f6 = buf[6, i]
    f7 = buf[7, i]
    f8 = buf[8, i]
    f9 = buf[9, i]
    f10 = buf[10, i]
    f11 = buf[11, i]
    f12 = buf[12, i]
    f13 = buf[13, i]
    f14 = buf[14, i]
    f15 = buf[15, i]
    f16 = buf[16, i]
    f17 = buf[17, i]
    f18 = buf[18, i]
    r = (0.0 + 1.0 * f0 + 1.0 * f1 + 1.0 * f2 + 1.0 * f3 + 1.0 * f4 + 1.0 * f5 + 1.0 * f6 + 1.0 * f7
          + 1.0 * f8 + 1.0 * f9 + 1.0 * f10 + 1.0 * f11 + 1.0 * f12 + 1.0 * f13 + 1.0 * f14 + 1.0 * f15
          + 1.0 * f16 + 1.0 * f17 + 1.0 * f18)
    mx = (0.0 + 0.0 * f0 + 1.0 * f1 + -1.0 * f2 + 0.0 * f3 + 0.0 * f4 + 0.0 * f5 + 0.0 * f6 + 1.0 * f7
           + -1.0 * f8 + 1.0 * f9 + -1.0 * f10 + 1.0 * f11 + -1.0 * f12 + 1.0 * f13 + -1.0 * f14 + 0.0 * f15
           + 0.0 * f16 + 0.0 * f17 + 0.0 * f18)
    my = (0.0 + 0.0 * f0 + 0.0 * f1 + 0.0 * f2 + 1.0 * f3 + -1.0 * f4 + 0.0 * f5 + 0.0 * f6 + 1.0 * f7
           + -1.0 * f8 + -1.0 * f9 + 1.0 * f10 + 0.0 * f11 + 0.0 * f12 + 0.0 * f13 + 0.0 * f14 + 1.0 * f15
           + -1.0 * f16 + 1.0 * f17 + -1.0 * f18)
    mz = (0.0 + 0.0 * f0 + 0.0 * f1 + 0.0 * f2 + 0.0 * f3 + 0.0 * f4 + 1.0 * f5 + -1.0 * f6 + 0.0 * f7
           + 0.0 * f8 + 0.0 * f9 + 0.0 * f10 + 1.0 * f11 + -1.0 * f12 + -1.0 * f13 + 1.0 * f14 + 1.0 * f15
           + -1.0 * f16 + -1.0 * f17 + 1.0 * f18)
    return r, mx, my, mz


@njit(cache=True, inline="always")
def _gather_range(h, z, y, lo, hi, buf, z_periodic, uwall):
    """buf[q, lo:hi] = the populations row (z, y) receives from the next stream: the CPU fluid's
    row gather (solver/backends/cpu/fluid.py, _gather_row: halfway bounce-back with Ladd's
    moving-wall term, same arithmetic) over part of the row."""
    nq, nz, ny, nx = h.shape
    for q in range(nq):
        zs = z - CZ[q]
        if zs < 0 or zs >= nz:
            if z_periodic:
                zs = zs % nz
            else:
                bounce_back(h, q, z, y, zs, uwall, buf, lo, hi)
                continue
        ys = y - CY[q]
        if ys < 0:
            ys += ny
        elif ys >= ny:
            ys -= ny
        cx = CX[q]
        for x in range(lo, hi):
            xs = x - cx
            if xs < 0:
                xs += nx
            elif xs >= nx:
                xs -= nx
            buf[q, x] = h[q, zs, ys, xs]


@njit(cache=True, inline="always")
def _run_from(v, m, n, out):
    """out[c] = (v + c) mod n for c < m, for v >= 0 (a box's offset from its wrapped origin): no
    division per point."""
    while v >= n:
        v -= n
    for c in range(m):
        out[c] = v
        v += 1
        if v == n:
            v = 0


@njit(cache=True, inline="always")
def _interp3(L, kk, ix, jy, wts, ny, nx, uf):
    """The 3-point kernel's interpolation at point L of the flat field uf (3 components, the
    spread force): interp_point's products and order on unsigned indices (kk[a] < 0: a plane
    beyond a wall)."""
    u0, u1, u2 = _wrap3(ix, nx)
    j0, j1, j2 = _wrap3(jy, ny)
    unx = np.uint64(nx)
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    for a in range(3):
        k = kk[a]
        if k < 0:
            continue
        rk = np.uint64(k) * np.uint64(ny)
        for b in range(3):
            j = j0 if b == 0 else (j1 if b == 1 else j2)
            wzy = wts[L, 2, a] * wts[L, 1, b]
            r = (rk + j) * unx
            for c in range(3):
                q = r + (u0 if c == 0 else (u1 if c == 1 else u2))
                d = wzy * wts[L, 0, c]
                s0 += d * uf[0, q]
                s1 += d * uf[1, q]
                s2 += d * uf[2, q]
    return s0, s1, s2


@njit(cache=True, parallel=True, boundscheck=False)
def correct(field, ustar, aux, first, z_periodic, origin, extent, i0, wts, Us, Ustar, Uf, scale, fraction, two_rho,
            half_inv_rho, FL, dF, porder, dV, normals, radius, F, T, last, nt):
    """One direct-forcing correction per sphere (parallel). first: u* is interpolated into Ustar
    from the records ustar (prepare_slabs), and where aux has a component (row-sum scaling) the
    spread point volumes beside it, whose interpolation is the row sum (scale = fraction / row
    sum): the four in the lanes of one vector for the 3-point kernel (vector.py, interp_records:
    each lane the scalar sum, in its order); otherwise the spread force field is interpolated
    into Uf. Then dF = 2 rho s_L (Us - (u* + Uf / (2 rho))) (Uf = 0 on the first pass) and FL +=
    dF; with `last`, F and T on the sphere are minus the sum of FL dV (the reference's interpolate,
    correction and sphere_totals, same arithmetic, reading the lattice as the reference does).
    Every per-point array is by slot (points_and_boxes) but FL, which is by point (the point of
    slot q is porder[q]), so that the sums over a sphere's points run in their order, as the
    reference's do."""
    ns = origin.shape[0]
    n = normals.shape[0]
    m = wts.shape[2]
    na = aux.shape[0] if first else 0
    nz, ny, nx = field.shape[1], field.shape[2], field.shape[3]
    uf = field.reshape(3, nz * ny * nx)
    rec = ustar.reshape(ustar.size)
    ut = ustar.transpose((3, 0, 1, 2))  # the records as four fields (u*_x, u*_y, u*_z, volume), a view
    wf = wts.reshape(wts.size)
    uny, unx = np.uint64(ny), np.uint64(nx)
    for t in prange(nt):
        ii = np.empty(4, dtype=np.int64)  # per thread, not per point
        jj = np.empty(4, dtype=np.int64)
        kk = np.empty(4, dtype=np.int64)
        for s in range(t, ns, nt):
            if extent[s, 0] == 0:
                continue
            oxw = origin[s, 0] % nx
            oyw = origin[s, 1] % ny
            ozw = origin[s, 2] % nz
            for p in range(n):
                L = s * n + p
                ix = oxw + i0[L, 0] - origin[s, 0]
                jy = oyw + i0[L, 1] - origin[s, 1]
                if z_periodic:
                    _run_from(ozw + i0[L, 2] - origin[s, 2], m, nz, kk)
                else:
                    for a in range(m):
                        k = i0[L, 2] + a
                        kk[a] = k if 0 <= k < nz else -1
                if m == 3 and first:
                    c0, c1, c2 = _wrap3(ix, nx)
                    j0, j1, j2 = _wrap3(jy, ny)
                    s0, s1, s2, sa = interp_records(rec, kk, uny, unx, j0, j1, j2, c0, c1, c2, wf,
                                                    np.uint64(L) * np.uint64(9))
                elif m == 3:
                    s0, s1, s2 = _interp3(L, kk, ix, jy, wts, ny, nx, uf)
                    sa = 0.0
                else:
                    _run_from(ix, m, nx, ii)
                    _run_from(jy, m, ny, jj)
                    if first:
                        s0, s1, s2, sa = interp_point(ut, ut[3:], na, L, wts, ii, jj, kk, m)
                    else:
                        s0, s1, s2, sa = interp_point(field, field, 0, L, wts, ii, jj, kk, m)
                if first:
                    Ustar[L, 0] = s0
                    Ustar[L, 1] = s1
                    Ustar[L, 2] = s2
                    if na > 0:
                        scale[L] = fraction / sa
                    uf0 = uf1 = uf2 = 0.0
                else:
                    Uf[L, 0] = uf0 = s0
                    Uf[L, 1] = uf1 = s1
                    Uf[L, 2] = uf2 = s2
                cc = two_rho * scale[L]
                f0 = cc * (Us[L, 0] - (Ustar[L, 0] + half_inv_rho * uf0))
                f1 = cc * (Us[L, 1] - (Ustar[L, 1] + half_inv_rho * uf1))
                f2 = cc * (Us[L, 2] - (Ustar[L, 2] + half_inv_rho * uf2))
                dF[L, 0] = f0
                dF[L, 1] = f1
                dF[L, 2] = f2
                P = porder[L]
                if first:
                    FL[P, 0] = 0.0 + f0
                    FL[P, 1] = 0.0 + f1
                    FL[P, 2] = 0.0 + f2
                else:
                    FL[P, 0] += f0
                    FL[P, 1] += f1
                    FL[P, 2] += f2
            if last:
                sphere_total(s, FL, dV, normals, radius, F, T)
