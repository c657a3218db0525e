"""Fig. 9 of Derksen (2011): Solids volume fraction, liquid velocity and solids flux for different lubrication settings: C standard, C_rlub eps ten times larger, C_nlub no lubrication."""
from __future__ import annotations

from .common import FLUX_PROFILES, open_cases, profile_panels, save, plt as _plt

NUMBER = 9
CASES = ['C', 'C_nlub', 'C_rlub']
PAPER_CAPTION = 'Average solids volume fraction (left), streamwise liquid velocity (middle) and solids flux (right) as a function of z . Comparison between different settings for the lubrication force: C has standard settings, C_{rlub} has a 10 times smaller lubrication force saturation level ($\\varepsilon = 2 \\cdot 10^{-3}a$), C_{nlub} has no lubrication force. Case C : $Re \\approx 0.12$, $\\theta \\approx 0.42$.'  # verbatim, the paper's
NOTE = 'C_rlub: eps = 2e-3 a; C_nlub: no lubrication force.'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, *FLUX_PROFILES)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
