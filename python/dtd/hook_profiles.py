"""Hook profiles for Python drivers of the FMU: the same formulas as src/scenario.rs
(`HookProfile::kinematics`), which drives `dtd run`. They cannot drift apart unnoticed:
tests/python/test_fmu.py feeds the FMU with these and compares with `dtd run` at 0.1%.
Each returns displacement [m, + down], velocity [m/s] and acceleration [m/s^2]."""

import numpy as np


def trapezoidal(t, distance, start, duration, ramp):
    """Accelerate for `ramp` s, cruise, decelerate for the last `ramp` s."""
    t = np.asarray(t, dtype=float)
    tau = np.clip(t - start, 0.0, duration)
    v_max = distance / (duration - ramp)
    a = v_max / ramp
    rest = duration - tau
    inside = (t > start) & (t < start + duration)
    u = np.where(
        tau < ramp,
        0.5 * a * tau**2,
        np.where(tau <= duration - ramp, 0.5 * a * ramp**2 + v_max * (tau - ramp), distance - 0.5 * a * rest**2),
    )
    v = np.where(tau < ramp, a * tau, np.where(tau <= duration - ramp, v_max, a * rest))
    acc = np.where(inside, np.where(tau < ramp, a, np.where(tau <= duration - ramp, 0.0, -a)), 0.0)
    return u, v, acc


def parabolic(t, distance, start, duration):
    """Parabolic velocity 6 D/T x (1 - x), x = (t - start) / T."""
    t = np.asarray(t, dtype=float)
    x = np.clip((t - start) / duration, 0.0, 1.0)
    inside = (x > 0.0) & (x < 1.0)
    u = distance * x * x * (3.0 - 2.0 * x)
    v = 6.0 * distance / duration * x * (1.0 - x)
    acc = np.where(inside, 6.0 * distance / duration**2 * (1.0 - 2.0 * x), 0.0)
    return u, v, acc


def constant_rop(t, rop, start=0.0):
    """Sliding drilling: u = rop (t - start) from `start`."""
    t = np.asarray(t, dtype=float)
    moving = t >= start
    return np.where(moving, rop * (t - start), 0.0), np.where(moving, rop, 0.0), 0.0 * t
