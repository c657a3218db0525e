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

import numpy as np
import xarray as xr
import yaml


def scene_of(ds: xr.Dataset) -> dict:
    """The complete (validated, defaults filled) scene the dataset was made with."""
    return yaml.safe_load(ds.attrs["scene"])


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


def _halves(values: np.ndarray) -> tuple[float, float]:
    """Means of the first and second half of a series (finite values only)."""
    v = np.asarray(values, dtype=float)
    h = len(v) // 2
    return float(np.nanmean(v[:max(h, 1)])), float(np.nanmean(v[h:]))


def development(ds: xr.Dataset, gamma0: float, fit_z: tuple[float, float], gamma_t: np.ndarray,
                k: np.ndarray) -> dict:
    """Whether the flow above the bed was developed and the bed stationary over the averaging
    window: a criterion of ours (the paper gives none; it runs to ~300/gamma0 and averages from
    ~100/gamma0, Sec. IV A). Four measures, each against its limit in the scene's
    diagnostics.developed section:

    - profile_residual: rms deviation of the window-averaged interstitial profile from its
      fitted line over the gamma0 fit range, per gamma0 (z_hi - z_lo). A Couette layer still
      developing carries its first diffusive mode, a sine over the layer, which this sees.
    - gamma0_drift: (gamma of the window's second half - of its first half) / gamma0.
    - bed_height_drift: the bed height's least-squares trend over the window times its
      length, in radii (compaction or erosion still under way).
    - k_star_drift: (<k_p*> of the second half - of the first half) / its window mean.

    gamma_t and k are the run's shear_rate_series over fit_z and its k_star series, as the run's
    summary has them already. Returns the four values, `developed` (all within their limits; NaN counts as outside) and
    `because` (the measures outside, with value and limit; empty when developed)."""
    win = averaging_window(ds).values
    lim = scene_of(ds)["diagnostics"]["developed"]
    a = float(ds.attrs["a"])
    z_lo, z_hi = fit_z
    z = ds.z.values
    sel = (z >= z_lo) & (z <= z_hi)
    ux = ds.ux_interstitial.values[win].mean(axis=0)[sel]
    out = {name: float("nan") for name in lim}
    if gamma0 > 0 and sel.sum() >= 3 and np.all(np.isfinite(ux)):
        line = np.polyval(np.polyfit(z[sel], ux, 1), z[sel])
        out["profile_residual"] = float(np.sqrt(np.mean((ux - line) ** 2)) / (gamma0 * (z_hi - z_lo)))
        g1, g2 = _halves(np.asarray(gamma_t)[win])
        out["gamma0_drift"] = (g2 - g1) / gamma0
    t = ds.time.values[win].astype(float)
    if len(t) >= 2:
        h = ds.bed_height.values[win] / a
        out["bed_height_drift"] = float(np.polyfit(t, h, 1)[0] * (t[-1] - t[0]))
        kw = np.asarray(k)[win]
        k1, k2 = _halves(kw)
        mean = float(np.nanmean(kw))
        out["k_star_drift"] = (k2 - k1) / mean if mean > 0 else float("nan")
    failed = [f"{n} = {out[n]:.3g} (limit {lim[n]:g})" for n in lim if not abs(out[n]) <= lim[n]]
    return {**out, "developed": not failed, "because": "; ".join(failed)}
