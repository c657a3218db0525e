"""The compact results of the stationary rungs (book/measured/steady/): what the figures and the
results page need from runs too long to make in CI, without their lattice fields.

From the case datasets of one profile (`python -m analysis steady CASE=DATASET... -o DIR`), every
row and file keyed by its profile and case, so that one folder holds the runs of several rungs
(steady at a = 3, steady_a4 at a = 4: the same case at two resolutions) and a join of one
profile's runs leaves the other profiles' as they are:
- numbers.csv: the workflow's table of our numbers beside the paper's (analysis/numbers.py), per
  profile from that profile's runs alone;
- runs.csv: one row per run: case, profile, a, steps, the run and its averaging window in 1/gamma0
  and a^2/nu, wall time, machine, git revision, whether it was developed and every value of the
  criterion (solver/contract/measures.py::development), with the standard errors and n_eff;
- series.csv: per run and sample, t gamma0, t nu/a^2, <k_p*>, phi'/(gamma0 a^2), bed height/a,
  the sample's fitted shear rate per gamma0 (Figs. 5, 6, 8 read these);
- profiles.csv: per run, the window-averaged z-profiles (Figs. 2, 4, 8: phi, u_x and u_solids per
  gamma0 a, solids flux);
- motion_<profile>_<case>.npz (and .gif): sphere centres and speeds over the window (frames evenly
  spaced), for the results page's animation of the bed in motion (analysis/figures/motion.py);
- case_numbers.json: every run's numbers ({profile: {case: numbers}}, analysis/numbers.py::
  case_numbers, as the run gave them), so that a number over several runs (the sweep's P(F* > 1)
  rows) is made again from the kept runs and the new ones together when runs join the folder.
"""
from __future__ import annotations

import json
import shutil
from operator import itemgetter
from pathlib import Path

import numpy as np
import xarray as xr

from solver.config.catalogue import load_cases
from solver.contract import measures
from solver.contract.files import atomic_write, write_arrays

from . import bedrun
from .numbers import case_numbers, numbers_table, write_table

RUN_COLUMNS = ("case", "profile", "a", "steps", "run_gamma0_t", "average_from_gamma0_t", "run_viscous_t",
               "average_from_viscous_t", "wall_time_s", "machine", "git_revision", "developed",
               "not_developed_because", "profile_residual", *measures.STATIONARITY,
               "k_star_mean", "solids_flow_rate", "solids_flow_rate_stderr", "moving_fraction_top")


def run_row(ds: xr.Dataset, numbers: dict, machine: str | None = None) -> dict:
    """One run's row of runs.csv; machine: the dataset's own record, else the given one."""
    row = {k: numbers.get(k) for k in RUN_COLUMNS}
    row["a"] = float(ds.attrs["a"])
    row["git_revision"] = ds.attrs.get("git_revision", "")
    row["machine"] = ds.attrs.get("machine") or machine or ""
    return row


def profile_of(ds: xr.Dataset) -> str:
    """The profile a dataset was run at (its `profile` attribute), the key beside the case."""
    return str(ds.attrs.get("profile", ""))


def series_rows(name: str, ds: xr.Dataset) -> list[dict]:
    """Every sample of a run: t gamma0 and t nu/a^2, <k_p*>, phi'/(gamma0 a^2), bed height / a and
    the sample's shear rate gamma0_t / gamma0 (the run's own stored series; nothing refitted)."""
    g0, a, nu = float(ds.gamma0), float(ds.attrs["a"]), float(ds.attrs["nu"])
    t = ds.time.values.astype(float)
    k = ds.k_star.values
    q = measures.flux_series(ds, g0)
    h = ds.bed_height.values / a
    gt = ds.gamma0_t.values / g0
    prof = profile_of(ds)
    return [{"case": name, "profile": prof, "t_gamma0": t[i] * g0, "t_viscous": t[i] * nu / a**2, "k_star": k[i],
             "flux": q[i], "bed_height": h[i], "gamma_over_gamma0": gt[i]} for i in range(t.size)]


def profile_rows(name: str, ds: xr.Dataset) -> list[dict]:
    """The window-averaged z-profiles of a run (bedrun.mean_profiles), z and velocities in a and
    gamma0 a."""
    g0, a = float(ds.gamma0), float(ds.attrs["a"])
    p = bedrun.mean_profiles(ds)
    prof = profile_of(ds)
    return [{"case": name, "profile": prof, "z_over_a": p["z"][i] / a, "phi": p["phi"][i],
             "ux_over_g0a": p["ux_interstitial"][i] / (a * g0), "u_solids_over_g0a": p["u_solids"][i] / (a * g0),
             "solids_flux_over_g0a": p["solids_flux"][i] / (a * g0)} for i in range(p["z"].size)]


def motion_frames(ds: xr.Dataset, frames: int = 120) -> dict:
    """Sphere centres (in a) and speeds |u_p| / (gamma0 a) at `frames` samples evenly spread
    over the averaging window, with the box (L, W in a) and the frames' t gamma0."""
    g0, a = float(ds.gamma0), float(ds.attrs["a"])
    idx = np.flatnonzero(bedrun.window(ds).values)
    pick = idx[np.unique(np.linspace(0, idx.size - 1, min(frames, idx.size)).round().astype(int))]
    dom = bedrun.scene(ds)["domain"]
    return {"t_gamma0": ds.time.values[pick].astype(float) * g0,
            "position": (ds.position.values[pick] / a).astype(np.float32),
            "speed": (np.linalg.norm(ds.velocity.values[pick], axis=2) / (a * g0)).astype(np.float32),
            "fixed": ds.fixed.values.astype(bool), "box": np.array([dom["nx"] / a, dom["ny"] / a, dom["nz"] / a])}


def motion_name(profile: str, case: str) -> str:
    """The stem of a run's motion files (motion_<profile>_<case>.npz and .gif)."""
    return f"motion_{profile}_{case}"


def write_steady(datasets: dict[str, xr.Dataset], out: Path, machine: str | None = None,
                 motion_cases=("B",), keep: Path | None = None, animation: bool = False) -> list[Path]:
    """Every file of the module docstring for {case: dataset} (all of one profile) into out;
    returns their paths. keep: a folder written by this function whose runs not among `datasets`
    (another case, or the same case at another profile) stay in `out` as it has them
    (kept_rows): runs too long to make again on one machine join the new ones; the numbers it
    stored of this profile's other runs (stored_numbers) join the new runs' in this profile's
    numbers. animation: also draw each new motion file (a kept one's drawing is copied)."""
    out = Path(out)
    profiles = sorted({profile_of(ds) for ds in datasets.values()})
    if len(profiles) > 1:
        raise ValueError(f"analysis steady: the datasets are of several profiles ({', '.join(profiles)}); "
                         "join one profile's runs at a time")
    profile = profiles[0] if profiles else ""
    per_case = {name: case_numbers(ds) for name, ds in datasets.items()}
    if keep is not None:
        per_case = {**stored_numbers(Path(keep), set(datasets), profile), **per_case}
    tables = {"numbers": [with_profile(r, profile) for r in numbers_table(per_case)] if datasets else [],
              "runs": [run_row(ds, per_case[n], machine) for n, ds in datasets.items()],
              "series": [r for n, ds in datasets.items() for r in series_rows(n, ds)],
              "profiles": [r for n, ds in datasets.items() for r in profile_rows(n, ds)]}
    kept = kept_rows(Path(keep), tables, set(datasets), profile) if keep is not None else {"kept": set()}
    written = [write_table(kept.get(name, rows), out / f"{name}.csv") for name, rows in tables.items()]
    everything = {p: v for p, v in _numbers_file(Path(keep)).items() if p != profile} if keep is not None else {}
    if datasets:
        everything[profile] = per_case
    written.append(write_numbers(everything, out / NUMBERS_FILE))
    for name in motion_cases:
        if name in datasets:
            stem = out / motion_name(profile, name)
            written.append(write_arrays(motion_frames(datasets[name]), stem.with_suffix(".npz")))
            if animation:
                from .figures.motion import animate

                written.append(animate(stem.with_suffix(".npz"), stem.with_suffix(".gif")))
    for prof, case in sorted(kept["kept"]):
        for suffix in (".npz", ".gif"):
            src = (Path(keep) / motion_name(prof, case)).with_suffix(suffix)
            if src.exists():
                written.append(atomic_write(out / src.name, lambda tmp, src=src: shutil.copyfile(src, tmp)))
    return [Path(p) for p in written]


def with_profile(row: dict, profile: str) -> dict:
    """A numbers_table row in the folder's columns: its profile beside its case (quantity, case,
    profile, ...)."""
    return {"quantity": row["quantity"], "case": row["case"], "profile": profile,
            **{k: v for k, v in row.items() if k not in ("quantity", "case", "profile")}}


NUMBERS_FILE = "case_numbers.json"


def write_numbers(per_profile: dict, path: Path) -> Path:
    """{profile: {case: numbers}} as JSON (numpy scalars as Python's; NaN as JSON's NaN, which
    Python reads)."""
    text = json.dumps(per_profile, indent=1, sort_keys=True, default=lambda o: o.item())
    return Path(atomic_write(path, lambda tmp: Path(tmp).write_text(text + "\n")))


def _numbers_file(keep: Path) -> dict:
    """The folder's case_numbers.json ({profile: {case: numbers}}; {} where it has none)."""
    path = Path(keep) / NUMBERS_FILE
    data = json.loads(path.read_text()) if path.exists() else {}
    if any("case" in v for v in data.values()):  # {case: numbers}: the file before profiles keyed it
        raise ValueError(f"{path}: its runs are not keyed by profile ({{profile: {{case: numbers}}}}); "
                         "its format is not today's")
    return data


def stored_numbers(keep: Path, made: set[str], profile: str) -> dict:
    """The numbers that the folder `keep` stored of its runs at `profile` not in `made`:
    case_numbers.json's, and, for a run of its runs.csv that the file does not hold (one joined
    before the file was written), what its row holds (row_numbers), so that a sweep still finds
    the run (its onset reads the flux, its standard error, the moving fraction and whether the run
    was developed); what needs the run's dataset (the force statistics) stays missing from it.
    Another profile's runs are never among them: the same case at another resolution is another run."""
    keep = Path(keep)
    out = dict(_numbers_file(keep).get(profile, {}))
    if (keep / "runs.csv").exists():
        for row in read_csv(keep / "runs.csv"):
            if row["profile"] == profile:
                out.setdefault(row["case"], row_numbers(row))
    return {c: v for c, v in out.items() if c not in made}


def row_numbers(row: dict) -> dict:
    """A runs.csv row (read_csv) as the run's numbers: its values under their names in
    case_numbers (an empty cell NaN, `developed` a bool), with the targets of its case
    (config/cases.yaml: theta_target, Re_target) beside them."""
    text = {"case", "profile", "machine", "git_revision", "not_developed_because"}
    out = {}
    for k, v in row.items():
        if k == "developed":
            out[k] = v in ("True", "true", 1.0)
        elif k in text:
            out[k] = v
        else:
            out[k] = float("nan") if v == "" else v
    case = load_cases().get(row["case"])
    if case is not None:
        out["theta_target"], out["Re_target"] = case["theta"], case["Re"]
    return out


def kept_rows(keep: Path, tables: dict[str, list[dict]], made: set[str], profile: str) -> dict:
    """The tables of `tables` (the runs `made` at `profile`) with the runs of the folder `keep`
    that are not among them joined, their rows as `keep` has them (text, byte for byte): runs.csv,
    series.csv and profiles.csv rows by (profile, case); numbers.csv's rows of the other profiles,
    and this profile's rows whose runs (`needs`) are all kept ones; a number of this profile that
    needs kept and new runs together is the one `tables` made (write_steady makes it from the new
    runs and the kept runs whose numbers the folder stored; a kept run without them is missing
    from it, as a run not made). Every table's rows come grouped by profile (in name order), a
    profile's kept rows in the folder's order and its new ones after them.
    Returns {table: rows, "kept": the kept (profile, case) pairs}; the folder's columns must be today's."""
    import csv

    def read(name):
        with open(keep / f"{name}.csv", newline="") as fh:
            return list(csv.DictReader(fh))

    old = {name: read(name) for name in tables}
    for name, rows in tables.items():
        if old[name] and ("profile" not in old[name][0] or (rows and list(rows[0]) != list(old[name][0]))):
            raise ValueError(f"{keep / (name + '.csv')}: its columns are not today's; make its runs again")
    runs = {(r["profile"], r["case"]) for r in old["runs"]} - {(profile, c) for c in made}
    out = {"kept": runs}
    by_profile = itemgetter("profile")  # a stable sort: each profile's rows in their order
    for name in ("runs", "series", "profiles"):
        out[name] = sorted([r for r in old[name] if (r["profile"], r["case"]) in runs] + tables[name], key=by_profile)
    cases = {c for p, c in runs if p == profile}
    stored = {(r["quantity"], r["case"]): r for r in old["numbers"]
              if r["profile"] == profile and set(r["needs"].split()) <= cases}
    mine = [stored.get((r["quantity"], r["case"]), r) for r in tables["numbers"]]
    others = [r for r in old["numbers"] if r["profile"] != profile]
    out["numbers"] = sorted(others + mine, key=by_profile)
    return out


def read_csv(path) -> list[dict]:
    """Rows of a steady folder's CSV, numbers as floats (text columns kept)."""
    import csv

    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    def conv(v):
        try:
            return float(v)
        except ValueError:
            return v
    return [{k: conv(v) for k, v in r.items()} for r in rows]


def series_figure(series: list[dict], runs: list[dict], path) -> None:
    """<k_p*>, the solids flux phi'/(gamma0 a^2) and the bed height against t gamma0 for every
    run of the folder (one colour per case), each run's averaging window shaded, the paper's
    case B values (Figs. 6, 8) dashed."""
    from solver.contract.files import atomic_write

    from . import style
    from .trade import paper_values

    plt = style.apply()
    fig, axes = plt.subplots(3, 1, figsize=(5.6, 5.4), sharex=True)
    ref = paper_values("B")
    for k, run in enumerate(runs):
        pts = [r for r in series if (r["profile"], r["case"]) == (run["profile"], run["case"])]
        t = np.array([r["t_gamma0"] for r in pts])
        for ax, key in zip(axes, ("k_star", "flux", "bed_height")):
            ax.plot(t, [r[key] for r in pts], color=f"C{k}", lw=0.6,
                    label=f"{run['case']} ({run['profile']}, a = {run['a']:g})")
            ax.axvspan(run["window_start_gamma0"], run["window_start_gamma0"] + run["window_length_gamma0"],
                       color=f"C{k}", alpha=0.08)
    axes[0].axhline(ref["k_star_mean"], color="k", ls="--", lw=0.8, label="paper, B (Fig. 6)")
    axes[1].axhline(ref["solids_flow_rate"], color="k", ls="--", lw=0.8, label="paper, B (Fig. 8)")
    axes[0].set_ylabel(r"$\langle k_p^*\rangle$"); axes[1].set_ylabel(r"$\phi'/(\dot\gamma_0 a^2)$")
    axes[2].set_ylabel("bed height / a"); axes[2].set_xlabel(r"$t\,\dot\gamma_0$")
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    atomic_write(str(path), lambda tmp: fig.savefig(tmp, format="png"))
    plt.close(fig)
