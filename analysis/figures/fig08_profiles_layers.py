"""Fig. 8 of Derksen (2011): Solids volume fraction, liquid velocity and solids flux against z for different bed heights (B-, B, B+)."""
from __future__ import annotations

from .common import FLUX_PROFILES, open_cases, profile_panels, save, plt as _plt

NUMBER = 8
CASES = ['B_minus', 'B', 'B_plus']
CAPTION = 'Solids volume fraction, liquid velocity and solids flux against z for different bed heights (B-, B, B+).'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, *FLUX_PROFILES)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
