"""solver/run/recorder.py and dataset.py: what a run records, laid out by the contract."""
import numpy as np
import pytest

from solver.contract.layout import problems
from solver.coupling.stepper import Stepper
from solver.run.dataset import series_dataset
from solver.run.recorder import Recorder
from solver.scene import load_scene


def _two_spheres():
    return load_scene("sphere_shear", [
        "diagnostics.profiles=true",
        "particles.spheres=[{kind: fixed, position: [10, 20, 10]}, {kind: free, position: [30, 20, 30],"
        " velocity: [0.003, 0.0, 0.004]}]"])


def test_kinetic_energy_is_averaged_over_the_mobile_spheres():
    """kp_mean (the k* numerator, Fig. 5 caption) is |u_p|^2 / 2 averaged over the free spheres:
    the fixed sphere at rest does not dilute it."""
    st = Stepper(_two_spheres())
    rec = Recorder(st, st.scene)
    rec.sample()
    assert rec.series["kp"][0] == pytest.approx(0.5 * (0.003**2 + 0.004**2))
    assert rec.series["t"] == [0] and rec.series["ncoll"] == [0]


def test_the_series_dataset_keeps_to_the_contract():
    st = Stepper(_two_spheres())
    rec = Recorder(st, st.scene)
    rec.sample()
    st(2, residual=True)
    rec.sample()
    rec.snapshot()
    ds = series_dataset(rec)
    assert [p for p in problems(ds) if "attribute" not in p] == []  # attributes come with the run's finish
    assert ds.sizes["time"] == 2 and list(ds.kind.values) == [0, 2] and list(ds.fixed.values) == [1, 0]
    assert np.isnan(ds.no_slip_residual.values[0]) and ds.no_slip_residual.values[1] >= 0
