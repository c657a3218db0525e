"""Fig. 16 of Derksen (2011): Cross sections through the beds: pressure in the liquid on the mid y-plane with sphere velocities (thin) and hydrodynamic forces (thick) of the spheres near the plane."""
from __future__ import annotations

import numpy as np

from .common import label, open_cases, save, z_over_a, plt as _plt

NUMBER = 16
CASES = ['A', 'B', 'C', 'S_Re0p12_rr4_th0p64']
CAPTION = 'Cross sections through the beds: pressure in the liquid on the mid y-plane with sphere velocities (thin) and hydrodynamic forces (thick) of the spheres near the plane.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, axes = plt.subplots(len(data), 1, figsize=(6, 2.4 * len(data)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (name, ds) in zip(axes, data.items()):
        a = float(ds.attrs["a"])
        p = ds.snapshot_pressure.values[-1]
        x = ds.x.values / a
        ax.pcolormesh(x, z_over_a(ds), p, shading="auto", cmap="RdBu_r")
        t = int(ds.snapshot_time[-1])
        i = int(np.argmin(np.abs(ds.time.values - t)))
        pos = ds.position.values[i] / a
        near = np.abs(pos[:, 1] - float(ds.snapshot_y) / a) < 1.0
        v = ds.velocity.values[i][near]
        F = ds.force.values[i][near]
        ax.quiver(pos[near, 0], pos[near, 2], v[:, 0], v[:, 2], width=0.002)
        ax.quiver(pos[near, 0], pos[near, 2], F[:, 0], F[:, 2], color="red", width=0.005)
        ax.set_ylabel("z/a"); ax.set_title(label(name, ds), fontsize=7); ax.set_aspect("equal")
    axes[-1].set_xlabel("x/a")
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
