"""Synthetic measured hook loads: the model's static loads at known friction factors plus
Gaussian noise from a fixed seed, written as a measured file. What the calibration is
checked against, and the example data of docs/studies.md."""

import csv

import numpy as np

from . import loads


def measurements(model, scenario, depths, factors, noise, seed, operations=("pick_up", "slack_off", "rotating")):
    """Rows (bit_depth, operation, hook_load [N]) at each depth and operation."""
    rng = np.random.default_rng(seed)
    rows = []
    for depth in depths:
        for operation in operations:
            exact = model.initial_hook_load(loads.static_case(model, scenario, depth, operation, factors))
            rows.append((depth, operation, exact + noise * rng.standard_normal()))
    return rows


def write(path, rows):
    """The measured-file format `dtd-studies` reads."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["bit_depth", "operation", "hook_load"])
        for depth, operation, load in rows:
            writer.writerow([depth, operation, f"{load:.1f}"])
