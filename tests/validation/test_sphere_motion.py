"""Free spheres coupled to the fluid (solver/particles/spheres.py, solver/coupling/): rotation in shear,
settling in a periodic array, and the virtual-mass treatment of the forcing's reaction."""
import math

import numpy as np
import pytest

from solver import analytic
from tests.conftest import run_shipped

# the shipped scenes' forcing (three plain passes) and the profiles' (one row-sum-scaled pass)
FORCINGS = pytest.mark.parametrize("forcing", [(), ("particles.ibm.iterations=1", "particles.ibm.scaling=row_sum")],
                                   ids=["3-plain", "1-row-sum"])


@FORCINGS
def test_free_sphere_rotates_at_half_the_shear_rate(forcing):
    """A torque-free sphere in simple shear rotates at gamma / 2 (Stokes flow: Jeffery 1922 for a sphere).
    Scene sphere_shear: a = 4 midway between walls H = 10a apart moving at -+U; the tolerance 2%
    is the issue's; the expected deficit from the walls and the periodic images 10a away is well
    under 1% (measured: omega_y = 0.9965 gamma / 2 after 1500 steps = 9.4 a^2/nu, with either
    forcing), and by symmetry the sphere stays put (measured drift 1e-7 of U per step)."""
    ds = run_shipped("sphere_shear", *forcing)
    gamma = 0.02 / 40
    wy = ds.angular_velocity.sel(component="y").values[:, 0]
    assert abs(wy[-1] / (gamma / 2) - 1) < 0.02, wy[-1] / (gamma / 2)
    # steady: the last 300 steps change it by < 0.1%
    assert abs(wy[-1] - wy[-7]) < 1e-3 * gamma / 2
    assert np.abs(ds.velocity.values[-1, 0]).max() < 1e-4 * 0.01
    assert np.abs(ds.angular_velocity.sel(component=["x", "z"]).values[-1]).max() < 1e-3 * gamma


@FORCINGS
def test_settling_sphere_reaches_the_array_drag_balance(forcing):
    """A free sphere settling in a periodic box is a simple cubic array of settling spheres: at
    steady state its velocity relative to the box-mean fluid velocity, U, satisfies
    6 pi rho nu a U K(2a/L) = (rho_p - rho) V g with the Sangani-Acrivos K at the calibrated
    radius (scene sphere_settling: a = 4, L = 6a, density ratio 4, Re_p = U a / nu = 0.09).
    Tolerance 3% (the issue's): the calibration itself holds to 0.3% between boxes 4a and 8a,
    the sphere moves ~6 lattice spacings so the lattice-position dependence of the drag averages
    out, and the Oseen correction at Re_p 0.09 is below 1% (measured: 0.2% high with three plain
    passes, 0.25% with one row-sum-scaled pass)."""
    ds = run_shipped("sphere_settling", *forcing)
    a, L, nu, ratio, g = 4.0, 24, 0.1, 4.0, 4.0e-5
    weight = (ratio - 1) * 4 / 3 * math.pi * a**3 * g
    U_pred = weight / (6 * math.pi * nu * a * float(analytic.sangani_acrivos_K(2 * a / L)))
    vz = ds.velocity.sel(component="z").values[:, 0]
    u_fluid = ds.fluid_momentum.sel(component="z").values / L**3  # rho = 1 to O(Ma^2)
    U = -(vz - u_fluid)
    assert abs(U[-10:].mean() / U_pred - 1) < 0.03, U[-10:].mean() / U_pred
    # steady, and the drag carries the weight (force balance, 0.5%)
    assert abs(U[-1] - U[-10]) < 2e-3 * U_pred
    assert ds.force.sel(component="z").values[-1, 0] == pytest.approx(weight, rel=5e-3)


def test_virtual_mass_scheme_keeps_the_rotation_stable():
    """With three forcing iterations the forcing resists a change of the surface velocity with
    a moment of inertia I_s (0.88 of the sphere's excess inertia at a = 4 and density ratio 4);
    explicitly, each spin change comes back as a reaction of that size a step later and the
    spin oscillates with growing amplitude (measured: x1.2 per step). The virtual-mass scheme
    (Schwarz, Kempe & Froehlich 2015) must converge where the explicit update diverges."""
    from solver.scene import load_scene
    from solver.coupling.stepper import Stepper

    def spin(virtual):
        st = Stepper(load_scene("sphere_shear", ["run.steps=200"]))
        if not virtual:
            st.spheres.set_virtual_inertia(0.0, 0.0)
        out = []
        for _ in range(40):
            st()
            out.append(st.spheres.w[0, 1])
        return np.array(out)

    gamma = 0.02 / 40
    explicit, implicit = spin(False), spin(True)
    assert np.abs(explicit).max() > 10 * gamma  # grows without bound
    assert np.all(np.abs(implicit) < gamma)     # bounded, approaching gamma / 2
    assert 0 < implicit[-1] < gamma


def test_fixed_sphere_touching_the_wall_in_shear():
    """Walls and spheres coexist: a fixed sphere resting on the bottom wall (centre at z = a) in
    linear shear gamma. O'Neill (1968): drag 1.7005 x 6 pi mu a^2 gamma; Goldman, Cox & Brenner
    (1967): torque 0.944 x 4 pi mu a^3 gamma, both for an unbounded shear flow. Here the top wall
    is 10a away and the periodic images make a 3% monolayer, and the gap under the sphere is not
    resolved at a = 4 (the paper adds lubrication for exactly that), so the tolerances are 7%
    on the drag and 20% on the torque, which depends most on the gap region (measured after
    3000 steps: 0.962 and 0.864; at steady state, 12000 steps: 0.953 and 0.855)."""
    ds = run_shipped("sphere_wall_shear", "run.steps=3000", "output.interval=500")
    a, nu, gamma = 4.0, 0.1, 0.01 / 40
    F = ds.force.sel(component="x").values[-1, 0] / (1.7005 * 6 * math.pi * nu * a * a * gamma)
    T = ds.torque.sel(component="y").values[-1, 0] / (0.944 * 4 * math.pi * nu * a**3 * gamma)
    assert abs(F - 1) < 0.07, F
    assert abs(T - 1) < 0.20, T
    assert np.isfinite(ds.u_max.values).all()


def test_the_ladders_wall_measure_at_the_quick_rung():
    """solver/ladder.py::wall_shear_errors at a = 3 with the quick rung's forcing (one row-sum
    scaled pass): drag and torque of a sphere resting on the wall in shear against O'Neill (1968)
    and Goldman, Cox & Brenner (1967). Measured after 20 a^2/nu: drag -3.6%, torque -18% (the gap
    beneath the sphere has one lattice spacing at a = 3; the box's own top wall and images, 10a
    away, are in every rung's number alike); after the 10 a^2/nu run here the drag is still
    within 2% of that. So: drag within 7% (box effect, 3% at a = 4 in the test above, plus
    resolution), torque below the reference but by less than 30%, and an error that flips
    sign or doubles fails."""
    from solver.config.settings import Forcing
    from solver.ladder import wall_shear_errors

    r = wall_shear_errors(3.0, 0.1, "float64", Forcing.from_section({"iterations": 1, "scaling": "row_sum",
                                                                       "fraction": 0.9}), 10.0, 0.0025, 10.0)
    assert abs(r["drag_error"]) < 0.07, r
    assert -0.30 < r["torque_error"] < 0.0, r
    assert r["box"] == 30 and r["steps"] == 900


def test_a_kick_comes_back_as_the_reaction_the_resolved_force_leaves_out():
    """A free sphere at rest in fluid at rest, its velocity kicked by du (as a collision does):
    the next forcing's force is the reaction -m_s du (m_s: the forcing's constraint mass, the
    force at unit velocity from rest, measured in a smaller box; the box changes it by 0.02%
    here, so within 1%), the step records du, and F + m_s du, the resolved force analysis takes
    for the paper's (analysis/bedrun.py::hydrodynamic_force), keeps less than 1% of the spike."""
    from solver.coupling.stepper import Stepper
    from solver.scene import load_scene

    st = Stepper(load_scene("sphere_settling", ["particles.gravity=[0, 0, 0]", "particles.balance_weight=false"]))
    st(2)
    sp = st.spheres
    m_s = sp.m_virtual
    kick = 1e-3
    sp.v[0, 0] += kick
    st(1)
    F = st.F[0, 0]
    assert sp.du[0, 0] == pytest.approx(kick, rel=1e-12)
    assert F == pytest.approx(-m_s * kick, rel=0.01)
    assert abs(F + m_s * sp.du[0, 0]) < 0.01 * abs(F)
