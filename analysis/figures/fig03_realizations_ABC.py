"""Fig. 3 of Derksen (2011): single realizations of the beds A, B and C, each sphere drawn to size
and coloured by its speed in the caption's four classes."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Circle, Patch

from .. import bedrun
from .common import gamma0, label, open_cases, save, plt as _plt


NUMBER = 3
CASES = ['A', 'B', 'C']
PAPER_CAPTION = 'Single realizations of the reference sheared granular beds A, B, and C. The spheres are shaded/colored according to their absolute velocity: red: $|\\mathbf{u}_p| \\geq 0.1\\dot{\\gamma}_0a$; yellow: $0.1\\dot{\\gamma}_0a > |\\mathbf{u}_p| \\geq 0.01\\dot{\\gamma}_0a$; green: $0.01\\dot{\\gamma}_0a > |\\mathbf{u}_p| \\geq 0.001\\dot{\\gamma}_0a$; blue: $0.001\\dot{\\gamma}_0a > |\\mathbf{u}_p|$.'  # verbatim, the paper's
NOTE = "The last sample of each run. Top row: seen from above, spheres to scale, drawn from the lowest up so that the top layer shows; bottom row: seen from the side (y into the page). Colour classes as the paper's caption."  # ours: what we draw and what the paper does not state
CLASSES = ("red", "yellow", "green", "blue")
LEGEND = (r"$|u_p| \geq 0.1\dot\gamma_0a$", r"$\geq 0.01\dot\gamma_0a$", r"$\geq 0.001\dot\gamma_0a$",
          r"$< 0.001\dot\gamma_0a$")


def speed_class(speed_over_g0a: np.ndarray) -> np.ndarray:
    """The caption's colour of each sphere: red |u_p| >= 0.1 gamma0 a, yellow >= 0.01, green >=
    0.001, blue below."""
    s = np.asarray(speed_over_g0a)
    return np.select([s >= 0.1, s >= 0.01, s >= 0.001], CLASSES[:3], CLASSES[3])


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    fig, axes = plt.subplots(2, len(data), figsize=(3.3 * len(data), 3.6), squeeze=False,
                             gridspec_kw={"height_ratios": [1.0, 0.75]})
    for k, (name, ds) in enumerate(data.items()):
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        x = ds.position.values[-1] / a
        col = speed_class(np.linalg.norm(ds.velocity.values[-1], axis=1) / (a * g0))
        dom = bedrun.scene(ds)["domain"]
        L, W = dom["nx"] / a, dom["ny"] / a
        for ax, (i, j), order in ((axes[0, k], (0, 1), np.argsort(x[:, 2])), (axes[1, k], (0, 2), np.argsort(-x[:, 1]))):
            for n in order:  # drawn from the back (low, or far in y) to the front
                ax.add_patch(Circle((x[n, i], x[n, j]), 1.0, fc=col[n], ec="k", lw=0.25))
            ax.set_xlim(0, L); ax.set_aspect("equal")
        axes[0, k].set_ylim(0, W); axes[0, k].set_title(label(name, ds), fontsize=7)
        axes[1, k].set_ylim(0, x[:, 2].max() + 1.5); axes[1, k].set_xlabel("x/a")
    axes[0, 0].set_ylabel("y/a"); axes[1, 0].set_ylabel("z/a")
    fig.legend(handles=[Patch(fc=c, ec="k", lw=0.3, label=t) for c, t in zip(CLASSES, LEGEND)], loc="lower center",
               ncol=4, fontsize=6, frameon=False)
    fig.subplots_adjust(bottom=0.2)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
