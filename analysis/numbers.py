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
import yaml

from solver.contract.files import write_csv

from . import bedrun

PAPER = Path(__file__).resolve().parent.parent / "config" / "paper_numbers.yaml"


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
    return {
        "case": ds.attrs.get("case", ""), "profile": ds.attrs.get("profile", ""),
        "theta_target": ds.attrs.get("theta_target"), "Re_target": ds.attrs.get("Re_target"),
        "gamma0": s["gamma0"], "Re": s["Re"], "theta": s["theta"], "k_star_mean": k["mean"], "k_star_std": k["std"], "n_p": k["n_p"],
        "total_k_star_mean": k["total_mean"], "total_k_star_rms": float(k["n_p"] * k["std"]),
        "bed_height": b["bed_height"], "z_rms": b["z_rms"],
        "solids_flow_rate": bedrun.solids_flow_rate(ds, g0),
        "mean_ux_over_Us": bedrun.velocity_pdf(ux, Us, 0.02)[2],
        "mean_ux_over_Us_half_cutoff": bedrun.velocity_pdf(ux, Us, 0.01)[2],
        # ours: the two-sided reading of the cut, |u_x| >= U_co (the book sets it beside the paper's)
        "mean_ux_over_Us_two_sided": bedrun.velocity_pdf(ux, Us, 0.02, two_sided=True)[2],
        "P_Fx_gt_1": bedrun.exceedance(Fs[:, 0]), "P_Fz_gt_1": bedrun.exceedance(Fs[:, 2]),
        "wall_time_s": float(ds.wall_time), "steps": int(ds.attrs["steps_done"]), "mlups": float(ds.mlups),
    }


def _row(quantity, case, paper, ours, source):
    rel = (ours - paper) / paper if (paper not in (None, 0) and ours is not None and math.isfinite(ours)) else float("nan")
    return {"quantity": quantity, "case": case, "paper": paper, "ours": ours, "relative_difference": rel,
            "source": source}


def numbers_table(per_case: dict, paper_path: Path = PAPER) -> list[dict]:
    """Rows for every published number we can regenerate from the per-case numbers."""
    P = yaml.safe_load(Path(paper_path).read_text())
    rows = []
    get = lambda c, k: per_case.get(c, {}).get(k)  # noqa: E731
    for c, v in P["cases"].items():
        for q in ("Re", "theta"):
            if q in v:
                rows.append(_row(q, c, v[q], get(c, q), "Sec. IV A-B text (cases)"))
    for c, v in P["figure6_kinetic_energy"].items():
        if isinstance(v, dict):
            rows.append(_row("k_star_mean", c, v["mean"], get(c, "k_star_mean"), "Fig. 6 caption"))
            rows.append(_row("k_star_std", c, v["std"], get(c, "k_star_std"), "Fig. 6 caption"))
    for c, v in P["figure7_total_kinetic_energy"].items():
        rows.append(_row("total_k_star_mean", c, v["mean"], get(c, "total_k_star_mean"), "Fig. 7 caption"))
        rows.append(_row("total_k_star_rms", c, v["rms"], get(c, "total_k_star_rms"), "Fig. 7 caption"))
    for c, v in P["figure8_solids_flow_rate_per_width_gamma0_a2"].items():
        rows.append(_row("solids_flow_rate", c, v, get(c, "solids_flow_rate"), "Sec. IV B text (Fig. 8)"))
    for c, v in P["bed_roughness_zrms_over_a"].items():
        rows.append(_row("z_rms", c, v, get(c, "z_rms"), "Sec. IV B text"))
    f12 = P["figure12_velocity_pdf"]
    c15 = "S_Re0p12_rr4_th0p15"
    rows.append(_row("mean_ux_over_Us", c15, f12["mean_ux_over_Us_theta_0p15"]["simulation"], get(c15, "mean_ux_over_Us"),
                     "Sec. IV C text (Fig. 12)"))
    drop = None
    if get(c15, "mean_ux_over_Us") and get(c15, "mean_ux_over_Us_half_cutoff") is not None:
        drop = 1 - get(c15, "mean_ux_over_Us_half_cutoff") / get(c15, "mean_ux_over_Us")
    rows.append(_row("halving_cutoff_lowers_mean_by", c15, f12["halving_cutoff_lowers_mean_by"], drop,
                     "Sec. IV C text (Fig. 12)"))
    sw = P["shields_sweeps"]
    a, b = "S_Re0p37_rr4_th0p8", "S_Re0p04_rr4_th0p8"
    ratio = get(a, "solids_flow_rate") / get(b, "solids_flow_rate") if get(a, "solids_flow_rate") and get(b, "solids_flow_rate") else None
    rows.append(_row("flux_ratio_theta_0p8_Re_0p37_over_Re_0p04", "sweep", sw["flux_ratio_theta_0p8_Re_0p37_over_Re_0p04"],
                     ratio, "Sec. IV C text (Fig. 14)"))
    lo, hi = critical_interval(per_case)
    rows.append(_row("critical_theta_low", "sweep Re 0.12", sw["critical_interval"][0], lo, "abstract, Sec. IV C (Fig. 14)"))
    rows.append(_row("critical_theta_high", "sweep Re 0.12", sw["critical_interval"][1], hi, "abstract, Sec. IV C (Fig. 14)"))
    return rows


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


def critical_interval(per_case: dict, factor: float = 10.0):
    """The Shields interval of the Re 0.12, density ratio 4 sweep across which the solids flow
    rate rises most steeply (the largest ratio between neighbouring theta), as Fig. 14 shows the
    transition; None where the sweep is incomplete."""
    names = [n for n in per_case if n.startswith("S_Re0p12_rr4_")]
    pts = sorted((per_case[n]["theta"], per_case[n]["solids_flow_rate"]) for n in names
                 if math.isfinite(per_case[n]["solids_flow_rate"]))
    if len(pts) < 3:
        return None, None
    ratios = [(max(q[1], 1e-12) / max(p[1], 1e-12), p[0], q[0]) for p, q in zip(pts, pts[1:])]
    r, lo, hi = max(ratios)
    return lo, hi


write_table = write_csv  # the project's one atomic writer (solver/contract/files.py)


def load_case_numbers(paths) -> dict:
    out = {}
    for p in paths:
        d = json.loads(Path(p).read_text())
        out[Path(p).stem] = d
    return out
