"""The paper's cases (SPEC section 4) as FMU parameter sets and input signals, and the
string FMU running such a case (`Cases`), shared by the figure/report script, the pumps
script and the claim tests."""

import time as clock
from dataclasses import dataclass

import numpy as np

from .fmu import Fmu
from .hook_profiles import constant_rop, parabolic, trapezoidal

#: The outputs every case records.
OUTPUTS = [
    "hook_load",
    "bit_displacement",
    "bit_velocity",
    "stick_fraction",
    "min_effective_force",
    "string_stretch",
    "standpipe_pressure",
    "bottom_hole_pressure",
]

STOP = 60.0
TRIP = dict(distance=10.0, start=5.0, duration=20.0)  # 10 m in 20 s, from t = 5 s
RAMP = 2.0
ROP = 36.0 / 3600.0  # 36 m/h
HOOK_STOPS = TRIP["start"] + TRIP["duration"]


def hook_motion(mode, direction):
    """Hook displacement function for a trip: mode 'trapezoidal' or 'parabolic', direction
    'out' (up, negative displacement) or 'in'."""
    distance = -TRIP["distance"] if direction == "out" else TRIP["distance"]
    if mode == "trapezoidal":
        return lambda t: trapezoidal(t, distance, TRIP["start"], TRIP["duration"], RAMP)[0]
    return lambda t: parabolic(t, distance, TRIP["start"], TRIP["duration"])[0]


def trip(model="elastic_karnopp", mode="trapezoidal", direction="out", fluid=False, **extra):
    """(parameters, hook, wob) of a trip with the bit off bottom."""
    parameters = dict(
        friction_model=model,
        initial_friction="pick_up" if direction == "out" else "slack_off",
        fluid_enabled=fluid,
    )
    parameters.update(extra)
    return parameters, hook_motion(mode, direction), lambda t: 0.0 * np.asarray(t)


def drilling(mean, amplitude=0.0, frequency=1.0, mu_dynamic=None, mu_ratio=1.25, **extra):
    """(parameters, hook, wob) of sliding drilling at ROP 36 m/h, in mud, with
    WOB = mean + amplitude sin(2 pi f t) [N]."""
    parameters = dict(friction_model="elastic_karnopp", initial_friction="slack_off", fluid_enabled=True)
    if mu_dynamic is not None:
        parameters.update(mu_dynamic=mu_dynamic, mu_static=mu_ratio * mu_dynamic)
    parameters.update(extra)

    def wob(t):
        return mean + amplitude * np.sin(2.0 * np.pi * frequency * np.asarray(t))

    return parameters, lambda t: constant_rop(t, ROP)[0], wob


def stable(result, window=20.0):
    """Mean hook load over the last `window` seconds [N]."""
    return float(np.mean(result["hook_load"][result.time >= result.time[-1] - window]))


def oscillation(result, signal="hook_load", start=HOOK_STOPS + 5.0):
    """Standard deviation of a signal after `start` [its unit]."""
    return float(np.std(result[signal][result.time >= start]))


@dataclass
class Result:
    """Outputs at t = 0 and after every step, the final friction states and the wall time."""

    time: np.ndarray
    hook_displacement: np.ndarray
    wob: np.ndarray
    outputs: dict
    friction_states: str
    segment_length: float
    wall_time: float

    def __getitem__(self, name):
        return self.outputs[name]


class Cases(Fmu):
    """The string FMU, unpacked once; each case runs on a fresh instance."""

    def started(self, parameters, wob0=0.0, messages=None):
        """A fresh instance in StepComplete with `parameters` and the WOB at `wob0` [N]."""
        instance = self.instantiate(messages=messages)
        instance.start({**parameters, "wob": wob0})
        return instance

    def initial_hook_load(self, parameters, wob=0.0):
        """Hook load of the initial static equilibrium (no step)."""
        instance = self.started(parameters, wob)
        load = instance.get("hook_load")
        instance.fmu.freeInstance()
        return load

    def run(self, parameters, hook, wob, stop, step=0.01, pump=None):
        """Runs to `stop` with hook(t) -> displacement and wob(t) -> WOB [N] sampled at
        every step and linearly interpolated between (slopes as input derivatives);
        pump(t) -> pump rate [m3/s], when given, is set at every step's start and held."""
        t = np.linspace(0.0, stop, int(round(stop / step)) + 1)
        u, w = np.asarray(hook(t), dtype=float), np.asarray(wob(t), dtype=float)
        started = clock.perf_counter()
        q = None if pump is None else np.asarray(pump(t), dtype=float)
        if q is not None:
            parameters = {**parameters, "pump_rate": q[0]}
        instance = self.started(parameters, w[0])
        held = None if q is None else {"pump_rate": q}
        outputs = instance.run(t, {"hook_displacement": u, "wob": w}, OUTPUTS, held)
        states = instance.get("friction_states")
        segment = instance.get("segment_length")
        instance.free()
        wall = clock.perf_counter() - started
        return Result(t, u, w, outputs, states, segment, wall)
