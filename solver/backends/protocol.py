"""What a backend is: the operations the models (solver/fluid.py, solver/ibm.py) ask of it, each
coarse enough that a target lays out its own work (the CPU its slabs and row buffers, a GPU its
launches and streams). `CpuBackend` (cpu/) and `CudaBackend` (cuda/) implement it;
tests/unit/backends/test_protocol.py checks that both have every operation, with these signatures,
and that their `points` are PointKernels.

Arrays are the backend's (numpy arrays on the CPU, device arrays on a GPU); the lattice is
h[q, z, y, x] = f_q - w_q, x contiguous (solver/backends/cpu/fluid.py).
"""
from __future__ import annotations

from typing import Any, Callable, Protocol, runtime_checkable


@runtime_checkable
class SphereForcing(Protocol):
    """The immersed boundary's step for one sphere count and grid, owning its work arrays."""

    def force(self, fluid, x, v, w, rho: float, residual: bool) -> tuple[Any, Any, float | None]:
        """Fill fluid.field with the boundary force for the next stream-collide from the spheres'
        centres, velocities and angular velocities (host arrays (n, 3)); return the force and
        torque on them (host arrays) and the no-slip residual (when asked)."""


@runtime_checkable
class PointKernels(Protocol):
    """The immersed boundary one operation over all points (or all nodes) at a time: the
    reference against which each backend's SphereForcing is tested, and the body of the virtual
    mass (SphereBoundary.constraint_inertia). Its work arrays are the caller's, except the
    ordering that lets a target spread without races: plane_order returns it in the target's
    own form (the CPU's points by support plane; nothing on a GPU, whose spread adds with
    atomics) and spread takes it back."""

    def surface_state(self, xc, vc, wc, normals, radius, X, Us) -> None: ...
    def support_weights(self, X, kind, i0, wts) -> None: ...
    def plane_order(self, i0, m, nz, z_periodic) -> Any: ...
    def clear_marked(self, mask, field, aux) -> None: ...
    def mark_supports(self, i0, m, z_periodic, mask) -> None: ...
    def velocity_at_marked(self, h, mask, z_periodic, uwall, g, u_out) -> None: ...
    def spread(self, F, dV, i0, wts, z_periodic, planes, field) -> None: ...
    def interpolate(self, u, aux, i0, wts, z_periodic, out, out_aux) -> None: ...
    def correction(self, Us, Ustar, Uf, half_inv_rho, two_rho, scale, FL, dF) -> None: ...
    def sphere_totals(self, FL, dV, normals, radius, F, T) -> None: ...
    def row_scale(self, fraction, rows, scale) -> None: ...
    def residual(self, Us, Ustar, Uf, half_inv_rho) -> float: ...


@runtime_checkable
class Backend(Protocol):
    name: str

    # arrays
    def empty(self, shape, dtype=...) -> Any: ...
    def zeros(self, shape, dtype=...) -> Any: ...
    def lattice(self, shape, dtype=...) -> Any: ...  # the populations (nq, nz, ny, nx), uninitialised
    def to_device(self, a, dtype=...) -> Any: ...
    def to_host(self, a) -> Any: ...
    def copy_into(self, dst, src) -> None: ...
    def synchronize(self) -> None: ...
    def describe(self) -> str: ...

    # the fluid
    def stream_collide(self, shape, force: str, dtype: str, omega_p: float, omega_m: float) -> Callable:
        """The step h_in -> h_out, specialised (kernels/trt.py): called (h_in, h_out, z_periodic,
        uwall, g, field)."""
    def moments(self, h, z_periodic, uwall, g, use_field, field, rho, u) -> None: ...
    def equilibrium(self, rho, u, h) -> None: ...

    # reductions
    def stability(self, rho, u, umax) -> int: ...
    def total(self, h) -> float: ...
    def sample(self, h, rho, u, solid) -> dict:
        """What a run records of the fluid at one moment, reduced where the lattice lives (a GPU
        returns kilobytes): h_total (the sum of h: the mass less the cell count), energy
        (1/2 sum rho |u|^2), umax (the largest |u|, NaN if any is), mom (sum rho u, (3,)), and per
        z-plane the means ux, uy, rho_z; with solid (a host uint8 [z, y, x] mask, 1 inside a
        sphere) also ux_interstitial, the plane means of u_x over the cells where solid == 0 (NaN
        where none). Host floats and arrays."""
    def y_plane(self, rho, u, j) -> tuple[Any, Any]:
        """(rho[:, j, :], u[:, :, j, :]) as host copies."""

    # the immersed boundary: the runs' forcing step, owning its work arrays and their layout
    def sphere_forcing(self, boundary, n_spheres: int, fluid) -> SphereForcing: ...

    # the point-by-point operations of the forcing's reference (solver/ibm.py: blocks=False)
    points: PointKernels
