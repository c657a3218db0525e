"""The time step, composed of the operators the scene names and nothing else.

Order (paper Sec. III): immersed-boundary forcing on the fluid from the spheres' present state
(hydrodynamic force and torque on every sphere as its by-product), the fluid's stream-collide with
that force, then the particle update: Newton-Euler velocity update of the free spheres under the
hydrodynamic force and net weight, implicit radial lubrication, and motion over the step,
event-driven with hard-sphere collisions when they are on, in straight lines otherwise
(solver/coupling/operators.py). A scene without spheres builds a plain fluid: no force field, no
surface points, no sphere arrays, and its step is the fluid's step alone; one without
lubrication never builds its pair list.

Timing hooks: `Stepper.timed(n)` runs n steps and returns the seconds each operator took (the
bench times the stepper through these, so it measures the step a run takes, in its order).
"""
from __future__ import annotations

import time

import numpy as np

from ..calibration.table import a_g_for_scene
from ..config.enums import SphereKind
from ..config.settings import Collisions as CollisionSettings, Forcing as ForcingSettings
from ..config.settings import Lubrication as LubricationSettings
from ..fluid import from_scene as fluid_from_scene, initial_fields
from ..ibm import SphereBoundary
from ..particles.spheres import from_scene as spheres_from_scene
from . import operators as op


class Stepper:
    """The scene's state (fluid, spheres) and its time step."""

    def __init__(self, scene: dict, a_g: float | None = None):
        """a_g: the spheres' input radius instead of the calibration table's (the stability map
        probes forcing settings the table does not hold)."""
        self.scene = scene
        p = scene.get("particles")
        fluid = fluid_from_scene(scene, force_field=bool(p))
        fluid.initialize(*initial_fields(scene))
        self.state = op.State(fluid)
        self.ibm = None
        self.models = ["fluid"] + (["walls"] if scene["boundaries"]["z"] == "walls" else [])
        self.operators: list = [op.FluidStep()]
        if p:
            self._add_particles(scene, p, a_g)

    def _add_particles(self, scene: dict, p: dict, a_g: float | None):
        s = self.state
        sp = s.spheres = spheres_from_scene(scene)
        a_g = a_g_for_scene(scene) if a_g is None else a_g
        self.ibm = SphereBoundary(a_g, ForcingSettings.of_scene(scene))
        if sp.free.any():
            sp.set_virtual_inertia(*self.ibm.constraint_inertia())
        s.F = np.zeros_like(sp.x)
        s.T = np.zeros_like(sp.x)
        kinds = set(sp.kind.tolist())
        self.models += [f"{k.label} spheres" for k in SphereKind if int(k) in kinds]
        if np.any(sp.g != 0) and sp.free.any():
            self.models.append("gravity")
        collisions = CollisionSettings.of_scene(scene)
        lubrication = LubricationSettings.of_scene(scene)
        if collisions:
            self.models.append("collisions")
        ops = [op.Forcing(self.ibm), op.FluidStep(), op.NewtonEuler()]
        if lubrication:
            self.models.append("lubrication")
            ops.append(op.Lubrication(lubrication, sp, s.fluid.nu))
        ops.append(op.Collisions(collisions) if collisions else op.StraightMotion())
        self.operators = ops
        if p["balance_weight"]:
            # the mean pressure gradient that carries the spheres' net weight: without it a
            # fully periodic box accelerates as a whole
            s.fluid.g = s.fluid.g - sp.net_weight() / (s.fluid.nx * s.fluid.ny * s.fluid.nz)
            self.models.append("weight balance")

    # the state, by the names the recorder, the checkpoint and the tests read
    fluid = property(lambda self: self.state.fluid)
    spheres = property(lambda self: self.state.spheres)
    F = property(lambda self: self.state.F)
    T = property(lambda self: self.state.T)
    residual = property(lambda self: self.state.residual)
    n_collisions = property(lambda self: self.state.n_collisions)

    @property
    def time(self) -> int:
        return self.state.fluid.time

    def __call__(self, n: int = 1, residual: bool = False):
        """Advance n steps; with residual, keep the no-slip residual of the last one."""
        s = self.state
        if s.spheres is None:
            s.fluid.step(n)
            return
        ops = self.operators
        for i in range(n):
            want = residual and i == n - 1
            for o in ops:
                o(s, want)

    def timed(self, n: int) -> dict[str, float]:
        """Run n steps and return the seconds spent in each operator (by its name)."""
        out = {o.name: 0.0 for o in self.operators}
        s = self.state
        sync = s.fluid.backend.synchronize  # a GPU runs asynchronously: time each operator to its end
        for _ in range(n):
            for o in self.operators:
                t = time.perf_counter()
                o(s, False)
                sync()
                out[o.name] += time.perf_counter() - t
        return out
