"""The derived physics of a sheared-bed dataset that both the run's summary and analysis use,
computed here once (paper Secs. II and IV).

- Bed height: "the average z-coordinate of the 44 highest spheres" (Fig. 5 caption); the count
  is the scene's diagnostics.n_top.
- Overall shear rate gamma0: the slope of the time-averaged interstitial liquid velocity
  profile over its linear part above the bed (Sec. II: the shear rate the bed sees, not the
  nominal one), fitted by least squares from diagnostics.fit_above_bed radii above the bed's top
  (bed height + a) to diagnostics.fit_below_top radii below the top wall.
- Re = gamma0 a^2 / nu and theta = rho nu gamma0 / (g (rho_p - rho) 2a) (Sec. II).
- k*: "The particle's linear kinetic energy is non-dimensionalized according to
  k_p* = 1/2 |u_p|^2 / (a gamma0)^2; <k_p*> indicates averaging over all particles in the bed"
  (Fig. 5 caption): the mean over all n_p spheres, the glued monolayer (at rest) included, so
  that n_p <k_p*> is the total kinetic energy "of all spheres involved" (Fig. 7). It is made from
  the recorded mean over the mobile spheres, kp_mean, times n_mobile / n_p.

Everything is read from the dataset: its variables, and the scene stored in its attributes.
"""
from __future__ import annotations

import copy
import functools
import math

import numpy as np
import xarray as xr
import yaml

from ..config_root import CONFIG_DIR
from ..yamlio import read_yaml_file
from . import stationarity as st


def scene_of(ds: xr.Dataset) -> dict:
    """The complete (validated, defaults filled) scene the dataset was made with (a copy: parsed
    once per scene text, since every measure of a dataset asks for it)."""
    return copy.deepcopy(_parsed_scene(ds.attrs["scene"]))


@functools.lru_cache(maxsize=64)
def _parsed_scene(text: str) -> dict:
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def top_heights(z: np.ndarray, n_top: int) -> np.ndarray:
    """Centre heights of the n_top highest spheres, highest first; their mean is the bed height."""
    return np.sort(np.asarray(z))[::-1][:n_top]


def top_spheres(z: np.ndarray, n_top: int) -> np.ndarray:
    """Indices of the n_top highest sphere centres."""
    return np.argsort(np.asarray(z))[::-1][:n_top]


def averaging_window(ds: xr.Dataset) -> xr.DataArray:
    """Boolean mask over time: the samples from diagnostics.average_from on (the last sample
    alone when the run ended before it)."""
    win = ds.time >= scene_of(ds)["diagnostics"]["average_from"]
    if int(win.sum()) == 0:
        win = ds.time >= ds.time[-1]
    return win


def fit_slope(z, u, z_lo, z_hi) -> float:
    """Least-squares slope du/dz over z_lo <= z <= z_hi (finite values only)."""
    z = np.asarray(z, dtype=float)
    u = np.asarray(u, dtype=float)
    sel = (z >= z_lo) & (z <= z_hi) & np.isfinite(u)
    if sel.sum() < 3:
        raise ValueError(f"fewer than 3 profile points between z = {z_lo:g} and {z_hi:g} for the shear-rate fit")
    return float(np.polyfit(z[sel], u[sel], 1)[0])


def shear_fit_range(ds: xr.Dataset, win=None) -> tuple[float, float]:
    """z range of the gamma0 fit (module docstring), from the bed height averaged over win."""
    win = averaging_window(ds) if win is None else win
    dg = scene_of(ds)["diagnostics"]
    a = float(ds.attrs["a"])
    h = float(ds.bed_height.where(win, drop=True).mean())
    return h + a + dg["fit_above_bed"] * a, float(ds.attrs["H"]) - dg["fit_below_top"] * a


def shear_numbers(ds: xr.Dataset, win=None) -> dict:
    """gamma0 of the time-averaged interstitial profile over win (default: the averaging window),
    and the Re and theta it gives; gamma0 is NaN when the fit range holds too few points."""
    win = averaging_window(ds) if win is None else win
    a, nu = float(ds.attrs["a"]), float(ds.attrs["nu"])
    z_lo, z_hi = shear_fit_range(ds, win)
    ux = ds.ux_interstitial.where(win, drop=True).mean("time").values
    try:
        g0 = fit_slope(ds.z.values, ux, z_lo, z_hi)
    except ValueError:
        g0 = float("nan")
    p = scene_of(ds)["particles"]
    g = float(np.linalg.norm(p["gravity"]))
    theta = nu * g0 / (g * (float(p["density_ratio"]) - 1) * 2 * a) if g > 0 else float("nan")
    return {"gamma0": g0, "Re": g0 * a * a / nu, "theta": theta, "fit_z": (z_lo, z_hi)}


def shear_rate_series(ds: xr.Dataset, z_lo: float, z_hi: float) -> np.ndarray:
    """The shear rate fitted to each sample's interstitial profile over [z_lo, z_hi] (NaN where
    the range holds too few points)."""
    out = []
    for prof in ds.ux_interstitial.values:
        try:
            out.append(fit_slope(ds.z.values, prof, z_lo, z_hi))
        except ValueError:
            out.append(float("nan"))
    return np.array(out)


def k_star(ds: xr.Dataset, gamma0: float) -> np.ndarray:
    """<k_p*>(t) over all n_p particles of the bed (module docstring): kp_mean n_mobile / n_p /
    (a gamma0)^2; NaN (not infinite) when no shear rate was measurable."""
    a = float(ds.attrs["a"])
    if not gamma0 > 0:
        return np.full(ds.sizes["time"], np.nan)
    n_p = ds.sizes["particle"]
    n_mobile = int((ds.kind.values == 2).sum())  # SphereKind.FREE, as the contract stores it
    return ds.kp_mean.values * (n_mobile / n_p) / (a * gamma0) ** 2


def flux_series(ds: xr.Dataset, gamma0: float) -> np.ndarray:
    """phi'(t): the solids flux phi u_px integrated over z at each sample, per unit width, in
    units of gamma0 a^2 (the solids flux of Figs. 8 and 14)."""
    a = float(ds.attrs["a"])
    dz = float(ds.z[1] - ds.z[0])
    return ds.solids_flux.values.sum(axis=1) * dz / (gamma0 * a * a)


SCENE_SCHEMA = CONFIG_DIR / "schema" / "scene.schema.yaml"


def developed_limits(ds: xr.Dataset) -> dict:
    """The limits of the development criterion: the scene's diagnostics.developed, with the scene
    schema's defaults for keys a dataset made before they existed does not hold."""
    props = read_yaml_file(SCENE_SCHEMA)["properties"]["diagnostics"]["properties"]["developed"]
    return {**{k: v["default"] for k, v in props["properties"].items()},
            **scene_of(ds)["diagnostics"].get("developed", {})}


# the series whose window statistics every bed run reports, and the dataset variables of them
# (the contract's group `stationarity`)
SERIES = ("k_star", "flux", "gamma0", "bed_height")
STATIONARITY = ("window_start_gamma0", "window_length_gamma0",
                *(f"{s}_{q}" for s in SERIES for q in ("stderr", "tau", "n_eff", "trend", "trend_stderr")))


def development(ds: xr.Dataset, gamma0: float, fit_z: tuple[float, float], gamma_t: np.ndarray,
                k: np.ndarray) -> dict:
    """Whether the flow above the bed was developed and the bed stationary over the averaging
    window: a criterion of ours (the paper gives none; it averages "starting at t = 100/gamma
    until (at least) 200/gamma", Sec. IV A). Against the limits of the scene's
    diagnostics.developed (developed_limits):

    - the window: starts at >= start_min_gamma0 / gamma0 and lasts >= window_min_gamma0 / gamma0;
    - profile_residual: rms deviation of the window-averaged interstitial profile from its
      fitted line over the gamma0 fit range, per gamma0 (z_hi - z_lo). A Couette layer still
      developing carries its first diffusive mode, a sine over the layer, which this sees;
    - trends, each the least-squares trend's change over the window with its standard error
      (solver/contract/stationarity.py), failing only when beyond its limit and beyond `sigmas`
      standard errors: gamma0_trend (of the fitted shear-rate series, per gamma0),
      bed_height_trend (radii), k_star_trend (per the window mean of <k_p*>), flux_trend (per the
      window mean of phi'/(gamma0 a^2), or per flux_floor where that is larger);
    - n_eff of <k_p*> and of the flux at least n_eff_min.

    gamma_t and k are the run's shear_rate_series over fit_z and its k_star series. Returns every
    value (the trends with `_stderr`; per series of SERIES its window `_mean`, `_stderr`, `_tau`
    in time steps and `_n_eff`), `developed` (all within their limits; NaN counts as outside) and
    `because` (what is outside, with value and limit; empty when developed)."""
    win = averaging_window(ds).values
    lim = developed_limits(ds)
    a = float(ds.attrs["a"])
    z_lo, z_hi = fit_z
    z = ds.z.values
    sel = (z >= z_lo) & (z <= z_hi)
    t_all = ds.time.values.astype(float)
    t = t_all[win]
    dt = float(t[1] - t[0]) if t.size > 1 else math.nan
    out = {"profile_residual": math.nan, "window_start_gamma0": t[0] * gamma0 if t.size else math.nan,
           "window_length_gamma0": (t[-1] - t[0]) * gamma0 if t.size else math.nan}
    ux = ds.ux_interstitial.values[win].mean(axis=0)[sel]
    if gamma0 > 0 and sel.sum() >= 3 and np.all(np.isfinite(ux)):
        line = np.polyval(np.polyfit(z[sel], ux, 1), z[sel])
        out["profile_residual"] = float(np.sqrt(np.mean((ux - line) ** 2)) / (gamma0 * (z_hi - z_lo)))
    flux = flux_series(ds, gamma0) if gamma0 > 0 and "solids_flux" in ds else np.full(t_all.size, math.nan)
    series = {"k_star": np.asarray(k, dtype=float)[win], "flux": flux[win],
              "gamma0": np.asarray(gamma_t, dtype=float)[win], "bed_height": ds.bed_height.values[win] / a}
    for name, x in series.items():
        m = st.mean_stats(x)
        out.update({f"{name}_mean": m["mean"], f"{name}_stderr": m["stderr"], f"{name}_tau": m["tau"] * dt,
                    f"{name}_n_eff": m["n_eff"]})
    scales = {"gamma0": gamma0, "bed_height": None, "k_star": abs(out["k_star_mean"]),
              "flux": max(abs(out["flux_mean"]), lim["flux_floor"])}
    for name, scale in scales.items():
        out[f"{name}_trend"], out[f"{name}_trend_stderr"] = st.drift(t, series[name], scale)
    failed = []
    for key, what in (("window_start_gamma0", "start_min_gamma0"), ("window_length_gamma0", "window_min_gamma0")):
        if not out[key] >= lim[what]:
            failed.append(f"{key} = {out[key]:.3g} (at least {lim[what]:g})")
    if not out["profile_residual"] <= lim["profile_residual"]:
        failed.append(f"profile_residual = {out['profile_residual']:.3g} (limit {lim['profile_residual']:g})")
    for name in scales:
        v, e = out[f"{name}_trend"], out[f"{name}_trend_stderr"]
        if st.drifting(v, e, lim[f"{name}_trend"], lim["sigmas"]):
            failed.append(f"{name}_trend = {v:.3g} +- {e:.2g} (limit {lim[name + '_trend']:g}, {lim['sigmas']:g} sigma)")
    for name in ("k_star", "flux"):
        n = out[f"{name}_n_eff"]
        if not n >= lim["n_eff_min"]:
            failed.append(f"{name}_n_eff = {n:.3g} (at least {lim['n_eff_min']:g})")
    return {**out, "developed": not failed, "because": "; ".join(failed)}


def stationarity(ds: xr.Dataset) -> dict:
    """The development criterion's values and verdict for a completed bed run: what the run
    stored (group `stationarity`, attributes developed / not_developed_because), or, for a
    dataset made before that group existed, development() evaluated on what it stored (gamma0,
    gamma0_t, k_star, the fit range): the same function on the same series, nothing refitted."""
    if "window_start_gamma0" in ds:
        out = {name: float(ds[name]) for name in ("profile_residual", *STATIONARITY)}
        return {**out, "developed": bool(ds.attrs.get("developed", 0)),
                "because": ds.attrs.get("not_developed_because", "")}
    g0 = float(ds.gamma0)
    d = development(ds, g0, tuple(ds.attrs["shear_fit_z"]), ds.gamma0_t.values, ds.k_star.values)
    return {k: d[k] for k in ("profile_residual", *STATIONARITY, "developed", "because")}
