"""Fig. 9 of Derksen (2011): Solids volume fraction, liquid velocity and solids flux for different lubrication settings: C standard, C_rlub eps ten times larger, C_nlub no lubrication."""
from __future__ import annotations

from .common import FLUX_PROFILES, open_cases, profile_panels, save, plt as _plt

NUMBER = 9
CASES = ['C', 'C_nlub', 'C_rlub']
CAPTION = 'Solids volume fraction, liquid velocity and solids flux for different lubrication settings: C standard, C_rlub eps ten times larger, C_nlub no lubrication.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, *FLUX_PROFILES)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
