"""Drag on a simple cubic array of fixed spheres after calibration (Sangani & Acrivos 1982).

With a_g from the committed table for a = 6 (calibrated in a box of side 24 = 4a), the drag in
boxes of other sides must equal 6 pi mu a U K(2a/L) within 2% (the issue's bound: it covers
the weak dependence of a on the box). Large boxes use the quasi-steady measurement of
solver/calibration/measure.py (start at the expected mean velocity, wait 8 viscous times of the box,
compare the IBM force with the box-mean velocity) at Re_p = 0.01, so that every box is in
creeping flow. Measured a: 6.0006 (L = 24), 5.994 (48), 5.992 (64), 5.991 (96; 18675 steps, 6 min)."""
import pytest

from solver import analytic
from solver.calibration.measure import measure_quasi_steady
from solver.calibration.table import a_g_for
from solver.cases import load_profiles
from solver.config.settings import Forcing
from solver.ladder import array_drag_errors, load_measure

PLAIN = Forcing.from_section()  # the scene schema's default forcing: three plain passes


def _paper_forcing():
    return Forcing.from_section(load_profiles()["paper"]["ibm"])


def _errors(a, forcing, boxes):
    """The ladder's measure (config/ladder.yaml: Re_p, run length) in arrays of these periods."""
    m = load_measure()
    return array_drag_errors(a, 0.1, "float64", forcing, boxes, m["re_p"], m["relax_times"])


def _drag_ratio(L, forcing=PLAIN):
    a = 6.0
    m = measure_quasi_steady(a_g_for(a, 0.1, "float64", forcing), L, a, 0.1, "float64", forcing, re_p=0.01,
                             relax_times=8.0)
    K = lambda r: float(analytic.sangani_acrivos_K(2 * r / L))  # noqa: E731
    return m["a"] * K(m["a"]) / (a * K(a))


@pytest.mark.parametrize("L", [24, 32])
def test_calibrated_drag_in_small_boxes(L):
    assert abs(_drag_ratio(L) - 1) < 0.02


def test_calibrated_drag_with_the_paper_profiles_forcing():
    """The same at L = 32 with the paper profile's forcing (one row-sum-scaled pass, its own
    calibration entry): the calibration made at L = 24 carries over to another box."""
    assert abs(_drag_ratio(32, _paper_forcing()) - 1) < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("L", [48, 64, 96])
def test_calibrated_drag_matches_sangani_acrivos_within_2_percent(L):
    assert abs(_drag_ratio(L) - 1) < 0.02


@pytest.mark.parametrize("forcing", [None, {"iterations": 3}], ids=["paper-profile", "3-plain-passes"])
def test_dense_array_drag_at_the_paper_rung(forcing):
    """The ladder's error measure (solver/ladder.py) at the paper's resolution (a = 6) with the
    paper profile's forcing (one row-sum-scaled pass) and with three plain passes: in an array of
    period 7a/3 (phi = 0.33, bed-like) the drag matches Sangani & Acrivos within the same 2% as the
    dilute arrays (measured -0.06% and -0.14%; the measure reproduces the calibration box within
    0.3%)."""
    (row,) = _errors(6.0, Forcing.from_section(forcing) if forcing else _paper_forcing(), [7 / 3])
    assert row["L"] == 14
    assert abs(row["drag_error"]) < 0.02


def test_dense_array_drag_error_of_the_coarse_rungs():
    """At a = 3 (smoke, quick) the calibration still holds in its own box (|error| < 0.5%: the
    measure's 0.3% plus margin), but at phi = 0.33 too few nodes lie between neighbouring surfaces
    and a single plain forcing pass leaks: the drag is low by 11.4% with 1 iteration, 4.4% with 2, 1.8%
    with 3 (measured). The test bounds what the book states for the coarse rungs (at most 15% low
    with 1 iteration, within 3% with 3) and that iterating reduces it, as it must: each pass removes
    part of the slip velocity the next stream-collide would leave."""
    one = _errors(3.0, Forcing.from_section({"iterations": 1}), [4.0, 7 / 3])
    three = _errors(3.0, Forcing.from_section({"iterations": 3}), [7 / 3])
    assert abs(one[0]["drag_error"]) < 0.005
    assert -0.15 < one[1]["drag_error"] < 0
    assert abs(three[0]["drag_error"]) < 0.03
    assert abs(three[0]["drag_error"]) < 0.5 * abs(one[1]["drag_error"])
    # one row-sum-scaled pass removes most of the leak: the correction of each point is sized
    # for the coupling of its support (measured -2.25%)
    (scaled,) = _errors(3.0, Forcing.from_section({"iterations": 1, "scaling": "row_sum"}), [7 / 3])
    assert abs(scaled["drag_error"]) < 0.03
