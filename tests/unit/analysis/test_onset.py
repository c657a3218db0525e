"""analysis/onset.py: the onset of mobility in a sweep, on sweeps whose answer is known."""
import math

import numpy as np
import pytest

from analysis import onset

T = 3.3e-3  # threshold


def test_interval_is_between_the_last_immobile_and_the_first_mobile_run():
    """A bed immobile up to 0.10 (creep at 1e-5) and mobile from 0.15 on: (0.10, 0.15), each
    end surely on its side when the errors are small; the noise floor is the largest 2 sigma of
    the immobile runs."""
    pts = [(0.05, 1e-5, 1e-6), (0.10, 2e-5, 3e-6), (0.15, 8e-3, 1e-3), (0.20, 3e-2, 2e-3)]
    r = onset.critical_interval(pts, T, 2.0)
    assert (r["low"], r["high"]) == (0.10, 0.15) and (r["low_sure"], r["high_sure"]) == (0.10, 0.15)
    assert r["noise_floor"] == pytest.approx(6e-6) and r["resolved"]


def test_noise_widens_the_interval_and_creep_above_the_threshold_is_not_onset():
    """A run just above the threshold with a large error is the onset point but not surely
    mobile: the sure interval reaches to the next run. A single noisy run above the threshold
    below a run beneath it is not the onset (mobile must hold from there on)."""
    pts = [(0.05, 1e-5, 1e-6), (0.10, 4e-3, 2e-3), (0.15, 2e-3, 1e-3), (0.20, 4e-3, 1e-3), (0.3, 2e-2, 1e-3)]
    r = onset.critical_interval(pts, T, 2.0)
    assert (r["low"], r["high"]) == (0.15, 0.20)  # 0.10 is above T, but 0.15 is below it again
    # 0.10 and 0.15 are within 2 sigma of T from below, 0.20 from above: the sure interval widens
    assert r["low_sure"] == 0.05 and r["high_sure"] == 0.3
    assert r["noise_floor"] == pytest.approx(4e-3) and not r["resolved"]


def test_sweeps_that_never_or_always_move():
    never = onset.critical_interval([(0.05, 0.0, 0.0), (0.1, 1e-4, 1e-5), (0.2, 1e-3, 1e-4)], T, 2.0)
    assert never["low"] == 0.2 and never["high"] is None
    always = onset.critical_interval([(0.05, 1e-2, 1e-4), (0.1, 2e-2, 1e-4)], T, 2.0)
    assert always["low"] is None and always["high"] == 0.05


