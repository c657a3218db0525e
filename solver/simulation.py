"""The run loop of a scene: initial condition, steps (solver/step.py), stability guard,
sampling (solver/diagnostics.py), checkpoints (solver/checkpoint.py) and the dataset.

The run stops with InstabilityError (step and cause, plus the dataset recorded so far) as soon
as a stability check finds a non-finite or too fast cell. With a checkpoint path, the complete
state (populations, spheres, everything recorded) is written atomically every
checkpoint.interval steps; a run started with the same scene and path resumes from it and
produces the same dataset, bit for bit, as an uninterrupted run.
"""
from __future__ import annotations

import time

import numpy as np
import xarray as xr
from tqdm.auto import tqdm

from . import checkpoint as ckpt
from .errors import InstabilityError
from .io import provenance, variable
from .scene import dump_scene, scene_info
from .step import Step

V = "lattice spacings per time step"


class Recorder:
    """Time series sampled every output.interval steps (and at step 0 and the end), and fluid
    snapshots every diagnostics.snapshot_interval steps. Everything recorded lives in the plain
    dict `series`, which is what a checkpoint stores."""

    def __init__(self, step: Step, scene: dict):
        self.step = step
        self.fl = step.fluid
        dg = scene.get("diagnostics", {})
        self.bed = None
        if step.spheres is not None and dg.get("profiles"):
            from .diagnostics import BedDiagnostics

            self.bed = BedDiagnostics(self.fl.shape, step.spheres.a, dg["n_top"])
        self.series: dict[str, list] = {}

    def _add(self, **values):
        for k, v in values.items():
            self.series.setdefault(k, []).append(v)

    def sample(self):
        sp = self.step.spheres
        rho, u = self.fl.macroscopic()
        self._add(t=self.fl.time, mass=self.fl.mass(), energy=float(0.5 * np.sum(rho * (u * u).sum(axis=0))),
                  umax=float(np.sqrt((u * u).sum(axis=0)).max()), ux=u[0].mean(axis=(1, 2)),
                  uy=u[1].mean(axis=(1, 2)), rho_z=rho.mean(axis=(1, 2)),
                  mom=(rho[None] * u).sum(axis=(1, 2, 3)))
        if sp is None:
            return
        self._add(px=sp.x.copy(), pv=sp.v.copy(), pw=sp.w.copy(), pF=self.step.F.copy(), pT=self.step.T.copy(),
                  res=np.nan if self.step.residual is None else self.step.residual,
                  ncoll=self.step.n_collisions)
        if self.bed is not None:
            prof = self.bed.sample(u, sp.x, sp.v, sp.w)
            mob = sp.free
            self._add(**prof, bed_height=self.bed.bed_height(sp.x),
                      kp=float(0.5 * (sp.v[mob] ** 2).sum(axis=1).mean()) if mob.any() else 0.0)

    def snapshot(self):
        """Pressure c_s^2 (rho - 1) and velocity on the mid y-plane."""
        rho, u = self.fl.macroscopic()
        j = self.fl.ny // 2
        self._add(snap_t=self.fl.time, snap_p=(rho[:, j, :] - 1.0) / 3.0, snap_u=u[:, :, j, :].copy())

    def dataset(self) -> xr.Dataset:
        s = self.series
        nz = self.fl.nz
        dims = ("time", "z")
        data = {
            "ux_mean": variable(dims, np.array(s["ux"]).reshape(-1, nz), V, "x-y averaged streamwise fluid velocity"),
            "uy_mean": variable(dims, np.array(s["uy"]).reshape(-1, nz), V, "x-y averaged lateral fluid velocity"),
            "rho_mean": variable(dims, np.array(s["rho_z"]).reshape(-1, nz), "lattice density units", "x-y averaged fluid density"),
            "mass": variable(("time",), s["mass"], "lattice mass units", "total fluid mass"),
            "fluid_momentum": variable(("time", "component"), np.array(s["mom"]), "lattice momentum units",
                                       "total fluid momentum (sum of rho u over all cells, Guo's u)"),
            "kinetic_energy": variable(("time",), s["energy"], "lattice energy units", "total fluid kinetic energy"),
            "u_max": variable(("time",), s["umax"], V, "largest fluid speed in the domain"),
        }
        coords = {
            "time": variable(("time",), np.array(s["t"], dtype=np.int64), "time steps", "time"),
            "z": variable(("z",), np.arange(nz) + 0.5, "lattice spacings", "height of the cell centres above the bottom wall"),
            "component": variable(("component",), ["x", "y", "z"], "1", "vector component"),
        }
        if self.step.spheres is not None:
            data.update(self._sphere_variables())
            coords["particle"] = variable(("particle",), np.arange(len(self.step.spheres)), "1", "sphere index")
        if "snap_t" in s:
            fl = self.fl
            data["snapshot_pressure"] = variable(("snapshot_time", "z", "x"), np.array(s["snap_p"]),
                                                 "lattice pressure units", "fluid pressure c_s^2 (rho - 1) on the mid y-plane")
            data["snapshot_velocity"] = variable(("snapshot_time", "component", "z", "x"), np.array(s["snap_u"]), V,
                                                 "fluid velocity on the mid y-plane")
            coords["snapshot_time"] = variable(("snapshot_time",), np.array(s["snap_t"], dtype=np.int64),
                                               "time steps", "time of the fluid snapshots")
            coords["x"] = variable(("x",), np.arange(fl.nx) + 0.5, "lattice spacings", "streamwise cell-centre position")
            data["snapshot_y"] = variable((), fl.ny // 2 + 0.5, "lattice spacings", "y of the snapshot plane")
        return xr.Dataset(data, coords=coords)

    def _sphere_variables(self) -> dict:
        s = self.series
        sp = self.step.spheres
        d3 = ("time", "particle", "component")
        out = {
            "position": variable(d3, np.array(s["px"]), "lattice spacings", "sphere centre"),
            "velocity": variable(d3, np.array(s["pv"]), V, "sphere velocity"),
            "angular_velocity": variable(d3, np.array(s["pw"]), "radians per time step", "sphere angular velocity"),
            "force": variable(d3, np.array(s["pF"]), "lattice force units (rho = 1)",
                              "hydrodynamic (immersed-boundary) force on the sphere over the last step"),
            "torque": variable(d3, np.array(s["pT"]), "lattice torque units (rho = 1)",
                               "hydrodynamic (immersed-boundary) torque on the sphere over the last step"),
            "fixed": variable(("particle",), (sp.kind == 0).astype(np.int8), "1", "1 for a fixed sphere"),
            "kind": variable(("particle",), sp.kind, "1", "sphere kind: 0 fixed, 1 prescribed, 2 free"),
            "no_slip_residual": variable(("time",), np.array(s["res"]), V,
                                         "largest |U_s - U| at the surface points after forcing"),
            "collisions": variable(("time",), np.array(s["ncoll"], dtype=np.int64), "1",
                                   "hard-sphere collisions in the last step"),
        }
        if self.bed is not None:
            dims = ("time", "z")
            out.update({
                "ux_interstitial": variable(dims, np.array(s["ux_interstitial"]), V,
                                            "x-y averaged streamwise liquid velocity over the cells outside the spheres"),
                "phi": variable(dims, np.array(s["phi"]), "1", "solids volume fraction of the cell layer"),
                "solids_flux": variable(dims, np.array(s["solids_flux"]), V,
                                        "solids flux phi u_px (sphere volume in the layer times u_px, per layer volume)"),
                "phi_omega_y": variable(dims, np.array(s["phi_omega_y"]), "radians per time step",
                                        "solids-volume-fraction weighted y-angular velocity phi omega_y"),
                "bed_height": variable(("time",), np.array(s["bed_height"]), "lattice spacings",
                                       "bed height: mean centre height of the n_top highest spheres"),
                "kp_mean": variable(("time",), np.array(s["kp"]), "lattice spacings^2 per time step^2",
                                    "mean translational kinetic energy per unit mass of the mobile spheres, |u_p|^2 / 2"),
            })
        return out


def _bar_postfix(step, gamma):
    return {"t*gamma": f"{step.time * gamma:.2f}"} if gamma else {}


def run_scene(scene: dict, progress: bool = True, checkpoint_path=None) -> xr.Dataset:
    """Run a validated scene and return its dataset (see solver/scene.py for validation).
    With checkpoint_path and checkpoint.interval > 0, checkpoint and resume (module docstring)."""
    info = scene_info(scene)
    step = Step(scene)
    fl = step.fluid
    steps = scene["run"]["steps"]
    every = scene["output"]["interval"]
    check = scene["limits"]["check_interval"]
    abort = scene["limits"]["mach_abort"]
    snap = scene.get("diagnostics", {}).get("snapshot_interval", 0)
    cp_every = scene.get("checkpoint", {}).get("interval", 0) if checkpoint_path else 0
    gamma = scene["run"].get("shear_rate_nominal", 0.0)
    rec = Recorder(step, scene)
    wall_before = 0.0
    resumed = ckpt.load(checkpoint_path, scene, step, rec) if cp_every else None
    if resumed is None:
        rec.sample()
        if snap:
            rec.snapshot()
    else:
        wall_before = resumed
    t0 = time.perf_counter()
    status = "complete"
    bar = tqdm(total=steps, initial=fl.time, desc=scene["name"], unit="step", disable=not progress, leave=False)
    try:
        while fl.time < steps:
            t = fl.time
            n = min(every - t % every, check - t % check, steps - t)
            if snap:
                n = min(n, snap - t % snap)
            if cp_every:
                n = min(n, cp_every - t % cp_every)
            step(n, residual=(t + n) % every == 0 or t + n == steps)
            bar.update(n)
            if progress and gamma:
                bar.set_postfix(_bar_postfix(step, gamma), refresh=False)
            if fl.time % check == 0 or fl.time == steps:
                fl.check_stability(abort)
            if fl.time % every == 0 or fl.time == steps:
                rec.sample()
            if snap and fl.time % snap == 0:
                rec.snapshot()
            if cp_every and fl.time % cp_every == 0 and fl.time < steps:
                ckpt.save(checkpoint_path, scene, step, rec, wall_before + time.perf_counter() - t0)
    except InstabilityError as exc:
        status = f"unstable at step {exc.step}: {exc.cause}"
        exc.partial = _finish(scene, info, step, rec, wall_before + time.perf_counter() - t0, status)
        raise
    finally:
        bar.close()
    return _finish(scene, info, step, rec, wall_before + time.perf_counter() - t0, status)


def _finish(scene, info, step, rec, wall, status) -> xr.Dataset:
    fl = step.fluid
    ds = rec.dataset()
    if step.spheres is not None:
        ds.attrs.update({"a": step.spheres.a, "a_g": step.ibm.a_g, "density_ratio": step.spheres.density_ratio,
                         "ibm_points_per_sphere": len(step.ibm.normals)})
        if rec.bed is not None and status == "complete":
            _bed_results(ds, scene, step)
    if scene["output"]["fields"] and status == "complete":
        rho, u = fl.macroscopic()
        dims = ("z", "y", "x")
        ds["rho"] = variable(dims, rho.copy(), "lattice density units", "fluid density at the final time")
        for i, c in enumerate("xyz"):
            ds[f"u{c}"] = variable(dims, u[i].copy(), V, f"fluid velocity {c}-component at the final time")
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
        "models": ", ".join(step.models),
        "nu": fl.nu, "tau": fl.tau, "tau_minus": fl.tau_minus, "magic": fl.magic,
        "collision": fl.collision, "dtype": fl.dtype,
        "H": float(fl.nz), "conventions": "lattice units: grid spacing, time step and reference density are 1",
        **provenance(),
    })
    return ds


def _bed_results(ds, scene, step):
    """Measured shear rate gamma0 (Sec. II) and the paper's dimensionless numbers from it:
    Re = gamma0 a^2 / nu, theta = nu gamma0 / (g (rho_p/rho - 1) 2a), k* = |u_p|^2 / 2 / (a gamma0)^2."""
    from .diagnostics import shear_rate

    dg = scene["diagnostics"]
    sp = step.spheres
    a, nu = sp.a, step.fluid.nu
    win = ds.time >= dg["average_from"]
    if int(win.sum()) == 0:
        win = ds.time >= ds.time[-1]
    ux = ds.ux_interstitial.where(win, drop=True).mean("time").values
    h = float(ds.bed_height.where(win, drop=True).mean())
    z_lo = h + a + dg["fit_above_bed"] * a
    z_hi = step.fluid.nz - dg["fit_below_top"] * a
    try:
        g0 = shear_rate(ds.z.values, ux, z_lo, z_hi)
    except ValueError:
        g0 = float("nan")
    g = float(np.linalg.norm(sp.g))
    ds["gamma0"] = variable((), g0, "per time step", "overall shear rate: slope of the averaged interstitial profile above the bed")
    ds["Re"] = variable((), g0 * a * a / nu, "1", "particle Reynolds number Re = gamma0 a^2 / nu")
    ds["theta"] = variable((), nu * g0 / (g * (sp.density_ratio - 1) * 2 * a) if g > 0 else float("nan"), "1",
                           "Shields number theta = rho nu gamma0 / (g (rho_p - rho) 2a)")
    series = []
    for prof in ds.ux_interstitial.values:
        try:
            series.append(shear_rate(ds.z.values, prof, z_lo, z_hi))
        except ValueError:
            series.append(float("nan"))
    ds["gamma0_t"] = variable(("time",), np.array(series), "per time step",
                              "shear rate fitted to each sample's interstitial profile (same z range as gamma0)")
    # no measurable shear (a run of a few steps) leaves k* undefined, not infinite
    k_star = ds.kp_mean.values / (a * g0) ** 2 if g0 > 0 else np.full(ds.sizes["time"], np.nan)
    ds["k_star"] = variable(("time",), k_star, "1",
                            "mean particle kinetic energy <k_p*> = <|u_p|^2> / 2 / (a gamma0)^2")
    ds.attrs.update({"average_from": int(dg["average_from"]), "shear_fit_z": [z_lo, z_hi]})
