"""Neighbour search for the spheres: minimum images in the periodic directions and a cell list
that gives the candidate pairs closer than a cutoff, so the cost grows with the number of
spheres, not its square. The lubrication's list is kept across steps (KeptPairs: the pairs within
a skin more, built again only when a centre has moved far enough), and cut at each step into the
very list, in the very order, a fresh cell list would give."""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def min_image(d, L):
    """Minimum-image separation along a periodic side L (L = inf: not periodic). Centres are
    kept within a period of each other, so the loops run at most once; a division and a floor
    would cost more than the rest of a pair test."""
    h = 0.5 * L
    while d > h:
        d -= L
    while d < -h:
        d += L
    return d


@njit(cache=True, inline="always")
def _near(x, i, j, c2, Lx, Ly):
    """Whether centres i and j are closer than sqrt(c2) (minimum image in x and y): the one test
    every list here makes, written once so that all of them decide alike to the bit."""
    rx = min_image(x[j, 0] - x[i, 0], Lx)
    ry = min_image(x[j, 1] - x[i, 1], Ly)
    rz = x[j, 2] - x[i, 2]
    return rx * rx + ry * ry + rz * rz < c2


@njit(cache=True, inline="always")
def _cell_row(c, n, out):
    """The distinct cells c - 1, c, c + 1 (periodic) of a row of n cells; returns how many."""
    if n == 1:
        out[0] = 0
        return 1
    if n == 2:
        out[0] = 0
        out[1] = 1
        return 2
    out[0] = c - 1 if c > 0 else n - 1
    out[1] = c
    out[2] = c + 1 if c < n - 1 else 0
    return 3


@njit(cache=True)
def _pairs(x, fixed, c2, Lx, Ly, ncx, ncy, ncz, head, nxt, cxyz, cnt, pi, pj):
    """Every candidate pair i < j (not both fixed) closer than sqrt(c2), counted under both
    spheres in cnt[i + 1], cnt[j + 1] and, while they fit, written to pi, pj. Returns the
    number of pairs, or -1 if pi, pj were too small (an empty pi: count only)."""
    xs = np.empty(3, dtype=np.int64)
    ys = np.empty(3, dtype=np.int64)
    cap = pi.shape[0]
    count_only = cap == 0
    m = 0
    for i in range(x.shape[0]):
        cx = cxyz[i, 0]
        cy = cxyz[i, 1]
        cz = cxyz[i, 2]
        nxs = _cell_row(cx, ncx, xs)
        nys = _cell_row(cy, ncy, ys)
        for z2 in range(max(0, cz - 1), min(ncz, cz + 2)):
            for b in range(nys):
                for q in range(nxs):
                    j = head[(z2 * ncy + ys[b]) * ncx + xs[q]]
                    while j >= 0:
                        if j > i and not (fixed[i] and fixed[j]):
                            if _near(x, i, j, c2, Lx, Ly):
                                if not count_only:
                                    if m >= cap:
                                        return -1
                                    pi[m] = i
                                    pj[m] = j
                                m += 1
                                cnt[i + 1] += 1
                                cnt[j + 1] += 1
                        j = nxt[j]
    return m


@njit(cache=True)
def _grid(x, cutoff, Lx, Ly, cxyz):
    """The cell list's grid for a cutoff (cells at least the cutoff wide, periodic in x and y, from
    the lowest centre up in z) and every centre's cell, as its three indices, into `cxyz` (n, 3);
    returns (ncx, ncy, ncz)."""
    ncx = max(1, int(Lx // cutoff))
    ncy = max(1, int(Ly // cutoff))
    zmin = x[:, 2].min()
    zmax = x[:, 2].max()
    ncz = max(1, int((zmax - zmin) // cutoff) + 1)
    for i in range(x.shape[0]):
        # centres are kept inside the box, where x % L is x: the modulo (a floating remainder,
        # most of this loop's time) only for one outside
        xi = x[i, 0] if 0.0 <= x[i, 0] < Lx else x[i, 0] % Lx
        yi = x[i, 1] if 0.0 <= x[i, 1] < Ly else x[i, 1] % Ly
        cx = int(xi / Lx * ncx) % ncx
        cy = int(yi / Ly * ncy) % ncy
        cz = min(ncz - 1, int((x[i, 2] - zmin) // cutoff))
        cxyz[i, 0] = cx
        cxyz[i, 1] = cy
        cxyz[i, 2] = cz
    return ncx, ncy, ncz


@njit(cache=True)
def _csr(n, pi, pj, m, cnt):
    """CSR (start, partners) of pairs pi[:m], pj[:m], each under both spheres in pair order;
    cnt[k + 1] holds sphere k's number of pairs."""
    start = np.cumsum(cnt)
    fill = start[:-1].copy()
    partners = np.empty(2 * m, dtype=np.int64)
    for k in range(m):
        i = pi[k]
        j = pj[k]
        partners[fill[i]] = j
        fill[i] += 1
        partners[fill[j]] = i
        fill[j] += 1
    return start, partners


@njit(cache=True)
def build_neighbours(x, fixed, cutoff, Lx, Ly):
    """Candidate pairs (i < j, not both fixed) with centre distance < cutoff, from a cell list
    periodic in x and y. Returns CSR (start, partners) listing each pair under both spheres."""
    n = x.shape[0]
    cxyz = np.empty((n, 3), dtype=np.int64)
    ncx, ncy, ncz = _grid(x, cutoff, Lx, Ly, cxyz)
    head = -np.ones(ncx * ncy * ncz, dtype=np.int64)
    nxt = -np.ones(n, dtype=np.int64)
    for i in range(n):
        c = (cxyz[i, 2] * ncy + cxyz[i, 1]) * ncx + cxyz[i, 0]
        nxt[i] = head[c]
        head[c] = i
    # candidates are stored in buffers sized for any hard-sphere packing within 2.5a (they are
    # never grown inside the loop: a growable buffer there costs reference counting on every
    # candidate); a larger cutoff that overflows them is counted first and then filled
    cnt = np.zeros(n + 1, dtype=np.int64)
    cap = 64 * n + 16
    pi = np.empty(cap, dtype=np.int64)
    pj = np.empty(cap, dtype=np.int64)
    m = _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cxyz, cnt, pi, pj)
    if m < 0:
        cnt[:] = 0
        m = _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cxyz, cnt, pi[:0], pj[:0])
        pi = np.empty(m, dtype=np.int64)
        pj = np.empty(m, dtype=np.int64)
        cnt[:] = 0
        _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cxyz, cnt, pi, pj)
    return _csr(n, pi, pj, m, cnt)


@njit(cache=True, inline="always")
def _slot(c, d, n):
    """Where cell row index d comes in _cell_row(c, n)'s order; -1 if it is not there."""
    if n <= 2:
        return d
    if d == (c - 1 if c > 0 else n - 1):
        return 0
    if d == c:
        return 1
    if d == (c + 1 if c < n - 1 else 0):
        return 2
    return -1


@njit(cache=True, inline="always")
def _visit_rank(ci, cj, ncx, ncy, ncz):
    """When _pairs, at a sphere in cell ci, visits cell cj among its neighbour cells (0 first);
    -1 if it does not visit it. Cells as their (x, y, z) indices: no integer division per pair."""
    z0 = max(0, ci[2] - 1)
    if cj[2] < z0 or cj[2] > min(ncz - 1, ci[2] + 1):
        return -1
    b = _slot(ci[1], cj[1], ncy)
    q = _slot(ci[0], cj[0], ncx)
    if b < 0 or q < 0:
        return -1
    return ((cj[2] - z0) * min(ncy, 3) + b) * min(ncx, 3) + q


@njit(cache=True)
def _upper(start, partners):
    """The pairs i < j of a CSR list as (first, js): sphere i's partners j > i are js[first[i]:first[i + 1]]."""
    n = start.shape[0] - 1
    first = np.empty(n + 1, dtype=np.int64)
    js = np.empty(partners.shape[0] // 2, dtype=np.int64)
    m = 0
    for i in range(n):
        first[i] = m
        for k in range(start[i], start[i + 1]):
            if partners[k] > i:
                js[m] = partners[k]
                m += 1
    first[n] = m
    return first, js


@njit(cache=True)
def _from_kept(x, cutoff, Lx, Ly, first, js):
    """build_neighbours(x, fixed, cutoff) from a kept list (first, js) that holds every pair
    closer than the cutoff: the pairs closer than it whose cells _pairs visits, in _pairs' order
    (by i, then by when i's neighbour cell is visited, then by descending j, as a cell's linked
    list runs), so the result is build_neighbours' to the bit."""
    n = x.shape[0]
    cxyz = np.empty((n, 3), dtype=np.int64)
    ncx, ncy, ncz = _grid(x, cutoff, Lx, Ly, cxyz)
    c2 = cutoff * cutoff
    cnt = np.zeros(n + 1, dtype=np.int64)
    pi = np.empty(js.shape[0], dtype=np.int64)
    pj = np.empty(js.shape[0], dtype=np.int64)
    key = np.empty(js.shape[0], dtype=np.int64)
    m = 0
    for i in range(n):
        m0 = m
        for k in range(first[i], first[i + 1]):
            j = js[k]
            if _near(x, i, j, c2, Lx, Ly):
                r = _visit_rank(cxyz[i], cxyz[j], ncx, ncy, ncz)
                if r < 0:
                    continue
                kk = r * n + (n - 1 - j)
                p = m  # insertion into i's pairs so far, by key: a handful each
                while p > m0 and key[p - 1] > kk:
                    key[p] = key[p - 1]
                    pj[p] = pj[p - 1]
                    p -= 1
                key[p] = kk
                pj[p] = j
                pi[m] = i
                m += 1
                cnt[i + 1] += 1
                cnt[j + 1] += 1
    return _csr(n, pi, pj, m, cnt)


@njit(cache=True)
def _moved(x, x0, Lx, Ly):
    """The largest displacement of a centre since x0 (minimum image in x and y: centres wrap)."""
    big = 0.0
    for i in range(x.shape[0]):
        dx = min_image(x[i, 0] - x0[i, 0], Lx)
        dy = min_image(x[i, 1] - x0[i, 1], Ly)
        dz = x[i, 2] - x0[i, 2]
        big = max(big, dx * dx + dy * dy + dz * dz)
    return np.sqrt(big)


class KeptPairs:
    """build_neighbours(x, fixed, cutoff) at every call, from a list kept across steps (a Verlet
    list): the pairs closer than cutoff + skin, built again only when some centre has moved
    more than 0.45 skin since (two centres then approach by less than the skin, so every pair now
    closer than the cutoff is in the list). Each call cuts it at the present positions and puts
    the pairs in the order a fresh cell list gives, so the pairs come out bit for bit as
    build_neighbours' (the lubrication's sequential impulses, and the collisions' ties, depend on
    that order): a run does not change with the skin, and runs made before the list stay valid.
    skin = 0 builds every call."""

    def __init__(self, cutoff: float, skin: float, Lx: float, Ly: float):
        self.cutoff, self.skin, self.Lx, self.Ly = float(cutoff), float(skin), float(Lx), float(Ly)
        self.x0 = None
        self.builds = 0

    def __call__(self, x, fixed):
        if self.skin <= 0.0:
            self.builds += 1
            return build_neighbours(x, fixed, self.cutoff, self.Lx, self.Ly)
        if (self.x0 is None or self.x0.shape != x.shape or not np.array_equal(self.fixed, fixed)
                or _moved(x, self.x0, self.Lx, self.Ly) > 0.45 * self.skin):
            start, partners = build_neighbours(x, fixed, self.cutoff + self.skin, self.Lx, self.Ly)
            self.first, self.js = _upper(start, partners)
            self.x0, self.fixed = x.copy(), fixed.copy()
            self.builds += 1
        return _from_kept(x, self.cutoff, self.Lx, self.Ly, self.first, self.js)


@njit(cache=True)
def within(x, start, partners, cutoff, Lx, Ly):
    """The pairs of a candidate list (start, partners: build_neighbours') whose centres are closer
    than `cutoff` at the present positions, in the list's order: the collisions' list cut from the
    lubrication's longer one. A pair beyond 2a + skin cannot meet within the step, so dropping it
    changes no predicted event; it only saves pair tests."""
    n = start.shape[0] - 1
    c2 = cutoff * cutoff
    keep = np.empty(partners.shape[0], dtype=np.int64)
    out = np.empty(n + 1, dtype=np.int64)
    m = 0
    for i in range(n):
        out[i] = m
        for k in range(start[i], start[i + 1]):
            j = partners[k]
            if _near(x, i, j, c2, Lx, Ly):
                keep[m] = j
                m += 1
    out[n] = m
    return out, keep[:m].copy()


def min_gap(x, fixed, a, box, walls=(True, False)):
    """Smallest surface gap between any two spheres (and with the walls), for overlap checks."""
    Lx, Ly, H = box
    start, partners = build_neighbours(x, np.zeros(len(x), bool), 2 * a + 0.5 * a, Lx, Ly)
    gap = np.inf
    for i in range(len(x)):
        for j in partners[start[i]:start[i + 1]]:
            if j > i:
                r = x[j] - x[i]
                r[0] -= Lx * np.floor(r[0] / Lx + 0.5)
                r[1] -= Ly * np.floor(r[1] / Ly + 0.5)
                gap = min(gap, np.sqrt(r @ r) - 2 * a)
    mob = ~fixed
    if walls[0] and mob.any():
        gap = min(gap, float((x[mob, 2] - a).min()))
    if walls[1] and mob.any():
        gap = min(gap, float((H - a - x[mob, 2]).min()))
    return gap
