"""The immersed boundary's step shaped for the GPU: the forcing of solver/ibm.py in four launches
for one row-sum-scaled pass (two more per further pass), with its work arrays and launch
configurations made once and the sphere state crossing the bus once each way.

1. `points_and_marks` (one thread per point): surface position and velocity, support and weights
   (the surface_state and support_weights of ibm.py), the point's support nodes marked in this
   step's mask and, for the row sums of the scaling, its volume spread onto this step's volumes
   field (atomics, ibm.py's spread).
2. `clear_and_ustar` (one thread per node of the planes that this step's supports or the previous
   step's can reach, found from the centres on the host: not the grid above a bed): the force
   field and the previous step's volumes cleared where the previous step spread (the other of two
   masks, cleared with them, so that it is empty when its turn to be marked comes), and u*
   computed where this step's supports reach. The volumes are two fields like the masks: a step
   spreads into its own, which the step before it left cleared, before anything is cleared.
3. `correct_spheres` (one block per sphere, its threads over its points): interpolation, row-sum
   scale and correction in one pass over each point's support (kernels/ibm.py, correct_at); on the
   last pass the block sums the force and torque on its sphere (a tree reduction in shared memory
   instead of one thread per sphere over all its points).
4. `spread` of the corrections (atomics).

The centres and velocities of the spheres go over packed in one pinned host buffer, and the force
and torque come back packed in another. Sums differ from the CPU's by round-off only: the spreading
adds with atomics, and the sphere totals are summed in a tree (tests/cuda_sim).
"""
from __future__ import annotations

import math

import numpy as np
from numba import cuda, float64, int64

from ..kernels import ibm as B
from .device import body
from .fluid import cell
from .ibm import clear_node, interpolate, mark_point, spread, spread_point, ustar_node
from .launch import TPB, blocks, walls_and_force
from .reduce import residual as host_residual, tree

SPHERE_TPB = 128  # threads per sphere in correct_spheres (a power of two: the tree reduction)

surface_point = body(B.surface_point)
support_point = body(B.support_point)
correct_at = body(B.correct_at)
point_moment = body(B.point_moment)


@cuda.jit
def points_and_marks(state, normals, radius, kind, z_periodic, X, Us, i0, wts, mask, dV, volumes):
    """Per point: position and rigid-body velocity (state: the spheres' x, v, w packed, (ns, 9)),
    first support node and weights, mask = 1 on its support's nodes (the mask must be empty) and,
    where volumes has a component, the point's volume dV delta spread onto it with atomics (for
    the row sums of the scaling; volumes must be empty: the step's own of two, module docstring)."""
    n = normals.shape[0]
    L = cuda.grid(1)
    if L >= X.shape[0]:
        return
    s = L // n
    surface_point(s, L - s * n, L, state[:, 0:3], state[:, 3:6], state[:, 6:9], normals, radius, X, Us)
    support_point(L, X, kind, i0, wts)
    mark_point(L, i0, wts.shape[2], z_periodic, mask)
    if volumes.shape[0] > 0:
        nz, ny, nx = mask.shape
        ii = cuda.local.array(4, int64)
        jj = cuda.local.array(4, int64)
        spread_point(L, X, dV, 1, i0, wts, wts.shape[2], nx, ny, nz, z_periodic, 0, nz, ii, jj, volumes)


@cuda.jit
def clear_and_ustar(h, z0, z1, prev, cur, field, aux, z_periodic, ubx, uby, utx, uty, gx, gy, gz, ustar):
    """Per node of the planes z0..z1 (those both steps' supports can reach): where the previous
    step spread (prev), field = aux = prev = 0; where this step's supports reach (cur), u*
    (ibm.py, ustar_node)."""
    nq, nz, ny, nx = h.shape
    i = cuda.grid(1) + z0 * nx * ny
    if i >= (z1 + 1) * nx * ny:
        return
    x, y, z = cell(i, nx, ny)
    if prev[z, y, x]:
        clear_node(x, y, z, prev, field, aux)
    if cur[z, y, x]:
        ustar_node(h, x, y, z, z_periodic, ubx, uby, utx, uty, gx, gy, gz, ustar)


@cuda.jit
def correct_spheres(src, aux, first, last, z_periodic, i0, wts, Us, Ustar, Uf, scale, fraction, half_inv_rho,
                    two_rho, FL, dF, dV, normals, radius, FT):
    """One forcing pass, a block per sphere (module docstring): correct_at at each of the sphere's
    points; with `last`, FT[s] = (F, T) on the sphere, minus the sum of what its points spread."""
    s = cuda.blockIdx.x
    t = cuda.threadIdx.x
    n = normals.shape[0]
    nz, ny, nx = src.shape[1], src.shape[2], src.shape[3]
    m = wts.shape[2]
    na = aux.shape[0] if first else 0
    ii = cuda.local.array(4, int64)
    jj = cuda.local.array(4, int64)
    kk = cuda.local.array(4, int64)
    a0 = a1 = a2 = a3 = a4 = a5 = 0.0
    for p in range(t, n, SPHERE_TPB):
        L = s * n + p
        correct_at(L, first, src, aux, na, i0, wts, m, nx, ny, nz, z_periodic, ii, jj, kk, Us, Ustar, Uf, scale,
                   fraction, half_inv_rho, two_rho, FL, dF)
        if last:
            g0, g1, g2, m0, m1, m2 = point_moment(L, p, FL, dV, normals, radius)
            a0 += g0
            a1 += g1
            a2 += g2
            a3 += m0
            a4 += m1
            a5 += m2
    if not last:
        return
    part = cuda.shared.array((6, SPHERE_TPB), float64)
    part[0, t] = a0
    part[1, t] = a1
    part[2, t] = a2
    part[3, t] = a3
    part[4, t] = a4
    part[5, t] = a5
    cuda.syncthreads()
    tree(part, t, SPHERE_TPB, 6, -1)
    if t == 0:
        for c in range(6):
            FT[s, c] = -part[c, 0]


class DeviceForcing:
    """The forcing of `boundary` (a solver.ibm.SphereBoundary) for n_spheres on `fluid`'s grid:
    the device's work arrays, the two masks, the pinned buffers of the sphere state and of the
    force and torque, and the configured launches (module docstring); `force` is the boundary's."""

    # its launches, each kept configured as an attribute of that name (the bench times them)
    KERNELS = ("points_and_marks", "clear_and_ustar", "spread", "correct_spheres", "interpolate")

    def __init__(self, boundary, n_spheres: int, fluid):
        bd = boundary
        self.bd = bd
        N = n_spheres * len(bd.normals)
        shape = (fluid.nz, fluid.ny, fluid.nx)
        dev = cuda.device_array
        self.normals = cuda.to_device(np.ascontiguousarray(bd.normals))
        self.X, self.Us, self.Ustar, self.Uf, self.FL, self.dF = (dev((N, 3)) for _ in range(6))
        self.i0 = dev((N, 3), dtype=np.int64)
        self.wts = dev((N, 3, bd.m))
        self.scale = cuda.to_device(np.ones(N))
        self.masks = [cuda.to_device(np.zeros(shape, dtype=np.uint8)) for _ in range(2)]
        self.ustar = cuda.to_device(np.zeros((3,) + shape))
        # the spread point volumes of the row-sum scaling, two like the masks: a step spreads into
        # its own while the other, the previous step's, is cleared where that step's mask is set
        self.auxs = [cuda.to_device(np.zeros((1 if bd.forcing.scaled else 0,) + shape)) for _ in range(2)]
        self.none = cuda.to_device(np.zeros((0, 1, 1, 1)))
        self.none_out = cuda.to_device(np.zeros((0, 0)))
        self.state_h = cuda.pinned_array((n_spheres, 9))
        self.state = dev((n_spheres, 9))
        self.FT_h = cuda.pinned_array((n_spheres, 6))
        self.FT = dev((n_spheres, 6))
        self.stream = cuda.stream()
        st = self.stream
        self.points_and_marks = points_and_marks[blocks(N), TPB, st]
        self._clear_and_ustar = {}  # its launch per number of planes, each configured once
        self.clear_and_ustar = self._clear_and_ustar_planes
        self.plane_cells = fluid.nx * fluid.ny
        self.planes_prev = None
        self.spread = spread[blocks(N), TPB, st]
        self.correct_spheres = correct_spheres[n_spheres, SPHERE_TPB, st]
        self.interpolate = interpolate[blocks(N), TPB, st]
        self.turn = 0
        fluid.backend.copy_into(fluid.field, 0.0)  # what an earlier forcing spread is not in the masks

    def planes(self, x, nz, z_periodic):
        """The planes z0..z1 that this step's supports or the previous step's can reach, from the
        centres on the host: a surface point lies within a_g of its sphere's centre and its
        support within m nodes of the point, so no node outside [min z - a_g - m, max z + a_g + m]
        is marked now or was marked then; above a bed the grid is not scanned. All planes where
        supports wrap through a periodic z."""
        if z_periodic or len(x) == 0:
            return 0, nz - 1
        reach = self.bd.a_g + self.bd.m
        now = (max(0, int(math.floor(float(x[:, 2].min()) - reach))), min(nz - 1, int(math.ceil(float(x[:, 2].max()) + reach))))
        before = self.planes_prev or now
        self.planes_prev = now
        return min(now[0], before[0]), max(now[1], before[1])

    def _clear_and_ustar_planes(self, h, z0, z1, *args):
        """clear_and_ustar over the planes z0..z1, its launch configured once per number of planes."""
        n = (z1 - z0 + 1) * self.plane_cells
        if n not in self._clear_and_ustar:
            self._clear_and_ustar[n] = clear_and_ustar[blocks(n), TPB, self.stream]
        self._clear_and_ustar[n](h, z0, z1, *args)

    def force(self, fluid, x, v, w, rho, residual):
        """solver.ibm.SphereBoundary.force on the device: F, T (host arrays) and the residual."""
        bd, st = self.bd, self.stream
        zp = bool(fluid.z_periodic)
        self.state_h[:, 0:3] = x
        self.state_h[:, 3:6] = v
        self.state_h[:, 6:9] = w
        self.state.copy_to_device(self.state_h, stream=st)
        cur, prev = self.masks[self.turn], self.masks[1 - self.turn]
        aux, aux_prev = self.auxs[self.turn], self.auxs[1 - self.turn]
        self.turn = 1 - self.turn
        self.points_and_marks(self.state, self.normals, float(bd.a_g), int(bd.kind), zp, self.X, self.Us, self.i0, self.wts,
                              cur, float(bd.dV), aux)
        z0, z1 = self.planes(x, fluid.nz, zp)
        self.clear_and_ustar(fluid.h, z0, z1, prev, cur, fluid.field, aux_prev, zp, *walls_and_force(fluid.uwall, fluid.g),
                             self.ustar)
        for it in range(bd.iterations):
            first, last = it == 0, it == bd.iterations - 1
            self.correct_spheres(self.ustar if first else fluid.field, aux, first, last, zp, self.i0, self.wts, self.Us,
                           self.Ustar, self.Uf, self.scale, float(bd.fraction), 0.5 / rho, 2.0 * rho, self.FL,
                           self.dF, float(bd.dV), self.normals, float(bd.a_g), self.FT)
            self.spread(self.dF, float(bd.dV), self.i0, self.wts, zp, fluid.field)
        self.FT.copy_to_host(self.FT_h, stream=st)
        res = None
        if residual:
            self.interpolate(fluid.field, self.none, self.i0, self.wts, zp, self.Uf, self.none_out)
            st.synchronize()
            res = host_residual(self.Us, self.Ustar, self.Uf, 0.5 / rho)
        st.synchronize()
        return self.FT_h[:, 0:3].copy(), self.FT_h[:, 3:6].copy(), res
