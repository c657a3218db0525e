"""The references the stability map measures against: Brenner's sphere-wall drag and the exact
solution of the lubrication law the approach probe integrates."""
import math

import pytest

from solver import analytic
from solver.stability import probes as P


@pytest.mark.parametrize("alpha, lam", [(0.5, 9.2518), (1.0, 3.0361), (2.0, 1.4129), (3.0, 1.1252)])
def test_brenner_factor_against_his_table(alpha, lam):
    """Brenner (1961), Table 1 (h/a = cosh alpha): four digits as printed."""
    assert analytic.brenner_wall_factor(math.cosh(alpha)) == pytest.approx(lam, abs=1e-4)


def test_brenner_factor_limits():
    # far field: the method of reflections, 1 + (9/8) x + (81/64) x^2 with x = a/h, to the next order's size
    x = 1 / 50
    assert analytic.brenner_wall_factor(50.0) == pytest.approx(1 + 9 / 8 * x + 81 / 64 * x**2, abs=5 * x**3)
    # lubrication limit (Cox & Brenner 1967): a/s + (1/5) ln(a/s) + 0.971, to O(s ln s)
    s = 1e-3
    assert analytic.brenner_wall_factor(1 + s) == pytest.approx(1 / s + 0.2 * math.log(1 / s) + 0.971, rel=1e-5)


def test_lubrication_reference_with_a_constant_coefficient():
    """With c constant (a saturated gap), m v' = F - c v from rest has v = (F/c)(1 - exp(-ct/m)) and
    s(t) = s0 - (F/c) [t - (m/c)(1 - exp(-ct/m))]; the reference's time to reach s1 must match
    the root of that (bisection) to the RK4 step's accuracy."""
    m, c0, F, s0, s1 = 50.0, 2.0, 1e-2, 1.0, 0.2
    gap = lambda t: s0 - F / c0 * (t - m / c0 * (1 - math.exp(-c0 * t / m)))  # noqa: E731
    lo, hi = 0.0, 1e4
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) > s1 else (lo, mid)
    assert P._lubrication_reference(s0, s1, F, m, lambda s: c0) == pytest.approx(lo, rel=1e-4)
