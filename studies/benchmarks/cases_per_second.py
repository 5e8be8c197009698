"""Benchmark (not a test): cases per second of the studies on a local Dask cluster of 1 and
2 workers, for static soft-string cases (a broomstick, 16 cases a task) and dynamic trips
(one 9 m-segment trip of about 17 s a task). Cluster start-up is timed apart.

Usage: .venv/bin/python studies/benchmarks/cases_per_second.py [--workers 1,2]"""

import argparse
import os
import time

from dtd import ROOT, STRING_FMU as DEFAULT_FMU, scenario
from dtd.fmu import Description
from dtd.studies import broomstick
from dtd.studies.cluster import Cluster
from dtd.studies.loads import evaluate
from dtd.studies.model import Trip

TRIPS = 8


def trip_case(model, parameters):
    """One trip out at 1 m/s with the scenario's 0.28 m/s² and a 5 s cruise."""
    return model.trip(parameters, Trip(1.0, 0.2777777777777778, 5.0, 3.0, "out")).peak_hook_load


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--workers", default="1,2")
    args = p.parse_args()
    description = Description(DEFAULT_FMU)
    case = scenario.load(ROOT / "scenarios" / "trip_out_trapezoidal.toml", description.has)
    depths = [1500.0 + 10.0 * k for k in range(121)]
    static = [p for _, p in broomstick.cases(description, case, depths, [0.1, 0.2, 0.3])]
    trips = [dict(case.parameters, initial_friction="pick_up") for _ in range(TRIPS)]
    print(f"load average before: {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| workers | start-up [s] | static cases | static cases/s | trips | trips/s |")
    print("|---|---|---|---|---|---|")
    for n in (int(w) for w in args.workers.split(",")):
        started = time.perf_counter()
        with Cluster(DEFAULT_FMU, workers=n) as cluster:
            cluster.map(evaluate, static[: 2 * n], chunk=1, label="warm-up")
            up = time.perf_counter() - started
            t0 = time.perf_counter()
            cluster.map(evaluate, static, chunk=16, label="static")
            t_static = time.perf_counter() - t0
            t0 = time.perf_counter()
            cluster.map(trip_case, trips, chunk=1, label="trips")
            t_trips = time.perf_counter() - t0
        print(f"| {n} | {up:.1f} | {len(static)} | {len(static) / t_static:.0f} | {TRIPS} | {TRIPS / t_trips:.2f} |")


if __name__ == "__main__":
    main()
