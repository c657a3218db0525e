"""Fig. 15 of Derksen (2011): Volumetric solids flux per unit width phi' against Re for three small Shields numbers."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, plt as _plt, profile_panels, save, timeseries, z_over_a  # noqa: F401

NUMBER = 15
CASES = ['R_th0p1_Re0p02', 'R_th0p1_Re0p06', 'R_th0p1_Re0p2', 'R_th0p1_Re0p6', 'R_th0p15_Re0p02', 'R_th0p15_Re0p06', 'R_th0p15_Re0p2', 'R_th0p15_Re0p6', 'R_th0p2_Re0p02', 'R_th0p2_Re0p06', 'R_th0p2_Re0p2', 'R_th0p2_Re0p6', 'S_Re0p12_rr4_th0p1', 'S_Re0p12_rr4_th0p15', 'S_Re0p12_rr4_th0p2']
CAPTION = "Volumetric solids flux per unit width phi' against Re for three small Shields numbers."


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    series = {}
    for name, ds in data.items():
        s = bedrun.shear_numbers(ds)
        key = f"θ ≈ {ds.attrs['theta_target']:g}"
        series.setdefault(key, []).append((s["Re"], bedrun.solids_flow_rate(ds, s["gamma0"])))
    for key, pts in sorted(series.items()):
        pts.sort()
        ax.plot([p[0] for p in pts], [max(p[1], 1e-6) for p in pts], "o-", label=key)
    ax.set_xscale("log"); ax.set_yscale("log"); ax.set_xlabel(r"Re"); ax.set_ylabel(r"$\phi'/(\dot\gamma_0 a^2)$")
    ax.legend(fontsize=6)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
