"""A trip stand by stand through `target/fmu/Rig.ssp` in OSP libcosim, the driller's sequence
driven by this script (the contract of docs/rig.md §11), against `dtd rig` on the same
scenario (`scenarios/rig/trip_out_stands.toml`, `trip_in_stands.toml`).

`TripDriller` is the driller of `rig/src/trip.rs` acting at the communication points on what
the FMUs show: per stand out of the hole latch, pick up at creep speed until the block rises
(lift-off: the string's `in_slips` and the drawworks' `string_in_slips` false), pull the
stand to its mark, stop, set the slips and slack off, unlatch, break out (`stands_removed`
+ 1, the string in the slips since an earlier point), lower the empty block to the string's
new `top_displacement` (back at creep speed if it ran more than 1 cm past) and latch;
into the hole the same backwards. The pull stops when `top_displacement` is a stand above
the table: `dtd rig` stops on the joint a stand below the top, which the FMU does not show
(docs/rig.md §11). `run_libcosim` steps Rig.ssp with it and returns the trip sheet (peak and mean hook load of each pull, bit depth
after each connection) beside the time series; `run_native` runs `dtd rig` and reads its
`trip_sheet.csv`.

    .venv/bin/python -m dtd.trip_master [--in] [--stands N] [--step-ms 2] [--out DIR]

prints the per-stand table of docs/rig.md §11 and writes `libcosim_vs_native.csv` (per
stand) and `hook_load.png` (both runs' hook load and bit depth) into DIR (default
docs/figures/rig_trip/<out|in>).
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

from . import DTD, ROOT
from .fmu import Description
from .rig_masters import NS, SSP, RunFailed

SCENARIOS = {
    "out": ROOT / "scenarios" / "rig" / "trip_out_stands.toml",
    "in": ROOT / "scenarios" / "rig" / "trip_in_stands.toml",
}
#: The `[model]` tables whose scalar fields are string FMU parameters of the same name.
MODEL_TABLES = ["friction", "fluid", "numerics", "string"]
#: The trip sheet's columns compared with `dtd rig`'s.
COMPARED = ["peak_hook_load", "mean_hook_load", "bit_depth"]
#: The driller's phases (rig/src/trip.rs `Phase`); the brake is released in these.
BRAKE_RELEASED = {"pick_up", "travel", "set_slips", "move_block"}
#: How far the empty block may stop from its mark before it is moved back [m]
#: (rig/src/trip.rs `SPOT_TOLERANCE_M`).
SPOT_TOLERANCE = 0.01
#: What the master reads after every step: (component, variable).
OBSERVED = [
    ("string", "hook_load"),
    ("string", "slips_load"),
    ("string", "top_displacement"),
    ("string", "bit_measured_depth"),
    ("drawworks", "hook_displacement"),
    ("drawworks", "hook_velocity"),
    ("drawworks", "measured_hook_load"),
]


@dataclass
class Pace:
    """A trip's `[trip]` table (rig/src/trip.rs `Trip`): every field given in the scenario."""

    direction: str
    stands: int
    trip_speed: float
    acceleration_time: float
    creep_speed: float
    pick_up_time: float
    slack_off_time: float
    connection_time: float
    block_speed: float
    settle_time: float

    @classmethod
    def from_scenario(cls, scenario):
        trip = scenario["trip"]
        missing = [n for n in cls.__dataclass_fields__ if n not in trip]
        if missing:
            raise ValueError(f"[trip]: the master needs every field, missing {', '.join(missing)}")
        return cls(**{n: trip[n] for n in cls.__dataclass_fields__})


@dataclass
class View:
    """What the rig shows at a communication point (the `OBSERVED` outputs)."""

    hook_load: float
    slips_load: float
    top_displacement: float
    bit_measured_depth: float
    hook_displacement: float
    hook_velocity: float
    measured_hook_load: float


@dataclass
class Inputs:
    """What the driller sets for the step that starts now."""

    hook_speed_command: float = 0.0
    brake_engaged: bool = True
    in_slips: bool = True
    string_in_slips: bool = False
    stands_removed: int = 0


@dataclass
class Stand:
    """One line of the trip sheet (the columns `dtd rig` writes that this master measures)."""

    stand: int
    lift_off_time: float
    peak_hook_load: float = -math.inf
    mean_hook_load: float = 0.0
    bit_depth: float = math.nan
    stop_time: float = math.nan
    samples: int = 0


@dataclass
class TripDriller:
    """The driller of rig/src/trip.rs at the communication points: the same phases, marks
    and lever profile, acting on a `View` in place of the in-process rig."""

    pace: Pace
    stand_length: float
    table: float
    phase: str = ""
    since: float = 0.0
    stand: int = 1
    mark: float = 0.0
    way: float = 1.0
    lifted: float | None = None
    inputs: Inputs = field(default_factory=Inputs)
    record: Stand | None = None
    sheet: list = field(default_factory=list)
    events: list = field(default_factory=list)
    #: Set at the point stands_removed changed: the stand's record waits for the step that
    #: applies the connection (the FMU changes the string at its next step).
    closing: Stand | None = None

    def __post_init__(self):
        self.out = self.pace.direction == "out"
        self.inputs = Inputs(in_slips=True, string_in_slips=self.out)

    def start(self, view):
        """The phase at time 0: latched on the string in the slips out, the empty block at
        the table in."""
        self.enter("latch" if self.out else "move_block", 0.0, view)

    def enter(self, phase, t, view):
        self.phase, self.since = phase, t
        if phase == "travel":
            # dtd rig: out, the next tool joint (a stand below the top as it hangs) to the
            # table; the FMU shows the top only, so here the top a stand above the table
            # (the stand's stretch, 2-3 cm, short: docs/rig.md §11).
            self.mark = self.table - self.stand_length if self.out else self.table
        elif phase == "move_block":
            self.mark = view.top_displacement if self.out else view.top_displacement - self.stand_length
        self.way = 1.0 if self.mark >= view.hook_displacement else -1.0
        self.log(t)

    def log(self, t):
        i = self.inputs
        self.events.append((t, self.phase, int(self.phase not in BRAKE_RELEASED), int(i.in_slips), int(i.string_in_slips), i.stands_removed))

    def travel_speed(self, top, elapsed, remaining):
        """The lever's magnitude (rig/src/trip.rs `travel_speed`): up from creep at the
        acceleration, down at the same rate to reach creep half a second before the mark."""
        creep, ta = self.pace.creep_speed, self.pace.acceleration_time
        rate = (top - creep) / ta
        braking = math.sqrt(creep * creep + 2.0 * rate * max(remaining - 0.5 * creep, 0.0))
        return max(min(creep + rate * elapsed, braking, top), creep)

    def act(self, t, view):
        """The inputs for the step from `t`, on what the rig shows at `t`."""
        p, i = self.pace, self.inputs
        if self.closing is not None:
            # The connection is in the string now: the bit's depth after it.
            self.closing.bit_depth = view.bit_measured_depth
            self.sheet.append(self.closing)
            self.closing = None
        elapsed = t - self.since
        string_way = -1.0 if self.out else 1.0
        speed = 0.0
        if self.phase == "latch":
            if elapsed >= p.settle_time:
                self.enter("pick_up", t, view)
                self.lifted = None
                speed = -p.creep_speed
        elif self.phase == "pick_up":
            speed = -p.creep_speed
            if i.in_slips and view.hook_velocity < 0.0:
                # Lift-off: the lines carry the string; unlatch the hold, pull the slips.
                i.in_slips = i.string_in_slips = False
                self.log(t)
                self.lifted = t
                self.record = Stand(self.stand, lift_off_time=t)
            elif self.lifted is not None and t - self.lifted >= p.pick_up_time:
                self.enter("travel", t, view)
        elif self.phase == "travel":
            remaining = (self.mark - view.top_displacement) * string_way
            if remaining <= 0.0:
                self.record.stop_time = t
                self.enter("stop", t, view)
            else:
                speed = string_way * self.travel_speed(p.trip_speed, elapsed, remaining)
        elif self.phase == "stop":
            if elapsed >= p.settle_time:
                i.in_slips = i.string_in_slips = True
                self.enter("set_slips", t, view)
                speed = p.creep_speed
        elif self.phase == "set_slips":
            speed = p.creep_speed
            if elapsed >= p.slack_off_time:
                i.string_in_slips = False
                speed = 0.0
                self.enter("unlatch", t, view)
        elif self.phase == "unlatch":
            if elapsed >= p.settle_time:
                if self.out:
                    # Break out: in the slips since the set_slips point, well before now.
                    i.stands_removed = self.stand
                self.finish_stand()
                if self.stand > p.stands:
                    self.enter("done", t, view)
                else:
                    self.enter("connection" if self.out else "move_block", t, view)
        elif self.phase == "connection":
            if elapsed >= p.connection_time:
                if self.out:
                    self.enter("move_block", t, view)
                else:
                    i.stands_removed = -self.stand
                    i.string_in_slips = True
                    self.enter("latch", t, view)
        elif self.phase == "move_block":
            remaining = (self.mark - view.hook_displacement) * self.way
            if remaining <= 0.0:
                self.enter("spot", t, view)
            else:
                speed = self.way * self.travel_speed(p.block_speed, elapsed, remaining)
        elif self.phase == "spot":
            # Brake set where the block stopped; run past its mark by more than
            # SPOT_TOLERANCE, it goes back at creep speed before the elevator latches.
            if elapsed >= p.settle_time:
                if abs(view.hook_displacement - self.mark) > SPOT_TOLERANCE:
                    self.enter("move_block", t, view)
                elif self.out:
                    i.string_in_slips = True
                    self.enter("latch", t, view)
                else:
                    self.enter("connection", t, view)
        if self.phase == "travel" or (self.phase == "pick_up" and self.lifted not in (None, t)):
            # The loads at `t` (those of the step that ended here): from the point after
            # lift-off on, the first the string is on the hook (dtd rig also samples the
            # lift-off instant, where the string takes its load in the same call).
            r = self.record
            r.peak_hook_load = max(r.peak_hook_load, view.hook_load)
            r.mean_hook_load += view.hook_load
            r.samples += 1
        i.hook_speed_command = speed
        i.brake_engaged = self.phase not in BRAKE_RELEASED
        return i

    def finish_stand(self):
        r = self.record
        r.mean_hook_load /= max(r.samples, 1)
        self.closing = r
        self.stand += 1

    def done(self):
        return self.phase == "done" and self.closing is None


def load_scenario(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def ssp_parameters(ssp, component):
    """The parameter names the SSP's `.ssv` sets on `component`."""
    with zipfile.ZipFile(ssp) as z:
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
        names = []
        for c in ssd.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
            if c.get("name") == component:
                for b in c.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
                    ssv = ET.fromstring(z.read(b.get("source")))
                    names += [p.get("name") for p in ssv.iterfind("ssv:Parameters/ssv:Parameter", NS)]
    return names


def typed(description, name, value):
    """`value` (a TOML value, or a start value as the model description writes it) as the
    Python type of FMU variable `name` (Real, Integer, Boolean)."""
    kind = description.variable(name).type
    if kind == "Boolean" and isinstance(value, str):
        return value in ("true", "1")
    return {"Real": float, "Integer": int, "Boolean": bool}[kind](value)


def scenario_parameters(scenario, ssp=SSP):
    """What Rig.ssp must change to be the scenario: {(component, name): value}.

    The string: every scalar field of `[model.friction]`, `[model.fluid]`, `[model.numerics]`
    and `[model.string]` (a field has its FMU parameter's name; an Enumeration item goes to
    its Integer twin `<name>_index`, which libcosim can set); anything else in `[model]`
    (a survey, sections) is refused. The drawworks: each parameter of `drawworks.ssv` at
    the scenario's `[drawworks]` value or, where it gives none, the FMU's default (the
    scenario's drawworks is the default one, the SSP's is pull_stand.toml's), and every
    other `[drawworks]` field; `stand_length` always (the driller's marks need it)."""
    with tempfile.TemporaryDirectory() as folder, zipfile.ZipFile(ssp) as z:
        z.extract("resources/DynamicTorqueDrag.fmu", folder)
        z.extract("resources/Drawworks.fmu", folder)
        string = Description(Path(folder) / "resources/DynamicTorqueDrag.fmu")
        drawworks = Description(Path(folder) / "resources/Drawworks.fmu")
    out = {}
    model = scenario.get("model", {})
    for table, fields in model.items():
        if table not in MODEL_TABLES:
            raise ValueError(f"[model.{table}]: the trip master sets only [model.{'], [model.'.join(MODEL_TABLES)}]")
        for name, value in fields.items():
            if isinstance(value, (list, dict)):
                raise ValueError(f"[model.{table}] {name}: the trip master sets scalar parameters only")
            if isinstance(value, str) and string.has(f"{name}_index"):
                out[("string", f"{name}_index")] = string.enum_value(name, value)
            else:
                out[("string", name)] = typed(string, name, value)
    # The driller's marks need the stand's length: the scenario's or the FMU's default.
    out.setdefault(("string", "stand_length"), string.start("stand_length"))
    given = scenario.get("drawworks", {})
    for name in ssp_parameters(ssp, "drawworks"):
        v = drawworks.variable(name)
        out[("drawworks", name)] = typed(drawworks, name, given.get(name, v.start))
    for name, value in given.items():
        out[("drawworks", name)] = typed(drawworks, name, value)
    return out


def run_libcosim(scenario_path, h=0.005, ssp=SSP, stands=None, parameters=None):
    """The scenario's trip in OSP libcosim from `ssp` at step `h` [s], driven by
    `TripDriller` (`stands`: fewer stands than the scenario's; `parameters`,
    {(component, name): value}, over the scenario's); returns the trip sheet
    (a list of `Stand`), the driller's events and the time series (time and `OBSERVED`
    after every step)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    scenario = load_scenario(scenario_path)
    pace = Pace.from_scenario(scenario)
    if stands is not None:
        pace.stands = stands
    parameters = {**scenario_parameters(scenario, ssp), **(parameters or {})}
    stand_length = parameters[("string", "stand_length")]
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=round(h * 1e9))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {n: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for n, i in index.items()}
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    assert execution.add_observer(observer) and execution.add_manipulator(manipulator)
    driller = TripDriller(pace, stand_length, table=0.0)
    # The trip starts in the slips: the string's hook load is 0 at initialization and the
    # drawworks starts in equilibrium with its block alone (as dtd rig's Rig::new).
    start = {
        **parameters,
        ("string", "in_slips"): True,
        ("drawworks", "string_in_slips"): driller.inputs.string_in_slips,
        ("drawworks", "brake_engaged"): True,
    }
    for (component, name), value in start.items():
        kind = {bool: "boolean", int: "integer", float: "real"}[type(value)]
        ok = getattr(execution, f"{kind}_initial_value")(index[component], refs[component][name], value)
        assert ok, f"libcosim refused the initial value {component}.{name} = {value}"
    s, d = index["string"], index["drawworks"]
    string_refs = [refs["string"][n] for c, n in OBSERVED if c == "string"]
    drawworks_refs = [refs["drawworks"][n] for c, n in OBSERVED if c == "drawworks"]
    setters = {
        "hook_speed_command": lambda v: manipulator.slave_real_values(d, [refs["drawworks"]["hook_speed_command"]], [v]),
        "brake_engaged": lambda v: manipulator.slave_boolean_values(d, [refs["drawworks"]["brake_engaged"]], [v]),
        "string_in_slips": lambda v: manipulator.slave_boolean_values(d, [refs["drawworks"]["string_in_slips"]], [v]),
        "in_slips": lambda v: manipulator.slave_boolean_values(s, [refs["string"]["in_slips"]], [v]),
        "stands_removed": lambda v: manipulator.slave_integer_values(s, [refs["string"]["stands_removed"]], [v]),
    }
    applied = {}
    # At t = 0 the rig is at rest: the hook at 0 and the string's top there, in the slips
    # (checked after the first step, which the slips keep it through).
    view = View(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    driller.start(view)
    rows = []
    k, limit = 0, round(scenario["duration"] / h)
    while k < limit:
        t = k * h
        inputs = driller.act(t, view)
        if driller.done():
            break
        for name, setter in setters.items():
            value = getattr(inputs, name)
            if applied.get(name) != value:
                assert setter(value) is not False, name
                applied[name] = value
        if not execution.step():
            raise RunFailed("libcosim", h, t, f"execution.step() returned false in phase {driller.phase}")
        k += 1
        values = observer.last_real_values(s, string_refs) + observer.last_real_values(d, drawworks_refs)
        view = View(*values)
        if k == 1:
            assert view.top_displacement == 0.0, f"the string's top left the table: {view}"
        rows.append([k * h, *values])
    return driller.sheet, driller.events, np.array(rows)


def short_scenario(path, stands, folder):
    """The scenario at `path` with `stands` stands and a duration that holds them (110 s a
    stand), written into `folder`; returns its path."""
    text = Path(path).read_text()
    lines = []
    for line in text.split("\n"):
        if line.startswith("stands = "):
            line = f"stands = {stands}"
        elif line.startswith("duration = "):
            line = f"duration = {110.0 * stands!r}"
        lines.append(line)
    out = Path(folder) / Path(path).name
    out.write_text("\n".join(lines))
    return out


def run_native(scenario_path):
    """`dtd rig` on the scenario: its trip sheet (a list of dicts of floats) and time series
    ({column: array})."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([str(DTD), "rig", str(scenario_path), "--out", out], check=True, capture_output=True)
        with open(Path(out) / "trip_sheet.csv") as f:
            sheet = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        with open(Path(out) / "timeseries.csv") as f:
            rows = list(csv.DictReader(f))
    series = {k: np.array([float(r[k]) for r in rows]) for k in ("time", "hook_load", "bit_depth")}
    return sheet, series


def compare(sheet, native):
    """Per stand: libcosim's and dtd rig's peak and mean hook load of the pull and bit depth,
    and their relative differences."""
    rows = []
    for ours, theirs in zip(sheet, native, strict=True):
        row = {"stand": ours.stand}
        for name in COMPARED:
            a, b = getattr(ours, name), theirs[name]
            row[f"{name}_libcosim"], row[f"{name}_native"] = a, b
            row[f"{name}_rel"] = (a - b) / abs(b)
        row["lift_off_time_libcosim"], row["lift_off_time_native"] = ours.lift_off_time, theirs["lift_off_time"]
        rows.append(row)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--in", dest="direction", action="store_const", const="in", default="out", help="trip_in_stands.toml")
    parser.add_argument("--stands", type=int, help="fewer stands than the scenario's 10")
    parser.add_argument("--step-ms", type=float, default=2.0, help="libcosim's communication step [ms]")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    out = args.out or ROOT / "docs" / "figures" / "rig_trip" / args.direction
    with tempfile.TemporaryDirectory() as folder:
        scenario = SCENARIOS[args.direction]
        if args.stands:
            scenario = short_scenario(scenario, args.stands, folder)
        native, series = run_native(scenario)
        sheet, _, run = run_libcosim(scenario, h=args.step_ms * 1e-3)
    rows = compare(sheet, native)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "libcosim_vs_native.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    axes[0].plot(series["time"], series["hook_load"] / 1e3, "k", lw=2, label="dtd rig (native)")
    axes[0].plot(run[:, 0], run[:, 1] / 1e3, lw=0.8, label=f"libcosim from Rig.ssp, {args.step_ms:g} ms")
    axes[0].set_ylabel("hook load of the string [kN]")
    axes[0].legend(fontsize=8)
    axes[1].plot(series["time"], series["bit_depth"], "k", lw=2, label="dtd rig (native)")
    axes[1].plot(run[:, 0], run[:, 4], lw=0.8, label="libcosim")
    axes[1].set_ylabel("bit depth [m MD]")
    axes[1].set_xlabel("time [s]")
    fig.suptitle(f"Trip {args.direction} stand by stand: the master script in libcosim against dtd rig")
    fig.tight_layout()
    fig.savefig(out / "hook_load.png", dpi=110)
    print("| stand | peak hook load libcosim / native [kN] | diff | mean hook load libcosim / native [kN] | diff | bit depth libcosim / native [m] | diff [mm] |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['stand']} | {r['peak_hook_load_libcosim'] / 1e3:.2f} / {r['peak_hook_load_native'] / 1e3:.2f} | {100 * r['peak_hook_load_rel']:+.3f} % "
            f"| {r['mean_hook_load_libcosim'] / 1e3:.2f} / {r['mean_hook_load_native'] / 1e3:.2f} | {100 * r['mean_hook_load_rel']:+.3f} % "
            f"| {r['bit_depth_libcosim']:.4f} / {r['bit_depth_native']:.4f} | {1e3 * (r['bit_depth_libcosim'] - r['bit_depth_native']):+.1f} |"
        )


if __name__ == "__main__":
    main()
