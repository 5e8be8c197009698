"""The trip envelope: per bit depth and direction, the largest trip speed (reached and left
at the scenario's acceleration) for which the dynamic model keeps the peak hook load below
the rig's capacity and no node beyond helical buckling. Bisection on the speed, one task
per depth and direction, assuming a trip that is safe at some speed is safe at any lower
one."""

import csv
import json
from dataclasses import asdict, dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .model import Trip  # noqa: E402
from .loads import depth_parameters  # noqa: E402

COLUMNS = [
    "bit_depth", "direction", "max_speed", "limit", "peak_hook_load", "min_hook_load", "buckling_checked",
    "runs", "fmu_guid", "fmu_version", "fmu_sha256", "parameters",
]  # fmt: skip
DYNAMIC_MODELS = ("rigid", "elastic_constant", "elastic_karnopp")


@dataclass(frozen=True)
class Search:
    """What one bisection needs besides the FMU parameters."""

    capacity: float  # largest allowed hook load [N]
    acceleration: float  # [m/s²]
    speed_max: float  # upper end of the search [m/s]
    tolerance: float  # width of the final bracket [m/s]
    cruise: float  # time at full speed [s]
    settle: float  # time at rest after the trip [s]


def cases(description, scenario, depths, search):
    """(bit depth, direction, FMU parameters, search) per task. The friction state at rest
    is the one the trip mobilises: pick-up for out, slack-off for in."""
    model = scenario.parameters.get("friction_model", "elastic_karnopp")
    model = model if model in DYNAMIC_MODELS else "elastic_karnopp"
    out = []
    for depth in depths:
        for direction, initial in (("out", "pick_up"), ("in", "slack_off")):
            parameters = {
                **scenario.parameters,
                **depth_parameters(depth),
                "friction_model": model,
                "initial_friction": initial,
            }
            out.append((depth, direction, parameters, search))
    return out


def evaluate(model, case):
    """On a worker: the bisection of one depth and direction."""
    depth, direction, parameters, search = case
    runs = []

    def trip(speed):
        result = model.trip(parameters, Trip(speed, search.acceleration, search.cruise, search.settle, direction))
        runs.append(result)
        return result

    def violated(result):
        if result.peak_hook_load >= search.capacity:
            return "hook load capacity"
        if result.helically_buckled:
            return "helical buckling"
        return None

    top = trip(search.speed_max)
    best, limit = (search.speed_max, top), violated(top)
    if limit is not None:
        lo, hi = 0.0, search.speed_max
        best = (0.0, None)
        while hi - lo > search.tolerance:
            mid = 0.5 * (lo + hi)
            result = trip(mid)
            if violated(result) is None:
                lo, best = mid, (mid, result)
            else:
                hi, limit = mid, violated(result)
    speed, result = best
    return {
        "bit_depth": depth,
        "direction": direction,
        "max_speed": speed,
        "limit": limit or "none below the search's top speed",
        "peak_hook_load": "" if result is None else repr(result.peak_hook_load),
        "min_hook_load": "" if result is None else repr(result.min_hook_load),
        "buckling_checked": runs[0].helically_buckled is not None,
        "runs": len(runs),
        "fmu_guid": model.identity.guid,
        "fmu_version": model.identity.version,
        "fmu_sha256": model.identity.sha256,
        "parameters": json.dumps({**parameters, "search": asdict(search)}, sort_keys=True),
    }


def run(cluster, description, scenario, depths, search, out):
    """Computes the envelope, writes trip_envelope.csv and trip_envelope.png into `out`."""
    rows = cluster.map(evaluate, cases(description, scenario, depths, search), chunk=1, label="trip envelope")
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "trip_envelope.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, search, scenario.name, out / "trip_envelope.png")
    for row in rows:
        print(f"  {row['bit_depth']:7.1f} m, trip {row['direction']:>3}: {row['max_speed']:.3f} m/s ({row['limit']})")
    return rows


def plot(rows, search, title, path):
    """Largest trip speed against bit depth, out and in."""
    fig, ax = plt.subplots(figsize=(8, 6))
    for direction, colour in (("out", "tab:red"), ("in", "tab:blue")):
        line = [r for r in rows if r["direction"] == direction]
        ax.plot([r["max_speed"] for r in line], [r["bit_depth"] for r in line], "o-", color=colour, label=f"trip {direction}")
    ax.axvline(search.speed_max, color="grey", ls=":", label="top of the search")
    ax.invert_yaxis()
    ax.set_xlabel("largest trip speed [m/s]")
    ax.set_ylabel("bit depth [m MD]")
    ax.set_title(
        f"Trip envelope: {title}\ncapacity {search.capacity / 1e3:.0f} kN, acceleration {search.acceleration:.3g} m/s²"
    )
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
