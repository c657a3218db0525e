"""The paper's run lengths, judged in a run's own measured 1/gamma0 (Sec. IV A): "averaging is
done ... over a time span starting at t = 100/gamma until (at least) t = 200/gamma", and "the
simulations reported here typically run until t ~ 3 10^2/gamma0". A stationary rung's run must
average from >= the window's start over >= its length and reach its end, or run_length_gamma_t
for the cases config/analysis.yaml `protocol.full_length` names at the profile (ours). The
windows are in time steps inside the solver and planned from the nominal shear rate; gamma0 is a
result (the slope of the measured profile), so a run planned for 100-200/gamma can average from
99/gamma0. `needed` says what a run of the same scene must reach, from what an earlier one measured
(workflow/plan.py turns it into steps)."""
from __future__ import annotations

import functools
import math

from solver.config.paths import CONFIG_DIR
from solver.yamlio import read_yaml_file

from .settings import load


@functools.lru_cache(maxsize=1)
def paper_time() -> dict:
    """config/paper_numbers.yaml `time`: averaging_window_gamma_t, run_length_gamma_t (read once;
    callers only read it)."""
    return read_yaml_file(CONFIG_DIR / "paper_numbers.yaml")["time"]


def protocol() -> dict:
    return load()["protocol"]


def _num(text) -> float:
    return math.nan if text in (None, "", "None") else float(text)


def needed(case: str, profile: str, time: dict | None = None, settings: dict | None = None) -> tuple[float, float, float]:
    """(start, window, end) in 1/gamma0 that a run of `case` at `profile` must reach: averages from
    >= start over >= window, the run to >= end."""
    time = time or paper_time()
    settings = settings or protocol()
    start, until = time["averaging_window_gamma_t"]
    full = case in settings["full_length"].get(profile, [])
    return float(start), float(until - start), float(time["run_length_gamma_t"] if full else until)


def shortfall(run: dict, profile: str, time: dict | None = None, settings: dict | None = None) -> list[str]:
    """How a stored run (a row of runs.csv: case, average_from_gamma0_t, run_gamma0_t) falls short
    of the paper's run lengths; empty when it does not. A missing number falls short."""
    start, window, end = needed(run["case"], profile, time, settings)
    t0, t1 = _num(run.get("average_from_gamma0_t")), _num(run.get("run_gamma0_t"))
    short = []
    if not t0 >= start:
        short.append(f"averages from {t0:.5g}/gamma0 (at least {start:g})")
    if not t1 - t0 >= window:
        short.append(f"averages over {t1 - t0:.5g}/gamma0 (at least {window:g})")
    if not t1 >= end:
        short.append(f"runs to {t1:.5g}/gamma0 (at least {end:g})")
    return short
