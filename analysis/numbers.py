"""Per-case numbers (from a case dataset) and the table of our numbers beside the paper's.

The paper's published values are in config/paper_numbers.yaml (the project's own transcription,
each with the place it comes from). `case_numbers` reads one dataset; `numbers_table` joins the
per-case numbers with the paper's into rows (quantity, case, paper, ours, relative difference,
source)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from solver.config.catalogue import load_cases, shields_sweeps
from solver.config.paths import CASES, CONFIG_DIR
from solver.config.schema import validated_file
from solver.contract import measures
from solver.contract.files import write_csv

from . import bedrun, onset, settings

PAPER = CONFIG_DIR / "paper_numbers.yaml"


def case_numbers(ds: xr.Dataset) -> dict:
    s = bedrun.shear_numbers(ds)
    g0 = s["gamma0"]
    k = bedrun.kinetic_energy(ds, g0)
    b = bedrun.bed_height_roughness(ds)
    p = bedrun.scene(ds)["particles"]
    a, nu = float(ds.attrs["a"]), float(ds.attrs["nu"])
    Us = bedrun.stokes_velocity(float(np.linalg.norm(p["gravity"])), p["density_ratio"], a, nu)
    win = bedrun.window(ds).values
    mob = ds.fixed.values == 0
    ux = ds.velocity.values[win][:, mob, 0]
    Fs = bedrun.force_star(ds)
    Fraw = bedrun.force_star(ds, raw=True)
    st = measures.stationarity(ds)
    flux, flux_err = bedrun.solids_flow_rate(ds, g0), st["flux_stderr"]  # onset.flux_with_error's pair
    steps = int(ds.attrs["steps_done"])
    start = float(ds.attrs.get("average_from", 0))
    return {
        "case": ds.attrs.get("case", ""), "profile": ds.attrs.get("profile", ""),
        "theta_target": ds.attrs.get("theta_target"), "Re_target": ds.attrs.get("Re_target"),
        "density_ratio": float(p["density_ratio"]),
        # the run and its averaging window in both time scales (1/gamma0 and a^2/nu)
        "run_gamma0_t": steps * g0, "run_viscous_t": steps * nu / a**2,
        "average_from_gamma0_t": start * g0, "average_from_viscous_t": start * nu / a**2,
        # the development criterion (ours; solver/contract/measures.py::development): the run's,
        # or for a run made before it, the same function on what the run stored
        "developed": st["developed"], "not_developed_because": st["because"],
        **{k: st[k] for k in ("profile_residual", *measures.STATIONARITY)},
        "solids_flow_rate_stderr": flux_err,
        "gamma0": s["gamma0"], "Re": s["Re"], "theta": s["theta"], "k_star_mean": k["mean"], "k_star_std": k["std"], "n_p": k["n_p"],
        "total_k_star_mean": k["total_mean"], "total_k_star_rms": float(k["n_p"] * k["std"]),
        "bed_height": b["bed_height"], "z_rms": b["z_rms"],
        "solids_flow_rate": flux,
        "moving_fraction_top": bedrun.moving_fraction(ds),
        "mean_ux_over_Us": bedrun.velocity_pdf(ux, Us, 0.02)[2],
        "mean_ux_over_Us_half_cutoff": bedrun.velocity_pdf(ux, Us, 0.01)[2],
        # ours: the two-sided reading of the cut, |u_x| >= U_co (the book sets it beside the paper's)
        "mean_ux_over_Us_two_sided": bedrun.velocity_pdf(ux, Us, 0.02, two_sided=True)[2],
        "P_Fx_gt_1": bedrun.exceedance(Fs[:, 0]), "P_Fz_gt_1": bedrun.exceedance(Fs[:, 2]),
        # the same from the force as the forcing recorded it, with the reaction of the spheres' own
        # kicks in it (ours: what the paper's definition takes out; equal for older datasets)
        "P_Fx_gt_1_raw": bedrun.exceedance(Fraw[:, 0]), "P_Fz_gt_1_raw": bedrun.exceedance(Fraw[:, 2]),
        "wall_time_s": float(ds.wall_time), "steps": int(ds.attrs["steps_done"]), "mlups": float(ds.mlups),
    }


def _row(quantity, case, paper, ours, source, developed="", note="", check="relative", stderr=None, needs=None):
    """One row of the table. check says how the regeneration tests judge it: `relative` (|ours -
    paper| / paper within the tolerance), `below` / `at_least` (the paper's statement is a bound:
    ours below it, or at least it, within the tolerance as an absolute slack). stderr: the
    standard error of ours (of the window mean: solver/contract/stationarity.py), where known.
    needs: the catalogue's cases the number is made from (default: the row's case), so that a
    check can tell a number missing from a run that holds them from one whose runs were not made."""
    rel = (ours - paper) / paper if (paper not in (None, 0) and ours is not None and math.isfinite(ours)
                                     and check == "relative") else float("nan")
    return {"quantity": quantity, "case": case, "paper": paper, "ours": ours, "relative_difference": rel,
            "source": source, "developed": developed, "note": note, "check": check,
            "ours_stderr": float("nan") if stderr is None else stderr, "needs": " ".join(needs or [case])}


def _scaled(value, stderr, of):
    """The standard error of `value`, a quantity proportional to `of` whose standard error is
    `stderr` (Re and theta are gamma0 times constants); None where any is unknown."""
    if value is None or stderr is None or not of:
        return None
    return abs(value) * stderr / abs(of)


def _developed(per_case: dict, names) -> str:
    """'yes' when every named run recorded a developed flow and stationary bed, else which not
    (and why, for a single run); '' when none of them is in the run."""
    runs = [n for n in names if n in per_case]
    if not runs:
        return ""
    bad = [n for n in runs if not per_case[n].get("developed", False)]
    if not bad:
        return "yes"
    if len(runs) == 1:
        return "no: " + (per_case[bad[0]].get("not_developed_because") or "not recorded")
    return f"no: {len(bad)} of {len(runs)} runs ({', '.join(bad)})"


def sweeps(per_case: dict, cases_path: Path = CASES) -> dict:
    """The Shields sweeps of the run (config/cases.yaml `sweeps` that vary theta, Figs. 14 and
    15) by (Re, density ratio): {(Re, density ratio): [case, ...]}, their members that are in
    the run, in increasing theta, for each sweep with at least three of them run."""
    out = {}
    for key, sw in sorted(shields_sweeps(cases_path).items()):
        run = [n for n in sw.cases if n in per_case]
        if len(run) >= 3:
            out[key] = run
    return out


def onset_intervals(per_case: dict, cases_path: Path = CASES) -> dict:
    """The critical-Shields interval of every sweep (analysis/onset.py), by (Re, density ratio);
    a sweep some of whose runs are not in the run is reported with them as `missing` and no
    interval (an onset read off part of a sweep would be an artefact of what ran). `behind`: the
    runs whose development the interval depends on."""
    cfg = settings.load()["onset"]
    declared = shields_sweeps(cases_path)
    out = {}
    for key, names in sweeps(per_case, cases_path).items():
        missing = sorted(set(declared[key].cases) - set(per_case))
        if missing:
            out[key] = {"low": None, "high": None, "missing": missing, "cases": names, "n": len(names), "behind": names}
            continue
        # the sweep's grid of target theta: "between the second and third data point" (Sec. IV C)
        # names grid points; the measured theta of each run is within a few % of its target
        point = lambda n: (per_case[n].get("theta_target", per_case[n].get("theta")),  # noqa: E731
                           per_case[n]["solids_flow_rate"], per_case[n].get("solids_flow_rate_stderr", math.nan))
        undeveloped = [n for n in names if not per_case[n].get("developed", False)]
        # the onset from stationary windows only (a spin-up's creep flux passes any threshold): the
        # interval between the developed runs, wider where runs between them are not developed
        used = [n for n in names if n not in undeveloped]
        pts = [point(n) for n in used]
        found = onset.critical_interval(pts, cfg["flux_threshold"], cfg["sigmas"])
        extra = {"cases": used, "jump": onset.largest_jump(pts),
                 "moving": [per_case[n].get("moving_fraction_top", math.nan) for n in used],
                 "sensitivity": {f: onset.critical_interval(pts, cfg["flux_threshold"] * f, cfg["sigmas"])
                                 for f in (1 / 3, 3.0)}}
        if undeveloped:
            every = onset.critical_interval([point(n) for n in names], cfg["flux_threshold"], cfg["sigmas"])
            extra.update(undeveloped=undeveloped, all_cases=names, first_look=(every["low"], every["high"]))
        # the runs a row's developed flag speaks for: those read, or the whole sweep when none gave an interval
        extra["behind"] = used if found["low"] is not None or found["high"] is not None else names
        out[key] = {**found, **extra}
    return out


def with_aliases(per_case: dict, cases_path: Path = CASES) -> dict:
    """The per-case numbers under every catalogue name too: a case `same_as` another is that run
    (S_Re0p12_rr4_th0p1 is case A's run, under A's dataset), so a sweep finds it by its own name."""
    out = dict(per_case)
    for name, c in load_cases(cases_path).items():
        target = c.get("same_as")
        if target in per_case and name not in out:
            out[name] = per_case[target]
    return out


def numbers_table(per_case: dict, paper_path: Path = PAPER, cases_path: Path = CASES) -> list[dict]:
    """Rows for every published number we can regenerate from the per-case numbers, each with
    whether the runs behind it were developed (ours) and a note."""
    per_case = with_aliases(per_case, cases_path)
    P = validated_file(Path(paper_path), "paper_numbers.schema.yaml")
    rows = []
    get = lambda c, k: per_case.get(c, {}).get(k)  # noqa: E731
    dev = lambda *names: _developed(per_case, names)  # noqa: E731
    for c, v in P["cases"].items():
        for q in ("Re", "theta"):
            if q in v:
                rows.append(_row(q, c, v[q], get(c, q), "Sec. IV A-B text (cases)", dev(c),
                                 stderr=_scaled(get(c, q), get(c, "gamma0_stderr"), get(c, "gamma0"))))
    for c, v in P["figure6_kinetic_energy"].items():
        if isinstance(v, dict):
            rows.append(_row("k_star_mean", c, v["mean"], get(c, "k_star_mean"), "Fig. 6 caption", dev(c),
                             stderr=get(c, "k_star_stderr")))
            rows.append(_row("k_star_std", c, v["std"], get(c, "k_star_std"), "Fig. 6 caption", dev(c)))
    for c, v in P["figure7_total_kinetic_energy"].items():
        rows.append(_row("total_k_star_mean", c, v["mean"], get(c, "total_k_star_mean"), "Fig. 7 caption", dev(c),
                         stderr=_scaled(get(c, "total_k_star_mean"), get(c, "k_star_stderr"), get(c, "k_star_mean"))))
        rows.append(_row("total_k_star_rms", c, v["rms"], get(c, "total_k_star_rms"), "Fig. 7 caption", dev(c)))
    for c, v in P["figure8_solids_flow_rate_per_width_gamma0_a2"].items():
        err = get(c, "solids_flow_rate_stderr")
        rows.append(_row("solids_flow_rate", c, v, get(c, "solids_flow_rate"), "Sec. IV B text (Fig. 8)", dev(c),
                         f"standard error {err:.2g} (ours)" if err is not None and math.isfinite(err) else "",
                         stderr=err))
    for c, v in P["bed_roughness_zrms_over_a"].items():
        rows.append(_row("z_rms", c, v, get(c, "z_rms"), "Sec. IV B text", dev(c)))
    f12 = P["figure12_velocity_pdf"]
    c15 = "S_Re0p12_rr4_th0p15"
    rows.append(_row("mean_ux_over_Us", c15, f12["mean_ux_over_Us_theta_0p15"]["simulation"], get(c15, "mean_ux_over_Us"),
                     "Sec. IV C text (Fig. 12)", dev(c15)))
    drop = None
    if get(c15, "mean_ux_over_Us") and get(c15, "mean_ux_over_Us_half_cutoff") is not None:
        drop = 1 - get(c15, "mean_ux_over_Us_half_cutoff") / get(c15, "mean_ux_over_Us")
    rows.append(_row("halving_cutoff_lowers_mean_by", c15, f12["halving_cutoff_lowers_mean_by"], drop,
                     "Sec. IV C text (Fig. 12)", dev(c15)))
    sw = P["shields_sweeps"]
    a, b = "S_Re0p37_rr4_th0p8", "S_Re0p04_rr4_th0p8"
    ratio = get(a, "solids_flow_rate") / get(b, "solids_flow_rate") if get(a, "solids_flow_rate") and get(b, "solids_flow_rate") else None
    rows.append(_row("flux_ratio_theta_0p8_Re_0p37_over_Re_0p04", "sweep", sw["flux_ratio_theta_0p8_Re_0p37_over_Re_0p04"],
                     ratio, "Sec. IV C text (Fig. 14)", dev(a, b), needs=[a, b]))
    rows += onset_rows(per_case, sw["critical_interval"], cases_path)
    rows += exceedance_rows(per_case, P["forces"], cases_path)
    return rows


def onset_rows(per_case: dict, paper_interval, cases_path: Path = CASES) -> list[dict]:
    """The critical-Shields interval of every sweep beside the paper's 0.10 < theta_c < 0.15,
    which it finds "irrespective of the Reynolds number and the density ratio" (Sec. IV C);
    a sweep that is not in the run gives a row with no value, so that the table's rows do not
    depend on what ran."""
    cfg = settings.load()["onset"]
    found = onset_intervals(per_case, cases_path)
    declared = shields_sweeps(cases_path)
    keys = sorted(set(found) | {(0.12, 4.0)})
    rows = []
    for key in keys:
        r = found.get(key, {})
        label = f"sweep Re {key[0]:g}, density ratio {key[1]:g}"
        note = ""
        if r.get("missing"):
            note = f"incomplete sweep ({r['n']} runs): not run {', '.join(r['missing'])}"
        elif r.get("undeveloped"):
            u, n_all = r["undeveloped"], len(r["all_cases"])
            left = (f"{len(u)} of {n_all} runs not developed, left out: {', '.join(u[:4])}{', ...' if len(u) > 4 else ''}; "
                    f"from all {n_all} (ours, not stationary): ({_g(r['first_look'][0])}, {_g(r['first_look'][1])})")
            if r["n"] < 2:
                note = f"no onset: fewer than two developed runs; {left}"
            else:
                note = (f"from the {r['n']} developed runs, threshold {cfg['flux_threshold']:g} (ours); {left}; "
                        + _sensitivity(r))
        elif r and r["low"] is None and r["high"] is not None:
            note = (f"mobile from the sweep's first run on (theta {_g(r['high'])}): the onset lies below the sweep; "
                    f"threshold {cfg['flux_threshold']:g} (ours); {r['n']} runs")
        elif r:
            sure = f"surely immobile up to {_g(r['low_sure'])}, surely mobile from {_g(r['high_sure'])}"
            note = (f"threshold {cfg['flux_threshold']:g} (ours), noise floor {r['noise_floor']:.2g}"
                    f"{'' if r['resolved'] else ' (above the threshold: unresolved)'}; {sure}; {r['n']} runs; "
                    + _sensitivity(r))
        src = ("abstract, Sec. IV C (Fig. 14)" if declared[key].figure == 14
               else "Sec. IV C (Fig. 15: no clear trend with Re)")
        d = _developed(per_case, r.get("behind", []))
        needs = sorted(set(r.get("all_cases", r.get("cases", []))) | set(r.get("missing", []))) or list(declared[key].cases)
        rows.append(_row("critical_theta_low", label, paper_interval[0], r.get("low"), src, d, note, needs=needs))
        rows.append(_row("critical_theta_high", label, paper_interval[1], r.get("high"), src, d, note, needs=needs))
    return rows


def _sensitivity(r: dict) -> str:
    """The onset's sensitivity, in words: the interval at a third and at three times the
    threshold, the largest rise of log flux between neighbouring runs, and the fraction of the
    top spheres that moved more than 2a in each run (transport, not creep; all ours)."""
    iv = lambda d: f"({_g(d['low'])}, {_g(d['high'])})"  # noqa: E731
    sens = r.get("sensitivity", {})
    parts = [f"threshold /3: {iv(sens[1 / 3])}, x3: {iv(sens[3.0])}"] if sens else []
    if r.get("jump"):
        parts.append(f"largest flux rise x{r['jump'][2]:.3g} between theta {_g(r['jump'][0])} and {_g(r['jump'][1])}")
    if r.get("moving"):
        parts.append("top spheres moving > 2a: " + ", ".join("—" if not math.isfinite(m) else f"{m:.0%}" for m in r["moving"]))
    return "; ".join(parts)


def exceedance_rows(per_case: dict, forces: dict, cases_path: Path = CASES) -> list[dict]:
    """P(F_z* > 1) against the paper's statements: "the chance of F_hz* > 1 is practically zero
    for theta <= 0.1 and gets significant for theta >= 0.15. The horizontal force probability
    gets non-zero for theta >= 0.1" (Sec. IV D, Fig. 18). Read on the Re 0.12, density ratio 4
    sweep (Fig. 18's runs): the largest P(F_z* > 1) at theta <= 0.1 (paper: practically zero, below
    config/analysis.yaml's practically_zero), the smallest at theta >= 0.15 and the smallest
    P(F_x* > 1) at theta >= 0.1 (paper: significant / non-zero, at or above it). The paper column
    holds the bound; the note says whether ours keeps to the statement."""
    eps = settings.load()["exceedance"]["practically_zero"]
    sweep = list(shields_sweeps(cases_path)[(0.12, 4.0)].cases)
    names = [n for n in sweep if n in per_case and per_case[n].get("theta_target") is not None]
    th = lambda n: per_case[n]["theta_target"]  # noqa: E731
    def pick(cond, key, agg):
        vals = [per_case[n][key] for n in names if cond(th(n)) and math.isfinite(per_case[n].get(key, math.nan))]
        return agg(vals) if vals else None
    specs = [("P_Fz_gt_1_max_theta_le_0p1", lambda t: t <= 0.1 + 1e-9, "P_Fz_gt_1", max, "below", forces["P_Fz_star_gt_1"]),
             ("P_Fz_gt_1_min_theta_ge_0p15", lambda t: t >= 0.15 - 1e-9, "P_Fz_gt_1", min, "at or above", forces["P_Fz_star_gt_1"]),
             ("P_Fx_gt_1_min_theta_ge_0p1", lambda t: t >= 0.1 - 1e-9, "P_Fx_gt_1", min, "at or above", forces["P_Fx_star_gt_1"])]
    rows = []
    for q, cond, key, agg, side, statement in specs:
        v = pick(cond, key, agg)
        keeps = "" if v is None else ("keeps to it" if (v < eps if side == "below" else v >= eps) else "does NOT keep to it")
        rows.append(_row(q, "sweep Re 0.12, density ratio 4", eps, v, "Sec. IV D text (Fig. 18)",
                         _developed(per_case, [n for n in names if cond(th(n))]),
                         f"paper: \"{statement}\"; read as {side} {eps:g} (ours); ours {keeps}".strip(),
                         check="below" if side == "below" else "at_least", needs=sweep))
    return rows


def _g(v) -> str:
    return "—" if v is None else f"{v:.3g}"


def cost_table(per_case: dict) -> list[dict]:
    """What each run cost on the machine that made it: steps, wall time of its time loop, time
    per step and MLUPS (lattice-cell updates per second, sampling included), in run order of
    cost."""
    rows = []
    for name, d in per_case.items():
        steps, wall = d.get("steps"), d.get("wall_time_s")
        if not steps or wall is None:
            continue
        rows.append({"case": name, "profile": d.get("profile", ""), "Re_target": d.get("Re_target"),
                     "steps": steps, "wall_time_s": wall, "ms_per_step": 1e3 * wall / steps,
                     "mlups": d.get("mlups")})
    rows.sort(key=lambda r: -r["wall_time_s"])
    return rows


write_table = write_csv  # the project's one atomic writer (solver/contract/files.py)


def load_case_numbers(paths) -> dict:
    out = {}
    for p in paths:
        d = json.loads(Path(p).read_text())
        out[Path(p).stem] = d
    return out
