"""Fig. 14 of Derksen (2011): solids flux per unit width against theta; top: density ratio 4 at
each Re, bottom: Re 0.12 at density ratios 4 and 3."""
from __future__ import annotations

from . import catalogue
from .common import open_cases, save, sweep_panel, sweep_points, plt as _plt

NUMBER = 14
CASES = []
SWEEPS = ['shields_Re0p04_rr4', 'shields_Re0p12_rr4', 'shields_Re0p37_rr4', 'shields_Re0p12_rr3']  # config/cases.yaml: their members are this figure's cases
PAPER_CAPTION = "Averaged volumetric flux per unit lateral width of solids ϕ' as a function of the Shields number θ . Top: for $\\frac{\\rho_p}{\\rho} = 4.0$ and various Re ; bottom: for $Re = 0.12$ and $\\frac{\\rho_p}{\\rho} = 4.0$ and 3.0 . Note the different vertical scales in the two panels."  # verbatim, the paper's
NOTE = "The sweep grid (theta 0.05-0.8, Re about 0.04, 0.12, 0.37) is read off the paper's figure, ours. Linear axes, as the paper's panels with their different vertical scales; error bars: 2 standard errors of each run's mean (ours); dashed: our mobility threshold; grey band: the paper's 0.10 < theta_c < 0.15."  # ours: what we draw and what the paper does not state
PAPER_INTERVAL = (0.10, 0.15)  # "0.10 < theta_c < 0.15" (Sec. IV C)


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in catalogue()[NUMBER].cases})
    rr = lambda ds: float(ds.attrs["density_ratio"])  # noqa: E731
    top = {n: ds for n, ds in data.items() if rr(ds) == 4.0}
    bottom = {n: ds for n, ds in data.items() if abs(float(ds.attrs["Re_target"]) - 0.12) < 1e-9}
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(4.8, 6.0), sharex=True)
    sweep_panel(ax1, sweep_points(top, lambda ds: f"Re ≈ {ds.attrs['Re_target']:g}", lambda s: s["theta"]), "")
    sweep_panel(ax2, sweep_points(bottom, lambda ds: f"ρp/ρ = {rr(ds):g}", lambda s: s["theta"]), r"$\theta$")
    for ax in (ax1, ax2):
        ax.axvspan(*PAPER_INTERVAL, color="0.85", zorder=0, label=None)
    ax1.set_title(r"$\rho_p/\rho = 4$", fontsize=8); ax2.set_title(r"$Re = 0.12$", fontsize=8)
    fig.tight_layout()
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
