"""The rig (target/fmu/Rig.ssp) in real co-simulation masters, and the native reference.

- `run_libcosim`: OSP libcosim (libcosimpy) loads the SSP file itself (system structure,
  parameter sets, connections) and steps it with its fixed-step algorithm.
- `run_fmpy`: a plain fmpy master on the same SSP file: it reads `SystemStructure.ssd` and
  the `.ssv` parameter sets, exchanges the initial values in initialization mode, then
  steps both FMUs from the same communication point and passes the values (Jacobi), as
  libcosim does. fmpy's own `simulate_ssp` cannot run this rig (see docs/rig.md).
- `run_native`: `dtd rig` on the same scenario, the two models coupled in-process at the
  string's time step: the reference.

The driller (lever, brake, the autodriller's WOB set point and the top-drive speed over
time) comes from the rig scenario's `[driller]` table, read here with the same rules as
`dtd rig` (`rig/src/lib.rs`, `Driller`): the native-versus-master comparison of
tests/python/test_rig.py keeps the two equal.

Drilling on bottom (`DRILLING_SSP`, target/fmu/Drilling.ssp, the case of
`DRILLING_SCENARIO`) runs the same way with `DRILLING_RECORDED`; `--rpm` turns the top
drive (`rotating_drilling_scenario`), `--tag` tags bottom with the lever, `--vibrating` runs
the paper's vibrating WOB on bottom (`VIBRATING_SCENARIO`):
    .venv/bin/python -m dtd.rig_masters --drilling [--rpm 60 | --tag | --vibrating] [--out docs/figures/drilling_cosim]

Run as a script to write the co-simulation error table:
    .venv/bin/python -m dtd.rig_masters [--out docs/figures/rig_cosim]
"""

import argparse
import csv
import math
import subprocess
import tempfile
import tomllib
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import DTD, FMU_DIR, ROOT
from .fmu import Fmu

SSP = FMU_DIR / "Rig.ssp"
SCENARIO = ROOT / "scenarios" / "rig" / "pull_stand.toml"
DRILLING_SSP = FMU_DIR / "Drilling.ssp"
DRILLING_SCENARIO = ROOT / "scenarios" / "rig" / "autodriller_sliding.toml"
# Tagging bottom on Drilling.ssp: the driller's lever (control_mode_index 1 =
# speed_command) and the pumps off (no motor), as scenarios/rig/tag_bottom.toml.
TAG_SCENARIO = ROOT / "scenarios" / "rig" / "tag_bottom.toml"
TAG_PARAMETERS = {("drawworks", "control_mode_index"): 1, ("string", "motor_speed"): 0.0}
# The paper's vibrating WOB on bottom (50 kN at 1 Hz at the bit, the driller's lever):
# `vibrating_parameters` reads what Drilling.ssp must change from it.
VIBRATING_SCENARIO = ROOT / "scenarios" / "rig" / "vibrating_wob.toml"
STEPS_MS = [1, 2, 5, 10, 20]
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
# What every run records: (component, variable).
RECORDED = [
    ("string", "hook_load"),
    ("drawworks", "hook_displacement"),
    ("drawworks", "hook_velocity"),
    ("drawworks", "measured_hook_load"),
    ("drawworks", "fast_line_tension"),
    ("drawworks", "motor_power"),
]
# What a drilling run records (hook load first, as in RECORDED).
DRILLING_RECORDED = [
    ("string", "hook_load"),
    ("drawworks", "surface_wob"),
    ("string", "wob_downhole"),
    ("string", "rop"),
    ("string", "hole_depth"),
    ("string", "bit_torque"),
    ("drawworks", "hook_displacement"),
]
# The autodriller's ROP limit when the top drive turns [m/s]: 120 m/h, as rig/tests/drilling.rs
# (at 120 rpm plus the motor's 150 rpm the bit drills 64 m/h at 100 kN, beyond the default
# 60 m/h, which would hold the surface WOB below its set point).
ROTATING_ROP_LIMIT = 120.0 / 3600.0
# The bottom below the bit when the top drive turns [m]: 1.5 m, so that the autodriller's
# tare (the filtered reading of 10-20 s ago, renewed every 10 s while off bottom) is an
# off-bottom reading of the turning string when the bit tags (at 45 s). With the sliding
# case's 0.5 m the turning string, lengthened as rotation takes its drag away, tags at 9 s
# and the tare held is the reading of t = 10 s, with the bit already on bottom: the surface
# WOB then reads about 5 kN short (docs/drilling.md).
ROTATING_BOTTOM_OFFSET = 1.5
# Columns of `dtd rig`'s timeseries.csv that differ from the FMU variable: name, factor to SI.
NATIVE_COLUMNS = {"rop": ("rop_m_h", 1 / 3600)}


class RunFailed(Exception):
    """A master's run stopped: an FMU refused a step (time in `.time`)."""

    def __init__(self, master, h, time, cause):
        super().__init__(f"{master} at {h * 1e3:g} ms: step from t = {time:.3f} s refused ({cause})")
        self.time = time


def points_at(points, t):
    """Piecewise-linear `[time, value]` points at `t`, held beyond both ends; 0 if none."""
    later = [i for i, q in enumerate(points) if q[0] > t]
    if not later:
        return points[-1][1] if points else 0.0
    i = later[0]
    if i == 0:
        return points[0][1]
    (t0, v0), (t1, v1) = points[i - 1], points[i]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


@dataclass
class Driller:
    """The driller's lever [time s, speed m/s + down], the brake-released intervals, the
    autodriller's WOB set point [time s, N] and the top-drive speed [time s, rpm]."""

    speed: list = field(default_factory=list)
    brake_released: list = field(default_factory=list)
    wob_setpoint: list = field(default_factory=list)
    rotary_speed_rpm: list = field(default_factory=list)

    @classmethod
    def from_scenario(cls, path=SCENARIO):
        with open(path, "rb") as f:
            driller = tomllib.load(f).get("driller", {})
        return cls(*(driller.get(k, []) for k in ["speed", "brake_released", "wob_setpoint", "rotary_speed_rpm"]))

    def speed_at(self, t):
        """Linear between the points, held before the first and after the last."""
        return points_at(self.speed, t)

    def brake_engaged_at(self, t):
        return not any(a <= t < b for a, b in self.brake_released)

    def reals_at(self, t):
        """The Real inputs the driller sets at `t`: (component, variable, value); the WOB
        set point and the top-drive speed only where the scenario gives them."""
        reals = [("drawworks", "hook_speed_command", self.speed_at(t))]
        if self.wob_setpoint:
            reals.append(("drawworks", "wob_setpoint", points_at(self.wob_setpoint, t)))
        if self.rotary_speed_rpm:
            reals.append(("string", "top_drive_speed", points_at(self.rotary_speed_rpm, t) * math.pi / 30))
        return reals


def scenario_duration(path=SCENARIO):
    with open(path, "rb") as f:
        return float(tomllib.load(f)["duration"])


@dataclass
class Component:
    name: str
    source: str
    parameters: dict  # name -> (type, value)


def read_ssp(ssp, folder):
    """Unzips `ssp` into `folder`; returns its components and connections."""
    with zipfile.ZipFile(ssp) as z:
        z.extractall(folder)
    ssd = ET.parse(Path(folder) / "SystemStructure.ssd").getroot()
    components = {}
    for c in ssd.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        parameters = {}
        for binding in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            ssv = ET.parse(Path(folder) / binding.get("source")).getroot()
            for p in ssv.iterfind("ssv:Parameters/ssv:Parameter", NS):
                (value,) = list(p)
                kind = value.tag.split("}")[1]
                parameters[p.get("name")] = (kind, value.get("value"))
        components[c.get("name")] = Component(c.get("name"), c.get("source"), parameters)
    connections = [
        (k.get("startElement"), k.get("startConnector"), k.get("endElement"), k.get("endConnector"))
        for k in ssd.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS)
    ]
    return components, connections


class FmpySlave:
    """One FMU of the system in fmpy (the `dtd.fmu` driver), addressed by variable name."""

    def __init__(self, folder, component):
        self.unpacked = Fmu(Path(folder) / component.source, folder=folder)
        self.instance = self.unpacked.instantiate(component.name)
        self.fmu = self.instance.fmu
        self.fmu.setupExperiment(startTime=0.0)
        for name, (kind, value) in component.parameters.items():
            self.set(name, {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}[kind](value))

    def set(self, name, value):
        self.instance.set(name, value)

    def get(self, name):
        return self.instance.get(name)

    def free(self):
        self.instance.free()
        self.unpacked.close()


def run_fmpy(h, driller, duration, ssp=SSP, parameters=None, recorded=RECORDED):
    """The rig in a plain fmpy master at communication step `h` [s], with `parameters`
    ({(component, name): value}) set over the SSP's; returns the `recorded` series at the
    communication points, the first row at t = 0."""
    with tempfile.TemporaryDirectory() as folder:
        components, connections = read_ssp(ssp, folder)
        slaves = {name: FmpySlave(folder, c) for name, c in components.items()}
        for (component, name), value in (parameters or {}).items():
            slaves[component].set(name, value)

        def exchange():
            for a, out, b, inp in connections:
                slaves[b].set(inp, slaves[a].get(out))

        for s in slaves.values():
            s.fmu.enterInitializationMode()
        # Initial values: the string's static hook load to the drawworks, and the
        # drawworks' hook at rest back to the string (outputs are readable here).
        exchange()
        for s in slaves.values():
            s.fmu.exitInitializationMode()
        exchange()
        steps = round(duration / h)
        rows = [[0.0] + [slaves[c].get(v) for c, v in recorded]]
        for k in range(steps):
            t = k * h
            for c, v, value in driller.reals_at(t):
                slaves[c].set(v, value)
            slaves["drawworks"].set("brake_engaged", driller.brake_engaged_at(t))
            try:
                for s in slaves.values():
                    s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except Exception as e:  # fmpy's FMICallException
                raise RunFailed("fmpy", h, t, e) from e
            exchange()
            rows.append([(k + 1) * h] + [slaves[c].get(v) for c, v in recorded])
        for s in slaves.values():
            s.free()
    return np.array(rows)


def run_libcosim(h, driller, duration, ssp=SSP, recorded=RECORDED, parameters=None):
    """The rig in OSP libcosim, loaded from the SSP file, at step `h` [s], with `parameters`
    ({(component, name): value}) set over the SSP's as libcosim's initial values."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    execution = CosimExecution.from_ssp_file(str(ssp), step_size=round(h * 1e9))
    index = {i.name.decode(): i.index for i in execution.slave_infos()}
    refs = {
        name: {v.name.decode(): v.reference for v in execution.slave_variables(i)}
        for name, i in index.items()
    }
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    assert execution.add_observer(observer) and execution.add_manipulator(manipulator)
    dw, dw_refs = index["drawworks"], refs["drawworks"]
    for (component, name), value in (parameters or {}).items():
        kind = {bool: "boolean", int: "integer", float: "real"}[type(value)]
        ok = getattr(execution, f"{kind}_initial_value")(index[component], refs[component][name], value)
        assert ok, f"libcosim refused the initial value {component}.{name} = {value}"

    def sample(t):
        return [t] + [
            observer.last_real_values(index[c], [refs[c][v]])[0] for c, v in recorded
        ]

    steps = round(duration / h)
    rows = []
    for k in range(steps):
        t = k * h
        for c, v, value in driller.reals_at(t):
            manipulator.slave_real_values(index[c], [refs[c][v]], [value])
        manipulator.slave_boolean_values(dw, [dw_refs["brake_engaged"]], [driller.brake_engaged_at(t)])
        if not execution.step():
            raise RunFailed("libcosim", h, t, "execution.step() returned false")
        rows.append(sample((k + 1) * h))
    return np.array(rows)


def run_native(scenario=SCENARIO, recorded=RECORDED):
    """`dtd rig` on the scenario: time and the recorded quantities every output step, in
    SI units."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(
            [str(DTD), "rig", str(scenario), "--out", out],
            check=True,
            capture_output=True,
        )
        with open(Path(out) / "timeseries.csv") as f:
            rows = list(csv.DictReader(f))
    columns = [("time", 1.0)] + [NATIVE_COLUMNS.get(v, (v, 1.0)) for _, v in recorded]
    return np.array([[float(r[n]) * factor for n, factor in columns] for r in rows])


def common_samples(run, native):
    """Row indices (native, run) of the output times both series have."""
    index = {round(t * 1e6): j for j, t in enumerate(run[:, 0])}
    keep = [(i, index[round(t * 1e6)]) for i, t in enumerate(native[:, 0]) if round(t * 1e6) in index]
    return np.array([i for i, _ in keep]), np.array([j for _, j in keep])


def hook_load_error(run, native):
    """Largest and RMS difference of the hook load [N] at the native output times the run
    also has, and the largest relative to the native hook load there [1]."""
    i, j = common_samples(run, native)
    diff = run[j, 1] - native[i, 1]
    reference = native[i, 1]
    return {
        "max_abs_N": float(np.max(np.abs(diff))),
        "rms_N": float(math.sqrt(np.mean(diff**2))),
        "max_rel": float(np.max(np.abs(diff) / np.abs(reference))),
        "samples": len(i),
    }


def error_table(steps_ms=STEPS_MS, scenario=SCENARIO):
    """Hook-load error of libcosim and fmpy against `dtd rig` for each step."""
    driller, duration = Driller.from_scenario(scenario), scenario_duration(scenario)
    native = run_native(scenario)
    rows, runs = [], {}
    for ms in steps_ms:
        h = ms * 1e-3
        for master, run in [("libcosim", run_libcosim), ("fmpy", run_fmpy)]:
            try:
                series = run(h, driller, duration)
            except RunFailed as e:
                runs[(master, ms)] = e
                rows.append({"master": master, "step_ms": ms, "failed_at_s": e.time})
                continue
            runs[(master, ms)] = series
            rows.append({"master": master, "step_ms": ms, **hook_load_error(series, native)})
    return rows, native, runs


def rotating_drilling_scenario(folder, rpm, rop_limit=ROTATING_ROP_LIMIT, bottom_offset=ROTATING_BOTTOM_OFFSET):
    """`DRILLING_SCENARIO` with the top drive at `rpm` from t = 0, the autodriller's ROP
    limit at `rop_limit` [m/s] (as rig/tests/drilling.rs turns it) and the bottom
    `bottom_offset` [m] below the bit, written into `folder`; returns its path and the
    Drilling.ssp parameters that differ ({(component, name): value}). The top-drive speed
    is the driller's, read from the scenario's `[driller]` table by `Driller` and set on the
    string's `top_drive_speed` input every step, as `dtd rig` does."""
    text = DRILLING_SCENARIO.read_text()
    for table in ["[drawworks]", "[driller]", "[model.bit]"]:
        assert f"\n{table}\n" in text, (DRILLING_SCENARIO, table)
    assert "\nbottom_offset = " in text, DRILLING_SCENARIO
    text = text.replace("\n[drawworks]\n", f"\n[drawworks]\nrop_limit = {rop_limit!r}\n")
    text = text.replace("\n[driller]\n", f"\n[driller]\nrotary_speed_rpm = [[0.0, {float(rpm)!r}]]\n")
    text = "\n".join(
        f"bottom_offset = {float(bottom_offset)!r}" if line.startswith("bottom_offset = ") else line
        for line in text.split("\n")
    )
    path = Path(folder) / f"autodriller_rotating_{rpm:g}_rpm.toml"
    path.write_text(text)
    return path, {("drawworks", "rop_limit"): rop_limit, ("string", "bottom_offset"): bottom_offset}


def vibrating_parameters(scenario=VIBRATING_SCENARIO):
    """The Drilling.ssp parameters ({(component, name): value}) that differ for `scenario`'s
    vibrating WOB, read from its `[model.bit]`: the driller's lever (control_mode_index 1),
    the bottom offset (0 = on bottom) and the oscillating force and its frequency at the bit.
    The rest (slack-off friction, frictionless sheaves) is the SSP's own."""
    with open(scenario, "rb") as f:
        bit = tomllib.load(f)["model"]["bit"]
    return {
        ("drawworks", "control_mode_index"): 1,
        ("string", "bottom_offset"): float(bit.get("bottom_offset", 0.0)),
        ("string", "oscillator_force"): float(bit["oscillator_force"]),
        ("string", "oscillator_frequency"): float(bit["oscillator_frequency"]),
    }


def drilling_comparison(run, native, settled_from, recorded=DRILLING_RECORDED):
    """Per recorded quantity: largest and RMS difference of `run` from `native`, the means
    of both from `settled_from` [s] on and half their range there, and the tag time (first
    downhole WOB) of each."""
    i, j = common_samples(run, native)
    late = native[i, 0] >= settled_from
    rows = []
    for column, (_, name) in enumerate(recorded, start=1):
        diff = run[j, column] - native[i, column]
        rows.append({
            "variable": name,
            "max_abs": float(np.max(np.abs(diff))),
            "rms": float(math.sqrt(np.mean(diff**2))),
            "settled_native": float(np.mean(native[i, column][late])),
            "settled_run": float(np.mean(run[j, column][late])),
            "half_range_native": float(np.ptp(native[i, column][late]) / 2),
            "half_range_run": float(np.ptp(run[j, column][late]) / 2),
        })  # fmt: skip
    wob = [n for _, n in recorded].index("wob_downhole") + 1
    tags = {
        "native": float(native[i, 0][np.argmax(native[i, wob] > 0)]),
        "run": float(native[i, 0][np.argmax(run[j, wob] > 0)]),
    }
    return rows, tags


def drilling_main(out, rpm=0.0, tag=False, vibrating=False, h=0.005):
    """Drilling.ssp in libcosim against `dtd rig` on its scenario, the top drive at `rpm`
    (0: sliding), tagging bottom (`TAG_SCENARIO`, held values over its last 10 s), or the
    vibrating WOB on bottom (`VIBRATING_SCENARIO`): table and figure."""
    with tempfile.TemporaryDirectory() as folder:
        if tag:
            scenario, parameters = TAG_SCENARIO, TAG_PARAMETERS
            how = "Tagging bottom with the driller's lever"
        elif vibrating:
            scenario, parameters = VIBRATING_SCENARIO, vibrating_parameters()
            how = "Sliding at 36 m/h on bottom with a 50 kN, 1 Hz force at the bit"
        elif rpm:
            scenario, parameters = rotating_drilling_scenario(folder, rpm)
            how = f"Autodriller turning at {rpm:g} rpm (ROP limit 120 m/h) at 100 kN"
        else:
            scenario, parameters = DRILLING_SCENARIO, {}
            how = "Autodriller sliding at 100 kN"
        driller, duration = Driller.from_scenario(scenario), scenario_duration(scenario)
        native = run_native(scenario, DRILLING_RECORDED)
        run = run_libcosim(h, driller, duration, DRILLING_SSP, DRILLING_RECORDED, parameters)
    settled = 10.0 if tag else 60.0
    rows, tags = drilling_comparison(run, native, duration - settled)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "libcosim_vs_native.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("hook_load", "hook load [kN]", 1e-3), ("surface_wob", "WOB [kN]", 1e-3), ("rop", "ROP [m/h]", 3600)]
    names = [n for _, n in DRILLING_RECORDED]
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 9), sharex=True)
    for ax, (name, label, factor) in zip(axes, panels):
        shown = [name, "wob_downhole"] if name == "surface_wob" else [name]
        for n in shown:
            c = names.index(n) + 1
            ax.plot(native[:, 0], native[:, c] * factor, "k", lw=2, label=f"{n}, dtd rig (native)")
            ax.plot(run[:, 0], run[:, c] * factor, lw=0.9, label=f"{n}, libcosim from Drilling.ssp, {h * 1e3:g} ms")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{how} in the paper's well: libcosim (SSP) against the native rig")
    fig.tight_layout()
    fig.savefig(out / "libcosim_vs_native.png", dpi=110)
    print(f"tag: native {tags['native']:.2f} s, libcosim {tags['run']:.2f} s")
    print(f"| variable | native, last {settled:g} s | libcosim, last {settled:g} s | largest difference | RMS difference | half range native / libcosim |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['variable']} | {r['settled_native']:.6g} | {r['settled_run']:.6g} | {r['max_abs']:.3g} | {r['rms']:.3g}"
            f" | {r['half_range_native']:.4g} / {r['half_range_run']:.4g} |"
        )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path)
    parser.add_argument("--drilling", action="store_true", help="Drilling.ssp against dtd rig (autodriller sliding)")
    parser.add_argument("--rpm", type=float, default=0.0, help="with --drilling: the top drive turning at RPM")
    parser.add_argument("--tag", action="store_true", help="with --drilling: tagging bottom with the lever")
    parser.add_argument("--vibrating", action="store_true", help="with --drilling: the vibrating WOB on bottom")
    args = parser.parse_args()
    if args.drilling:
        default = ROOT / "docs" / "figures" / "drilling_cosim"
        if args.tag:
            default = default / "tag_bottom"
        elif args.vibrating:
            default = default / "vibrating_wob"
        elif args.rpm:
            default = default / f"{args.rpm:g}_rpm"
        drilling_main(args.out or default, args.rpm, args.tag, args.vibrating)
        return
    args.out = args.out or ROOT / "docs" / "figures" / "rig_cosim"
    rows, native, runs = error_table()
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "hook_load_error.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["master", "step_ms", "max_abs_N", "rms_N", "max_rel", "samples", "failed_at_s"])
        w.writeheader()
        w.writerows(rows)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(10, 8), sharex=True)
    axes[0].plot(native[:, 0], native[:, 1] / 1e3, "k", lw=2, label="dtd rig (native)")
    for (master, ms), s in runs.items():
        if master == "fmpy" and isinstance(s, np.ndarray):
            axes[0].plot(s[:, 0], s[:, 1] / 1e3, lw=0.8, label=f"fmpy master {ms} ms")
    axes[0].set_ylabel("hook load [kN]")
    axes[0].legend(fontsize=8)
    for (master, ms), s in runs.items():
        if master == "fmpy" and isinstance(s, np.ndarray) and ms <= 10:
            t = native[:, 0]
            axes[1].plot(t, (np.interp(t, s[:, 0], s[:, 1]) - native[:, 1]) / 1e3, lw=0.8, label=f"fmpy master {ms} ms")
    axes[1].set_ylabel("hook load − native [kN]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(fontsize=8)
    fig.suptitle("Pull one stand: co-simulation against the native coupled run")
    fig.tight_layout()
    fig.savefig(args.out / "hook_load_error.png", dpi=110)
    print("| master | step | max error [kN] | RMS [kN] | max relative |")
    print("|---|---|---|---|---|")
    for r in rows:
        if "failed_at_s" in r:
            print(f"| {r['master']} | {r['step_ms']} ms | failed at {r['failed_at_s']:.1f} s | | |")
        else:
            print(f"| {r['master']} | {r['step_ms']} ms | {r['max_abs_N'] / 1e3:.2f} | {r['rms_N'] / 1e3:.2f} | {100 * r['max_rel']:.2f} % |")


if __name__ == "__main__":
    main()
