"""Bed generation (paper Sec. II): a dense monolayer of fixed spheres touching the bottom wall,
then mobile spheres dropped from a random cloud through vacuum (e = 0.8) until at rest.

Units: radius a = 1, gravity g = 1, time in sqrt(a/g); periodic in x and y.

Monolayer. Random sequential addition jams near a surface fraction of 0.55, short of the
paper's sigma = 0.7, so the discs are packed by growth with random displacements (a Monte
Carlo variant of the Lubachevsky & Stillinger (1990) compression): n discs start at random
with the radius half the smallest distance; each sweep displaces every disc at random (moves
that would overlap are rejected) and the radius then grows to half the new smallest distance,
until it reaches a. Far below 2-D random close packing (~0.82) this converges in a few sweeps.

Pour. The mobile spheres are placed at random, without overlap, in a cloud of solids fraction
`drop_fraction` above the monolayer and fall under gravity with event-driven collisions
(solver/particles/advance.py: restitution e, friction mu, the bottom wall and the fixed spheres as
obstacles) until every sphere is slower than rest_speed for rest_steps consecutive steps;
then velocities are set to zero.
"""
from __future__ import annotations

import copy
import math

import numpy as np
import xarray as xr
from numba import njit
from tqdm.auto import tqdm

from ..config.overrides import apply_overrides
from ..config.paths import BED_DEFAULTS
from ..config.schema import load_schema, validate_structure
from ..yamlio import dump_yaml, read_yaml_file
from ..contract.files import provenance
from ..contract.layout import variable
from ..contract.measures import top_heights
from ..errors import SceneError
from .advance import advance
from .neighbours import min_gap


def load_bed_config(overrides=None, base: dict | None = None) -> dict:
    base = read_yaml_file(BED_DEFAULTS) if base is None else base
    cfg = validate_structure(apply_overrides(base, overrides), load_schema("bed.schema.yaml"))
    L, W = cfg["L_over_a"], cfg["W_over_a"]
    sigma = cfg["n_fixed"] * math.pi / (L * W)
    if sigma > 0.8:
        raise SceneError(f"n_fixed = {cfg['n_fixed']} on {L} x {W} gives sigma = {sigma:.3f}; allowed: sigma <= 0.8 "
                         "(2-D random close packing is ~0.82)")
    if n_mobile(cfg) < 0:
        raise SceneError(f"extra_layers = {cfg['extra_layers']} removes more than the {cfg['n_mobile']} mobile spheres")
    return cfg


def n_mobile(cfg: dict) -> int:
    return cfg["n_mobile"] + cfg["extra_layers"] * cfg["layer_size"]


# ----------------------------------------------------------------------------- monolayer
@njit(cache=True)
def _min_dist2(p, L, W):
    n = p.shape[0]
    best = np.inf
    for i in range(n):
        for j in range(i + 1, n):
            dx = p[j, 0] - p[i, 0]
            dy = p[j, 1] - p[i, 1]
            dx -= L * np.floor(dx / L + 0.5)
            dy -= W * np.floor(dy / W + 0.5)
            best = min(best, dx * dx + dy * dy)
    return best


@njit(cache=True)
def _shake(p, r, L, W, step, rng_u):
    """One sweep of random displacements keeping all discs of radius r apart."""
    n = p.shape[0]
    d2 = 4.0 * r * r
    k = 0
    for i in range(n):
        nx = (p[i, 0] + step * (2 * rng_u[k] - 1)) % L
        ny = (p[i, 1] + step * (2 * rng_u[k + 1] - 1)) % W
        k += 2
        ok = True
        for j in range(n):
            if j != i:
                dx = p[j, 0] - nx
                dy = p[j, 1] - ny
                dx -= L * np.floor(dx / L + 0.5)
                dy -= W * np.floor(dy / W + 0.5)
                if dx * dx + dy * dy < d2:
                    ok = False
                    break
        if ok:
            p[i, 0] = nx
            p[i, 1] = ny


def monolayer(n: int, L: float, W: float, rng, max_sweeps: int = 100000) -> np.ndarray:
    """Centres (n, 2) of n non-overlapping unit discs in the periodic L x W rectangle."""
    p = rng.random((n, 2)) * [L, W]
    for _ in range(max_sweeps):
        r = 0.5 * math.sqrt(_min_dist2(p, L, W))
        if r >= 1.0:
            return p
        _shake(p, r, L, W, max(0.05, 0.5 * (1.0 - r) + 0.1), rng.random(2 * n))
    raise RuntimeError(f"monolayer of {n} discs on {L} x {W} did not reach radius 1")


# ----------------------------------------------------------------------------- pour
def _drop_cloud(n, L, W, z0, fraction, rng):
    """n non-overlapping unit spheres at random in a slab above z0 holding them at `fraction`."""
    height = n * 4 / 3 * math.pi / (fraction * L * W) + 2.0
    pts = np.empty((n, 3))
    k = 0
    tries = 0
    while k < n:
        tries += 1
        if tries > 10**6:
            raise RuntimeError("could not place the drop cloud; lower pour.drop_fraction")
        q = rng.random(3) * [L, W, height] + [0, 0, z0 + 1.0]
        d = pts[:k] - q
        d[:, 0] -= L * np.round(d[:, 0] / L)
        d[:, 1] -= W * np.round(d[:, 1] / W)
        if k == 0 or (d * d).sum(axis=1).min() >= 4.0 * 1.0001:
            pts[k] = q
            k += 1
    return pts


def initial_pour(cfg: dict):
    """The pour's start: (x, fixed, L, W) with the monolayer touching the wall (z = a) and the
    mobile spheres in their random cloud above it."""
    rng = np.random.default_rng(cfg["seed"])
    L, W = float(cfg["L_over_a"]), float(cfg["W_over_a"])
    nf, nm = cfg["n_fixed"], n_mobile(cfg)
    xy = monolayer(nf, L, W, rng)
    fixed_x = np.column_stack([xy, np.ones(nf)])
    mob = _drop_cloud(nm, L, W, 2.0, cfg["pour"]["drop_fraction"], rng)
    fixed = np.zeros(nf + nm, bool)
    fixed[:nf] = True
    return np.vstack([fixed_x, mob]), fixed, L, W


def generate(cfg: dict, progress: bool = True) -> xr.Dataset:
    """Make the bed of a validated bed config; returns the bed dataset."""
    x, fixed, L, W = initial_pour(cfg)
    nm = int((~fixed).sum())
    p = cfg["pour"]
    v = np.zeros_like(x)
    w = np.zeros_like(x)
    box = (L, W, np.inf)
    dt = p["dt"]
    steps = int(p["max_time"] / dt)
    calm = 0
    collisions = 0
    bar = tqdm(total=steps, desc="pour", unit="step", disable=not progress, leave=False)
    for step in range(steps):
        v[~fixed, 2] -= dt  # gravity, g = 1
        collisions += advance(x, v, w, fixed, 1.0, dt, box, p["restitution"], p["friction"],
                              v_elastic=p["v_elastic"], max_collisions=p["max_collisions_per_step"],
                              walls=(True, False))
        speed = np.sqrt((v[~fixed] ** 2).sum(axis=1)).max() if nm else 0.0
        calm = calm + 1 if speed < p["rest_speed"] else 0
        bar.update(1)
        if calm >= p["rest_steps"]:
            break
    bar.close()
    if calm < p["rest_steps"]:
        raise RuntimeError(f"bed not at rest after pour.max_time = {p['max_time']} (largest speed {speed:.3g})")
    x[:, 0] %= L
    x[:, 1] %= W
    return bed_dataset(x, fixed, cfg, {"pour_time": (step + 1) * dt, "pour_collisions": collisions,
                                       "min_gap": min_gap(x, fixed, 1.0, (L, W, np.inf))})


# ----------------------------------------------------------------------------- statistics
def statistics(x: np.ndarray, fixed: np.ndarray, L: float, W: float, n_top: int) -> dict:
    """Surface fraction sigma of the monolayer, bed height h (mean centre height of the n_top
    highest spheres, the paper's definition in Sec. IV A), roughness z_rms of those, and the
    overall solids volume fraction N (4/3) pi a^3 / (L W D) for two bed depths D (a = 1):
    `phi` up to the mean top surface, D = h + a, and `phi_envelope` up to the top of the highest
    sphere, D = max z + a. The paper does not say which volume its phi ~ 0.52 refers to; the
    envelope reading reproduces it (0.52-0.53), the mean-surface one gives 0.57-0.59."""
    z = top_heights(x[:, 2], n_top)
    h = float(z.mean())
    vol = len(x) * 4 / 3 * math.pi
    return {"sigma": float(fixed.sum() * math.pi / (L * W)), "bed_height": h,
            "z_rms": float(z.std()), "phi": float(vol / (L * W * (h + 1.0))),
            "phi_envelope": float(vol / (L * W * (z[0] + 1.0)))}


def bed_dataset(x, fixed, cfg, extra) -> xr.Dataset:
    L, W = float(cfg["L_over_a"]), float(cfg["W_over_a"])
    st = statistics(x, fixed, L, W, cfg["n_fixed"])
    ds = xr.Dataset(
        {"x": variable("x", x[:, 0], "bed"), "y": variable("y", x[:, 1], "bed"), "z": variable("z", x[:, 2], "bed"),
         "fixed": variable("fixed", fixed.astype(np.int8), "bed")},
        coords={"sphere": variable("sphere", np.arange(len(x)), "bed")})
    ds.attrs.update({"title": "granular bed", "length_unit": "sphere radius a", "L_over_a": L, "W_over_a": W,
                     "n_fixed": int(fixed.sum()), "n_mobile": int((~fixed).sum()), "seed": cfg["seed"],
                     "config": dump_yaml(copy.deepcopy(cfg)), **st, **extra, **provenance()})
    return ds
