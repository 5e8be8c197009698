"""The paper's cases (SPEC section 4) as FMU parameter sets and input signals, shared by the
figure/report script and the claim tests."""

import numpy as np

from hook_profiles import constant_rop, parabolic, trapezoidal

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
