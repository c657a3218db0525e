"""Speed against accuracy on the paper's own observables: one case (config/trade.yaml) at each
rung and variant, its Re, theta, <k_p*>, bed height and solids flux beside the paper's values,
and what the run cost. Reads the datasets only (each knows its scene, steps and wall time)."""
from __future__ import annotations

import math
from pathlib import Path

import xarray as xr

from solver.config.schema import validated_file
from solver.contract.measures import scene_of

from .numbers import PAPER, case_numbers

OBSERVABLES = ("Re", "theta", "k_star_mean", "bed_height", "solids_flow_rate")


def paper_values(case: str, paper_path: Path = PAPER) -> dict:
    """The paper's numbers of the case for the observables it publishes (None where it does not:
    the bed height is drawn in Fig. 5, not stated)."""
    P = validated_file(Path(paper_path), "paper_numbers.schema.yaml")
    c = P["cases"].get(case, {})
    return {"Re": c.get("Re"), "theta": c.get("theta"),
            "k_star_mean": (P["figure6_kinetic_energy"].get(case) or {}).get("mean"),
            "bed_height": None,
            "solids_flow_rate": P["figure8_solids_flow_rate_per_width_gamma0_a2"].get(case)}


def trade_row(variant: str, ds: xr.Dataset, paper: dict) -> dict:
    n = case_numbers(ds)
    sc = scene_of(ds)
    ibm = sc["particles"]["ibm"]
    row = {"case": ds.attrs.get("case", ""), "variant": variant, "profile": n["profile"], "a": float(ds.attrs["a"]),
           "dtype": ds.attrs["dtype"], "forcing": f"{ibm['iterations']} pass(es), {ibm['scaling']}", "steps": n["steps"],
           "run_gamma0_t": n["run_gamma0_t"], "run_viscous_t": n["run_viscous_t"],
           "wall_time_s": n["wall_time_s"], "developed": n["developed"]}
    for q in OBSERVABLES:
        ours, ref = n[q], paper.get(q)
        row[q] = ours
        row[f"{q}_vs_paper"] = (ours - ref) / ref if ref and math.isfinite(ours) else float("nan")
    return row


def trade_table(datasets: list[tuple[str, xr.Dataset]], paper_path: Path = PAPER) -> list[dict]:
    """[(variant, dataset)] -> rows, each against the paper's values of its own case (the
    dataset's `case`); by case in the order given, cheapest first within a case."""
    order = list(dict.fromkeys(ds.attrs.get("case", "") for _, ds in datasets))
    rows = [trade_row(v, ds, paper_values(ds.attrs.get("case", ""), paper_path)) for v, ds in datasets]
    return sorted(rows, key=lambda r: (order.index(r["case"]), r["wall_time_s"]))


def k_star_series(datasets: list[tuple[str, xr.Dataset]]) -> list[dict]:
    """<k_p*>(t) of every trade run (the dataset's k_star, Fig. 5's measure: "averaging over all
    particles in the bed"), time in 1/gamma0, with the run's averaging window: what the length of
    a window means for its mean (the book's trade section)."""
    rows = []
    for variant, ds in datasets:
        g = float(ds["gamma0"])
        t = ds["k_star"]["time"].values * g
        t0 = float(ds.attrs["average_from"]) * g
        for i in range(t.size):
            rows.append({"case": ds.attrs.get("case", ""), "variant": variant, "t_gamma0": float(t[i]),
                         "k_star": float(ds["k_star"].values[i]), "averaged": bool(t[i] >= t0)})
    return rows


TEXT_COLUMNS = ("case", "variant", "profile", "dtype", "forcing", "developed", "averaged")


def read_table(path) -> list[dict]:
    """The rows of a trade.csv (trade_table), numbers as floats again."""
    import csv

    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return [{k: (v if k in TEXT_COLUMNS else float(v) if v not in ("", "nan") else float("nan")) for k, v in r.items()}
            for r in rows]


def trade_figure(rows: list[dict], path) -> None:
    """|relative error| of each published observable against the run's wall time, log-log; one
    marker per case (the first case's rows joined by full lines and labelled by variant)."""
    from solver.contract.files import atomic_write

    from . import style

    plt = style.apply()
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    cases = list(dict.fromkeys(r.get("case", "") for r in rows))
    markers = "os^Dv"
    for k, q in enumerate(q for q in OBSERVABLES if any(math.isfinite(r[f"{q}_vs_paper"]) for r in rows)):
        for j, c in enumerate(cases):
            pts = [(r["wall_time_s"], abs(r[f"{q}_vs_paper"])) for r in rows
                   if r.get("case", "") == c and math.isfinite(r[f"{q}_vs_paper"])]
            ax.plot([p[0] for p in pts], [max(p[1], 1e-4) for p in pts], markers[j % 5] + ("-" if j == 0 else ":"),
                    color=f"C{k}", ms=4, label=q if j == 0 else None)
    for j, c in enumerate(cases):  # which marker is which case
        ax.plot([], [], markers[j % 5], color="0.4", ms=4, label=f"case {c}")
    for r in rows:
        if r.get("case", "") == cases[0]:
            ax.annotate(r["variant"], (r["wall_time_s"], 0.02), xycoords=("data", "axes fraction"), fontsize=5,
                        rotation=90, ha="center", va="bottom")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("wall time of the run (s, this machine)"); ax.set_ylabel("|ours - paper| / paper")
    ax.legend(fontsize=6)
    fig.tight_layout()
    atomic_write(str(path), lambda tmp: fig.savefig(tmp, format="png"))
    plt.close(fig)


def series_figure(rows: list[dict], path, case: str = "B") -> None:
    """<k_p*>(t) of the case's runs, one line per variant, the averaging window drawn solid and
    the time before it dotted, the paper's mean (Fig. 6) dashed where it gives one."""
    from solver.contract.files import atomic_write

    from . import style

    plt = style.apply()
    fig, ax = plt.subplots(figsize=(5.6, 3.2))
    variants = list(dict.fromkeys(r["variant"] for r in rows if r["case"] == case))
    for k, v in enumerate(variants):
        pts = [r for r in rows if r["case"] == case and r["variant"] == v]
        for averaged, ls in ((False, ":"), (True, "-")):
            sel = [r for r in pts if (str(r["averaged"]) == "True") == averaged]
            ax.plot([r["t_gamma0"] for r in sel], [r["k_star"] for r in sel], ls, color=f"C{k}", lw=1,
                    label=v if averaged else None)
    ref = paper_values(case)["k_star_mean"]
    if ref:
        ax.axhline(ref, color="k", ls="--", lw=0.8, label="paper's mean (Fig. 6)")
    ax.set_xlabel(r"$t\,\dot\gamma_0$"); ax.set_ylabel(r"$\langle k_p^*\rangle$")
    ax.legend(fontsize=6)
    fig.tight_layout()
    atomic_write(str(path), lambda tmp: fig.savefig(tmp, format="png"))
    plt.close(fig)
