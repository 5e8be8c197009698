"""Scenario files as FMU parameters: every shipped scenario loads, names and units map as
the README's table says, and the static loads the studies take from the FMU's initial
equilibrium equal `dtd static` on the same file (the Rust command line's own soft string)."""

import math
import re
import subprocess
import tomllib

import pytest

from dtd import scenario
from dtd.studies import loads

PAPER = "scenarios/trip_out_trapezoidal.toml"


def test_every_shipped_scenario_loads(repo, model):
    files = sorted((repo / "scenarios").rglob("*.toml"))
    assert len(files) > 10
    for path in files:
        loaded = scenario.load(path, model.has)
        assert loaded.parameters
        bit = tomllib.loads(path.read_text()).get("model", {}).get("bit", {})
        # The bit's fields are FMU parameters of the same names (issue 9).
        for name, value in bit.items():
            assert loaded.parameters[name] == value, f"{path}: {name}"


def test_fields_map_to_fmu_parameters_with_units(tmp_path, repo, model):
    s = scenario.load(repo / PAPER, model.has)
    assert s.parameters == {
        "friction_model": "elastic_karnopp", "mu_static": 0.25, "mu_dynamic": 0.2, "karnopp_velocity": 1e-4,
        "initial_friction": "pick_up", "fluid_enabled": False,
    }  # fmt: skip
    # Trapezoidal: v_max = 10 m / (20 - 2) s, reached in 2 s.
    assert s.acceleration() == pytest.approx(10.0 / 18.0 / 2.0)
    path = tmp_path / "s.toml"
    path.write_text('[model.well]\nfinal_inclination_deg = 60.0\nsurvey_file = "survey.csv"\n'
                    '[[model.string.sections]]\nname = "dp"\nod = 0.127\nlinear_mass = 30.0\n')  # fmt: skip
    (tmp_path / "survey.csv").write_text("md,inclination,azimuth\n0,0,0\n1000,0,0\n2500,60,0\n")
    s = scenario.load(path, model.has)
    assert s.parameters["final_inclination"] == pytest.approx(math.pi / 3)
    assert s.parameters["survey_file"] == str(tmp_path / "survey.csv")
    assert (s.parameters["pipe_od"], s.parameters["pipe_linear_mass"]) == (0.127, 30.0)
    assert s.well_depth(model.start("total_depth")) == 2500.0


@pytest.mark.parametrize(
    "text, words",
    [
        ("[model.friction]\nmu_stiction = 0.3\n", "[model.friction] `mu_stiction`: the FMU has no parameter `mu_stiction`"),
        ("[[model.string.sections]]\nod = 0.127\n[[model.string.sections]]\nod = 0.2\n", "one section"),
        ("[[model.string.sections]]\nwall = 0.01\n", "`sections.wall`: the FMU has no parameter `wall`"),
        ("[model.friction\n", "s.toml"),
    ],
)
def test_unusable_scenario_is_refused_by_field(tmp_path, model, text, words):
    path = tmp_path / "s.toml"
    path.write_text(text)
    with pytest.raises(scenario.ScenarioError) as e:
        scenario.load(path, model.has)
    assert str(path) in str(e.value) and words in str(e.value)


def test_static_loads_equal_dtd_static(repo, model):
    s = scenario.load(repo / PAPER, model.has)
    printed = subprocess.run([str(repo / "target/release/dtd"), "static", str(repo / PAPER)], capture_output=True, text=True, check=True)
    expected = {op: float(re.search(rf"{word}\s+([\d.]+) kN", printed.stdout).group(1)) * 1e3
                for op, word in [("pick_up", "pick-up"), ("slack_off", "slack-off"), ("rotating", "rotating")]}  # fmt: skip
    for operation, load in expected.items():
        case = loads.static_case(model, s, 2700.0, operation, {"mu_dynamic": 0.2})
        assert model.initial_hook_load(case) == pytest.approx(load, abs=10.0)  # dtd prints 0.01 kN


def test_bit_depth_in_a_survey_well_hangs_the_string_by_its_weight(tmp_path, model):
    # Hand calculation: a vertical survey well 3000 m deep, no mud, bit at 1200 m: every
    # operation's static hook load is the string's air weight m g L = 29.05 * 9.81 * 1200 N
    # (no wall contact, so no friction), whatever lies below the bit.
    (tmp_path / "vertical.csv").write_text("md,inclination,azimuth\n0,0,0\n3000,0,0\n")
    path = tmp_path / "s.toml"
    path.write_text('[model.well]\nsurvey_file = "vertical.csv"\n[model.fluid]\nenabled = false\n')
    s = scenario.load(path, model.has)
    for operation in loads.OPERATIONS:
        case = loads.static_case(model, s, 1200.0, operation, {"mu_dynamic": 0.3})
        assert model.initial_hook_load(case) == pytest.approx(29.05 * 9.81 * 1200.0, rel=1e-9)


def test_fields_named_the_old_way_read_with_a_warning_naming_the_fmu_parameter(tmp_path, repo, model):
    # The FMU names come from the model description: an old field F of [model.T] is the
    # FMU's T_F or F_T (model -> friction_model, initial -> initial_friction, enabled ->
    # fluid_enabled), read as `dtd run` reads it; giving both is refused.
    new = (repo / PAPER).read_text()
    old = new.replace("friction_model =", "model =").replace("initial_friction =", "initial =").replace("fluid_enabled =", "enabled =")
    assert old != new
    path = tmp_path / "old.toml"
    path.write_text(old)
    with pytest.warns(FutureWarning) as warned:
        loaded = scenario.load(path, model.has)
    assert loaded.parameters == scenario.load(repo / PAPER, model.has).parameters
    said = sorted(str(w.message) for w in warned)
    assert said == [
        f"{path}: [model.fluid] `enabled` is deprecated: write `fluid_enabled`",
        f"{path}: [model.friction] `initial` is deprecated: write `initial_friction`",
        f"{path}: [model.friction] `model` is deprecated: write `friction_model`",
    ]
    path.write_text('[model.friction]\nmodel = "static"\nfriction_model = "rigid"\n')
    with pytest.raises(scenario.ScenarioError, match=r"\[model.friction\] gives both `model` and `friction_model`"):
        scenario.load(path, model.has)
