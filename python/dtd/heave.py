"""Drilling from a heaving floater (docs/rig.md "Offshore", SPEC §12): the three
scenarios `scenarios/rig/heave_drilling_{none,passive,active}.toml` run by `dtd rig`, their
downhole WOB, hook load and heave residual side by side, and the settled numbers.

    .venv/bin/python -m dtd.heave [--out docs/figures]

runs `dtd rig` on each into out/rig/heave_drilling_<mode>/ (`--reuse` reads what is
there), writes `heave_drilling.png` and `heave_drilling.csv` (every mode's time series) and
prints the table of docs/rig.md.
"""

import argparse
import csv
import subprocess
import tempfile
import tomllib
from pathlib import Path

import numpy as np

from . import DRAWWORKS_FMU, DTD, FMU_DIR, ROOT
from . import rig_masters

MODES = ["none", "passive", "active"]
SCENARIOS = {m: ROOT / "scenarios" / "rig" / f"heave_drilling_{m}.toml" for m in MODES}
# The columns plotted and tabled: timeseries.csv name, label, factor to the unit shown.
COLUMNS = [
    ("wob_downhole", "downhole WOB [kN]", 1e-3),
    ("hook_load", "hook load of the string [kN]", 1e-3),
    ("hook_heave_residual", "hook heave residual [m]", 1.0),
]
# The settled window [s]: the heave is in from 120 s (start 100 s, 20 s ramp).
SETTLED = {m: (140.0, 220.0) for m in MODES}
#: The wave period of the scenarios [s]: the window of `compare`'s means.
WAVE_PERIOD = 10.0
#: Where `dtd rig` writes each mode's results (as scripts/rig.sh).
OUT = ROOT / "out" / "rig"


def run_native(mode, reuse=False):
    """`dtd rig` on the mode's scenario into out/rig/heave_drilling_<mode> (`reuse`: read
    what is there); returns {column: array} of timeseries.csv."""
    folder = OUT / f"heave_drilling_{mode}"
    if not (reuse and (folder / "timeseries.csv").exists()):
        subprocess.run([str(DTD), "rig", str(SCENARIOS[mode]), "--out", str(folder)], check=True, capture_output=True)
    with open(folder / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def settled(series, mode):
    """The samples of `series` within the mode's settled window."""
    t = series["time"]
    return (t >= SETTLED[mode][0]) & (t <= SETTLED[mode][1])


def summary(series, mode):
    """Settled mean, minimum and maximum of every column, and the motor's largest power."""
    s = settled(series, mode)
    out = {k: (series[k][s].mean(), series[k][s].min(), series[k][s].max()) for k, _, _ in COLUMNS}
    out["motor_power"] = np.abs(series["motor_power"][s]).max()
    out["compensator_stroke"] = (series["compensator_stroke"][s].min(), series["compensator_stroke"][s].max())
    return out


#: Heave.ssp (rig/heave/): the Heave signal FMU, the string and the drawworks, passive.
HEAVE_SSP = FMU_DIR / "Heave.ssp"
#: What the libcosim runs record, as `dtd rig`'s columns (hook load first).
RECORDED = [
    ("string", "hook_load"),
    ("string", "wob_downhole"),
    ("drawworks", "hook_heave_residual"),
    ("drawworks", "compensator_stroke"),
    ("drawworks", "hook_displacement"),
    ("heave", "rig_heave"),
]
#: The Integer twins (libcosim ignores FMI 2.0 Enumerations) of the scenarios' [drawworks]
#: Enumerations: name -> (twin, {item: index}).
ENUMERATION_TWINS = {
    "control_mode": ("control_mode_index", {"speed_command": 1, "autodriller": 2}),
    "heave_compensation": ("heave_compensation_index", {"none": 1, "passive": 2, "active": 3}),
}


def mode_parameters(mode):
    """What Heave.ssp's drawworks must be set to ({(component, name): value}) to be the
    mode's scenario: every parameter drawworks.ssv sets goes back to the FMU's default
    unless the scenario's [drawworks] sets it, and the scenario's [drawworks] is set whole
    (Enumerations through their Integer twins), so the two cannot drift apart. The
    string's bottom offset is checked against the scenario's (the rest of string.ssv is
    the scenarios' shared string)."""
    import fmpy

    with open(SCENARIOS[mode], "rb") as f:
        scenario = tomllib.load(f)
    bottom = scenario["model"]["bit"]["bottom_offset"]
    with tempfile.TemporaryDirectory() as folder:
        components, _ = rig_masters.read_ssp(HEAVE_SSP, folder)
    assert float(components["string"].parameters["bottom_offset"][1]) == bottom, (SCENARIOS[mode], bottom)
    described = {v.name: v for v in fmpy.read_model_description(str(DRAWWORKS_FMU)).modelVariables}
    cast = {"Real": float, "Integer": int, "Boolean": lambda v: v in (True, "true", "1")}
    out = {}
    for name in components["drawworks"].parameters:
        v = described[name]
        out[("drawworks", name)] = cast[v.type](v.start)
    for name, value in scenario.get("drawworks", {}).items():
        if name in ENUMERATION_TWINS:
            name, value = ENUMERATION_TWINS[name][0], ENUMERATION_TWINS[name][1][value]
        out[("drawworks", name)] = cast[described[name].type](value)
    return out


def run_libcosim(mode, h=0.005):
    """The mode's scenario in OSP libcosim from Heave.ssp at step `h` [s]: time and the
    `RECORDED` quantities after every step."""
    driller = rig_masters.Driller.from_scenario(SCENARIOS[mode])
    duration = rig_masters.scenario_duration(SCENARIOS[mode])
    parameters = {("drawworks", "wob_setpoint"): points_at_start(driller), **mode_parameters(mode)}
    return rig_masters.run_libcosim(h, driller, duration, HEAVE_SSP, RECORDED, parameters)


def points_at_start(driller):
    return float(rig_masters.points_at(driller.wob_setpoint, 0.0))


def compare(run, native):
    """Difference of each recorded quantity between a run (libcosim's rows, or another
    `dtd rig` run as a dict) and `dtd rig` at the native output times, relative to the
    native quantity's largest magnitude (the residual and the stroke: to the 2 m heave
    amplitude): `name` the largest at any sample, `name@period` the largest difference of
    the means over each wave period (the samples of (0, 10], (10, 20], ... s), `name@swing`
    that of their standard deviations about those means. The string's friction makes
    single samples sensitive (docs/rig.md §10: a native run with the bottom 1 nm deeper
    differs as much), the means over a wave period are not."""
    table = np.column_stack([native["time"]] + [native[v] for _, v in RECORDED])
    if isinstance(run, dict):
        run = np.column_stack([run["time"]] + [run[v] for _, v in RECORDED])
    i, j = rig_masters.common_samples(run, table)
    t = table[i, 0]
    windows = np.floor((t - 1e-6) / WAVE_PERIOD)  # (0, 10], (10, 20], ... s (times drift by 1e-8)
    out = {}
    for c, (_, name) in enumerate(RECORDED, start=1):
        scale = 2.0 if name in ("hook_heave_residual", "compensator_stroke", "hook_displacement", "rig_heave") else np.max(np.abs(table[i, c]))
        diff = run[j, c] - table[i, c]
        out[name] = float(np.max(np.abs(diff)) / scale)
        periods = [windows == w for w in np.unique(windows)]
        out[f"{name}@period"] = float(max(abs(diff[p].mean()) for p in periods) / scale)
        swings = [abs(run[j, c][p].std() - table[i, c][p].std()) for p in periods]
        out[f"{name}@swing"] = float(max(swings) / scale)
    out["samples"] = len(i)
    return out


def figure(runs, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"none": "tab:red", "passive": "tab:blue", "active": "tab:green"}
    fig, axes = plt.subplots(len(COLUMNS) + 1, 1, figsize=(11, 11), sharex=True)
    longest = max(runs.values(), key=lambda r: len(r["time"]))
    axes[0].plot(longest["time"], longest["rig_heave"], color="black", lw=1)
    axes[0].set_ylabel("rig heave [m, + up]")
    axes[0].set_title("Drilling from a floater, 2 m heave at 10 s, autodriller at 100 kN: heave compensation none, passive, active")
    for ax, (name, label, factor) in zip(axes[1:], COLUMNS):
        for mode, series in runs.items():
            ax.plot(series["time"], series[name] * factor, color=colours[mode], lw=0.9, label=mode)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", ncol=3)
    axes[-1].set_xlabel("time [s]")
    for ax in axes:
        ax.axvspan(*SETTLED["passive"], color="0.93", zorder=-1)
    fig.tight_layout()
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / "heave_drilling.png", dpi=110)
    with open(out / "heave_drilling.csv", "w", newline="") as f:
        w = csv.writer(f)
        names = ["rig_heave"] + [c for c, _, _ in COLUMNS] + ["compensator_stroke", "surface_wob", "motor_power"]
        w.writerow(["mode", "time"] + names)
        for m, series in runs.items():
            for i, t in enumerate(series["time"]):
                w.writerow([m, f"{t:.4f}"] + [f"{series[n][i]:.6g}" for n in names])


def table(runs):
    print(f"| mode | downhole WOB [kN] mean (min-max) | hook load [kN] mean (min-max) | residual [m] (min-max) | stroke [m] (min-max) | largest motor power [kW] |")
    print("|---|---|---|---|---|---|")
    for mode, series in runs.items():
        s = summary(series, mode)
        w, h, r = (s[k] for k, _, _ in COLUMNS)
        print(
            f"| {mode} | {w[0] / 1e3:.1f} ({w[1] / 1e3:.1f} to {w[2] / 1e3:.1f}) | {h[0] / 1e3:.1f} ({h[1] / 1e3:.1f} to {h[2] / 1e3:.1f}) "
            f"| {r[1]:+.3f} to {r[2]:+.3f} | {s['compensator_stroke'][0]:+.2f} to {s['compensator_stroke'][1]:+.2f} | {s['motor_power'] / 1e3:.0f} |"
        )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "figures")
    parser.add_argument("--reuse", action="store_true", help="read the runs already in out/rig/")
    parser.add_argument("--libcosim", action="store_true", help="also run Heave.ssp in OSP libcosim and compare (largest difference at a sample, and of the wave-period means)")
    args = parser.parse_args()
    runs = {m: run_native(m, args.reuse) for m in MODES}
    figure(runs, args.out)
    table(runs)
    if args.libcosim:
        print("| mode | " + " | ".join(n for _, n in RECORDED) + " | samples |")
        print("|---|" + "---|" * (len(RECORDED) + 1))
        for mode in MODES:
            error = compare(run_libcosim(mode), runs[mode])
            cells = [f"{100 * error[n]:.3f} % ({100 * error[n + '@period']:.3f} %, {100 * error[n + '@swing']:.3f} %)" for _, n in RECORDED]
            print(f"| {mode} | " + " | ".join(cells) + f" | {error['samples']} |")


if __name__ == "__main__":
    main()
