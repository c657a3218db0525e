"""solver/contract/files.py: the one atomic writer. A writer that fails leaves the old file as it
was and no temporary behind; a finished write replaces the file whole."""
import numpy as np
import pytest
import xarray as xr

from solver.contract.files import atomic_write, stale_temporaries, write_csv, write_arrays, write_netcdf, write_text


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "out.txt"
    write_text("old", target)

    def half_then_fail(tmp):
        with open(tmp, "w") as fh:
            fh.write("half of the new")
        raise RuntimeError("killed")

    with pytest.raises(RuntimeError):
        atomic_write(target, half_then_fail)
    assert target.read_text() == "old"
    assert stale_temporaries(target) == [] and sorted(p.name for p in tmp_path.iterdir()) == ["out.txt"]


def test_netcdf_csv_and_arrays_round_trip(tmp_path):
    ds = xr.Dataset({"u": (("z",), np.linspace(0, 1, 5), {"units": "1", "long_name": "u"})})
    write_netcdf(ds, tmp_path / "sub" / "d.nc")  # the directory is made
    with xr.open_dataset(tmp_path / "sub" / "d.nc") as back:
        assert np.array_equal(back.u.values, ds.u.values) and back.u.attrs["units"] == "1"
    write_csv([{"a": 1, "b": "x"}, {"a": 2, "b": "y"}], tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text().splitlines() == ["a,b", "1,x", "2,y"]
    write_arrays({"h": np.arange(3)}, tmp_path / "c.ckpt")
    with np.load(tmp_path / "c.ckpt", allow_pickle=False) as z:
        assert np.array_equal(z["h"], np.arange(3))


def test_stale_temporaries_are_found(tmp_path):
    target = tmp_path / "run.ckpt"
    (tmp_path / ".run.ckpt.abc123.tmp").write_text("a killed save")
    assert [p.name for p in stale_temporaries(target)] == [".run.ckpt.abc123.tmp"]
