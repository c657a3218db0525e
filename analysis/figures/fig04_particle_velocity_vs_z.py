"""Fig. 4 of Derksen (2011): individual particle velocities against height, one row per case
(A at the bottom), three samples spread over each run's averaging window."""
from __future__ import annotations

import numpy as np

from .. import bedrun
from .common import gamma0, open_cases, save, plt as _plt

NUMBER = 4
CASES = ['A', 'B', 'C']
PAPER_CAPTION = 'Individual particle velocities (left: x -component; right: z -component) as a function of the z -location of the particle. Three independent realizations ($3 \\times n_p$ data points per panel, with $n_p = 286$ the number of spheres in each simulation). From bottom to top simulations A , B , and C .'  # verbatim, the paper's
NOTE = "The paper's three independent realizations are taken as three samples spread over each run's averaging window (its start, middle and end): at the quick rung they are a few 1/gamma0 apart and so not independent (ours)."  # ours: what we draw and what the paper does not state


def realization_samples(ds, n: int = 3) -> np.ndarray:
    """Indices of n samples spread evenly over the dataset's averaging window (its first, middle
    and last for n = 3): the farthest apart the run allows, standing for the paper's independent
    realizations."""
    idx = np.flatnonzero(bedrun.window(ds).values)
    return idx[np.round(np.linspace(0, len(idx) - 1, n)).astype(int)] if len(idx) >= n else idx


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    # "From bottom to top simulations A, B, and C": C in the first row
    fig, axes = plt.subplots(len(data), 2, figsize=(6.4, 2.2 * len(data)), sharey=True, squeeze=False)
    for row, (name, ds) in zip(axes[::-1], data.items()):
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        i = realization_samples(ds)
        z = ds.position.values[i, :, 2].ravel() / a
        v = ds.velocity.values[i] / (a * g0)
        for ax, c in zip(row, (0, 2)):
            ax.plot(v[..., c].ravel(), z, ".", ms=1.5, color="k")
        t = ", ".join(f"{ds.time.values[k] * g0:.1f}" for k in i)
        row[0].set_ylabel(f"{name}\nz/a")
        row[1].text(0.98, 0.03, f"{len(i)} x {ds.sizes['particle']} points at t gamma0 = {t}", fontsize=5,
                    ha="right", va="bottom", transform=row[1].transAxes)
    axes[-1, 0].set_xlabel(r"$u_{px}/(a\dot\gamma_0)$"); axes[-1, 1].set_xlabel(r"$u_{pz}/(a\dot\gamma_0)$")
    fig.tight_layout()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
