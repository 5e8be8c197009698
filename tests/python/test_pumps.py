"""The FMU's `pump_rate` input (issue 15) through fmpy: switching the pumps during a trip
gives what `dtd run` gives for the scenario's pump profile, the pressures are outputs, and
a state rolled back across a pump change restores the pumps-off results."""

import numpy as np
from fmpy.fmi1 import FMICallException
import pytest

from dtd import native, pumps
from dtd.fmu import Messages
from dtd.paper_cases import Cases


@pytest.fixture(scope="module")
def fmu():
    """The built FMU, unpacked once for the module."""
    f = Cases()
    yield f
    f.close()


def test_pump_profile_through_the_fmu_input_matches_dtd_run(tmp_path, fmu):
    reference = native.run(pumps.SCENARIO, tmp_path / "out")
    parameters, hook, pump, duration, _ = pumps.load()
    result = fmu.run(parameters, hook, lambda t: 0 * t, duration, pump=pump)
    np.testing.assert_allclose(reference["time"], result.time, atol=1e-9)
    np.testing.assert_allclose(result["hook_load"], reference["hook_load"], rtol=1e-3)
    np.testing.assert_allclose(result["standpipe_pressure"], reference["standpipe_pressure"], rtol=1e-9, atol=1e-3)
    np.testing.assert_allclose(result["bottom_hole_pressure"], reference["bottom_hole_pressure"], rtol=1e-9)
    # Pumps on: the standpipe pressure is there; off, it is 0.
    spp = result["standpipe_pressure"]
    assert spp[0] == 0.0 and spp[-1] > 50e5


def test_rollback_across_a_pump_change(fmu):
    # Own callbacks: fmpy's logger proxy is process-global and may still point at the
    # callbacks of an earlier test's (freed) logger.
    messages = Messages()
    f = fmu.started({"friction_model": "static"}, messages=messages)
    outs = [fmu.vr(n) for n in ("hook_load", "standpipe_pressure", "bottom_hole_pressure", "pump_rate")]
    f.doStep(0.0, 0.01)
    before = f.getReal(outs)
    state = f.getFMUstate()
    f.setReal([fmu.vr("pump_rate")], [0.025])
    f.setRealInputDerivatives([fmu.vr("pump_rate")], [1], [0.0])
    f.doStep(0.01, 0.01)
    on = f.getReal(outs)
    assert on[1] > 30e5 and on[0] > before[0] + 15e3
    f.setFMUstate(state)
    assert f.getReal(outs) == before
    with pytest.raises(FMICallException):
        f.setReal([fmu.vr("pump_rate")], [-1.0])
    assert "pump_rate = -1" in messages.text()
    f.freeFMUstate(state)
    f.terminate()
    f.freeInstance()


def test_a_standpipe_pressure_beyond_any_rig_rating_runs_with_a_warning(fmu):
    # 0.03 m3/s through 1e-4 m2 of nozzles: the bit alone drops rho q^2 / (2 Cd^2 A^2) =
    # 1100 * 0.03^2 / (2 * 0.95^2 * 1e-8) = 54.8 MPa (Bourgoyne et al., ch. 4), beyond the
    # 7500 psi (51.7 MPa) rating of the largest rig mud systems.
    bit_drop = 1100 * 0.03**2 / (2 * 0.95**2 * 1e-4**2)
    messages = Messages()
    f = fmu.started({"friction_model": "static", "bit_nozzle_area": 1e-4, "pump_rate": 0.03}, messages=messages)
    warned = [m for m in messages.lines if "standpipe_pressure = " in m]
    assert len(warned) == 1 and "above the 5.171e7 Pa (7500 psi) rating" in warned[0], messages.lines
    spp = f.getReal([fmu.vr("standpipe_pressure")])[0]
    assert spp > bit_drop > 51.7e6
    shown = float(warned[0].split("standpipe_pressure = ")[1].split(" Pa")[0])
    assert abs(shown - spp) <= 1e-3 * spp, (shown, spp)
    # While it stays above: no new line, fmi2OK; pumps off and on again: one new warning
    # (fmi2DoStep's status itself: fmpy's doStep drops it).
    def step(t):
        return f.fmi2DoStep(f.component, t, 0.01, 1)

    assert step(0.0) == 0
    f.setReal([fmu.vr("pump_rate")], [0.0])
    assert step(0.01) == 0
    f.setReal([fmu.vr("pump_rate")], [0.03])
    assert step(0.02) == 1  # fmi2Warning
    assert len([m for m in messages.lines if "standpipe_pressure = " in m]) == 2
    f.terminate()
    f.freeInstance()
    # A rig's pressure (10x the nozzle area: 0.55 MPa at the bit) runs without a warning.
    quiet = Messages()
    f = fmu.started({"friction_model": "static", "bit_nozzle_area": 1e-3, "pump_rate": 0.03}, messages=quiet)
    assert f.fmi2DoStep(f.component, 0.0, 0.01, 1) == 0
    assert 0 < f.getReal([fmu.vr("standpipe_pressure")])[0] < 51.7e6
    assert not [m for m in quiet.lines if "standpipe" in m], quiet.lines
    f.freeInstance()
