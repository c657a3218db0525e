"""The dataset contract (config/schema/dataset.contract.yaml): what the solver writes keeps to
it, and a dataset that departs from it is refused with the variable named."""
import numpy as np
import pytest

from solver.contract.layout import contract, problems, require, variable
from tests.conftest import run_shipped


@pytest.fixture(scope="module")
def couette():
    return run_shipped("couette", "run.steps=200", "output.fields=true")


def test_a_run_keeps_to_the_contract(couette):
    assert problems(couette) == []
    assert couette.ux_mean.attrs["units"] == contract()["variables"]["ux_mean"]["units"]
    assert set(couette.data_vars) >= {"ux", "uy", "uz", "rho", "mass", "wall_time"}


def test_departures_are_named(couette):
    bad = couette.copy()
    bad["ux_mean"].attrs["units"] = "m/s"
    bad["extra"] = bad["mass"] * 2
    found = problems(bad.drop_vars("uz"))
    assert any("'ux_mean' has units 'm/s'" in p for p in found)
    assert any("'extra' is not in the contract" in p for p in found)
    assert any("'uz' is missing (group fields" in p for p in found)
    with pytest.raises(ValueError, match="dataset contract"):
        require(bad)


def test_variables_are_built_from_the_contract():
    v = variable("k_star", np.zeros(3))
    assert v.dims == ("time",) and v.attrs["units"] == "1" and "(a gamma0)^2" in v.attrs["long_name"]
    with pytest.raises(KeyError, match="not a run dataset variable"):
        variable("velocity_of_light", 1.0)
    assert variable("x", np.zeros(4), "bed").attrs["units"] == "a"  # bed datasets measure in radii
