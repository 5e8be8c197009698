"""Hook profiles for Python drivers of the FMU, the same formulas as src/scenario.rs."""

import numpy as np


def trapezoidal(t, distance, start, duration, ramp):
    """Displacement [m, + down]: accelerate for `ramp` s, cruise, decelerate for `ramp` s."""
    tau = np.clip(np.asarray(t, dtype=float) - start, 0.0, duration)
    v_max = distance / (duration - ramp)
    a = v_max / ramp
    rest = duration - tau
    return np.where(
        tau < ramp,
        0.5 * a * tau**2,
        np.where(tau <= duration - ramp, 0.5 * a * ramp**2 + v_max * (tau - ramp), distance - 0.5 * a * rest**2),
    )
