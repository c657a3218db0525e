"""Decaying Taylor-Green vortex (config/scenes/taylor_green.yaml): u ~ exp(-2 nu k^2 t)."""
import math

import pytest

from analysis.validation import decay_rate
from solver import analytic
from tests.conftest import run_shipped


def decay_rate_error(L, nu):
    k = 2 * math.pi / L
    steps = int(round(1 / analytic.taylor_green_rate(nu, k)))  # one e-folding of the velocity
    ds = run_shipped("taylor_green", f"domain.nx={L}", f"domain.nz={L}", f"fluid.nu={nu}",
                     f"run.steps={steps}", f"output.interval={max(1, steps // 20)}",
                     f"initial.amplitude={0.32 / L}", "output.fields=false")
    return decay_rate(ds) / analytic.taylor_green_rate(nu, k) - 1


@pytest.mark.parametrize("nu", [0.01, 0.05, 1 / 6])  # tau = 0.53, 0.65, 1.0
def test_decay_rate_within_half_percent_and_second_order(nu):
    """Measured: 0.26-0.40% at L = 32, 0.07-0.10% at L = 64, ratio 3.9-4.0; the 0.5% bound is the
    issue's requirement, the ratio window 3.5-4.5 brackets second order (4)."""
    e32, e64 = decay_rate_error(32, nu), decay_rate_error(64, nu)
    assert abs(e32) < 5e-3
    assert 3.5 < e32 / e64 < 4.5
