"""Sphere kinds and the Newton-Euler update (solver/particles/spheres.py)."""
import numpy as np
import pytest

from solver.particles.spheres import Spheres
from tests.conftest import run_shipped


def test_virtual_mass_scheme_is_consistent_for_a_steady_force():
    """Under a constant force the virtual-mass update (m_e + m_s) du(t+1) = F + m_s du(t)
    tends to the true acceleration F / m_e (geometrically, ratio m_s / (m_e + m_s)), and the
    velocity lags the exact n F / m_e by the sum of that series, (m_s / m_e) F / m_e: what
    the scheme trades for stability, a delay of m_s / m_e steps."""
    sp = Spheres(4.0, [[5.0, 5.0, 5.0]], density_ratio=4.0, gravity=(0.0, 0.0, -1e-5))
    sp.set_virtual_inertia(2.0 * sp.m_eff, 3.0 * sp.i_eff)
    F = np.array([[2e-3, 0.0, 0.0]])
    T = np.array([[0.0, 1e-2, 0.0]])
    n = 400
    for _ in range(n):
        sp.accelerate(F, T)
    acc = F[0, 0] / sp.m_eff
    assert sp.v[0, 0] - sp._v_last[0, 0] == pytest.approx(acc, rel=1e-12)
    assert n * acc - sp.v[0, 0] == pytest.approx(2.0 * acc, rel=1e-9)
    assert sp.v[0, 2] == pytest.approx(-1e-5 * (n - 2.0), rel=1e-12)  # gravity: the same delay
    assert sp.w[0, 1] - sp._w_last[0, 1] == pytest.approx(T[0, 1] / sp.i_eff, rel=1e-12)


def test_fixed_spheres_never_move_and_prescribed_ones_move_with_their_velocity():
    sp = Spheres(2.0, [[1.0, 1.0, 3.0], [5.0, 5.0, 5.0], [9.0, 1.0, 4.0]],
                 v=[[0.1, 0, 0], [0.3, -0.2, 0.0], [0, 0, 0]], kind=["fixed", "prescribed", "free"],
                 box=(10, 10, 10))
    assert np.all(sp.v[0] == 0)  # a fixed sphere's velocity is zero whatever the input said
    F = np.ones((3, 3))
    for _ in range(10):
        sp.accelerate(F, F)
        sp.move()
    assert np.all(sp.x[0] == [1.0, 1.0, 3.0])
    assert np.allclose(sp.x[1], [(5.0 + 3.0) % 10, (5.0 - 2.0) % 10, 5.0])
    assert np.all(sp.v[1] == [0.3, -0.2, 0.0])
    assert sp.x[2, 0] < 10 and sp.v[2, 0] > 0  # free: accelerated, and wrapped into the box


def test_prescribed_sphere_in_a_scene_keeps_no_slip():
    """A prescribed, translating and rotating sphere: its centre follows x0 + u t exactly and
    the no-slip residual stays below 1% of |u_p| + a |w_p| (after the start)."""
    sets = ["particles.spheres.0.kind=prescribed", "particles.spheres.0.velocity=[0.01, 0.0, -0.005]",
            "particles.spheres.0.angular_velocity=[0.0, 0.002, 0.0]", "run.steps=200",
            "particles.gravity=[0, 0, 0]", "particles.balance_weight=false"]
    ds = run_shipped("sphere_settling", *sets)
    x = ds.position.values[:, 0]
    t = ds.time.values
    assert np.allclose(x[:, 0], (12.3 + 0.01 * t) % 24, atol=1e-12)
    assert np.allclose(x[:, 2], (12.1 - 0.005 * t) % 24, atol=1e-12)
    scale = np.hypot(0.01, 0.005) + 4.0 * 0.002
    assert np.nanmax(ds.no_slip_residual.values[1:]) < 0.01 * scale
