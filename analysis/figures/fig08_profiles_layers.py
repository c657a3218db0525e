"""Fig. 8 of Derksen (2011): Solids volume fraction, liquid velocity and solids flux against z for different bed heights (B-, B, B+)."""
from __future__ import annotations

from .common import FLUX_PROFILES, open_cases, profile_panels, save, plt as _plt

NUMBER = 8
CASES = ['B_minus', 'B', 'B_plus']
PAPER_CAPTION = 'Average solids volume fraction (left), streamwise liquid velocity (middle), and solids flux (right) as a function of z . Comparison between different granular bed heights. Variants of case B ($Re \\approx 0.12$, $\\theta \\approx 0.20$).'  # verbatim, the paper's
NOTE = 'B+ and B- add or remove one sphere layer (about 1.7a) and move the top wall with it (ours: the paper gives no layer thickness).'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, *FLUX_PROFILES)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
