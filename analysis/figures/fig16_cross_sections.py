"""Fig. 16 of Derksen (2011): cross sections through the beds at theta 0.10, 0.20, 0.42, 0.64:
pressure, sphere velocities and hydrodynamic forces, one colour and one arrow scale for all."""
from __future__ import annotations

import numpy as np

from .. import bedrun
from .common import gamma0, label, open_cases, save, z_over_a, plt as _plt

NUMBER = 16
CASES = ['A', 'B', 'C', 'S_Re0p12_rr4_th0p64']
PAPER_CAPTION = 'Cross sections through the granular beds; single realizations of the pressure distribution in the liquid along with sphere velocities (black, thin-lined vectors) and hydrodynamic forces on the spheres (red, thick-lined vectors). [a]: $\\theta = 0.10$; [b]: $\\theta = 0.20$; [c]: $\\theta = 0.42$; [d]: $\\theta = 0.64$. $Re = 0.12$ – 0.13 in all cases.'  # verbatim, the paper's
NOTE = 'One colour scale (pressure per (4/3) pi a^3 (rho_p - rho) g / a^2, ours) and one arrow scale (velocity per gamma0 a, force per net weight) across the panels, so that they can be compared. Spheres within a of the mid plane are drawn.'  # ours: what we draw and what the paper does not state


def panel_data(ds) -> dict:
    """The last snapshot's pressure (per net weight / a^2) and the spheres within a of its plane
    at the nearest sample: positions / a, velocities / (gamma0 a), forces / net weight."""
    a, g0 = float(ds.attrs["a"]), gamma0(ds)
    weight = bedrun.net_weight(ds)
    t = int(ds.snapshot_time[-1])
    i = int(np.argmin(np.abs(ds.time.values - t)))
    pos = ds.position.values[i] / a
    near = np.abs(pos[:, 1] - float(ds.snapshot_y) / a) < 1.0
    pres = ds.snapshot_pressure.values[-1]
    return {"x": ds.x.values / a, "z": z_over_a(ds), "p": (pres - pres.mean()) * a * a / weight,
            "pos": pos[near], "v": ds.velocity.values[i][near] / (g0 * a), "F": bedrun.hydrodynamic_force(ds)[i][near] / weight}


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})
    panels = {name: panel_data(ds) for name, ds in data.items()}
    # one colour scale and one arrow scale for all panels (the paper's panels compare so)
    plim = max(float(np.percentile(np.abs(d["p"]), 99)) for d in panels.values()) or 1.0
    vmax = max((float(np.abs(d["v"]).max()) for d in panels.values() if d["v"].size), default=1.0) or 1.0
    fmax = max((float(np.abs(d["F"]).max()) for d in panels.values() if d["F"].size), default=1.0) or 1.0
    fig, axes = plt.subplots(len(data), 1, figsize=(7.5, 2.4 * len(data)), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, (name, ds), tag in zip(axes, data.items(), "abcd"):
        d = panels[name]
        mesh = ax.pcolormesh(d["x"], d["z"], d["p"], shading="auto", cmap="RdBu_r", vmin=-plim, vmax=plim)
        # 2 radii per largest velocity, 2 radii per largest force: the same length means the same value in every panel
        ax.quiver(d["pos"][:, 0], d["pos"][:, 2], d["v"][:, 0], d["v"][:, 2], angles="xy", scale_units="xy",
                  scale=vmax / 2.0, width=0.002, color="k")
        ax.quiver(d["pos"][:, 0], d["pos"][:, 2], d["F"][:, 0], d["F"][:, 2], angles="xy", scale_units="xy",
                  scale=fmax / 2.0, width=0.005, color="red")
        ax.set_ylabel("z/a"); ax.set_title(f"[{tag}] " + label(name, ds), fontsize=7); ax.set_aspect("equal")
    axes[-1].set_xlabel("x/a")
    fig.colorbar(mesh, ax=list(axes), shrink=0.6, label=r"$(p - \bar p)\,a^2/W$, $W = \frac{4}{3}\pi a^3(\rho_p-\rho)g$")
    axes[0].text(0.0, 1.25, f"arrows: 2a = velocity {vmax:.2g} γ0a (black), force {fmax:.2g} W (red)", fontsize=6,
                 transform=axes[0].transAxes)
    save(fig, prefix, NUMBER, PAPER_CAPTION, NOTE, paths, __name__)
    plt.close(fig)
