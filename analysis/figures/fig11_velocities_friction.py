"""Fig. 11 of Derksen (2011): Average solids and liquid velocity for four friction variants of case C; solids velocity shown where phi > 0.025."""
from __future__ import annotations

from .common import open_cases, save, velocities_figure, plt as _plt

NUMBER = 11
CASES = ['C_mu0', 'C', 'C_mu0p4', 'C_muinf']
PAPER_CAPTION = 'Average solids and liquid velocity for four variants of case C ($Re \\approx 0.12$, $\\theta \\approx 0.42$), which only differ by the friction factor μ . The solids velocity is indicated only if locally $\\phi > 0.025$.'  # verbatim, the paper's
NOTE = "The paper's third friction value is not stated; mu = 0.4 is ours."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = velocities_figure(plt, data)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
