"""Each CUDA kernel against its CPU counterpart, and a short coupled bed on both backends.

Bounds (float64): the stream-collide of both backends is emitted from the one cell of
solver/backends/kernels/trt.py, the same operations in the same order, but the CPU's compiler
contracts products and sums into fused multiply-adds (fastmath 'contract') and the simulator does
not: a few ulp of populations of order 1e-2 (2e-18 each) per step, three steps, so 2e-17 absolute
(measured 1.7e-18). The moments kernels sum in the same order: 1e-15. The immersed boundary's spreading
adds with atomics in an order that varies (solver/backends/cuda/ibm.py): the spread field and the
forces agree to 1e-12 relative. A coupled run carries these round-off differences through the
collisions and lubrication of a few steps: 1e-12 in positions and velocities (measured: below
1e-17 and 1e-18)."""
import numpy as np
import pytest
from numba import cuda

from solver.backends.cuda.fluid import wrap
from solver.config.settings import Forcing
from solver.coupling.stepper import Stepper
from solver.fluid import Fluid
from solver.ibm import SphereBoundary
from solver.run.loop import run_scene
from solver.scene import load_scene


def _fluids(z_periodic, force, dtype="float64", seed=1):
    """The same random state on both backends, a few steps on."""
    rng = np.random.default_rng(seed)
    nx, ny, nz = 6, 5, 7
    rho = 1 + 0.01 * rng.random((nz, ny, nx))
    u = 0.02 * (rng.random((3, nz, ny, nx)) - 0.5)
    field = 1e-4 * (rng.random((3, nz, ny, nx)) - 0.5)
    out = []
    for b in ("cpu", "cuda"):
        fl = Fluid((nx, ny, nz), 0.1, dtype=dtype, z_periodic=z_periodic, wall_velocity_top=(0.02, -0.01),
                   wall_velocity_bottom=(-0.01, 0.0), body_force=(1e-5, 2e-6, 0.0) if force != "none" else None,
                   force_field=force == "field", backend=b)
        fl.initialize(rho, u)
        if force == "field":
            fl.backend.copy_into(fl.field, field)
        fl.step(3)
        out.append(fl)
    return out


@pytest.mark.parametrize("z_periodic", [True, False])
@pytest.mark.parametrize("force", ["none", "uniform", "field"])
def test_fluid_step_moments_and_mass_match_the_cpu(z_periodic, force):
    cpu, gpu = _fluids(z_periodic, force)
    assert np.abs(cpu.populations() - gpu.populations()).max() < 2e-17
    (r0, u0), (r1, u1) = cpu.macroscopic(), gpu.macroscopic()
    assert np.abs(r0 - r1).max() < 1e-15 and np.abs(u0 - u1).max() < 1e-15
    assert gpu.mass() == pytest.approx(cpu.mass(), rel=1e-15)


@pytest.mark.parametrize("with_solid", [False, True])
def test_a_sample_reduced_on_the_device_matches_the_cpu(with_solid):
    """What a run records of the fluid (Fluid.sample: mass, energy, largest speed, momentum, plane
    means, the interstitial mean outside a solid mask) and the mid-plane snapshot, reduced on the
    device (cuda/reduce.py: a block per plane, a tree) against the CPU's numpy sums of the same
    state. The sums run over 30 cells a plane and 210 in all, in another order: a few ulp of the
    sums, 1e-13 relative; the largest speed and the plane gathered are exact copies of values
    whose moments agree to 1e-15 (test above)."""
    cpu, gpu = _fluids(False, "field")
    solid = None
    if with_solid:
        solid = (np.random.default_rng(3).random((cpu.nz, cpu.ny, cpu.nx)) < 0.3).astype(np.uint8)
        solid[2] = 1  # a plane without liquid: NaN on both
    a, b = cpu.sample(solid), gpu.sample(solid)
    assert sorted(a) == sorted(b)
    for k in a:
        x, y = np.asarray(a[k]), np.asarray(b[k])
        assert x.shape == y.shape and np.array_equal(np.isnan(x), np.isnan(y)), k
        ok = ~np.isnan(x)
        assert np.allclose(y[ok], x[ok], rtol=1e-13, atol=1e-15 * max(1.0, np.abs(x[ok]).max(initial=0))), k
    assert with_solid == ("ux_interstitial" in b) and (not with_solid or np.isnan(b["ux_interstitial"][2]))
    assert b["mass"] == pytest.approx(gpu.mass(), rel=1e-15)
    for (r0, u0), (r1, u1) in [(cpu.y_plane(2), gpu.y_plane(2))]:
        assert r1.shape == (cpu.nz, cpu.nx) and u1.shape == (3, cpu.nz, cpu.nx)
        assert np.abs(r1 - r0).max() < 1e-15 and np.abs(u1 - u0).max() < 1e-15


def test_the_device_sample_lets_a_nan_through():
    """A NaN velocity anywhere makes the sampled largest speed NaN on the device, as numpy's max
    does on the CPU (the tree's comparisons would otherwise drop it)."""
    _, gpu = _fluids(False, "none")
    rho, u = gpu.macroscopic()
    u[1, 3, 2, 4] = np.nan
    B = gpu.backend
    out = B.sample(gpu.h, B.to_device(rho), B.to_device(u), None)
    assert np.isnan(out["umax"]) and np.isfinite(out["rho_z"]).all()


def test_float32_populations_match_within_float32_round_off():
    """float32 lattices: both backends compute the emitted cell in float32, the CPU's products and
    sums contracted into fused multiply-adds: a few float32 ulp of the populations (9.3e-10 at
    1e-2) over three steps, 5e-9 absolute (measured 9.3e-10, one ulp)."""
    cpu, gpu = _fluids(False, "field", "float32")
    assert gpu.populations().dtype == np.float32
    assert np.abs(cpu.populations().astype(float) - gpu.populations()).max() < 5e-9


def test_stability_guard_counts_the_same_cells():
    cpu, gpu = _fluids(False, "none")
    for fl in (cpu, gpu):
        fl.check_stability(0.5)  # no refusal
    assert gpu.backend.stability(*gpu._moments(), 1e-3) == cpu.backend.stability(*cpu._moments(), 1e-3) > 0


@pytest.mark.parametrize("section", [{"iterations": 2}, {"iterations": 1, "scaling": "row_sum"}],
                         ids=["2-plain-passes", "row-sum"])
def test_immersed_boundary_forcing_matches_the_cpu(section):
    """Two spheres near a moving wall, translating and rotating, one with its support on the
    bottom wall and one across the periodic x boundary: force, torque, no-slip residual and the
    spread field on the CPU (its blocks), on the GPU's own forcing step (cuda/forcing.py: a block
    per sphere, its totals summed in a tree) and on the GPU's point-by-point kernels, over two
    steps (the second clears what the first spread, through the other of the device step's two
    masks; the coupled runs below go on for four)."""
    res = []
    for b, blocks in (("cpu", True), ("cuda", True), ("cuda", False)):
        fl = Fluid((12, 10, 12), 0.1, wall_velocity_top=(0.02, 0.0), force_field=True, backend=b)
        ib = SphereBoundary(2.6, Forcing.from_section(section), blocks=blocks)
        x = np.array([[5.3, 4.9, 3.2], [11.1, 5.5, 8.4]])
        v = np.array([[0.004, -0.002, 0.001], [-0.003, 0.0, 0.002]])
        w = np.array([[0.0, 0.001, -0.0005], [0.0005, 0.0, 0.001]])
        for _ in range(2):
            F, T, r = ib.force(fl, x, v, w)
            fl.step()
        assert ib.backend_step == blocks
        res.append((F, T, r, fl.backend.to_host(fl.field).copy()))
    F0, T0, r0, f0 = res[0]
    for F1, T1, r1, f1 in res[1:]:
        assert np.allclose(F1, F0, rtol=1e-12, atol=0) and np.allclose(T1, T0, rtol=1e-12, atol=0)
        assert r1 == pytest.approx(r0, rel=1e-12)
        assert np.abs(f1 - f0).max() < 1e-12 * np.abs(f0).max()


def test_the_device_forcing_clears_what_a_sphere_left_when_it_moved():
    """The device's forcing step scans only the planes that this step's supports or the previous
    step's can reach (cuda/forcing.py: DeviceForcing.planes). A sphere that jumps 8 nodes down
    between two forcings leaves its old support outside the planes of its new one; the old must
    still be cleared, so the spread field after the second forcing equals the CPU's (1e-12
    relative, the atomics' bound above) and is zero where only the old support was, and the top
    of the grid, which neither reaches, is not scanned. A third forcing, back up, spreads its
    volumes (row-sum scaling) into the field the first used, which the second must have cleared."""
    res = []
    for b in ("cpu", "cuda"):
        fl = Fluid((10, 8, 28), 0.1, wall_velocity_top=(0.02, 0.0), force_field=True, backend=b)
        ib = SphereBoundary(2.6, Forcing.from_section({"iterations": 1, "scaling": "row_sum"}), blocks=True)
        v, w = np.array([[0.003, -0.001, 0.0]]), np.array([[0.0, 0.001, 0.0]])
        out = []
        for z in (14.3, 6.2, 11.0):
            F, T, _ = ib.force(fl, np.array([[5.1, 4.2, z]]), v, w)
            fl.step()
            out.append((fl.backend.to_host(fl.field).copy(), F, T))
        res.append(out)
        if b == "cuda":
            assert ib.step.planes(np.array([[5.1, 4.2, 6.2]]), 28, False)[1] < 27  # the top is not scanned
    (f0, _, _), (f1, _, _) = res[0][1], res[1][1]  # after the jump down
    assert np.abs(f1 - f0).max() < 1e-12 * np.abs(f0).max()
    assert np.abs(f1[:, 12:18]).max() == 0.0 and np.abs(f1[:, 5:8]).max() > 0.0
    (f0, F0, T0), (f1, F1, T1) = res[0][2], res[1][2]  # and back up: forces from clean row sums
    assert np.abs(f1 - f0).max() < 1e-12 * np.abs(f0).max()
    assert np.allclose(F1, F0, rtol=1e-12, atol=0) and np.allclose(T1, T0, rtol=1e-12, atol=0)


# two free spheres close to a fixed one and to each other, between walls: collisions and
# lubrication (saturated early, so the spheres do collide within the run) within a few steps
BED = ["domain.nx=12", "domain.ny=12", "domain.nz=16", "particles.radius=3.0", "particles.gravity=[0, 0, -2e-5]",
       "walls.bottom.velocity=[0.0, 0.0]", "walls.top.velocity=[0.01, 0.0]", "initial.kind=shear",
       "particles.collisions.enabled=true", "particles.lubrication.enabled=true", "particles.lubrication.delta=0.1",
       "particles.lubrication.eps=0.05", "particles.ibm.iterations=1", "particles.ibm.scaling=row_sum",
       "particles.spheres=[{kind: fixed, position: [6, 6, 3]}, {kind: free, position: [6, 6, 9.05], velocity: [0, 0, -0.05]},"
       " {kind: free, position: [11, 9.4, 9.05], velocity: [-0.03, -0.02, 0]}]"]


def test_a_coupled_bed_gives_the_same_trajectories():
    out = {}
    for b in ("cpu", "cuda"):
        st = Stepper(load_scene("sphere_shear", BED + ["run.steps=4", f"run.backend={b}"]))
        collisions = 0
        for _ in range(4):
            st(1)
            collisions += st.n_collisions
        out[b] = (st.spheres.x.copy(), st.spheres.v.copy(), st.spheres.w.copy(), collisions)
    (x0, v0, w0, n0), (x1, v1, w1, n1) = out["cpu"], out["cuda"]
    assert n0 == n1 > 0  # the run does collide
    assert np.abs(x1 - x0).max() < 1e-12 and np.abs(v1 - v0).max() < 1e-12 and np.abs(w1 - w0).max() < 1e-12


def test_a_restarted_cuda_run_equals_the_uninterrupted_one(tmp_path):
    """The checkpoint carries the GPU's populations to the host and back: a run resumed from its
    checkpoint at step 2 ends where the uninterrupted run ended, within the atomics' round-off."""
    scene = load_scene("sphere_shear", BED + ["run.steps=4", "output.interval=2", "checkpoint.interval=2",
                                              "run.backend=cuda"])
    cp = tmp_path / "run.ckpt"
    full = run_scene(scene, progress=False, checkpoint_path=cp)  # leaves the checkpoint of step 2
    assert cp.exists()
    resumed = run_scene(scene, progress=False, checkpoint_path=cp)
    for name in ("position", "velocity", "force", "ux_mean"):
        assert np.abs(resumed[name].values - full[name].values).max() <= 1e-12 * max(1.0, np.abs(full[name].values).max())


def test_the_bench_measures_on_the_cuda_backend():
    """The bench's device paths run (tiny sizes: the simulator is slow); the numbers mean nothing here."""
    from solver import bench
    from solver.backends import get_backend

    assert bench.device_bandwidth(get_backend("cuda"), nbytes=8 * 2048, repeats=1) > 0
    assert bench.fluid_mlups("float64", (6, 5, 7), "cuda", steps=3, warmup=1) > 0


@cuda.jit
def _apply_wrap(i, n, out):
    k = cuda.grid(1)
    if k < i.shape[0]:
        out[k] = wrap(i[k], n)


def test_the_periodic_wrap_is_the_modulo_over_the_range_it_serves():
    """wrap(i, n) replaces i % n in every neighbour and support access: equal to it for every
    index from one period below to one period above (a lattice neighbour is one node out, a
    support node at most the sphere's radius plus two nodes, and sphere centres are wrapped into
    the box each step: solver/particles/spheres.py), on grids of odd and even size."""
    for n in (1, 4, 7, 120):
        i = np.arange(-n, 2 * n, dtype=np.int64)
        out = np.zeros_like(i)
        _apply_wrap[(i.size + 63) // 64, 64](i, n, out)
        np.testing.assert_array_equal(out, i % n)
