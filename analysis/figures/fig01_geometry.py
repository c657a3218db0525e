"""Fig. 1 of Derksen (2011): Flow geometry and coordinate system: spheres on the flat bottom wall, sheared by the upper wall moving in x."""
from __future__ import annotations

import numpy as np
from matplotlib.patches import Circle, Rectangle

from solver.config.catalogue import load_profiles

from .common import save, plt as _plt

NUMBER = 1
CASES = []
CONFIG = ["config/profiles.yaml"]  # what the script reads itself (the Snakefile declares it)
PAPER_CAPTION = 'Flow geometry and coordinate system. Randomly placed spheres on the flat bottom wall experience a shear flow due to the motion in x -direction of an upper wall.'  # verbatim, the paper's
NOTE = 'Box proportions from the paper profile (config/profiles.yaml); the spheres are an illustration (random, non-overlapping), not one of our beds.'  # ours: what we draw and what the paper does not state


def illustrative_spheres(L: float, z_lo: float, z_hi: float, n: int, seed: int = 1) -> list:
    """Up to n non-overlapping unit circles in [1, L-1] x [z_lo, z_hi] (rejection sampling): an
    illustration of a bed, not one of ours."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(50 * n):
        c = (rng.uniform(1, L - 1), rng.uniform(z_lo, z_hi))
        if all((c[0] - x) ** 2 + (c[1] - z) ** 2 >= 4.0 for x, z in out):
            out.append(c)
        if len(out) == n:
            break
    return out


def make(paths: dict, prefix) -> None:
    plt = _plt()
    prof = load_profiles()["paper"]
    L, H = prof["L_over_a"], prof["H_over_a"]
    fig, ax = plt.subplots(figsize=(5.5, 4.6))
    ax.add_patch(Rectangle((0, 0), L, H, fill=False, lw=1))
    glued = [(x, 1.0) for x in np.arange(1, L, 2.05)]
    for x, z in glued:
        ax.add_patch(Circle((x, z), 1, fc="0.6", ec="k", lw=0.4))
    for x, z in illustrative_spheres(L, 2.9, 9.0, 60):
        if all((x - gx) ** 2 + (z - gz) ** 2 >= 4.0 for gx, gz in glued):
            ax.add_patch(Circle((x, z), 1, fc="C0", ec="k", lw=0.3, alpha=0.7))
    # labels in the free liquid layer and outside the box, never on a sphere
    ax.annotate("", (L * 0.8, H + 0.6), (L * 0.4, H + 0.6), arrowprops=dict(arrowstyle="->"))
    ax.text(L * 0.6, H + 1.0, "upper wall moves at $u_0$ in x", ha="center", va="bottom", fontsize=8)
    ax.text(L / 2, 0.75 * H, "liquid: laminar shear flow", ha="center", fontsize=8)
    ax.text(L / 2, 0.62 * H, f"L = {L:g}a, H = {H:g}a; W = {prof['W_over_a']:g}a (periodic in x and y)",
            ha="center", fontsize=7)
    ax.text(L + 0.4, 6.0, "mobile\nspheres", ha="left", va="center", fontsize=7)
    ax.text(L + 0.4, 1.0, "glued\nmonolayer", ha="left", va="center", fontsize=7)
    ax.text(L * 0.6, -0.4, "bottom wall at rest", ha="center", va="top", fontsize=8)
    ax.set_xlim(-1, L + 4.5); ax.set_ylim(-2.2, H + 3); ax.set_aspect("equal")
    ax.set_xlabel("x/a (streamwise)"); ax.set_ylabel("z/a")
    fig.tight_layout()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
