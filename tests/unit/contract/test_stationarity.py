"""solver/contract/stationarity.py against series whose statistics are known analytically: an
AR(1) process x_t = phi x_{t-1} + e_t has rho(t) = phi^t, tau_int = (1 + phi) / (1 - phi) and
var(mean of N) -> var(x) tau_int / N; the spread of its means and trends over many independent
realizations is what the one-series estimates must reproduce."""
import math

import numpy as np
import pytest

from solver.contract import stationarity as st


def ar1(phi, n, rng, reps=1):
    """`reps` independent AR(1) series of n samples, unit innovation, started stationary."""
    x = np.empty((reps, n))
    x[:, 0] = rng.standard_normal(reps) / math.sqrt(1 - phi * phi)
    e = rng.standard_normal((reps, n))
    for i in range(1, n):
        x[:, i] = phi * x[:, i - 1] + e[:, i]
    return x


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.8, 0.95])
def test_integrated_time_of_ar1(phi):
    """Sokal's estimate on 4e4 samples: statistical error sqrt(2 (2M + 1) / N) with M ~ 5 tau
    (0.05 at tau = 9, 0.11 at tau = 39), bias exp(-5 / ...) negligible: within 25%."""
    rng = np.random.default_rng(7)
    x = ar1(phi, 40_000, rng)[0]
    exact = (1 + phi) / (1 - phi)
    assert st.integrated_time(x) == pytest.approx(exact, rel=0.25)


def test_autocorrelation_of_ar1_and_of_a_constant():
    rng = np.random.default_rng(3)
    rho = st.autocorrelation(ar1(0.7, 50_000, rng)[0])
    assert rho[0] == 1.0
    assert rho[1:4] == pytest.approx([0.7, 0.49, 0.343], abs=0.02)  # sampling error ~ 1/sqrt(N) x a few
    c = st.autocorrelation(np.ones(10))
    assert c[0] == 1.0 and not c[1:].any()


def test_standard_error_matches_the_spread_of_means_over_realizations():
    """400 AR(1) series (phi 0.9, tau_int 19) of 4000 samples: the rms of their means is the true
    standard error; the mean of the block estimates (blocks of 2 tau, ~100 of them) must equal it
    within 15%: neighbouring blocks of 2 tau stay slightly correlated, which biases the estimate
    low by a few % (measured 0.93), and the rms over 400 realizations has a 3.5% sampling error."""
    rng = np.random.default_rng(11)
    xs = ar1(0.9, 4000, rng, reps=400)
    true = float(np.sqrt((xs.mean(axis=1) ** 2).mean()))
    assert true == pytest.approx(math.sqrt(19 / 4000 / (1 - 0.81)), rel=0.1)  # var(x) tau / N
    stats = [st.mean_stats(x) for x in xs]
    est = float(np.mean([s["stderr"] for s in stats]))
    assert est == pytest.approx(true, rel=0.15)
    assert np.mean([s["n_eff"] for s in stats]) == pytest.approx(4000 / 19, rel=0.2)
    # the blocks are at least twice tau_int long
    assert all(4000 // s["blocks"] >= 2 * s["tau"] for s in stats)


def test_trend_standard_error_matches_the_spread_of_slopes():
    """The slope's standard error with the residuals' tau_int: over 400 AR(1) series (phi 0.8)
    the rms slope (true slope 0) equals the mean estimated error within 15% (measured 0.95; the
    rms over 400 has a 3.5% sampling error); the plain formula (tau = 1) would be 3x too small."""
    rng = np.random.default_rng(5)
    t = np.arange(2000.0)
    xs = ar1(0.8, 2000, rng, reps=400)
    trends = [st.trend(t, x) for x in xs]
    rms = float(np.sqrt(np.mean([tr["slope"] ** 2 for tr in trends])))
    est = float(np.mean([tr["slope_stderr"] for tr in trends]))
    assert est == pytest.approx(rms, rel=0.15)
    tr = st.trend(t, 3.0 + 2e-3 * t)  # an exact line: its slope, no error
    assert tr["slope"] == pytest.approx(2e-3) and tr["change"] == pytest.approx(2e-3 * 1999)
    assert tr["slope_stderr"] == pytest.approx(0.0, abs=1e-12)


def test_edge_cases_and_the_drifting_rule():
    assert math.isnan(st.integrated_time(np.array([1.0, np.nan, 2.0])))
    c = st.mean_stats(np.zeros(50))  # an immobile bed's zero flux: its mean is exact
    assert c["mean"] == 0.0 and c["stderr"] == 0.0 and c["n_eff"] == 50
    assert math.isnan(st.mean_stats(np.arange(3.0))["stderr"])
    assert st.drift(np.arange(10.0), np.zeros(10), 0.0) == (0.0, 0.0)
    assert all(math.isnan(v) for v in st.drift(np.arange(10.0), np.arange(10.0), 0.0))
    # beyond the limit and beyond 2 sigma: drifting; beyond the limit within 2 sigma: not; NaN: drifting
    assert st.drifting(0.6, 0.1, 0.5, 2.0) and not st.drifting(0.6, 0.4, 0.5, 2.0)
    assert not st.drifting(0.4, 0.01, 0.5, 2.0) and st.drifting(math.nan, 0.1, 0.5, 2.0)
