"""The stability map (`python -m solver stability`): every probe of config/stability.yaml, one row
per point, in the order of the axes of issue 15:

- tau (lattice viscosity), TRT and BGK: Taylor-Green decay rate over tau x speed (the pair that
  interacts: a small tau and a large speed is where a lattice Boltzmann run goes unstable),
  Couette start-up, Poiseuille wall slip, the coupled step with fixed spheres near tau = 1/2, and
  the immersed-boundary drag of a sphere calibrated at one viscosity;
- wall speed / Mach: Couette error and mass drift;
- float32 against float64: steady Couette over 1e5 steps at speeds down to 1e-5, and a settling sphere;
- density ratio: settling and spin in shear, with and without the virtual-mass terms and the
  rigid-body internal-fluid term;
- sphere speed per step: a prescribed sphere's no-slip residual, and overlaps of event-driven
  collisions at any speed;
- lubrication: approach under the implicit update against the exact solution of the law over eps,
  delta and the approach speed, and the gap below which the lattice no longer resolves the
  approach force (against Brenner's exact sphere-wall drag);
- restitution and friction in a poured bed: coming to rest, the collision budget, the energy balance;
- forcing passes and the row-sum fraction at contact.

solver/envelope.py turns the rows into the limits the scene check enforces (config/envelope.yaml).
"""
from __future__ import annotations

import itertools
import math
import time
from pathlib import Path

from tqdm.auto import tqdm

from .. import units
from ..config.paths import CONFIG_DIR
from ..config.schema import validated_file
from . import probes as P

STABILITY = CONFIG_DIR / "stability.yaml"


def load_settings(path: Path = STABILITY) -> dict:
    return validated_file(Path(path), "stability.schema.yaml")


def _jobs(cfg: dict, axes: set[str] | None):
    """(axis, label, callable) for every point of the map; axes limits which run."""
    sph = cfg["sphere"]
    a, nu, ibm = sph["a"], sph["nu"], sph["ibm"]
    out = []

    def add(where, label, fn, *args, **kw):
        if axes is None or where in axes:
            out.append((where, label, lambda: fn(*args, **kw)))

    f = cfg["fluid"]
    for col, tau in itertools.product(f["collisions"], f["taus"]):
        for U in f["taylor_green"]["speeds"]:
            tg = f["taylor_green"]
            add("tau", f"taylor_green {col} tau {tau} U {U}", P.taylor_green, tau, col, U, tg["n"], tg["decay"], tg["max_steps"])
        c = f["couette"]
        add("tau", f"couette {col} tau {tau}", P.couette, tau, col, c["speed"], c["nz"], c["viscous_times"], c["max_steps"])
        p = f["poiseuille"]
        add("tau", f"poiseuille {col} tau {tau}", P.poiseuille, tau, col, p["speed"], p["nz"], p["viscous_times"], p["max_steps"])
    st = cfg["sphere_tau"]
    for tau in st["taus"]:
        add("tau", f"spheres at contact tau {tau}", P.forcing_contact, ibm["iterations"], ibm["scaling"], ibm["fraction"],
            a, units.nu_from_tau(tau), st["wall_speed"], st["steps"], ibm, calibrated_nu=nu, axis="tau")
    d = cfg["ibm_drag"]
    for nu_ in d["nus"]:
        add("tau", f"ibm drag nu {nu_}", P.ibm_drag, nu_, d["a"], d["box"], d["calibrated_nu"], ibm, d["re_p"], d["relax_times"])
    m = cfg["mach"]
    for U in m["speeds"]:
        c = m["couette"]
        add("mach", f"couette U {U}", P.couette, m["tau"], "trt", U, c["nz"], c["viscous_times"], c["max_steps"], axis="mach")
    f32 = cfg["float32"]
    for U in f32["couette"]["speeds"]:
        add("float32", f"couette U {U}", P.float_drift, U, f32["couette"]["steps"], f32["couette"]["nz"], f32["tau"])
    add("float32", "settling", P.float_settling, f32["settling"]["steps"], a, cfg["density_ratio"]["settling"]["box"], nu,
        f32["settling"]["re_p"], ibm)
    dr = cfg["density_ratio"]
    for ratio, virtual, internal in itertools.product(dr["ratios"], (True, False), (True, False)):
        s, r = dr["settling"], dr["rotation"]
        if ratio > 1.0:  # no net weight at 1: nothing settles
            add("density_ratio", f"settling {ratio} virtual {virtual} internal {internal}", P.settling, ratio, virtual,
                internal, a, s["box"], nu, s["re_p"], s["steps"], ibm)
        add("density_ratio", f"rotation {ratio} virtual {virtual} internal {internal}", P.rotation, ratio, virtual,
            internal, a, r["box"], nu, r["wall_speed"], r["steps"], ibm)
    sp = cfg["sphere_speed"]
    for U in sp["speeds"]:
        add("sphere_speed", f"prescribed {U}", P.sphere_speed, U, a, sp["box"], nu, sp["steps"], ibm)
    for U in sp["collision_speeds"]:
        add("sphere_speed", f"collisions {U}", P.collision_speed, U, sp["collision_spheres"], sp["collision_steps"], 1)
    lub = cfg["lubrication"]
    for eps in lub["eps"]:
        add("lubrication", f"approach eps {eps}", P.lubrication_approach, eps, 0.2, a, nu, lub["density_ratio"], 1e-3)
    for delta in lub["delta"]:
        add("lubrication", f"approach delta {delta}", P.lubrication_approach, 2e-4, delta, a, nu, lub["density_ratio"], 1e-3)
    for U in lub["speeds"]:
        add("lubrication", f"approach speed {U}", P.lubrication_approach, 2e-4, 0.2, a, nu, lub["density_ratio"], U)
    w = lub["wall_approach"]
    for radius in w["radii"]:
        add("lubrication", f"wall approach a {radius}", P.wall_approach, radius, [g * radius for g in w["gaps"]],
            w["speed"], nu, w["lateral"], w["height"], ibm)
    col = cfg["collisions"]
    for e, mu, ve in itertools.product(col["restitution"], col["friction"], col["v_elastic"]):
        add("collisions", f"pour e {e} mu {mu} v_elastic {ve}", P.pour, e, mu, ve, col["bed"], col["max_per_step"])
    fc = cfg["forcing"]
    for v in fc["variants"]:
        add("forcing", f"contact {v}", P.forcing_contact, v["iterations"], v["scaling"], v["fraction"], a, nu,
            fc["wall_speed"], fc["steps"], ibm)
    return out


def run_map(cfg: dict | None = None, axes=None, progress: bool = True) -> list[dict]:
    """Every point of the map (or of the named axes) as rows with the same columns."""
    cfg = load_settings() if cfg is None else cfg
    jobs = _jobs(cfg, None if not axes else set(axes))
    rows = []
    for axis, label, fn in tqdm(jobs, desc="stability map", unit="probe", disable=not progress):
        t = time.perf_counter()
        try:
            got = fn()
        except (ArithmeticError, RuntimeError, ValueError) as exc:
            # a probe whose update itself breaks down (a zero effective mass, a budget) is a
            # failed point of the map, not a failed map
            got = {"axis": axis, "stable": False, "failed_at_step": 0, "cause": f"{type(exc).__name__}: {exc}",
                   "measure": "", "error": math.nan}
        for r in got if isinstance(got, list) else [got]:
            r["label"] = label
            r["wall_s"] = time.perf_counter() - t
            rows.append(r)
    return uniform_columns(rows)


def uniform_columns(rows: list[dict]) -> list[dict]:
    """Every row with every column (missing: empty), in first-seen order, so that one CSV holds all."""
    cols: list[str] = []
    for r in rows:
        cols += [k for k in r if k not in cols]
    return [{k: r.get(k, "") for k in cols} for r in rows]


def format_rows(rows: list[dict]) -> str:
    """One line per point: axis, label, stable or where it failed, the error."""
    lines = []
    for r in rows:
        err = r["error"]
        e = "" if err == "" or (isinstance(err, float) and math.isnan(err)) else f"{float(err):.3g}"
        state = "stable" if r["stable"] else f"UNSTABLE at step {r['failed_at_step']}: {r['cause']}"
        lines.append(f"{r['axis']:<14} {r['label']:<52} {state:<12} {e:>10}  {r['measure']}")
    return "\n".join(lines)
