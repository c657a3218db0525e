"""Fig. 6 of Derksen (2011): Bed height and kinetic energy of cases B and B2: same settings, independent initial beds."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 6
CASES = ['B', 'B2']
CAPTION = 'Bed height and kinetic energy of cases B and B2: same settings, independent initial beds.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=False)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
