"""Regenerates the example measured file and the figures of docs/studies.md by running the
three studies on the paper's trip-out scenario (about two minutes on two cores).

Usage: .venv/bin/python studies/examples/make_docs.py"""

import shutil
import sys

from dtd import ROOT, STRING_FMU as DEFAULT_FMU, scenario
from dtd.studies import cli, synthetic
from dtd.studies.model import Model

EXAMPLES = ROOT / "studies" / "examples"
SCENARIO = ROOT / "scenarios" / "trip_out_trapezoidal.toml"
MEASURED = EXAMPLES / "measured_paper_well.csv"
SHOE_SCENARIO = EXAMPLES / "paper_well_cased_open.toml"
SHOE_MEASURED = EXAMPLES / "measured_cased_open.csv"
OUT = ROOT / "out" / "studies"
FIGURES = ROOT / "docs" / "figures"
#: The "rig's" friction factors and weight-indicator scatter behind the example data.
TRUE_MU, TRUE_CASED_OPEN, NOISE_N, SEED = 0.24, {"mu_cased": 0.18, "mu_open": 0.27}, 3000.0, 2026


def main():
    model = Model(DEFAULT_FMU)
    case = scenario.load(SCENARIO, model.has)
    depths = [300.0 + 200.0 * k for k in range(13)]
    synthetic.write(MEASURED, synthetic.measurements(model, case, depths, {"mu_dynamic": TRUE_MU}, NOISE_N, SEED))
    shoe = scenario.load(SHOE_SCENARIO, model.has)
    synthetic.write(SHOE_MEASURED, synthetic.measurements(model, shoe, depths, TRUE_CASED_OPEN, NOISE_N, SEED))
    model.close()
    runs = {
        "broomstick": ["broomstick", str(SCENARIO), "--depths", "100:2700:50", "--mu", "0.1,0.2,0.3,0.4",
                       "--measured", str(MEASURED)],
        "calibrate": ["calibrate", str(SCENARIO), "--measured", str(MEASURED)],
        "calibrate_cased_open": ["calibrate", str(SHOE_SCENARIO), "--measured", str(SHOE_MEASURED)],
        "trip-envelope": ["trip-envelope", str(SCENARIO), "--depths", "600:2700:300", "--capacity", "480e3"],
    }  # fmt: skip
    for name, argv in runs.items():
        print(f"== dtd-studies {' '.join(argv)}", file=sys.stderr)
        cli.main(argv + ["--out", str(OUT / name)])
    FIGURES.mkdir(parents=True, exist_ok=True)
    for name, png in [("broomstick", "broomstick.png"), ("calibrate", "calibration.png"),
                      ("calibrate_cased_open", "calibration.png"), ("trip-envelope", "trip_envelope.png")]:  # fmt: skip
        shutil.copy(OUT / name / png, FIGURES / f"studies_{name.replace('-', '_')}.png")


if __name__ == "__main__":
    main()
