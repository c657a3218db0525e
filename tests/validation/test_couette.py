"""Plane Couette flow (scene config/scenes/couette.yaml) against the exact solution."""
import numpy as np

from solver import analytic
from tests.conftest import run_shipped

U, NU = 0.02, 0.1


def test_steady_profile_is_exact():
    """Moving-wall halfway bounce-back reproduces the linear profile exactly for any tau (the
    profile lies in the space the scheme represents without truncation error), so after the
    transient (here exp(-pi^2 nu t / H^2) ~ 1e-16) only round-off remains: 1e-12 of U."""
    H = 16
    for nu in (NU, 0.4):
        ds = run_shipped("couette", f"domain.nz={H}", "run.steps=10000", "output.interval=10000",
                         f"fluid.nu={nu}")
        err = np.abs(ds.ux_mean[-1].values - analytic.couette_steady(ds.z.values, H, U)).max()
        assert err < 1e-12 * U, (nu, err)


def _startup_errors(H):
    T = H * H / NU  # viscous time
    ds = run_shipped("couette", f"domain.nz={H}", f"run.steps={int(0.1 * T)}",
                     f"output.interval={int(0.025 * T)}")
    errs = []
    for i in range(1, ds.time.size):
        exact = analytic.couette_startup(ds.z.values, int(ds.time[i]), H, U, NU)
        errs.append(np.abs(ds.ux_mean[i].values - exact).max() / U)
    return np.array(errs)


def test_startup_matches_fourier_series_at_second_order():
    """At the same dimensionless times t nu/H^2 = 0.025 ... 0.1 the start-up error falls by 4
    when H doubles (second order; measured ratio 3.9-4.0); at H = 32 it is below 0.1% of U
    (measured 0.02-0.09%). The error is the lattice's O(dx^2) diffusion of the impulsive start."""
    e16, e32 = _startup_errors(16), _startup_errors(32)
    assert np.all(e32 < 1e-3), e32
    ratio = e16 / e32
    assert np.all((ratio > 3.5) & (ratio < 4.5)), ratio
