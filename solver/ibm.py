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

The kernels (solver/kernels/ibm.py) work on the supports only: u* is computed at the nodes the
points can reach and the force field is cleared only where the previous step spread.
"""
from __future__ import annotations

import math

import numba
import numpy as np

from .config.settings import Forcing
from .kernels import ibm as K
from .kernels.ibm import delta1  # noqa: F401  (the kernels' 1-D delta, for tests and docs)
from .surface import surface_points


class SphereBoundary:
    """Surface points of a set of equal spheres and the direct-forcing step on a Fluid.

    Work arrays are sized on the first call and reused, so a step allocates nothing of the
    size of the lattice or of the point set."""

    def __init__(self, a_g: float, forcing: Forcing):
        """Surface points of spheres of input radius a_g, forced as `forcing` says (a validated
        particles.ibm section: Forcing.from_section)."""
        self.forcing = forcing
        self.scaling = forcing.scaling
        self.fraction = forcing.fraction
        self.a_g = float(a_g)
        self.normals, self.dV = surface_points(a_g, forcing.spacing)
        self.kind = forcing.delta.code
        self.m = forcing.delta.support
        self.iterations = forcing.iterations
        self._n = None
        self._grid = None
        # no scalar fields to interpolate beside the velocity
        self._none = np.zeros((0, 1, 1, 1))
        self._none_out = np.zeros((0, 0))

    def _allocate(self, n_spheres, fluid):
        N = n_spheres * len(self.normals)
        if self._n != n_spheres:
            self.X = np.empty((N, 3))
            self.Us = np.empty((N, 3))
            self.Ustar = np.empty((N, 3))
            self.Uf = np.empty((N, 3))
            self.FL = np.empty((N, 3))
            self.dF = np.empty((N, 3))
            self.i0 = np.empty((N, 3), dtype=np.int64)
            self.wts = np.empty((N, 3, self.m))
            self.order = np.empty(N, dtype=np.int64)
            # plain forcing scales every point by 1; row-sum scaling fills this each step
            self.scale = np.ones(N)
            self.rows = np.empty((N, 1 if self.forcing.scaled else 0))
            self._n = n_spheres
        grid = (fluid.nz, fluid.ny, fluid.nx, fluid.z_periodic)
        if self._grid != grid:
            nb = fluid.nz if fluid.z_periodic else fluid.nz + self.m - 1
            self.starts = np.empty(nb + 1, dtype=np.int64)
            self.mask = np.zeros((fluid.nz, fluid.ny, fluid.nx), dtype=np.uint8)
            self.ustar = np.zeros((3, fluid.nz, fluid.ny, fluid.nx))
            # the spread point volumes, only where the scaling needs them
            self.aux = np.zeros((1 if self.forcing.scaled else 0, fluid.nz, fluid.ny, fluid.nx))
            fluid.field[:] = 0.0
            self._grid = grid

    def constraint_inertia(self, rho=1.0):
        """Mass m_s and moment of inertia I_s with which the forcing resists a change of the
        surface velocity: the force (torque) on a sphere in fluid at rest moving at unit
        velocity (angular velocity) is -m_s (-I_s). The forcing drives the fluid near the
        surface to the new surface velocity within one step, so the next step's force carries
        the reaction -m_s du_p; solver/particles/spheres.py treats that part implicitly (virtual mass).
        Computed once, on one sphere in a periodic box at rest, with this boundary's points,
        kernel and iterations."""
        n = int(math.ceil(2 * self.a_g + 2 * self.m + 4))
        N = len(self.normals)
        x = np.full((1, 3), n / 2.0 + 0.237)  # off the lattice symmetry points
        X = np.empty((N, 3))
        Us = np.empty((N, 3))
        i0 = np.empty((N, 3), dtype=np.int64)
        wts = np.empty((N, 3, self.m))
        order = np.empty(N, dtype=np.int64)
        starts = np.empty(n + 1, dtype=np.int64)
        out = []
        for v, w in (((1.0, 0.0, 0.0), (0.0, 0.0, 0.0)), ((0.0, 0.0, 0.0), (0.0, 1.0, 0.0))):
            K.surface_state(x, np.array([v]), np.array([w]), self.normals, self.a_g, X, Us)
            K.support_weights(X, self.kind, i0, wts)
            K.bucket_by_plane(i0, self.m, n, True, order, starts)
            field = np.zeros((3, n, n, n))
            FL = np.empty((N, 3))
            scale = np.ones(N)
            if self.forcing.scaled:
                aux, rows = np.zeros((1, n, n, n)), np.empty((N, 1))
                K.spread(FL, self.dV, i0, wts, True, order, starts, aux, numba.get_num_threads())
                K.interpolate(field, aux, i0, wts, True, np.empty((N, 3)), rows)
                self._row_scale(rows, scale)
            self._iterate(Us, np.zeros((N, 3)), np.empty((N, 3)), FL, np.empty((N, 3)), i0, wts, True, order,
                          starts, field, rho, False, scale)
            F = np.empty((1, 3))
            T = np.empty((1, 3))
            K.sphere_totals(FL, self.dV, self.normals, self.a_g, F, T)
            out.append(-F[0, 0] if v[0] else -T[0, 1])
        return out[0], out[1]

    def _row_scale(self, rows, scale):
        """s_L = fraction / (M 1)_L from the interpolated point volumes (module docstring)."""
        np.divide(self.fraction, rows[:, 0], out=scale)

    def _iterate(self, Us, Ustar, Uf, FL, dF, i0, wts, zp, order, starts, field, rho, interpolate_last, scale):
        """The direct-forcing iterations (Luo et al. 2007): FL accumulates the point forces,
        field the spread force; Uf ends as the interpolated field after the last spread when
        interpolate_last (for the residual), after the one before otherwise. Each correction
        is scaled by the point's s_L (module docstring)."""
        FL[:] = 0.0
        Uf[:] = 0.0
        for it in range(self.iterations):
            K.correction(Us, Ustar, Uf, 0.5 / rho, 2.0 * rho, scale, FL, dF)
            K.spread(dF, self.dV, i0, wts, zp, order, starts, field, numba.get_num_threads())
            if it < self.iterations - 1 or interpolate_last:
                # u = u* + f / (2 rho): the correction needs the spread field only
                K.interpolate(field, self._none, i0, wts, zp, Uf, self._none_out)

    def force(self, fluid, x, v, w, rho=1.0, residual=True):
        """Fill fluid.field with the boundary force for the next stream-collide; return the
        hydrodynamic force and torque (n, 3) on the spheres (minus what was spread) and the
        largest no-slip residual |U_s - U| after forcing (None unless residual is true: it
        costs one more interpolation)."""
        if fluid.force_mode != "field":
            raise ValueError("the fluid needs a force field (Fluid(force_field=True)) for the immersed boundary")
        x = np.ascontiguousarray(x, dtype=np.float64)
        v = np.ascontiguousarray(v, dtype=np.float64)
        w = np.ascontiguousarray(w, dtype=np.float64)
        self._allocate(len(x), fluid)
        zp = fluid.z_periodic
        K.surface_state(x, v, w, self.normals, self.a_g, self.X, self.Us)
        K.support_weights(self.X, self.kind, self.i0, self.wts)
        K.bucket_by_plane(self.i0, self.m, fluid.nz, zp, self.order, self.starts)
        # the previous step's force has been applied by the stream-collide: clear it where it
        # was spread, then mark this step's supports and compute u* there
        K.clear_marked(self.mask, fluid.field, self.aux, numba.get_num_threads())
        K.mark_supports(self.i0, self.m, zp, self.mask)
        K.velocity_at_marked(fluid.h, self.mask, zp, fluid.uwall, fluid.g, self.ustar, numba.get_num_threads())
        if self.forcing.scaled:
            # the point volumes spread and interpolated back: the row sums of the forcing
            K.spread(self.FL, self.dV, self.i0, self.wts, zp, self.order, self.starts, self.aux,
                     numba.get_num_threads())
        K.interpolate(self.ustar, self.aux, self.i0, self.wts, zp, self.Ustar, self.rows)
        if self.forcing.scaled:
            self._row_scale(self.rows, self.scale)
        self._iterate(self.Us, self.Ustar, self.Uf, self.FL, self.dF, self.i0, self.wts, zp, self.order,
                      self.starts, fluid.field, rho, residual, self.scale)
        res = None
        if residual:
            res = float(np.abs(self.Us - (self.Ustar + self.Uf * (0.5 / rho))).max())
        F = np.empty_like(x)
        T = np.empty_like(x)
        K.sphere_totals(self.FL, self.dV, self.normals, self.a_g, F, T)
        return F, T, res
