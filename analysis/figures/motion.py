"""The bed in motion over its averaging window: an animation (GIF) from the sphere centres and
speeds stored in book/measured/steady/motion_<profile>_<case>.npz (analysis/steady.py::motion_frames).
Top view (x-y, drawn from the lowest sphere up) and side view (x-z, drawn from the back), each
sphere to scale and coloured by its speed in Fig. 3's four classes ("red: |u_p| >= 0.1 gamma0 a;
yellow: 0.1 gamma0 a > |u_p| >= 0.01 gamma0 a; green: ... >= 0.001 gamma0 a; blue: below").
Ours: the paper shows single realizations (Fig. 3), not their motion."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from solver.contract.files import atomic_write

from .common import plt as _plt
from .fig03_realizations_ABC import CLASSES, LEGEND, speed_class


def _frame_arrays(pos, speed, order_key, i, j):
    order = np.argsort(order_key)
    return np.column_stack([pos[order, i], pos[order, j]]), speed_class(speed[order])


def animate(npz: Path, out: Path, fps: int = 12) -> Path:
    """Draw every frame of the npz into a GIF at out (written atomically)."""
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.collections import EllipseCollection
    from matplotlib.patches import Patch

    plt = _plt()
    with np.load(npz, allow_pickle=False) as f:
        d = {k: f[k] for k in f.files}
    L, W, _ = d["box"]
    top = float(d["position"][..., 2].max()) + 1.5
    fig, (ax_top, ax_side) = plt.subplots(2, 1, figsize=(6.0, 5.2), gridspec_kw={"height_ratios": [W, top]})
    colls = []
    for ax, ylim, ylabel in ((ax_top, W, "y/a"), (ax_side, top, "z/a")):
        n = d["position"].shape[1]
        c = EllipseCollection(np.full(n, 2.0), np.full(n, 2.0), np.zeros(n), units="xy", offsets=np.zeros((n, 2)),
                              offset_transform=ax.transData, edgecolors="k", linewidths=0.2)
        ax.add_collection(c)
        ax.set_xlim(0, L); ax.set_ylim(0, ylim); ax.set_aspect("equal"); ax.set_ylabel(ylabel)
        colls.append(c)
    ax_side.set_xlabel("x/a")
    title = fig.suptitle("")
    fig.legend(handles=[Patch(fc=c, ec="k", lw=0.3, label=t) for c, t in zip(CLASSES, LEGEND)], loc="lower center",
               ncol=4, fontsize=6, frameon=False)

    def draw(k):
        pos, sp = d["position"][k], d["speed"][k]
        for c, key, (i, j) in ((colls[0], pos[:, 2], (0, 1)), (colls[1], -pos[:, 1], (0, 2))):
            xy, col = _frame_arrays(pos, sp, key, i, j)
            c.set_offsets(xy)
            c.set_facecolors(col)
        title.set_text(f"t = {d['t_gamma0'][k]:.1f} / gamma0")
        return colls

    anim = FuncAnimation(fig, draw, frames=len(d["t_gamma0"]), blit=False)
    def write(tmp):  # Pillow names the format by the extension, which the temporary lacks
        anim.save(f"{tmp}.gif", writer=PillowWriter(fps=fps))
        os.replace(f"{tmp}.gif", tmp)

    path = atomic_write(out, write)
    plt.close(fig)
    return path
