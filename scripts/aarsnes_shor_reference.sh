#!/usr/bin/env bash
# Regenerates docs/data/aarsnes_shor_well_b.csv from the authors' published code (Aarsnes &
# Shor 2018, MIT licence, github.com/Open-Source-Drilling-Community/Aarsnes-and-Shor-Torsional-Model
# at the commit below) with GNU Octave (Debian: apt-get install octave; not needed by the
# tests, which read the CSV). Usage: scripts/aarsnes_shor_reference.sh [OUT.csv] (about 30 s).
# AS_CELLS / AS_KT_RATE pass through (see scripts/aarsnes_shor_reference.m).
set -euo pipefail
cd "$(dirname "$0")/.."
commit=67002405b46a8f70dec3f25c2211fcb9a9db23f8
out=$(realpath -m "${1:-docs/data/aarsnes_shor_well_b.csv}")
command -v octave-cli >/dev/null || { echo "needs GNU Octave (apt-get install octave)" >&2; exit 1; }
code=$(mktemp -d)
trap 'rm -rf "$code"' EXIT
git clone -q https://github.com/Open-Source-Drilling-Community/Aarsnes-and-Shor-Torsional-Model "$code"
git -C "$code" checkout -q "$commit"
AS_CODE="$code" AS_OUT="$out" octave-cli -q scripts/aarsnes_shor_reference.m
echo "wrote $out"
