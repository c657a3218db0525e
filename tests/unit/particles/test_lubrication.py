"""Radial lubrication (paper Eq. (5)) at chosen gaps, and the constant-force approach law."""
import math

import numpy as np
import pytest

from solver.particles.neighbours import build_neighbours
from solver.particles.lubrication import apply, coefficient

A, RHO, NU, DELTA, EPS = 1.0, 1.0, 0.1, 0.2, 2e-4
C0 = 1.5 * math.pi * RHO * NU * A**2


@pytest.mark.parametrize("s", [0.15, 0.05, 0.01, 1e-3])
def test_coefficient_matches_eq5(s):
    assert coefficient(s, A, RHO, NU, DELTA, EPS) == pytest.approx(C0 * (1 / s - 1 / DELTA), rel=1e-14)


def test_zero_beyond_delta_and_saturated_below_eps():
    assert coefficient(DELTA * 1.0001, A, RHO, NU, DELTA, EPS) == 0.0
    assert coefficient(DELTA, A, RHO, NU, DELTA, EPS) == pytest.approx(0.0, abs=1e-15)
    sat = C0 * (1 / EPS - 1 / DELTA)
    for s in (EPS, EPS / 10, 0.0, -1e-9):
        assert coefficient(s, A, RHO, NU, DELTA, EPS) == pytest.approx(sat, rel=1e-14)


def _pair(gap, fixed_j=False):
    x = np.array([[5.0, 5.0, 5.0], [5.0 + 2 * A + gap, 5.0, 5.0]])
    fixed = np.array([False, fixed_j])
    start, partners = build_neighbours(x, fixed, 2 * A + DELTA + 0.1, 20.0, 20.0)
    return x, fixed, start, partners


@pytest.mark.parametrize("fixed_j", [False, True])
def test_implicit_update_of_one_pair(fixed_j):
    """Backward Euler of m dvn/dt = -k' m vn: vn -> vn / (1 + k dt), k = 2c/m (c/m if the partner
    is fixed); momentum conserved, tangential velocity untouched; stable at s = eps, where
    k dt >> 1 (the explicit update would diverge)."""
    m, dt = 4 / 3 * math.pi * 4.0, 1.0
    for gap in (0.1, EPS):
        x, fixed, start, partners = _pair(gap, fixed_j)
        v = np.array([[0.01, 0.02, 0.0], [-0.01, 0.0, 0.03]])
        if fixed_j:
            v[1] = 0
        p0 = v.sum(0)
        vn0 = v[1, 0] - v[0, 0]
        force = np.zeros_like(v)
        apply(x, v, fixed, A, m, RHO, NU, DELTA, EPS, dt, 20.0, 20.0, start, partners, force)
        k = (1 if fixed_j else 2) * coefficient(gap, A, RHO, NU, DELTA, EPS) / m
        assert v[1, 0] - v[0, 0] == pytest.approx(vn0 / (1 + k * dt), rel=1e-12)
        assert v[0, 1] == 0.02 and v[1, 2] == (0.0 if fixed_j else 0.03)
        if not fixed_j:
            assert np.allclose(v.sum(0), p0, atol=1e-16)
        if gap == EPS:
            assert k * dt > 2  # the stiff regime: an explicit update would overshoot


def test_constant_force_approach_follows_the_lubrication_law():
    """Two spheres pushed together by F each, resisted by Eq. (5) only: in the overdamped limit
    ds/dt = -F / c(s), so (C/F) [ln(s0/s) - (s0 - s)/delta] = t with C = 3/2 pi rho nu a^2.
    Inertial time m/(2c) ~ 1e-4 of the approach time and the first-order splitting error
    O(dt/t) keep the time to reach each gap within 0.5% of the law."""
    m, F, dt = 0.01, 0.05, 2e-3
    s0 = 0.1
    x, fixed, start, partners = _pair(s0)
    v = np.zeros((2, 3))
    v[0, 0], v[1, 0] = F / (C0 * (1 / s0 - 1 / DELTA)) / 2, -F / (C0 * (1 / s0 - 1 / DELTA)) / 2
    t, targets, hits = 0.0, [0.05, 0.02, 0.01, 0.005], {}
    force = np.zeros_like(v)
    while len(hits) < len(targets) and t < 100:
        v[0, 0] += F / m * dt
        v[1, 0] -= F / m * dt
        apply(x, v, fixed, A, m, RHO, NU, DELTA, EPS, dt, 20.0, 20.0, start, partners, force)
        x += v * dt
        t += dt
        s = x[1, 0] - x[0, 0] - 2 * A
        for g in targets:
            if g not in hits and s <= g:
                hits[g] = t
    for g, t_hit in hits.items():
        t_law = C0 / F * (math.log(s0 / g) - (s0 - g) / DELTA)
        assert t_hit == pytest.approx(t_law, rel=5e-3), (g, t_hit, t_law)
    assert len(hits) == len(targets)
