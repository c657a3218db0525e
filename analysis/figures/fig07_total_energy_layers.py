"""Fig. 7 of Derksen (2011): Total kinetic energy n_p <k_p*> of the spheres for beds one layer shallower (B-) and deeper (B+) than B."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 7
CASES = ['B_minus', 'B', 'B_plus']
PAPER_CAPTION = 'Time series of the total kinetic energy of the solid particles. Comparison between different granular bed heights. The time-averaged total kinetic energy for case B^- , B , and B^+ are 0.290, 0.185, and 0.168, respectively. The root-mean-square values of the fluctuations are 0.148, 0.148, and 0.158 for cases B^- , B , and B^+ , respectively.'  # verbatim, the paper's
NOTE = "n_p <k_p*> with n_p the run's number of spheres (286 in B at the paper's box)."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=True)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
