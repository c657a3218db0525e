"""Fig. 5 of Derksen (2011): Time series of bed height (mean z of the 44 highest spheres, top) and mean particle kinetic energy <k_p*> (bottom) for A, B and C."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 5
CASES = ['A', 'B', 'C']
CAPTION = 'Time series of bed height (mean z of the 44 highest spheres, top) and mean particle kinetic energy <k_p*> (bottom) for A, B and C.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=False)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
