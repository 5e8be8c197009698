"""The broomstick chart: static hook load against bit depth for pick-up, slack-off and
rotating off bottom, one line per friction factor, measured points on top."""

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import loads  # noqa: E402

COLUMNS = ["bit_depth", "operation", "mu", "hook_load", "fmu_guid", "fmu_version", "fmu_sha256", "parameters"]
STYLE = {"pick_up": "tab:red", "slack_off": "tab:blue", "rotating": "tab:green"}


def varied_factor(description, scenario, depths):
    """The factor the lines vary: `mu_dynamic`, or with a casing shoe the open-hole
    `mu_open` (the cased-hole factor stays the scenario's, as drillers draw it), or
    `mu_cased` when every depth of the chart is above the shoe."""
    factors = loads.friction_factors(description, scenario)
    if len(factors) > 1 and max(depths) <= scenario.parameters["shoe_depth"]:
        return "mu_cased"
    return factors[-1]


def cases(description, scenario, depths, mus):
    """(row key, FMU parameters) per depth, friction factor and operation; rotating is
    frictionless axially, so it is computed once per depth (mu left empty)."""
    name = varied_factor(description, scenario, depths)
    out = []
    for depth in depths:
        for mu in mus:
            for operation in ("pick_up", "slack_off"):
                case = loads.static_case(description, scenario, depth, operation, {name: mu})
                out.append(((depth, operation, mu), case))
        rotating = loads.static_case(description, scenario, depth, "rotating", {name: mus[0]})
        out.append(((depth, "rotating", None), rotating))
    return out


def run(cluster, description, scenario, depths, mus, out, measured=None):
    """Computes the chart on `cluster`, writes broomstick.csv and broomstick.png into
    `out`, and returns the rows."""
    todo = cases(description, scenario, depths, mus)
    results = cluster.map(loads.evaluate, [p for _, p in todo], chunk=16, label="broomstick")
    rows = [
        dict(bit_depth=d, operation=op, mu="" if mu is None else mu, **r) for ((d, op, mu), _), r in zip(todo, results)
    ]
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "broomstick.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({**row, "hook_load": repr(row["hook_load"])})
    plot(rows, mus, varied_factor(description, scenario, depths), measured, scenario.name, out / "broomstick.png")
    return rows


def plot(rows, mus, factor, measured, title, path):
    """Hook load [kN] across, bit depth down, as drillers draw it."""
    fig, ax = plt.subplots(figsize=(8, 8))
    dashes = ["-", "--", "-.", ":"]
    for operation in ("pick_up", "slack_off"):
        for k, mu in enumerate(mus):
            line = [r for r in rows if r["operation"] == operation and r["mu"] == mu]
            ax.plot([r["hook_load"] / 1e3 for r in line], [r["bit_depth"] for r in line], dashes[k % len(dashes)],
                    color=STYLE[operation], label=f"{operation.replace('_', '-')}, {factor} = {mu:g}")
    line = [r for r in rows if r["operation"] == "rotating"]
    ax.plot([r["hook_load"] / 1e3 for r in line], [r["bit_depth"] for r in line], color=STYLE["rotating"],
            label="rotating off bottom")
    for operation in loads.OPERATIONS:
        points = [p for p in measured or [] if p.operation == operation]
        if points:
            ax.scatter([p.hook_load / 1e3 for p in points], [p.bit_depth for p in points], color=STYLE[operation],
                       edgecolor="black", zorder=3, label=f"measured {operation.replace('_', '-')}")
    ax.invert_yaxis()
    ax.set_xlabel("hook load [kN]")
    ax.set_ylabel("bit depth [m MD]")
    ax.set_title(f"Broomstick: {title}")
    ax.grid(True)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
