"""analysis/bedrun.py on synthetic datasets with known answers."""
import numpy as np
import pytest
import xarray as xr
import yaml

from analysis import bedrun
from solver.contract import measures

A, NU, NZ, G, RR = 3.0, 0.1, 60, 2e-5, 4.0


def synthetic(gamma=1.5e-3, n=100, times=(0, 100, 200, 300), seed=0):
    rng = np.random.default_rng(seed)
    z = np.arange(NZ) + 0.5
    nt = len(times)
    # interstitial profile: linear above z = 30 (slope gamma), noise inside the bed
    ux = np.where(z > 30, gamma * (z - 30), 1e-5 * rng.random(NZ))
    pos = rng.random((nt, n, 3)) * [60, 30, 0]
    pos[..., 2] = np.linspace(3, 30, n)[None, :] + 0.01 * rng.standard_normal((nt, n))
    vel = np.zeros((nt, n, 3))
    vel[..., 0] = 2e-4
    fixed = np.zeros(n, np.int8)
    fixed[:10] = 1
    vel[:, :10] = 0
    force = np.zeros((nt, n, 3))
    force[..., 2] = np.linspace(0, 2, n) * (4 / 3 * np.pi * A**3 * (RR - 1) * G)
    phi = np.where(z < 30, 0.55, 0.0)
    scene = {"particles": {"gravity": [0, 0, -G], "density_ratio": RR},
             "diagnostics": {"average_from": 100, "n_top": 44, "fit_above_bed": 2.0, "fit_below_top": 1.0}}
    mobile = fixed == 0
    ds = xr.Dataset(
        {"ux_interstitial": (("time", "z"), np.tile(ux, (nt, 1))),
         "phi": (("time", "z"), np.tile(phi, (nt, 1))),
         "solids_flux": (("time", "z"), np.tile(phi * 1e-4, (nt, 1))),
         "phi_omega_y": (("time", "z"), np.zeros((nt, NZ))),
         "bed_height": (("time",), np.full(nt, 27.0 - A)),
         "position": (("time", "particle", "component"), pos),
         "velocity": (("time", "particle", "component"), vel),
         "force": (("time", "particle", "component"), force),
         "fixed": (("particle",), fixed),
         "kind": (("particle",), np.where(fixed == 1, 0, 2).astype(np.int8)),
         # what the recorder writes: the mean over the mobile spheres of |u_p|^2 / 2
         "kp_mean": (("time",), 0.5 * (vel[:, mobile] ** 2).sum(axis=2).mean(axis=1))},
        coords={"time": np.array(times), "z": z, "component": ["x", "y", "z"], "particle": np.arange(n)},
        attrs={"a": A, "nu": NU, "H": float(NZ), "average_from": 100, "scene": yaml.safe_dump(scene)})
    return ds


def test_shear_numbers_from_the_linear_part_above_the_bed():
    ds = synthetic(gamma=1.5e-3)
    r = bedrun.shear_numbers(ds)
    assert r["gamma0"] == pytest.approx(1.5e-3, rel=1e-9)
    assert r["Re"] == pytest.approx(1.5e-3 * A * A / NU)
    assert r["theta"] == pytest.approx(NU * 1.5e-3 / (G * (RR - 1) * 2 * A))
    with pytest.raises(ValueError):
        measures.fit_slope(ds.z, ds.ux_interstitial[0], 100, 200)


def test_shear_numbers_are_what_the_run_stored_over_its_window():
    """A run stores gamma0, Re and theta from the same function over the same window
    (solver/run/dataset.py: bed_results); analysis reads them and fits only over another window."""
    ds = synthetic(gamma=1.5e-3)
    fitted = measures.shear_numbers(ds)
    for k in ("gamma0", "Re", "theta"):
        ds[k] = fitted[k]
    ds.attrs["shear_fit_z"] = list(fitted["fit_z"])
    assert bedrun.shear_numbers(ds) == fitted
    ds["gamma0"] = 2e-3  # a stored value that differs from the fit shows which one is read
    assert bedrun.shear_numbers(ds)["gamma0"] == 2e-3
    assert bedrun.shear_numbers(ds, bedrun.window(ds))["gamma0"] == pytest.approx(1.5e-3, rel=1e-9)


def test_bed_height_roughness_and_kinetic_energy():
    ds = synthetic()
    r = bedrun.bed_height_roughness(ds)
    z_top = np.linspace(3, 30, 100)[-44:] / A
    assert r["bed_height"] == pytest.approx(z_top.mean(), abs=1e-3)
    assert r["z_rms"] == pytest.approx(z_top.std(), abs=1e-3)
    k = bedrun.kinetic_energy(ds, gamma0=1e-3)
    # "averaging over all particles in the bed" (Fig. 5): 90 mobile spheres at 2e-4, 10 glued ones at rest
    assert k["mean"] == pytest.approx(0.90 * 0.5 * (2e-4) ** 2 / (A * 1e-3) ** 2)
    assert k["std"] == pytest.approx(0, abs=1e-15) and k["total_mean"] == pytest.approx(100 * k["mean"])
    # n_p <k*> is the total of the spheres: 90 moving ones
    assert k["total_mean"] == pytest.approx(90 * 0.5 * (2e-4) ** 2 / (A * 1e-3) ** 2)


def test_profiles_solids_velocity_and_flux():
    ds = synthetic()
    p = bedrun.mean_profiles(ds)
    inside = p["z"] < 30
    assert np.allclose(p["u_solids"][inside], 1e-4)  # flux / phi
    assert np.all(np.isnan(p["u_solids"][~inside]))  # phi = 0 < 0.025: not shown
    # phi' = sum(phi u_px dz) / (gamma0 a^2) = 30 cells * 0.55e-4 / (1e-3 * 9)
    assert bedrun.solids_flow_rate(ds, 1e-3) == pytest.approx(30 * 0.55e-4 / (1e-3 * 9))


def test_velocity_pdf_cutoff_and_force_exceedance():
    Us = 1e-3
    u = np.concatenate([np.full(50, 0.01 * Us), np.full(50, 0.5 * Us)])
    pdf, edges, mean = bedrun.velocity_pdf(u, Us)
    assert mean == pytest.approx(0.5)  # the resting half is below 0.02 U_s and left out
    assert (pdf * np.diff(edges)).sum() == pytest.approx(1.0)
    # "streamwise velocity less than U_co ... discarded": spheres moving upstream go too; the
    # two-sided reading |u_x| >= U_co keeps them and lowers the mean
    back = np.concatenate([u, np.full(50, -0.3 * Us)])
    assert bedrun.velocity_pdf(back, Us)[2] == pytest.approx(0.5)
    assert bedrun.velocity_pdf(back, Us, two_sided=True)[2] == pytest.approx((50 * 0.5 - 50 * 0.3) / 100)
    ds = synthetic()
    Fs = bedrun.force_star(ds)
    assert Fs.shape == (3 * 44, 3)  # three samples in the window
    # the top 44 of 100 spheres carry F*_z from 2 * 56/99 to 2
    assert bedrun.exceedance(Fs[:, 2]) == pytest.approx(np.mean(np.linspace(0, 2, 100)[-44:] > 1))
    assert bedrun.stokes_velocity(G, RR, A, NU) == pytest.approx(2 / 9 * 3 * G * 9 / NU)


def test_force_pdfs_average_over_the_last_100_viscous_times():
    """Sec. IV D: "a stationary time interval of 100 a^2/nu": 9000 steps at a = 3, nu = 0.1, the
    last of a long run; a run shorter than that uses its whole averaging window."""
    long = synthetic(times=tuple(range(0, 20001, 1000)))
    win = bedrun.force_window(long)
    assert int(long.time[win][0]) == 20000 - 9000 and int(win.sum()) == 10
    assert bedrun.force_star(long).shape == (10 * 44, 3)
    short = synthetic()
    assert list(bedrun.force_window(short).values) == list(bedrun.window(short).values)
