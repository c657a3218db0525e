"""Neighbour search for the spheres: minimum images in the periodic directions and a cell list
that builds, at the start of each step, the candidate pairs closer than a cutoff, so the cost
grows with the number of spheres, not its square."""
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
def _pairs(x, fixed, c2, Lx, Ly, ncx, ncy, ncz, head, nxt, cell, cnt, pi, pj):
    """Every candidate pair i < j (not both fixed) closer than sqrt(c2), counted under both
    spheres in cnt[i + 1], cnt[j + 1] and, while they fit, written to pi, pj. Returns the
    number of pairs, or -1 if pi, pj were too small (an empty pi: count only)."""
    xs = np.empty(3, dtype=np.int64)
    ys = np.empty(3, dtype=np.int64)
    cap = pi.shape[0]
    count_only = cap == 0
    m = 0
    for i in range(x.shape[0]):
        c = cell[i]
        cx = c % ncx
        cy = (c // ncx) % ncy
        cz = c // (ncx * ncy)
        nxs = _cell_row(cx, ncx, xs)
        nys = _cell_row(cy, ncy, ys)
        for z2 in range(max(0, cz - 1), min(ncz, cz + 2)):
            for b in range(nys):
                for q in range(nxs):
                    j = head[(z2 * ncy + ys[b]) * ncx + xs[q]]
                    while j >= 0:
                        if j > i and not (fixed[i] and fixed[j]):
                            rx = min_image(x[j, 0] - x[i, 0], Lx)
                            ry = min_image(x[j, 1] - x[i, 1], Ly)
                            rz = x[j, 2] - x[i, 2]
                            if rx * rx + ry * ry + rz * rz < c2:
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
def build_neighbours(x, fixed, cutoff, Lx, Ly):
    """Candidate pairs (i < j, not both fixed) with centre distance < cutoff, from a cell list
    periodic in x and y. Returns CSR (start, partners) listing each pair under both spheres."""
    n = x.shape[0]
    ncx = max(1, int(Lx // cutoff))
    ncy = max(1, int(Ly // cutoff))
    zmin = x[:, 2].min()
    zmax = x[:, 2].max()
    ncz = max(1, int((zmax - zmin) // cutoff) + 1)
    head = -np.ones(ncx * ncy * ncz, dtype=np.int64)
    nxt = -np.ones(n, dtype=np.int64)
    cell = np.empty(n, dtype=np.int64)
    for i in range(n):
        cx = int((x[i, 0] % Lx) / Lx * ncx) % ncx
        cy = int((x[i, 1] % Ly) / Ly * ncy) % ncy
        cz = min(ncz - 1, int((x[i, 2] - zmin) // cutoff))
        c = (cz * ncy + cy) * ncx + cx
        cell[i] = c
        nxt[i] = head[c]
        head[c] = i
    # candidates are stored in buffers sized for any hard-sphere packing within 2.5a (they are
    # never grown inside the loop: a growable buffer there costs reference counting on every
    # candidate); a larger cutoff that overflows them is counted first and then filled
    cnt = np.zeros(n + 1, dtype=np.int64)
    cap = 64 * n + 16
    pi = np.empty(cap, dtype=np.int64)
    pj = np.empty(cap, dtype=np.int64)
    m = _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cell, cnt, pi, pj)
    if m < 0:
        cnt[:] = 0
        m = _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cell, cnt, pi[:0], pj[:0])
        pi = np.empty(m, dtype=np.int64)
        pj = np.empty(m, dtype=np.int64)
        cnt[:] = 0
        _pairs(x, fixed, cutoff * cutoff, Lx, Ly, ncx, ncy, ncz, head, nxt, cell, cnt, pi, pj)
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
            rx = min_image(x[j, 0] - x[i, 0], Lx)
            ry = min_image(x[j, 1] - x[i, 1], Ly)
            rz = x[j, 2] - x[i, 2]
            if rx * rx + ry * ry + rz * rz < c2:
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
