#!/usr/bin/env bash
# Regenerates docs/figures/pumps_trip_out.png and .csv (pumps on and off during a trip)
# from the built FMU through fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --release -q -p fmu_build
.venv/bin/python -m dtd.pumps "$@"
