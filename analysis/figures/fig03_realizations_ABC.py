"""Fig. 3 of Derksen (2011): Single realizations of the beds A, B and C, spheres coloured by |u_p|/(a gamma0): red >= 0.1, green 0.01-0.1, blue below 0.01."""
from __future__ import annotations

import numpy as np

from .common import gamma0, open_cases, save, plt as _plt

NUMBER = 3
CASES = ['A', 'B', 'C']
CAPTION = 'Single realizations of the beds A, B and C, spheres coloured by |u_p|/(a gamma0): red >= 0.1, green 0.01-0.1, blue below 0.01.'


def make(paths: dict, prefix) -> None:
    plt = _plt()
    data = open_cases({c: paths[c] for c in CASES})

    fig = plt.figure(figsize=(9, 3.2))
    for k, (name, ds) in enumerate(data.items()):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        a, g0 = float(ds.attrs["a"]), gamma0(ds)
        x = ds.position.values[-1] / a
        s = np.linalg.norm(ds.velocity.values[-1], axis=1) / (a * g0)
        col = np.where(s >= 0.1, "red", np.where(s >= 0.01, "green", "blue"))
        ax.scatter(x[:, 0], x[:, 1], x[:, 2], c=col, s=12, depthshade=True)
        ax.set_title(name); ax.set_xlabel("x/a"); ax.set_ylabel("y/a"); ax.set_zlabel("z/a")
    save(fig, prefix, NUMBER, CAPTION, paths, __name__)
    plt.close(fig)
