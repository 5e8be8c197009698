"""The stick-slip cycle of a turning scenario and how it moves with the mesh (issue 20):
runs `dtd run` on copies of a scenario with other segment lengths and time steps and
measures the cycle (torque and bit-speed extremes, period, high-frequency content).

Usage (after `cargo build --release --bins`):
  .venv/bin/python -m dtd.stick_slip convergence SCENARIO [--from T] [--json OUT]
  .venv/bin/python -m dtd.stick_slip compare
The second draws docs/figures/rotation_aarsnes_shor_comparison.png: our well B beside the
authors' code (docs/data/aarsnes_shor_well_b.csv, see docs/data/README.md).
"""

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from .figures import FIGURES, save  # noqa: E402 (first: matplotlib without a display)
import matplotlib.pyplot as plt  # noqa: E402
from . import ROOT, native  # noqa: E402

if os.environ.get("DTD"):  # another build of dtd, e.g. to measure before a change
    native.DTD = Path(os.environ["DTD"])
RPM = 30.0 / math.pi
REFERENCE = ROOT / "docs" / "data" / "aarsnes_shor_well_b.csv"


def slip_starts(t, bit):
    """Times the bit starts to slip after standing still (above 20 rpm after below 0.5 rpm)."""
    times, stuck = [], False
    for ti, w in zip(t, bit * RPM):
        if abs(w) < 0.5:
            stuck = True
        elif stuck and w > 20.0:
            times.append(float(ti))
            stuck = False
    return times


def cycle(t, motor, surface, bit, start):
    """The cycle's measures from `start` [s] on: torque extremes [kN·m], bit-speed extremes
    [rpm], mean slip-to-slip period [s] and the spread of the intervals, the bit speed's rms
    about its own 1 s and 0.1 s moving means [rpm] (content above about 1 Hz and 10 Hz)."""
    late = t >= start
    step = t[1] - t[0]

    def about_mean(seconds):
        width = max(1, int(round(seconds / step)))
        smooth = np.convolve(bit, np.ones(width) / width, mode="same")
        inner = late & (t >= t[0] + seconds) & (t <= t[-1] - seconds)
        return float(np.sqrt(np.mean((bit[inner] - smooth[inner]) ** 2)) * RPM)

    starts = [s for s in slip_starts(t, bit) if s >= start]
    intervals = np.diff(starts)

    def per_cycle(x, pick):
        """The mean over the whole cycles (slip to slip) of `pick` of `x` in each."""
        values = [pick(x[(t >= a) & (t < b)]) for a, b in zip(starts, starts[1:])]
        return float(np.mean(values)) if values else float("nan")

    return {
        "cycle_motor_max": per_cycle(motor, np.max) / 1e3,
        "cycle_motor_min": per_cycle(motor, np.min) / 1e3,
        "cycle_bit_rpm_max": per_cycle(bit, np.max) * RPM,
        "motor_torque_max": float(motor[late].max() / 1e3),
        "motor_torque_min": float(motor[late].min() / 1e3),
        "surface_torque_max": float(surface[late].max() / 1e3),
        "surface_torque_min": float(surface[late].min() / 1e3),
        "bit_rpm_max": float(bit[late].max() * RPM),
        "bit_rpm_min": float(bit[late].min() * RPM),
        "period": float(intervals.mean()) if len(intervals) else float("nan"),
        "period_spread": float(intervals.max() - intervals.min()) if len(intervals) else float("nan"),
        "slips": len(starts),
        "bit_rpm_rms_1s": about_mean(1.0),
        "bit_rpm_rms_0.1s": about_mean(0.1),
    }


def ours(series, start):
    """`cycle` of a `dtd run` time series."""
    return cycle(
        series["time"],
        series["top_drive_torque"],
        series["surface_torque"],
        series["bit_rotary_speed"],
        start,
    )


def theirs(start):
    """`cycle` of the authors' code (docs/data/aarsnes_shor_well_b.csv)."""
    d = np.genfromtxt(REFERENCE, delimiter=",", names=True, skip_header=3)
    return cycle(d["time"], d["motor_torque"], d["top_torque"], d["bit_speed"], start)


def variant(scenario, segment_length, time_step):
    """A hidden copy of `scenario` beside it (its files resolve) with [model.numerics] set
    (the scenario has none)."""
    text = Path(scenario).read_text()
    assert "[model.numerics]" not in text, "the scenario sets its own numerics"
    name = f"{Path(scenario).stem}_{segment_length:g}m_{time_step:g}s.toml"
    copy = Path(scenario).parent / f".{name}"
    copy.write_text(
        text.replace(
            "[model.friction]",
            f"[model.numerics]\nsegment_length = {segment_length}\nmax_time_step = {time_step}\n\n[model.friction]",
            1,
        )
    )
    return copy


def convergence(scenario, start, out):
    """The table of `cycle` at Δs 9, 4.5, 2.25 m (Δt 2e-4 s) and at 9 m with Δt/2."""
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for ds, dt in [(9.0, 2e-4), (9.0, 1e-4), (4.5, 2e-4), (2.25, 2e-4)]:
            copy = variant(scenario, ds, dt)
            try:
                series = native.run(copy, Path(tmp) / copy.stem)
            finally:
                copy.unlink()
            rows[f"{ds:g} m, {dt:g} s"] = ours(series, start)
    keys = list(next(iter(rows.values())).keys())
    print("case".ljust(18) + "".join(k[:14].rjust(15) for k in keys))
    for name, row in rows.items():
        print(name.ljust(18) + "".join(f"{row[k]:15.3f}" for k in keys))
    if out:
        Path(out).write_text(json.dumps(rows, indent=1))
    return rows


def compare(start):
    """Our well B (scenarios/rotation/aarsnes_shor_well_b.toml) beside theirs: the figure and
    both cycles."""
    with tempfile.TemporaryDirectory() as tmp:
        s = native.run(ROOT / "scenarios/rotation/aarsnes_shor_well_b.toml", Path(tmp) / "b")
    d = np.genfromtxt(REFERENCE, delimiter=",", names=True, skip_header=3)
    fig, ax = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    ax[0].plot(d["time"], d["motor_torque"] / 1e3, label="Aarsnes & Shor's code (1000 cells, upwind)", color="k")
    ax[0].plot(s["time"], s["top_drive_torque"] / 1e3, label="ours (9 m segments, central differences)", color="C1", alpha=0.8)
    ax[0].set_ylabel("motor torque [kN·m]")
    ax[0].legend(loc="lower right")
    ax[0].set_title("Aarsnes & Shor (2018) well B, off bottom, set point 40 rpm through a 1 s filter")
    ax[1].plot(d["time"], d["bit_speed"] * RPM, color="k")
    ax[1].plot(s["time"], s["bit_rotary_speed"] * RPM, color="C1", alpha=0.8)
    ax[1].set_ylabel("bit speed [rpm]")
    ax[1].set_xlabel("time [s]")
    FIGURES.mkdir(parents=True, exist_ok=True)
    save(fig, "rotation_aarsnes_shor_comparison.png")
    both = {"theirs": theirs(start), "ours": ours(s, start)}
    json.dump(both, sys.stdout, indent=1)
    return both


def main():
    """Command line."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("convergence")
    c.add_argument("scenario")
    c.add_argument("--from", dest="start", type=float, default=20.0)
    c.add_argument("--json")
    k = sub.add_parser("compare")
    k.add_argument("--from", dest="start", type=float, default=20.0)
    a = p.parse_args()
    if a.command == "convergence":
        convergence(a.scenario, a.start, a.json)
    else:
        compare(a.start)


if __name__ == "__main__":
    main()
