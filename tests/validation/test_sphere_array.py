"""Drag on a simple cubic array of fixed spheres after calibration (Sangani & Acrivos 1982).

With a_g from the committed table for a = 6 (calibrated in a box of side 24 = 4a), the drag in
boxes of other sides must equal 6 pi mu a U K(2a/L) within 2% (the issue's bound: it covers
the weak dependence of a on the box). Large boxes use the quasi-steady measurement of
solver/calibration.py (start at the expected mean velocity, wait 8 viscous times of the box,
compare the IBM force with the box-mean velocity) at Re_p = 0.01, so that every box is in
creeping flow. Measured a: 6.0006 (L = 24), 5.994 (48), 5.992 (64), 5.991 (96; 18675 steps, 6 min)."""
import pytest

from solver import analytic
from solver.calibration import a_g_for, measure_quasi_steady


def _drag_ratio(L):
    a = 6.0
    m = measure_quasi_steady(a_g_for(a, 0.1), L, a)
    K = lambda r: float(analytic.sangani_acrivos_K(2 * r / L))  # noqa: E731
    return m["a"] * K(m["a"]) / (a * K(a))


@pytest.mark.parametrize("L", [24, 32])
def test_calibrated_drag_in_small_boxes(L):
    assert abs(_drag_ratio(L) - 1) < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("L", [48, 64, 96])
def test_calibrated_drag_matches_sangani_acrivos_within_2_percent(L):
    assert abs(_drag_ratio(L) - 1) < 0.02
