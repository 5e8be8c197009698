"""The paper's vibrating-WOB study redone with the bit on bottom (issue 9).

The paper prescribes WOB = 100 + 50 sin(2 pi t) kN at the bit while the hook slides at
36 m/h. With the bit on bottom the WOB is the rock's reaction; what vibrates is a force
at the bit (`[model.bit] oscillator_force`, 1 Hz: an agitator's pulses, no shock tool).
The driller lowers the hook at 36 m/h (`scenarios/rig/vibrating_wob.toml`); this script
runs it through `dtd rig` with the force at 0, 25 and 50 kN, and at 50 kN without bit
torque (`bit_friction = 0`), and writes, per case, what the driller sees (hook load, the
weight indicator's surface WOB) and what the bit sees (downhole WOB, ROP, bit torque),
averaged over the last 60 s (60 whole cycles):

    .venv/bin/python -m dtd.vibrating_wob [--out docs/figures]

-> drilling_vibrating_wob.csv and drilling_vibrating_wob.png.
"""

import argparse
import csv
import math
import re
import subprocess
import tempfile
import tomllib
from pathlib import Path

import numpy as np

from . import DTD, ROOT

SCENARIO = ROOT / "scenarios" / "rig" / "vibrating_wob.toml"
# (oscillating force [N], bit_friction or None for the scenario's)
CASES = [(0.0, None), (25e3, None), (50e3, None), (50e3, 0.0)]
SETTLED_S = 60.0


def run(force, bit_friction, folder):
    """`dtd rig` on the scenario with the oscillating force `force` [N] (and the bit's
    friction `bit_friction`, if given): the time series."""
    text = re.sub(r"(?m)^oscillator_force = .*$", f"oscillator_force = {force!r}", SCENARIO.read_text())
    if bit_friction is not None:
        text = text.replace("[model.bit]\n", f"[model.bit]\nbit_friction = {bit_friction!r}\n")
    name = f"{force:.0f}_{bit_friction}"
    scenario = Path(folder) / f"vibrating_wob_{name}.toml"
    scenario.write_text(text)
    out = Path(folder) / f"out_{name}"
    subprocess.run([str(DTD), "rig", str(scenario), "--out", str(out)], check=True, capture_output=True)
    return np.genfromtxt(out / "timeseries.csv", delimiter=",", names=True)


def label(force, bit_friction):
    return f"{force / 1e3:g} kN" + ("" if bit_friction is None else f", mu_b {bit_friction:g}")


def constant_speed_wob(scenario=SCENARIO):
    """The downhole WOB the drilling law needs for the hook speed at the end of the lever
    with the bit turning at the motor's speed: W* + 2 pi zeta eps a v / Omega [N] (the bit's
    defaults, src/bit.rs, unless the scenario sets them)."""
    with open(scenario, "rb") as f:
        data = tomllib.load(f)
    bit = {"wob_threshold": 40e3, "cutting_ratio": 0.8, "specific_energy": 175e6,
           "bit_diameter": 8.5 * 0.0254, "motor_speed": 150 * math.pi / 30}  # fmt: skip
    bit.update({k: v for k, v in data["model"]["bit"].items() if k in bit})
    v = data["driller"]["speed"][-1][1]
    a = bit["bit_diameter"] / 2
    return bit["wob_threshold"] + 2 * math.pi * bit["cutting_ratio"] * bit["specific_energy"] * a * v / bit["motor_speed"]


def summary(case, series):
    """What the driller and the bit see over the last SETTLED_S seconds."""
    late = series["time"] >= series["time"][-1] - SETTLED_S
    hook, surface, downhole = (series[n][late] for n in ["hook_load", "surface_wob", "wob_downhole"])
    torque = series["bit_torque"][late]
    return {
        "case": label(*case),
        "hook_load_kN": hook.mean() / 1e3,
        "hook_load_amplitude_kN": (hook.max() - hook.min()) / 2e3,
        "surface_wob_kN": surface.mean() / 1e3,
        "surface_wob_amplitude_kN": (surface.max() - surface.min()) / 2e3,
        "downhole_wob_kN": downhole.mean() / 1e3,
        "downhole_wob_min_kN": downhole.min() / 1e3,
        "downhole_wob_max_kN": downhole.max() / 1e3,
        "rop_m_h": series["rop_m_h"][late].mean(),
        "bit_torque_kNm": torque.mean() / 1e3,
        "bit_torque_amplitude_kNm": (torque.max() - torque.min()) / 2e3,
    }


def plot(results, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("hook_load", "hook load [kN]", 1e-3), ("surface_wob", "surface WOB [kN]", 1e-3),
              ("wob_downhole", "downhole WOB [kN]", 1e-3), ("rop_m_h", "ROP [m/h]", 1.0)]  # fmt: skip
    fig, axes = plt.subplots(len(panels), 2, figsize=(12, 10), sharex="col", gridspec_kw={"width_ratios": [3, 1]})
    for case, series in results:
        t = series["time"]
        zoom = t >= t[-1] - 5.0
        for row, (name, ylabel, factor) in enumerate(panels):
            for col, keep in enumerate([slice(None), zoom]):
                axes[row, col].plot(t[keep], series[name][keep] * factor, lw=0.7, label=f"force {label(*case)}")
            axes[row, 0].set_ylabel(ylabel)
    axes[0, 0].set_title("driller's view (top two) and the bit's (bottom two), 1 Hz force at the bit")
    axes[0, 1].set_title("last 5 s")
    axes[0, 0].legend(fontsize=8)
    for col in range(2):
        axes[-1, col].set_xlabel("time [s]")
    fig.suptitle("Vibrating WOB with the bit on bottom: sliding at 36 m/h in the paper's well")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "figures")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        results = [(case, run(*case, folder)) for case in CASES]
    rows = [summary(case, series) for case, series in results]
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "drilling_vibrating_wob.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: v if isinstance(v, str) else f"{v:.4g}" for k, v in r.items()} for r in rows)
    plot(results, args.out / "drilling_vibrating_wob.png")
    print(f"constant-speed downhole WOB for the lever's speed: {constant_speed_wob() / 1e3:.2f} kN")
    print("| force at the bit | hook load | surface WOB | downhole WOB (min-max) | ROP | bit torque |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['case']} | {r['hook_load_kN']:.1f} ± {r['hook_load_amplitude_kN']:.1f} kN "
            f"| {r['surface_wob_kN']:.1f} ± {r['surface_wob_amplitude_kN']:.1f} kN "
            f"| {r['downhole_wob_kN']:.1f} kN ({r['downhole_wob_min_kN']:.0f}-{r['downhole_wob_max_kN']:.0f}) "
            f"| {r['rop_m_h']:.2f} m/h | {r['bit_torque_kNm']:.2f} ± {r['bit_torque_amplitude_kNm']:.2f} kN·m |"
        )


if __name__ == "__main__":
    main()
