"""The onset of bed mobility in a Shields sweep: the critical Shields number's interval.

The paper: "If we would want to identify a critical Shields number in the data set displayed in
Figure 14, it would be between the second and third data point, i.e., 0.10 < theta_c < 0.15.
Between theta = 0.10 and theta = 0.15 a fairly clear transition takes place from a virtually
immobile bed to a bed with a somewhat significant solids flux. More interestingly, the transition
takes place in the same theta-interval irrespective of the Reynolds number and the density
ratio" (Sec. IV C). It names no threshold; ours (config/analysis.yaml, `onset`) is a solids flux
phi'/(gamma0 a^2) above which a bed counts as mobile, and each run's mean flux carries the
standard error of its block means, so that the interval comes with the points that are surely on
either side of the threshold and with the sweep's noise floor.
"""
from __future__ import annotations

import math

import numpy as np
import xarray as xr

from solver.contract import measures

from . import bedrun


def flux_with_error(ds: xr.Dataset, gamma0: float) -> tuple[float, float]:
    """The run's mean solids flux over its averaging window (bedrun.solids_flow_rate) and the
    standard error of that mean the run's stationarity statistics hold (blocks of at least twice
    the flux's integrated autocorrelation time: solver/contract/stationarity.py)."""
    return bedrun.solids_flow_rate(ds, gamma0), measures.stationarity(ds)["flux_stderr"]


def critical_interval(points, threshold: float, sigmas: float) -> dict:
    """The Shields interval in which a sweep becomes mobile.

    points: (theta, flux, standard error) of each run of the sweep. The onset point is the lowest
    theta from which on every run's flux exceeds the threshold; the interval is (the theta
    before it, its theta). `low_sure` / `high_sure` widen it to the nearest runs that are surely
    immobile (flux + sigmas * error below the threshold) and surely mobile (flux - sigmas * error
    above it). `noise_floor` is the largest sigmas * error among the runs below the onset: a
    threshold below it would be decided by noise (then `resolved` is False). None marks an end
    that the sweep does not reach (mobile from its first run on, or never)."""
    pts = sorted((float(t), float(f), float(e)) for t, f, e in points if math.isfinite(f) and math.isfinite(t))
    out = {"low": None, "high": None, "low_sure": None, "high_sure": None, "noise_floor": math.nan,
           "resolved": False, "n": len(pts)}
    if len(pts) < 2:
        return out
    mobile = [f > threshold for _, f, _ in pts]
    j = next((i for i in range(len(pts)) if all(mobile[i:])), None)
    err = [e if math.isfinite(e) else math.inf for _, _, e in pts]
    below = range(j) if j is not None else range(len(pts))
    out["noise_floor"] = max((sigmas * err[i] for i in below), default=math.nan)
    out["resolved"] = bool(out["noise_floor"] < threshold) if below else True
    if j is None:
        out["low"] = pts[-1][0]
        return out
    out["high"] = pts[j][0]
    out["low"] = pts[j - 1][0] if j > 0 else None
    sure_mob = [i for i in range(j, len(pts)) if pts[i][1] - sigmas * err[i] > threshold]
    sure_imm = [i for i in range(j) if pts[i][1] + sigmas * err[i] < threshold]
    out["high_sure"] = pts[sure_mob[0]][0] if sure_mob else None
    out["low_sure"] = pts[sure_imm[-1]][0] if sure_imm else None
    return out


def largest_jump(points, floor: float = 1e-6) -> tuple | None:
    """(theta before, theta after, factor) of the largest rise of the flux between neighbouring
    runs of a sweep, read on log flux (fluxes below `floor` count as it): a reading of the onset
    that needs no threshold (ours). None with fewer than two runs."""
    pts = sorted((float(t), max(float(f), floor)) for t, f, *_ in points if math.isfinite(f) and math.isfinite(t))
    if len(pts) < 2:
        return None
    i = max(range(len(pts) - 1), key=lambda k: math.log(pts[k + 1][1] / pts[k][1]))
    return pts[i][0], pts[i + 1][0], pts[i + 1][1] / pts[i][1]
