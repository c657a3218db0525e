"""Fig. 15 of Derksen (2011): solids flux per unit width against Re for three small Shields numbers."""
from __future__ import annotations

from . import catalogue
from .common import open_cases, save, sweep_panel, sweep_points, plt as _plt

NUMBER = 15
CASES = []
SWEEPS = ['reynolds_th0p1', 'reynolds_th0p15', 'reynolds_th0p2']  # config/cases.yaml: their members are this figure's cases
PAPER_CAPTION = "Average volumetric flux per unit lateral width of solids ϕ' as a function of Re for three (small) values of θ ."  # verbatim, the paper's
NOTE = 'The Re grid (0.02-0.6) and the three theta values 0.10, 0.15, 0.20 are ours (the paper does not list them). Error bars: 2 standard errors (ours).'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in catalogue()[NUMBER].cases})
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    sweep_panel(ax, sweep_points(data, lambda ds: f"θ ≈ {ds.attrs['theta_target']:g}", lambda s: s["Re"]), "Re")
    ax.set_xscale("log")
    fig.tight_layout()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
