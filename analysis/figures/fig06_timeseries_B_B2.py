"""Fig. 6 of Derksen (2011): Bed height and kinetic energy of cases B and B2: same settings, independent initial beds."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, plt as _plt, profile_panels, save, timeseries, z_over_a  # noqa: F401

NUMBER = 6
CASES = ['B', 'B2']
CAPTION = 'Bed height and kinetic energy of cases B and B2: same settings, independent initial beds.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(5, 4.6), sharex=True)
    for name, ds in data.items():
        t, h, k = timeseries(ds, name)
        ax1.plot(t, h, label=name)
        ax2.plot(t, k, label=name)
    ax1.set_ylabel("bed height / a"); ax2.set_ylabel(r"$\langle k_p^*\rangle$"); ax2.set_xlabel(r"$t\dot\gamma_0$")
    ax2.set_yscale("log"); ax1.legend()
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
