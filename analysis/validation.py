"""Measures of the fluid validation scenes, from their datasets."""
from __future__ import annotations

import numpy as np
import xarray as xr


def decay_rate(ds: xr.Dataset) -> float:
    """Velocity decay rate from the kinetic-energy series, assuming E ~ exp(-2 r t):
    least-squares slope of ln E against t, halved."""
    t = np.asarray(ds["time"], dtype=float)
    e = np.asarray(ds["kinetic_energy"], dtype=float)
    return float(-0.5 * np.polyfit(t, np.log(e), 1)[0])


def profile_errors(ds: xr.Dataset, exact: np.ndarray, scale: float) -> np.ndarray:
    """max_z |<u_x>(z, t) - exact(z, t)| / scale for each sample time; exact has shape (time, z)."""
    return np.abs(ds["ux_mean"].values - exact).max(axis=1) / scale


def convergence_order(h: np.ndarray, err: np.ndarray) -> float:
    """Slope of log(err) against log(h): the observed order of accuracy."""
    return float(np.polyfit(np.log(h), np.log(np.abs(err)), 1)[0])
