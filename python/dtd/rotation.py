"""Regenerates the figures and numbers of docs/rotation.md: runs `dtd run` on the rotation
scenarios (scenarios/rotation/) and their non-turning counterparts, and plots them.

Usage: .venv/bin/python -m dtd.rotation   (after `cargo build --release --bins`)
"""

import json
import math
import sys
import tempfile
from pathlib import Path

from .figures import FIGURES, save  # noqa: E402 (first: matplotlib without a display)
import matplotlib.pyplot as plt  # noqa: E402
from . import ROOT, native  # noqa: E402

RPM = 30.0 / math.pi


def static_torque(scenario):
    """The soft-string rotating surface torque `dtd static` prints [N·m]."""
    return native.static_value(ROOT / scenario, "rotating surface torque")


def window(series, key, start):
    """The samples of `key` from `start` [s] on."""
    return [x for t, x in zip(series["time"], series[key]) if t >= start]


def mean(xs):
    """The arithmetic mean."""
    return sum(xs) / len(xs)


def mean_and_range(name, xs):
    """`name`_mean and `name`_range of the samples `xs`."""
    return {f"{name}_mean": mean(xs), f"{name}_range": max(xs) - min(xs)}


def plot_kilo(ax, series, key, **style):
    """`key` [k-units] of `series` versus time."""
    ax.plot(series["time"], [x / 1e3 for x in series[key]], **style)


def hook_loads_and_torque(ax, s, cases, title):
    """The hook loads of `cases` ((name, label), ...) on ax[0] under `title`, the surface
    torque of the last case on ax[1]."""
    for name, label in cases:
        plot_kilo(ax[0], s[name], "hook_load", label=label)
    ax[0].set_ylabel("hook load [kN]")
    ax[0].legend()
    ax[0].set_title(title)
    plot_kilo(ax[1], s[cases[-1][0]], "surface_torque", color="C1")
    ax[1].set_ylabel("surface torque [kN·m]")


def slips(series):
    """Times the bit starts to slip after sticking (speed above 20 rpm after below 0.5 rpm)."""
    times, stuck = [], False
    for t, w in zip(series["time"], series["bit_rotary_speed"]):
        if abs(w * RPM) < 0.5:
            stuck = True
        elif stuck and w * RPM > 20.0:
            times.append(t)
            stuck = False
    return times


def main():
    """Runs the cases, writes the figures and docs/rotation.json."""
    FIGURES.mkdir(parents=True, exist_ok=True)
    numbers = {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        cases = {
            "drilling_sliding": "scenarios/drilling_wob100.toml",
            "drilling_60rpm": "scenarios/rotation/drilling_wob100_60rpm.toml",
            "trip_out": "scenarios/trip_out_trapezoidal.toml",
            "trip_out_60rpm": "scenarios/rotation/trip_out_rotating.toml",
            "as_narrow": "scenarios/rotation/aarsnes_shor_well_b_default_friction.toml",
            "as_wide": "scenarios/rotation/aarsnes_shor_well_b_wide_band.toml",
        }
        s = {name: native.run(ROOT / path, tmp / name) for name, path in cases.items()}

    # Drilling: sliding versus rotating.
    fig, ax = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    hook_loads_and_torque(
        ax,
        s,
        [("drilling_sliding", "sliding (not turning)"), ("drilling_60rpm", "rotating at 60 rpm")],
        "Paper's drilling case, WOB 100 kN, ROP 36 m/h: sliding and rotating at 60 rpm",
    )
    r = s["drilling_60rpm"]
    ax[2].plot(r["time"], [x * RPM for x in r["top_drive_speed"]], label="top drive")
    ax[2].plot(r["time"], [x * RPM for x in r["bit_rotary_speed"]], label="bit")
    ax[2].set_ylabel("rotary speed [rpm]")
    ax[2].set_xlabel("time [s]")
    ax[2].legend()
    save(fig, "rotation_drilling_wob100_60rpm.png")
    for name in ["drilling_sliding", "drilling_60rpm"]:
        numbers[name] = mean_and_range("hook_load_40_60", window(s[name], "hook_load", 40.0))
    numbers["drilling_60rpm"].update(mean_and_range("surface_torque_40_60", window(r, "surface_torque", 40.0)))
    numbers["drilling_60rpm"]["static_rotating_torque"] = static_torque(cases["drilling_60rpm"])

    # Trip out: not turning versus turning.
    fig, ax = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    hook_loads_and_torque(
        ax,
        s,
        [("trip_out", "not turning"), ("trip_out_60rpm", "turning at 60 rpm")],
        "Paper's trapezoidal trip out (10 m in 20 s), no fluid: with and without rotation",
    )
    ax[1].set_xlabel("time [s]")
    save(fig, "rotation_trip_out_60rpm.png")
    for name in ["trip_out", "trip_out_60rpm"]:
        hl = s[name]["hook_load"]
        cruise = [x for t, x in zip(s[name]["time"], hl) if 10.0 <= t <= 20.0]
        numbers[name] = {"initial": hl[0], "peak": max(hl), "cruise_mean": mean(cruise), "final": hl[-1]}
    numbers["trip_out_60rpm"]["surface_torque_final"] = s["trip_out_60rpm"]["surface_torque"][-1]

    # Aarsnes & Shor well B.
    fig, ax = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    for name, label in [("as_narrow", "their well B, our default friction (Karnopp, δ = 1e-4 m/s)"), ("as_wide", "our string table and law, band 0.11 m/s (= their 1.5 rad/s)")]:
        plot_kilo(ax[0], s[name], "surface_torque", label=label)
        ax[1].plot(s[name]["time"], [x * RPM for x in s[name]["bit_rotary_speed"]], label=label)
    t_bo, f_ratio = 19.53e3, 0.65
    for value, label in [(t_bo, "A&S break-off ∫μ_s q g sin φ r ds"), (t_bo * (2 * f_ratio - 1), "A&S minimum T_bo (2 f − 1)")]:
        ax[0].axhline(value / 1e3, color="k", linestyle="--", linewidth=0.8)
        ax[0].text(0.5, value / 1e3 + 0.3, label, fontsize=8)
    ax[0].set_ylabel("surface torque [kN·m]")
    ax[0].legend(loc="lower right")
    ax[0].set_title("Aarsnes & Shor (2018) well B, off bottom at 40 rpm, stiff speed-controlled top drive")
    ax[1].set_ylabel("bit speed [rpm]")
    ax[1].set_xlabel("time [s]")
    save(fig, "rotation_aarsnes_shor_well_b.png")
    for name in ["as_narrow", "as_wide"]:
        torque = window(s[name], "surface_torque", 10.0)
        speed = window(s[name], "bit_rotary_speed", 10.0)
        times = slips(s[name])
        numbers[name] = {
            "first_peak": max(s[name]["surface_torque"][:1000]),
            "max_torque_after_10s": max(torque),
            "min_torque_after_10s": min(torque),
            "bit_rpm_min": min(speed) * RPM,
            "bit_rpm_max": max(speed) * RPM,
            "slip_starts": times,
        }
    numbers["as_narrow"]["static_rotating_torque"] = static_torque(cases["as_narrow"])
    (ROOT / "docs" / "rotation.json").write_text(json.dumps(numbers, indent=1))
    json.dump(numbers, sys.stdout, indent=1)


if __name__ == "__main__":
    main()
