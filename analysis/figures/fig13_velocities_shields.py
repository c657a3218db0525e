"""Fig. 13 of Derksen (2011): Average solids and liquid velocity for four Shields numbers (0.10, 0.20, 0.42, 0.64); solids velocity where phi > 0.025."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, plt as _plt, profile_panels, save, timeseries, z_over_a  # noqa: F401

NUMBER = 13
CASES = ['A', 'B', 'C', 'S_Re0p12_rr4_th0p64']
CAPTION = 'Average solids and liquid velocity for four Shields numbers (0.10, 0.20, 0.42, 0.64); solids velocity where phi > 0.025.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, ax = plt.subplots(figsize=(4.5, 3.6))
    for k, (name, ds) in enumerate(data.items()):
        p = bedrun.mean_profiles(ds)
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        ax.plot(p["ux_interstitial"] / (a * g0), z_over_a(ds), color=f"C{k}", label=name + " liquid")
        ax.plot(p["u_solids"] / (a * g0), z_over_a(ds), "o", ms=2, color=f"C{k}", label=name + " solids")
    ax.set_xlabel(r"velocity $/(\dot\gamma_0 a)$"); ax.set_ylabel("z/a"); ax.legend(fontsize=6)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
