"""The built FMU through fmpy, a real importer: validation, agreement with `dtd run`,
several instances, reset, state rollback, and every misuse refused without a crash."""

import math
import subprocess
import sys
import threading
from ctypes import c_uint32, c_double

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from dtd import ROOT, STRING_FMU as FMU, native
from dtd.fmu import FmuError, Messages
from dtd.paper_cases import Cases
from dtd.hook_profiles import trapezoidal

TRIP_OUT = """
name = "trip out for the FMU comparison"
duration = {duration}
output_step = 0.01
input_interpolation = "{interpolation}"
[model.friction]
initial = "pick_up"
[hook]
profile = "trapezoidal"
distance = -5.0
start = 1.0
duration = 10.0
ramp_time = 2.0
"""


def dtd_run(tmp_path, interpolation, duration):
    """`dtd run` of the trip-out scenario with the given input interpolation and duration: its time series."""
    scenario = tmp_path / "trip.toml"
    scenario.write_text(TRIP_OUT.format(interpolation=interpolation, duration=duration))
    return native.run(scenario, tmp_path / "out")


def trip_signal(t):
    """The scenario's trapezoidal hook profile."""
    return trapezoidal(t, -5.0, 1.0, 10.0, 2.0)[0]


def test_validate_fmu_finds_no_problems():
    assert validate_fmu(str(FMU)) == []


def test_model_description_declares_interface(md):
    names = [v.name for v in md.modelVariables]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outputs[0] == "hook_load"
    for name in ["hook_displacement", "wob", "friction_model", "mu_static", "survey_file", "max_time_step"]:
        assert name in names
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess and not cs.needsExecutionTool


def test_simulate_fmu_matches_dtd_run(tmp_path):
    # fmpy's simulate_fmu sets input values only (its set_input_derivatives is broken in
    # 0.3.32 for FMUs with other than 9 continuous inputs), so dtd runs that way too.
    duration = 20.0
    reference = dtd_run(tmp_path, "values_only", duration)
    t = reference["time"]
    signals = np.array(list(zip(t, trip_signal(t), 0 * t)), dtype=[("time", float), ("hook_displacement", float), ("wob", float)])
    result = simulate_fmu(str(FMU), stop_time=duration, output_interval=0.01, input=signals, output=["hook_load"])
    assert len(result) == len(reference)
    np.testing.assert_allclose(result["time"], t, atol=1e-9)
    np.testing.assert_allclose(result["hook_load"], reference["hook_load"], rtol=1e-3)


def test_input_derivatives_match_dtd_linear_interpolation(tmp_path, unpacked):
    duration = 15.0
    reference = dtd_run(tmp_path, "linear", duration)
    t = reference["time"]
    u = trip_signal(t)
    fmu = unpacked.instantiate()
    fmu.start()
    hook, load = unpacked.vr("hook_displacement"), unpacked.vr("hook_load")
    loads = [fmu.getReal([load])[0]]
    h = 0.01
    for k in range(len(t) - 1):
        fmu.setReal([hook], [u[k]])
        fmu.setRealInputDerivatives([hook], [1], [(u[k + 1] - u[k]) / h])
        fmu.doStep(t[k], h)
        loads.append(fmu.getReal([load])[0])
    fmu.terminate()
    fmu.freeInstance()
    np.testing.assert_allclose(loads, reference["hook_load"], rtol=1e-3)


def run_steps(fmu, steps, h=0.01, t0=0.0):
    """Steps a trip out at 0.5 m/s after 0.5 s from `t0` in steps `h`: the hook load after each step."""
    hook, load = fmu.vr("hook_displacement"), fmu.vr("hook_load")
    loads = []
    for k in range(steps):
        t = t0 + k * h
        fmu.setReal([hook], [-0.5 * max(0.0, t - 0.5)])
        fmu.doStep(t, h)
        loads.append(fmu.getReal([load])[0])
    return loads


def test_two_instances_side_by_side_are_independent(unpacked):
    alone = unpacked.instantiate("alone")
    alone.start({"mu_dynamic": 0.1, "mu_static": 0.15})
    reference = run_steps(alone, 200)
    alone.freeInstance()

    a = unpacked.instantiate("a")
    b = unpacked.instantiate("b")
    a.start({"mu_dynamic": 0.1, "mu_static": 0.15})
    b.start({"mu_dynamic": 0.3, "mu_static": 0.35})
    loads_a, loads_b = [], []
    for k in range(200):
        loads_a += run_steps(a, 1, t0=k * 0.01)
        loads_b += run_steps(b, 1, t0=k * 0.01)
    assert loads_a == reference, "interleaving with another instance changes nothing"
    assert loads_b[-1] > loads_a[-1] + 10e3, "more friction, more pick-up load"
    a.freeInstance()
    b.freeInstance()


def test_steps_on_another_thread_than_instantiation(unpacked):
    fmu = unpacked.instantiate("threads")
    fmu.start()
    results = []
    worker = threading.Thread(target=lambda: results.extend(run_steps(fmu, 100)))
    worker.start()
    worker.join()
    assert len(results) == 100 and all(math.isfinite(x) for x in results)
    fmu.freeInstance()


def test_reset_returns_to_defaults(unpacked):
    fmu = unpacked.instantiate()
    fmu.start()
    first = run_steps(fmu, 100)
    fmu.reset()
    fmu.start()
    again = run_steps(fmu, 100)
    assert again == first
    fmu.freeInstance()


def test_state_rollback_repeats_bit_identical(unpacked):
    fmu = unpacked.instantiate()
    fmu.start()
    run_steps(fmu, 300)
    state = fmu.getFMUstate()
    ahead = run_steps(fmu, 100, t0=3.0)
    fmu.setFMUstate(state)
    repeated = run_steps(fmu, 100, t0=3.0)
    assert repeated == ahead
    serialized = fmu.serializeFMUstate(state)
    restored = fmu.deSerializeFMUstate(serialized)
    fmu.setFMUstate(restored)
    assert run_steps(fmu, 100, t0=3.0) == ahead
    fmu.freeFMUstate(state)
    fmu.freeFMUstate(restored)
    fmu.freeInstance()


def refused(call, messages, expected):
    """`call` raises an FMI error and the log holds `expected`."""
    with pytest.raises(FMICallException):
        call()
    assert expected in messages.text(), messages.text()


def test_misuse_is_refused_with_a_message_and_the_instance_survives(unpacked):
    messages = Messages()
    fmu = unpacked.instantiate(messages=messages)
    refused(lambda: fmu.doStep(0.0, 0.01), messages, "fmi2DoStep: Illegal call sequence")
    fmu.setupExperiment(startTime=0.0)
    refused(lambda: fmu.setReal([unpacked.vr("pipe_id")], [float("nan")]), messages, "pipe_id = NaN m: outside the valid range [0, 1] m")
    refused(lambda: fmu.setReal([unpacked.vr("segment_length")], [-9.0]), messages, "segment_length = -9 m: outside the valid range [0.1, 100] m")
    refused(lambda: fmu.setReal([unpacked.vr("max_time_step")], [1e-300]), messages, "max_time_step = 1e-300 s: outside the valid range [1e-6, 0.1] s")
    refused(lambda: fmu.setReal([9999], [1.0]), messages, "unknown value reference 9999")
    refused(lambda: fmu.setReal([unpacked.vr("hook_load")], [1.0]), messages, "is an output")
    refused(lambda: fmu.setInteger([unpacked.vr("friction_model")], [7]), messages, "friction_model = 7")
    fmu.enterInitializationMode()
    fmu.setReal([unpacked.vr("pipe_id")], [0.2])  # above the OD: refused when the model is built
    refused(fmu.exitInitializationMode, messages, "below the OD")
    fmu.setReal([unpacked.vr("pipe_id")], [0.1])
    fmu.setReal([unpacked.vr("max_time_step")], [0.01])
    refused(fmu.exitInitializationMode, messages, "CFL")
    fmu.setReal([unpacked.vr("max_time_step")], [2e-4])
    fmu.setString([unpacked.vr("survey_file")], ["missing.csv"])
    refused(fmu.exitInitializationMode, messages, "missing.csv")
    fmu.setString([unpacked.vr("survey_file")], [""])
    fmu.exitInitializationMode()
    refused(lambda: fmu.setReal([unpacked.vr("mu_dynamic")], [0.3]), messages, "`mu_dynamic`: Illegal call sequence")
    refused(lambda: fmu.setReal([unpacked.vr("hook_displacement")], [float("inf")]), messages, "hook_displacement = inf")
    refused(lambda: fmu.doStep(0.0, -1.0), messages, "communicationStepSize = -1")
    refused(lambda: fmu.doStep(5.0, 0.01), messages, "differs from the FMU's time")
    # Still usable after all that.
    loads = run_steps(fmu, 10)
    assert all(math.isfinite(x) for x in loads)
    fmu.terminate()
    fmu.freeInstance()


def test_every_input_has_a_range_and_values_outside_it_are_refused(md, unpacked):
    """wob = 1e300 used to be taken: every Real input declares min/max, a value outside (or
    NaN, inf) is refused naming the input, its value and the range, both ends are taken,
    and a refused value changes nothing."""
    messages = Messages()
    fmu = unpacked.instantiate(messages=messages)
    fmu.start()
    inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    assert {"hook_displacement", "wob", "top_drive_speed", "torque_on_bit", "hook_velocity", "pump_rate"} <= {v.name for v in inputs}
    for v in inputs:
        assert v.min is not None and v.max is not None, v.name
        lo, hi = float(v.min), float(v.max)
        before = fmu.getReal([v.valueReference])[0]
        for bad in (float("nan"), float("inf"), -float("inf"), 1e300, hi + 1e-6 * abs(hi), lo - 1e-6 * abs(lo) - 1e-12):
            refused(lambda: fmu.setReal([v.valueReference], [bad]), messages, f"{v.name} = ")
            assert "outside the valid range [" in messages.lines[-1], messages.lines[-1]
            assert fmu.getReal([v.valueReference])[0] == before, (v.name, bad)
        for end in (lo, hi):
            fmu.setReal([v.valueReference], [end])
        fmu.setReal([v.valueReference], [before])
    loads = run_steps(fmu, 10)
    assert all(math.isfinite(x) for x in loads)
    fmu.terminate()
    fmu.freeInstance()


def test_resource_survey_gives_the_profile_result(unpacked):
    profile = unpacked.instantiate("profile")
    profile.start()
    survey = unpacked.instantiate("survey")
    survey.setupExperiment(startTime=0.0)
    survey.setString([unpacked.vr("survey_file")], ["example_survey.csv"])
    survey.enterInitializationMode()
    survey.exitInitializationMode()
    load = unpacked.vr("hook_load")
    a, b = profile.getReal([load])[0], survey.getReal([load])[0]
    assert abs(a - b) < 1e-6 * a
    profile.freeInstance()
    survey.freeInstance()


def test_outputs_readable_in_initialization_mode(md, unpacked):
    fmu = unpacked.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    reals = [v.valueReference for v in md.modelVariables if v.type == "Real"]
    values = fmu.getReal(reals)
    assert all(math.isfinite(v) for v in values)
    assert values[reals.index(unpacked.vr("hook_load"))] > 100e3
    fmu.exitInitializationMode()
    fmu.freeInstance()


def test_null_pointers_are_refused(unpacked):
    messages = Messages()
    fmu = unpacked.instantiate(messages=messages)
    fmu.start()
    refused(lambda: fmu.fmi2GetReal(fmu.component, None, 1, None), messages, "fmi2GetReal: vr is NULL")
    refused(lambda: fmu.fmi2DoStep(None, 0.0, 0.01, 1), messages, "")
    vrs = (c_uint32 * 1)(unpacked.vr("hook_load"))
    out = (c_double * 1)()
    assert fmu.fmi2GetReal(fmu.component, vrs, 1, out) == 0 and out[0] > 0
    fmu.freeInstance()


def test_friction_states_output_lists_every_node(unpacked):
    fmu = unpacked.instantiate()
    fmu.start()
    states = fmu.getString([unpacked.vr("friction_states")])[0].decode()
    # The 9 m mesh: nodes 0-110 (to 990 m) have both segments in the vertical section and
    # touch no wall; node 111 (999 m) shares the first build segment.
    kick_off = 1000 * 300 // 2700
    assert len(states) == 301
    assert states == "F" * kick_off + "S" * (301 - kick_off), states
    run_steps(fmu, 300)
    states = fmu.getString([unpacked.vr("friction_states")])[0].decode()
    assert len(states) == 301 and set(states) <= set("SUDF") and "U" in states
    assert set(states[:kick_off]) == {"F"}, "no wall, no friction state"
    fmu.freeInstance()


def test_a_string_left_at_rest_reports_rest(unpacked):
    # Both inputs held at 0: the hook load stays constant, every node in wall contact
    # sticks (stick_fraction 1 throughout) and the contact-free vertical section is F, not
    # the U/D flicker of round-off velocities.
    fmu = unpacked.instantiate()
    fmu.start()
    load_vr, stick_vr, states_vr = unpacked.vr("hook_load"), unpacked.vr("stick_fraction"), unpacked.vr("friction_states")
    initial = fmu.getReal([load_vr])[0]
    expected = fmu.getString([states_vr])[0].decode()
    assert "F" in expected and "S" in expected
    for k in range(100):
        fmu.doStep(k * 0.01, 0.01)
        load, stick = fmu.getReal([load_vr, stick_vr])
        assert stick == 1.0, (k, stick)
        assert abs(load - initial) < 1e-9 * initial, (k, load - initial)
        assert fmu.getString([states_vr])[0].decode() == expected, k
    fmu.freeInstance()


def test_suspicious_values_run_with_a_warning(unpacked):
    messages = Messages()
    fmu = unpacked.instantiate(messages=messages)
    fmu.setupExperiment(startTime=0.0)
    for name, value, words in [("mu_dynamic", 1.2, "suspicious"), ("mud_density", 9000.0, "heavier than steel")]:
        status = fmu.fmi2SetReal(fmu.component, (c_uint32 * 1)(unpacked.vr(name)), 1, (c_double * 1)(value))
        assert status == 1, f"{name} = {value}: fmi2Warning expected, got {status}"
        assert f"{name} = {value:g}" in messages.text() and words in messages.text(), messages.text()
    fmu.setReal([unpacked.vr("mu_static")], [1.3])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    loads = run_steps(fmu, 10)
    assert all(math.isfinite(x) for x in loads), "it runs"
    fmu.freeInstance()


def test_a_step_too_long_for_the_work_bound_is_refused_and_changes_nothing(unpacked):
    messages = Messages()
    fmu = unpacked.instantiate(messages=messages)
    fmu.start({"max_time_step": 1e-6})
    load = unpacked.vr("hook_load")
    before = fmu.getReal([load])[0]
    # 1e4 s at 1e-6 s on 301 nodes: 3e12 node updates, beyond the 1e9 of one call.
    refused(lambda: fmu.doStep(0.0, 1e4), messages, "more than the 1e9 one call may take")
    assert "use steps of at most" in messages.text()
    assert fmu.getReal([load])[0] == before
    fmu.doStep(0.0, 0.01)  # a normal step still runs
    fmu.freeInstance()


def test_variable_step_sizes_and_off_grid_times(unpacked):
    # Reference: fixed 0.01 s steps. Variable: the same interval in steps of 0.004, 0.006,
    # 0.01, 0.0025 ... with the communication point accumulated as t += h (OMSimulator),
    # which drifts off the FMU's own time by rounding.
    hook_vr, load_vr = unpacked.vr("hook_displacement"), unpacked.vr("hook_load")

    def drive(steps):
        fmu = unpacked.instantiate()
        fmu.start()
        t, loads = 0.0, {}
        for h in steps:
            u0, u1 = trip_signal(np.array([t, t + h]))
            fmu.setReal([hook_vr], [u0])
            fmu.setRealInputDerivatives([hook_vr], [1], [(u1 - u0) / h])
            fmu.doStep(t, h)
            t += h
            loads[round(t, 6)] = fmu.getReal([load_vr])[0]
        fmu.freeInstance()
        return loads

    fixed = drive([0.01] * 800)
    pattern = [0.004, 0.006, 0.0025, 0.0075, 0.01]
    variable = drive(pattern * 200)
    common = sorted(set(fixed) & set(variable))
    assert len(common) >= 150
    worst = max(abs(variable[t] - fixed[t]) / fixed[t] for t in common)
    assert worst < 5e-3, worst


def test_string_file_from_resources_matches_dtd(tmp_path, unpacked):
    fmu = unpacked.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setString([unpacked.vr("string_file")], ["example_string.csv"])
    fmu.setInteger([unpacked.vr("friction_model")], [1])  # static soft string
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    load = fmu.getReal([unpacked.vr("hook_load")])[0]
    fmu.freeInstance()
    scenario = tmp_path / "s.toml"
    scenario.write_text(
        'name = "x"\nduration = 1.0\n[model.string]\nstring_file = "%s"\n[hook]\nprofile = "still"\n'
        % (ROOT / "resources" / "example_string.csv")
    )
    pick_up = native.static_value(scenario, "pick-up")
    assert abs(load - pick_up) < 1e-4 * pick_up, (load, pick_up)


BAD_SURVEY_IN_A_SUBPROCESS = """
import sys
from dtd.fmu import FmuError, Fmu, Messages

path, survey = sys.argv[1], sys.argv[2]
messages = Messages()
with Fmu(path) as fmu:
    instance = fmu.instantiate("x", messages)
    try:
        instance.start({"survey_file": survey})
        print("ACCEPTED")
    except FmuError:
        print("REFUSED")
    print(messages.text())
    instance.fmu.freeInstance()
"""


@pytest.mark.parametrize("md_value", ["3999999999999999999990", "1e9"])
def test_absurd_survey_depth_is_refused_through_the_logger_and_nothing_reaches_stderr(tmp_path, md_value):
    # The fuzzer's finding: this survey made Mesh::new panic (capacity overflow) and the
    # panic and its backtrace went to the host's stderr; 1e9 m asked for 1e8 nodes.
    survey = tmp_path / "survey.csv"
    survey.write_text(f"md,inc,az\n0,0,0\n1000,0,0\n{md_value},80,200\n")
    env = {"RUST_BACKTRACE": "1", "PATH": "/usr/bin:/bin"}
    result = subprocess.run(
        [sys.executable, "-c", BAD_SURVEY_IN_A_SUBPROCESS, str(FMU), str(survey)],
        capture_output=True, text=True, timeout=120, env=env,
    )
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert "REFUSED" in result.stdout
    assert f"{survey}:4: field `md`" in result.stdout and "0..=20000 m" in result.stdout, result.stdout


def test_negative_wob_is_a_pull_on_the_bit_and_rounding_never_ends_a_run(unpacked):
    # A stuck bit pulled with 50 kN in the frictionless paper's well: the hook carries the
    # pull on top of what it carries with the bit free (force balance, SPEC §8); a
    # master's -1e-3 N rounding is a free bit and never ends the run.
    hook, wob, load = unpacked.vr("hook_displacement"), unpacked.vr("wob"), unpacked.vr("hook_load")
    loads = {}
    for value in [0.0, -1e-3, -50e3]:
        fmu = unpacked.instantiate(f"wob{value}")
        fmu.start({"mu_static": 0.0, "mu_dynamic": 0.0, "wob": value})
        for k in range(100):
            fmu.setReal([hook, wob], [0.0, value])
            fmu.doStep(k * 0.01, 0.01)
        loads[value] = fmu.getReal([load])[0]
        fmu.terminate()
        fmu.freeInstance()
    assert abs(loads[-1e-3] - loads[0.0]) < 1.0
    assert abs(loads[-50e3] - loads[0.0] - 50e3) < 50.0, loads


TURNING = """
name = "turning up for the FMU comparison"
duration = 6.0
output_step = 0.01
[hook]
profile = "still"
[rotation]
time = [0.0, 2.0]
top_drive_rpm = [0.0, 60.0]
torque_on_bit = [0.0, 1000.0]
"""


def test_rotation_through_the_fmu_matches_dtd_run(tmp_path, unpacked):
    # The same turning start-up through the FMU's top_drive_speed and torque_on_bit inputs
    # (with their derivatives, as dtd's linear interpolation) and through `dtd run`.
    scenario = tmp_path / "turn.toml"
    scenario.write_text(TURNING)
    out = tmp_path / "turn"
    reference = native.run(scenario, out)
    assert (out / "torque.png").exists()
    t = reference["time"]
    speed = np.interp(t, [0.0, 2.0], [0.0, 2.0 * math.pi])
    tob = np.interp(t, [0.0, 2.0], [0.0, 1000.0])
    fmu = unpacked.instantiate()
    fmu.start()
    inputs = [unpacked.vr("top_drive_speed"), unpacked.vr("torque_on_bit")]
    outputs = [unpacked.vr(name) for name in ["surface_torque", "bit_rotary_speed", "string_twist", "hook_load"]]
    rows = [fmu.getReal(outputs)]
    h = 0.01
    for k in range(len(t) - 1):
        fmu.setReal(inputs, [speed[k], tob[k]])
        fmu.setRealInputDerivatives(inputs, [1, 1], [(speed[k + 1] - speed[k]) / h, (tob[k + 1] - tob[k]) / h])
        fmu.doStep(t[k], h)
        rows.append(fmu.getReal(outputs))
    fmu.terminate()
    fmu.freeInstance()
    rows = np.array(rows)
    assert rows[-1, 0] > 1000.0, "the string is wound up against friction and the bit torque"
    for column, name in enumerate(["surface_torque", "bit_rotary_speed", "string_twist", "hook_load"]):
        np.testing.assert_allclose(rows[:, column], reference[name], rtol=1e-6, atol=1e-6, err_msg=name)


def test_bit_depth_friction_intervals_and_limits_through_the_fmu(unpacked):
    """Issue 11's parameters and outputs reach the model: a string hanging to 1200 m in the
    paper's well carries what it carries in a well cut at 1200 m; a shoe with equal cased and
    open factors changes nothing; sliding at WOB 100 kN buckles helically above the kick-off
    (tests/engineering.rs has the physics)."""

    def initial(parameters, integers=None):
        fmu = unpacked.instantiate()
        fmu.setupExperiment(startTime=0.0)
        for name, value in parameters.items():
            fmu.setReal([unpacked.vr(name)], [value])
        for name, value in (integers or {}).items():
            fmu.setInteger([unpacked.vr(name)], [value])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        names = ["hook_load", "buckling_margin_min", "buckling_margin_md", "max_utilisation", "max_utilisation_md"]
        values = dict(zip(names, fmu.getReal([unpacked.vr(n) for n in names])))
        values["helically_buckled"] = fmu.getBoolean([unpacked.vr("helically_buckled")])[0]
        fmu.freeInstance()
        return values

    hanging = initial({"bit_depth": 1200.0})
    cut = initial({"total_depth": 1200.0})
    assert hanging["hook_load"] == pytest.approx(cut["hook_load"], rel=1e-9)
    assert hanging["hook_load"] < initial({})["hook_load"]
    single = initial({})
    shoe = initial({"shoe_depth": 1500.0, "mu_cased": 0.2, "mu_open": 0.2, "mu_cased_static": 0.25,
                    "mu_open_static": 0.25})
    assert shoe["hook_load"] == pytest.approx(single["hook_load"], rel=1e-12)
    assert not single["helically_buckled"] and single["buckling_margin_min"] > 0
    assert 0 < single["max_utilisation"] < 1
    sliding = initial({"wob": 100e3}, {"initial_friction": 3})
    assert sliding["helically_buckled"] and sliding["buckling_margin_min"] < 0
    assert sliding["buckling_margin_md"] == pytest.approx(999.0)
    heavier = initial({"steel_density": 29.05 / (math.pi / 4 * (0.127**2 - (4.276 * 0.0254) ** 2))})
    assert heavier["hook_load"] / single["hook_load"] - 1 == pytest.approx(0.013, abs=0.001)


ON_BOTTOM = """
name = "lowering onto bottom and drilling ahead, for the FMU comparison"
duration = 20.0
output_step = 0.01
[model.friction]
initial = "slack_off"
[model.fluid]
enabled = false
[model.bit]
bit_model = "on_bottom"
bottom_offset = 0.2
specific_energy = 4e8
[hook]
profile = "trapezoidal"
distance = 0.8
start = 1.0
duration = 15.0
ramp_time = 2.0
"""
BIT_OUTPUTS = ["hook_load", "wob_downhole", "rop", "hole_depth", "bit_torque", "bit_rotary_speed", "surface_torque"]


def test_bit_on_bottom_through_the_fmu_matches_dtd_run(tmp_path, unpacked):
    # The paper's well, sliding (the mud motor turns the bit, the string does not turn):
    # the hook lowers the bit onto a bottom 0.2 m below it and drills into a hard formation.
    # Through the FMU's bit parameters (set by name, the Enumeration by its item) and
    # through `dtd run` on the same scenario, linear hook input on both sides: bit for bit.
    # The hook values are dtd's own (its CSV holds every digit): the profile recomputed in
    # Python differs by 1e-14 m, and stick/slip decisions grow that into kN within 10 s.
    scenario = tmp_path / "on_bottom.toml"
    scenario.write_text(ON_BOTTOM)
    reference = native.run(scenario, tmp_path / "on_bottom")
    t, u = reference["time"], reference["hook_displacement"]
    fmu = unpacked.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([unpacked.vr("initial_friction"), unpacked.vr("bit_model")], [3, 2])
    fmu.setBoolean([unpacked.vr("fluid_enabled")], [False])
    fmu.setReal([unpacked.vr("bottom_offset"), unpacked.vr("specific_energy")], [0.2, 4e8])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    outputs = [unpacked.vr(name) for name in BIT_OUTPUTS]
    on_bottom = unpacked.vr("on_bottom")
    rows, tagged = [fmu.getReal(outputs)], [fmu.getBoolean([on_bottom])[0]]
    hook, h = unpacked.vr("hook_displacement"), 0.01
    for k in range(len(t) - 1):
        fmu.setReal([hook], [u[k]])
        fmu.setRealInputDerivatives([hook], [1], [(u[k + 1] - u[k]) / h])
        fmu.doStep(t[k], h)
        rows.append(fmu.getReal(outputs))
        tagged.append(fmu.getBoolean([on_bottom])[0])
    fmu.terminate()
    fmu.freeInstance()
    rows = np.array(rows)
    assert not tagged[0] and tagged[-1], "the bit starts off bottom and ends on it"
    assert rows[-1, 1] > 50e3 and rows[-1, 2] > 0, "it drills: WOB and ROP at the end"
    assert rows[-1, 3] > 2700.2, "the hole deepened below the starting bottom"
    np.testing.assert_array_equal(np.array(tagged, dtype=float), reference["on_bottom"])
    for column, name in enumerate(BIT_OUTPUTS):
        np.testing.assert_array_equal(rows[:, column], reference[name], err_msg=name)


def test_prescribed_bit_reports_its_inputs_and_the_integer_twins_set_the_enumerations(md, unpacked):
    # Prescribed (the default): the bit outputs are the inputs, the hole does not deepen.
    fmu = unpacked.instantiate()
    fmu.start()
    inputs = [unpacked.vr("wob"), unpacked.vr("torque_on_bit")]
    outputs = [unpacked.vr(n) for n in ["wob_downhole", "bit_torque", "rop", "hole_depth", "bit_velocity"]]
    for k, (w, tob) in enumerate([(50e3, 2e3), (-1e3, 0.0), (0.0, 0.0)]):
        fmu.setReal(inputs, [w, tob])
        fmu.doStep(k * 0.01, 0.01)
        wob_downhole, bit_torque, rop, hole_depth, _ = fmu.getReal(outputs)
        assert (wob_downhole, bit_torque, rop, hole_depth) == (w, tob, 0.0, 2700.0)
        assert fmu.getBoolean([unpacked.vr("on_bottom")])[0] == (w > 0)
    fmu.freeInstance()
    # Each Enumeration's Integer twin (for OSP libcosim) is the same value.
    twins = {"friction_model": 4, "initial_friction": 3, "top_drive_model": 2, "bit_model": 2}
    assert {v.name: v.type for v in md.modelVariables if v.name in twins} == dict.fromkeys(twins, "Enumeration")
    for name, item in twins.items():
        messages = Messages()
        fmu = unpacked.instantiate(messages=messages)
        index = next(v for v in md.modelVariables if v.name == f"{name}_index")
        enumeration = next(v for v in md.modelVariables if v.name == name)
        assert index.type == "Integer" and (index.min, index.max) == (enumeration.min, enumeration.max)
        assert float(index.min) == 1 and float(index.max) >= item
        fmu.setupExperiment(startTime=0.0)
        fmu.setInteger([index.valueReference], [item])
        fmu.enterInitializationMode()
        assert fmu.getInteger([unpacked.vr(name)]) == [item]
        fmu.setInteger([unpacked.vr(name)], [1])
        assert fmu.getInteger([index.valueReference]) == [1]
        with pytest.raises(FMICallException):
            fmu.setInteger([index.valueReference], [0])
        assert f"{name}_index = 0: outside the valid range" in messages.text()
        fmu.freeInstance()


def test_every_enumeration_is_set_by_the_item_names_of_its_own_type(unpacked):
    # The driver takes the items from each variable's declared type in the model
    # description. The scripts' old driver (scripts/dtd_fmu.py) looked every Enumeration
    # but friction_model up in initial_friction's items: top_drive_model = "speed_controlled"
    # and both bit_model items were a KeyError there.
    enumerations = [n for n, v in unpacked.vars.items() if v.type == "Enumeration" and v.causality == "parameter"]
    assert {"friction_model", "initial_friction", "top_drive_model", "bit_model"} <= set(enumerations)
    for name in enumerations:
        items = unpacked.items(name)
        assert len(items) >= 2, name
        for item, value in items.items():
            fmu = unpacked.instantiate(f"{name}.{item}")
            fmu.setupExperiment(startTime=0.0)
            fmu.set(name, item)
            fmu.enterInitializationMode()
            assert fmu.get(name) == value, (name, item)
            fmu.freeInstance()
    fmu = unpacked.instantiate()
    with pytest.raises(FmuError, match=r"`top_drive_model` = 'pick_up': allowed are kinematic, speed_controlled"):
        fmu.set("top_drive_model", "pick_up")
    fmu.freeInstance()
    # Through the scripts' case runner: the speed-controlled drive and the on-bottom bit
    # by name, 1 m off bottom and at rest, hang the string as the defaults do.
    with Cases(FMU) as cases:
        default = cases.initial_hook_load({})
        named = {"top_drive_model": "speed_controlled", "bit_model": "on_bottom", "bottom_offset": 1.0}
        assert cases.initial_hook_load(named) == pytest.approx(default, rel=1e-9)
