"""Mass conservation over 10^4 steps in closed boxes."""
import numpy as np
import pytest

from solver.fluid import Fluid, initial_fields
from solver.scene import load_scene


@pytest.mark.parametrize("z", ["periodic", "walls"])
def test_mass_conserved_to_round_off(z):
    """Streaming, bounce-back and the collision conserve mass exactly in exact arithmetic; in
    float64 each step adds rounding of ~1e-16 per population, so after 10^4 steps the total may
    drift by ~sqrt(steps * cells) * 1e-16 relative (~1e-12 here). Bound: 1e-11."""
    scene = load_scene("taylor_green", ["domain.nx=12", "domain.ny=6", "domain.nz=12", "initial.kind=random",
                                        "initial.amplitude=0.05", "run.steps=10000",
                                        f"boundaries.z={z}", "fluid.nu=0.02"]
                       + (["walls.top.velocity=[0.03, 0.01]"] if z == "walls" else []))
    fl = Fluid((12, 6, 12), 0.02, z_periodic=z == "periodic",
               wall_velocity_top=scene["walls"]["top"]["velocity"])
    fl.initialize(*initial_fields(scene))
    m0 = fl.mass()
    fl.step(10000)
    assert abs(fl.mass() / m0 - 1) < 1e-11
    rho, u = fl.macroscopic()
    assert np.isfinite(u).all() and np.abs(u).max() > 0
