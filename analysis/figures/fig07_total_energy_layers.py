"""Fig. 7 of Derksen (2011): Total kinetic energy n_p <k_p*> of the spheres for beds one layer shallower (B-) and deeper (B+) than B."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 7
CASES = ['B_minus', 'B', 'B_plus']
CAPTION = 'Total kinetic energy n_p <k_p*> of the spheres for beds one layer shallower (B-) and deeper (B+) than B.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=True)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
