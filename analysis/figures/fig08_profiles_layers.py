"""Fig. 8 of Derksen (2011): Solids volume fraction, liquid velocity and solids flux against z for different bed heights (B-, B, B+)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, plt as _plt, profile_panels, save, timeseries, z_over_a  # noqa: F401

NUMBER = 8
CASES = ['B_minus', 'B', 'B_plus']
CAPTION = 'Solids volume fraction, liquid velocity and solids flux against z for different bed heights (B-, B, B+).'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, ["phi", "ux_interstitial", "solids_flux"],
                         [r"$\phi$", r"$\langle u_x\rangle/(\dot\gamma_0 a)$", r"$\phi u_{px}/(\dot\gamma_0 a)$"])
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
