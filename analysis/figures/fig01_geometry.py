"""Fig. 1 of Derksen (2011): Flow geometry and coordinate system: spheres on the flat bottom wall, sheared by the upper wall moving in x."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from matplotlib.patches import Circle, Rectangle

from .common import save, plt as _plt

NUMBER = 1
CASES = []
CONFIG = ["config/profiles.yaml"]  # what the script reads itself (the Snakefile declares it)
CAPTION = 'Flow geometry and coordinate system: spheres on the flat bottom wall, sheared by the upper wall moving in x.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    prof = yaml.safe_load((Path(__file__).resolve().parents[2] / CONFIG[0]).read_text())["profiles"]["paper"]
    L, H = prof["L_over_a"], prof["H_over_a"]
    fig, ax = plt.subplots(figsize=(5.5, 4.0))
    ax.add_patch(Rectangle((0, 0), L, H, fill=False, lw=1))
    rng = np.random.default_rng(1)
    for x in np.arange(1, L, 2.05):
        ax.add_patch(Circle((x, 1), 1, fc="0.6", ec="k", lw=0.4))
    for _ in range(60):
        ax.add_patch(Circle((rng.uniform(1, L - 1), rng.uniform(2.7, 9)), 1, fc="C0", ec="k", lw=0.3, alpha=0.7))
    ax.annotate("", (L * 0.8, H + 0.8), (L * 0.4, H + 0.8), arrowprops=dict(arrowstyle="->"))
    ax.text(L * 0.6, H + 1.2, "$u_0$", ha="center")
    ax.set_xlim(-1, L + 1); ax.set_ylim(-1, H + 2.5); ax.set_aspect("equal")
    ax.set_xlabel("x/a (streamwise, periodic)"); ax.set_ylabel("z/a")
    ax.text(L / 2, -0.8, f"L = {L:g}a, W = {prof['W_over_a']:g}a (periodic in y), H = {H:g}a", ha="center", va="top")
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
