"""Fig. 5 of Derksen (2011): Time series of bed height (mean z of the 44 highest spheres, top) and mean particle kinetic energy <k_p*> (bottom) for A, B and C."""
from __future__ import annotations

from .common import open_cases, save, timeseries_figure, plt as _plt

NUMBER = 5
CASES = ['A', 'B', 'C']
PAPER_CAPTION = "Time series of bed height (top) and average kinetic energy of the solid particles (bottom). The bed height is defined as the average z -center-position of the 44 particles highest up in the bed. The particle's linear kinetic energy is non-dimensionalized according to $k_p^* \\equiv \\frac{1}{2} \\frac{|u_p|^2}{(a\\dot{\\gamma}_0)^2}$; $\\langle k_p^* \\rangle$ indicates averaging over all particles in the bed. Cases A , B , and C are indicated."  # verbatim, the paper's
NOTE = 'Bed height: mean centre height of the 44 highest spheres; <k_p*> over all n_p spheres (the glued monolayer included).'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig = timeseries_figure(plt, data, total=False)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
