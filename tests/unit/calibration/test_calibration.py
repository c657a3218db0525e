"""solver/calibration: the measurement of the hydrodynamic radius (Ladd 1994) and the table that
scenes read."""
import pytest

from solver.config.settings import Forcing

PLAIN = Forcing.from_section()  # the scene schema's default forcing (three plain passes)


def test_hydrodynamic_radius_is_a_little_larger_than_the_input_radius():
    """Ladd's calibration at the paper's resolution (a_g = 5.6 in a 24^3 periodic box, nu = 0.1):
    at steady state the force the boundary exerts balances the body force on the box (within
    0.5%), and the hydrodynamic radius exceeds a_g by at most half a lattice spacing (paper
    Sec. III; measured 0.44; at a_g = 3 it is 0.51)."""
    from solver.calibration.measure import measure

    m = measure(5.6, 24, 0.1, "float64", Forcing.from_section())
    assert abs(m["drag_ibm_over_fLcube"] - 1) < 5e-3
    assert 0.0 < m["a"] - m["a_g"] <= 0.5


def test_calibration_table_lookup_and_refusal():
    from solver.calibration.table import a_g_for
    from solver.errors import SceneError

    assert 5.4 < a_g_for(6.0, 0.1, "float64", PLAIN) < 5.6  # committed table: a = 6 needs a_g ~ 5.56
    assert a_g_for(3.0, 0.1, "float64", PLAIN) < a_g_for(4.5, 0.1, "float64", PLAIN) < a_g_for(6.0, 0.1, "float64", PLAIN)
    with pytest.raises(SceneError, match="python -m solver calibrate --a 6.0 --nu 0.05"):
        a_g_for(6.0, 0.05, "float64", PLAIN)
    with pytest.raises(SceneError, match="outside the calibration table"):
        a_g_for(8.0, 0.1, "float64", PLAIN)
