"""Event-driven hard-sphere collisions inside a time step (paper Sec. III, Eqs. (1)-(3)).

Within a step every sphere moves on a straight line with the velocity it has after the force
update. The earliest contact is found, every sphere is moved to it, the Yamamoto et al. (2001)
two-coefficient model is applied to the pair, and the search continues until the end of the
step. Spheres therefore never overlap: a contact is resolved the instant it occurs.

Collision model, for spheres i, j of radius a and equal mass, n the unit vector from i to j:
  J_n = (1 + e)/2 (u_j - u_i).n,                                     Eq. (3)
  c_c = (u_j - u_i) - [(u_j - u_i).n] n - a w_i x n - a w_j x n,      Eq. (2)
  J_t = min(-mu J_n, |c_c| / 7),  J = J_n n + J_t c_c / |c_c|,         Eq. (3)
  u_i += J, u_j -= J, w_i += 5/(2a) n x J, w_j += 5/(2a) n x J;       Eq. (1)
with a fixed sphere j (or a wall): u_i += 2J, w_i += (5/a) n x J. mu = inf always sticks.

Remedies for what dense beds do to event-driven codes:
- Inelastic collapse (McNamara & Young 1994): with e < 1 a sphere bouncing on a resting one
  makes a geometric series of ever closer collisions, infinitely many in finite time. As
  Luding & McNamara (1998) propose, collisions whose normal impact speed is below `v_elastic`
  are elastic (e -> 1); the series then no longer converges, and the energy such a collision
  keeps is of the order of m v_elastic^2, which is chosen below anything measured.
- Many weak collisions deep in a bed are processed one by one (as the paper does); a step that
  needs more than `max_collisions` stops with CollisionBudgetError rather than looping forever.

Neighbour search: a cell list builds, at the start of each step, the candidate pairs closer than
2a + skin (skin larger than any relative displacement within the step), so the cost grows with
the number of spheres, not its square; a sphere whose speed grows so much in a collision that
it could leave its skin triggers a rebuild. Predicted events sit in a binary heap and each sphere
keeps its own clock, so a collision costs O(neighbours + log n).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

INF = np.inf
WALL_BOTTOM = -1
WALL_TOP = -2
NONE = -3


class CollisionBudgetError(RuntimeError):
    pass


@njit(cache=True, inline="always")
def _min_image(d, L):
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
                            rx = _min_image(x[j, 0] - x[i, 0], Lx)
                            ry = _min_image(x[j, 1] - x[i, 1], Ly)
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


@njit(cache=True, inline="always")
def _pair_time(x, v, tl, t_now, i, j, d2, Lx, Ly):
    """Time after t_now until spheres i and j touch (|r| = d) moving on straight lines; inf if
    never. Positions are stored at each sphere's own clock tl (delayed update), so a collision
    costs O(neighbours), not O(spheres)."""
    hi = t_now - tl[i]
    hj = t_now - tl[j]
    rx = _min_image(x[j, 0] + v[j, 0] * hj - x[i, 0] - v[i, 0] * hi, Lx)
    ry = _min_image(x[j, 1] + v[j, 1] * hj - x[i, 1] - v[i, 1] * hi, Ly)
    rz = x[j, 2] + v[j, 2] * hj - x[i, 2] - v[i, 2] * hi
    ux = v[j, 0] - v[i, 0]
    uy = v[j, 1] - v[i, 1]
    uz = v[j, 2] - v[i, 2]
    b = rx * ux + ry * uy + rz * uz
    if b >= 0.0:
        return INF  # separating or at rest relative to each other
    c = rx * rx + ry * ry + rz * rz - d2
    if c <= 0.0:
        return 0.0  # touching (to round-off) and approaching
    uu = ux * ux + uy * uy + uz * uz
    disc = b * b - uu * c
    if disc < 0.0:
        return INF
    return c / (-b + math.sqrt(disc))  # stable form of (-b - sqrt(disc)) / uu


@njit(cache=True)
def _next_event(i, x, v, tl, t_now, fixed, a, Lx, Ly, zlo, zhi, start, partners):
    best = INF
    who = NONE
    d2 = 4.0 * a * a
    if fixed[i]:
        return best, who
    for k in range(start[i], start[i + 1]):
        j = partners[k]
        t = _pair_time(x, v, tl, t_now, i, j, d2, Lx, Ly)
        if t < best:
            best = t
            who = j
    zi = x[i, 2] + v[i, 2] * (t_now - tl[i])
    if v[i, 2] < 0.0 and zlo > -INF:
        t = max(0.0, (zi - a - zlo) / -v[i, 2])
        if t < best:
            best = t
            who = WALL_BOTTOM
    if v[i, 2] > 0.0 and zhi < INF:
        t = max(0.0, (zhi - a - zi) / v[i, 2])
        if t < best:
            best = t
            who = WALL_TOP
    return best, who


@njit(cache=True)
def collide_pair(v, w, i, j, nx, ny, nz, a, e, mu, v_elastic, j_fixed):
    """Apply Eqs. (1)-(3) to spheres i and j (j fixed or a wall if j_fixed, then j < 0 allowed)
    with n = (nx, ny, nz) pointing from i to j. Returns the normal impact speed."""
    if j_fixed:
        dux = -v[i, 0]
        duy = -v[i, 1]
        duz = -v[i, 2]
        wjx = 0.0
        wjy = 0.0
        wjz = 0.0
    else:
        dux = v[j, 0] - v[i, 0]
        duy = v[j, 1] - v[i, 1]
        duz = v[j, 2] - v[i, 2]
        wjx = w[j, 0]
        wjy = w[j, 1]
        wjz = w[j, 2]
    vn = dux * nx + duy * ny + duz * nz
    ee = e if -vn >= v_elastic else 1.0
    Jn = 0.5 * (1.0 + ee) * vn
    # c_c = du - vn n - a (w_i + w_j) x n
    sx = w[i, 0] + wjx
    sy = w[i, 1] + wjy
    sz = w[i, 2] + wjz
    ccx = dux - vn * nx - a * (sy * nz - sz * ny)
    ccy = duy - vn * ny - a * (sz * nx - sx * nz)
    ccz = duz - vn * nz - a * (sx * ny - sy * nx)
    cc = math.sqrt(ccx * ccx + ccy * ccy + ccz * ccz)
    Ttx = 0.0
    Tty = 0.0
    Ttz = 0.0
    if cc > 0.0:
        Jt = cc / 7.0
        if mu < INF:
            Jt = min(-mu * Jn, Jt)
        Ttx = Jt * ccx / cc
        Tty = Jt * ccy / cc
        Ttz = Jt * ccz / cc
    Jx = Jn * nx + Ttx
    Jy = Jn * ny + Tty
    Jz = Jn * nz + Ttz
    # n x J = n x J_t t exactly (n x n = 0): no spin from round-off when mu = 0
    tx = ny * Ttz - nz * Tty
    ty = nz * Ttx - nx * Ttz
    tz = nx * Tty - ny * Ttx
    if j_fixed:
        v[i, 0] += 2.0 * Jx
        v[i, 1] += 2.0 * Jy
        v[i, 2] += 2.0 * Jz
        k = 5.0 / a
        w[i, 0] += k * tx
        w[i, 1] += k * ty
        w[i, 2] += k * tz
    else:
        v[i, 0] += Jx
        v[i, 1] += Jy
        v[i, 2] += Jz
        v[j, 0] -= Jx
        v[j, 1] -= Jy
        v[j, 2] -= Jz
        k = 2.5 / a
        w[i, 0] += k * tx
        w[i, 1] += k * ty
        w[i, 2] += k * tz
        w[j, 0] += k * tx
        w[j, 1] += k * ty
        w[j, 2] += k * tz
    return -vn


@njit(cache=True, inline="always")
def _heap_swap(ht, hp, a, b):
    ht[a], ht[b] = ht[b], ht[a]
    for c in range(4):
        hp[a, c], hp[b, c] = hp[b, c], hp[a, c]


@njit(cache=True, inline="always")
def _heap_push(ht, hp, size, t, i, j, ci, cj):
    """Insert event (t; i, j, stamps ci, cj) (the caller keeps size below the capacity);
    returns the new size."""
    k = size
    ht[k] = t
    hp[k, 0] = i
    hp[k, 1] = j
    hp[k, 2] = ci
    hp[k, 3] = cj
    while k > 0:
        p = (k - 1) // 2
        if ht[p] <= ht[k]:
            break
        _heap_swap(ht, hp, p, k)
        k = p
    return size + 1


@njit(cache=True, inline="always")
def _heap_pop(ht, hp, size):
    """Remove the root (read it before calling); returns the new size."""
    size -= 1
    ht[0] = ht[size]
    hp[0] = hp[size]
    k = 0
    while True:
        c = 2 * k + 1
        if c >= size:
            break
        if c + 1 < size and ht[c + 1] < ht[c]:
            c += 1
        if ht[k] <= ht[c]:
            break
        _heap_swap(ht, hp, c, k)
        k = c
    return size


@njit(cache=True)
def _event_loop(x, v, w, fixed, a, Lx, Ly, zlo, zhi, dt, e, mu, v_elastic, max_collisions,
                start, partners, vmax_allowed, t_now, ht, hp):
    """Advance from t_now to dt. Returns (t_reached, collisions, code): code 0 done, 1 a sphere
    got faster than the neighbour list allows (rebuild and call again), 2 budget exceeded,
    3 the event heap (ht, hp) is full (call again with larger arrays: growing them here would
    cost reference counting on every event).

    Each mobile sphere has one predicted event in a binary heap, stamped with the collision
    counts of the spheres involved; an event whose stamps no longer match (a partner collided
    since) is stale: when it comes up, its sphere's next event is predicted anew (Rapaport,
    The Art of Molecular Dynamics Simulation, ch. 14). A collision thus costs O(neighbours +
    log n)."""
    n = x.shape[0]
    tl = np.full(n, t_now)  # each sphere's own clock: x[k] is its position at time tl[k]
    cnt = np.zeros(n, dtype=np.int64)
    cap = ht.size  # event times; hp holds (i, j, stamp of i, stamp of j)
    size = 0
    for i in range(n):
        if not fixed[i]:
            tt, pp = _next_event(i, x, v, tl, t_now, fixed, a, Lx, Ly, zlo, zhi, start, partners)
            if t_now + tt <= dt:
                size = _heap_push(ht, hp, size, t_now + tt, i, pp, 0, 0)
    ncoll = 0
    code = 0
    while size > 0:
        if size + 2 > cap:
            code = 3
            break
        tmin = ht[0]
        i = hp[0, 0]
        j = hp[0, 1]
        ci = hp[0, 2]
        cj = hp[0, 3]
        size = _heap_pop(ht, hp, size)
        if ci != cnt[i]:
            continue  # i collided since; its newer prediction is in the heap
        if j >= 0 and cj != cnt[j]:
            # the partner changed course: predict i's next event anew from the current time
            tt, pp = _next_event(i, x, v, tl, t_now, fixed, a, Lx, Ly, zlo, zhi, start, partners)
            if t_now + tt <= dt:
                size = _heap_push(ht, hp, size, t_now + tt, i, pp, cnt[i], cnt[pp] if pp >= 0 else 0)
            continue
        if ncoll >= max_collisions:
            code = 2
            break
        t_now = max(t_now, tmin)
        for p in (i, j):  # bring the two partners to the collision time
            if p >= 0 and not fixed[p]:
                h = t_now - tl[p]
                x[p, 0] += v[p, 0] * h
                x[p, 1] += v[p, 1] * h
                x[p, 2] += v[p, 2] * h
                tl[p] = t_now
        if j >= 0:
            rx = _min_image(x[j, 0] - x[i, 0], Lx)
            ry = _min_image(x[j, 1] - x[i, 1], Ly)
            rz = x[j, 2] - x[i, 2]
            r = math.sqrt(rx * rx + ry * ry + rz * rz)
            collide_pair(v, w, i, j, rx / r, ry / r, rz / r, a, e, mu, v_elastic, fixed[j])
        elif j == WALL_BOTTOM:
            collide_pair(v, w, i, -1, 0.0, 0.0, -1.0, a, e, mu, v_elastic, True)
        else:
            collide_pair(v, w, i, -1, 0.0, 0.0, 1.0, a, e, mu, v_elastic, True)
        ncoll += 1
        fast = False
        for p in (i, j):
            if p >= 0 and not fixed[p]:
                cnt[p] += 1
                sp = math.sqrt(v[p, 0] ** 2 + v[p, 1] ** 2 + v[p, 2] ** 2)
                if sp > vmax_allowed:
                    fast = True
        if fast:
            code = 1
            break
        for p in (i, j):  # new predictions for the two partners
            if p >= 0 and not fixed[p]:
                tt, pp = _next_event(p, x, v, tl, t_now, fixed, a, Lx, Ly, zlo, zhi, start, partners)
                if t_now + tt <= dt:
                    size = _heap_push(ht, hp, size, t_now + tt, p, pp, cnt[p], cnt[pp] if pp >= 0 else 0)
    if code == 0:
        t_now = dt
    for k in range(n):  # synchronise every clock to the time reached
        if not fixed[k]:
            h = t_now - tl[k]
            x[k, 0] += v[k, 0] * h
            x[k, 1] += v[k, 1] * h
            x[k, 2] += v[k, 2] * h
    return t_now, ncoll, code


def advance(x, v, w, fixed, a, dt, box, e, mu, v_elastic=0.0, max_collisions=10**6,
            walls=(True, False), neighbours=None):
    """Move all spheres over dt with event-driven collisions, in place.

    box = (Lx, Ly, H): periodic in x and y; a bottom wall at z = 0 and a top wall at z = H when
    walls = (bottom, top) says so. neighbours = (start, partners, cutoff): a candidate list of
    the present positions built by build_neighbours with that cutoff (the lubrication's), used
    instead of building one when its margin beyond 2a covers the skin. Returns the number of
    collisions processed.
    """
    Lx, Ly, H = (float(b) for b in box)
    zlo = 0.0 if walls[0] else -np.inf
    zhi = H if walls[1] else np.inf
    mob = ~fixed
    vmax = float(np.sqrt((v[mob] ** 2).sum(axis=1)).max()) if mob.any() else 0.0
    t_now = 0.0
    total = 0
    cap = 32 * len(x) + 64  # stale events wait in the heap until they come up
    ht = np.empty(cap)
    hp = np.empty((cap, 4), dtype=np.int64)
    while True:
        # relative displacement within the step stays below the skin if speeds stay below
        # skin / (2 dt); the skin adapts to the fastest sphere
        skin = max(0.1 * a, 4.0 * vmax * dt)
        if neighbours is not None and neighbours[2] - 2 * a >= skin:
            start, partners, cut = neighbours
            skin = cut - 2 * a
        else:
            start, partners = build_neighbours(x, fixed, 2 * a + skin, Lx, Ly)
        neighbours = None  # a rebuild after a speed-up starts from the new positions
        t_now, n, code = _event_loop(x, v, w, fixed, float(a), Lx, Ly, zlo, zhi, float(dt), float(e),
                                     float(mu), float(v_elastic), int(max_collisions - total),
                                     start, partners, skin / (2 * dt), t_now, ht, hp)
        total += n
        if code == 0:
            return total
        if code == 3:
            cap *= 2
            ht = np.empty(cap)
            hp = np.empty((cap, 4), dtype=np.int64)
        if code == 2:
            raise CollisionBudgetError(
                f"more than {max_collisions} collisions in one step of {dt:g} (collisions.max_per_step); "
                f"inelastic collapse or a jammed bed")
        vmax = float(np.sqrt((v[mob] ** 2).sum(axis=1)).max())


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
