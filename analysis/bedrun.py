"""Measures of a sheared-bed dataset (one case at one profile), as the paper defines them.

Reads the dataset only (its layout: config/schema/dataset.contract.yaml; lengths in lattice
spacings, times in steps, a and the scene in the attributes). The measures the run's summary
shares (gamma0, Re, theta, k*, bed height) are solver/contract/measures.py's. Windows are in
steps; `window(ds)` is the dataset's own averaging window.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from solver.contract import measures


scene = measures.scene_of


def window(ds: xr.Dataset, start=None, end=None) -> xr.DataArray:
    """Boolean mask over `time`: start <= t <= end; without either, the dataset's own averaging
    window (solver/contract/measures.py::averaging_window)."""
    if start is None and end is None:
        return measures.averaging_window(ds)
    t = ds.time
    start = ds.attrs.get("average_from", 0) if start is None else start
    end = int(t[-1]) if end is None else end
    return (t >= start) & (t <= end)


def shear_numbers(ds: xr.Dataset, win=None) -> dict:
    """gamma0, Re and theta over the window, as the run's summary computes them (the fit range
    is the scene's diagnostics.fit_above_bed / fit_below_top; solver/contract/measures.py): over
    the averaging window, the values the run stored; over another window, fitted there."""
    if win is None and "gamma0" in ds and "shear_fit_z" in ds.attrs:
        # what the run stored from the same function over the same window (solver/run/dataset.py:
        # bed_results), read rather than fitted again
        s = {"gamma0": float(ds.gamma0), "Re": float(ds.Re), "theta": float(ds.theta),
             "fit_z": tuple(float(z) for z in np.atleast_1d(ds.attrs["shear_fit_z"]))}
    else:
        s = measures.shear_numbers(ds, window(ds) if win is None else win)
    if not np.isfinite(s["gamma0"]):
        raise ValueError(f"no shear rate measurable in the fit range z = {s['fit_z'][0]:g} to {s['fit_z'][1]:g}")
    return s


def n_top(ds: xr.Dataset) -> int:
    """The spheres whose mean height is the bed height (the scene's diagnostics.n_top: 44, Fig. 5)."""
    return int(scene(ds)["diagnostics"]["n_top"])


def bed_height_roughness(ds: xr.Dataset, win=None) -> dict:
    """Time averages over the window of the bed height (mean centre height of the n_top highest
    spheres, Fig. 5) and of its roughness z_rms (their RMS spread), both in radii."""
    a = float(ds.attrs["a"])
    win = window(ds) if win is None else win
    z = ds.position.sel(component="z").where(win, drop=True).values / a
    tops = np.array([measures.top_heights(zz, n_top(ds)) for zz in z])
    return {"bed_height": float(tops.mean(axis=1).mean()), "z_rms": float(tops.std(axis=1).mean())}


def kinetic_energy(ds: xr.Dataset, gamma0: float, win=None) -> dict:
    """<k_p*> = <|u_p|^2> / 2 / (a gamma0)^2, "averaging over all particles in the bed" (Fig. 5
    caption; solver/contract/measures.py::k_star): its time series, and the mean and standard
    deviation over the window; n_p <k_p*>, the total "of all spheres involved" (Fig. 7)."""
    win = window(ds) if win is None else win
    k = measures.k_star(ds, gamma0)
    kw = k[win.values]
    return {"k_star": k, "mean": float(kw.mean()), "std": float(kw.std()), "n_p": int(ds.particle.size),
            "total_mean": float(ds.particle.size * kw.mean())}


def mean_profiles(ds: xr.Dataset, win=None, phi_min: float = 0.025) -> dict:
    """Time-averaged z-profiles over the window: phi, interstitial u_x, solids flux phi u_px,
    phi omega_y, and the solids velocity u_px = flux / phi where phi > phi_min (NaN elsewhere,
    as the paper shows it only there)."""
    win = window(ds) if win is None else win
    out = {k: ds[k].where(win, drop=True).mean("time").values
           for k in ("phi", "ux_interstitial", "solids_flux", "phi_omega_y")}
    with np.errstate(invalid="ignore", divide="ignore"):
        out["u_solids"] = np.where(out["phi"] > phi_min, out["solids_flux"] / out["phi"], np.nan)
    out["z"] = ds.z.values
    return out


flux_series = measures.flux_series  # phi'(t) per gamma0 a^2 (Figs. 8, 14), as the run's criterion reads it


def solids_flow_rate(ds: xr.Dataset, gamma0: float, win=None) -> float:
    """phi' = integral of phi u_px over z, per unit width, in units of gamma0 a^2 (Fig. 8, 14):
    the time average of flux_series over the window."""
    win = window(ds) if win is None else win
    return float(flux_series(ds, gamma0)[win.values].mean())


TRANSPORT_DISTANCE = 2.0  # radii: ours, a sphere that moved this far left its pocket (creep moves less)


def moving_fraction(ds: xr.Dataset, win=None, distance: float = TRANSPORT_DISTANCE) -> float:
    """The fraction of the n_top highest spheres at the window's start whose streamwise
    displacement over the window exceeds `distance` radii (ours: the paper has none). It
    separates transport from creep: a compacting bed's flux can pass the onset threshold while
    its top spheres shift by a fraction of a radius. Displacements are unwrapped across the
    periodic x boundary (a sample interval moves a sphere far less than half the box)."""
    win = window(ds) if win is None else win
    idx = np.flatnonzero(win.values)
    if idx.size < 2:
        return float("nan")
    a = float(ds.attrs["a"])
    L = float(scene(ds)["domain"]["nx"])
    x = ds.position.values[idx, :, 0]
    dx = np.diff(x, axis=0)
    dx -= L * np.round(dx / L)
    top = measures.top_spheres(ds.position.values[idx[0], :, 2], n_top(ds))
    return float((np.abs(dx.sum(axis=0)[top]) > distance * a).mean())


def stokes_velocity(g: float, density_ratio: float, a: float, nu: float) -> float:
    """U_s = (2/9) (rho_p/rho - 1) g a^2 / nu (Sec. IV B)."""
    return 2.0 / 9.0 * (density_ratio - 1.0) * g * a * a / nu


def velocity_pdf(ux: np.ndarray, Us: float, cutoff: float = 0.02, bins=None, two_sided: bool = False):
    """PDF of u_x / U_s and the mean of the samples kept (Fig. 12): "Particles with streamwise
    velocity less than U_co = 0.02 U_s have been discarded in the PDFs", so a sample is kept when
    u_x >= U_co (one-sided: a sphere moving upstream is discarded too). two_sided keeps
    |u_x| >= U_co instead, the other reading of the sentence, ours (its effect on the mean is in
    the per-case numbers)."""
    s = np.asarray(ux, dtype=float).ravel() / Us
    s = s[np.abs(s) >= cutoff] if two_sided else s[s >= cutoff]
    bins = np.linspace(-0.5, 3.0, 36) if bins is None else bins
    pdf, edges = np.histogram(s, bins=bins, density=True)
    return pdf, edges, float(s.mean()) if s.size else float("nan")


FORCE_WINDOW_VISCOUS_TIMES = 100.0  # the paper's: "a stationary time interval of 100 a^2/nu"


def force_window(ds: xr.Dataset) -> xr.DataArray:
    """The samples the force PDFs average over: "averaging over the two homogeneous directions
    and over time during a stationary time interval of 100 a^2/nu" (Sec. IV D, Fig. 17), taken
    as the last 100 a^2/nu of the run, and within the averaging window (all of it when the run is
    shorter than that: the quick and smoke rungs)."""
    a, nu = float(ds.attrs["a"]), float(ds.attrs["nu"])
    start = int(ds.time[-1]) - FORCE_WINDOW_VISCOUS_TIMES * a * a / nu
    return window(ds) & (ds.time >= start)


def net_weight(ds: xr.Dataset) -> float:
    """(4/3) pi a^3 (rho_p - rho) g, a sphere's weight less its buoyancy (rho = 1; Fig. 18's scale)."""
    a = float(ds.attrs["a"])
    p = scene(ds)["particles"]
    return 4.0 / 3.0 * np.pi * a**3 * (p["density_ratio"] - 1.0) * float(np.linalg.norm(p["gravity"]))


def hydrodynamic_force(ds: xr.Dataset, raw: bool = False) -> np.ndarray:
    """The force on every sphere at every sample, (time, particle, 3): "the resolved hydrodynamic
    force (i.e., not the sub-lattice lubrication force)" (Sec. IV D, Figs. 16-17). The forcing's
    force F carries the reaction -m_s du of the sphere's own last velocity change, the kicks of
    collisions and lubrication included (solver/particles/spheres.py: the virtual-mass scheme
    adds m_s du back on the sphere's side), so a kick shows as a spike of sub-lattice origin; where
    the dataset records du (contract group `reaction`), F + m_s du is returned, without it. raw:
    F as recorded."""
    F = ds.force.values
    if raw or "velocity_change" not in ds:
        return F
    return F + float(ds.attrs["m_virtual"]) * ds.velocity_change.values


def force_star(ds: xr.Dataset, win=None, raw: bool = False) -> np.ndarray:
    """F* = F_h / ((4/3) pi a^3 (rho_p - rho) g) of the n_top highest spheres at each sampled
    time in the window (default: force_window), shape (samples * n_top, 3) (Figs. 17, 18); F_h
    the resolved hydrodynamic force (hydrodynamic_force; raw: as the forcing recorded it)."""
    weight = net_weight(ds)
    win = force_window(ds) if win is None else win
    z = ds.position.sel(component="z").values[win.values]
    F = hydrodynamic_force(ds, raw)[win.values]
    top = n_top(ds)
    return np.concatenate([F[i, measures.top_spheres(z[i], top)] for i in range(len(z))]) / weight


def exceedance(values: np.ndarray, threshold: float = 1.0) -> float:
    """Probability that a value exceeds the threshold (Fig. 18: P(F* > 1))."""
    v = np.asarray(values, dtype=float)
    return float((v > threshold).mean()) if v.size else float("nan")
