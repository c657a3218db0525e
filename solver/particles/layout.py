"""Where a scene's spheres are: the scene's own list, or a bed dataset (positions in radii)."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import xarray as xr

from ..config.enums import SphereKind
from ..config.once import per_content


class Bed(NamedTuple):
    """A bed dataset's spheres as a scene reads them (read-only arrays: copied where they move)."""

    x: np.ndarray       # centres, lattice units
    kinds: np.ndarray   # SphereKind codes
    attrs: dict         # the bed dataset's attributes


def read_bed(path, a: float) -> Bed:
    """Centres (lattice units) and kinds of a bed dataset's spheres (positions stored in radii;
    fixed spheres stay fixed, the others are free), and the bed's attributes. The file is opened
    once per content (a case asks for its bed's height before its scene exists, then load_scene
    for its spheres): keyed by the file's bytes, so a bed written again is read again."""
    x, kinds, attrs = per_content(_bed_file, path)
    xa = x * a
    xa.flags.writeable = False
    return Bed(xa, kinds, dict(attrs))


def _bed_file(path) -> tuple[np.ndarray, np.ndarray, dict]:
    """A bed file's centres in radii, kinds (read-only) and attributes."""
    with xr.open_dataset(path) as ds:
        x = np.column_stack([ds.x.values, ds.y.values, ds.z.values])
        kinds = np.where(ds.fixed.values.astype(bool), SphereKind.FIXED, SphereKind.FREE).astype(np.int8)
        attrs = dict(ds.attrs)
    x.flags.writeable = kinds.flags.writeable = False
    return x, kinds, attrs


def sphere_list(scene):
    """(positions, velocities, angular velocities, kinds) of the scene's spheres (a loaded
    Scene's bed as load_scene read it; otherwise read here)."""
    p = scene["particles"]
    if p.get("bed"):
        bed = getattr(scene, "bed", None) or read_bed(p["bed"]["path"], p["radius"])
        x = bed.x.copy()
        z = np.zeros_like(x)
        return x, z, z.copy(), bed.kinds.copy()
    sph = p["spheres"]
    return ([s["position"] for s in sph], [s["velocity"] for s in sph], [s["angular_velocity"] for s in sph],
            [s["kind"] for s in sph])


