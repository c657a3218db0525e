"""Event-driven hard-sphere collisions inside a time step (paper Sec. III, Eqs. (1)-(3)).

Within a step every sphere moves on a straight line with the velocity it has after the force
update. The earliest contact is found, every sphere is moved to it, the Yamamoto et al. (2001)
two-coefficient model is applied to the pair, and the search continues until the end of the
step. Spheres therefore never overlap: a contact is resolved the instant it occurs.

The collision law (Eqs. (1)-(3)) is solver/particles/collision_law.py.

Remedies for what dense beds do to event-driven codes:
- Inelastic collapse (McNamara & Young 1994): with e < 1 a sphere bouncing on a resting one
  makes a geometric series of ever closer collisions, infinitely many in finite time. As
  Luding & McNamara (1998) propose, collisions whose normal impact speed is below `v_elastic`
  are elastic (e -> 1); the series then no longer converges, and the energy such a collision
  keeps is of the order of m v_elastic^2, which is chosen below anything measured.
- Many weak collisions deep in a bed are processed one by one (as the paper does); a step that
  needs more than `max_collisions` stops with CollisionBudgetError rather than looping forever.

Neighbour search (solver/particles/neighbours.py): candidate pairs closer than 2a + skin, the skin
larger than any relative displacement within the step (the lubrication's longer list, where there
is one, cut to those pairs: neighbours.within); a sphere whose speed grows so much in a collision
that it could leave its skin triggers a rebuild. Events (solver/particles/events.py) sit in a
binary heap and each sphere keeps its own clock, so a collision costs
O(neighbours + log n). The collision law is solver/particles/collision_law.py.
"""
from __future__ import annotations

import numpy as np

from .events import event_loop
from .neighbours import build_neighbours, within


class CollisionBudgetError(RuntimeError):
    pass


def advance(x, v, w, fixed, a, dt, box, e, mu, v_elastic, max_collisions,
            walls=(True, False), neighbours=None):
    """Move all spheres over dt with event-driven collisions, in place.

    box = (Lx, Ly, H): periodic in x and y; a bottom wall at z = 0 and a top wall at z = H when
    walls = (bottom, top) says so. neighbours = (start, partners, cutoff): a candidate list of
    the present positions built by build_neighbours with that cutoff (the lubrication's), cut to
    the pairs within 2a + skin and used instead of building one when its margin beyond 2a covers
    the skin. Returns the number of collisions processed.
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
            # the lubrication's list, cut to the pairs within 2a + skin: the same events with
            # fewer pair tests (neighbours.within)
            start, partners = within(x, neighbours[0], neighbours[1], 2 * a + skin, Lx, Ly)
        else:
            start, partners = build_neighbours(x, fixed, 2 * a + skin, Lx, Ly)
        neighbours = None  # a rebuild after a speed-up starts from the new positions
        t_now, n, code = event_loop(x, v, w, fixed, float(a), Lx, Ly, zlo, zhi, float(dt), float(e),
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


