"""The dataset of a run, laid out as the contract says (config/schema/dataset.contract.yaml): the
recorded series, the sphere variables, the final fields, the attributes, and, for a completed
bed run, the paper's dimensionless numbers (computed by solver/contract/measures.py, the same
functions analysis uses)."""
from __future__ import annotations

import numpy as np
import xarray as xr

from ..contract import measures
from ..contract.files import provenance
from ..contract.layout import variable
from ..coupling.stepper import Stepper
from ..scene import SceneInfo, dump_scene
from .recorder import Recorder


def series_dataset(rec: Recorder) -> xr.Dataset:
    s = rec.series
    nz = rec.fl.nz
    data = {
        "ux_mean": variable("ux_mean", np.array(s["ux"]).reshape(-1, nz)),
        "uy_mean": variable("uy_mean", np.array(s["uy"]).reshape(-1, nz)),
        "rho_mean": variable("rho_mean", np.array(s["rho_z"]).reshape(-1, nz)),
        "mass": variable("mass", s["mass"]),
        "fluid_momentum": variable("fluid_momentum", np.array(s["mom"])),
        "kinetic_energy": variable("kinetic_energy", s["energy"]),
        "u_max": variable("u_max", s["umax"]),
    }
    coords = {
        "time": variable("time", np.array(s["t"], dtype=np.int64)),
        "z": variable("z", np.arange(nz) + 0.5),
        "component": variable("component", ["x", "y", "z"]),
    }
    if rec.step.spheres is not None:
        data.update(_sphere_variables(rec))
        coords["particle"] = variable("particle", np.arange(len(rec.step.spheres)))
    if "snap_t" in s:
        fl = rec.fl
        data["snapshot_pressure"] = variable("snapshot_pressure", np.array(s["snap_p"]))
        data["snapshot_velocity"] = variable("snapshot_velocity", np.array(s["snap_u"]))
        coords["snapshot_time"] = variable("snapshot_time", np.array(s["snap_t"], dtype=np.int64))
        coords["x"] = variable("x", np.arange(fl.nx) + 0.5)
        data["snapshot_y"] = variable("snapshot_y", fl.ny // 2 + 0.5)
    return xr.Dataset(data, coords=coords)


def _sphere_variables(rec: Recorder) -> dict:
    s = rec.series
    sp = rec.step.spheres
    out = {
        "position": variable("position", np.array(s["px"])),
        "velocity": variable("velocity", np.array(s["pv"])),
        "angular_velocity": variable("angular_velocity", np.array(s["pw"])),
        "force": variable("force", np.array(s["pF"])),
        "torque": variable("torque", np.array(s["pT"])),
        "fixed": variable("fixed", (sp.kind == 0).astype(np.int8)),
        "kind": variable("kind", sp.kind),
        "no_slip_residual": variable("no_slip_residual", np.array(s["res"])),
        "collisions": variable("collisions", np.array(s["ncoll"], dtype=np.int64)),
    }
    if "pdu" in s:
        out["velocity_change"] = variable("velocity_change", np.array(s["pdu"]))
    if rec.bed is not None:
        out.update({name: variable(name, np.array(s[name])) for name in
                    ("ux_interstitial", "phi", "solids_flux", "phi_omega_y", "bed_height")})
        out["kp_mean"] = variable("kp_mean", np.array(s["kp"]))
    return out


def finish(scene: dict, info: SceneInfo, step: Stepper, rec: Recorder, wall: float, status: str) -> xr.Dataset:
    """The run's dataset: what was recorded, the spheres' and the fluid's attributes, and (for a
    completed run) the final fields and the bed results."""
    fl = step.fluid
    ds = series_dataset(rec)
    if step.spheres is not None:
        ds.attrs.update({"a": step.spheres.a, "a_g": step.ibm.a_g, "density_ratio": step.spheres.density_ratio,
                         "ibm_points_per_sphere": len(step.ibm.normals), "m_virtual": step.spheres.m_virtual})
    if scene["output"]["fields"] and status == "complete":
        rho, u = fl.macroscopic()
        ds["rho"] = variable("rho", rho.copy())
        for i, c in enumerate("xyz"):
            ds[f"u{c}"] = variable(f"u{c}", u[i].copy())
        ds = ds.assign_coords(x=variable("x", np.arange(fl.nx) + 0.5), y=variable("y", np.arange(fl.ny) + 0.5))
    steps_done = fl.time
    ds["wall_time"] = variable("wall_time", wall)
    ds["mlups"] = variable("mlups", steps_done * info.cells / wall / 1e6 if wall > 0 else 0.0)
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
    if rec.bed is not None and status == "complete":
        bed_results(ds)
    return ds


def bed_results(ds: xr.Dataset) -> None:
    """gamma0 (Sec. II), Re, theta and k* of a bed run, and whether it was developed over its
    averaging window, from its own dataset (measures.py)."""
    s = measures.shear_numbers(ds)
    z_lo, z_hi = s["fit_z"]
    ds["gamma0"] = variable("gamma0", s["gamma0"])
    ds["Re"] = variable("Re", s["Re"])
    ds["theta"] = variable("theta", s["theta"])
    ds["gamma0_t"] = variable("gamma0_t", measures.shear_rate_series(ds, z_lo, z_hi))
    ds["k_star"] = variable("k_star", measures.k_star(ds, s["gamma0"]))
    d = measures.development(ds, s["gamma0"], (z_lo, z_hi), ds.gamma0_t.values, ds.k_star.values)
    for name in ("profile_residual", *measures.STATIONARITY):
        ds[name] = variable(name, d[name])
    ds.attrs.update({"average_from": int(measures.scene_of(ds)["diagnostics"]["average_from"]),
                     "shear_fit_z": [z_lo, z_hi], "developed": int(d["developed"]),
                     "not_developed_because": d["because"]})
