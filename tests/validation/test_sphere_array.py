"""Drag on a simple cubic array of fixed spheres after calibration (Sangani & Acrivos 1982)."""
import pytest

from solver import analytic
from solver.calibration import a_g_for, measure


@pytest.mark.slow
@pytest.mark.parametrize("L", [24, 32, 48])
def test_calibrated_drag_matches_sangani_acrivos_within_2_percent(L):
    """With a_g taken from the committed table for a = 6 (calibrated at L = 24), the measured
    drag in boxes of other sides equals 6 pi mu a U K(2a/L) within 2% (the issue's bound; it
    covers the weak dependence of a on L). L = 64 and 96 need 1e5-1e6 steps and are not run here."""
    a = 6.0
    m = measure(a_g_for(a, 0.1), L, nu=0.1)
    K = lambda r: float(analytic.sangani_acrivos_K(2 * r / L))
    assert abs(m["a"] * K(m["a"]) / (a * K(a)) - 1) < 0.02
