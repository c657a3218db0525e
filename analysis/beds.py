"""Pictures of bed datasets (x, y, z in sphere radii; fixed flag)."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle


def plot_bed(ds, ax_side, ax_top):
    """Side view (x-z) and top view (x-y, coloured by height) of a bed, spheres drawn to scale;
    fixed ones grey."""
    L, W = float(ds.attrs["L_over_a"]), float(ds.attrs["W_over_a"])
    x, y, z = (np.asarray(ds[k]) for k in ("x", "y", "z"))
    fixed = np.asarray(ds["fixed"]).astype(bool)
    order = np.argsort(y)  # draw far spheres first in the side view
    for k in order:
        ax_side.add_patch(Circle((x[k], z[k]), 1.0, fc="0.6" if fixed[k] else "C0", ec="k", lw=0.3, alpha=0.9))
    cmap = plt.get_cmap("viridis")
    zn = (z - z.min()) / max(float(np.ptp(z)), 1e-12)
    for k in np.argsort(z):  # seen from above: the highest spheres last, coloured by height
        ax_top.add_patch(Circle((x[k], y[k]), 1.0, fc="0.6" if fixed[k] else cmap(zn[k]), ec="k", lw=0.3))
    ax_side.axhline(float(ds.attrs["bed_height"]), color="r", lw=0.8, ls="--", label="bed height")
    for ax, top in ((ax_side, float(z.max()) + 1.5), (ax_top, W)):
        ax.set_xlim(0, L)
        ax.set_ylim(0, top)
        ax.set_aspect("equal")
    ax_side.set(xlabel="x / a", ylabel="z / a")
    ax_top.set(xlabel="x / a", ylabel="y / a")
    ax_side.legend(loc="upper right", fontsize=7)
