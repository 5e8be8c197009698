"""The broomstick on Dask: the same chart, byte for byte, from one local worker, two local
workers and an external cluster (`dask scheduler` and `dask worker` as separate processes
on loopback); every row names the FMU and the parameters that made it."""

import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from distributed import Client

from dtd.fmu import FmuError
from dtd.studies import broomstick, cli, loads

DASK = Path(sys.executable).with_name("dask")
ARGS = ["--depths", "1500:2700:600", "--mu", "0.15,0.3"]


def cli_broomstick(scenario_path, fmu_path, out, *extra):
    cli.main(["broomstick", str(scenario_path), *ARGS, "--fmu", str(fmu_path), "--out", str(out), *extra])
    return (out / "broomstick.csv").read_text()


@pytest.fixture
def external_cluster(tmp_path, repo):
    """A scheduler and two single-threaded workers started as processes, stopped after."""
    env = dict(os.environ, PYTHONPATH=str(repo / "python"))
    file = tmp_path / "scheduler.json"
    common = ["--no-dashboard"]
    scheduler = subprocess.Popen(
        [str(DASK), "scheduler", "--host", "127.0.0.1", "--port", "0", "--scheduler-file", str(file), *common],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    workers = None
    try:
        deadline = time.monotonic() + 120
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        address = json.loads(file.read_text())["address"]
        workers = subprocess.Popen(
            [str(DASK), "worker", address, "--nworkers", "2", "--nthreads", "1", "--host", "127.0.0.1", *common],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )  # fmt: skip
        with Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
        yield address
    finally:
        for process in (workers, scheduler):
            if process is not None:
                process.terminate()
                process.wait(timeout=60)


def test_broomstick_is_identical_on_one_two_and_external_workers(tmp_path, scenario_path, fmu_path, external_cluster):
    one = cli_broomstick(scenario_path, fmu_path, tmp_path / "one", "--workers", "1")
    two = cli_broomstick(scenario_path, fmu_path, tmp_path / "two", "--workers", "2")
    external = cli_broomstick(scenario_path, fmu_path, tmp_path / "external", "--scheduler", external_cluster)
    assert one == two == external
    assert len(one.splitlines()) == 1 + 3 * (2 * 2 + 1)


def test_every_row_records_the_fmu_and_reproduces_from_its_parameters(tmp_path, scenario_path, fmu_path, model):
    text = cli_broomstick(scenario_path, fmu_path, tmp_path, "--workers", "2")
    rows = list(csv.DictReader(text.splitlines()))
    for row in rows:
        assert (row["fmu_guid"], row["fmu_version"], row["fmu_sha256"]) == tuple(vars(model.identity).values())
        parameters = json.loads(row["parameters"])
        assert parameters["bit_depth"] == float(row["bit_depth"])
        assert model.initial_hook_load(parameters) == float(row["hook_load"])
    # The chart itself: pick-up above rotating above slack-off at every depth, and the
    # spread grows with the friction factor (each line is drawn from real FMU loads).
    for depth in {row["bit_depth"] for row in rows}:
        at = {(r["operation"], r["mu"]): float(r["hook_load"]) for r in rows if r["bit_depth"] == depth}
        rotating = at[("rotating", "")]
        assert at[("pick_up", "0.3")] > at[("pick_up", "0.15")] > rotating > at[("slack_off", "0.15")] > at[("slack_off", "0.3")]
    assert (tmp_path / "broomstick.png").stat().st_size > 10_000


def test_refused_case_names_the_fmu_reason_and_the_worker_goes_on(cluster, model, scenario):
    good = loads.static_case(model, scenario, 2700.0, "pick_up", {"mu_dynamic": 0.2})
    bad = dict(good, segment_length=-1.0)
    with pytest.raises(FmuError, match=r"segment_length = -1 m: outside the valid range \[0\.1, 100\] m \(case: "):
        cluster.map(loads.evaluate, [bad])
    # fmi2Reset brings the same instance back: the next cases run as if nothing happened.
    again = cluster.map(loads.evaluate, [good, good], chunk=1)
    assert [r["hook_load"] for r in again] == [model.initial_hook_load(good)] * 2


def test_with_a_shoe_the_lines_differ_only_below_it(tmp_path, cluster, model, shoe_scenario):
    # The lines vary the open-hole factor: with the bit at or above the shoe (1500 m) no
    # open hole is drilled and every line gives the same load; below it they fan out.
    rows = broomstick.run(cluster, model, shoe_scenario, [1200.0, 1500.0, 2100.0, 2700.0], [0.2, 0.4], tmp_path)
    for depth in (1200.0, 1500.0, 2100.0, 2700.0):
        low, high = (next(r["hook_load"] for r in rows if r["bit_depth"] == depth and r["operation"] == "pick_up"
                          and r["mu"] == mu) for mu in (0.2, 0.4))  # fmt: skip
        if depth <= 1500.0:
            assert low == pytest.approx(high, rel=1e-12)
        else:
            assert high > low + 5e3
    assert all(json.loads(r["parameters"])["mu_cased"] == 0.2 for r in rows)
