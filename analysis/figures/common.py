"""What every figure script shares: reading the case datasets, the look, and writing a figure as
PNG + PDF with a small metadata file (caption, inputs, the rule and script that made it)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from solver.contract.files import atomic_write, write_json
from solver.contract.layout import require

from .. import bedrun, onset, settings, style


def open_cases(paths: dict) -> dict:
    """{case: dataset} from {case: path}, loaded into memory (the files are closed), each checked
    against the dataset contract."""
    out = {}
    for name, p in paths.items():
        with xr.open_dataset(p) as ds:
            out[name] = require(ds.load(), what=str(p))
    return out


def z_over_a(ds):
    return ds.z.values / float(ds.attrs["a"])


def gamma0(ds) -> float:
    return bedrun.shear_numbers(ds)["gamma0"]


def label(name, ds) -> str:
    s = bedrun.shear_numbers(ds)
    return f"{name} (Re {s['Re']:.3f}, θ {s['theta']:.3f})"


def plt():
    return style.apply()


def save(fig, prefix, number: int, paper_caption: str, note: str, inputs: dict, script: str) -> None:
    """prefix.png, prefix.pdf and prefix.json (metadata for the book: the paper's caption and our
    note apart, inputs, the rule and script that made it)."""
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    for ext in ("png", "pdf"):
        atomic_write(f"{prefix}.{ext}", lambda tmp: fig.savefig(tmp, format=ext))
    meta = {"figure": number, "paper_caption": paper_caption, "note": note,
            "inputs": {k: str(v) for k, v in inputs.items()},
            "script": script, "rule": "figure", "command": f"python -m analysis.figures {number} ..."}
    write_json(meta, f"{prefix}.json")


def profile_panels(plt, data, keys, xlabels, names=None):
    """Side-by-side z-profiles (time-averaged over each dataset's window) of several cases."""
    fig, axes = plt.subplots(1, len(keys), figsize=(3.0 * len(keys), 3.4), sharey=True)
    for name, ds in data.items():
        if names and name not in names:
            continue
        p = bedrun.mean_profiles(ds)
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        scale = {"phi": 1.0, "ux_interstitial": g0 * a, "u_solids": g0 * a, "solids_flux": g0 * a,
                 "phi_omega_y": g0}
        for ax, k in zip(axes, keys):
            ax.plot(p[k] / scale[k], z_over_a(ds), label=name)
    for ax, xl in zip(axes, xlabels):
        ax.set_xlabel(xl)
    axes[0].set_ylabel("z/a")
    axes[-1].legend()
    return fig


def timeseries(ds, name):
    t = ds.time.values * gamma0(ds)
    return t, np.asarray(ds.bed_height) / float(ds.attrs["a"]), bedrun.kinetic_energy(ds, gamma0(ds))["k_star"]


FLUX_PROFILES = (["phi", "ux_interstitial", "solids_flux"],
                 [r"$\phi$", r"$\langle u_x\rangle/(\dot\gamma_0 a)$", r"$\phi u_{px}/(\dot\gamma_0 a)$"])


def timeseries_figure(plt, data, total: bool = False):
    """Bed height (top) and <k_p*> (bottom; n_p <k_p*> when total) against t gamma0 (Figs. 5-7)."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(5, 4.6), sharex=True)
    for name, ds in data.items():
        t, h, k = timeseries(ds, name)
        ax1.plot(t, h, label=name)
        ax2.plot(t, ds.particle.size * k if total else k, label=name)
    ax1.set_ylabel("bed height / a")
    ax2.set_ylabel(r"$n_p\langle k_p^*\rangle$" if total else r"$\langle k_p^*\rangle$")
    ax2.set_xlabel(r"$t\dot\gamma_0$")
    ax2.set_yscale("log")
    ax1.legend()
    return fig


def velocities_figure(plt, data):
    """Liquid (lines) and solids (dots, where phi > 0.025) velocity profiles (Figs. 11, 13)."""
    fig, ax = plt.subplots(figsize=(4.5, 3.6))
    for k, (name, ds) in enumerate(data.items()):
        p = bedrun.mean_profiles(ds)
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        ax.plot(p["ux_interstitial"] / (a * g0), z_over_a(ds), color=f"C{k}", label=name + " liquid")
        ax.plot(p["u_solids"] / (a * g0), z_over_a(ds), "o", ms=2, color=f"C{k}", label=name + " solids")
    ax.set_xlabel(r"velocity $/(\dot\gamma_0 a)$")
    ax.set_ylabel("z/a")
    ax.legend(fontsize=6)
    return fig


def sweep_points(data, series_of, x_of) -> dict:
    """{series: [(x, phi', its standard error), ...] sorted by x}: each run's mean solids flux
    per gamma0 a^2 over its averaging window, with the error of analysis/onset.py."""
    series = {}
    for ds in data.values():
        s = bedrun.shear_numbers(ds)
        q, e = onset.flux_with_error(ds, s["gamma0"])
        series.setdefault(series_of(ds), []).append((x_of(s), q, e))
    return {k: sorted(v) for k, v in sorted(series.items())}


def sweep_panel(ax, series: dict, xlabel: str, markers="osd^v") -> None:
    """phi' against x per series on linear axes (a zero flux is drawn at zero), with error bars
    of 2 standard errors, ours; the mobility threshold of config/analysis.yaml dashed."""
    cfg = settings.load()["onset"]
    for k, (key, pts) in enumerate(series.items()):
        x, q, e = (np.array(c, dtype=float) for c in zip(*pts))
        ax.errorbar(x, q, yerr=cfg["sigmas"] * np.nan_to_num(e), fmt=markers[k % len(markers)] + "-", ms=3,
                    capsize=2, label=key)
    ax.axhline(cfg["flux_threshold"], color="0.4", ls="--", lw=0.8, label="mobility threshold (ours)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"$\phi'/(\dot\gamma_0 a^2)$")
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]))
    ax.legend(fontsize=6)
