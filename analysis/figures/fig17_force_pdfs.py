"""Fig. 17 of Derksen (2011): PDFs of the resolved hydrodynamic force F* = F_h / ((4/3) pi a^3 (rho_p - rho) g) on the top layer of spheres for several Shields numbers, Re about 0.12 (x left, z right)."""
from __future__ import annotations

import numpy as np

from .. import bedrun
from .common import label, open_cases, save, plt as _plt

NUMBER = 17
CASES = ['S_Re0p12_rr4_th0p05', 'A', 'S_Re0p12_rr4_th0p15', 'B', 'C', 'S_Re0p12_rr4_th0p64']
CAPTION = 'PDFs of the resolved hydrodynamic force F* = F_h / ((4/3) pi a^3 (rho_p - rho) g) on the top layer of spheres for several Shields numbers, Re about 0.12 (x left, z right).'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 3.2), sharey=True)
    bins = np.linspace(-2, 3, 51)
    for name, ds in data.items():
        Fs = bedrun.force_star(ds)
        for ax, d in ((ax1, 0), (ax2, 2)):
            pdf, edges = np.histogram(Fs[:, d], bins=bins, density=True)
            ax.plot(0.5 * (edges[1:] + edges[:-1]), pdf, label=label(name, ds))
    ax1.set_xlabel(r"$F^*_x$"); ax2.set_xlabel(r"$F^*_z$"); ax1.set_ylabel("PDF"); ax1.set_yscale("log")
    ax2.legend(fontsize=5)
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
