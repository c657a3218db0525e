"""The generated (fast) stream-collide must do exactly what the readable reference kernel in
solver/backends/cpu/fluid.py does, for every boundary and forcing mode; physics is tested on the
generated kernel in tests/validation."""
import numpy as np
import pytest

from solver.backends.cpu import codegen
from solver.backends.cpu import fluid as cpu


@pytest.mark.parametrize("z_periodic", [True, False])
@pytest.mark.parametrize("force", ["none", "uniform", "field"])
@pytest.mark.parametrize("dtype,tol", [("float64", 1e-16), ("float32", 2e-8)])
def test_generated_matches_reference(z_periodic, force, dtype, tol):
    rng = np.random.default_rng(3)
    nx, ny, nz = 7, 5, 6
    h = (1e-2 * rng.random((19, nz, ny, nx))).astype(dtype)
    uw = np.array([[0.01, 0.02, 0.0], [0.05, -0.01, 0.0]])
    g = np.zeros(3) if force == "none" else np.array([1e-5, -2e-5, 3e-5])
    field = 1e-4 * rng.random((3, nz, ny, nx))
    ref = np.empty_like(h)
    out = np.empty_like(h)
    op, om = 1 / 0.8, 1 / 1.125
    cpu.stream_collide(h, ref, op, om, z_periodic, uw, g, force == "field", field)
    kern = codegen.stream_collide_kernel((nx, ny, nz), force, dtype, op, om)
    kern(h, out, z_periodic, uw, g, field if force == "field" else np.zeros((3, 1, 1, 1)))
    assert np.abs(out.astype(float) - ref.astype(float)).max() < tol


def test_force_free_kernel_has_no_forcing_terms():
    src = codegen.generate((4, 4, 4), "none", "float64", 1.25, 0.9)
    body = src.split("for x in range")[1]
    assert "Fx" not in body and "uF3" not in body
    assert "uF3" in codegen.generate((4, 4, 4), "uniform", "float64", 1.25, 0.9)
