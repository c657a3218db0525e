"""Bed generation (paper Sec. II): monolayer packing, pour to rest, statistics."""
import math

import numpy as np
import pytest

from solver.particles.bed import generate, load_bed_config, monolayer, statistics
from solver.particles.neighbours import min_gap
from solver.errors import SceneError


def test_monolayer_reaches_sigma_0p7_without_overlap():
    """44 unit discs on 20 x 10 (sigma = 0.691), beyond the ~0.55 where random sequential
    addition jams; periodic distances all >= 2."""
    for seed in range(3):
        p = monolayer(44, 20.0, 10.0, np.random.default_rng(seed))
        d = p[:, None, :] - p[None, :, :]
        d -= np.array([20.0, 10.0]) * np.round(d / [20.0, 10.0])
        r = np.sqrt((d**2).sum(-1)) + 10 * np.eye(44)
        assert r.min() >= 2.0 - 1e-12
        assert abs(44 * math.pi / 200 - 0.7) < 0.02


def _bed(seed, *sets):
    return generate(load_bed_config([f"seed={seed}", *sets]), progress=False)


@pytest.fixture(scope="module")
def beds():
    return [_bed(s) for s in (1, 2)]


def test_bed_counts_rest_and_no_overlap(beds):
    for ds in beds:
        fixed = ds.fixed.values.astype(bool)
        assert fixed.sum() == 44 and (~fixed).sum() == 242
        assert abs(ds.attrs["sigma"] - 0.7) < 0.02
        x = np.column_stack([ds.x, ds.y, ds.z])
        assert np.allclose(x[fixed, 2], 1.0)  # the monolayer touches the wall
        assert min_gap(x, fixed, 1.0, (20.0, 10.0, np.inf)) > -1e-9
        assert 8.0 < ds.attrs["bed_height"] < 11.0  # 'bed about 10a deep'
        for name in ("x", "y", "z", "fixed"):
            assert ds[name].attrs["units"] and ds[name].attrs["long_name"]


def test_independent_seeds_give_independent_beds(beds):
    assert not np.allclose(beds[0].z.values, beds[1].z.values)
    again = _bed(1)
    assert np.array_equal(again.z.values, beds[0].z.values)  # the seed makes the bed


def test_bed_volume_fraction_matches_the_paper(beds):
    """The paper's overall solids fraction phi ~ 0.52 (Sec. II; tolerance 0.03, the issue's),
    read as the solids volume over the bed's envelope, from the wall to the top of the highest
    sphere (measured 0.52-0.53). Up to the mean top surface instead, the same beds give
    0.57-0.59: the paper does not define the volume, and that reading would not reproduce it."""
    for ds in beds:
        assert abs(ds.attrs["phi_envelope"] - 0.52) < 0.03, ds.attrs["phi_envelope"]
        assert ds.attrs["phi"] > ds.attrs["phi_envelope"]


def test_one_layer_more_or_less():
    cfg = load_bed_config(["extra_layers=1"])
    from solver.particles.bed import n_mobile

    assert n_mobile(cfg) == 286 and n_mobile(load_bed_config(["extra_layers=-1"])) == 198
    with pytest.raises(SceneError, match="extra_layers"):
        load_bed_config(["extra_layers=-6"])
    with pytest.raises(SceneError, match="sigma"):
        load_bed_config(["n_fixed=60"])


def test_statistics_of_a_known_arrangement():
    """Two layers on a square lattice: the top 4 at z = 3 give h = 3, z_rms = 0."""
    xy = np.array([[1, 1], [3, 1], [1, 3], [3, 3]], float)
    x = np.vstack([np.column_stack([xy, np.ones(4)]), np.column_stack([xy, 3 * np.ones(4)])])
    fixed = np.array([True] * 4 + [False] * 4)
    st = statistics(x, fixed, 4.0, 4.0, n_top=4)
    assert st["bed_height"] == 3.0 and st["z_rms"] == 0.0
    assert st["sigma"] == pytest.approx(4 * math.pi / 16)
    assert st["phi"] == pytest.approx(8 * 4 / 3 * math.pi / (16 * 4))
    assert st["phi_envelope"] == st["phi"]  # a flat top: both depths are 4
