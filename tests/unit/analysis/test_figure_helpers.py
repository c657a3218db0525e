"""What the redrawn figures rest on: the four speed classes of Fig. 3's caption, Fig. 4's samples
spread over the averaging window, Fig. 17's bins spanning every PDF."""
import numpy as np
import xarray as xr
import yaml

from analysis.figures.fig03_realizations_ABC import speed_class
from analysis.figures.fig04_particle_velocity_vs_z import realization_samples
from analysis.figures.fig17_force_pdfs import common_bins


def test_four_speed_classes_as_the_caption():
    """red |u_p| >= 0.1 gamma0 a; yellow 0.1 > . >= 0.01; green 0.01 > . >= 0.001; blue below."""
    s = np.array([0.5, 0.1, 0.0999, 0.01, 0.00999, 0.001, 0.000999, 0.0])
    assert list(speed_class(s)) == ["red", "red", "yellow", "yellow", "green", "green", "blue", "blue"]


def test_realizations_spread_over_the_window():
    t = np.arange(0, 100, 10)
    ds = xr.Dataset(coords={"time": t}, attrs={"scene": yaml.safe_dump({"diagnostics": {"average_from": 40}})})
    i = realization_samples(ds)
    # first, middle (index 2.5 of the six rounds to even) and last sample of the window: not the last three
    assert list(t[i]) == [40, 60, 90]


def test_bins_span_every_pdf():
    rng = np.random.default_rng(0)
    narrow, wide = rng.normal(0, 0.1, 5000), rng.normal(1, 2.0, 5000)
    b = common_bins([narrow, wide])
    for v in (narrow, wide):
        assert b[0] <= np.percentile(v, 0.1) and b[-1] >= np.percentile(v, 99.9)
