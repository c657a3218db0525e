"""The measured stability envelope and what the scene check does with it.

`derive` turns the rows of the stability map (solver/stability/map.py; stored in
book/measured/stability.csv) into limits, written to config/envelope.yaml; `refusals` and
`warnings` hold a scene against those limits (solver/scene.py calls both before any step). A
refusal is a point where the map saw the solver fail (non-finite, faster than the lattice, a
growing error mode); a warning is a point where it runs but the map measured an error above a
level of config/stability.yaml. Each message names the key, the scene's value, the limit and
the probe that measured it. `limits.envelope: warn` turns the refusals into warnings, for a
user who probes an edge on purpose.

Imports no compute (the scene check must answer in well under a second; tests/architecture).
"""
from __future__ import annotations

import csv
import functools
import math
from pathlib import Path

from . import units
from .config.paths import CONFIG_DIR, REPO
from .config.schema import validated_file

ENVELOPE = CONFIG_DIR / "envelope.yaml"
MAP_CSV = REPO / "book" / "measured" / "stability.csv"


# ----------------------------------------------------------------------------- rows
def _value(s: str):
    if s in ("True", "False"):
        return s == "True"
    try:
        return int(s)
    except ValueError:
        pass
    try:
        return float(s)
    except ValueError:
        return s


def read_rows(path: Path = MAP_CSV) -> list[dict]:
    """The map's rows as written (CSV), numbers and booleans parsed back."""
    with open(path, newline="") as fh:
        return [{k: _value(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def _ok(r: dict, level: float | None = None) -> bool:
    """Stable, and (with a level) its error finite and within it."""
    if not r["stable"]:
        return False
    if level is None:
        return True
    e = r["error"]
    return isinstance(e, (int, float)) and math.isfinite(e) and e <= level


def _largest_prefix(points: list[tuple[float, bool]], empty=0.0) -> float:
    """The largest x such that every point up to it (ascending) is good; `empty` if the first is not."""
    best = empty
    for x, good in sorted(points):
        if not good:
            break
        best = x
    return best


def _smallest_suffix(points: list[tuple[float, bool]], empty=math.inf) -> float:
    """The smallest x such that every point from it on (ascending) is good."""
    best = empty
    for x, good in sorted(points, reverse=True):
        if not good:
            break
        best = x
    return best


# ----------------------------------------------------------------------------- derive
def derive(rows: list[dict], levels: dict) -> dict:
    """The envelope (config/envelope.yaml) from the map's rows and the levels of config/stability.yaml."""
    by = lambda axis, **kw: [r for r in rows if r["axis"] == axis and all(r.get(k) == v for k, v in kw.items())]  # noqa: E731
    env: dict = {"levels": dict(levels)}

    # tau x speed: the Taylor-Green vortex at each tau (TRT, BGK)
    tau_speed = {}
    for col in sorted({r["collision"] for r in by("tau") if r.get("measure", "").startswith("Taylor")}):
        table = []
        tg = [r for r in by("tau", collision=col) if r["measure"].startswith("Taylor")]
        for tau in sorted({r["tau"] for r in tg}):
            pts = [r for r in tg if r["tau"] == tau]
            table.append({"tau": tau,
                          "stable_speed": _largest_prefix([(r["speed"], _ok(r)) for r in pts]),
                          "accurate_speed": _largest_prefix([(r["speed"], _ok(r, levels["taylor_green"])) for r in pts])})
        tau_speed[col] = table
    env["tau_speed"] = tau_speed
    contact = [r for r in by("tau") if r.get("probe") == "contact"]
    env["spheres_tau_min"] = _smallest_suffix([(r["tau"], _ok(r) and r["residual_growth"] <= levels["residual_growth"])
                                               for r in contact])
    pois = [r for r in by("tau", collision="bgk") if r["measure"].startswith("Poiseuille") and r["error"] != ""
            and not (isinstance(r["error"], float) and math.isnan(r["error"]))]
    env["bgk_wall_tau_max"] = _largest_prefix([(r["tau"], _ok(r, levels["poiseuille"])) for r in pois], empty=0.5)

    # wall speed: Couette at one tau
    mach = by("mach")
    env["couette_speed_max"] = _largest_prefix([(r["speed"], _ok(r, levels["taylor_green"])) for r in mach])
    env["couette_mass_drift_max"] = max((r["mass_drift"] for r in mach if r["stable"]), default=math.nan)

    # float32
    f32 = [r for r in by("float32") if r.get("probe") == "couette"]
    env["float32_speed_min"] = _smallest_suffix([(r["speed"], _ok(r, levels["float32"])) for r in f32])
    env["float32_error_max"] = max((r["error"] for r in by("float32") if r["stable"]), default=math.nan)

    # density ratio: the solver's update (virtual mass, internal fluid) in both probes
    def ratio_min(virtual, internal):
        pts = {}
        for r in by("density_ratio", virtual_mass=virtual, internal_fluid=internal):
            pts.setdefault(r["density_ratio"], []).append(_ok(r, levels["spheres"]))
        return _smallest_suffix([(k, all(v)) for k, v in pts.items()])

    env["density_ratio_min"] = ratio_min(True, True)
    env["density_ratio_min_explicit"] = ratio_min(False, True)
    env["density_ratio_min_no_internal_fluid"] = ratio_min(True, False)

    # sphere speed per step
    pre = [r for r in by("sphere_speed") if r.get("probe") == "prescribed"]
    env["sphere_speed_stable"] = _largest_prefix([(r["speed"], _ok(r)) for r in pre])
    env["sphere_speed_accurate"] = _largest_prefix([(r["speed"], _ok(r, levels["residual"])) for r in pre])
    col_rows = [r for r in by("sphere_speed") if r.get("probe") == "collisions"]
    env["collision_overlaps"] = int(sum(r["error"] for r in col_rows if r["stable"]))
    env["collision_speed_max"] = _largest_prefix([(r["speed"], _ok(r) and r["error"] == 0) for r in col_rows])

    # lubrication
    wall = [r for r in by("lubrication") if r.get("probe") == "wall_approach" and r["stable"] and r.get("gap") != ""]
    resolved = {}
    for a in sorted({r["a"] for r in wall}):
        pts = [(r["gap"], _ok(r, levels["resolved_force"])) for r in wall if r["a"] == a]
        resolved[a] = _smallest_suffix(pts)
    env["resolved_gap"] = max(resolved.values()) if resolved else math.nan  # lattice spacings, the worst radius
    env["resolved_gap_per_radius"] = {float(k): v for k, v in resolved.items()}
    app = [r for r in by("lubrication") if r.get("probe") == "approach"]
    env["lubrication_stable"] = all(r["stable"] for r in app)
    # the implicit update holds the pair apart only as far as the law does: a fast enough approach
    # crosses contact within one step, which the collisions must catch
    fast = [float(r["label"].split()[-1]) for r in app if r["label"].startswith("approach speed") and r["min_gap"] <= 0]
    env["lubrication_crossing_speed"] = min(fast) if fast else math.inf
    eps_rows = [r for r in app if r["delta"] == 0.2 and r["label"].startswith("approach eps")]
    env["eps_accurate_min"] = _smallest_suffix([(r["eps"], _ok(r, levels["lubrication"])) for r in eps_rows])
    env["lubrication_error_max"] = max((r["error"] for r in app if r["stable"]), default=math.nan)

    # collisions in a poured bed
    pour = [r for r in by("collisions") if r.get("restitution") != ""]  # a probe that broke down has no point
    share = levels["collision_share"]

    def calm(r):
        return (_ok(r, levels["energy_gain"]) and r["at_rest"] is True
                and r["most_collisions_per_step"] <= share * r["budget"])

    # per friction: sticking contacts (large mu) collapse at higher restitution than sliding ones
    # (e = 1 is left out: an elastic pour without friction never comes to rest, by design)
    bare = [r for r in pour if r["v_elastic"] == 0.0 and r["restitution"] < 1.0]
    env["restitution_min_without_v_elastic"] = [
        {"friction": mu, "restitution": _smallest_suffix(
            [(e, all(calm(r) for r in bare if r["restitution"] == e and r["friction"] == mu))
             for e in sorted({r["restitution"] for r in bare if r["friction"] == mu})])}
        for mu in sorted({r["friction"] for r in bare})]
    env["pour_energy_gain_max"] = max((r["error"] for r in pour if r["stable"]), default=math.nan)
    env["pour_failures"] = [f"e {r['restitution']:g}, mu {r['friction']:g}, v_elastic {r['v_elastic']:g}: {r['cause']}"
                            for r in pour if not r["stable"]]

    # forcing at contact
    fc = by("forcing")
    env["forcing_unstable"] = [{k: r[k] for k in ("iterations", "scaling", "fraction")} for r in fc if not r["stable"]]
    env["forcing_growing"] = [{k: r[k] for k in ("iterations", "scaling", "fraction")} for r in fc
                              if r["stable"] and r["residual_growth"] > levels["residual_growth"]]
    return _plain(env)


def _plain(x):
    """YAML-friendly: floats as floats (inf kept), tuples as lists."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, bool) or x is None or isinstance(x, str):
        return x
    if isinstance(x, int):
        return int(x)
    return float(x)


@functools.lru_cache(maxsize=4)
def _load(path: str) -> dict:
    return validated_file(Path(path), "envelope.schema.yaml")


def load(path: Path = ENVELOPE) -> dict:
    """The stored envelope (read once per process; callers do not change it)."""
    return _load(str(path))


# ----------------------------------------------------------------------------- the check
def _row_for_tau(table: list[dict], tau: float) -> dict | None:
    """The mapped row at the largest tau not above the scene's (the map's conservative side)."""
    below = [r for r in table if r["tau"] <= tau + 1e-12]
    return max(below, key=lambda r: r["tau"]) if below else None


def _same_forcing(v: dict, ibm: dict) -> bool:
    return (v["iterations"] == ibm["iterations"] and v["scaling"] == ibm["scaling"]
            and (ibm["scaling"] == "none" or abs(v["fraction"] - ibm["fraction"]) < 1e-12))


def assess(scene: dict, speed: float, source: str, env: dict | None = None) -> tuple[list[str], list[str]]:
    """(refusals, warnings) of a structurally valid scene whose largest expected speed is `speed`
    (from `source`, solver/scene.py)."""
    env = load() if env is None else env
    lv = env["levels"]
    refuse, warn = [], []
    fl = scene["fluid"]
    tau = units.tau_from_nu(fl["nu"])
    col = fl["collision"]
    table = env["tau_speed"].get(col, [])
    row = _row_for_tau(table, tau)
    where = f"(stability map: Taylor-Green vortex, {col})"
    if table and row is None:
        refuse.append(f"'fluid.nu' = {fl['nu']} gives tau = {tau:.6g}, below the smallest mapped tau "
                      f"{min(r['tau'] for r in table):g} for {col}; allowed: tau >= that {where}")
    elif row is not None:
        if speed > row["stable_speed"] + 1e-15:
            refuse.append(f"expected speed {speed:.3g} ({source}) at tau = {tau:.6g} ('fluid.nu' = {fl['nu']}) is above "
                          f"{row['stable_speed']:g}, the largest speed stable at tau = {row['tau']:g} {where}; "
                          f"raise fluid.nu or lower the speed")
        elif speed > row["accurate_speed"] + 1e-15:
            warn.append(f"expected speed {speed:.3g} ({source}) at tau = {tau:.6g} is above {row['accurate_speed']:g}, "
                        f"the largest speed with a decay-rate error within {lv['taylor_green']:g} at tau = {row['tau']:g} {where}")
    if col == "bgk" and scene["boundaries"]["z"] == "walls" and tau > env["bgk_wall_tau_max"]:
        warn.append(f"'fluid.collision' = bgk with walls at tau = {tau:.6g} > {env['bgk_wall_tau_max']:g}: halfway "
                    f"bounce-back slips by more than {lv['poiseuille']:g} of the centre speed (stability map: Poiseuille); "
                    "use trt (magic 3/16)")
    if fl["dtype"] == "float32" and 0 < speed < env["float32_speed_min"]:
        warn.append(f"'fluid.dtype' = float32 at speeds near {speed:.3g}: below {env['float32_speed_min']:g} float32 "
                    f"departs from float64 by more than {lv['float32']:g} (stability map: Couette over 1e5 steps)")
    p = scene.get("particles")
    if p:
        refuse_p, warn_p = _assess_particles(scene, p, tau, env)
        refuse += refuse_p
        warn += warn_p
    return refuse, warn


def _assess_particles(scene, p, tau, env):
    lv = env["levels"]
    refuse, warn = [], []
    if tau < env["spheres_tau_min"] - 1e-12:
        refuse.append(f"'fluid.nu' = {scene['fluid']['nu']} gives tau = {tau:.6g}; spheres need tau >= "
                      f"{env['spheres_tau_min']:g} (stability map: fixed spheres at contact in shear)")
    kinds = {s.get("kind", "free") for s in p.get("spheres") or []} | ({"free"} if p.get("bed") else set())
    if "free" in kinds and p["density_ratio"] < env["density_ratio_min"] - 1e-12:
        refuse.append(f"'particles.density_ratio' = {p['density_ratio']:g} with free spheres; allowed: >= "
                      f"{env['density_ratio_min']:g} (stability map: settling and spin in shear within "
                      f"{lv['spheres']:g} of their references, with the virtual-mass update)")
    a = p["radius"]
    for i, s in enumerate(p.get("spheres") or []):
        if s.get("kind") != "prescribed":
            continue
        v = math.sqrt(sum(c * c for c in s["velocity"])) + a * math.sqrt(sum(c * c for c in s["angular_velocity"]))
        key = f"'particles.spheres[{i}].velocity'"
        if v > env["sphere_speed_stable"]:
            refuse.append(f"{key}: surface speed {v:.3g} per step is above {env['sphere_speed_stable']:g}, the largest "
                          "stable in the stability map (prescribed sphere)")
        elif v > env["sphere_speed_accurate"]:
            warn.append(f"{key}: surface speed {v:.3g} per step is above {env['sphere_speed_accurate']:g}: the no-slip "
                        f"residual exceeds {lv['residual']:g} of it (stability map: prescribed sphere)")
    ibm = p["ibm"]
    for v in env["forcing_unstable"]:
        if _same_forcing(v, ibm):
            refuse.append(f"'particles.ibm' = {v}: unstable at contact in the stability map")
    for v in env["forcing_growing"]:
        if _same_forcing(v, ibm):
            warn.append(f"'particles.ibm' = {v}: the no-slip residual at contact grows (stability map)")
    lub = p["lubrication"]
    if lub["enabled"]:
        gap = lub["delta"] * a
        if gap < env["resolved_gap"]:
            warn.append(f"'particles.lubrication.delta' = {lub['delta']:g} is {gap:.3g} lattice spacings at a = {a:g}, "
                        f"below {env['resolved_gap']:.3g}, the gap down to which the lattice resolves the approach force "
                        f"within {lv['resolved_force']:g} (stability map: sphere approaching a wall, against Brenner): "
                        "gaps in between are under-resolved")
        if not p["collisions"]["enabled"] and math.isfinite(env["lubrication_crossing_speed"]):
            warn.append("'particles.lubrication.enabled' without 'particles.collisions.enabled': a pair approaching "
                        f"at {env['lubrication_crossing_speed']:g} per step crossed contact within one step in the "
                        "stability map (the saturated law cannot stop it); only collisions keep spheres apart")
        if lub["eps"] < env["eps_accurate_min"]:
            warn.append(f"'particles.lubrication.eps' = {lub['eps']:g} is below {env['eps_accurate_min']:g}: the implicit "
                        f"update misses the law's approach time by more than {lv['lubrication']:g} (stability map)")
    col = p["collisions"]
    if col["enabled"] and "free" in kinds and col["v_elastic"] == 0:
        # the mapped friction at or above the scene's: sticking is what makes a bed collapse
        edge = [r for r in env["restitution_min_without_v_elastic"] if r["friction"] >= col["friction"]]
        e_min = edge[0]["restitution"] if edge else math.inf
        if col["restitution"] < e_min:
            warn.append(f"'particles.collisions.restitution' = {col['restitution']:g} with friction "
                        f"{col['friction']:g} and v_elastic = 0: below {e_min:g} (mapped at friction "
                        f"{edge[0]['friction'] if edge else 'none':g}) a poured bed needed more than "
                        f"{lv['collision_share']:g} of the collision budget in a step or did not come to rest "
                        "(inelastic collapse; stability map); set particles.collisions.v_elastic")
    return refuse, warn
