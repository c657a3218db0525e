"""The run loop of a scene: initial condition, steps (solver/step.py), stability guard,
sampling, dataset.

The run stops with InstabilityError (step and cause, plus the dataset recorded so far) as soon
as a stability check finds a non-finite or too fast cell.
"""
from __future__ import annotations

import time

import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from .step import Step
from .errors import InstabilityError
from .io import provenance, variable
from .scene import dump_scene, scene_info


class Recorder:
    """Time series sampled every output.interval steps (and at step 0 and the end)."""

    def __init__(self, step: Step):
        self.step = step
        self.fl = step.fluid
        self.t, self.mass, self.energy, self.umax = [], [], [], []
        self.ux, self.uy, self.rho_z, self.mom = [], [], [], []
        self.px, self.pv, self.pw, self.pF, self.pT, self.res = [], [], [], [], [], []

    def sample(self):
        sp = self.step.spheres
        if sp is not None:
            self.px.append(sp.x.copy())
            self.pv.append(sp.v.copy())
            self.pw.append(sp.w.copy())
            self.pF.append(self.step.F.copy())
            self.pT.append(self.step.T.copy())
            self.res.append(np.nan if self.step.residual is None else self.step.residual)
        rho, u = self.fl.macroscopic()
        self.t.append(self.fl.time)
        self.mass.append(self.fl.mass())
        self.energy.append(float(0.5 * np.sum(rho * (u * u).sum(axis=0))))
        self.umax.append(float(np.sqrt((u * u).sum(axis=0)).max()))
        self.ux.append(u[0].mean(axis=(1, 2)))
        self.uy.append(u[1].mean(axis=(1, 2)))
        self.rho_z.append(rho.mean(axis=(1, 2)))
        self.mom.append((rho[None] * u).sum(axis=(1, 2, 3)))

    def dataset(self) -> xr.Dataset:
        nz = self.fl.nz
        dims = ("time", "z")
        v = "lattice spacings per time step"
        data = {
            "ux_mean": variable(dims, np.array(self.ux).reshape(-1, nz), v, "x-y averaged streamwise fluid velocity"),
            "uy_mean": variable(dims, np.array(self.uy).reshape(-1, nz), v, "x-y averaged lateral fluid velocity"),
            "rho_mean": variable(dims, np.array(self.rho_z).reshape(-1, nz), "lattice density units", "x-y averaged fluid density"),
            "mass": variable(("time",), self.mass, "lattice mass units", "total fluid mass"),
            "fluid_momentum": variable(("time", "component"), np.array(self.mom), "lattice momentum units",
                                       "total fluid momentum (sum of rho u over all cells, Guo's u)"),
            "kinetic_energy": variable(("time",), self.energy, "lattice energy units", "total fluid kinetic energy"),
            "u_max": variable(("time",), self.umax, v, "largest fluid speed in the domain"),
        }
        coords = {
            "time": variable(("time",), np.array(self.t, dtype=np.int64), "time steps", "time"),
            "z": variable(("z",), np.arange(nz) + 0.5, "lattice spacings", "height of the cell centres above the bottom wall"),
        }
        coords["component"] = variable(("component",), ["x", "y", "z"], "1", "vector component")
        if self.step.spheres is not None:
            data.update(self._sphere_variables())
            coords["particle"] = variable(("particle",), np.arange(len(self.step.spheres)), "1", "sphere index")
        return xr.Dataset(data, coords=coords)

    def _sphere_variables(self) -> dict:
        sp = self.step.spheres
        d3 = ("time", "particle", "component")
        v = "lattice spacings per time step"
        return {
            "position": variable(d3, np.array(self.px), "lattice spacings", "sphere centre"),
            "velocity": variable(d3, np.array(self.pv), v, "sphere velocity"),
            "angular_velocity": variable(d3, np.array(self.pw), "radians per time step", "sphere angular velocity"),
            "force": variable(d3, np.array(self.pF), "lattice force units (rho = 1)",
                              "hydrodynamic (immersed-boundary) force on the sphere over the last step"),
            "torque": variable(d3, np.array(self.pT), "lattice torque units (rho = 1)",
                               "hydrodynamic (immersed-boundary) torque on the sphere over the last step"),
            "fixed": variable(("particle",), (sp.kind == 0).astype(np.int8), "1", "1 for a fixed sphere"),
            "kind": variable(("particle",), sp.kind, "1", "sphere kind: 0 fixed, 1 prescribed, 2 free"),
            "no_slip_residual": variable(("time",), np.array(self.res), v,
                                         "largest |U_s - U| at the surface points after forcing"),
        }


def run_scene(scene: dict, progress: bool = True) -> xr.Dataset:
    """Run a validated fluid scene and return its dataset (see solver/scene.py for validation)."""
    info = scene_info(scene)
    step = Step(scene)
    fl = step.fluid
    steps = scene["run"]["steps"]
    every = scene["output"]["interval"]
    check = scene["limits"]["check_interval"]
    abort = scene["limits"]["mach_abort"]
    rec = Recorder(step)
    rec.sample()
    t0 = time.perf_counter()
    status = "complete"
    bar = tqdm(total=steps, desc=scene["name"], unit="step", disable=not progress, leave=False)
    try:
        while fl.time < steps:
            n = min(every - fl.time % every, check - fl.time % check, steps - fl.time)
            step(n, residual=(fl.time + n) % every == 0 or fl.time + n == steps)
            bar.update(n)
            if fl.time % check == 0 or fl.time == steps:
                fl.check_stability(abort)
            if fl.time % every == 0 or fl.time == steps:
                rec.sample()
    except InstabilityError as exc:
        status = f"unstable at step {exc.step}: {exc.cause}"
        exc.partial = _finish(scene, info, step, rec, time.perf_counter() - t0, status)
        raise
    finally:
        bar.close()
    return _finish(scene, info, step, rec, time.perf_counter() - t0, status)


def _finish(scene, info, step, rec, wall, status) -> xr.Dataset:
    fl = step.fluid
    ds = rec.dataset()
    if step.spheres is not None:
        ds.attrs.update({"a": step.spheres.a, "a_g": step.ibm.a_g, "density_ratio": step.spheres.density_ratio,
                         "ibm_points_per_sphere": len(step.ibm.normals)})
    if scene["output"]["fields"] and status == "complete":
        rho, u = fl.macroscopic()
        dims = ("z", "y", "x")
        v = "lattice spacings per time step"
        ds["rho"] = variable(dims, rho.copy(), "lattice density units", "fluid density at the final time")
        for i, c in enumerate("xyz"):
            ds[f"u{c}"] = variable(dims, u[i].copy(), v, f"fluid velocity {c}-component at the final time")
        ds = ds.assign_coords(
            x=variable(("x",), np.arange(fl.nx) + 0.5, "lattice spacings", "streamwise cell-centre position"),
            y=variable(("y",), np.arange(fl.ny) + 0.5, "lattice spacings", "lateral cell-centre position"))
    steps_done = fl.time
    ds["wall_time"] = variable((), wall, "s", "wall-clock time of the time loop")
    ds["mlups"] = variable((), steps_done * info.cells / wall / 1e6 if wall > 0 else 0.0,
                           "1e6 cell updates per second", "fluid update speed including sampling")
    ds.attrs.update({
        "title": f"scene {scene['name']}",
        "scene": dump_scene(scene),
        "status": status,
        "steps_done": steps_done,
        "nu": fl.nu, "tau": fl.tau, "tau_minus": fl.tau_minus, "magic": fl.magic,
        "collision": fl.collision, "dtype": fl.dtype,
        "H": float(fl.nz), "models": ", ".join(step.models), "conventions": "lattice units: grid spacing, time step and reference density are 1",
        **provenance(),
    })
    return ds
