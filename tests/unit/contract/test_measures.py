"""solver/contract/measures.py on datasets whose answers are known: a linear interstitial profile
above the bed gives its slope as gamma0 exactly (least squares on exact data), Re and theta are
the paper's definitions of it (Sec. II), k* is averaged over all particles of the bed (Fig. 5),
and it is undefined, not infinite, without shear."""
import numpy as np
import pytest
import xarray as xr
import yaml

from solver.contract import measures

A, NU, NZ, G, RR = 3.0, 0.1, 60, 2e-5, 4.0


def _ds(gamma, average_from=100):
    z = np.arange(NZ) + 0.5
    t = np.array([0, 100, 200])
    h = 20.0  # bed height (centre of the top spheres): the fit starts at h + a + 2a = 29
    ux = np.where(z > 29, gamma * (z - 10), 1e-3 * np.sin(z))  # inside the bed: anything
    scene = {"particles": {"gravity": [0, 0, -G], "density_ratio": RR},
             "diagnostics": {"average_from": average_from, "n_top": 2, "fit_above_bed": 2.0, "fit_below_top": 1.0}}
    kind = np.array([0, 0, 2, 2, 2, 2], dtype=np.int8)  # 2 glued, 4 free spheres
    return xr.Dataset({"ux_interstitial": (("time", "z"), np.tile(ux, (3, 1))),
                       "bed_height": (("time",), np.full(3, h)),
                       "kp_mean": (("time",), np.array([0.0, 2e-8, 4e-8])),
                       "kind": (("particle",), kind)},
                      coords={"time": t, "z": z, "particle": np.arange(6)},
                      attrs={"a": A, "nu": NU, "H": float(NZ), "scene": yaml.safe_dump(scene)})


def test_gamma0_re_and_theta_of_a_linear_profile():
    s = measures.shear_numbers(_ds(1.5e-3))
    assert s["fit_z"] == (20.0 + A + 2 * A, NZ - A)
    assert s["gamma0"] == pytest.approx(1.5e-3, rel=1e-10)
    assert s["Re"] == pytest.approx(1.5e-3 * A**2 / NU, rel=1e-10)
    assert s["theta"] == pytest.approx(NU * 1.5e-3 / (G * (RR - 1) * 2 * A), rel=1e-10)


def test_window_and_k_star():
    ds = _ds(1e-3, average_from=150)
    assert list(measures.averaging_window(ds).values) == [False, False, True]
    late = _ds(1e-3, average_from=10**6)  # a run shorter than its averaging start: the last sample
    assert list(measures.averaging_window(late).values) == [False, False, True]
    # over all particles of the bed (Fig. 5): kp_mean is the mean of the 4 free spheres, 6 in all
    assert measures.k_star(ds, 1e-3) == pytest.approx([0.0, 4 / 6 * 2e-8 / (A * 1e-3) ** 2, 4 / 6 * 4e-8 / (A * 1e-3) ** 2])
    assert np.isnan(measures.k_star(ds, 0.0)).all() and np.isnan(measures.k_star(ds, float("nan"))).all()


def test_no_fit_range_gives_nan_and_bed_height_tops():
    ds = _ds(1e-3)
    ds["bed_height"][:] = NZ  # the bed fills the channel: no point above it
    assert np.isnan(measures.shear_numbers(ds)["gamma0"])
    z = np.array([1.0, 5.0, 3.0, 4.0])
    assert list(measures.top_heights(z, 2)) == [5.0, 4.0] and list(measures.top_spheres(z, 2)) == [1, 3]


LIMITS = {"profile_residual": 0.02, "gamma0_trend": 0.1, "bed_height_trend": 0.1, "k_star_trend": 0.5,
          "flux_trend": 0.5, "flux_floor": 3.3e-3, "sigmas": 2.0, "n_eff_min": 10.0,
          "start_min_gamma0": 1.0, "window_min_gamma0": 1.0}


def _developing(n=400, seed=0, limits=None, **change):
    """A dataset of n samples 10 steps apart whose averaging window is its second half: a linear
    profile above the bed (gamma0 = 1e-3, so the window starts at 2/gamma0 and lasts 2/gamma0
    for n = 400), optionally with its first diffusive mode (`mode`, per gamma0 times the fit
    range's height), the bed falling by `fall` radii over the run, <k_p*> growing by the factor
    `grow` and the flux phi'/(gamma0 a^2) by `flux_grow` (from 0.03), each with white noise of
    relative amplitude `noise` (default 0.05)."""
    rng = np.random.default_rng(seed)
    z = np.arange(NZ) + 0.5
    t = np.arange(n) * 10.0
    lo, hi = 29.0, NZ - A
    gamma = 1e-3
    prof = gamma * (z - 10)  # linear down into the bed, so that a falling bed moves the fit range along the line
    bump = change.get("mode", 0.0) * gamma * (hi - lo) * np.sin(np.pi * np.clip((z - lo) / (hi - lo), 0, 1))
    ux = np.tile(prof + bump, (n, 1))
    h = 20.0 - change.get("fall", 0.0) * A * t / t[-1]
    noise = change.get("noise", 0.05)
    kp = 1e-8 * (1 + (change.get("grow", 1.0) - 1) * t / t[-1]) * (1 + noise * rng.standard_normal(n))
    flux = 0.03 * (1 + (change.get("flux_grow", 1.0) - 1) * t / t[-1]) * (1 + noise * rng.standard_normal(n))
    sflux = np.zeros((n, NZ))
    sflux[:, 0] = flux * gamma * A * A  # one cell of dz = 1 holds the whole integral
    scene = {"particles": {"gravity": [0, 0, -G], "density_ratio": RR},
             "diagnostics": {"average_from": int(t[n // 2]), "n_top": 2, "fit_above_bed": 2.0, "fit_below_top": 1.0,
                             "developed": {**LIMITS, **(limits or {})}}}
    kind = np.array([0, 0, 2, 2, 2, 2], dtype=np.int8)
    ds = xr.Dataset({"ux_interstitial": (("time", "z"), ux), "bed_height": (("time",), h),
                     "kp_mean": (("time",), kp), "kind": (("particle",), kind),
                     "solids_flux": (("time", "z"), sflux)},
                    coords={"time": t, "z": z, "particle": np.arange(6)},
                    attrs={"a": A, "nu": NU, "H": float(NZ), "scene": yaml.safe_dump(scene)})
    s = measures.shear_numbers(ds)
    return measures.development(ds, s["gamma0"], s["fit_z"], measures.shear_rate_series(ds, *s["fit_z"]),
                                measures.k_star(ds, s["gamma0"]))


def test_development_passes_a_steady_linear_layer_and_names_what_is_still_moving():
    ok = _developing()
    assert ok["developed"] and ok["because"] == ""
    assert ok["profile_residual"] < 1e-12 and abs(ok["gamma0_trend"]) < 1e-12 and abs(ok["bed_height_trend"]) < 1e-12
    # white noise: tau_int 1 (Sokal's estimate within its spread), all 200 window samples independent
    assert 0.7 < ok["flux_n_eff"] / 200 < 1.4 and ok["flux_tau"] == pytest.approx(10 * 200 / ok["flux_n_eff"])
    # the standard error of the window mean of 5% white noise on 0.03: 0.0015 / sqrt(200) = 1.06e-4,
    # estimated from ~100 blocks of 2 samples (chi spread with 99 dof: within 20% at 3 sigma)
    assert ok["flux_stderr"] == pytest.approx(0.03 * 0.05 / np.sqrt(200), rel=0.2)
    assert ok["window_start_gamma0"] == pytest.approx(2.0) and ok["window_length_gamma0"] == pytest.approx(1.99)
    # a sine of amplitude 0.1 gamma (hi - lo) has rms 0.1 / sqrt(2) minus what the line absorbs
    # (none: the sine is symmetric about the range's middle, so its best line is flat with offset)
    sine = _developing(mode=0.1)
    assert not sine["developed"] and "profile_residual" in sine["because"]
    assert 0.02 < sine["profile_residual"] < 0.1 / np.sqrt(2)
    # the bed falls 1 radius over the run (t = 0..3990): 1990/3990 radius over the window
    fall = _developing(fall=1.0)
    assert fall["bed_height_trend"] == pytest.approx(-1990 / 3990, rel=1e-9)
    assert not fall["developed"] and "bed_height_trend" in fall["because"] and "profile" not in fall["because"]
    # k* growing tenfold over the run, linearly: over the window (t/T = 0.5..1) it grows by 4.5
    # of its start value against a window mean of 7.75: a change of 0.58 of the mean, beyond the
    # 0.5 limit and beyond 2 of its standard errors (5% noise). A 1.1-fold growth (change 0.05,
    # the noise's size) passes; a 1.5-fold one (0.19) is within the trend's limit, but a trend
    # well above the noise makes the series' own autocorrelation long, and a window with fewer
    # than 10 independent samples of it cannot average it
    grow = _developing(grow=10.0)
    assert grow["k_star_trend"] == pytest.approx(4.5 / 7.75, abs=0.02)
    assert not grow["developed"] and grow["because"].startswith("k_star_trend")
    assert _developing(grow=1.1)["developed"]
    slow = _developing(grow=1.5)
    assert slow["k_star_trend"] == pytest.approx(0.25 / 1.375, abs=0.02)
    assert not slow["developed"] and slow["because"].startswith("k_star_n_eff")


def test_a_flux_spin_up_fails_and_a_bursty_stationary_flux_passes():
    """The flux is in the criterion: growing fourfold over the run, it changes by 1.5 start
    values over the window against a window mean of 3.25 (0.46), which fails against a limit of
    0.3; a flux with noise of 100% and no trend passes (its trend is within 2 standard errors)."""
    up = _developing(flux_grow=4.0)  # window: 2.5 -> 4 start units, mean 3.25: change 1.5/3.25 = 0.46
    assert up["flux_trend"] == pytest.approx(1.5 / 3.25, abs=0.02)
    assert _developing(flux_grow=4.0, limits={"flux_trend": 0.3})["because"].startswith("flux_trend")
    bursty = [_developing(noise=1.0, seed=s) for s in range(20)]
    passed = sum(b["developed"] for b in bursty)
    # a stationary series fails only when its trend is beyond 2 standard errors (about 5%) and
    # beyond the limit: at least 17 of 20 pass (binomial, p = 0.05: P(more than 3 fail) = 1.6%)
    assert passed >= 17, [b["because"] for b in bursty if not b["developed"]]


def test_a_short_or_early_window_is_not_developed():
    short = _developing(n=16)  # 8 window samples: fewer independent samples than n_eff_min
    assert not short["developed"] and "k_star_n_eff" in short["because"] and "flux_n_eff" in short["because"]
    early = _developing(limits={"start_min_gamma0": 95.0, "window_min_gamma0": 95.0})
    assert "window_start_gamma0 = 2" in early["because"] and "window_length_gamma0 = 1.99" in early["because"]
