"""Fig. 13 of Derksen (2011): Average solids and liquid velocity for four Shields numbers (0.10, 0.20, 0.42, 0.64); solids velocity where phi > 0.025."""
from __future__ import annotations

from .common import open_cases, save, velocities_figure, plt as _plt

NUMBER = 13
CASES = ['A', 'B', 'C', 'S_Re0p12_rr4_th0p64']
CAPTION = 'Average solids and liquid velocity for four Shields numbers (0.10, 0.20, 0.42, 0.64); solids velocity where phi > 0.025.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = velocities_figure(plt, data)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
