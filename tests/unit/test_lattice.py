import numpy as np

from solver import lattice
from solver.backends.cpu import fluid as cpu


def test_velocity_set_isotropy():
    lattice.check_lattice()
    # fourth-order isotropy: sum w c_a c_b c_c c_d = c_s^4 (d_ab d_cd + d_ac d_bd + d_ad d_bc)
    c, w = lattice.C.astype(float), lattice.W
    t4 = np.einsum("q,qa,qb,qc,qd->abcd", w, c, c, c, c)
    d = np.eye(3)
    iso = (np.einsum("ab,cd->abcd", d, d) + np.einsum("ac,bd->abcd", d, d) + np.einsum("ad,bc->abcd", d, d)) / 9
    assert np.allclose(t4, iso, atol=1e-15)


def test_equilibrium_moments():
    """feq reproduces rho, rho u and rho (c_s^2 I + u u) (Qian et al. 1992)."""
    rng = np.random.default_rng(1)
    rho = 1 + 0.01 * rng.random((2, 3, 4))
    u = 0.05 * (rng.random((3, 2, 3, 4)) - 0.5)
    h = np.empty((19, 2, 3, 4))
    cpu.equilibrium(rho, u, h)
    f = h + lattice.W[:, None, None, None]
    c = lattice.C.astype(float)
    assert np.allclose(f.sum(0), rho, rtol=1e-14)
    assert np.allclose(np.einsum("qa,qzyx->azyx", c, f), rho * u, atol=1e-15)
    pi = np.einsum("qa,qb,qzyx->abzyx", c, c, f)
    want = rho * (np.eye(3)[:, :, None, None, None] / 3 + np.einsum("azyx,bzyx->abzyx", u, u))
    assert np.allclose(pi, want, atol=1e-15)
