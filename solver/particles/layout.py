"""Where a scene's spheres are: the scene's own list, or a bed dataset (positions in radii)."""
from __future__ import annotations

import numpy as np
import xarray as xr

from ..config.enums import SphereKind


def read_bed(path, a: float):
    """Centres (lattice units) and kinds of a bed dataset's spheres (positions stored in radii;
    fixed spheres stay fixed, the others are free), and the bed's attributes."""
    with xr.open_dataset(path) as ds:
        x = np.column_stack([ds.x.values, ds.y.values, ds.z.values]) * a
        kinds = np.where(ds.fixed.values.astype(bool), SphereKind.FIXED, SphereKind.FREE).astype(np.int8)
        attrs = dict(ds.attrs)
    return x, kinds, attrs


def sphere_list(scene: dict):
    """(positions, velocities, angular velocities, kinds) of the scene's spheres."""
    p = scene["particles"]
    if p.get("bed"):
        x, kinds, _ = read_bed(p["bed"]["path"], p["radius"])
        z = np.zeros_like(x)
        return x, z, z.copy(), kinds
    sph = p["spheres"]
    return ([s["position"] for s in sph], [s["velocity"] for s in sph], [s["angular_velocity"] for s in sph],
            [s["kind"] for s in sph])


