"""The operators of the coupled time step (paper Sec. III), each one model's part of a step.

An operator is called with the step's `State` (fluid, spheres, the hydrodynamic force and
torque of this step, the neighbour pairs of this step) and changes it in place; which operators
run, and in what order, is the stepper's business (solver/coupling/stepper.py). An operator
exists only when the scene names its model, so a scene pays for nothing it does not use.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..config.settings import Collisions as CollisionSettings, Lubrication as LubricationSettings
from ..fluid import Fluid
from ..ibm import SphereBoundary
from ..particles.advance import advance
from ..particles.lubrication import apply as lubricate
from ..particles.neighbours import KeptPairs
from ..particles.spheres import Spheres


@dataclass
class State:
    """What a step works on and leaves behind: the fluid, the spheres (None without particles),
    the immersed-boundary force F and torque T on every sphere over the last step, its no-slip
    residual (when asked for), the collisions it processed, and this step's neighbour pairs
    (built by lubrication, reused by collisions at the same positions)."""

    fluid: Fluid
    spheres: Spheres | None = None
    F: np.ndarray | None = None
    T: np.ndarray | None = None
    residual: float | None = None
    n_collisions: int = 0
    pairs: tuple | None = field(default=None, repr=False)


class Forcing:
    """Immersed-boundary direct forcing from the spheres' present state: fills the fluid's force
    field for the next stream-collide; F and T on the spheres are its by-product (solver/ibm.py)."""

    name = "immersed boundary"

    def __init__(self, boundary: SphereBoundary):
        self.boundary = boundary

    def __call__(self, s: State, residual: bool = False):
        sp = s.spheres
        s.F, s.T, res = self.boundary.force(s.fluid, sp.x, sp.v, sp.w, residual=residual)
        if residual:
            s.residual = res


class FluidStep:
    """One stream-collide of the fluid with the force field the forcing left (solver/fluid.py)."""

    name = "fluid"

    def __call__(self, s: State, residual: bool = False):
        s.fluid.step()


class NewtonEuler:
    """Velocity update of the free spheres under this step's hydrodynamic force and torque and
    their net weight, virtual-mass scheme (solver/particles/spheres.py)."""

    name = "Newton-Euler"

    def __call__(self, s: State, residual: bool = False):
        s.spheres.accelerate(s.F, s.T)


class Lubrication:
    """Implicit radial lubrication impulses (paper Eqs. (4)-(5); solver/particles/lubrication.py)."""

    name = "lubrication"

    def __init__(self, settings: LubricationSettings, spheres: Spheres, nu: float):
        self.settings = settings
        self.nu = nu
        self.force = np.zeros_like(spheres.x)
        a = spheres.a
        self.pairs = KeptPairs(a * (2.0 + settings.delta), a * settings.list_skin, spheres.box[0], spheres.box[1])

    def __call__(self, s: State, residual: bool = False):
        sp, lub = s.spheres, self.settings
        a = sp.a
        Lx, Ly = sp.box[0], sp.box[1]
        start, partners = self.pairs(sp.x, sp.obstacle)
        s.pairs = (start, partners, self.pairs.cutoff)
        self.force[:] = 0.0
        # the excess mass m_e is the inertia every non-hydrodynamic force acts on (spheres.py)
        lubricate(sp.x, sp.v, sp.obstacle, a, sp.m_eff, 1.0, self.nu, lub.delta * a, lub.eps * a, 1.0,
                  Lx, Ly, start, partners, self.force)


class Collisions:
    """Motion over the step, event-driven with hard-sphere collisions (paper Eqs. (1)-(3);
    solver/particles/advance.py), between the walls at z = 0 and z = H."""

    name = "collisions"

    def __init__(self, settings: CollisionSettings):
        self.settings = settings

    def __call__(self, s: State, residual: bool = False):
        sp, c = s.spheres, self.settings
        pairs, s.pairs = s.pairs, None
        s.n_collisions = advance(sp.x, sp.v, sp.w, sp.obstacle, sp.a, 1.0, sp.box, c.restitution, c.friction,
                                 v_elastic=c.v_elastic, max_collisions=c.max_per_step, walls=(True, True),
                                 neighbours=pairs)
        sp.wrap()


class StraightMotion:
    """Motion over the step in straight lines (no collisions)."""

    name = "motion"

    def __call__(self, s: State, residual: bool = False):
        s.spheres.move()
