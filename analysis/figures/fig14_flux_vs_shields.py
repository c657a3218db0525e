"""Fig. 14 of Derksen (2011): Volumetric solids flux per unit width phi' against the Shields number for Re about 0.04, 0.12, 0.37 (density ratio 4) and Re 0.12 at density ratio 3."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, plt as _plt, profile_panels, save, timeseries, z_over_a  # noqa: F401

NUMBER = 14
CASES = ['S_Re0p04_rr4_th0p05', 'S_Re0p04_rr4_th0p1', 'S_Re0p04_rr4_th0p15', 'S_Re0p04_rr4_th0p2', 'S_Re0p04_rr4_th0p3', 'S_Re0p04_rr4_th0p42', 'S_Re0p04_rr4_th0p64', 'S_Re0p04_rr4_th0p8', 'S_Re0p12_rr4_th0p05', 'S_Re0p12_rr4_th0p1', 'S_Re0p12_rr4_th0p15', 'S_Re0p12_rr4_th0p2', 'S_Re0p12_rr4_th0p3', 'S_Re0p12_rr4_th0p42', 'S_Re0p12_rr4_th0p64', 'S_Re0p12_rr4_th0p8', 'S_Re0p37_rr4_th0p05', 'S_Re0p37_rr4_th0p1', 'S_Re0p37_rr4_th0p15', 'S_Re0p37_rr4_th0p2', 'S_Re0p37_rr4_th0p3', 'S_Re0p37_rr4_th0p42', 'S_Re0p37_rr4_th0p64', 'S_Re0p37_rr4_th0p8', 'S_Re0p12_rr3_th0p05', 'S_Re0p12_rr3_th0p1', 'S_Re0p12_rr3_th0p15', 'S_Re0p12_rr3_th0p2', 'S_Re0p12_rr3_th0p3', 'S_Re0p12_rr3_th0p42', 'S_Re0p12_rr3_th0p64', 'S_Re0p12_rr3_th0p8']
CAPTION = "Volumetric solids flux per unit width phi' against the Shields number for Re about 0.04, 0.12, 0.37 (density ratio 4) and Re 0.12 at density ratio 3."


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    series = {}
    for name, ds in data.items():
        s = bedrun.shear_numbers(ds)
        key = f"Re ≈ {ds.attrs['Re_target']:g}, ρp/ρ = {ds.attrs['density_ratio']:g}"
        series.setdefault(key, []).append((s["theta"], bedrun.solids_flow_rate(ds, s["gamma0"])))
    for key, pts in sorted(series.items()):
        pts.sort()
        ax.plot([p[0] for p in pts], [max(p[1], 1e-6) for p in pts], "o-", label=key)
    ax.set_xscale("log"); ax.set_yscale("log"); ax.set_xlabel(r"$\theta$"); ax.set_ylabel(r"$\phi'/(\dot\gamma_0 a^2)$")
    ax.legend(fontsize=6)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
