"""skidpad.Scenario: every key as an attribute, overrides, and bad input as the CLI says it."""

import math

import pytest

import skidpad
from conftest import cli, scenario


def test_every_key_reads_as_an_attribute():
    s = skidpad.Scenario.load(scenario("paper-circle"))
    keys = skidpad.scenario_keys()
    assert len(keys) > 80
    for key in keys:
        node = s
        for part in key.split("."):
            node = getattr(node, part)
        assert node == s.get(key) or (node is None and s.get(key) is None), key
    assert s.name == "paper-circle"
    assert s.controller.te == 0.01
    assert s.controller.lambda_M2 == 17.0
    assert s.controller.qc3.alpha == (40.0, 40.0)
    assert s.simulation.plant == "paper"
    assert s.mujoco.mu == 0.8                      # the default: the file does not say
    assert s.mujoco.solimp == (0.9, 0.95, 0.001, 0.5, 2.0)
    assert s.reference.v_thetar == 0.1
    assert s.initial.theta == -0.39269908169872414
    assert s.controller.K1 is None
    with pytest.raises(AttributeError, match="no key or section 'controller.tee'"):
        s.controller.tee


def test_overrides_as_a_dict_or_strings():
    s = skidpad.Scenario.load(scenario("paper-circle"),
                              set={"mujoco.mu": 0.4, "controller.type": "qc3",
                                   "mujoco.patches": [{"shape": "disc", "radius": 2.0, "mu": 0.1}],
                                   "reference.v_yr": {"c": 1.0, "A": 0.2, "omega": 1.0}})
    assert s.mujoco.mu == 0.4
    assert s.controller.type == "qc3"
    assert s.mujoco.patches[0]["shape"] == "disc" and s.mujoco.patches[0]["mu"] == 0.1
    assert s.reference.v_yr == {"c": 1.0, "A": 0.2, "omega": 1.0, "phi": 0.0}
    t = skidpad.Scenario.load(scenario("tight-circle"), set=["simulation.duration=5"])
    assert t.simulation.duration == 5.0
    assert [seg["v_yr"] for seg in t.reference.segments][-1] == 2.0
    assert t.with_set({"mujoco.mu": 0.3}).mujoco.mu == 0.3
    assert t.with_set({"mujoco.mu": 0.3}).simulation.duration == 5.0
    assert math.isclose(t.reference.blend, t.get("reference.blend"))


@pytest.mark.parametrize("sets", [
    ["controller.tee=0.01"],                     # unknown key, with a suggestion
    ["controller.te=-1"],                        # a bad value
    ["controller.te=\"fast\""],                  # the wrong type
    ["controller.lambda_m1=20"],                 # a violated gain condition
    ["simulation.plant=\"mujoco\"", "mujoco.mu=-0.1"],
    ["simulation.plant=\"moon\""],
])
def test_bad_input_is_a_value_error_with_the_clis_line(sets, workdir):
    path = scenario("paper-circle")
    with pytest.raises(ValueError) as err:
        skidpad.Scenario.load(path, set=sets)
    args = [a for s in sets for a in ("--set", s)]
    status, _, stderr = cli("run", path, *args, cwd=workdir)
    assert status == 2
    assert stderr == "skidpad: " + str(err.value) + "\n"
    assert "\n" not in str(err.value)


def test_missing_file_names_it(workdir):
    with pytest.raises(ValueError, match="nowhere.toml: cannot open the scenario file"):
        skidpad.Scenario.load("nowhere.toml")
