"""The D3Q19 lattice-Boltzmann fluid: state, parameters and the order of kernel calls.

Method (paper Sec. III uses Somers' scheme; see solver/backends/kernels/trt.py for why we use TRT):
two-relaxation-time collision (Ginzburg et al. 2008) with magic parameter Lambda = 3/16 by
default, or BGK; Guo et al. (2002) second-order forcing; halfway bounce-back walls at z = 0 and
z = nz with Ladd's moving-wall term; periodic in x and y. Cell (i, j, k) has its centre at
(i + 1/2, j + 1/2, k + 1/2), so the walls lie at z = 0 and z = nz exactly.

Every array of the lattice (populations, force field, moments) lives where the backend computes
(solver/backends/: the host for cpu, the GPU for cuda); `macroscopic` returns host copies, and
`populations` / `load_populations` carry the state to the host and back for checkpoints.
"""
from __future__ import annotations

import math

import numpy as np

from . import units
from .config.enums import Collision
from .config.schema import default_of
from .errors import InstabilityError
from .backends import get_backend


class Fluid:
    def __init__(self, shape, nu, collision=None, magic=None, dtype=None,
                 z_periodic=False, wall_velocity_bottom=None, wall_velocity_top=None,
                 body_force=None, force_field=False, backend=None):
        """A D3Q19 fluid on shape = (nx, ny, nz); what is left out takes the scene schema's
        default (fluid.collision, fluid.magic, fluid.dtype, walls.*.velocity, body_force,
        run.backend)."""
        def given(value, key):
            return default_of(key) if value is None else value

        collision = given(collision, "fluid.collision")
        magic = given(magic, "fluid.magic")
        dtype = given(dtype, "fluid.dtype")
        wall_velocity_bottom = given(wall_velocity_bottom, "walls.bottom.velocity")
        wall_velocity_top = given(wall_velocity_top, "walls.top.velocity")
        body_force = given(body_force, "body_force")
        backend = given(backend, "run.backend")
        self.nx, self.ny, self.nz = (int(n) for n in shape)
        self.shape = (self.nx, self.ny, self.nz)
        self.nu = float(nu)
        self.tau = units.tau_from_nu(nu)
        if Collision(collision) is Collision.BGK:
            self.tau_minus = self.tau
        else:
            self.tau_minus = units.trt_tau_minus(self.tau, magic)
        self.collision = collision
        self.magic = (self.tau - 0.5) * (self.tau_minus - 0.5)
        self.omega_p = 1.0 / self.tau
        self.omega_m = 1.0 / self.tau_minus
        self.dtype = np.dtype(dtype).name
        self.z_periodic = bool(z_periodic)
        self.uwall = np.array([[*wall_velocity_bottom, 0.0], [*wall_velocity_top, 0.0]], dtype=np.float64)
        self.g = np.asarray(body_force, dtype=np.float64).copy()
        self.backend = get_backend(backend)
        # A force field is allocated only when a model needs it (the immersed boundary);
        # without one, and without a body force, the generated kernel has no forcing terms.
        if force_field:
            self.force_mode = "field"
            self.field = self.backend.zeros((3, self.nz, self.ny, self.nx))
        else:
            self.force_mode = "uniform" if np.any(self.g != 0) else "none"
            self.field = self.backend.zeros((3, 1, 1, 1))
        q_shape = (19, self.nz, self.ny, self.nx)
        self.h = self.backend.lattice(q_shape, self.dtype)
        self.h_next = self.backend.lattice(q_shape, self.dtype)
        self._kernel = self.backend.stream_collide(self.shape, self.force_mode, self.dtype,
                                                   self.omega_p, self.omega_m)
        self._rho = None
        self._u = None
        self.time = 0
        self.initialize()
        # compile (or load from the disk cache) now, so that run time and MLUPS measure steps only
        self._kernel(self.h, self.h_next, self.z_periodic, self.uwall, self.g, self.field)

    # ------------------------------------------------------------------ state
    def initialize(self, rho=None, u=None):
        """Equilibrium populations at density rho (default 1) and velocity u (default 0)."""
        nz, ny, nx = self.nz, self.ny, self.nx
        rho = np.ones((nz, ny, nx)) if rho is None else np.asarray(rho, dtype=np.float64)
        u = np.zeros((3, nz, ny, nx)) if u is None else np.asarray(u, dtype=np.float64)
        self.backend.equilibrium(self.backend.to_device(rho), self.backend.to_device(u), self.h)
        self.time = 0

    def step(self, n: int = 1):
        k = self._kernel
        for _ in range(n):
            k(self.h, self.h_next, self.z_periodic, self.uwall, self.g, self.field)
            self.h, self.h_next = self.h_next, self.h
            self.time += 1

    def _moments(self):
        """(rho, u) on the backend's memory (see macroscopic)."""
        if self._rho is None:
            self._rho = self.backend.empty((self.nz, self.ny, self.nx))
            self._u = self.backend.empty((3, self.nz, self.ny, self.nx))
        use_field = self.force_mode == "field"
        self.backend.moments(self.h, self.z_periodic, self.uwall, self.g, use_field, self.field,
                             self._rho, self._u)
        return self._rho, self._u

    def macroscopic(self):
        """(rho[z, y, x], u[3, z, y, x]) at the current time, u with the Guo half-force shift, on
        the host (the same arrays on the cpu backend, copies on cuda)."""
        rho, u = self._moments()
        return self.backend.to_host(rho), self.backend.to_host(u)

    def sample(self, solid=None) -> dict:
        """What a run records of the fluid at the current time (solver/run/recorder.py), reduced by
        the backend where the lattice lives (backends/protocol.py: Backend.sample): mass (as
        mass()), energy, umax, mom, the plane means ux, uy, rho_z and, with a solid mask,
        ux_interstitial."""
        out = self.backend.sample(self.h, *self._moments(), solid)
        out["mass"] = float(self.nx * self.ny * self.nz + out.pop("h_total"))
        return out

    def y_plane(self, j: int):
        """(rho[:, j, :], u[:, :, j, :]) at the current time, as macroscopic() gives them, on the host."""
        return self.backend.y_plane(*self._moments(), j)

    def populations(self) -> np.ndarray:
        """The stored (post-collision, f - w) populations on the host: what a checkpoint keeps."""
        return self.backend.to_host(self.h)

    def load_populations(self, h) -> None:
        self.backend.copy_into(self.h, h)

    def mass(self) -> float:
        """Total mass sum(rho) of the stored populations (streaming and bounce-back move
        populations without creating or destroying any, so this is conserved)."""
        return float(self.nx * self.ny * self.nz + self.backend.total(self.h))

    def check_stability(self, mach_abort: float):
        umax = mach_abort * units.CS
        bad = self.backend.stability(*self._moments(), umax)
        if bad:
            rho, u = self.macroscopic()
            finite = np.isfinite(rho).all() and np.isfinite(u).all()
            if not finite:
                cause = f"non-finite density or velocity in {bad} cells"
            else:
                peak = float(np.sqrt((u * u).sum(axis=0)).max())
                cause = (f"Mach number {units.mach(peak):.3g} exceeds limits.mach_abort = {mach_abort} "
                         f"in {bad} cells" if peak > umax else f"non-positive density in {bad} cells")
            raise InstabilityError(self.time, cause)


def from_scene(scene: dict, force_field: bool = False) -> Fluid:
    d = scene["domain"]
    f = scene["fluid"]
    return Fluid(
        (d["nx"], d["ny"], d["nz"]), f["nu"], f["collision"], f["magic"], f["dtype"],
        z_periodic=scene["boundaries"]["z"] == "periodic",
        wall_velocity_bottom=scene["walls"]["bottom"]["velocity"],
        wall_velocity_top=scene["walls"]["top"]["velocity"],
        body_force=scene["body_force"], force_field=force_field, backend=scene["run"]["backend"])


def initial_fields(scene: dict):
    """(rho, u) of the scene's initial condition."""
    d = scene["domain"]
    nx, ny, nz = d["nx"], d["ny"], d["nz"]
    init = scene["initial"]
    rho = np.ones((nz, ny, nx))
    u = np.zeros((3, nz, ny, nx))
    if init["kind"] == "taylor_green":
        # u = U sin(kx) cos(kz), w = -U cos(kx) sin(kz), p = rho U^2/4 (cos 2kx + cos 2kz):
        # the 2-D Taylor-Green vortex in the x-z plane, with its pressure so no acoustic
        # transient is launched (rho = 1 + p / c_s^2).
        U = init["amplitude"]
        k = 2 * math.pi / nx
        x = np.arange(nx) + 0.5
        z = np.arange(nz) + 0.5
        X, Z = np.meshgrid(x, z)  # (nz, nx)
        u[0] = (U * np.sin(k * X) * np.cos(k * Z))[:, None, :]
        u[2] = (-U * np.cos(k * X) * np.sin(k * Z))[:, None, :]
        p = U * U / 4 * (np.cos(2 * k * X) + np.cos(2 * k * Z))
        rho[:] = (1.0 + p / units.CS2)[:, None, :]
    elif init["kind"] == "shear":
        # linear profile between the wall velocities (walls at z = 0 and z = nz)
        ub = np.array(scene["walls"]["bottom"]["velocity"])
        ut = np.array(scene["walls"]["top"]["velocity"])
        s = (np.arange(nz) + 0.5) / nz
        for d in range(2):
            u[d] = (ub[d] + (ut[d] - ub[d]) * s)[:, None, None]
    elif init["kind"] == "random":
        rng = np.random.default_rng(init["seed"])
        rho += init["amplitude"] * (rng.random((nz, ny, nx)) - 0.5)
    return rho, u
