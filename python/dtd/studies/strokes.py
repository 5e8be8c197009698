"""Pick-up, slack-off and rotating-off-bottom strokes taken from WITSML time logs, as a
field engineer takes them for a broomstick, with the travelling-equipment tare from the
in-slips readings. The rules (each a named constant below):

- Every curve comes from the log that samples it most finely (block position and bit
  depth from a 5 s log, hook load from a 15 s one, ...).
- A *stroke* is a run of block-position samples moving the same way at least
  `MOVING_M_S`, for at least `MIN_STROKE_S` and `MIN_TRAVEL_M`, with the string on the
  hook (the bit depth follows the block: it moves by at least `FOLLOW_RATIO` of the block
  travel, and the hook load exceeds the tare by `MIN_NET_LOAD_N`) and the bit in the well (bit depth above `MIN_BIT_DEPTH_M` and at least
  `OFF_BOTTOM_M` above the hole depth: off bottom, so the rig's WOB, a hook-load
  difference, says nothing and is not used).
- Pumps off (flow in below `PUMPS_OFF_M3_S`) and no rotation (below `STILL_RPM`): block
  up a *pick-up*, block down a *slack-off*. Rotating at least `ROTATING_RPM` with the
  pumps off and the block moving at most `MOVING_M_S` for `MIN_STROKE_S`: *rotating off
  bottom*.
- The hook load of a stroke is the median of the hook-load samples once the block has
  moved `MOBILISE_M` (the string stretched, friction mobilised along it) and before it
  stops; its bit depth the mean bit depth at those samples; its trip speed the median
  block speed over them.
- *In-slips readings*: the block moving while the bit stays (bit speed below
  `SLIPS_BIT_M_S`): the hook carries the travelling equipment alone. A stroke's tare is
  the median of the in-slips readings within `TARE_WINDOW_S` of it (else of all); the
  measured hook load is the stroke's minus its tare.
- A *hang* (not a stroke: the friction state at rest is anywhere between pick-up and
  slack-off): after a pick-up the block at rest (slower than `STILL_M_S`) for at least
  `MIN_HANG_S`; its hook load the median of the samples from `HANG_SETTLE_S` after the
  stop to the end of the rest or until the hook load falls below `HANG_FRACTION` of the
  stroke's (the slips set), net of the stroke's tare. Written to hangs.csv."""

import csv
from dataclasses import asdict, dataclass
from datetime import datetime, timezone

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..witsml import Log, WitsmlError  # noqa: E402

#: Curve -> (mnemonic, quantity): what the rules read.
CURVES = {
    "hook_load": ("HKLD", "force"),
    "block": ("BLOCKCOMP", "length"),
    "bit_depth": ("BITDEP", "length"),
    "hole_depth": ("MDEPTH", "length"),
    "flow_in": ("FLOWIN", "flow rate"),
    "rotary_speed": ("SURF_RPM", "rotary speed"),
}
MOVING_M_S = 0.05
MIN_STROKE_S = 20.0
MIN_TRAVEL_M = 3.0
FOLLOW_RATIO = 0.5
MIN_BIT_DEPTH_M = 10.0
OFF_BOTTOM_M = 1.0
PUMPS_OFF_M3_S = 1e-3
STILL_RPM = 5.0
ROTATING_RPM = 20.0
MOBILISE_M = 1.5
MIN_NET_LOAD_N = 50e3
SLIPS_BIT_M_S = 0.01
TARE_WINDOW_S = 900.0
STILL_M_S = 0.01
MIN_HANG_S = 20.0
HANG_SETTLE_S = 5.0
HANG_FRACTION = 0.5
RPM = 2.0 * np.pi / 60.0

COLUMNS = [
    "bit_depth", "operation", "hook_load", "time", "start", "end", "trip_speed", "raw_hook_load", "tare",
    "hook_load_samples", "hook_load_spread",
]


@dataclass(frozen=True)
class Series:
    """One curve: sample times [s since 1970 UTC] and SI values, nulls dropped."""

    time: np.ndarray
    value: np.ndarray
    source: str
    nulls: int

    def at(self, t):
        """Linear interpolation at times t."""
        return np.interp(t, self.time, self.value)


@dataclass(frozen=True)
class Stroke:
    """One stroke: `hook_load` is net of the tare [N]; times in s since 1970 UTC."""

    bit_depth: float
    operation: str
    hook_load: float
    time: float
    start: float
    end: float
    trip_speed: float
    raw_hook_load: float
    tare: float
    hook_load_samples: int
    hook_load_spread: float


@dataclass(frozen=True)
class Hang:
    """The string at rest on the hook after a pick-up: `hook_load` net of the tare [N]."""

    bit_depth: float
    hook_load: float
    time: float
    duration: float
    hook_load_samples: int


def curves(paths):
    """Series of every curve of CURVES from the logs `paths`, each from the log with the
    most samples of it; a curve no log has is refused naming the files."""
    logs = [Log(p) for p in paths]
    for log in logs:
        if not log.time_indexed:
            raise WitsmlError(log.path, "a depth-indexed log; strokes need time logs", log.index_curve)
    out = {}
    for name, (mnemonic, quantity) in CURVES.items():
        having = [log for log in logs if log.has(mnemonic)]
        if not having:
            raise WitsmlError(", ".join(str(p) for p in paths), "missing curve in every log", mnemonic)
        log = max(having, key=lambda log: len(log.index))
        value = log.curve(mnemonic, quantity, nulls="nan")
        keep = np.isfinite(value)
        if keep.sum() < 2:
            raise WitsmlError(log.path, "fewer than 2 values that are not null", mnemonic)
        out[name] = Series(log.index[keep], value[keep], str(log.path), int((~keep).sum()))
    return out


def _runs(mask):
    """(first, last) index of each run of True in `mask`."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))


def tare_readings(c):
    """In-slips readings: (times, hook loads) of the hook-load samples taken while the
    block moves and the bit stays."""
    block, bit, hook = c["block"], c["bit_depth"], c["hook_load"]
    t = hook.time
    block_speed = np.gradient(block.value, block.time)
    bit_speed = np.gradient(bit.value, bit.time)
    moving = np.abs(np.interp(t, block.time, block_speed)) >= MOVING_M_S
    still = np.abs(np.interp(t, bit.time, bit_speed)) < SLIPS_BIT_M_S
    return t[moving & still], hook.value[moving & still]


def extract(c):
    """Strokes (in time order) and the in-slips readings of the curves `c`."""
    block = c["block"]
    t, z = block.time, block.value
    v = np.gradient(z, t)
    slips_t, slips_load = tare_readings(c)
    if len(slips_t) == 0:
        raise WitsmlError(c["hook_load"].source, "no in-slips reading (block moving, bit still): no tare", "HKLD")
    strokes = []
    for sign in (1.0, -1.0):
        for i, j in _runs(sign * v >= MOVING_M_S):
            stroke = _stroke(c, t, z, v, i, j, sign, slips_t, slips_load)
            if stroke is not None:
                strokes.append(stroke)
    rpm = c["rotary_speed"]
    for i, j in _runs(rpm.value >= ROTATING_RPM * RPM):
        stroke = _rotating(c, rpm.time[i], rpm.time[j], slips_t, slips_load)
        if stroke is not None:
            strokes.append(stroke)
    return sorted(strokes, key=lambda s: s.start), (slips_t, slips_load)


def _conditions(c, start, end):
    """Maximum flow in [m³/s] and rotary speed [rad/s] over [start, end]; whether the bit
    is in the well and off bottom throughout."""
    def over(series):
        inside = (series.time >= start) & (series.time <= end)
        return np.concatenate([series.value[inside], series.at([start, end])])

    bit, hole = over(c["bit_depth"]), c["hole_depth"].at(np.linspace(start, end, len(over(c["bit_depth"]))))
    in_well = bool((bit > MIN_BIT_DEPTH_M).all() and (hole - bit >= OFF_BOTTOM_M).all())
    return over(c["flow_in"]).max(), np.abs(over(c["rotary_speed"])).max(), in_well


def _tare(slips_t, slips_load, at):
    near = np.abs(slips_t - at) <= TARE_WINDOW_S
    return float(np.median(slips_load[near] if near.any() else slips_load))


def _stroke(c, t, z, v, i, j, sign, slips_t, slips_load):
    start, end = t[i], t[j]
    travel = abs(z[j] - z[i])
    if end - start < MIN_STROKE_S or travel < MIN_TRAVEL_M:
        return None
    bit = c["bit_depth"].at([start, end])
    if abs(bit[1] - bit[0]) < FOLLOW_RATIO * travel:
        return None  # the string in the slips: the block moves alone
    flow, rotation, in_well = _conditions(c, start, end)
    if not in_well or flow >= PUMPS_OFF_M3_S or rotation >= STILL_RPM * RPM:
        return None
    moved = np.abs(z[i : j + 1] - z[i])
    mobilised = t[i : j + 1][moved >= MOBILISE_M]
    if len(mobilised) == 0:
        return None
    hook = c["hook_load"]
    take = (hook.time >= mobilised[0]) & (hook.time <= end)
    if not take.any():
        return None
    speed = np.abs(np.interp(hook.time[take], t, v))
    operation = "pick_up" if sign > 0 else "slack_off"
    return _make(c, hook.time[take], hook.value[take], start, end, operation, float(np.median(speed)), slips_t,
                 slips_load)


def _rotating(c, start, end, slips_t, slips_load):
    if end - start < MIN_STROKE_S:
        return None
    flow, _, in_well = _conditions(c, start, end)
    block = c["block"]
    inside = (block.time >= start) & (block.time <= end)
    speed = np.abs(np.gradient(block.value, block.time))[inside]
    if not in_well or flow >= PUMPS_OFF_M3_S or len(speed) == 0 or speed.max() > MOVING_M_S:
        return None
    hook = c["hook_load"]
    take = (hook.time >= start) & (hook.time <= end)
    if not take.any():
        return None
    return _make(c, hook.time[take], hook.value[take], start, end, "rotating", float(np.median(speed)), slips_t,
                 slips_load)


def _make(c, times, loads, start, end, operation, speed, slips_t, slips_load):
    raw = float(np.median(loads))
    tare = _tare(slips_t, slips_load, 0.5 * (start + end))
    if raw - tare < MIN_NET_LOAD_N:
        return None  # nothing hangs on the hook but the travelling equipment
    return Stroke(
        bit_depth=float(np.mean(c["bit_depth"].at(times))),
        operation=operation,
        hook_load=raw - tare,
        time=float(np.mean(times)),
        start=float(start),
        end=float(end),
        trip_speed=speed,
        raw_hook_load=raw,
        tare=tare,
        hook_load_samples=len(loads),
        hook_load_spread=float(loads.max() - loads.min()),
    )


def hangs(c, found):
    """The hangs after the pick-up strokes `found` (rule in the module's doc)."""
    block, hook = c["block"], c["hook_load"]
    speed = np.abs(np.gradient(block.value, block.time))
    out = []
    for s in (s for s in found if s.operation == "pick_up"):
        after = block.time > s.end
        t, still = block.time[after], speed[after] < STILL_M_S
        if not still[:3].any():
            continue
        first = int(np.argmax(still))
        moving_again = np.flatnonzero(~still[first:])
        last = first + (int(moving_again[0]) - 1 if len(moving_again) else len(still) - first - 1)
        start, end = t[first] + HANG_SETTLE_S, t[last]
        take = (hook.time >= start) & (hook.time <= end)
        if end - t[first] < MIN_HANG_S or not take.any():
            continue
        net = hook.value[take] - s.tare
        landed = np.flatnonzero(net < HANG_FRACTION * s.hook_load)
        net = net[: landed[0]] if len(landed) else net
        if len(net) == 0:
            continue
        out.append(Hang(float(c["bit_depth"].at(start)), float(np.median(net)), float(start), float(end - t[first]),
                        len(net)))
    return out


def _iso(t):
    return datetime.fromtimestamp(t, timezone.utc).isoformat(timespec="seconds").replace("+00:00", "Z")


def run(paths, out):
    """Reads the logs, extracts the strokes, writes measured.csv (the studies' measured
    CSV: bit_depth, operation, hook_load, and the stroke's details), hangs.csv and
    strokes.png into `out`; returns (strokes, in-slips readings, curves)."""
    c = curves(paths)
    strokes, slips = extract(c)
    if not strokes:
        raise WitsmlError(", ".join(map(str, paths)), "no stroke found by the rules of `dtd.studies.strokes`")
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "measured.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        for s in strokes:
            row = asdict(s)
            row.update(time=_iso(s.time), start=_iso(s.start), end=_iso(s.end))
            writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in row.items()})
    rests = hangs(c, strokes)
    with open(out / "hangs.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, ["bit_depth", "hook_load", "time", "duration", "hook_load_samples"])
        writer.writeheader()
        for h in rests:
            writer.writerow({**{k: repr(v) if isinstance(v, float) else v for k, v in asdict(h).items()},
                             "time": _iso(h.time)})
    plot(c, strokes, slips, rests, out / "strokes.png")
    return strokes, slips, c


def summary(strokes, slips, c):
    """The strokes in words: counts per operation, depth range, tare, trip speeds."""
    lines = []
    for name, series in c.items():
        if series.nulls:
            lines.append(f"  {CURVES[name][0]} ({series.source}): {series.nulls} null rows dropped")
    for operation in ("pick_up", "slack_off", "rotating"):
        these = [s for s in strokes if s.operation == operation]
        if not these:
            lines.append(f"  {operation}: none")
            continue
        depth = [s.bit_depth for s in these]
        speed = [s.trip_speed for s in these]
        lines.append(
            f"  {operation}: {len(these)} strokes, bit {min(depth):.0f}-{max(depth):.0f} m MD, "
            f"trip speed {min(speed):.2f}-{max(speed):.2f} m/s, net hook load "
            f"{min(s.hook_load for s in these) / 1e3:.0f}-{max(s.hook_load for s in these) / 1e3:.0f} kN"
        )
    load = slips[1]
    block = c["block"]
    up = np.interp(slips[0], block.time, np.gradient(block.value, block.time)) > 0
    lines.append(
        f"  in-slips readings with the block going up: {up.sum()}, median {np.median(load[up]) / 1e3:.1f} kN; "
        f"down: {(~up).sum()}, median {np.median(load[~up]) / 1e3:.1f} kN"
        if up.any() and (~up).any() else "  in-slips readings in one block direction only"
    )
    lines.append(
        f"  tare (in slips, {len(load)} readings): median {np.median(load) / 1e3:.1f} kN, "
        f"quartiles {np.percentile(load, 25) / 1e3:.1f}-{np.percentile(load, 75) / 1e3:.1f} kN"
    )
    return "\n".join(lines)


def _after(strokes, rests):
    """The pick-up stroke each hang follows."""
    pick_ups = [s for s in strokes if s.operation == "pick_up"]
    return [max((s for s in pick_ups if s.end < h.time), key=lambda s: s.end) for h in rests]


def plot(c, strokes, slips, rests, path):
    """Raw hook load and block position against time, each stroke shaded and its hook
    load marked, the hangs and the in-slips readings dotted."""
    colours = {"pick_up": "tab:red", "slack_off": "tab:blue", "rotating": "tab:green"}
    t0 = c["block"].time[0]
    hours = lambda t: (np.asarray(t) - t0) / 3600.0  # noqa: E731
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(14, 8), sharex=True)
    ax1.plot(hours(c["hook_load"].time), c["hook_load"].value / 1e3, color="0.4", lw=0.7, label="hook load (raw)")
    ax1.scatter(hours(slips[0]), slips[1] / 1e3, s=4, color="black", label="in-slips readings (tare)")
    ax2.plot(hours(c["block"].time), c["block"].value, color="0.4", lw=0.7, label="block position")
    for operation, colour in colours.items():
        these = [s for s in strokes if s.operation == operation]
        for k, s in enumerate(these):
            for ax in (ax1, ax2):
                ax.axvspan(hours(s.start), hours(s.end), color=colour, alpha=0.25, lw=0,
                           label=f"{operation.replace('_', '-')} ({len(these)})" if k == 0 and ax is ax2 else None)
        if these:
            ax1.scatter(hours([s.time for s in these]), [s.raw_hook_load / 1e3 for s in these], color=colour,
                        edgecolor="black", zorder=3, s=18, label=f"{operation.replace('_', '-')} hook load")
    if rests:
        ax1.scatter(hours([h.time for h in rests]), [(h.hook_load + s.tare) / 1e3 for h, s in
                    zip(rests, _after(strokes, rests))], marker="x", color="tab:purple", zorder=3, label="hangs")
    start = datetime.fromtimestamp(t0, timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    ax1.set_ylabel("hook load [kN]")
    ax1.set_title(f"Strokes from the time logs (hours from {start})")
    ax2.set_ylabel("block position [m]")
    ax2.set_xlabel(f"time [h from {start}]")
    for ax in (ax1, ax2):
        ax.grid(True)
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
