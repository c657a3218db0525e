"""Every case of config/cases.yaml at every profile of config/profiles.yaml is a scene the solver
accepts (issue 5: "every case runs from the command line at every profile"), and the paper
profile is the paper's set-up. The scene checks are the ones `python -m solver case` applies
before its first step: structure, tau, the Mach number of the top wall and the spheres, spheres
through walls or each other, a bed that fits the domain, the calibration entry of the radius.
Running the paper profile to completion takes days per case (README); the slow test runs a few
steps of each distinct kind of case at it through the command line."""
import subprocess
import sys

import pytest
import xarray as xr
import yaml

from tests.conftest import ROOT


@pytest.fixture(scope="module")
def beds(tmp_path_factory):
    """The beds the cases name, made once (each ~2-4 s); beds are in units of a, so one serves
    every profile (all profiles share L/a and W/a, which the check below would refuse otherwise)."""
    from solver.particles.bed import generate, load_bed_config
    from solver.cases import bed_config_overrides, load_cases, load_profiles
    from solver.contract.files import write_netcdf

    d = tmp_path_factory.mktemp("beds")
    prof = load_profiles()["quick"]
    out = {}
    for name, case in load_cases().items():
        key = (case["bed_seed"], case["extra_layers"])
        if key not in out:
            path = d / f"seed{key[0]}_layers{key[1]}.nc"
            write_netcdf(generate(load_bed_config(bed_config_overrides(case, prof)), progress=False), path)
            with xr.open_dataset(path) as ds:
                out[key] = (str(path), float(ds.attrs["bed_height"]), ds.sizes["sphere"])
    return out


def test_every_case_is_accepted_at_every_profile(beds):
    from solver.cases import case_scene, load_cases, load_profiles
    from solver.errors import SceneError
    from solver.scene import load_scene

    paper = yaml.safe_load(open(ROOT / "config" / "paper_numbers.yaml"))
    dom = paper["domain"]
    refused = []
    cases = load_cases()
    for profile in load_profiles():
        for name, case in cases.items():
            path, h, n = beds[(case["bed_seed"], case["extra_layers"])]
            try:
                scene = load_scene(case_scene(name, profile, path, h))
            except SceneError as exc:
                refused.append(f"{name}@{profile}: {exc}")
                continue
            if profile == "paper" and case["extra_layers"] == 0:
                a = scene["particles"]["radius"]
                assert a == paper["numerics"]["radius_lattice_spacings"]
                assert scene["fluid"]["nu"] == paper["numerics"]["nu_lattice"]
                d = scene["domain"]
                # the paper's 20a x 10a x 20a = 120 x 60 x 120 lattice, 286 spheres of which 44 fixed
                assert (d["nx"], d["ny"], d["nz"]) == (dom["L_over_a"] * a, dom["W_over_a"] * a, dom["H_over_a"] * a)
                assert n == dom["spheres_total"]
    assert not refused, "\n".join(refused)
    assert len(cases) >= 52


# one case of each kind that changes what the step computes or how fast the walls move:
# the reference case, the bed variants, no lubrication, infinite friction, the lighter spheres,
# and the slowest and fastest Reynolds numbers (the Mach and step-count extremes)
KINDS = ["B", "B2", "B_plus", "B_minus", "C_nlub", "C_muinf", "S_Re0p12_rr3_th0p2", "R_th0p15_Re0p02",
         "R_th0p15_Re0p6"]


@pytest.mark.slow
def test_paper_profile_runs_from_the_command_line(tmp_path, beds):
    """A few steps of each kind of case at the paper's settings through `python -m solver case`
    (9 cases x ~10 s): the dataset is complete and the spheres were moved by the flow."""
    from solver.cases import load_cases

    cases = load_cases()
    missing = [k for k in KINDS if k not in cases]
    assert not missing, f"cases.yaml lacks {missing}"
    for name in KINDS:
        c = cases[name]
        out = tmp_path / f"{name}.nc"
        r = subprocess.run([sys.executable, "-m", "solver", "case", name, "--profile", "paper", "-o", str(out),
                            "--bed", beds[(c["bed_seed"], c["extra_layers"])][0], "--no-progress",
                            "--set", "run.steps=4", "--set", "output.interval=2",
                            "--set", "diagnostics.average_from=2"],
                           cwd=ROOT, capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, f"{name}: {r.stderr[-2000:]}"
        with xr.open_dataset(out) as ds:
            assert ds.sizes["time"] >= 2 and ds.attrs["profile"] == "paper"
            assert float(abs(ds.force.isel(time=-1)).max()) > 0
