"""The pair list kept across steps (neighbours.KeptPairs) against all pairs by brute force, and
against the cell list built afresh: the lubrication applies its impulses pair by pair in the
list's order and the collisions break ties by it, so a kept list that changed the order would
change a run's bits (and the runs stored before it would no longer be reproduced)."""
import numpy as np

from solver.particles.neighbours import KeptPairs, _grid, build_neighbours

A = 1.0
BOX = (12.0, 12.0, 10.0)


def _gas(rng, n=110, fixed_frac=0.15):
    """Centres at least 2A apart by random sequential addition (volume fraction ~0.4 of the
    cutoff spheres: several partners each), some of them fixed."""
    Lx, Ly, H = BOX
    x = []
    while len(x) < n:
        p = rng.random(3) * [Lx, Ly, H - 2 * A] + [0, 0, A]
        d = np.array(x) - p if x else np.zeros((0, 3))
        d[:, :2] -= np.array([Lx, Ly]) * np.round(d[:, :2] / [Lx, Ly])
        if not x or ((d * d).sum(1) >= (2 * A) ** 2).all():
            x.append(p)
    return np.array(x), rng.random(n) < fixed_frac


def _brute(x, fixed, cutoff):
    d = x[None, :, :] - x[:, None, :]
    d[..., :2] -= np.array(BOX[:2]) * np.round(d[..., :2] / BOX[:2])
    near = (d * d).sum(-1) < cutoff**2
    np.fill_diagonal(near, False)
    near &= ~(fixed[:, None] & fixed[None, :])
    return near


def test_the_kept_list_gives_every_pair_in_the_fresh_lists_order():
    """A random walk of a dense gas through 300 steps, centres wrapped into the box as the
    spheres' own wrap does: at every step the kept list's pairs are exactly those closer than the
    cutoff (brute force over all pairs), and its arrays equal build_neighbours' at the same
    positions element for element. The walk makes centres change cell (the order of a fresh list
    changes with them) and outrun the skin (the list is built again), so both paths are taken."""
    rng = np.random.default_rng(3)
    x, fixed = _gas(rng)
    cutoff, skin = 2.2 * A, 0.3 * A
    kept = KeptPairs(cutoff, skin, BOX[0], BOX[1])
    cells = np.empty((len(x), 3), dtype=np.int64)
    _grid(x, cutoff, BOX[0], BOX[1], cells)
    changed = 0
    for _ in range(300):
        x[~fixed] += 0.02 * rng.normal(size=(int((~fixed).sum()), 3))
        x[:, 2] = np.clip(x[:, 2], A, BOX[2] - A)
        x[:, :2] %= BOX[:2]
        start, partners = kept(x, fixed)
        ref = build_neighbours(x, fixed, cutoff, BOX[0], BOX[1])
        assert np.array_equal(start, ref[0]) and np.array_equal(partners, ref[1])
        near = _brute(x, fixed, cutoff)
        for i in range(len(x)):
            assert sorted(partners[start[i]:start[i + 1]]) == list(np.flatnonzero(near[i]))
        before = cells.copy()
        _grid(x, cutoff, BOX[0], BOX[1], cells)
        changed += int((cells != before).any(axis=1).sum())
    assert kept.builds >= 5 and changed >= 50  # the walk took both paths, many times
    assert kept.builds < 150  # and the list was kept across most steps


def test_a_list_without_skin_is_built_every_call():
    rng = np.random.default_rng(5)
    x, fixed = _gas(rng, n=40)
    kept = KeptPairs(2.2 * A, 0.0, BOX[0], BOX[1])
    for k in range(3):
        start, partners = kept(x, fixed)
        ref = build_neighbours(x, fixed, 2.2 * A, BOX[0], BOX[1])
        assert np.array_equal(start, ref[0]) and np.array_equal(partners, ref[1])
    assert kept.builds == 3


def test_two_spheres_meeting_head_on_are_never_missed():
    """The skin's bound on its own: two spheres start just beyond cutoff + skin (not in the list)
    and approach head on, each by a tenth of the skin a step, through the cutoff. The list must
    be built again before they are closer than the cutoff: a list kept until a centre has moved
    the whole skin would miss them for a step."""
    cutoff, skin = 2.2 * A, 0.3 * A
    x = np.array([[3.0, 5.0, 5.0], [3.0 + cutoff + 1.05 * skin, 5.0, 5.0]])
    fixed = np.zeros(2, dtype=bool)
    kept = KeptPairs(cutoff, skin, BOX[0], BOX[1])
    seen = []
    for _ in range(12):
        start, partners = kept(x, fixed)
        close = np.linalg.norm(x[1] - x[0]) < cutoff
        assert list(partners) == ([1, 0] if close else [])
        seen.append(close)
        x[0, 0] += 0.1 * skin
        x[1, 0] -= 0.1 * skin
    assert seen[0] is np.False_ and seen[-1] is np.True_
