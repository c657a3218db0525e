"""Statistics of a time series over an averaging window: the standard error of its mean, its
integrated autocorrelation time, and the trend that says whether it is still drifting.

The paper averages "starting at t = 100/gamma until (at least) 200/gamma" (Sec. IV A) and gives
no error bars and no test of stationarity; everything here is ours. Three tools:

- integrated_time: the integrated autocorrelation time tau_int = 1 + 2 sum_{t>=1} rho(t), in
  samples, with Sokal's automatic window (the sum runs to the smallest M with M >= c tau_int(M),
  c = 5; A. D. Sokal, "Monte Carlo methods in statistical mechanics", Cargese lectures 1996,
  Sec. 3). The variance of a mean over N correlated samples is var(x) tau_int / N, so
  n_eff = N / tau_int samples are independent. For an AR(1) series x_t = phi x_{t-1} + noise,
  rho(t) = phi^t and tau_int = (1 + phi) / (1 - phi), which the tests check.
- mean_stats: the mean and its standard error from block means, the blocks at least 2 tau_int
  long (so that neighbouring block means are nearly independent), with tau_int and n_eff.
- trend: the least-squares slope over the window and its standard error, the residuals'
  variance inflated by their own tau_int (correlated residuals make the plain formula
  over-confident by that factor); the drift is the trend's change over the window.

A series is called drifting when its drift is both beyond its limit and beyond `sigmas` standard
errors: a monotonic spin-up fails (its trend is large and significant), a stationary bursty
series passes (its trend is within its noise), and a short noisy window is caught by n_eff.
"""
from __future__ import annotations

import math

import numpy as np

SOKAL_C = 5.0  # Sokal's window constant: bias exp(-c) against statistical error sqrt(2 (2M + 1) / N)


def autocorrelation(x: np.ndarray) -> np.ndarray:
    """Normalized autocorrelation rho(t), t = 0..N-1, of a series (its mean removed), by FFT;
    zeros beyond rho(0) = 1 for a constant series."""
    x = np.asarray(x, dtype=float)
    n = x.size
    d = x - x.mean()
    f = np.fft.rfft(d, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n]
    if not acf[0] > 0:
        out = np.zeros(n)
        out[0] = 1.0
        return out
    return acf / acf[0]


def integrated_time(x: np.ndarray, c: float = SOKAL_C) -> float:
    """tau_int in samples (module docstring), at least 1 (an anti-correlated series is not
    credited with more independent samples than it has); NaN for fewer than 4 finite values."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if x.size < 4:
        return math.nan
    rho = autocorrelation(x)
    taus = 2.0 * np.cumsum(rho) - 1.0
    m = np.arange(taus.size) < c * taus
    window = int(np.argmin(m)) if not m.all() else taus.size - 1
    return max(float(taus[window]), 1.0)


def mean_stats(x: np.ndarray) -> dict:
    """mean, stderr (of the mean, from block means of at least 2 tau_int samples each; NaN with
    fewer than 2 blocks), tau (tau_int in samples), n_eff (N / tau_int), blocks (their number)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    out = {"mean": float(x.mean()) if x.size else math.nan, "stderr": math.nan, "tau": math.nan,
           "n_eff": math.nan, "blocks": 0}
    if x.size < 4:
        return out
    if np.ptp(x) == 0.0:  # a constant series: its mean is exact
        return {**out, "stderr": 0.0, "tau": 1.0, "n_eff": float(x.size), "blocks": int(x.size)}
    tau = integrated_time(x)
    length = max(1, int(math.ceil(2.0 * tau)))
    nb = x.size // length
    out.update(tau=tau, n_eff=x.size / tau, blocks=nb)
    if nb >= 2:
        means = x[: nb * length].reshape(nb, length).mean(axis=1)
        out["stderr"] = float(means.std(ddof=1) / math.sqrt(nb))
    return out


def trend(t: np.ndarray, x: np.ndarray) -> dict:
    """Least-squares slope of x(t) and its standard error (module docstring), and change =
    slope (t_end - t_start) with change_stderr; NaN with fewer than 4 finite samples."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    ok = np.isfinite(t) & np.isfinite(x)
    t, x = t[ok], x[ok]
    nan = {"slope": math.nan, "slope_stderr": math.nan, "change": math.nan, "change_stderr": math.nan}
    if t.size < 4 or np.ptp(t) == 0.0:
        return nan
    tc = t - t.mean()
    sxx = float((tc * tc).sum())
    slope = float((tc * (x - x.mean())).sum() / sxx)
    resid = x - x.mean() - slope * tc
    var = float((resid * resid).sum() / (t.size - 2))
    tau = integrated_time(resid) if var > 0 else 1.0
    se = math.sqrt(var * tau / sxx)
    span = float(t[-1] - t[0])
    return {"slope": slope, "slope_stderr": se, "change": slope * span, "change_stderr": se * span}


def drift(t: np.ndarray, x: np.ndarray, scale: float | None = None) -> tuple[float, float]:
    """(drift, its standard error): the trend's change over the window, per `scale` (default
    the window mean's magnitude; None returns the change itself when scale is 0 or the mean is
    0 and the series constant)."""
    tr = trend(t, x)
    if scale is None:
        return tr["change"], tr["change_stderr"]
    if not scale > 0:
        return (0.0, 0.0) if tr["change"] == 0 and tr["change_stderr"] == 0 else (math.nan, math.nan)
    return tr["change"] / scale, tr["change_stderr"] / scale


def drifting(value: float, stderr: float, limit: float, sigmas: float) -> bool:
    """True when a drift is beyond its limit and beyond `sigmas` standard errors (module
    docstring); a NaN drift counts as drifting (nothing says it is not)."""
    if not math.isfinite(value):
        return True
    return abs(value) > limit and not (math.isfinite(stderr) and abs(value) <= sigmas * stderr)
