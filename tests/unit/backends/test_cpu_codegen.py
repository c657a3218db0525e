"""The generated stream-collide (solver/backends/kernels/trt.py, emitted for the CPU by
solver/backends/cpu/codegen.py) against an independent statement of the same step in numpy:
streaming by np.roll, halfway bounce-back with Ladd's moving-wall term written per wall plane,
and the TRT collision with Guo forcing in its textbook form (even and odd parts of f, feq and S,
Ginzburg 2005), not the generator's folded one. Every boundary and forcing mode, both dtypes;
physics is tested on the generated kernel in tests/validation, and the CUDA emitter against the
CPU in tests/cuda_sim."""
import numpy as np
import pytest

from solver.backends.cpu import CpuBackend, codegen
from solver.backends.cpu.lattice import lattice
from solver.lattice import C, OPP, W


def trt_step(h, omega_p, omega_m, z_periodic, uwall, g, field):
    """One step h -> h* (deviations f - w), in float64 from h's values (a float32 lattice's
    streamed populations rounded to float32 first, as the kernel's row buffer holds them)."""
    nz = h.shape[1]
    hf = h.astype(float)
    f = np.empty_like(hf)
    for q in range(19):
        cx, cy, cz = (int(v) for v in C[q])
        f[q] = np.roll(hf[q], shift=(cz, cy, cx), axis=(0, 1, 2))  # f_q(x) = f*_q(x - c_q)
        if not z_periodic and cz != 0:
            plane, wall = (0, 0) if cz > 0 else (nz - 1, 1)  # the plane whose source lies beyond a wall
            f[q, plane] = hf[OPP[q], plane] + 6.0 * W[q] * (cx * uwall[wall, 0] + cy * uwall[wall, 1])
    f = f.astype(h.dtype).astype(float)
    F = np.asarray(g, float)[:, None, None, None] + (field if field is not None else 0.0)
    drho = f.sum(axis=0)
    rho = 1.0 + drho
    u = (np.einsum("qa,q...->a...", C.astype(float), f) + 0.5 * F) / rho
    usq = (u * u).sum(axis=0)
    cu = np.einsum("qa,a...->q...", C.astype(float), u)
    cF = np.einsum("qa,a...->q...", C.astype(float), F)
    uF = (u * F).sum(axis=0)
    w = W[:, None, None, None]
    feq = w * (drho + rho * (3.0 * cu + 4.5 * cu * cu - 1.5 * usq))  # f_eq - w
    S = w * (3.0 * (cF - uF) + 9.0 * cu * cF)
    even = lambda a: 0.5 * (a + a[OPP])  # noqa: E731
    odd = lambda a: 0.5 * (a - a[OPP])  # noqa: E731
    out = (f - omega_p * (even(f) - even(feq)) - omega_m * (odd(f) - odd(feq))
           + (1.0 - 0.5 * omega_p) * even(S) + (1.0 - 0.5 * omega_m) * odd(S))
    return out


@pytest.mark.parametrize("z_periodic", [True, False])
@pytest.mark.parametrize("force", ["none", "uniform", "field"])
# float64: both sides sum the same 19 terms of size 1e-2 in other orders, a few ulp (2e-18 each);
# float32: the kernel computes in float32 (eps 6e-8 of values 1e-2, a few ulp: 2e-9 each), the
# oracle in float64, and the results are rounded to float32
@pytest.mark.parametrize("dtype,tol", [("float64", 1e-16), ("float32", 2e-8)])
def test_generated_matches_the_textbook_step(z_periodic, force, dtype, tol):
    rng = np.random.default_rng(3)
    nx, ny, nz = 7, 5, 6
    h = (1e-2 * rng.random((19, nz, ny, nx))).astype(dtype)
    uw = np.array([[0.01, 0.02, 0.0], [0.05, -0.01, 0.0]])
    g = np.zeros(3) if force == "none" else np.array([1e-5, -2e-5, 3e-5])
    field = 1e-4 * rng.random((3, nz, ny, nx))
    op, om = 1 / 0.8, 1 / 1.125
    ref = trt_step(h, op, om, z_periodic, uw, g, field if force == "field" else None)
    # the backend's step: the kernel writes a page-padded lattice (solver/backends/cpu/lattice.py)
    out = lattice((19, nz, ny, nx), dtype)
    kern = CpuBackend().stream_collide((nx, ny, nz), force, dtype, op, om)
    kern(h, out, z_periodic, uw, g, field if force == "field" else np.zeros((3, 1, 1, 1)))
    assert np.abs(out.astype(float) - ref).max() < tol
    # the oracle sees what the kernel must: a wrong wall term or sign shows at this size
    assert np.abs(ref - h).max() > 1e3 * tol


def test_force_free_kernel_has_no_forcing_terms():
    src = codegen.generate((4, 4, 4), "none", "float64", 1.25, 0.9)
    body = src.split("for x in range")[1]
    assert "Fx" not in body and "uF3" not in body
    assert "uF3" in codegen.generate((4, 4, 4), "uniform", "float64", 1.25, 0.9)
