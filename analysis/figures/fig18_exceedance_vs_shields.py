"""Fig. 18 of Derksen (2011): Probability of F_h* > 1 on top-layer spheres against the Shields number, Re about 0.12, for the x and z components."""
from __future__ import annotations

from .. import bedrun
from . import catalogue
from .common import open_cases, save, plt as _plt

NUMBER = 18
CASES = []
SWEEPS = ['shields_Re0p12_rr4']  # config/cases.yaml: their members are this figure's cases
PAPER_CAPTION = 'Probability of $F_h^* \\equiv \\frac{F_h}{\\frac{4}{3}\\pi a^3(\\rho_p - \\rho)g}$ on top layer spheres being larger than 1 as a function of the Shields number. $\\text{Re} = 0.12\\text{--}0.13$.'  # verbatim, the paper's
NOTE = 'The sweep grid is ours, read off Fig. 14. P over the 44 top spheres and the force window of Fig. 17.'  # ours: what we draw and what the paper does not state


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in catalogue()[NUMBER].cases})

    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    pts = []
    for name, ds in data.items():
        Fs = bedrun.force_star(ds)
        pts.append((bedrun.shear_numbers(ds)["theta"], bedrun.exceedance(Fs[:, 0]), bedrun.exceedance(Fs[:, 2])))
    pts.sort()
    th = [p[0] for p in pts]
    ax.plot(th, [p[1] for p in pts], "o-", label=r"$P(F^*_x > 1)$")
    ax.plot(th, [p[2] for p in pts], "s-", label=r"$P(F^*_z > 1)$")
    ax.set_xlabel(r"$\theta$"); ax.set_ylabel("probability"); ax.legend()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
