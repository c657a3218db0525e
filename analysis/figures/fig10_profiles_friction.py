"""Fig. 10 of Derksen (2011): Solids volume fraction, solids flux and phi-weighted y-angular velocity for friction coefficients mu = 0, 0.1, 0.4 and infinity (case C)."""
from __future__ import annotations

from .common import open_cases, profile_panels, save, plt as _plt

NUMBER = 10
CASES = ['C_mu0', 'C', 'C_mu0p4', 'C_muinf']
PAPER_CAPTION = 'Average solids volume fraction (left), solids flux (middle), and particle y -angular velocity weighted with the solids volume fraction (right) as a function of z . Comparison between different settings of friction coefficient μ . Variants of case C . Case C : $Re \\approx 0.12$, $\\theta \\approx 0.42$.'  # verbatim, the paper's
NOTE = "The paper's third friction value is not stated; mu = 0.4 is ours."  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, ["phi", "solids_flux", "phi_omega_y"],
                         [r"$\phi$", r"$\phi u_{px}/(\dot\gamma_0 a)$", r"$\phi\omega_y/\dot\gamma_0$"])
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
