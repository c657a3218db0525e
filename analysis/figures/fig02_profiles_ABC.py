"""Fig. 2 of Derksen (2011): Average solids volume fraction (left) and interstitial streamwise liquid velocity (right) against z for the reference cases A, B and C."""
from __future__ import annotations

from .common import open_cases, profile_panels, save, plt as _plt

NUMBER = 2
CASES = ['A', 'B', 'C']
CAPTION = 'Average solids volume fraction (left) and interstitial streamwise liquid velocity (right) against z for the reference cases A, B and C.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, ["phi", "ux_interstitial"], [r"$\phi$", r"$\langle u_x\rangle/(\dot\gamma_0 a)$"])
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
