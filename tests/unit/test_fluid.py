"""solver/fluid.py: the fluid's parameters, its equilibrium moments, momentum under a body force,
and the stability guard."""
import numpy as np
import pytest

from solver import units
from solver.config.schema import default_of
from solver.errors import InstabilityError
from solver.fluid import Fluid


def test_parameters_left_out_take_the_scene_schemas_defaults():
    fl = Fluid((4, 4, 4), 0.1, z_periodic=True)
    assert (fl.collision, fl.dtype) == (default_of("fluid.collision"), default_of("fluid.dtype"))
    # TRT: Lambda = (tau+ - 1/2)(tau- - 1/2) (Ginzburg et al. 2008), tau+ = 3 nu + 1/2
    assert fl.tau == pytest.approx(0.8)
    assert (fl.tau - 0.5) * (fl.tau_minus - 0.5) == pytest.approx(default_of("fluid.magic"))
    bgk = Fluid((4, 4, 4), 0.1, collision="bgk", z_periodic=True)
    assert bgk.tau_minus == bgk.tau and bgk.magic == pytest.approx((0.8 - 0.5) ** 2)
    with pytest.raises(ValueError):
        Fluid((4, 4, 4), 0.1, collision="mrt")


def test_equilibrium_has_the_mass_and_momentum_it_was_made_with():
    """The D3Q19 equilibrium's zeroth and first moments are rho and rho u; the stored populations
    are post-collision, so macroscopic() reads them after streaming, which in a periodic box
    moves mass and momentum between cells without changing their totals (round-off)."""
    rng = np.random.default_rng(0)
    fl = Fluid((5, 4, 3), 0.1, z_periodic=True)
    rho = 1 + 0.01 * rng.standard_normal((3, 4, 5))
    u = 0.02 * rng.standard_normal((3, 3, 4, 5))
    fl.initialize(rho, u)
    r, v = fl.macroscopic()
    assert r.sum() == pytest.approx(rho.sum(), rel=1e-14)
    assert np.allclose((r * v).sum(axis=(1, 2, 3)), (rho * u).sum(axis=(1, 2, 3)), rtol=0, atol=1e-14)
    fl.initialize(np.full((3, 4, 5), 1.02), np.broadcast_to(np.array([0.01, -0.02, 0.005])[:, None, None, None],
                                                           (3, 3, 4, 5)))
    r, v = fl.macroscopic()  # a uniform state streams into itself: cell by cell
    assert np.allclose(r, 1.02, atol=1e-14) and np.allclose(v[1], -0.02, atol=1e-14)


def test_a_uniform_body_force_accelerates_a_periodic_box_by_g_per_step():
    """Newton's second law for the whole fluid: with a body force g per unit mass and no walls,
    the total momentum grows by g * mass every step (Guo forcing), so from rest the mean velocity
    after n steps is g n (Guo's u carries half a step more: g (n + 1/2))."""
    g = 1e-6
    fl = Fluid((6, 5, 4), 0.1, z_periodic=True, body_force=(g, 0.0, 0.0))
    fl.step(40)
    rho, u = fl.macroscopic()
    assert (rho * u[0]).sum() / rho.sum() == pytest.approx(g * 40.5, rel=1e-9)
    assert abs(u[1]).max() < 1e-15 and abs(u[2]).max() < 1e-15


def test_the_stability_guard_names_the_step_and_the_cause():
    fl = Fluid((4, 4, 4), 0.1, z_periodic=True)
    u = np.zeros((3, 4, 4, 4))
    u[0] = 0.35  # Mach 0.61 > 0.5 everywhere
    fl.initialize(None, u)
    with pytest.raises(InstabilityError, match="Mach number .* exceeds limits.mach_abort = 0.5") as err:
        fl.check_stability(0.5)
    assert err.value.step == 0
    fl.check_stability(0.7)  # below that limit: no refusal
    fl.h[0, 0, 0, 0] = np.nan
    with pytest.raises(InstabilityError, match="non-finite"):
        fl.check_stability(0.5)
    assert units.mach(units.CS) == pytest.approx(1.0)
