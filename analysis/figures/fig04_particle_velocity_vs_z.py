"""Fig. 4 of Derksen (2011): Individual particle velocities (left: x-component, right: z-component) against the z-location of the particle; the last three samples of each case."""
from __future__ import annotations

from .common import gamma0, open_cases, save, plt as _plt

NUMBER = 4
CASES = ['A', 'B', 'C']
CAPTION = 'Individual particle velocities (left: x-component, right: z-component) against the z-location of the particle; the last three samples of each case.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 3.4), sharey=True)
    for name, ds in data.items():
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        z = ds.position.values[-3:, :, 2].ravel() / a
        v = ds.velocity.values[-3:] / (a * g0)
        ax1.plot(v[..., 0].ravel(), z, ".", ms=2, label=name)
        ax2.plot(v[..., 2].ravel(), z, ".", ms=2)
    ax1.set_xlabel(r"$u_{px}/(a\dot\gamma_0)$"); ax2.set_xlabel(r"$u_{pz}/(a\dot\gamma_0)$"); ax1.set_ylabel("z/a")
    ax1.legend()
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
