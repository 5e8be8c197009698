#!/usr/bin/env bash
# Installs what the quick start and the tests need beyond Rust and python3: the Debian
# packages the plots link against and libclang-dev, which bindgen in `fmi-sys` (under the
# `fmi` crate of the importer test) needs (checked with dpkg -s, installed with apt-get as root)
# and a Python virtual environment .venv with the pinned packages of requirements.txt
# and the project's Python package (python/dtd: the fmpy driver, the scripts as
# `python -m dtd.<name>`, the studies and their `dtd-studies` command).
set -euo pipefail
cd "$(dirname "$0")/.."

missing=()
for pkg in libfontconfig1-dev libfreetype-dev fonts-dejavu-core libclang-dev python3-venv; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  # python3-venv only matters where python3 is Debian's; skip it if venv already works.
  if python3 -c 'import venv, ensurepip' 2>/dev/null; then
    missing=("${missing[@]/python3-venv}")
  fi
  pkgs=$(printf '%s ' "${missing[@]}" | xargs)
  if [ -n "$pkgs" ]; then
    echo "setup: installing Debian packages: $pkgs" >&2
    if [ "$(id -u)" -eq 0 ]; then
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $pkgs >/dev/null
    else
      sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $pkgs >/dev/null
    fi
  fi
fi

if [ ! -x .venv/bin/python ] || ! cmp -s scripts/requirements.txt .venv/requirements.txt; then
  echo "setup: creating .venv with the pinned Python packages" >&2
  rm -rf .venv
  python3 -m venv .venv
  .venv/bin/pip install -q --upgrade pip >/dev/null
  .venv/bin/pip install -q -r scripts/requirements.txt
  cp scripts/requirements.txt .venv/requirements.txt
fi

# The project's Python package (dtd), editable, from this checkout; the studies package it
# replaced (dtd-studies, before issue 19) removed from an older .venv.
if [ "$(.venv/bin/python -c 'import dtd; print(dtd.__file__)' 2>/dev/null)" != "$PWD/python/dtd/__init__.py" ]; then
  echo "setup: installing the dtd Python package into .venv" >&2
  .venv/bin/pip uninstall -q -y dtd-studies >/dev/null 2>&1 || true
  # compat: python/ itself on sys.path (a .pth file), so the package wins over the Rust
  # crate folder dtd/ that a run from the repository root would import as a namespace package.
  .venv/bin/pip install -q --no-deps --no-build-isolation -e python --config-settings editable_mode=compat
fi

# GNU Octave is needed only to regenerate docs/data/aarsnes_shor_well_b.csv from the
# authors' code (scripts/aarsnes_shor_reference.sh); no test runs it. Said, not installed.
if ! command -v octave-cli >/dev/null 2>&1; then
  echo "setup: optional: apt-get install octave, for scripts/aarsnes_shor_reference.sh" >&2
fi
