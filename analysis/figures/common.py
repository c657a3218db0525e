"""What every figure script shares: reading the case datasets, the look, and writing a figure as
PNG + PDF with a small metadata file (caption, inputs, the rule and script that made it)."""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

from .. import bedrun, style


def open_cases(paths: dict) -> dict:
    """{case: dataset} from {case: path}, loaded into memory (the files are closed)."""
    out = {}
    for name, p in paths.items():
        with xr.open_dataset(p) as ds:
            out[name] = ds.load()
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


def save(fig, prefix, number: int, caption: str, inputs: dict, script: str) -> None:
    """prefix.png, prefix.pdf and prefix.json (metadata for the book: caption, inputs, rule)."""
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    for ext in ("png", "pdf"):
        fd, tmp = tempfile.mkstemp(dir=prefix.parent, suffix=f".{ext}")
        os.close(fd)
        fig.savefig(tmp, format=ext)
        os.replace(tmp, f"{prefix}.{ext}")
    meta = {"figure": number, "caption": caption, "inputs": {k: str(v) for k, v in inputs.items()},
            "script": script, "rule": "figure", "command": f"python -m analysis.figures {number} ..."}
    Path(f"{prefix}.json").write_text(json.dumps(meta, indent=1))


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
