"""The immersed boundary's step on the CPU: the forcing of solver/ibm.py on per-sphere blocks
(the kernels: ibm_blocks.py), with its work arrays made once for a sphere count and a grid.
Four parallel regions a step for one forcing pass, two more for each further pass:

1. `ibm_points` (per sphere): the points, their supports and weights, each sphere's box and its
   points in the order of their support's first plane, stored in that order for the kernels
   below (a glued sphere keeps what it had);
2. the spheres bucketed by their box's first plane, as the points are by their support's (a box
   being a support of bn planes), so that a plane finds the boxes that may cover it, and the
   x-range of each lattice row the boxes cover (serial, small);
3. `ibm_prepare` (per slab of planes): the field cleared on the rows the previous step covered,
   the point volumes spread, u* on the rows this step covers;
4. `ibm_correct` (per sphere): interpolation, correction, force and torque;
5. `ibm_spread` (per slab): the corrections spread.
"""
from __future__ import annotations

import numba
import numpy as np

from . import ibm as K
from . import ibm_blocks as KB
from . import reduce


class BlockForcing:
    """The forcing of `boundary` (a solver.ibm.SphereBoundary) for n_spheres on `fluid`'s grid
    (module docstring); `force` is the boundary's."""

    # its kernels, each a method (the bench times them one by one)
    KERNELS = ("ibm_points", "bucket_by_plane", "ibm_cover_rows", "ibm_prepare", "ibm_correct", "ibm_spread")

    def __init__(self, boundary, n_spheres: int, fluid):
        bd = self.bd = boundary
        N = n_spheres * len(bd.normals)
        nz, ny, nx = fluid.nz, fluid.ny, fluid.nx
        self.normals = np.ascontiguousarray(bd.normals, dtype=np.float64)
        self.X, self.Us, self.Ustar, self.Uf, self.FL, self.dF = (np.empty((N, 3)) for _ in range(6))
        self.i0 = np.empty((N, 3), dtype=np.int64)
        self.wts = np.empty((N, 3, bd.m))
        # every per-point array is by slot, a sphere's points in the order of their support's first
        # plane (ibm_points): the point of each slot
        self.porder = np.empty(N, dtype=np.int64)
        self.scale = np.ones(N)  # plain forcing scales every point by 1; row-sum scaling fills it each step
        self.F = np.empty((n_spheres, 3))
        self.T = np.empty((n_spheres, 3))
        bn = self.bn = KB.block_size(bd.a_g, bd.m)
        self.origin = np.zeros((n_spheres, 3), dtype=np.int64)
        self.extent = np.zeros((n_spheres, 3), dtype=np.int64)
        self.sorder = np.empty(n_spheres, dtype=np.int64)
        self.sstarts = np.empty((nz if fluid.z_periodic else nz + bn - 1) + 1, dtype=np.int64)
        self.pstart = np.zeros((n_spheres, bn + 1), dtype=np.int64)
        # position and velocities of each sphere at the last step (unchanged: reuse its points)
        self.last_state = np.full((n_spheres, 9), np.nan)
        # u* as records of four doubles a node: its components and the spread volume (ibm_blocks)
        self.ustar = np.zeros((nz, ny, nx, 4))
        # the spread point volumes, only where the scaling needs them
        self.aux = np.zeros((1 if bd.forcing.scaled else 0, nz, ny, nx))
        # the x-range of each lattice row the previous step's boxes covered, and this step's (all
        # uncovered: lo = nx >= hi = 0)
        self.rows_covered = []
        for _ in range(2):
            r = np.zeros((2, nz, ny), dtype=np.int64)
            r[0] = nx
            self.rows_covered.append(r)
        # no scalar fields to interpolate beside the velocity (the residual's interpolation)
        self.none, self.none_out = np.zeros((0, 1, 1, 1)), np.zeros((0, 0))
        fluid.field[...] = 0.0  # what an earlier forcing spread lies outside these rows

    # ------------------------------------------------------------------ the kernels
    def ibm_points(self, *args) -> int:
        return KB.points_and_boxes(*args, numba.get_num_threads())

    def bucket_by_plane(self, *args):
        K.bucket_by_plane(*args)

    def ibm_cover_rows(self, *args):
        KB.cover_rows(*args)

    def ibm_prepare(self, h, prev, cur, field, aux, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn,
                    uwall, g, ustar):
        nt = numba.get_num_threads()
        KB.prepare_slabs(h, prev, cur, field, aux, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn,
                         uwall, g, ustar, KB.slab_width(field.shape[1], bn, z_periodic, nt), nt)

    def ibm_correct(self, *args):
        KB.correct(*args, numba.get_num_threads())

    def ibm_spread(self, F_, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn, field):
        nt = numba.get_num_threads()
        KB.spread_slabs(F_, dV, i0, wts, pstart, origin, extent, order, starts, z_periodic, bn, field,
                        KB.slab_width(field.shape[1], bn, z_periodic, nt), nt)

    def by_point(self, a: np.ndarray) -> np.ndarray:
        """A per-point array of the step (by slot) in the points' own order, L = s n + p."""
        out = np.empty_like(a)
        out[self.porder] = a
        return out

    # ------------------------------------------------------------------ the step
    def force(self, fluid, x, v, w, rho, residual):
        """solver.ibm.SphereBoundary.force on blocks: F, T on the spheres and the residual."""
        bd = self.bd
        zp = fluid.z_periodic
        x, v, w = (np.ascontiguousarray(a, dtype=np.float64) for a in (x, v, w))
        prev, cur = self.rows_covered
        bad = self.ibm_points(x, v, w, self.normals, bd.a_g, bd.kind, self.bn, self.X, self.Us, self.i0, self.wts,
                              self.origin, self.extent, self.porder, self.pstart, self.last_state)
        if bad:
            raise FloatingPointError(f"{bad} sphere(s) with a non-finite position or a surface beyond its block: "
                                     f"positions {x[self.extent[:, 0] == 0].tolist()[:4]}")
        self.bucket_by_plane(self.origin, self.bn, fluid.nz, zp, self.sorder, self.sstarts)
        self.ibm_cover_rows(self.origin, self.extent, fluid.nx, zp, cur)
        boxes = (self.i0, self.wts, self.pstart, self.origin, self.extent, self.sorder, self.sstarts, zp, self.bn)
        self.ibm_prepare(fluid.h, prev, cur, fluid.field, self.aux, bd.dV, *boxes, fluid.uwall, fluid.g, self.ustar)
        self.rows_covered.reverse()  # this step's rows are the next step's previous ones
        for it in range(bd.iterations):
            self.ibm_correct(fluid.field, self.ustar, self.aux, it == 0, zp, self.origin, self.extent,
                             self.i0, self.wts, self.Us, self.Ustar, self.Uf, self.scale, bd.fraction, 2.0 * rho,
                             0.5 / rho, self.FL, self.dF, self.porder, bd.dV, self.normals, bd.a_g, self.F, self.T,
                             it == bd.iterations - 1)
            self.ibm_spread(self.dF, bd.dV, *boxes, fluid.field)
        res = None
        if residual:
            # the point-by-point interpolation reads the same supports (i0, wts); the residual sums
            # over the points in their order, so what it reads leaves the slots
            K.interpolate(fluid.field, self.none, self.i0, self.wts, zp, self.Uf, self.none_out)
            res = reduce.residual(self.by_point(self.Us), self.by_point(self.Ustar), self.by_point(self.Uf), 0.5 / rho)
        return self.F.copy(), self.T.copy(), res
