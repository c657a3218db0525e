"""solver/config: the enumerations agree with the schema, every default is written once (in the
scene schema), schemas that name a scene section refer to it, and refusals name the key."""
import pytest

from solver.cases import PHYSICS_KEYS, load_cases, load_profiles
from solver.config import enums
from solver.config.paths import CASES
from solver.config.schema import default_of, load_schema, section_defaults, subschema, validated_file
from solver.config.settings import Forcing
from solver.yamlio import read_yaml_file
from solver.errors import SceneError


@pytest.mark.parametrize("enum, key", [
    (enums.DeltaKernel, "particles.ibm.kernel"), (enums.Scaling, "particles.ibm.scaling"),
    (enums.Collision, "fluid.collision"), (enums.FluidDtype, "fluid.dtype"), (enums.Backend, "run.backend"),
])
def test_enums_list_what_the_scene_schema_allows(enum, key):
    assert enums.values(enum) == subschema(key)["enum"]


def test_the_workflow_offers_the_scene_backends():
    wf = load_schema("workflow.schema.yaml")["properties"]["backend"]["enum"]
    assert wf == enums.values(enums.Backend) == subschema("run.backend")["enum"]


def test_sphere_kinds_match_the_schema_and_the_stored_integers():
    kinds = load_schema()["properties"]["particles"]["properties"]["spheres"]["items"]["properties"]["kind"]["enum"]
    assert sorted(k.label for k in enums.SphereKind) == sorted(kinds)
    # datasets store 0 fixed, 1 prescribed, 2 free (config/schema/dataset.contract.yaml: `kind`)
    assert [enums.SphereKind.parse(k) for k in ("fixed", "prescribed", "free")] == [0, 1, 2]
    assert enums.SphereKind.parse(2) is enums.SphereKind.FREE


def _defaults(node, where=""):
    """Dotted keys that carry a `default` in a schema (following properties and items)."""
    out = set()
    for key, sub in node.get("properties", {}).items():
        if "default" in sub:
            out.add(where + key)
        out |= _defaults(sub, f"{where}{key}.")
    for key in ("items", "additionalProperties"):
        if isinstance(node.get(key), dict):
            out |= _defaults(node[key], f"{where}*.")
    return out


def test_scene_keys_have_their_defaults_in_the_scene_schema_only():
    """Profiles and ladder variants name the forcing, dtype and Mach limit by reference to the scene
    schema, so they carry no default of their own for them; cases.yaml leaves the physics keys to
    the scene schema too."""
    prof = _defaults(load_schema("profiles.schema.yaml"))
    assert prof == {"profiles.*.snapshots", "profiles.*.checkpoints", "profiles.*.keep_final_checkpoint",  # profile-only
                    "profiles.*.average_from_viscous", "profiles.*.window_viscous"}
    lad = _defaults(load_schema("ladder.schema.yaml"))
    assert lad == {"variants"}
    assert not set(read_yaml_file(CASES)["defaults"]) & set(PHYSICS_KEYS)
    cases = load_cases()
    assert all(cases["A"][k] == default_of(d) for k, d in PHYSICS_KEYS.items())  # A sets none of them
    assert cases["S_Re0p12_rr3_th0p2"]["density_ratio"] == 3.0  # a case's own value wins


def test_a_profiles_forcing_is_validated_by_the_scene_schema(tmp_path):
    p = tmp_path / "profiles.yaml"
    p.write_text("profiles:\n  bad: {a: 3, nu: 0.1, L_over_a: 20, W_over_a: 10, H_over_a: 20, run: 1,"
                 " average_from: 0.5, samples: 4, ibm: {iterations: 0, kernel: cubic}}\n")
    with pytest.raises(SceneError) as err:
        validated_file(p, "profiles.schema.yaml")
    text = str(err.value)
    assert "profiles.bad.ibm.iterations" in text and "profiles.bad.ibm.kernel" in text and "roma3" in text


def test_forcing_settings_fill_from_the_schema_and_refuse_bad_values():
    f = Forcing.from_section({"iterations": 1, "scaling": "row_sum"})
    assert (f.kernel, f.spacing, f.fraction) == (default_of("particles.ibm.kernel"), default_of("particles.ibm.spacing"),
                                                 default_of("particles.ibm.fraction"))
    assert f.scaled and f.delta.support == 3
    with pytest.raises(SceneError, match="'particles.ibm': 'fraction' = 1.5 is out of range"):
        section_defaults("particles.ibm", {"fraction": 1.5})
    assert load_profiles()["paper"]["ibm"]["scaling"] == "row_sum"


CONFIG_DIR = CASES.parent


def test_every_config_file_has_a_schema_and_holds_to_it():
    """Every config/*.yaml is validated against config/schema/<name>.schema.yaml (workflow.yaml by
    Snakemake's validate, the others by the readers): a file without a schema would be read on trust."""
    for path in sorted(CONFIG_DIR.glob("*.yaml")):
        schema = CONFIG_DIR / "schema" / f"{path.stem}.schema.yaml"
        assert schema.exists(), f"{path.name} has no schema"
        assert validated_file(path, schema.name)


@pytest.mark.parametrize("name, old, new, says", [
    ("costs", "margin: 2.0", "margin: 0.5", "'margin' = 0.5"),
    ("tolerances", "  quick: 0.10\n", "  quick: -0.10\n", "'Re.quick'"),
    ("calibration", "- kernel: roma3\n", "- kernel: roma5\n", "'entries.0.kernel' = 'roma5'"),
    ("envelope", "resolved_gap:", "resolved_gaps:", "resolved_gaps"),
    ("paper_numbers", "  B: 0.0326\n", "  B: fast\n", "'figure8_solids_flow_rate_per_width_gamma0_a2.B' must be of type number"),
])
def test_a_wrong_value_in_a_config_file_is_refused_by_name(tmp_path, name, old, new, says):
    text = (CONFIG_DIR / f"{name}.yaml").read_text()
    assert old in text
    bad = tmp_path / f"{name}.yaml"
    bad.write_text(text.replace(old, new, 1))
    with pytest.raises(SceneError) as err:
        validated_file(bad, f"{name}.schema.yaml")
    assert says in str(err.value) and f"{name}.yaml" in str(err.value)
