"""Force-driven plane Poiseuille flow (config/scenes/poiseuille.yaml) against the exact parabola."""
import math

import numpy as np
import pytest

from solver import analytic
from tests.conftest import run_shipped

G, H = 1e-6, 16


def _steady(collision, nu, dtype="float64"):
    steps = int(40 * H * H / nu / math.pi**2)  # slowest mode decayed to exp(-40)
    ds = run_shipped("poiseuille", f"domain.nz={H}", f"run.steps={steps}", f"output.interval={steps}",
                     f"fluid.collision={collision}", f"fluid.nu={nu}", f"fluid.dtype={dtype}")
    exact = analytic.poiseuille(ds.z.values, H, G, nu)
    return ds, ds.ux_mean[-1].values - exact, exact.max()


@pytest.mark.parametrize("nu", [0.02, 0.1, 0.5])
def test_trt_magic_3_16_is_exact(nu):
    """With Lambda = 3/16 the parabola is an exact steady solution of TRT with halfway
    bounce-back and Guo forcing, for every tau: error at round-off, 1e-12 of u_max (measured
    1e-14)."""
    _, err, umax = _steady("trt", nu)
    assert np.abs(err).max() < 1e-12 * umax


@pytest.mark.parametrize("nu", [0.1, 0.3, 0.6])
def test_bgk_error_follows_the_16_lambda_law(nu):
    """BGK: the error is uniform across the channel and equals (g/2nu)(16 Lambda - 3)/12 with
    Lambda = (tau - 1/2)^2 (exact law, so 1e-9 relative; measured 1e-12)."""
    ds, err, _ = _steady("bgk", nu)
    pred = analytic.poiseuille_slip_error(G, nu, ds.attrs["magic"])
    assert abs(pred) > 1e-8
    assert np.abs(err - pred).max() < 1e-9 * abs(pred) + 1e-18


def test_float32_storage_keeps_the_profile():
    """float32 storage of the deviations h = f - w: round-off of 1e-7 per value, relative to the
    non-equilibrium part; the steady profile stays within 1e-4 of u_max."""
    _, err, umax = _steady("trt", 0.1, "float32")
    assert np.abs(err).max() < 1e-4 * umax
