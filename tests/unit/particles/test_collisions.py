"""Yamamoto two-coefficient collisions (paper Eqs. (1)-(3)) against conservation laws and the
closed-form oblique rebound; the event-driven advance against the no-overlap invariant."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from solver.particles.advance import advance
from solver.particles.collision_law import collide_pair
from solver.particles.neighbours import min_gap

A = 1.0


def pair(rng, fixed_j=False):
    v = rng.normal(size=(2, 3))
    w = rng.normal(size=(2, 3))
    if fixed_j:
        v[1] = w[1] = 0
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    if (v[1] - v[0]) @ n > 0:  # make them approach
        n = -n
    return v, w, n


def angular_momentum_about_contact(v, w, n):
    """L = sum_k [ (x_k - x_c) x m u_k + I w_k ], m = 1, I = 2/5 a^2, contact x_c between them."""
    xi, xj = -A * n, A * n
    return (np.cross(xi, v[0]) + 0.4 * A**2 * w[0]) + (np.cross(xj, v[1]) + 0.4 * A**2 * w[1])


@pytest.mark.parametrize("e,mu", [(1.0, 0.0), (0.8, 0.1), (0.5, 0.4), (1.0, np.inf)])
def test_conservation_and_restitution(e, mu):
    rng = np.random.default_rng(0)
    for _ in range(200):
        v, w, n = pair(rng)
        v0, w0 = v.copy(), w.copy()
        p0 = v.sum(0)
        L0 = angular_momentum_about_contact(v, w, n)
        vn0 = (v[1] - v[0]) @ n
        collide_pair(v, w, 0, 1, *n, A, e, mu, 0.0, False)
        assert np.allclose(v.sum(0), p0, atol=1e-14)  # linear momentum, to round-off
        assert np.allclose(angular_momentum_about_contact(v, w, n), L0, atol=1e-13)
        assert math.isclose((v[1] - v[0]) @ n, -e * vn0, rel_tol=1e-12, abs_tol=1e-14)
        if mu == 0:
            assert np.array_equal(w, w0)
        energy = lambda v, w: 0.5 * (v**2).sum() + 0.5 * 0.4 * A**2 * (w**2).sum()
        if e == 1 and mu == 0:
            assert math.isclose(energy(v, w), energy(v0, w0), rel_tol=1e-12)
        assert energy(v, w) <= energy(v0, w0) * (1 + 1e-12)


def slip(v, w, n):
    du = v[1] - v[0]
    return du - (du @ n) * n - A * np.cross(w[0], n) - A * np.cross(w[1], n)


@pytest.mark.parametrize("fixed_j", [False, True])
def test_oblique_impact_stick_slip_switch(fixed_j):
    """Head-on approach speed V along n plus tangential slip S, no spin: the model slides with
    J_t = -mu J_n while mu (1 + e) V / 2 < S / 7 and sticks (slip -> 0) beyond; closed forms:
    sliding: slip after = S - 7 mu (1 + e) V / 2 (mobile pair; twice that impulse on a fixed
    partner gives the same slip change since both are scaled by 2), sticking: slip after = 0."""
    e, V = 0.8, 1.0
    n = np.array([0.0, 0.0, 1.0])
    for mu in (0.05, 0.1, 0.2, 0.5):
        s_switch = 7 * mu * (1 + e) * V / 2  # -mu J_n = |c_c| / 7
        for S in (0.5 * s_switch, 0.999 * s_switch, 1.001 * s_switch, 2 * s_switch):
            v = np.zeros((2, 3))
            w = np.zeros((2, 3))
            if fixed_j:
                v[0] = [-S, 0, V]  # i moves up onto fixed j, slipping at -S in x
            else:
                v[0] = [-S / 2, 0, V / 2]
                v[1] = [S / 2, 0, -V / 2]
            collide_pair(v, w, 0, 1, *n, A, e, mu, 0.0, fixed_j)
            if fixed_j:
                v[1] = 0
                w[1] = 0
            s_after = slip(v, w, n)[0]
            if S > s_switch:  # sliding branch
                assert math.isclose(s_after, S - 7 * mu * (1 + e) * V / 2, rel_tol=1e-12)
            else:  # sticking branch
                assert abs(s_after) < 1e-14


def test_infinite_friction_always_sticks():
    rng = np.random.default_rng(5)
    for fixed_j in (False, True):
        for _ in range(100):
            v, w, n = pair(rng, fixed_j)
            collide_pair(v, w, 0, 1, *n, A, 0.9, np.inf, 0.0, fixed_j)
            if fixed_j:
                v[1] = w[1] = 0
            assert np.linalg.norm(slip(v, w, n)) < 1e-12


def test_fixed_partner_reverses_normal_velocity():
    v = np.array([[0.3, 0.0, -1.0], [0, 0, 0]])
    w = np.zeros((2, 3))
    collide_pair(v, w, 0, 1, 0.0, 0.0, -1.0, A, 0.7, 0.0, 0.0, True)
    assert np.allclose(v[0], [0.3, 0.0, 0.7])


def random_gas(rng, n, box, fixed_frac=0.0):
    """n non-overlapping spheres by random sequential addition (jams near 0.38 in 3-D: keep the
    volume fraction well below it, or this never ends)."""
    Lx, Ly, H = box
    assert n * 4 / 3 * math.pi * A**3 / (Lx * Ly * (H - 2 * A)) < 0.32
    x = []
    while len(x) < n:
        p = rng.random(3) * [Lx, Ly, H - 2 * A] + [0, 0, A]
        ok = True
        for q in x:
            d = p - q
            d[:2] -= np.array([Lx, Ly]) * np.round(d[:2] / [Lx, Ly])
            if d @ d < (2 * A * 1.0001) ** 2:
                ok = False
                break
        if ok:
            x.append(p)
    x = np.array(x)
    fixed = rng.random(n) < fixed_frac
    return x, fixed


def _no_overlap_and_no_energy_gain(seed, e, mu, steps):
    """Dense random configurations (volume fraction 0.29) with random velocities, hundreds to
    thousands of steps each, inelastic ones cooling towards collapse: the smallest surface gap stays >= -1e-9 a
    (round-off of the contact position), the kinetic energy never grows for e <= 1, and no step
    loops forever (the collapse remedy v_elastic is on)."""
    rng = np.random.default_rng(seed)
    box = (8.0, 8.0, 10.0)
    x, fixed = random_gas(rng, 36, box, fixed_frac=0.1)  # volume fraction 0.29
    v = rng.normal(size=x.shape) * ~fixed[:, None]
    w = rng.normal(size=x.shape) * ~fixed[:, None]
    energy = lambda: 0.5 * (v**2).sum() + 0.2 * A**2 * (w**2).sum()
    e0 = energy()
    for _ in range(steps):
        advance(x, v, w, fixed, A, 0.02, box, e, mu, v_elastic=0.02, max_collisions=10**5,
                walls=(True, True))
    assert min_gap(x, fixed, A, box, walls=(True, True)) > -1e-9
    assert energy() <= e0 * (1 + 1e-9)


_cases = dict(seed=st.integers(0, 2**31 - 1), e=st.sampled_from([1.0, 0.9, 0.6]),
              mu=st.sampled_from([0.0, 0.1, np.inf]))


@settings(max_examples=20, deadline=None, derandomize=True)
@given(**_cases)
def test_no_overlap_and_no_energy_gain(seed, e, mu):
    _no_overlap_and_no_energy_gain(seed, e, mu, 1000)


@pytest.mark.slow
@settings(max_examples=100, deadline=None, derandomize=True)
@given(**_cases)
def test_no_overlap_and_no_energy_gain_long(seed, e, mu):
    _no_overlap_and_no_energy_gain(seed, e, mu, 5000)


def test_inelastic_collapse_is_stopped_by_the_budget_without_the_remedy():
    """A column of touching spheres on a fixed one, the top one falling, e = 0.3: the column
    collapses inelastically (McNamara & Young 1994): the collisions crowd together until
    round-off ends the series (measured: 3e4 to over 1e5 collisions within one step, depending
    on the order of simultaneous events). Without the remedy the step must stop with a clear
    error rather than loop; with it (v_elastic) the same step ends after a few hundred
    collisions (measured 259-409), with no overlap."""
    from solver.particles.advance import CollisionBudgetError

    def column():
        x = np.array([[0.0, 0.0, 1.0 + 2.0 * k + 1e-12 * k] for k in range(6)])
        fixed = np.zeros(6, bool)
        fixed[0] = True
        v = np.zeros((6, 3))
        v[-1, 2] = -1.0
        return x, fixed, v, np.zeros_like(v)

    box = (10.0, 10.0, 40.0)
    x, fixed, v, w = column()
    with pytest.raises(CollisionBudgetError, match="collisions in one step"):
        advance(x, v, w, fixed, A, 0.1, box, 0.3, 0.0, v_elastic=0.0, max_collisions=10**4)
    x, fixed, v, w = column()
    n = advance(x, v, w, fixed, A, 0.1, box, 0.3, 0.0, v_elastic=1e-3, max_collisions=10**4)
    assert n < 10**3
    assert min_gap(x, fixed, A, box) > -1e-9


def test_fixed_spheres_do_not_move_and_momentum_is_conserved_without_walls():
    rng = np.random.default_rng(2)
    box = (10.0, 10.0, 10.0)
    x, fixed = random_gas(rng, 60, box, fixed_frac=0.0)
    v = rng.normal(size=x.shape)
    w = np.zeros_like(v)
    p0 = v.sum(0)
    x[:, 2] += 20  # far from the bottom wall, no top wall: only pair collisions
    n = sum(advance(x, v, w, fixed, A, 0.05, box, 1.0, 0.0, 0.0, 10**6, walls=(False, False)) for _ in range(200))
    assert n > 100
    assert np.allclose(v.sum(0), p0, atol=1e-11)
    # a fixed sphere among mobile ones stays where it is
    x2, _ = random_gas(rng, 30, box)
    fixed2 = np.zeros(30, bool)
    fixed2[:5] = True
    v2 = rng.normal(size=x2.shape) * ~fixed2[:, None]
    x_fixed = x2[fixed2].copy()
    for _ in range(200):
        advance(x2, v2, np.zeros_like(v2), fixed2, A, 0.05, box, 1.0, 0.1, 0.0, 10**6, walls=(True, True))
    assert np.array_equal(x2[fixed2], x_fixed) and np.all(v2[fixed2] == 0)


def test_a_longer_candidate_list_changes_no_collision():
    """The collisions may take the lubrication's list (cutoff 2a + delta, longer than the 2a + skin
    they need) and cut it to the pairs within reach (neighbours.within): a pair beyond 2a + skin
    cannot touch within the step, so the events, and with them every bit of the state, must be
    those of a list built at 2a + skin. A dense gas with a bottom wall and fixed spheres, so that
    pairs, fixed obstacles and walls all collide; the list margin 0.6a is the paper's delta = 0.2a
    and more."""
    from solver.particles.neighbours import build_neighbours, within
    rng = np.random.default_rng(7)
    box = (12.0, 12.0, 10.0)
    x, fixed = random_gas(rng, 80, box, fixed_frac=0.15)
    v = 0.5 * rng.normal(size=x.shape) * ~fixed[:, None]
    w = np.zeros_like(v)
    states = [(x.copy(), v.copy(), w.copy()) for _ in range(2)]
    totals = [0, 0]
    for _ in range(100):
        for k, (xk, vk, wk) in enumerate(states):
            vk[~fixed, 2] -= 0.1  # gravity, so that spheres rest on each other and the wall
            nb = None
            if k == 1:
                cut = 2 * A + 0.6 * A
                start, partners = build_neighbours(xk, fixed, cut, box[0], box[1])
                nb = (start, partners, cut)
            totals[k] += advance(xk, vk, wk, fixed, A, 0.05, box, 0.8, 0.1, 0.0, 10**6, walls=(True, True),
                                 neighbours=nb)
    assert totals[0] > 500 and totals[0] == totals[1]
    for a, b in zip(*states):
        assert np.array_equal(a, b)
    # the cut list holds exactly the pairs closer than the cutoff (against all pairs by brute force)
    xs = states[0][0]
    start, partners = build_neighbours(xs, fixed, 2.6 * A, box[0], box[1])
    s2, p2 = within(xs, start, partners, 2.1 * A, box[0], box[1])
    for i in range(len(xs)):
        d = xs - xs[i]
        d[:, :2] -= np.array(box[:2]) * np.round(d[:, :2] / box[:2])
        near = {j for j in np.flatnonzero((d * d).sum(1) < (2.1 * A) ** 2) if j != i and not (fixed[i] and fixed[j])}
        assert set(p2[s2[i]:s2[i + 1]]) == near
