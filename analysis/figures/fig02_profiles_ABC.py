"""Fig. 2 of Derksen (2011): Average solids volume fraction (left) and interstitial streamwise liquid velocity (right) against z for the reference cases A, B and C."""
from __future__ import annotations

from .common import open_cases, profile_panels, save, plt as _plt

NUMBER = 2
CASES = ['A', 'B', 'C']
PAPER_CAPTION = 'Average solids volume fraction (left) and interstitial streamwise liquid velocity (right) as a function of the vertical coordinate z for the three reference cases A, B, and C as identified in the text.'  # verbatim, the paper's
NOTE = "Averages over each run's averaging window; its start and length, in 1/gamma0 and in a^2/nu, are in the numbers table (run lengths ours, shorter than the paper's below the paper rung)."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, ["phi", "ux_interstitial"], [r"$\phi$", r"$\langle u_x\rangle/(\dot\gamma_0 a)$"])
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
