"""Immersed boundary (direct forcing) for rigid spheres (paper Sec. III, second paragraph).

Surface points (solver/surface.py). Each sphere's surface is a set of N points of near-uniform
spacing (particles.ibm.spacing; the paper uses 0.7 lattice spacings), placed on a golden-angle
(Fibonacci) spiral; each point carries the volume dV = (4 pi a^2 / N) * 1 (Uhlmann 2005: surface
element times one lattice spacing), so that spreading and interpolation are adjoint.

Direct forcing (Uhlmann 2005, with the multi-direct-forcing iterations of Luo et al. 2007):
the fluid velocity u* (Guo's u, without the boundary force) is interpolated to the points with a
regularized delta kernel (3-point kernel of Roma et al. 1999 by default, Peskin's 4-point
kernel selectable); the point force F = 2 rho (U_s - U) that corrects it to the surface velocity
U_s = u_p + w_p x (X - x_p) is spread back with the same kernel as a force density, which the
Guo forcing of the next stream-collide applies (the factor 2: a force density f changes Guo's
velocity by f / (2 rho)). With several iterations the residual is interpolated again from
u* + f / (2 rho) and corrected.

Row-sum scaling (scene key particles.ibm.scaling = row_sum; the paper profile's forcing). Spreading
then interpolating is a symmetric operator M with non-negative entries on the point forces; a
correction e at every point comes back as M e. Plain forcing (F = 2 rho e) removes only a
fraction (M 1)_L ~ 0.55 of a smooth error per pass, which is why it needs several passes. Here each
point's correction is scaled by s_L = fraction / (M 1)_L, the row sum of M at that point, found each
step by spreading the point volumes dV and interpolating them back (one scalar spread, the
interpolation riding along with that of u*): one pass then removes `fraction` of a smooth error
(a diagonal, Jacobi-type preconditioning of the multi-direct-forcing iteration; Pinelli et al.
2010, J. Comput. Phys. 229, choose the point volumes for the same partition of unity by solving
a linear system). A uniform factor of the same size is not the same: where the supports of two
spheres at contact (or of a sphere and a wall) overlap, the row sums are larger, and a uniform
factor over-corrects there until the error grows without bound from step to step (measured:
tests/unit/test_ibm.py). The fraction stays below 1 because across time steps the fluid carries
the whole force f, twice the f/2 the correction assumes, so a smooth error is multiplied by
1 - 2 fraction per step: 0.9 damps it by 0.8 (1 would leave it undamped). What one scaled pass
costs and carries against plain passes is measured by `python -m solver ladder` and `bench`
(book, immersed-boundary chapter).

Force and torque on a sphere are minus the sum of what was spread,
F_ibm = -sum_L F_L dV_L and T_ibm = -sum_L (X_L - x_p) x F_L dV_L; for a free sphere the
equations of motion add the rate of change of the momentum of the fluid inside it (rigid-body
approximation, Uhlmann 2005 Eq. (17); Kempe & Froehlich 2012), rho V_p du_p/dt.

The kernels (solver/backends/<backend>/ibm.py; the backend is the fluid's) work on the supports
only: u* is computed at the nodes the points can reach and the force field is cleared only where
the previous step spread. The spheres stay on the host: their centres and velocities go to the
backend once per step, the force and torque on them come back once.

Blocks (the CPU backend's step; solver/backends/cpu/forcing.py, kernels in ibm_blocks.py). The supports of one sphere's points
lie in a box of at most (ceil(2 a_g) + m)^3 nodes, so the step works sphere by sphere and slab
by slab (a few z-planes): the points, their weights and their order by support plane, per sphere;
the force field cleared where the previous step spread, the point volumes spread and u* computed
over the boxes' rows, per slab (each slab written by one thread, from the spheres whose box
reaches it); the interpolation, correction, force and torque, per sphere; the spreading, per
slab. Four parallel regions a step for one forcing pass instead of one per array operation, no
whole-grid scan, and a sphere that has not moved (a glued one) keeps its points. The sums are
those of the point-by-point kernels in another order (a node's force sphere by sphere), equal to
round-off (tests/unit/backends/test_ibm_blocks.py) and independent of the thread count and the
slab width. The point-by-point kernels stay the CPU's reference (`blocks=False`; the bench
times both).

Device (the CUDA backend's step; solver/backends/cuda/forcing.py). Like Blocks, it owns its work arrays: the points, their supports and the marks of the nodes they reach in one
launch; the clearing of the previous step's marks and u* at this step's in one; interpolation,
row-sum scale, correction and (last pass) the force and torque on each sphere in one, a block per
sphere; the two spreads with atomics. The sphere state goes over packed in one copy and the force
and torque come back in one. The point-by-point kernels are its reference (`blocks=False`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .backends import get_backend
from .backends.kernels.ibm import delta1  # noqa: F401  (the kernels' 1-D delta, for tests and docs)
from .config.settings import Forcing
from .surface import surface_points


class SphereBoundary:
    """Surface points of a set of equal spheres and the direct-forcing step on a Fluid.

    Work arrays are sized on the first call and reused, so a step allocates nothing of the
    size of the lattice or of the point set."""

    def __init__(self, a_g: float, forcing: Forcing, blocks: bool = True):
        """Surface points of spheres of input radius a_g, forced as `forcing` says (a validated
        particles.ibm section: Forcing.from_section). blocks: work on per-sphere blocks where the
        backend has them (the CPU); false runs the point-by-point reference kernels (tests and
        the bench compare the two)."""
        self.blocks = blocks
        self.forcing = forcing
        self.fraction = forcing.fraction
        self.a_g = float(a_g)
        self.normals, self.dV = surface_points(a_g, forcing.spacing)
        self.kind = forcing.delta.code
        self.m = forcing.delta.support
        self.iterations = forcing.iterations
        self.B = None
        self._n = None
        self._grid = None
        # the backend's own forcing step (its forcing.py), made for a sphere count and a grid, with
        # the key it was made for; backend_step: whether force() runs it
        self.backend_step = False
        self.step = self._step_key = None

    def _allocate(self, n_spheres, fluid):
        """The point-by-point forcing's work arrays (the reference: module docstring)."""
        B = fluid.backend
        if self.B is not B:
            self.B = B
            self._n = self._grid = None
            self.normals_d = B.to_device(self.normals)
        if self._n != n_spheres:
            self.work = _Work.make(B, n_spheres * len(self.normals), self.m, self.forcing.scaled)
            self.F_d = B.empty((n_spheres, 3))
            self.T_d = B.empty((n_spheres, 3))
            self._n = n_spheres
        grid = (fluid.nz, fluid.ny, fluid.nx, fluid.z_periodic)
        if self._grid != grid:
            self.mask = B.zeros((fluid.nz, fluid.ny, fluid.nx), dtype=np.uint8)
            self.ustar = B.zeros((3, fluid.nz, fluid.ny, fluid.nx))
            # the spread point volumes, only where the scaling needs them
            self.aux = B.zeros((1 if self.forcing.scaled else 0, fluid.nz, fluid.ny, fluid.nx))
            B.copy_into(fluid.field, 0.0)
            self._grid = grid

    def constraint_inertia(self, rho=1.0):
        """Mass m_s and moment of inertia I_s with which the forcing resists a change of the
        surface velocity: the force (torque) on a sphere in fluid at rest moving at unit
        velocity (angular velocity) is -m_s (-I_s). The forcing drives the fluid near the
        surface to the new surface velocity within one step, so the next step's force carries
        the reaction -m_s du_p; solver/particles/spheres.py treats that part implicitly (virtual mass).
        Computed once, on one sphere in a periodic box at rest, with this boundary's points,
        kernel and iterations, on the CPU whatever the run's backend (a property of the forcing,
        not of where it runs)."""
        B = get_backend("cpu")
        P = B.points
        n = int(math.ceil(2 * self.a_g + 2 * self.m + 4))
        x = np.full((1, 3), n / 2.0 + 0.237)  # off the lattice symmetry points
        # one work for both motions: each fills what it reads (u* stays the fluid at rest)
        k = _Work.make(B, len(self.normals), self.m, self.forcing.scaled)
        k.Ustar[...] = 0.0
        out = []
        for v, w in (((1.0, 0.0, 0.0), (0.0, 0.0, 0.0)), ((0.0, 0.0, 0.0), (0.0, 1.0, 0.0))):
            P.surface_state(x, np.array([v]), np.array([w]), self.normals, self.a_g, k.X, k.Us)
            P.support_weights(k.X, self.kind, k.i0, k.wts)
            planes = P.plane_order(k.i0, self.m, n, True)
            field = np.zeros((3, n, n, n))
            if self.forcing.scaled:
                aux = np.zeros((1, n, n, n))
                P.spread(k.FL, self.dV, k.i0, k.wts, True, planes, aux)
                P.interpolate(field, aux, k.i0, k.wts, True, np.empty_like(k.X), k.rows)
                P.row_scale(self.fraction, k.rows, k.scale)
            self._iterate(B, k, planes, True, field, rho, False)
            F = np.empty((1, 3))
            T = np.empty((1, 3))
            P.sphere_totals(k.FL, self.dV, self.normals, self.a_g, F, T)
            out.append(-F[0, 0] if v[0] else -T[0, 1])
        return out[0], out[1]

    def _iterate(self, B, k, planes, zp, field, rho, interpolate_last):
        """The direct-forcing iterations (Luo et al. 2007) on the work k: k.FL accumulates the
        point forces, field the spread force; k.Uf ends as the interpolated field after the last
        spread when interpolate_last (for the residual), after the one before otherwise. Each
        correction is scaled by the point's s_L (module docstring)."""
        P = B.points
        B.copy_into(k.FL, 0.0)
        B.copy_into(k.Uf, 0.0)
        for it in range(self.iterations):
            P.correction(k.Us, k.Ustar, k.Uf, 0.5 / rho, 2.0 * rho, k.scale, k.FL, k.dF)
            P.spread(k.dF, self.dV, k.i0, k.wts, zp, planes, field)
            if it < self.iterations - 1 or interpolate_last:
                # u = u* + f / (2 rho): the correction needs the spread field only
                P.interpolate(field, k.none, k.i0, k.wts, zp, k.Uf, k.none_out)

    def force(self, fluid, x, v, w, rho=1.0, residual=True):
        """Fill fluid.field with the boundary force for the next stream-collide; return the
        hydrodynamic force and torque (n, 3) on the spheres (minus what was spread; host
        arrays) and the largest no-slip residual |U_s - U| after forcing (None unless residual
        is true: it costs one more interpolation)."""
        if fluid.force_mode != "field":
            raise ValueError("the fluid needs a force field (Fluid(force_field=True)) for the immersed boundary")
        if self.blocks:
            return self._force_by_backend(fluid, x, v, w, rho, residual)
        self.backend_step = False
        self._allocate(len(x), fluid)
        B, k = self.B, self.work
        P = B.points
        x, v, w = B.to_device(x), B.to_device(v), B.to_device(w)
        zp = fluid.z_periodic
        P.surface_state(x, v, w, self.normals_d, self.a_g, k.X, k.Us)
        P.support_weights(k.X, self.kind, k.i0, k.wts)
        planes = P.plane_order(k.i0, self.m, fluid.nz, zp)
        # the previous step's force has been applied by the stream-collide: clear it where it
        # was spread, then mark this step's supports and compute u* there
        P.clear_marked(self.mask, fluid.field, self.aux)
        P.mark_supports(k.i0, self.m, zp, self.mask)
        P.velocity_at_marked(fluid.h, self.mask, zp, fluid.uwall, fluid.g, self.ustar)
        if self.forcing.scaled:
            # the point volumes spread and interpolated back: the row sums of the forcing
            P.spread(k.FL, self.dV, k.i0, k.wts, zp, planes, self.aux)
        P.interpolate(self.ustar, self.aux, k.i0, k.wts, zp, k.Ustar, k.rows)
        if self.forcing.scaled:
            P.row_scale(self.fraction, k.rows, k.scale)
        self._iterate(B, k, planes, zp, fluid.field, rho, residual)
        res = P.residual(k.Us, k.Ustar, k.Uf, 0.5 / rho) if residual else None
        P.sphere_totals(k.FL, self.dV, self.normals_d, self.a_g, self.F_d, self.T_d)
        return np.array(B.to_host(self.F_d)), np.array(B.to_host(self.T_d)), res

    def _force_by_backend(self, fluid, x, v, w, rho, residual):
        """force() by the backend's own forcing step (module docstring, 'Blocks' and 'Device'),
        which owns its work arrays and is made again when the sphere count or the grid changes
        (the point-by-point arrays are dropped: the next reference step makes its own)."""
        key = (len(x), fluid.nz, fluid.ny, fluid.nx, fluid.z_periodic, id(fluid.backend), id(fluid.field))
        if self._step_key != key:
            self.step = fluid.backend.sphere_forcing(self, len(x), fluid)
            self._step_key = key
            self.B = self._n = self._grid = None
        self.backend_step = True
        return self.step.force(fluid, np.asarray(x), np.asarray(v), np.asarray(w), rho, residual)


@dataclass
class _Work:
    """The point-by-point forcing's arrays for N points (the reference's; a backend's forcing
    step owns its own): positions, surface velocities, interpolated u* and forced velocity,
    accumulated and last point forces, supports and weights, the row-sum scale (ones for plain
    forcing) and row sums, and the empty scalar fields of an interpolation without them."""
    X: object
    Us: object
    Ustar: object
    Uf: object
    FL: object
    dF: object
    i0: object
    wts: object
    scale: object
    rows: object
    none: object
    none_out: object

    @classmethod
    def make(cls, B, N: int, m: int, scaled: bool) -> "_Work":
        vec = lambda: B.empty((N, 3))  # noqa: E731
        return cls(X=vec(), Us=vec(), Ustar=vec(), Uf=vec(), FL=vec(), dF=vec(),
                   i0=B.empty((N, 3), dtype=np.int64), wts=B.empty((N, 3, m)), scale=B.to_device(np.ones(N)),
                   rows=B.empty((N, 1 if scaled else 0)), none=B.zeros((0, 1, 1, 1)), none_out=B.zeros((0, 0)))
