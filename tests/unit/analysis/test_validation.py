import numpy as np
import xarray as xr

from analysis.validation import convergence_order, decay_rate, profile_errors


def test_decay_rate_recovers_known_rate():
    t = np.arange(0, 500, 10.0)
    ds = xr.Dataset({"kinetic_energy": ("time", 3.0 * np.exp(-2 * 0.004 * t))}, coords={"time": t})
    assert abs(decay_rate(ds) - 0.004) < 1e-12


def test_convergence_order_of_a_power_law():
    h = np.array([1 / 16, 1 / 32, 1 / 64])
    assert abs(convergence_order(h, 5 * h**2) - 2) < 1e-12


def test_profile_errors():
    ds = xr.Dataset({"ux_mean": (("time", "z"), np.array([[0.0, 1.0], [2.0, 2.5]]))})
    assert np.allclose(profile_errors(ds, np.array([[0.0, 0.5], [2.0, 2.0]]), 0.5), [1.0, 1.0])
