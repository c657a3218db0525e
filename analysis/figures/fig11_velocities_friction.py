"""Fig. 11 of Derksen (2011): Average solids and liquid velocity for four friction variants of case C; solids velocity shown where phi > 0.025."""
from __future__ import annotations

from .common import open_cases, save, velocities_figure, plt as _plt

NUMBER = 11
CASES = ['C_mu0', 'C', 'C_mu0p4', 'C_muinf']
CAPTION = 'Average solids and liquid velocity for four friction variants of case C; solids velocity shown where phi > 0.025.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = velocities_figure(plt, data)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
