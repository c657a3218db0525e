"""Fig. 15 of Derksen (2011): Volumetric solids flux per unit width phi' against Re for three small Shields numbers."""
from __future__ import annotations

from .common import open_cases, save, sweep_figure, plt as _plt

NUMBER = 15
CASES = ['R_th0p1_Re0p02', 'R_th0p1_Re0p06', 'R_th0p1_Re0p2', 'R_th0p1_Re0p6', 'R_th0p15_Re0p02', 'R_th0p15_Re0p06', 'R_th0p15_Re0p2', 'R_th0p15_Re0p6', 'R_th0p2_Re0p02', 'R_th0p2_Re0p06', 'R_th0p2_Re0p2', 'R_th0p2_Re0p6', 'S_Re0p12_rr4_th0p1', 'S_Re0p12_rr4_th0p15', 'S_Re0p12_rr4_th0p2']
CAPTION = "Volumetric solids flux per unit width phi' against Re for three small Shields numbers."


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = sweep_figure(plt, data, lambda ds: f"θ ≈ {ds.attrs['theta_target']:g}", lambda s: s["Re"], "Re")
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
