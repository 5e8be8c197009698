"""The paper's qualitative claims (SPEC section 4), each run through the built FMU with
fmpy and asserted. Where the model departs from the paper, the test asserts what the model
does and docs/validation.md gives the evidence."""

from functools import lru_cache

import numpy as np
import pytest

from dtd.paper_cases import HOOK_STOPS, RAMP, STOP, TRIP, Cases, drilling, oscillation, stable, trip

# The friction factor the paper's WOB 100 -> 50 kN difference implies (docs/validation.md).
PAPER_MU = 0.2


@pytest.fixture(scope="module")
def run():
    """Runs a trip or drilling case through the FMU, once per set of arguments."""
    fmu = Cases()

    @lru_cache(maxsize=None)
    def cached(kind, *args):
        case = trip(*args) if kind == "trip" else drilling(*args, mu_dynamic=PAPER_MU)
        return fmu.run(*case, STOP)

    yield cached
    fmu.close()


def while_moving(r):
    """Mask of the samples of `r` while the hook cruises (between its ramps)."""
    return (r.time > TRIP["start"] + RAMP) & (r.time < HOOK_STOPS - RAMP)


def test_elastic_peak_exceeds_rigid_when_tripping_out(run):
    rigid = run("trip", "rigid", "trapezoidal", "out", False)["hook_load"].max()
    elastic = run("trip", "elastic_constant", "trapezoidal", "out", False)["hook_load"].max()
    assert elastic > rigid + 10e3, (elastic, rigid)


def test_elastic_minimum_below_rigid_when_tripping_in(run):
    rigid = run("trip", "rigid", "trapezoidal", "in", False)["hook_load"].min()
    elastic = run("trip", "elastic_constant", "trapezoidal", "in", False)["hook_load"].min()
    assert elastic < rigid - 10e3, (elastic, rigid)


@pytest.mark.parametrize("direction", ["out", "in"])
def test_oscillation_persists_with_constant_friction_and_dies_with_karnopp(run, direction):
    constant = oscillation(run("trip", "elastic_constant", "trapezoidal", direction, False), "bit_velocity")
    karnopp = oscillation(run("trip", "elastic_karnopp", "trapezoidal", direction, False), "bit_velocity")
    assert constant > 0.01, "constant friction: the bit keeps moving after the hook stops"
    assert karnopp < 1e-3 * constant, "Karnopp: the bit comes to rest"


def test_final_hook_load_below_initial_after_trip_out(run):
    r = run("trip", "elastic_karnopp", "trapezoidal", "out", False)
    assert stable(r, 5.0) < r["hook_load"][0] - 5e3


def test_final_hook_load_above_initial_after_trip_in(run):
    r = run("trip", "elastic_karnopp", "trapezoidal", "in", False)
    assert stable(r, 5.0) > r["hook_load"][0] + 5e3


@pytest.mark.parametrize("direction", ["out", "in"])
def test_end_state_sticks_in_contact_and_leaves_the_vertical_section_free(run, direction):
    # The paper: some nodes stick, others slide. The model: every node in wall contact
    # (below the kick-off at 1000 m) sticks; the contact-free vertical nodes, which keep
    # ringing (no mud damping), are neither: F. See docs/validation.md.
    states = run("trip", "elastic_karnopp", "trapezoidal", direction, False).friction_states
    kick_off = len(states) * 1000 // 2700
    assert set(states[kick_off + 1:]) == {"S"}
    assert set(states[:kick_off]) == {"F"}, "nodes above 999 m: both segments vertical"


def test_fluid_lowers_hook_load_but_not_the_displacement_oscillation(run):
    dry = run("trip", "elastic_karnopp", "trapezoidal", "out", False)
    wet = run("trip", "elastic_karnopp", "trapezoidal", "out", True)
    assert wet["hook_load"][0] < dry["hook_load"][0] - 30e3
    assert wet["hook_load"].max() < dry["hook_load"].max() - 30e3
    a, b = (np.std(r["string_stretch"][while_moving(r)]) for r in (dry, wet))
    assert abs(b - a) < 0.1 * a, (a, b)


@pytest.mark.parametrize("direction", ["out", "in"])
def test_parabolic_mode_is_gentler_than_trapezoidal(run, direction):
    trap = run("trip", "elastic_karnopp", "trapezoidal", direction, False)
    para = run("trip", "elastic_karnopp", "parabolic", direction, False)
    if direction == "out":
        assert para["hook_load"].max() < trap["hook_load"].max() - 5e3
    else:
        assert para["hook_load"].min() > trap["hook_load"].min() + 5e3
    assert np.std(para["hook_load"][while_moving(para)]) < np.std(trap["hook_load"][while_moving(trap)])


def test_vibrating_wob_raises_the_stable_hook_load(run):
    constant = stable(run("drill", 100e3))
    small = stable(run("drill", 100e3, 25e3, 1.0))
    large = stable(run("drill", 100e3, 50e3, 1.0))
    assert small > constant + 15e3 and large > small + 30e3, (constant, small, large)


def test_stable_hook_load_nearly_independent_of_wob_frequency(run):
    one = stable(run("drill", 100e3, 50e3, 1.0))
    two = stable(run("drill", 100e3, 50e3, 2.0))
    assert abs(two - one) < 0.05 * one, (one, two)


def test_hook_load_oscillates_about_10_kn_under_vibrating_wob(run):
    r = run("drill", 100e3, 50e3, 1.0)
    amplitude = 0.5 * np.ptp(r["hook_load"][r.time > STOP - 20.0])
    assert 5e3 < amplitude < 20e3, amplitude
