"""One time step, composed of the models the scene names and nothing else.

Order (paper Sec. III): immersed-boundary forcing on the fluid from the spheres' present state
(hydrodynamic force and torque on every sphere as its by-product), the fluid's stream-collide with
that force, then the particle update: Newton-Euler velocity update of the free spheres under the
hydrodynamic force and net weight, implicit radial lubrication (solver/lubrication.py), and
motion over the step, event-driven with hard-sphere collisions (solver/collisions.py) when
they are on, in straight lines otherwise. A scene without spheres builds a plain fluid: no
force field, no surface points, no sphere arrays, and its step is the fluid's step alone; one
without lubrication never builds its pair list.
"""
from __future__ import annotations

import numpy as np

from . import fluid as fluid_mod


class Step:
    """The scene's state (fluid, spheres) and its time step."""

    def __init__(self, scene: dict, backend: str = "cpu"):
        self.scene = scene
        p = scene.get("particles")
        self.fluid = fluid_mod.from_scene(scene, force_field=bool(p), backend=backend)
        self.fluid.initialize(*fluid_mod.initial_fields(scene))
        self.spheres = None
        self.ibm = None
        self.collisions = self.lubrication = None
        self.n_collisions = 0
        self._pairs = None
        self.residual = None
        self.models = ["fluid"] + (["walls"] if scene["boundaries"]["z"] == "walls" else [])
        if p:
            from .calibration import a_g_for_scene
            from .ibm import SphereBoundary
            from .particles import from_scene as spheres_from_scene

            self.spheres = spheres_from_scene(scene)
            ibm = p["ibm"]
            self.ibm = SphereBoundary(a_g_for_scene(scene), ibm["spacing"], ibm["kernel"], ibm["iterations"], ibm["scaling"],
                                      ibm["fraction"])
            if self.spheres.free.any():
                self.spheres.set_virtual_inertia(*self.ibm.constraint_inertia())
            self.F = np.zeros_like(self.spheres.x)
            self.T = np.zeros_like(self.spheres.x)
            kinds = set(self.spheres.kind.tolist())
            self.models += [m for k, m in ((0, "fixed spheres"), (1, "prescribed spheres"), (2, "free spheres"))
                            if k in kinds]
            if np.any(self.spheres.g != 0) and self.spheres.free.any():
                self.models.append("gravity")
            self.collisions = p["collisions"] if p["collisions"]["enabled"] else None
            self.lubrication = p["lubrication"] if p["lubrication"]["enabled"] else None
            if self.collisions:
                self.models.append("collisions")
            if self.lubrication:
                self.models.append("lubrication")
                self.F_lub = np.zeros_like(self.spheres.x)
            if p["balance_weight"]:
                # the mean pressure gradient that carries the spheres' net weight: without it a
                # fully periodic box accelerates as a whole
                self.fluid.g = self.fluid.g - self.spheres.net_weight() / self.fluid.h[0].size
                self.models.append("weight balance")

    @property
    def time(self) -> int:
        return self.fluid.time

    def __call__(self, n: int = 1, residual: bool = False):
        """Advance n steps; with residual, keep the no-slip residual of the last one."""
        if self.spheres is None:
            self.fluid.step(n)
            return
        sp = self.spheres
        for i in range(n):
            want = residual and i == n - 1
            self.F, self.T, res = self.ibm.force(self.fluid, sp.x, sp.v, sp.w, residual=want)
            if want:
                self.residual = res
            self.fluid.step()
            self.particle_update()

    def particle_update(self):
        """Newton-Euler with this step's hydrodynamic force and torque, lubrication, motion."""
        sp = self.spheres
        sp.accelerate(self.F, self.T)
        if self.lubrication:
            self._lubricate()
        if self.collisions:
            self._collide()
        else:
            sp.move()

    def _lubricate(self):
        from .collisions import build_neighbours
        from .lubrication import apply

        sp, lub = self.spheres, self.lubrication
        a = sp.a
        fixed = sp.obstacle
        Lx, Ly = sp.box[0], sp.box[1]
        cutoff = a * (2.0 + lub["delta"])
        start, partners = build_neighbours(sp.x, fixed, cutoff, Lx, Ly)
        self._pairs = (start, partners, cutoff)  # the collisions reuse it (same positions)
        self.F_lub[:] = 0.0
        # the excess mass m_e is the inertia every non-hydrodynamic force acts on (particles.py)
        apply(sp.x, sp.v, fixed, a, sp.m_eff, 1.0, self.fluid.nu, lub["delta"] * a, lub["eps"] * a, 1.0,
              Lx, Ly, start, partners, self.F_lub)

    def _collide(self):
        from .collisions import advance

        sp, c = self.spheres, self.collisions
        pairs, self._pairs = self._pairs, None
        self.n_collisions = advance(sp.x, sp.v, sp.w, sp.obstacle, sp.a, 1.0, sp.box, c["restitution"],
                                    c["friction"], v_elastic=c["v_elastic"], max_collisions=c["max_per_step"],
                                    walls=(True, True), neighbours=pairs)
        sp.wrap()
