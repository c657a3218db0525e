"""Immersed boundary: kernel moments, surface points, momentum bookkeeping, no-slip residual,
and the Sangani & Acrivos series (the calibration itself: tests/unit/calibration)."""
import math

import numpy as np
import pytest

from solver import analytic
from solver.config.settings import Forcing
from solver.fluid import Fluid
from solver.ibm import SphereBoundary, delta1, surface_points



@pytest.mark.parametrize("kind,sum_sq", [(0, 0.5), (1, 3 / 8)])
def test_delta_kernel_moments(kind, sum_sq):
    """Discrete moments that define the kernels (Roma et al. 1999; Peskin 2002): for every shift,
    sum_i d(r - i) = 1, sum_i (r - i) d(r - i) = 0, and sum_i d^2 = 1/2 (3-point) or 3/8 (4-point)."""
    for r in np.linspace(0, 1, 37):
        i = np.arange(-4, 6)
        d = np.array([delta1(r - k, kind) for k in i])
        assert d.sum() == pytest.approx(1, abs=1e-14)
        assert ((r - i) * d).sum() == pytest.approx(0, abs=1e-14)
        assert (d**2).sum() == pytest.approx(sum_sq, abs=1e-14)


def test_surface_points_are_near_uniform_at_0p7():
    nrm, dV = surface_points(6.0, 0.7)
    assert len(nrm) == round(4 * math.pi * 36 / 0.49)
    X = 6.0 * nrm
    d = np.sqrt(((X[:, None] - X[None]) ** 2).sum(-1)) + 1e9 * np.eye(len(X))
    nn = d.min(axis=1)
    assert 0.6 < nn.mean() < 0.8 and nn.min() > 0.45
    assert dV * len(nrm) == pytest.approx(4 * math.pi * 36)


def _moving_sphere(iterations, scaling="none"):
    L = 20
    fl = Fluid((L, L, L), 0.1, z_periodic=True, force_field=True)
    ib = SphereBoundary(4.0, Forcing.from_section({"iterations": iterations, "scaling": scaling}))
    x = np.array([[10.2, 9.7, 10.4]])
    v = np.array([[0.01, -0.004, 0.002]])
    w = np.array([[0.0, 0.0015, -0.001]])
    return fl, ib, x, v, w


def _momentum(fl):
    rho, u = fl.macroscopic()
    return (rho * u).sum(axis=(1, 2, 3)) - 0.5 * fl.field.sum(axis=(1, 2, 3))


@pytest.mark.parametrize("iterations, scaling", [(3, "none"), (1, "row_sum")])
def test_momentum_bookkeeping(iterations, scaling):
    """What the sphere gains is what the fluid loses: over a stream-collide with the spread
    force, the fluid momentum changes by exactly sum(field) (Guo forcing; periodic box), and the
    force on the sphere is -sum(field), whatever the corrections were scaled by. Round-off: 1e-15
    relative to the force."""
    fl, ib, x, v, w = _moving_sphere(iterations, scaling)
    for _ in range(5):
        F, T, _ = ib.force(fl, x, v, w)
        fl.step()
    F, T, _ = ib.force(fl, x, v, w)
    p0 = _momentum(fl)
    fl.step()
    fl.field[:] = 0.0
    p1 = _momentum(fl)
    assert np.allclose(p1 - p0, -F[0], rtol=1e-9, atol=1e-15 * np.abs(F).max() * 1e3)


@pytest.mark.parametrize("iterations, scaling", [(5, "none"), (2, "row_sum")])
def test_no_slip_residual_below_one_percent(iterations, scaling):
    """After the forcing iterations the interpolated velocity at the surface points differs
    from the surface velocity (translation + rotation) by < 1% of the sphere's velocity scale
    |u_p| + a |w_p|, for a sphere moving through the lattice at 0.01 (measured after 50 steps:
    0.65% with 5 plain passes, 0.60% with 2 row-sum-scaled passes; 3 plain passes and 1 scaled
    pass, the paper profile's, give 0.98% and 0.96%, 1 plain pass 3.4%)."""
    fl, ib, x, v, w = _moving_sphere(iterations, scaling)
    scale = np.linalg.norm(v) + 4.0 * np.linalg.norm(w)
    for _ in range(50):
        _, _, res = ib.force(fl, x, v, w)
        fl.step()
    assert res < 0.01 * scale


def test_sangani_acrivos_series_against_hasimoto_and_reference_values():
    """The full series of Eq. (60) agrees with the dilute (Hasimoto-type) form to < 1e-4 up to
    chi = 0.5, and reproduces the tabulated values at a = 6 (validation reference)."""
    for chi in np.linspace(0.05, 0.5, 10):
        c = math.pi / 6 * chi**3
        assert analytic.sangani_acrivos_K(chi) == pytest.approx(analytic.hasimoto_K(c), rel=1e-4)
    for L, K in ((24, 2.8420), (32, 2.0215), (48, 1.5304), (64, 1.3561), (96, 1.2141)):
        assert analytic.sangani_acrivos_K(12 / L) == pytest.approx(K, abs=1e-4)


def test_spreading_is_bit_identical_whatever_the_threads():
    """The z-chunks are dealt round-robin to the threads (the bed fills the lower planes only),
    but each chunk sums its points in the same order whoever runs it: the spread field is the same
    bit for bit for any thread count, and equals a plain serial spread to round-off."""
    import numba

    from solver.backends.cpu import ibm as K

    rng = np.random.default_rng(3)
    nz, ny, nx, m = 40, 12, 14, 3
    X = rng.uniform([0, 0, 2.0], [nx, ny, 16.0], size=(500, 3))  # lower planes only, like a bed
    F = rng.normal(size=(500, 3))
    i0 = np.empty((500, 3), dtype=np.int64)
    wts = np.empty((500, 3, m))
    K.support_weights(X, 0, i0, wts)
    order = np.empty(500, dtype=np.int64)
    starts = np.empty(nz + m, dtype=np.int64)
    K.bucket_by_plane(i0, m, nz, False, order, starts)
    fields = []
    for threads, nt in ((1, 1), (numba.config.NUMBA_NUM_THREADS, numba.config.NUMBA_NUM_THREADS), (1, 3)):
        numba.set_num_threads(threads)
        f = np.zeros((3, nz, ny, nx))
        K.spread(F, 0.7, i0, wts, False, order, starts, f, nt)
        fields.append(f)
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    assert all(np.array_equal(fields[0], f) for f in fields[1:])
    ref = np.zeros((3, nz, ny, nx))
    for L in range(500):
        for a in range(m):
            for b in range(m):
                for c in range(m):
                    d = wts[L, 2, a] * wts[L, 1, b] * wts[L, 0, c] * 0.7
                    ref[:, i0[L, 2] + a, (i0[L, 1] + b) % ny, (i0[L, 0] + c) % nx] += d * F[L]
    assert np.allclose(fields[0], ref, rtol=0, atol=1e-13)


def _pair_in_flow(scaling, uniform_scale=None, steps=300):
    """Two fixed spheres (a_g = 4) 0.1 apart across y in a periodic box driven along x;
    returns the boundary and the no-slip residual over the box-mean velocity every 100 steps."""
    L = 24
    fl = Fluid((L, L, L), 0.1, z_periodic=True, force_field=True, body_force=(2e-6, 0.0, 0.0))
    ib = SphereBoundary(4.0, Forcing.from_section({"iterations": 1, "scaling": scaling}))
    x = np.array([[12.0, 7.85, 12.3], [12.0, 7.85 + 8.1, 12.3]])
    zero = np.zeros_like(x)
    out = []
    for s in range(steps):
        _, _, r = ib.force(fl, x, zero, zero)
        if uniform_scale is not None:
            ib.step.scale[:] = uniform_scale  # plain forcing keeps the scale it is given (the step's own)
        fl.step()
        if s % 100 == 99:
            out.append(r / fl.macroscopic()[1][0].mean())
    return ib, np.array(out)


def test_row_sum_scaling_accounts_for_a_neighbour_and_stays_stable_at_contact():
    """The row-sum scaling divides each point's correction by (M 1)_L, the sum over all points
    of what spreading then interpolating couples to it (module docstring of solver/ibm.py). Two
    spheres 0.1 apart share support nodes at their contact, so the row sums there are larger
    and the scale smaller than on the far sides (an isolated sphere's points: ~1.8, their row
    sums ~0.55). A uniform scale of that size over-corrects the shared nodes, and across steps
    the error there grows without bound (measured: residual/U 3 after 100 steps, 1e3-1e5 after);
    the row-sum scale converges, and to a residual 4x smaller than plain forcing's (measured
    residual/U after 300 steps: 1.25% against 4.9%)."""
    ib, scaled = _pair_in_flow("row_sum")
    n = len(ib.normals)
    s0, ny = ib.step.by_point(ib.step.scale)[:n], ib.normals[:, 1]  # the step keeps its points by slot
    facing, away = s0[ny > 0.95], s0[ny < -0.95]
    assert facing.mean() < 0.8 * away.mean()
    assert 1.6 < away.mean() < 2.0
    _, plain = _pair_in_flow("none")
    _, uniform = _pair_in_flow("none", uniform_scale=away.mean(), steps=200)
    assert np.all(np.abs(scaled) < 0.02) and abs(scaled[-1] - scaled[-2]) < 0.05 * scaled[-1]
    assert scaled[-1] < 0.5 * plain[-1]
    assert not np.all(np.abs(uniform) < 1.0)
