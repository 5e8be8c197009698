"""The rig (target/fmu/Rig.ssp: DynamicTorqueDrag on the Drawworks) in the masters our
users have: OSP libcosim loading the SSP file, and a plain fmpy master on the same file.
Both are measured against the native coupled run (`dtd rig`); the string's hook load in
closed loop is the open-loop one for the same hook motion; bad input to the Drawworks FMU
is refused through the logger without a crash."""

import math
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu
from lxml import etree

from dtd import DRAWWORKS_FMU as DRAWWORKS, STRING_FMU as STRING, rig_masters
from dtd.fmu import Fmu, Messages


@pytest.fixture(scope="module")
def native():
    return rig_masters.run_native()


@pytest.fixture(scope="module")
def driller():
    return rig_masters.Driller.from_scenario(), rig_masters.scenario_duration()


def test_both_fmus_validate():
    assert validate_fmu(str(DRAWWORKS)) == []
    assert validate_fmu(str(STRING)) == []


@pytest.mark.parametrize("ssp", [rig_masters.SSP, rig_masters.DRILLING_SSP], ids=["Rig", "Drilling"])
def test_rig_ssp_follows_the_ssp_1_0_schema(tmp_path, ssp):
    """The schema files are those fmpy ships for SSP 1.0."""
    schema = Path(fmpy.__file__).parent / "ssp" / "schema"
    with zipfile.ZipFile(ssp) as z:
        names = z.namelist()
        z.extractall(tmp_path)
    assert {"SystemStructure.ssd", "resources/DynamicTorqueDrag.fmu", "resources/Drawworks.fmu"} <= set(names)
    checks = [("SystemStructure.ssd", "SystemStructureDescription.xsd")]
    checks += [(n, "SystemStructureParameterValues.xsd") for n in names if n.endswith(".ssv")]
    for name, xsd in checks:
        validator = etree.XMLSchema(file=str(schema / xsd))
        assert validator.validate(etree.parse(str(tmp_path / name))), (name, validator.error_log)


@pytest.fixture(scope="module")
def runs(driller):
    """Every master at every communication step (an exception is kept as the result)."""
    results = {}
    for ms in rig_masters.STEPS_MS:
        for master, run in [("libcosim", rig_masters.run_libcosim), ("fmpy", rig_masters.run_fmpy)]:
            try:
                results[(master, ms)] = run(ms * 1e-3, *driller)
            except rig_masters.RunFailed as e:
                results[(master, ms)] = e
    return results


# Up to 10 ms the hook load is within 1 % of the native rig in both masters. 10 ms needs the
# drawworks' first-order hold of the hook load (docs/rig.md §8); libcosim at 1 and 2 ms
# needs both FMUs to take the same sub-steps for a step that jitters by an ulp of the time
# (fmi2::substeps, docs/rig.md §9).
@pytest.mark.parametrize("ms", [1, 2, 5, 10])
@pytest.mark.parametrize("master", ["libcosim", "fmpy"])
def test_hook_load_within_1_percent_of_the_native_rig(runs, native, master, ms):
    series = runs[(master, ms)]
    assert not isinstance(series, BaseException), series
    error = rig_masters.hook_load_error(series, native)
    assert error["samples"] > 4000
    assert error["max_rel"] < 0.01, error


@pytest.mark.parametrize("ms", [1, 2, 5, 10, 20])
def test_libcosim_and_fmpy_master_agree(runs, ms):
    """Same Jacobi scheme, same values: the two masters give the same rig."""
    a, b = runs[("libcosim", ms)], runs[("fmpy", ms)][1:]
    assert not isinstance(a, BaseException), a
    assert np.allclose(a[:, 0], b[:, 0])
    assert np.max(np.abs(a[:, 1] - b[:, 1])) < 1e-3 * np.max(np.abs(b[:, 1]))


def test_with_mud_damping_20_ms_steps_are_within_1_percent(tmp_path):
    """What breaks at 20 ms is the paper's undamped string, not the coupling scheme: its
    contact-free vertical section rings at 2 x 1000 m / c (2.56 Hz), beside the block on its
    line (2.69 Hz), and the coupling pumps that mode; the line's damping hardly reaches it.
    A light mud drag on the pipe (20 N.s/m2, 2 % of the section's critical 1e3), in the
    native run and in the string FMU alike, makes 20 ms steps accurate (docs/rig.md §8)."""
    drag = 20.0
    scenario = tmp_path / "pull_stand_damped.toml"
    text = rig_masters.SCENARIO.read_text()
    assert "[model.fluid]\n" in text
    scenario.write_text(text.replace("[model.fluid]\n", f"[model.fluid]\npipe_drag_coefficient = {drag}\n"))
    native = rig_masters.run_native(scenario)
    driller = rig_masters.Driller.from_scenario(scenario)
    series = rig_masters.run_fmpy(
        0.02,
        driller,
        rig_masters.scenario_duration(scenario),
        parameters={("string", "pipe_drag_coefficient"): drag},
    )
    error = rig_masters.hook_load_error(series, native)
    assert error["samples"] > 2000
    assert error["max_rel"] < 0.01, error


def test_closed_loop_equals_open_loop(runs, tmp_path):
    """The hook trajectory of the coupled libcosim run at 5 ms, replayed through fmpy into a
    lone DynamicTorqueDrag with the same parameters, gives the coupled hook load: the string
    in the loop is the string alone, whatever drives its hook."""
    coupled = runs[("libcosim", 5)]
    assert not isinstance(coupled, BaseException), coupled
    h = 0.005
    string = Fmu(STRING, folder=tmp_path)
    refs = {name: v.valueReference for name, v in string.vars.items()}
    fmu = string.instantiate("alone")
    fmu.start({"use_hook_velocity": True, "fluid_enabled": True})
    x, v = 0.0, 0.0  # at rest at the start
    alone = []
    for k, row in enumerate(coupled):
        fmu.setReal([refs["hook_displacement"], refs["hook_velocity"]], [x, v])
        fmu.doStep(k * h, h)
        alone.append(fmu.getReal([refs["hook_load"]])[0])
        x, v = row[2], row[3]  # the drawworks' hook at the end of this step
    fmu.terminate()
    fmu.freeInstance()
    alone, closed = np.array(alone), coupled[:, 1]
    assert closed.max() - closed.min() > 30e3, "the stand pull moved the hook load"
    assert np.max(np.abs(alone - closed) / closed) < 0.005


def drilling_runs(scenario, parameters=None):
    """`dtd rig` on a drilling scenario and Drilling.ssp in libcosim at 5 ms on the same
    driller (`parameters` over the SSP's): the comparison table by variable and the tags."""
    driller = rig_masters.Driller.from_scenario(scenario)
    duration = rig_masters.scenario_duration(scenario)
    native = rig_masters.run_native(scenario, rig_masters.DRILLING_RECORDED)
    run = rig_masters.run_libcosim(
        0.005, driller, duration, rig_masters.DRILLING_SSP, rig_masters.DRILLING_RECORDED, parameters
    )
    rows, tags = rig_masters.drilling_comparison(run, native, duration - 60.0)
    return {r["variable"]: r for r in rows}, tags


@pytest.fixture(scope="module")
def sliding():
    return drilling_runs(rig_masters.DRILLING_SCENARIO)


# What libcosim must reproduce of the native run, settled (means over the last 60 s): 0.2 %.
# The co-simulation differs from `dtd rig` only by its coupling (the drawworks reads the
# hook load one 5 ms step late; both FMUs take the native sub-steps); that shifts the
# settled values by less than 1e-4 (measured 2e-5 to 8e-5, docs/drilling.md), while what
# the tests assert of the physics (the drag's share of the WOB, its loss to rotation) is
# 5-30 % of it.
SETTLED = ["hook_load", "surface_wob", "wob_downhole", "rop", "bit_torque"]


def assert_libcosim_is_the_native_rig(table, tags, tagged_within=(10.0, 60.0)):
    assert tagged_within[0] < tags["native"] < tagged_within[1] and abs(tags["run"] - tags["native"]) <= 0.1, tags
    for name in SETTLED:
        r = table[name]
        assert abs(r["settled_run"] / r["settled_native"] - 1) < 2e-3, r
    assert table["wob_downhole"]["rms"] < 1e3 and table["hook_load"]["rms"] < 1e3, table
    assert abs(table["hole_depth"]["settled_run"] - table["hole_depth"]["settled_native"]) < 1e-3


def test_drilling_ssp_in_libcosim_equals_the_native_rig(sliding):
    """Drilling.ssp (the bit on bottom, the autodriller, their Enumerations set through the
    Integer twins) in OSP libcosim at 5 ms against `dtd rig` on scenarios/rig/
    autodriller_sliding.toml: the same tag, and over the last 60 s of the 300 s the same
    settled surface WOB, downhole WOB, hook load and ROP. A twin that did not reach the
    model would leave the bit prescribed (no tag, no ROP) or the lever in charge (no
    descent): nothing here would agree."""
    table, tags = sliding
    assert_libcosim_is_the_native_rig(table, tags)
    surface, downhole = table["surface_wob"]["settled_run"], table["wob_downhole"]["settled_run"]
    assert abs(surface - 100e3) < 1e3, "the autodriller holds its set point"
    assert surface - downhole > 20e3, "the drag of the horizontal well takes its share"


@pytest.mark.parametrize("rpm", [60, 120])
def test_drilling_ssp_turning_in_libcosim_equals_the_native_rig(sliding, tmp_path, rpm):
    """The autodriller with the top drive turning at 60 and 120 rpm, Drilling.ssp in
    libcosim against `dtd rig` on the same scenario (autodriller_sliding.toml with
    `rotary_speed_rpm`, a 120 m/h ROP limit as tests/drilling.rs, and the bottom 1.5 m
    below the bit so that the tare is an off-bottom reading of the turning string:
    `rig_masters.rotating_drilling_scenario`): the master sets the string's
    `top_drive_speed` input from the driller's table every step, as the native rig does,
    and the ROP limit and bottom offset as initial values over the SSP's. Same tag and
    settled values as native; and in libcosim too the downhole WOB comes to the surface
    WOB as rotation takes the axial drag away: less than a tenth of the sliding difference
    is left (measured 1.2 and 0.7 kN of 26.8 kN: the drag share of a tare taken while the
    block ran down at the ROP limit, faster than the bit then drills)."""
    scenario, parameters = rig_masters.rotating_drilling_scenario(tmp_path, rpm)
    table, tags = drilling_runs(scenario, parameters)
    assert_libcosim_is_the_native_rig(table, tags)
    surface, downhole = table["surface_wob"]["settled_run"], table["wob_downhole"]["settled_run"]
    assert abs(surface - 100e3) < 2e3, "turning, the loop holds the mean within 2 % (tests/drilling.rs)"
    slid = sliding[0]["surface_wob"]["settled_run"] - sliding[0]["wob_downhole"]["settled_run"]
    assert abs(surface - downhole) < 0.1 * slid, (surface, downhole, slid)
    assert table["rop"]["settled_run"] > sliding[0]["rop"]["settled_run"], "more WOB and more bit speed"


def test_tagging_bottom_in_libcosim_equals_the_native_rig():
    """Drilling.ssp with the driller's lever (control_mode_index 1 = speed_command) and the
    pumps off (motor_speed 0), set as initial values over the SSP's, in libcosim at 5 ms
    against `dtd rig` on scenarios/rig/tag_bottom.toml: lowered 1 m onto a bottom 0.5 m
    below the bit and stopped, the bit tags at the same time, nothing drills, and the held
    hook load and surface WOB are the native ones within 0.2 %. The held downhole WOB is
    asked within 1 kN, the RMS bound of the runs: the bit sticks when the lever stops and
    keeps the WOB of that instant, so the co-simulation's instantaneous difference from
    the native run while lowering (its axial ringing, RMS 0.2 kN) stays frozen in it
    (0.24 kN, 0.22 %; at 1, 2 and 10 ms 0.02-0.19 %: not a step-size error)."""
    table, tags = drilling_runs(rig_masters.TAG_SCENARIO, rig_masters.TAG_PARAMETERS)
    assert 10.0 < tags["native"] < 13.0 and abs(tags["run"] - tags["native"]) <= 0.1, tags
    for name in ["hook_load", "surface_wob"]:
        r = table[name]
        assert abs(r["settled_run"] / r["settled_native"] - 1) < 2e-3, r
    r = table["wob_downhole"]
    assert abs(r["settled_run"] - r["settled_native"]) < 1e3, r
    assert table["wob_downhole"]["rms"] < 1e3 and table["hook_load"]["rms"] < 1e3, table
    for name in ["rop", "bit_torque"]:
        assert table[name]["max_abs"] == 0 and table[name]["settled_native"] == 0, "no motor, no rotation"
    assert table["hole_depth"]["max_abs"] == 0, "the bottom stays where it was"
    held = table["surface_wob"]["settled_run"], table["wob_downhole"]["settled_run"]
    assert held[1] > 50e3 and held[0] - held[1] > 10e3, ("the drag holds part of the WOB", held)


def test_vibrating_wob_on_bottom_in_libcosim_equals_the_native_rig():
    """The paper's vibrating WOB on bottom (scenarios/rig/vibrating_wob.toml: the driller's
    lever at 36 m/h, the bit on bottom from the start, a 50 kN, 1 Hz force at the bit) on
    Drilling.ssp in libcosim at 5 ms, control_mode_index 1, bottom_offset 0 and the force
    set as initial values over the SSP's (`rig_masters.vibrating_parameters`), against
    `dtd rig` on the scenario: the bit is on bottom at the first sample in both, and the
    settled means over the last 60 s (60 cycles) of hook load, surface WOB, downhole WOB,
    ROP and bit torque are the native ones within 0.2 % (measured 0.0003-0.008 %). The
    downhole WOB's half range there is the native one within 0.5 % (measured 0.06 %): an
    extreme, it carries the instantaneous difference (RMS 42 N), not its mean; a force that
    did not reach the string would leave a swing of 0.3 kN, not 49 kN. And in libcosim the
    physics of tests/drilling.rs holds: the bit drills at the hook's 36 m/h within 1 %, the
    downhole WOB swings by the 50 kN within 10 %, and the 1 Hz rocking takes drag away (the
    surface WOB is 36 kN below the steady case's 136 kN, docs/drilling.md)."""
    table, tags = drilling_runs(rig_masters.VIBRATING_SCENARIO, rig_masters.vibrating_parameters())
    assert_libcosim_is_the_native_rig(table, tags, tagged_within=(0.0, 0.1))
    swing = table["wob_downhole"]
    assert abs(swing["half_range_run"] / swing["half_range_native"] - 1) < 5e-3, swing
    assert abs(swing["half_range_run"] - 50e3) < 5e3, swing
    assert abs(table["rop"]["settled_run"] * 3600 / 36.0 - 1) < 0.01, table["rop"]
    assert table["surface_wob"]["settled_run"] < 120e3, table["surface_wob"]


def drawworks_slave(tmp_path, messages):
    """An instance of the Drawworks FMU logging into `messages`, and its value references by name."""
    drawworks = Fmu(DRAWWORKS, folder=tmp_path)
    return drawworks.instantiate("dw", messages), {name: v.valueReference for name, v in drawworks.vars.items()}


def test_impossible_drawworks_parameters_are_refused_through_the_logger(tmp_path):
    messages = Messages()
    fmu, refs = drawworks_slave(tmp_path, messages)
    fmu.setupExperiment(startTime=0.0)
    with pytest.raises(FMICallException):
        fmu.setInteger([refs["lines"]], [0])
    assert "lines = 0: outside the valid range [1, 24]" in messages.text()
    with pytest.raises(FMICallException):
        fmu.setReal([refs["sheave_efficiency"]], [1.05])
    assert "sheave_efficiency = 1.05: outside the valid range [0.5, 1]" in messages.lines[-1]
    # Nothing was changed: the defaults still build and step.
    fmu.setReal([refs["hook_load"]], [400e3])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    assert fmu.getInteger([refs["lines"]]) == [10]
    fmu.doStep(0.0, 0.01)
    assert math.isclose(fmu.getReal([refs["measured_hook_load"]])[0], 400e3 + 35e3 * 9.81, rel_tol=1e-3)
    fmu.terminate()
    fmu.freeInstance()


def test_bad_hook_load_is_refused_through_the_logger_and_the_drawworks_goes_on(tmp_path):
    messages = Messages()
    fmu, refs = drawworks_slave(tmp_path, messages)
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([refs["hook_load"]], [400e3])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setReal([refs["hook_load"]], [float("nan")])
    assert "hook_load = NaN N: outside the valid range [-2e7, 2e7] N" in messages.lines[-1]
    for bad in (-5e7, -1e300, float("inf")):
        with pytest.raises(FMICallException):
            fmu.setReal([refs["hook_load"]], [bad])
        assert "hook_load = " in messages.lines[-1] and "outside the valid range [-2e7, 2e7] N" in messages.lines[-1]
        assert len(messages.lines[-1]) < 120, "numbers shown readably (1e300, not 300 digits)"
    for name, bad in (("wob_setpoint", -1.0), ("hook_speed_command", 20.0), ("hook_speed_command", float("nan"))):
        with pytest.raises(FMICallException):
            fmu.setReal([refs[name]], [bad])
        assert f"{name} = " in messages.lines[-1] and "outside the valid range" in messages.lines[-1]
    # The refused values changed nothing: the 400 kN set before still steps.
    assert fmu.getReal([refs["hook_load"]]) == [400e3]
    fmu.doStep(0.0, 0.01)
    hook, load = fmu.getReal([refs["hook_displacement"], refs["measured_hook_load"]])
    assert abs(hook) < 1e-6 and math.isfinite(load)
    fmu.terminate()
    fmu.freeInstance()


def test_a_brake_that_cannot_hold_the_string_is_refused_at_initialization(tmp_path):
    messages = Messages()
    fmu, refs = drawworks_slave(tmp_path, messages)
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([refs["hook_load"]], [15e6])  # legal (below 2e7 N), but 4e5 N.m cannot hold it
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.exitInitializationMode()
    assert "brake" in messages.lines[-1]
    fmu.freeInstance()


def test_model_structure_declares_the_strings_feedthrough_and_none_for_the_drawworks():
    """SPEC §7: no algebraic loop, since only the string has direct feedthrough."""
    string = read_model_description(str(STRING))
    by_name = {u.variable.name: [d.name for d in u.dependencies] for u in string.outputs}
    assert set(by_name["hook_load"]) == {"hook_displacement", "hook_velocity"}
    drawworks = read_model_description(str(DRAWWORKS))
    assert [u.variable.name for u in drawworks.outputs][:2] == ["hook_displacement", "hook_velocity"]
    assert all(u.dependencies == [] for u in drawworks.outputs)


def test_drawworks_autodriller_holds_the_surface_wob_on_a_drilling_spring(tmp_path):
    # The Drawworks FMU alone in autodriller mode on a string that is a 2e5 N/m spring once
    # its bit reaches a bottom 0.6 m down, the bottom deepening at 36 m/h per 100 kN of WOB:
    # off bottom the block runs down at the ROP limit (36 s, long enough for the tare to be
    # a lowering reading, as `tare_delay` asks); after the tag the surface WOB settles at
    # the 50 kN set point. The weight indicator reads a lowering load n (1 - K)/(1 - K^n) =
    # 1.186 times heavier (10 lines, K = 0.9615: drawworks::tackle), so the string's own
    # WOB is 50 kN / 1.186.
    messages = Messages()
    fmu, refs = drawworks_slave(tmp_path, messages)
    fmu.setupExperiment(startTime=0.0)
    weight, stiffness, bottom, setpoint, h = 300e3, 2e5, 0.6, 50e3, 0.01
    fmu.setReal([refs["hook_load"]], [weight])
    fmu.setInteger([refs["control_mode"]], [2])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setBoolean([refs["brake_engaged"]], [False])
    wob, speeds = 0.0, []
    for k in range(int(300 / h)):
        fmu.setReal([refs["hook_load"], refs["wob_setpoint"]], [weight - wob, setpoint])
        fmu.doStep(k * h, h)
        x, v = fmu.getReal([refs["hook_displacement"], refs["commanded_hook_speed"]])
        wob = stiffness * max(0.0, x - bottom)
        bottom += wob / 100e3 * 36 / 3600 * h
        if k * h < 5.0:
            speeds.append(v)
    surface = fmu.getReal([refs["surface_wob"]])[0]
    assert fmu.getBoolean([refs["tagged"]]) == [True]
    assert math.isclose(max(speeds), 60 / 3600, rel_tol=1e-9), "off bottom: the ROP limit"
    assert abs(surface - setpoint) < 0.01 * setpoint, surface
    k, n = 0.9615, 10
    factor = n * (1 - k) / (1 - k**n)
    assert abs(wob * factor - surface) < 0.01 * setpoint, (wob, surface)
    fmu.terminate()
    fmu.freeInstance()
