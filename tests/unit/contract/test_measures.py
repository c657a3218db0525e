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


def _developing(n=20, **change):
    """A dataset of n samples whose averaging window is its second half: a linear profile above
    the bed unless `mode` adds the first diffusive mode of a starting Couette layer, a bed height
    falling by `fall` radii over the run, k* growing by the factor `grow`."""
    z = np.arange(NZ) + 0.5
    t = np.arange(n) * 10.0
    lo, hi = 29.0, NZ - A
    gamma = 1e-3
    prof = gamma * (z - 10)  # linear down into the bed, so that a falling bed moves the fit range along the line
    bump = change.get("mode", 0.0) * gamma * (hi - lo) * np.sin(np.pi * np.clip((z - lo) / (hi - lo), 0, 1))
    ux = np.tile(prof + bump, (n, 1))
    h = 20.0 - change.get("fall", 0.0) * A * t / t[-1]
    kp = 1e-8 * (1 + (change.get("grow", 1.0) - 1) * t / t[-1])
    scene = {"particles": {"gravity": [0, 0, -G], "density_ratio": RR},
             "diagnostics": {"average_from": int(t[n // 2]), "n_top": 2, "fit_above_bed": 2.0, "fit_below_top": 1.0,
                             "developed": {"profile_residual": 0.02, "gamma0_drift": 0.05, "bed_height_drift": 0.1,
                                           "k_star_drift": 0.25}}}
    kind = np.array([0, 0, 2, 2, 2, 2], dtype=np.int8)
    ds = xr.Dataset({"ux_interstitial": (("time", "z"), ux), "bed_height": (("time",), h),
                     "kp_mean": (("time",), kp), "kind": (("particle",), kind)},
                    coords={"time": t, "z": z, "particle": np.arange(6)},
                    attrs={"a": A, "nu": NU, "H": float(NZ), "scene": yaml.safe_dump(scene)})
    s = measures.shear_numbers(ds)
    return measures.development(ds, s["gamma0"], s["fit_z"], measures.shear_rate_series(ds, *s["fit_z"]),
                                measures.k_star(ds, s["gamma0"]))


def test_development_passes_a_steady_linear_layer_and_names_what_is_still_moving():
    ok = _developing()
    assert ok["developed"] and ok["because"] == ""
    assert ok["profile_residual"] < 1e-12 and abs(ok["gamma0_drift"]) < 1e-12 and abs(ok["bed_height_drift"]) < 1e-12
    # a sine of amplitude 0.1 gamma (hi - lo) has rms 0.1 / sqrt(2) minus what the line absorbs
    # (none: the sine is symmetric about the range's middle, so its best line is flat with offset)
    sine = _developing(mode=0.1)
    assert not sine["developed"] and "profile_residual" in sine["because"]
    assert 0.02 < sine["profile_residual"] < 0.1 / np.sqrt(2)
    # the bed falls 1 radius over the run (t = 0..190): 90/190 radius over the window (t = 100..190)
    fall = _developing(fall=1.0)
    assert fall["bed_height_drift"] == pytest.approx(-90 / 190, rel=1e-9)
    assert not fall["developed"] and "bed_height_drift" in fall["because"] and "profile" not in fall["because"]
    # k* growing tenfold over the run, linearly: the window's halves average 6.7 and 9.1, 0.30 of
    # the mean 7.9 apart; a 1.5-fold growth (0.10 apart) passes
    grow = _developing(grow=10.0)
    assert grow["k_star_drift"] == pytest.approx(0.30, abs=0.01)
    assert not grow["developed"] and grow["because"].startswith("k_star_drift")
    assert _developing(grow=1.5)["developed"]
