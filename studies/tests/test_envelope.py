"""The trip envelope: the bisection's answer is the largest safe speed to its tolerance
(checked by running the FMU at that speed and one tolerance above), a capacity below the
static pick-up load allows no trip, and a capacity above every peak allows the top speed."""

import csv

import pytest

from dtd.studies import envelope, loads
from dtd.studies.model import Trip

SEARCH = dict(speed_max=1.0, tolerance=0.02, cruise=2.0, settle=1.0)


def search(scenario, capacity):
    return envelope.Search(capacity=capacity, acceleration=scenario.acceleration(), **SEARCH)


@pytest.fixture(scope="module")
def pick_up(model, scenario):
    """Static pick-up hook load at TD [N]: what a trip out starts from."""
    return model.initial_hook_load(loads.static_case(model, scenario, 2700.0, "pick_up", {"mu_dynamic": 0.2}))


def test_trip_out_speed_is_the_largest_below_the_capacity(tmp_path, cluster, model, scenario, pick_up):
    # The string's top answers a hook speed V like a dashpot, Z V with Z = A sqrt(E rho)
    # ≈ 1.4e5 N s/m, until the stress wave returns: 15 kN above pick-up allows about 0.1 m/s.
    capacity = pick_up + 15e3
    s = search(scenario, capacity)
    rows = envelope.run(cluster, model, scenario, [2700.0], s, tmp_path)
    out = next(r for r in rows if r["direction"] == "out")
    assert out["limit"] == "hook load capacity"
    speed = out["max_speed"]
    assert 0.02 < speed < 0.3
    _, _, parameters, _ = next(c for c in envelope.cases(model, scenario, [2700.0], s) if c[1] == "out")
    safe = model.trip(parameters, Trip(speed, s.acceleration, s.cruise, s.settle, "out"))
    unsafe = model.trip(parameters, Trip(speed + s.tolerance, s.acceleration, s.cruise, s.settle, "out"))
    assert safe.peak_hook_load < capacity <= unsafe.peak_hook_load
    assert float(out["peak_hook_load"]) == safe.peak_hook_load
    written = list(csv.DictReader((tmp_path / "trip_envelope.csv").open()))
    assert [(r["direction"], float(r["max_speed"])) for r in written] == [(r["direction"], r["max_speed"]) for r in rows]
    assert (tmp_path / "trip_envelope.png").stat().st_size > 10_000


def test_capacity_below_the_pick_up_load_allows_no_trip_out(tmp_path, cluster, model, scenario, pick_up):
    rows = envelope.run(cluster, model, scenario, [2700.0], search(scenario, pick_up - 1e3), tmp_path)
    out = next(r for r in rows if r["direction"] == "out")
    assert out["max_speed"] == 0.0 and out["limit"] == "hook load capacity" and out["peak_hook_load"] == ""


def test_ample_capacity_allows_the_top_speed_both_ways(tmp_path, cluster, model, scenario, pick_up):
    # Above 2300 m (mu 0.2) no trip in buckles the string helically (see the test below).
    rows = envelope.run(cluster, model, scenario, [1800.0, 2100.0], search(scenario, 2 * pick_up), tmp_path)
    assert [(r["bit_depth"], r["direction"], r["max_speed"], r["runs"]) for r in rows] == [
        (1800.0, "out", 1.0, 1), (1800.0, "in", 1.0, 1), (2100.0, "out", 1.0, 1), (2100.0, "in", 1.0, 1)
    ]  # fmt: skip
    assert all(r["limit"] == "none below the search's top speed" for r in rows)
    # Buckling enters the search exactly when the FMU reports it.
    assert all(r["buckling_checked"] == model.has("helically_buckled") for r in rows)


def test_trip_reaches_its_speed_and_travels_the_trapezoid():
    # Hand calculation: 1 m/s at 0.25 m/s² takes 4 s and 2 m each way; 5 s cruise 5 m.
    trip = Trip(speed=1.0, acceleration=0.25, cruise=5.0, settle=2.0, direction="out")
    assert trip.duration() == 15.0
    u = trip.hook([0.0, 2.0, 4.0, 9.0, 11.0, 13.0, 15.0])
    assert u == pytest.approx([0.0, -0.5, -2.0, -7.0, -8.5, -9.0, -9.0])
    assert Trip(1.0, 0.25, 5.0, 2.0, "in").hook(13.0) == pytest.approx(9.0)


def test_trip_in_speed_is_the_largest_without_helical_buckling(tmp_path, cluster, model, scenario):
    # At 2500 m with mu 0.2 the slack-off string is sinusoidally but not helically buckled
    # at rest; tripping in faster than about 0.1-0.2 m/s pushes the horizontal section
    # beyond the FMU's helical limit (buckling_margin, helically_buckled).
    assert model.has("helically_buckled")
    s = search(scenario, 1e9)
    rows = envelope.run(cluster, model, scenario, [2500.0], s, tmp_path)
    trip_in = next(r for r in rows if r["direction"] == "in")
    assert trip_in["limit"] == "helical buckling" and trip_in["buckling_checked"]
    speed = trip_in["max_speed"]
    assert 0.02 < speed < 0.5
    _, _, parameters, _ = next(c for c in envelope.cases(model, scenario, [2500.0], s) if c[1] == "in")
    safe = model.trip(parameters, Trip(speed, s.acceleration, s.cruise, s.settle, "in"))
    unsafe = model.trip(parameters, Trip(speed + s.tolerance, s.acceleration, s.cruise, s.settle, "in"))
    assert not safe.helically_buckled and unsafe.helically_buckled
