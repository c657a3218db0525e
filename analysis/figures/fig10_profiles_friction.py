"""Fig. 10 of Derksen (2011): Solids volume fraction, solids flux and phi-weighted y-angular velocity for friction coefficients mu = 0, 0.1, 0.4 and infinity (case C)."""
from __future__ import annotations

from .common import open_cases, profile_panels, save, plt as _plt

NUMBER = 10
CASES = ['C_mu0', 'C', 'C_mu0p4', 'C_muinf']
CAPTION = 'Solids volume fraction, solids flux and phi-weighted y-angular velocity for friction coefficients mu = 0, 0.1, 0.4 and infinity (case C).'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = profile_panels(plt, data, ["phi", "solids_flux", "phi_omega_y"],
                         [r"$\phi$", r"$\phi u_{px}/(\dot\gamma_0 a)$", r"$\phi\omega_y/\dot\gamma_0$"])
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
