"""Event prediction and the event loop of one time step (hard spheres on straight lines).

Each mobile sphere has one predicted event (a contact with a neighbour or a wall) in a binary
heap at fixed capacity, stamped with the collision counts of the spheres involved; each sphere
keeps its own clock (delayed update), so a collision costs O(neighbours + log n) (Rapaport, The
Art of Molecular Dynamics Simulation, ch. 14)."""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .collision_law import collide_pair
from .neighbours import min_image

INF = np.inf
WALL_BOTTOM = -1
WALL_TOP = -2
NONE = -3


@njit(cache=True, inline="always")
def _pair_time(x, v, tl, t_now, i, j, d2, Lx, Ly):
    """Time after t_now until spheres i and j touch (|r| = d) moving on straight lines; inf if
    never. Positions are stored at each sphere's own clock tl (delayed update), so a collision
    costs O(neighbours), not O(spheres). Written without branches (the root is taken, and
    discarded, also for pairs that never touch): which case a pair is in cannot be predicted,
    and a mispredicted branch costs more than the square root."""
    hi = t_now - tl[i]
    hj = t_now - tl[j]
    rx = min_image(x[j, 0] + v[j, 0] * hj - x[i, 0] - v[i, 0] * hi, Lx)
    ry = min_image(x[j, 1] + v[j, 1] * hj - x[i, 1] - v[i, 1] * hi, Ly)
    rz = x[j, 2] + v[j, 2] * hj - x[i, 2] - v[i, 2] * hi
    ux = v[j, 0] - v[i, 0]
    uy = v[j, 1] - v[i, 1]
    uz = v[j, 2] - v[i, 2]
    b = rx * ux + ry * uy + rz * uz
    c = rx * rx + ry * ry + rz * rz - d2
    uu = ux * ux + uy * uy + uz * uz
    disc = b * b - uu * c
    den = -b + math.sqrt(max(disc, 0.0))  # positive wherever b < 0, the only case kept
    t = c / (1.0 if den <= 0.0 else den)  # stable form of (-b - sqrt(disc)) / uu; a NaN stays NaN
    t = 0.0 if c <= 0.0 else t  # touching (to round-off) and approaching
    return INF if (b >= 0.0) | (disc < 0.0) else t  # separating, at rest relative, or passing by


@njit(cache=True, inline="always")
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


@njit(cache=True, inline="always")
def _heap_push(ht, hp, size, t, i, j, ci, cj):
    """Insert event (t; i, j, stamps ci, cj) (the caller keeps size below the capacity);
    returns the new size. Parents later than t move down into the hole, and the event is
    written once where it stops: the comparisons, and so the heap, of swapping it up step by step."""
    k = size
    while k > 0:
        p = (k - 1) // 2
        if ht[p] <= t:
            break
        ht[k] = ht[p]
        for c in range(4):
            hp[k, c] = hp[p, c]
        k = p
    ht[k] = t
    hp[k, 0] = i
    hp[k, 1] = j
    hp[k, 2] = ci
    hp[k, 3] = cj
    return size + 1


@njit(cache=True, inline="always")
def _heap_pop(ht, hp, size):
    """Remove the root (read it before calling); returns the new size. The last event sinks
    from the root through a hole (earlier children move up), written once where it stops."""
    size -= 1
    t = ht[size]
    e0 = hp[size, 0]
    e1 = hp[size, 1]
    e2 = hp[size, 2]
    e3 = hp[size, 3]
    k = 0
    while True:
        c = 2 * k + 1
        if c >= size:
            break
        if c + 1 < size and ht[c + 1] < ht[c]:
            c += 1
        if t <= ht[c]:
            break
        ht[k] = ht[c]
        for q in range(4):
            hp[k, q] = hp[c, q]
        k = c
    ht[k] = t
    hp[k, 0] = e0
    hp[k, 1] = e1
    hp[k, 2] = e2
    hp[k, 3] = e3
    return size


@njit(cache=True)
def event_loop(x, v, w, fixed, a, Lx, Ly, zlo, zhi, dt, e, mu, v_elastic, max_collisions,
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
            rx = min_image(x[j, 0] - x[i, 0], Lx)
            ry = min_image(x[j, 1] - x[i, 1], Ly)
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


