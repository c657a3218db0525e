"""Bad scenes are refused before any step, with a message naming the key and what is allowed."""
import pytest

from solver.errors import SceneError
from solver.config.overrides import parse_override
from solver.scene import load_scene, scene_info


def refused(*overrides, base="couette"):
    with pytest.raises(SceneError) as exc:
        load_scene(base, list(overrides))
    return " | ".join(exc.value.problems)


def test_shipped_scenes_are_valid():
    for name in ("couette", "poiseuille", "taylor_green"):
        scene = load_scene(name)
        assert scene["limits"]["mach_max"] == 0.3  # defaults filled from the schema


def test_unknown_key_is_named_with_the_allowed_ones():
    msg = refused("fluid.viscosity=0.1")
    assert "unknown key 'fluid.viscosity'" in msg and "nu" in msg and "collision" in msg
    assert "unknown key 'solver'" in refused("solver.x=1")


def test_wrong_type_and_enum():
    assert "'fluid.nu' must be of type number, got 'abc'" in refused("fluid.nu=abc")
    msg = refused("fluid.collision=mrt")
    assert "'fluid.collision'" in msg and "trt, bgk" in msg
    assert "'domain.nx' must be of type integer" in refused("domain.nx=4.5")


def test_out_of_range_values():
    assert "'fluid.nu' = -0.1 is out of range; allowed: number > 0" in refused("fluid.nu=-0.1")
    assert "'domain.nz'" in refused("domain.nz=1")
    assert "'walls.top.velocity' must be a list of 2 to 2 items" in refused("walls.top.velocity=[0.1, 0, 0]")


def test_missing_key():
    with pytest.raises(SceneError) as exc:
        load_scene({"name": "x", "domain": {"nx": 2, "ny": 2, "nz": 4}, "run": {"steps": 1}})
    assert "missing key 'fluid'" in str(exc.value)


def test_tau_too_close_to_half_is_refused():
    msg = refused("fluid.nu=0.001")
    assert "tau = 0.503" in msg and "limits.tau_min" in msg and "fluid.nu >" in msg
    # tau <= 1/2 can never be allowed, not even by lowering the limit
    assert "'limits.tau_min'" in refused("limits.tau_min=0.5")


def test_mach_limit():
    msg = refused("walls.top.velocity=[0.2, 0.0]")
    assert "expected Mach number 0.346 (top wall speed)" in msg and "limits.mach_max" in msg
    # a periodic box under a body force accelerates without bound
    assert "free acceleration" in refused("body_force=[1e-4, 0, 0]", "run.steps=100000", base="taylor_green")
    assert "Poiseuille" in refused("body_force=[1e-3, 0, 0]", base="poiseuille")


def test_all_problems_are_reported_together():
    with pytest.raises(SceneError) as exc:
        load_scene("couette", ["fluid.viscosity=1", "domain.nx=0"])
    assert len(exc.value.problems) == 2


def test_overrides_parse_as_yaml():
    assert parse_override("a.b=[1, 2]") == ("a.b", [1, 2])
    assert parse_override("a=true") == ("a", True)
    with pytest.raises(SceneError):
        parse_override("novalue")


def test_scene_info():
    info = scene_info(load_scene("couette"))
    assert info.tau == pytest.approx(0.8)
    assert info.cells == 4 * 4 * 32
    assert info.mach_expected == pytest.approx(0.02 * 3**0.5)


def test_exponent_floats_are_numbers():
    assert parse_override("fluid.nu=3e-5") == ("fluid.nu", 3e-5)
    assert parse_override("x=1E3") == ("x", 1000.0)


def test_spheres_through_walls_or_each_other_are_refused():
    """A fixed sphere may touch the bottom wall (z = a) but not cross it; spheres may touch
    but not overlap (their centres at least 2a apart)."""
    assert load_scene("sphere_wall_shear")["particles"]["spheres"][0]["position"][2] == 4.0
    msg = refused("particles.spheres.0.position=[20.0, 20.0, 3.9]", base="sphere_wall_shear")
    assert "'particles.spheres[0].position' z = 3.9 puts the sphere through a wall" in msg and "4 <= z <= 36" in msg
    two = "particles.spheres=[{position: [10.0, 10.0, 10.0]}, {position: [17.9, 10.0, 10.0]}]"
    assert "overlap" in refused(two, base="sphere_shear")
    load_scene("sphere_shear", [two.replace("17.9", "18.0")])
    # across the periodic boundary too
    assert "overlap" in refused("particles.spheres=[{position: [1.0, 10.0, 10.0]}, {position: [38.0, 10.0, 10.0]}]",
                                base="sphere_shear")


def test_light_free_spheres_and_missing_calibration_are_refused():
    # the measured envelope's smallest ratio (config/envelope.yaml; tests/unit/test_envelope.py)
    msg = refused("particles.density_ratio=0.9", base="sphere_shear")
    assert "'particles.density_ratio' = 0.9" in msg and "allowed: >=" in msg and "stability map" in msg
    msg = refused("fluid.nu=0.05", base="sphere_shear")
    assert "'particles.radius'" in msg and "python -m solver calibrate --a 4.0 --nu 0.05" in msg
    msg = refused("particles.ibm.iterations=4", base="sphere_shear")
    assert "--iterations 4" in msg
    msg = refused("particles.ibm.iterations=2", "particles.ibm.scaling=row_sum", base="sphere_shear")
    assert "--iterations 2 --spacing 0.7 --scaling row_sum --fraction 0.9" in msg
    assert "'particles.ibm.fraction'" in refused("particles.ibm.fraction=1.5", base="sphere_shear")
    assert "unknown key 'particles.spheres.0.mass'" in refused("particles.spheres.0.mass=1", base="sphere_shear")
    assert "not an index" in refused("particles.spheres.3.kind=fixed", base="sphere_shear")


def test_sphere_speeds_enter_the_mach_check():
    info = scene_info(load_scene("sphere_settling"))
    assert info.mach_source == "Stokes settling velocity of the free spheres"
    msg = refused("particles.spheres.0.kind=prescribed", "particles.spheres.0.velocity=[0.6, 0, 0]", base="sphere_settling")
    assert "surface speed of particles.spheres[0]" in msg


def test_a_loaded_scene_is_read_only_and_implies_what_it_implies_once(tmp_path, monkeypatch):
    """load_scene validates once and freezes what it admitted: no value can be changed after the
    checks (at any depth), the expected speed and the relaxation are computed once, and the bed
    dataset is read once for the checks and the spheres alike."""
    import numpy as np
    import xarray as xr

    import solver.particles.layout as layout
    import solver.scene as scene_mod
    from solver.cases import case_scene
    from solver.particles.spheres import from_scene
    from solver.scene import scene_warnings

    bed = tmp_path / "bed.nc"
    xr.Dataset({"x": ("particle", [5.0, 10.0]), "y": ("particle", [5.0, 5.0]), "z": ("particle", [1.0, 3.5]),
                "fixed": ("particle", np.array([1, 0], dtype=np.int8))},
               attrs={"L_over_a": 20.0, "W_over_a": 10.0, "bed_height": 3.5}).to_netcdf(bed)
    reads, speeds = [], []
    real_read, real_speed = layout.read_bed, scene_mod.expected_speed
    for mod in (layout, scene_mod):
        monkeypatch.setattr(mod, "read_bed", lambda *a: reads.append(a) or real_read(*a))
    monkeypatch.setattr(scene_mod, "expected_speed", lambda s: speeds.append(1) or real_speed(s))

    scene = load_scene(case_scene("B", "smoke", str(bed), 3.5))
    assert scene_info(scene) is scene.info and scene.info.tau == pytest.approx(0.8)  # nu = 0.1
    scene_warnings(scene)
    x = from_scene(scene).x
    assert x.shape == (2, 3) and x[1, 2] == pytest.approx(3.5 * 3.0)
    assert len(reads) == 1 and len(speeds) == 1

    with pytest.raises(TypeError):
        scene["particles"]["radius"] = 4.0
    with pytest.raises(TypeError):
        scene["walls"]["top"]["velocity"][0] = 0.0  # lists are tuples
    with pytest.raises(AttributeError):
        scene.info = None
    with pytest.raises(ValueError):
        scene.bed.x[0, 0] = 1.0
    plain = scene.as_dict()
    plain["particles"]["radius"] = 4.0  # a plain copy, free to change
    assert scene["particles"]["radius"] == 3.0
    again = load_scene(scene)
    assert again == scene and again.info == scene.info and again is not scene


def test_a_case_opens_its_bed_once_and_a_rewritten_bed_is_read_again(tmp_path, monkeypatch, capsys):
    """`case` needs the bed's height before its scene exists and load_scene the bed's spheres: one
    opening of the file serves both (the read is kept per content of the file), and a bed written
    again under the same name is read again."""
    import numpy as np
    import xarray as xr

    import solver.particles.layout as layout
    from solver.cli import main

    def write(z_top):
        xr.Dataset({"x": ("particle", [5.0, 10.0]), "y": ("particle", [5.0, 5.0]), "z": ("particle", [1.0, z_top]),
                    "fixed": ("particle", np.array([1, 0], dtype=np.int8))},
                   attrs={"L_over_a": 20.0, "W_over_a": 10.0, "bed_height": z_top}).to_netcdf(bed)

    bed = tmp_path / "bed.nc"
    write(3.5)
    opened = []
    real = xr.open_dataset
    monkeypatch.setattr(layout.xr, "open_dataset", lambda *a, **k: opened.append(a[0]) or real(*a, **k))
    assert main(["case", "B", "--profile", "smoke", "--bed", str(bed), "--print-scene"]) == 0
    assert len(opened) == 1
    write(3.25)
    assert layout.read_bed(bed, 2.0).x[1, 2] == 6.5 and len(opened) == 2
