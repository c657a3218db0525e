"""Fig. 14 of Derksen (2011): Volumetric solids flux per unit width phi' against the Shields number for Re about 0.04, 0.12, 0.37 (density ratio 4) and Re 0.12 at density ratio 3."""
from __future__ import annotations

from .common import open_cases, save, sweep_figure, plt as _plt

NUMBER = 14
CASES = ['S_Re0p04_rr4_th0p05', 'S_Re0p04_rr4_th0p1', 'S_Re0p04_rr4_th0p15', 'S_Re0p04_rr4_th0p2', 'S_Re0p04_rr4_th0p3', 'S_Re0p04_rr4_th0p42', 'S_Re0p04_rr4_th0p64', 'S_Re0p04_rr4_th0p8', 'S_Re0p12_rr4_th0p05', 'S_Re0p12_rr4_th0p1', 'S_Re0p12_rr4_th0p15', 'S_Re0p12_rr4_th0p2', 'S_Re0p12_rr4_th0p3', 'S_Re0p12_rr4_th0p42', 'S_Re0p12_rr4_th0p64', 'S_Re0p12_rr4_th0p8', 'S_Re0p37_rr4_th0p05', 'S_Re0p37_rr4_th0p1', 'S_Re0p37_rr4_th0p15', 'S_Re0p37_rr4_th0p2', 'S_Re0p37_rr4_th0p3', 'S_Re0p37_rr4_th0p42', 'S_Re0p37_rr4_th0p64', 'S_Re0p37_rr4_th0p8', 'S_Re0p12_rr3_th0p05', 'S_Re0p12_rr3_th0p1', 'S_Re0p12_rr3_th0p15', 'S_Re0p12_rr3_th0p2', 'S_Re0p12_rr3_th0p3', 'S_Re0p12_rr3_th0p42', 'S_Re0p12_rr3_th0p64', 'S_Re0p12_rr3_th0p8']
CAPTION = "Volumetric solids flux per unit width phi' against the Shields number for Re about 0.04, 0.12, 0.37 (density ratio 4) and Re 0.12 at density ratio 3."


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = sweep_figure(plt, data, lambda ds: f"Re ≈ {ds.attrs['Re_target']:g}, ρp/ρ = {ds.attrs['density_ratio']:g}",
                       lambda s: s["theta"], r"$\theta$")
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
