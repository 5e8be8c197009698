"""Runs the `dtd` command line (target/release/dtd, built by `cargo build --release --bins`)
and reads what it writes: the time series of `dtd run`, the loads `dtd static` prints."""

import subprocess
from pathlib import Path

import numpy as np

from . import DTD


def run(scenario, out):
    """Runs `dtd run scenario --out out`; its timeseries.csv as a numpy record array (one
    field per column)."""
    subprocess.run([str(DTD), "run", str(scenario), "--out", str(out)], check=True, capture_output=True)
    return np.genfromtxt(Path(out) / "timeseries.csv", delimiter=",", names=True)


def static_value(scenario, label):
    """The number `dtd static scenario` prints after `label` (in kN or kN·m), in N or N·m."""
    text = subprocess.run([str(DTD), "static", str(scenario)], check=True, capture_output=True, text=True).stdout
    line = next(line for line in text.splitlines() if label in line)
    return float(line.split(label, 1)[1].split()[0]) * 1e3
