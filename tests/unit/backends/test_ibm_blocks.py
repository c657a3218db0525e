"""The CPU's immersed boundary on per-sphere blocks (solver/backends/cpu/ibm_blocks.py) against the
point-by-point reference kernels it replaces, the 3-point kernel's one-root weights against the
kernel's definition, bit-reproducibility over thread counts, and the refusal of a non-finite
sphere.

Tolerance of the comparison with the reference: the two sum a node's spread force in another
order (sphere by sphere instead of point by point) and compute the weights by another formula of
the same kernel, so they differ by a few ulp of the largest term of a sum of 10-30 terms; measured
below 1e-15 of the largest force, field value and residual over three steps; 1e-13 leaves a
margin of 100 and still fails on any wrong node, weight or sphere (a missing contribution is
O(1e-2) of the field)."""
import math

import numba
import numpy as np
import pytest

from solver.backends.cpu.ibm_blocks import _moments_at, _spread3, _weights, _wrap3, block_size
from solver.backends.cpu.vector import WIDTH, interp_records, ustar_records0, ustar_records1
from solver.backends.kernels.tables import FCX, FCY, FCZ
from solver.config.settings import Forcing
from solver.fluid import Fluid
from solver.ibm import SphereBoundary, delta1
from solver.surface import surface_points

# three spheres: one whose support reaches the bottom wall, two across the periodic x and y faces
# (one of them near the top wall)
X = np.array([[5.3, 4.9, 3.2], [0.4, 9.8, 6.0], [11.7, 0.2, 8.6]])


def _run(blocks, section, z_periodic, steps=3, x=X, seed=0):
    rng = np.random.default_rng(seed)
    v = 0.004 * rng.standard_normal(x.shape)
    w = 0.001 * rng.standard_normal(x.shape)
    fl = Fluid((12, 10, 12), 0.1, wall_velocity_top=(0.02, 0.0), z_periodic=z_periodic, force_field=True)
    ib = SphereBoundary(2.6, Forcing.from_section(section), blocks=blocks)
    out = []
    for _ in range(steps):
        F, T, r = ib.force(fl, x, v, w)
        out.append((F, T, r, fl.field.copy()))
        fl.step()
    return out, ib


@pytest.mark.parametrize("z_periodic", [False, True], ids=["walls", "periodic"])
@pytest.mark.parametrize("section", [{"iterations": 2}, {"iterations": 1, "scaling": "row_sum"},
                                     {"iterations": 3, "scaling": "row_sum"}],
                         ids=["2-plain-passes", "row-sum", "3-row-sum-passes"])
def test_blocks_give_the_reference_kernels_forcing(section, z_periodic):
    ref, ib_ref = _run(False, section, z_periodic)
    new, ib_new = _run(True, section, z_periodic)
    assert ib_new.backend_step and not ib_ref.backend_step
    for (F0, T0, r0, f0), (F1, T1, r1, f1) in zip(ref, new):
        assert np.abs(F1 - F0).max() <= 1e-13 * np.abs(F0).max()
        assert np.abs(T1 - T0).max() <= 1e-13 * np.abs(T0).max()
        assert r1 == pytest.approx(r0, rel=1e-13)
        assert np.abs(f1 - f0).max() <= 1e-13 * np.abs(f0).max()
        assert np.count_nonzero(f1) == np.count_nonzero(f0)  # the same support, node for node


def test_one_root_weights_are_the_three_point_kernel():
    """The weights from one square root against delta1 (Roma et al. 1999) at every offset of a
    support, and the kernel's defining moments: sum 1, first moment 0, sum of squares 1/2."""
    wts = np.empty((1, 3, 3))
    for c in np.linspace(-0.5, 0.5, 101) + 7.0:
        first = math.ceil(c - 1.5)
        _weights(first - c, 0, 3, wts, 0, 0)
        ref = [delta1(first + k - c, 0) for k in range(3)]
        assert np.abs(wts[0, 0] - ref).max() < 1e-15
        r = first + np.arange(3) - c
        assert wts[0, 0].sum() == pytest.approx(1.0, abs=1e-15)
        assert (r * wts[0, 0]).sum() == pytest.approx(0.0, abs=1e-15)
        assert (wts[0, 0] ** 2).sum() == pytest.approx(0.5, abs=1e-15)


def _populations(seed, n, dtype):
    """A row of populations with zeros, negative zeros, mixed signs and cancelling columns."""
    buf = np.random.default_rng(seed).normal(0.0, 1e-2, (19, n)).astype(dtype)
    buf[:, 0] = 0.0
    buf[:, 1] = -0.0
    buf[::2, 2] = -0.0
    buf[1::2, 3] = 0.0
    buf[:, 4] = -buf[:, 5]
    return buf


def _loop_sums(buf, i):
    """rho - 1 and sum_q c_q f_q at node i as the loop over the lattice's tables sums them."""
    s = [0.0, 0.0, 0.0, 0.0]
    for q in range(19):
        f = float(buf[q, i])
        s[0] += f
        s[1] += float(FCX[q]) * f
        s[2] += float(FCY[q]) * f
        s[3] += float(FCZ[q]) * f
    return s


def test_u_star_moments_are_the_lattice_sums_bit_for_bit():
    """u*'s moments at a node (_moments_at, the four sums written out) are rho - 1 = sum_q f_q and
    sum_q c_q f_q with the lattice's velocity tables, summed over q = 0..18 from 0.0 as the loop
    over the tables sums them: the same bits, signed zeros included (a row at rest, a row of
    negative zeros, mixed), so the forcing's numbers do not change with the faster form."""
    buf = _populations(3, 40, np.float64)
    for i in range(buf.shape[1]):
        got = _moments_at(buf, i)
        assert np.array(got).tobytes() == np.array(_loop_sums(buf, i)).tobytes(), i


@numba.njit(cache=True)
def _lanes_over_row(buf, lo, g, vol, rec):
    rows = buf.reshape(buf.shape[0] * buf.shape[1])
    nx = buf.shape[1]
    flat = rec.reshape(rec.size)
    i = lo
    while i + WIDTH <= nx:
        if vol.size > 0:
            ustar_records1(rows, nx, i, flat, 4 * i, vol, i, g[0], g[1], g[2])
        else:
            ustar_records0(rows, nx, i, flat, 4 * i, flat, 0, g[0], g[1], g[2])
        i += WIDTH
    return i


@pytest.mark.parametrize("volumes", [True, False], ids=["with-volumes", "without"])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_u_star_in_vector_lanes_is_the_scalar_u_star_bit_for_bit(dtype, volumes):
    """u* of WIDTH nodes at a time (vector.py, each lane the scalar's operations, written as
    records u*_x, u*_y, u*_z, volume) against the loop over the tables for every node, from every
    start offset of the lanes (unaligned loads): the same bits, signed zeros included, also where
    the populations are float32 (widened before the float64 sums, as the scalar code widens
    them), each node's volume (or 0.0) in its fourth place. A lane summing in another order, or
    fusing a multiply-add, differs in the last bits of most nodes; a wrong transpose puts a
    component or a volume at another node."""
    buf = _populations(5, 41, dtype)
    g = np.array([3e-6, -1e-7, -2e-5])
    vol = np.random.default_rng(8).uniform(0.1, 2.0, buf.shape[1]) if volumes else np.zeros(0)
    for lo in range(WIDTH):
        rec = np.full((buf.shape[1], 4), np.nan)
        end = _lanes_over_row(buf, lo, g, vol, rec)
        assert end > lo + 8 * WIDTH
        for i in range(lo, end):
            s = _loop_sums(buf, i)
            inv = 1.0 / (1.0 + s[0])
            want = [(s[1 + c] + 0.5 * g[c]) * inv for c in range(3)] + [vol[i] if volumes else 0.0]
            assert rec[i].tobytes() == np.array(want).tobytes(), (lo, i)
        assert np.isnan(rec[:lo]).all() and np.isnan(rec[end:]).all()


@numba.njit(cache=True)
def _interp_one(rec, kk, ix, jy, wts, L):
    ny, nx = rec.shape[1], rec.shape[2]
    c0, c1, c2 = _wrap3(ix, nx)
    j0, j1, j2 = _wrap3(jy, ny)
    return interp_records(rec.reshape(rec.size), kk, np.uint64(ny), np.uint64(nx), j0, j1, j2, c0, c1, c2,
                          wts.reshape(wts.size), np.uint64(L) * np.uint64(9))


def test_interpolating_records_in_vector_lanes_is_the_scalar_sum_bit_for_bit():
    """The 3-point interpolation of a point from records (four values a node in the lanes of one
    vector) against the scalar sums of each of the four (weights z, y, x: d = (wz wy) wx, s += d
    u, nodes plane, row, column, interp_point's order), at every x and y offset (supports that
    wrap around and that do not) and with a plane beyond a wall left out: the same bits lane by
    lane. Summing in another order, or a lane reading another node's component, changes them."""
    rng = np.random.default_rng(13)
    nz, ny, nx = 4, 5, 6
    rec = rng.normal(0.0, 1e-2, (nz, ny, nx, 4))
    rec[1, 2, :, 1] = -0.0
    wts = rng.uniform(0.05, 0.7, (2, 3, 3))
    L = 1
    for kk in (np.array([0, 1, 2, 0]), np.array([-1, 0, 1, 0]), np.array([2, 3, -1, 0])):
        for ix in range(nx):
            for jy in range(ny):
                want = [0.0] * 4
                for a in range(3):
                    if kk[a] < 0:
                        continue
                    for b in range(3):
                        wzy = wts[L, 2, a] * wts[L, 1, b]
                        for c in range(3):
                            d = wzy * wts[L, 0, c]
                            for lane in range(4):
                                want[lane] += d * rec[kk[a], (jy + b) % ny, (ix + c) % nx, lane]
                got = _interp_one(rec, kk, ix, jy, wts, L)
                assert np.array(got).tobytes() == np.array(want).tobytes(), (kk, ix, jy)


@numba.njit(cache=True)
def _spread_one(L, kb, ix, jy, f, nc, wts, ny, nx, ff):
    wf = wts.reshape(wts.size)
    if nc == 3:
        _spread3(L, 0, ff.shape[1] // (ny * nx), kb, ix, jy, f[0], f[1], f[2], 3, wts, wf, ny, nx, ff)
    else:
        _spread3(L, 0, ff.shape[1] // (ny * nx), kb, ix, jy, f[0], f[1], f[2], 1, wts, wf, ny, nx, ff)


@pytest.mark.parametrize("nc", [3, 1])
def test_spreading_a_row_of_three_in_vector_lanes_is_the_scalar_sum_bit_for_bit(nc):
    """The 3-point spreading of a point (_spread3), whose rows of three take vector lanes where
    they do not wrap around x, against the scalar products and sums node by node (weights z, y,
    x; dd = wz wy wx, then field += dd f): the same bits at every node, and the node after each
    row of three (the vector's fourth lane) keeps its own bits, a negative zero and a NaN
    included. Points at every x offset, so rows that wrap (scalar) and rows that do not (lanes)
    are both checked."""
    rng = np.random.default_rng(11)
    nz, ny, nx = 4, 5, 9
    wts = rng.uniform(0.05, 0.7, (3, 3, 3))
    f = rng.normal(0.0, 1e-3, 3)
    for ix in range(nx):
        ff = rng.normal(0.0, 1e-4, (nc, nz * ny * nx))
        ff[:, 3::7] = -0.0
        ff[:, 5::11] = np.nan
        want = ff.copy()
        L, kb, jy = 1, 1, 3
        for a in range(3):
            for b in range(3):
                wzy = wts[L, 2, a] * wts[L, 1, b]
                for c in range(3):
                    q = ((kb + a) * ny + (jy + b) % ny) * nx + (ix + c) % nx
                    dd = wzy * wts[L, 0, c]
                    for comp in range(nc):
                        want[comp, q] += dd * f[comp]
        _spread_one(L, kb, ix, jy, f, nc, wts, ny, nx, ff)
        assert ff.tobytes() == want.tobytes(), ix


def test_every_support_fits_its_block():
    """The block edge bounds the span of first support indices over a sphere at any offset."""
    for a_g in (2.4619, 3.3, 5.5):
        nrm, _ = surface_points(a_g, 0.7)
        bn = block_size(a_g, 3)
        for x in np.linspace(0.0, 1.0, 23):
            first = np.ceil(x + a_g * nrm - 0.5 - 1.5)
            assert (first.max(axis=0) - first.min(axis=0) + 3 <= bn).all()


def test_a_glued_sphere_reuses_its_points_bit_for_bit():
    """A sphere that has not moved keeps its points and weights from the step before: what it
    gives equals what a boundary computing everything afresh gives, to the last bit."""
    x = X.copy()
    v = np.zeros_like(x)
    w = np.zeros_like(x)
    forcing = Forcing.from_section({"iterations": 1, "scaling": "row_sum"})
    kept = SphereBoundary(2.6, forcing)
    fl = Fluid((12, 10, 12), 0.1, wall_velocity_top=(0.02, 0.0), force_field=True)
    for _ in range(3):
        F0, T0, _ = kept.force(fl, x, v, w)
        fresh = SphereBoundary(2.6, forcing)
        field = fl.field.copy()
        h = fl.h.copy()
        F1, T1, _ = fresh.force(fl, x, v, w)  # overwrites the field with the same forcing
        assert np.array_equal(F0, F1) and np.array_equal(T0, T1) and np.array_equal(field, fl.field)
        assert np.array_equal(h, fl.h)
        fl.step()


def test_the_thread_count_changes_no_bit():
    section = {"iterations": 2, "scaling": "row_sum"}
    before = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one, _ = _run(True, section, False)
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
        many, _ = _run(True, section, False)
    finally:
        numba.set_num_threads(before)
    for a, b in zip(one, many):
        assert all(np.array_equal(p, q) for p, q in zip(a, b))


def test_a_non_finite_sphere_is_refused_by_name():
    x = X.copy()
    x[1, 2] = np.nan
    fl = Fluid((12, 10, 12), 0.1, force_field=True)
    ib = SphereBoundary(2.6, Forcing.from_section({"iterations": 1, "scaling": "row_sum"}))
    with pytest.raises(FloatingPointError, match="non-finite"):
        ib.force(fl, x, np.zeros_like(x), np.zeros_like(x))


@pytest.mark.parametrize("z_periodic", [False, True], ids=["walls", "periodic"])
@pytest.mark.parametrize("kernel", ["roma3", "peskin4"])
def test_every_slab_width_spreads_the_same_bits(monkeypatch, kernel, z_periodic):
    """The spreading by slabs of planes sums every node's terms in the order of the spreading
    plane by plane (w = 0), whatever the width: the order is fixed by the positions alone, so a
    run's bits do not depend on how the planes are dealt to threads. (The 3-point kernel takes
    its own unrolled path, the 4-point kernel the general one; from one plane to the whole box.)"""
    from solver.backends.cpu import ibm_blocks

    section = {"iterations": 2, "scaling": "row_sum", "kernel": kernel}
    runs = {}
    for w in (0, 1, 2, 3, 5, 12):
        monkeypatch.setattr(ibm_blocks, "slab_width", lambda nz, bn, zp, nt, _w=w: _w)
        runs[w], _ = _run(True, section, z_periodic, x=X * 0.9 if kernel == "peskin4" else X)
    for w in (1, 2, 3, 5, 12):
        for a, b in zip(runs[0], runs[w]):
            assert all(np.array_equal(p, q) for p, q in zip(a, b)), w
    assert np.count_nonzero(runs[0][-1][3]) > 0


def test_each_sphere_s_points_are_stored_in_the_order_of_their_first_plane():
    """The slots of a sphere hold each of its points once, in the order of their support's first
    plane and, within a plane, of their index (the order the spreading sums them in), and what is
    stored in a slot is its point's: the position and support of point porder[q]."""
    _, ib = _run(True, {"iterations": 1, "scaling": "row_sum"}, False, steps=1)
    bf = ib.step
    n = len(bf.normals)
    for s in range(len(X)):
        pts = bf.porder[s * n:(s + 1) * n]
        assert sorted(pts) == list(range(s * n, (s + 1) * n))
        planes = bf.i0[s * n:(s + 1) * n, 2]
        assert np.all(np.diff(planes) >= 0)
        same = np.diff(planes) == 0
        assert np.all(np.diff(pts)[same] > 0)
        p = pts - s * n
        np.testing.assert_array_equal(bf.X[s * n:(s + 1) * n], X[s] + ib.a_g * bf.normals[p])
        assert np.all(bf.pstart[s, 1:] >= bf.pstart[s, :-1])
        for l in range(bf.bn):
            assert np.all(planes[bf.pstart[s, l]:bf.pstart[s, l + 1]] == bf.origin[s, 2] + l)
