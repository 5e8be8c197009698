"""Regenerates the figures and numbers of docs/field.md: the Volve F-4 day (the shared
WITSML files, `dtd.field_data`) through the survey check (`dtd survey`), the strokes, the
fits (one factor, per direction, with a weight factor, with a tare correction), the
prediction of the lower half of the pick-ups from the upper, the broomstick with the
strokes, and the hypothesis tests the data allow (weight against the hangs, trip speed,
the in-slips readings by block direction). About a minute on two cores.

Usage: .venv/bin/python -m dtd.field (needs `cargo build --release --bins` and the FMU)"""

import csv
import json
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from . import DTD, ROOT, STRING_FMU, field_data, scenario  # noqa: E402
from .studies import broomstick, calibrate, measured, strokes  # noqa: E402
from .studies.cluster import Cluster  # noqa: E402
from .studies.model import Model  # noqa: E402

SCENARIO = ROOT / "scenarios" / "field" / "volve_f4.toml"
OUT = ROOT / "out" / "field"
FIGURES = ROOT / "docs" / "figures"
RESULTS = ROOT / "docs" / "field.json"
#: The broomstick's lines: cased-hole factors and bit depths [m MD].
MUS = [0.1, 0.2, 0.3]
DEPTHS = [2000.0 + 25.0 * k for k in range(25)]


def survey_checks(data):
    """`dtd survey` on each shared trajectory: its two lines of output."""
    out = {}
    for well in ("F-4", "F-7", "F-9"):
        run = subprocess.run([str(DTD), "survey", str(data / well / "trajectory.xml")], capture_output=True, text=True,
                             check=True)
        out[well] = run.stdout.strip().replace(str(data), "data/volve")
    return out


def halves(points):
    """(upper, lower) depth Spans splitting the points in two equal halves."""
    depths = sorted(p.bit_depth for p in points)
    middle = 0.5 * (depths[len(depths) // 2 - 1] + depths[len(depths) // 2])
    return calibrate.Span(0.0, middle), calibrate.Span(middle, depths[-1])


def speed_test(points, document, out):
    """Residual of the fit on all points against the stroke's trip speed (linear
    regression): does a faster pull read heavier than the static model?"""
    rows = list(_csv(out / "residuals.csv"))
    strokes_ = list(_csv(OUT / "strokes" / "measured.csv"))
    v = np.array([float(strokes_[int(r["line"]) - 2]["trip_speed"]) for r in rows])  # line 2: the first stroke
    res = np.array([float(r["residual"]) for r in rows])
    fit = stats.linregress(v, -res)  # measured - model
    return {"points": len(v), "slope_n_per_m_s": float(fit.slope), "slope_standard_error": float(fit.stderr),
            "correlation": float(fit.rvalue), "p_value": float(fit.pvalue), "speed_range": [float(v.min()),
                                                                                            float(v.max())]}


def _csv(path):
    with open(path, newline="") as f:
        yield from csv.DictReader(f)


def hang_test(rows, hangs, pick_ups, mu):
    """The hangs (string at rest after a pick-up) against the model's friction-free line
    and the pick-up line at the fitted factor; a plot."""
    rotating = sorted((r["bit_depth"], r["hook_load"]) for r in rows if r["operation"] == "rotating")
    depth, free = np.array(rotating).T
    h_depth = np.array([float(h["bit_depth"]) for h in hangs])
    h_load = np.array([float(h["hook_load"]) for h in hangs])
    difference = h_load - np.interp(h_depth, depth, free)
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(free / 1e3, depth, color="tab:green", label="model, friction-free (rotating)")
    line = sorted((r["bit_depth"], r["hook_load"]) for r in rows if r["operation"] == "pick_up" and r["mu"] == mu)
    ax.plot(np.array(line)[:, 1] / 1e3, np.array(line)[:, 0], color="tab:red", label=f"model pick-up, mu_cased = {mu:g}")
    ax.scatter([p.hook_load / 1e3 for p in pick_ups], [p.bit_depth for p in pick_ups], color="tab:red",
               edgecolor="black", zorder=3, label="measured pick-ups")
    ax.scatter(h_load / 1e3, h_depth, marker="x", color="tab:purple", zorder=3, label="measured hangs (at rest)")
    ax.invert_yaxis()
    ax.set_xlabel("hook load, net of the tare [kN]")
    ax.set_ylabel("bit depth [m MD]")
    ax.set_title("Volve F-4, 2016-10-04: pick-ups and hangs")
    ax.grid(True)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "hangs.png", dpi=90)
    plt.close(fig)
    return {"hangs": len(h_load), "mean_above_friction_free_n": float(difference.mean()),
            "median_above_friction_free_n": float(np.median(difference)),
            "below_friction_free": int((difference < 0).sum())}


def main():
    data = field_data()
    if not data.is_dir():
        raise SystemExit(f"dtd.field: no field data at {data} (data/volve in the checkout, or set DTD_FIELD_DATA)")
    logs = sorted((data / "F-4").glob("*Time*_2016-10-04.xml"))
    results = {"survey": survey_checks(data)}
    found, slips, curves = strokes.run(logs, OUT / "strokes")
    results["strokes"] = strokes.summary(found, slips, curves)
    model = Model(STRING_FMU)
    case = scenario.load(SCENARIO, model.has)
    points = measured.read(OUT / "strokes" / "measured.csv", case.well_depth(0.0))
    upper, lower = halves(points)
    fits = {
        "all": dict(),
        "upper_to_lower": dict(train=upper, predict=lower),
        "lower_to_upper": dict(train=lower, predict=upper),
        "per_direction": dict(train=upper, predict=lower, params=calibrate.parameters(model, case, per_direction=True)),
        "weight_factor": dict(train=upper, predict=lower, params=calibrate.parameters(model, case, weight=True)),
        "tare_correction": dict(train=upper, predict=lower, params=calibrate.parameters(model, case, tare=True)),
    }
    with Cluster(STRING_FMU, workers=2) as cluster:
        results["fits"] = {name: calibrate.run(cluster, model, case, points, OUT / name, **kw) for name, kw in fits.items()}
        mu = round(results["fits"]["all"]["parameters"]["mu_cased"], 2)
        rows = broomstick.run(cluster, model, case, DEPTHS, sorted(set(MUS + [mu])), OUT / "broomstick", points)
    model.close()
    results["speed"] = speed_test(points, results["fits"]["all"], OUT / "all")
    hangs = list(_csv(OUT / "strokes" / "hangs.csv"))
    results["hangs"] = hang_test(rows, hangs, points, mu)
    for doc in results["fits"].values():
        doc.pop("fmu", None)
    # Paths relative to the checkout, so the record does not depend on where it lives.
    RESULTS.write_text(json.dumps(results, indent=2).replace(str(ROOT) + "/", "") + "\n")
    FIGURES.mkdir(parents=True, exist_ok=True)
    for source, name in [("strokes/strokes.png", "strokes"), ("broomstick/broomstick.png", "broomstick"),
                         ("upper_to_lower/calibration.png", "upper_to_lower"), ("hangs.png", "hangs"),
                         ("weight_factor/calibration.png", "weight_factor")]:  # fmt: skip
        shutil.copy(OUT / source, FIGURES / f"field_{name}.png")
    print(f"wrote {RESULTS} and docs/figures/field_*.png")


if __name__ == "__main__":
    main()
