"""Hostile values for every parameter of both FMUs (and the Drawworks FMU's inputs), set in
initialization mode through fmpy.

Each case runs in a worker subprocess (a crash takes down only its worker, which is then
restarted for the remaining cases), under a time limit per case (a hang fails the test).
A case passes when the FMU either refuses the value with a logged message (at fmi2SetX
naming the variable, the value and the range; or at fmi2ExitInitializationMode) or
accepts it and then gives finite outputs within a physical bound, and when no message
prints a number as a run of 20 or more digits.

DynamicTorqueDrag: the outputs in initialization mode and after ten communication steps
with the hook held still. The bound, for the initial static equilibrium with no pump flow:
along a soft string the effective force T obeys |dT/ds| <= q g (1 + μ) + μ k |T| (weight
component along the string, plus friction μ N with N <= |T| k + q g), with
q = |m (1 − ρ_mud/ρ_steel)| the buoyed mass per length (displaced volume from the mass,
SPEC §9) and μ the largest sliding factor, so by Gronwall |T(0)| <= (1 + μ) q g L · exp(μ θ),
θ = ∫k ds the total turning angle (the capstan factor), plus the bit force, here 0. The
discrete balance grows by (1 + x)/(1 − x) per segment, x = μ k Δs / 2 <= 0.1 (the mesh
rule), at most exp(1.0034 μ k Δs), so the test allows exp(1.01 μ θ). The real force at the
hook adds P_i A_i − P_o A_o, which without flow is −P_back A_s (both pressures equal the
back pressure at surface); the pump rate is an input, held at 0 here.

Drawworks: a hook load W = 400 kN set in initialization mode (unless the case sets
hook_load itself), ten steps of 0.01 s at rest with the brake set, then fifty with the
brake released and the lever at 0.5 m/s up. The bounds (docs/rig.md §3, drawworks/src/tackle.rs):
- At rest, hung without running the line, no sheave turns: the fast line, the dead line and
  every line carry (W + m g)/n, the weight indicator reads n T_dead = W + m g, the drive is
  off (no motor power) and the block does not move.
- Running, every line tension is F_fast K^{σ i} with |σ| <= 1, so each line, the fast and
  the dead line carry between F K^n / n and F K^{-n} / n of the pull F on the block
  (line_force >= 0); the motor torque never exceeds motor_torque_limit and the motor power
  (at the speed the drive set its torque with) never exceeds motor_power_limit; the lines
  only pull up, so the block gains downward speed at most at (m g + W)/m: hook_velocity
  <= (g + W/m) t.
"""

import json
import math
import queue
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from dtd import DRAWWORKS_FMU, STRING_FMU

FMUS = {"DynamicTorqueDrag": STRING_FMU, "Drawworks": DRAWWORKS_FMU}
GRAVITY = 9.81
DRAWWORKS_HOOK_LOAD_N = 400e3
REST_STEPS, HOIST_STEPS, HOIST_SPEED = 10, 50, -0.5  # steps of STEP_SIZE; m/s, + down
CASE_TIME_LIMIT_S = 120.0  # a case takes well under a second; only a hang reaches this
WORKERS = 2
STEPS, STEP_SIZE = 10, 0.01

REAL_VALUES = [0.0, -1.0, 1e-300, 1e300, float("nan"), float("inf"), float("-inf")]
INTEGER_VALUES = [0, -1, 2**31 - 1, -(2**31)]
STRING_VALUES = ["", "missing.csv", "x" * 100_000, ".", "no/such/folder/file.csv", "/"]


def swept(fmu, v):
    """Whether the sweep sets variable `v` of `fmu`: every parameter, and the Drawworks' inputs."""
    return v.causality == "parameter" or (fmu == "Drawworks" and v.causality == "input" and v.type == "Real")


def cases(fmu, md):
    """(fmu, name, type, value, label) for every swept variable: the hostile values and the
    two ends of its declared range."""
    out = []
    for v in md.modelVariables:
        if not swept(fmu, v):
            continue
        if v.type == "Real":
            values = list(REAL_VALUES)
            values += [float(x) for x in (v.min, v.max) if x is not None]
        elif v.type in ("Integer", "Enumeration"):
            values = list(INTEGER_VALUES) + [int(x) for x in (v.min, v.max) if x is not None]
        elif v.type == "Boolean":
            values = [True, False]
        else:
            values = list(STRING_VALUES)
        for x in values:
            label = f"{fmu}.{v.name}={x!r}"[:80]
            out.append(dict(fmu=fmu, name=v.name, type=v.type, value=encode(x), label=label))
    return out


def encode(x):
    return repr(x) if isinstance(x, float) else x


def decode(x, kind):
    return float(x) if kind == "Real" else x


# ---------------------------------------------------------------- worker (subprocess)


def worker(cases_file):
    """Runs the cases of `cases_file`, printing one JSON line per case start and result."""
    from fmpy.fmi1 import FMICallException

    from dtd.fmu import Fmu, Messages

    loaded = {}

    def load(fmu):
        if fmu not in loaded:
            loaded[fmu] = Fmu(FMUS[fmu])
        return loaded[fmu]

    messages = Messages()
    lines = messages.lines

    for i, case in enumerate(json.loads(Path(cases_file).read_text())):
        print(json.dumps(dict(start=i)), flush=True)
        lines.clear()
        unpacked = load(case["fmu"])
        by_name = unpacked.vars
        outputs = [v for v in unpacked.md.modelVariables if v.causality == "output" and v.type == "Real"]

        def read():
            return dict(zip([v.name for v in outputs], fmu.getReal([v.valueReference for v in outputs])))

        def steps(count, start):
            for k in range(count):
                fmu.doStep((start + k) * STEP_SIZE, STEP_SIZE)

        value = decode(case["value"], case["type"])
        fmu = unpacked.instantiate("hostile", messages)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        drawworks = case["fmu"] == "Drawworks"
        result = dict(case=i, outcome=None, messages=None, initial=None, rest=None, final=None)
        try:
            if drawworks and case["name"] != "hook_load":
                fmu.setReal([by_name["hook_load"].valueReference], [DRAWWORKS_HOOK_LOAD_N])
            fmu.set(case["name"], value)
        except FMICallException:
            result["outcome"] = "refused at set"
        if result["outcome"] is None:
            result["initial"] = read()
            try:
                fmu.exitInitializationMode()
                result["outcome"] = "accepted"
            except FMICallException:
                result["outcome"] = "refused at exit"
        if result["outcome"] == "accepted":
            result["initial"] = read()
            try:
                if drawworks:
                    steps(REST_STEPS, 0)
                    result["rest"] = read()
                    fmu.setBoolean([by_name["brake_engaged"].valueReference], [False])
                    if case["name"] != "hook_speed_command":
                        fmu.setReal([by_name["hook_speed_command"].valueReference], [HOIST_SPEED])
                    steps(HOIST_STEPS, REST_STEPS)
                else:
                    steps(STEPS, 0)
                result["final"] = read()
            except FMICallException:
                result["outcome"] = "refused at step"
        result["messages"] = [m[:300] for m in lines]
        fmu.freeInstance()
        print(json.dumps(result), flush=True)


# ---------------------------------------------------------------- the test (parent)


class Worker:
    """A worker subprocess on some of the cases; a thread forwards its lines to `inbox`."""

    def __init__(self, indices, all_cases, tmp_path, inbox):
        path = tmp_path / f"cases_{indices[0]}_{len(indices)}.json"
        path.write_text(json.dumps([all_cases[i] for i in indices]))
        self.indices, self.next, self.deadline = indices, 0, time.monotonic() + CASE_TIME_LIMIT_S
        self.stderr = path.with_suffix(".stderr")
        with open(self.stderr, "w") as err:
            self.process = subprocess.Popen([sys.executable, __file__, str(path)], stdout=subprocess.PIPE,
                                            stderr=err, text=True)
        threading.Thread(target=self._forward, args=(inbox,), daemon=True).start()

    def _forward(self, inbox):
        for line in self.process.stdout:
            inbox.put((self, json.loads(line)))
        self.process.wait()
        inbox.put((self, None))

    def rest(self):
        """The cases after the one that did not finish."""
        return self.indices[self.next + 1:]


def run_cases(all_cases, tmp_path):
    """Runs the cases in WORKERS subprocesses; returns {index: result dict or failure text}."""
    inbox = queue.Queue()
    results = {}
    running = {Worker(list(range(k, len(all_cases), WORKERS)), all_cases, tmp_path, inbox) for k in range(WORKERS)}

    def replace(worker, failure):
        running.discard(worker)
        if worker.next < len(worker.indices):
            results[worker.indices[worker.next]] = failure
            if worker.rest():
                running.add(Worker(worker.rest(), all_cases, tmp_path, inbox))

    while running:
        try:
            worker, msg = inbox.get(timeout=1.0)
        except queue.Empty:
            for worker in [w for w in running if time.monotonic() > w.deadline]:
                worker.process.kill()
                replace(worker, f"hang: no answer within {CASE_TIME_LIMIT_S} s")
            continue
        if worker not in running:
            continue
        if msg is None:
            tail = worker.stderr.read_text()[-500:]
            replace(worker, f"crash: the worker exited with {worker.process.returncode}: {tail}")
        elif "start" in msg:
            worker.deadline = time.monotonic() + CASE_TIME_LIMIT_S
        else:
            results[worker.indices[msg["case"]]] = msg
            worker.next = msg["case"] + 1
    return results


def parameters(md, case):
    """The parameter (and input) values in force: the defaults with the case's value."""
    values = {v.name: v.start for v in md.modelVariables if v.causality in ("parameter", "input")}
    if case["fmu"] == "Drawworks":
        values["hook_load"] = DRAWWORKS_HOOK_LOAD_N
    values[case["name"]] = decode(case["value"], case["type"])
    return values


def to_float(x):
    return float(x) if not isinstance(x, bool) else x


def hook_load_bound(p):
    """Bound on |hook load + P_back A_s| of the initial equilibrium (see the module doc)."""
    od, id_, m = (to_float(p[k]) for k in ("pipe_od", "pipe_id", "pipe_linear_mass"))
    length = to_float(p["bit_depth"]) or to_float(p["total_depth"])
    fluid = str(p["fluid_enabled"]).lower() in ("true", "1")
    steel = math.pi / 4 * (od * od - id_ * id_)
    rho = to_float(p["mud_density"]) if fluid else 0.0
    q = abs(m - rho * m / to_float(p["steel_density"]))  # buoyed by the displaced volume
    factors = [p[k] for k in ("mu_dynamic", "mu_cased", "mu_open") if k in p]
    mu = max(map(to_float, factors)) if int(p["initial_friction"]) != 1 else 0.0
    theta = to_float(p["final_inclination"])
    capstan = math.exp(1.01 * mu * theta)
    shift = to_float(p["annulus_back_pressure"]) * steel if fluid else 0.0
    return (1.0 + mu) * q * GRAVITY * length * capstan, shift


def string_failures(p, r):
    """What breaks the DynamicTorqueDrag bound of an accepted case (module doc)."""
    failures = []
    bound, shift = hook_load_bound(p)
    for when in ("initial", "final"):
        load = r[when]["hook_load"]
        if abs(load + shift) > bound * (1 + 1e-9) + 1.0:
            failures.append(f"{when} hook load {load:.6g} N beyond the bound {bound:.6g} N")
    drift = abs(r["final"]["hook_load"] - r["initial"]["hook_load"])
    if drift > 1e-6 * bound + 1e-3:
        failures.append(f"hook held still, yet the hook load moved by {drift:.3g} N")
    return failures


def drawworks_failures(p, r):
    """What breaks the Drawworks bounds of an accepted case (module doc)."""
    failures = []
    n, k, m = int(p["lines"]), to_float(p["sheave_efficiency"]), to_float(p["travelling_mass"])
    load = max(to_float(p["hook_load"]), 0.0)  # at initialization down to -1 N is read as 0
    per_line = (load + m * GRAVITY) / n
    # A heaving floor moves the crown (docs/rig.md, offshore), and a negative hook load (a
    # string pushing the hook up, taken as such once running) differs from the 0 the
    # drawworks started in equilibrium with: then nothing is at rest.
    heaving = any(to_float(p[name]) != 0.0 for name in ("rig_heave", "rig_heave_velocity"))
    heaving = heaving or to_float(p["hook_load"]) < 0.0
    for when in ("initial",) if heaving else ("initial", "rest"):
        o = r[when]
        for name, expected in (("fast_line_tension", per_line), ("dead_line_tension", per_line),
                               ("measured_hook_load", n * per_line), ("line_force", n * per_line)):
            if abs(o[name] - expected) > 1e-9 * expected + 1e-6:
                failures.append(f"{when}: {name} = {o[name]:.9g} N, at rest it is {expected:.9g} N")
        if o["motor_power"] != 0.0 or abs(o["hook_velocity"]) > 1e-9 or abs(o["hook_displacement"]) > 1e-9:
            failures.append(f"{when}: the brake holds, yet power {o['motor_power']:.3g} W, hook at "
                            f"{o['hook_displacement']:.3g} m moving at {o['hook_velocity']:.3g} m/s")
    o = r["final"]
    force = o["line_force"]
    low, high = force * k**n / n, force / (k**n * n)
    if force < 0.0:
        failures.append(f"line_force = {force:.6g} N: the lines cannot push")
    for name in ("fast_line_tension", "dead_line_tension"):
        if not low * (1 - 1e-9) - 1e-6 <= o[name] <= high * (1 + 1e-9) + 1e-6:
            failures.append(f"{name} = {o[name]:.6g} N outside [F K^n/n, F K^-n/n] = [{low:.6g}, {high:.6g}] N")
    torque_limit, power_limit = to_float(p["motor_torque_limit"]), to_float(p["motor_power_limit"])
    if abs(o["motor_torque"]) > torque_limit * (1 + 1e-12):
        failures.append(f"motor_torque = {o['motor_torque']:.6g} N.m beyond motor_torque_limit {torque_limit:.6g}")
    if abs(o["motor_power"]) > power_limit * (1 + 1e-9):
        failures.append(f"motor_power = {o['motor_power']:.6g} W beyond motor_power_limit {power_limit:.6g}")
    fall = (GRAVITY + load / m) * (REST_STEPS + HOIST_STEPS) * STEP_SIZE
    if o["hook_velocity"] > fall * (1 + 1e-9):
        failures.append(f"hook_velocity = {o['hook_velocity']:.6g} m/s down, faster than a fall at (m g + W)/m: {fall:.6g}")
    return failures


BOUNDS = {"DynamicTorqueDrag": string_failures, "Drawworks": drawworks_failures}
LONG_NUMBER = re.compile(r"\d{20}")


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    from fmpy import read_model_description

    for path in FMUS.values():
        assert path.exists(), "build the FMUs first: cargo run --release -p fmu_build"
    mds = {fmu: read_model_description(str(path)) for fmu, path in FMUS.items()}
    all_cases = [c for fmu, md in mds.items() for c in cases(fmu, md)]
    return mds, all_cases, run_cases(all_cases, tmp_path_factory.mktemp("hostile"))


def test_every_parameter_of_both_fmus_and_the_drawworks_inputs_are_covered(sweep):
    mds, all_cases, _ = sweep
    for fmu, md in mds.items():
        names = {c["name"] for c in all_cases if c["fmu"] == fmu}
        assert names == {v.name for v in md.modelVariables if swept(fmu, v)}, fmu
        assert len(names) > 20, fmu
    assert {"hook_load", "hook_speed_command", "wob_setpoint"} <= {c["name"] for c in all_cases if c["fmu"] == "Drawworks"}
    assert len(all_cases) > 400


def test_no_crash_no_hang_and_either_a_refusal_or_bounded_outputs(sweep):
    mds, all_cases, results = sweep
    failures = []
    for i, case in enumerate(all_cases):
        r = results.get(i, "no result")
        if isinstance(r, str):
            failures.append(f"{case['label']}: {r}")
            continue
        text = "\n".join(r["messages"])
        if LONG_NUMBER.search(text):
            failures.append(f"{case['label']}: a number printed as a run of 20 digits or more: {text!r}")
        if r["outcome"] == "refused at set":
            if f"{case['name']} = " not in text:
                failures.append(f"{case['label']}: refused without naming it: {text!r}")
            elif case["type"] == "Real" and "outside the valid range [" not in text:
                failures.append(f"{case['label']}: refused without the range: {text!r}")
            continue
        if r["outcome"] in ("refused at exit", "refused at step"):
            if not text.strip():
                failures.append(f"{case['label']}: {r['outcome']} without a message")
            continue
        for when in ("initial", "rest", "final"):
            bad = {k: x for k, x in (r[when] or {}).items() if not math.isfinite(x)}
            if bad:
                failures.append(f"{case['label']}: non-finite {when} outputs {bad}")
        if not any(f"{case['label']}: non-finite" in f for f in failures):
            p = parameters(mds[case["fmu"]], case)
            failures.extend(f"{case['label']}: {f}" for f in BOUNDS[case["fmu"]](p, r))
    assert not failures, "\n".join(failures)


def test_non_finite_and_huge_values_are_always_refused_at_set(sweep):
    _, all_cases, results = sweep
    for i, case in enumerate(all_cases):
        if case["type"] == "Real" and case["value"] in ("nan", "inf", "-inf", "1e+300"):
            assert isinstance(results[i], dict) and results[i]["outcome"] == "refused at set", case["label"]


@pytest.mark.parametrize("fmu, name, value", [
    ("DynamicTorqueDrag", "max_time_step", "1e-300"),
    ("DynamicTorqueDrag", "segment_length", "1e+300"),
    ("DynamicTorqueDrag", "build_radius", "1e-300"),
    ("Drawworks", "max_substep", "1e-300"),
    ("Drawworks", "line_stiffness", "1e+300"),
    ("Drawworks", "hook_load", "-1.0"),
])
def test_the_reported_cases_are_refused_with_their_range(sweep, fmu, name, value):
    _, all_cases, results = sweep
    i = next(i for i, c in enumerate(all_cases) if (c["fmu"], c["name"], c["value"]) == (fmu, name, value))
    if value == "-1.0":  # the bottom of hook_load's range: a master's rounding of 0, accepted
        assert results[i]["outcome"] == "accepted", results[i]["messages"]
        return
    assert results[i]["outcome"] == "refused at set"
    assert any(f"{name} = " in m and "outside the valid range [" in m for m in results[i]["messages"]), results[i]["messages"]


def test_range_ends_are_accepted_at_set(sweep):
    mds, all_cases, results = sweep
    ends = {(fmu, v.name): (v.min, v.max) for fmu, md in mds.items() for v in md.modelVariables if swept(fmu, v)}
    for i, case in enumerate(all_cases):
        lo, hi = ends[case["fmu"], case["name"]]
        value = decode(case["value"], case["type"])
        if case["type"] == "Real" and lo is not None and value in (float(lo), float(hi)):
            assert results[i]["outcome"] != "refused at set", (case["label"], results[i]["messages"])


if __name__ == "__main__":
    worker(sys.argv[1])
