"""Fig. 12 of Derksen (2011): PDFs of streamwise particle velocity u_px/U_s for three Shields numbers, Re about 0.12; velocities below 0.02 U_s left out."""
from __future__ import annotations

import numpy as np

from .. import bedrun
from .common import label, open_cases, save, plt as _plt

NUMBER = 12
CASES = ['S_Re0p12_rr4_th0p15', 'B', 'C']
PAPER_CAPTION = 'PDFs of streamwise particle velocity for three values of the Shields number as indicated. $Re \\approx 0.12$. Particles with streamwise velocity less than $U_{co} = 0.02U_s$ have been discarded in the PDFs.'  # verbatim, the paper's
NOTE = "The cut is one-sided (u_px >= U_co kept), the paper's words; the two-sided reading is set beside it in the book. The theta values are the paper's."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    for name, ds in data.items():
        a, nu = float(ds.attrs["a"]), float(ds.attrs["nu"])
        p = bedrun.scene(ds)["particles"]
        Us = bedrun.stokes_velocity(float(np.linalg.norm(p["gravity"])), p["density_ratio"], a, nu)
        mob = ds.fixed.values == 0
        win = bedrun.window(ds).values
        pdf, edges, mean = bedrun.velocity_pdf(ds.velocity.values[win][:, mob, 0], Us)
        ax.plot(0.5 * (edges[1:] + edges[:-1]), pdf, label=f"{label(name, ds)}, mean {mean:.2f}")
    ax.set_xlabel(r"$u_{px}/U_s$"); ax.set_ylabel("PDF"); ax.set_yscale("log"); ax.legend(fontsize=6)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
