"""The stepper: a scene builds the operators it names and nothing else, in the paper's order,
and the timing hooks time that same step."""
import numpy as np

from solver.coupling import operators as op
from solver.coupling.stepper import Stepper
from solver.scene import load_scene



def _names(st):
    return [o.name for o in st.operators]


def test_a_scene_builds_only_the_models_it_names():
    """A fluid-only scene allocates no force field, surface points or sphere arrays; a sphere
    scene without lubrication or collisions has neither operator, and no lubrication force."""
    st = Stepper(load_scene("couette"))
    assert st.spheres is None and st.ibm is None and st.fluid.force_mode == "none" and st.fluid.field.size == 3
    assert st.models == ["fluid", "walls"] and _names(st) == ["fluid"]
    st = Stepper(load_scene("sphere_shear"))
    assert st.models == ["fluid", "walls", "free spheres"]
    assert _names(st) == ["immersed boundary", "fluid", "Newton-Euler", "motion"]
    assert not any(isinstance(o, (op.Lubrication, op.Collisions)) for o in st.operators)
    assert st.fluid.field.shape == (3, 40, 40, 40)


def _pair_scene(lubrication: bool):
    """Two free spheres approaching each other between walls, collisions on."""
    sets = ["particles.collisions.enabled=true", f"particles.lubrication.enabled={str(lubrication).lower()}",
            "particles.spheres=[{kind: free, position: [12, 20, 20], velocity: [0.002, 0, 0]},"
            " {kind: free, position: [21, 20, 20], velocity: [-0.002, 0, 0]}]", "run.steps=40"]
    return load_scene("sphere_shear", sets)


def test_lubrication_and_collisions_run_after_newton_euler_and_share_the_pairs():
    """With both models on, the order is the paper's (Sec. III): forcing, fluid, Newton-Euler,
    lubrication, event-driven motion; the lubrication's pair list is handed to the collisions of
    the same step and dropped after it (a stale list would miss contacts of the next positions)."""
    st = Stepper(_pair_scene(True))
    assert _names(st) == ["immersed boundary", "fluid", "Newton-Euler", "lubrication", "collisions"]
    assert st.models[-2:] == ["collisions", "lubrication"]
    st(5)
    assert st.state.pairs is None
    gap = np.linalg.norm(st.spheres.x[1] - st.spheres.x[0]) - 2 * st.spheres.a
    assert gap > 0  # never overlapping


def test_timed_hooks_run_the_same_step():
    """Stepper.timed runs the step the loop runs, operator by operator: from the same start, n
    timed steps and n plain steps leave the same state, bit for bit."""
    a, b = Stepper(_pair_scene(True)), Stepper(_pair_scene(True))
    a(6)
    times = b.timed(6)
    assert set(times) == set(_names(b)) and all(t >= 0 for t in times.values())
    assert np.array_equal(a.spheres.x, b.spheres.x) and np.array_equal(a.fluid.h, b.fluid.h)
    assert a.time == b.time == 6
