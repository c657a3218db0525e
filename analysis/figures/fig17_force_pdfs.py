"""Fig. 17 of Derksen (2011): PDFs of the hydrodynamic force on the top-layer spheres for several
Shields numbers at Re about 0.12; top: streamwise, bottom: vertical."""
from __future__ import annotations

import numpy as np

from .. import bedrun
from .common import label, open_cases, save, plt as _plt

NUMBER = 17
CASES = ['S_Re0p12_rr4_th0p05', 'A', 'S_Re0p12_rr4_th0p15', 'B', 'C', 'S_Re0p12_rr4_th0p64']
PAPER_CAPTION = 'Probability density functions of the resolved hydrodynamic force on the top layer of spheres in the beds for various Shields numbers as indicated. $\\text{Re} = 0.12\\text{--}0.13$. Top: force in streamwise (x) direction; bottom: force in vertical (z) direction.'  # verbatim, the paper's
NOTE = "The Shields numbers of the PDFs are ours (the paper's figure does not list them here). Forces over the last 100 a^2/nu of each run (its whole averaging window when shorter); bins span every PDF's range."  # ours: what we draw and what the paper does not state


def common_bins(samples, n: int = 60) -> np.ndarray:
    """Bins over the range of every sample set (0.1 to 99.9 percentiles, widened by a tenth), so
    that no PDF is cut off at high theta."""
    lo = min(float(np.percentile(v, 0.1)) for v in samples)
    hi = max(float(np.percentile(v, 99.9)) for v in samples)
    pad = 0.1 * (hi - lo)
    return np.linspace(lo - pad, hi + pad, n + 1)


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    forces = {name: bedrun.force_star(ds) for name, ds in data.items()}
    fig, axes = plt.subplots(2, 1, figsize=(4.8, 5.6))  # "Top: ... (x) direction; bottom: ... (z) direction"
    for ax, d, xl in ((axes[0], 0, r"$F^*_x$"), (axes[1], 2, r"$F^*_z$")):
        bins = common_bins([F[:, d] for F in forces.values()])
        for name, ds in data.items():
            pdf, edges = np.histogram(forces[name][:, d], bins=bins, density=True)
            ax.plot(0.5 * (edges[1:] + edges[:-1]), np.where(pdf > 0, pdf, np.nan), label=label(name, ds))
        ax.axvline(1.0, color="0.5", lw=0.6, ls=":")
        ax.set_xlabel(xl); ax.set_ylabel("PDF"); ax.set_yscale("log")
    axes[0].legend(fontsize=5)
    fig.tight_layout()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
