"""Fig. 13 of Derksen (2011): Average solids and liquid velocity for four Shields numbers (0.10, 0.20, 0.42, 0.64); solids velocity where phi > 0.025."""
from __future__ import annotations

from .common import open_cases, save, velocities_figure, plt as _plt

NUMBER = 13
CASES = ['A', 'B', 'C', 'S_Re0p12_rr4_th0p64']
PAPER_CAPTION = 'Average solids and liquid velocity for four variants for different Shields numbers and further base-case conditions. The solids velocity is indicated only if locally the solids volume fraction exceeds 2.5% ($\\phi > 0.025$).'  # verbatim, the paper's
NOTE = "The four Shields numbers 0.10, 0.20, 0.42, 0.64 are those of the paper's Fig. 16 caption; the paper does not list Fig. 13's, so this choice is ours."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = velocities_figure(plt, data)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
