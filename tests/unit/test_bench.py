"""The bench's account of the coupled step (solver/bench.py::rung_step): every part the issue of
the immersed boundary's speed asks for, and parts that add up. Its numbers are timings, so only
their bookkeeping is checked here."""
import pytest

from solver.bench import rung_step, rungs_markdown, work_markdown
from solver.contract.files import write_netcdf
from solver.particles.bed import generate, load_bed_config


@pytest.fixture(scope="module")
def bed(tmp_path_factory):
    path = tmp_path_factory.mktemp("bench") / "bed.nc"
    write_netcdf(generate(load_bed_config(["seed=1"]), progress=False), path)
    return path


def test_a_rung_is_taken_apart_operator_by_operator_and_kernel_by_kernel(bed):
    r = rung_step(bed, "smoke", "cpu", steps=1, warmup=1)
    for key in ("fluid_step_s", "ibm_step_s", "particles_step_s", "coupled_step_s", "ibm_reference_step_s"):
        assert r[key] > 0, key
    assert r["coupled_step_s"] == pytest.approx(r["fluid_step_s"] + r["ibm_step_s"] + r["particles_step_s"])
    assert r["ibm_over_fluid"] == pytest.approx(r["ibm_step_s"] / r["fluid_step_s"])
    assert r["coupled_over_fluid"] == pytest.approx(r["coupled_step_s"] / r["fluid_step_s"])
    # the block kernels of one forcing pass, each timed once a step
    assert {"ibm_points", "ibm_prepare", "ibm_correct", "ibm_spread"} <= set(r["ibm_kernels_s"])
    assert set(r["particles_ops_s"]) == {"Newton-Euler", "lubrication", "collisions"}
    assert r["spheres"] == 286 and r["points"] == 286 * 155 and r["grid"] == [60, 30, 60]
    table = rungs_markdown({"rungs": {"smoke": r}})
    assert table.count("\n") == 2 and "| smoke (a = 3" in table
    # the work the forcing's kernels must do: the 3-point kernel's 27 support nodes a point, u* on
    # the rows the boxes cover (part of the grid, more than the 27 nodes of every point reach)
    wk = r["ibm_work"]
    assert wk["points"] == r["points"] and wk["support_terms"] == 27 * r["points"]
    assert wk["terms"]["ibm_spread"] == 3 * wk["support_terms"]
    assert 0 < wk["ustar_nodes"] < wk["fluid_nodes"] == 60 * 30 * 60
    assert set(r["ibm_ns_per_term"]) == set(wk["terms"])
    sp = r["ibm_prepare_split"]
    assert all(0 <= sp[k] <= 1 for k in ("ustar", "volumes", "clear"))
    assert work_markdown({"rungs": {"smoke": r}}).count("| smoke |") == 4
