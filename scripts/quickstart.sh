#!/usr/bin/env bash
# Builds the FMU and runs its main job through fmpy on the built-in default case (the
# paper's well, trip out, trapezoidal hook): writes out/default/hook_load.csv and .png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --release -q -p fmu_build
.venv/bin/python -m dtd.run_default target/fmu/DynamicTorqueDrag.fmu out/default
