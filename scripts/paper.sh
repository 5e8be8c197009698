#!/usr/bin/env bash
# Regenerates docs/figures/*.png, docs/validation.md, docs/results.json and
# scenarios/calibrated/ from the built FMU through fmpy (a few minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --release -q -p fmu_build
.venv/bin/python -m dtd.paper "$@"
