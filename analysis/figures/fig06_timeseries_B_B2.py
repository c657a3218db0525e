"""Fig. 6 of Derksen (2011): Bed height and kinetic energy of cases B and B2: same settings, independent initial beds."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 6
CASES = ['B', 'B2']
PAPER_CAPTION = 'Time series of bed height (top) and average kinetic energy of the solid particles (bottom). Comparison between two cases with the same settings but different initial particle configuration. The time-averaged kinetic energy for case B is $6.48 \\cdot 10^{-4}$, for case $B2$ it is $5.52 \\cdot 10^{-4}$; standard deviations are $5.19 \\cdot 10^{-4}$ and $5.13 \\cdot 10^{-4}$ for B and $B2$, respectively.'  # verbatim, the paper's
NOTE = 'B and B2: the same settings on two independently poured beds (config/cases.yaml seeds).'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=False)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
