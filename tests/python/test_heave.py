"""Drilling from a heaving floater in OSP libcosim (target/fmu/Heave.ssp: the Heave signal
FMU driving the Drawworks' heave inputs, the string on bottom, the autodriller) against the
native coupled rig (`dtd rig` on scenarios/rig/heave_drilling_<mode>.toml): within 0.5 %
(the heave path at every sample, the string's loads over each wave period); the
uncompensated scenario runs whole, the block resting on the string in the troughs."""

import csv
import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu
from lxml import etree

from dtd import DTD, FMU_DIR, heave

HEAVE_FMU = FMU_DIR / "Heave.fmu"


def test_heave_fmu_validates():
    assert validate_fmu(str(HEAVE_FMU)) == []


def test_heave_ssp_follows_the_ssp_1_0_schema(tmp_path):
    schema = Path(fmpy.__file__).parent / "ssp" / "schema"
    with zipfile.ZipFile(heave.HEAVE_SSP) as z:
        names = z.namelist()
        z.extractall(tmp_path)
    assert {"SystemStructure.ssd", "resources/Heave.fmu", "resources/Drawworks.fmu", "resources/DynamicTorqueDrag.fmu"} <= set(names)
    checks = [("SystemStructure.ssd", "SystemStructureDescription.xsd")]
    checks += [(n, "SystemStructureParameterValues.xsd") for n in names if n.endswith(".ssv")]
    for name, xsd in checks:
        validator = etree.XMLSchema(file=str(schema / xsd))
        assert validator.validate(etree.parse(str(tmp_path / name))), (name, validator.error_log)


@pytest.fixture(scope="module")
def native():
    """`dtd rig` on each mode's scenario, run once for the module."""
    return {mode: heave.run_native(mode) for mode in heave.MODES}


def test_the_uncompensated_scenario_runs_whole_with_the_block_resting_on_the_string(native):
    """The floor going down pushes the string's top into compression: the travelling
    equipment (35 t) rests on the string, the lines slack (the weight indicator at 0), so
    the hook load there is minus the block's weight, give or take its acceleration (at most
    a tenth of g here, on the stiff string), and the run goes on to its end."""
    run = native["none"]
    assert run["time"][-1] == pytest.approx(220.0)
    weight = 35e3 * 9.81
    slack = run["measured_hook_load"] == 0.0
    assert slack.sum() > 20, "the lines go slack in the troughs"
    assert np.median(run["hook_load"][slack]) == pytest.approx(-weight, rel=0.03)
    assert -1.15 * weight < run["hook_load"].min() < -0.95 * weight


@pytest.mark.parametrize("mode", heave.MODES)
def test_libcosim_from_heave_ssp_is_within_half_a_percent_of_dtd_rig(mode, native):
    """Heave.ssp in libcosim at 5 ms against `dtd rig`, the drawworks set from the mode's
    scenario (`heave.mode_parameters`): the heave, the compensator's stroke and residual
    within 0.5 % of the 2 m heave at every native output time; the hook load, downhole WOB
    and residual over each wave period (their mean, and their standard deviation about it)
    within 0.5 % of their largest (the residual's: of the heave). Single
    samples of the hook load and the WOB are not compared: the string's friction makes
    them sensitive to anything (`test_a_nanometre_moves_single_samples_as_much`)."""
    run = heave.run_libcosim(mode, 0.005)
    error = heave.compare(run, native[mode])
    print(mode, error)
    assert error["samples"] > 4000, error
    for name in ("rig_heave", "hook_heave_residual", "compensator_stroke"):
        assert error[name] < 0.005, (name, error)
    for name in ("hook_load", "wob_downhole", "hook_heave_residual"):
        assert error[f"{name}@period"] < 0.005 and error[f"{name}@swing"] < 0.005, (name, error)


def test_a_nanometre_moves_single_samples_as_much(native, tmp_path):
    """Why single samples of hook load and WOB are not compared: `dtd rig` itself, with the
    hole bottom 1 nm deeper, differs from its own run by kilonewtons at single samples once
    the heave is in (friction turning over along the string, at steps of its own), as much
    as libcosim does, while the wave-period means and swings stay within 0.5 %."""
    text = heave.SCENARIOS["passive"].read_text()
    assert "\nbottom_offset = 0.05\n" in text
    scenario = tmp_path / "heave_drilling_passive_1nm.toml"
    scenario.write_text(text.replace("\nbottom_offset = 0.05\n", "\nbottom_offset = 0.050000001\n"))
    out = tmp_path / "out"
    subprocess.run([str(DTD), "rig", str(scenario), "--out", str(out)], check=True, capture_output=True)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    moved = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    error = heave.compare(moved, native["passive"])
    print(error)
    assert error["wob_downhole"] > 0.02 and error["hook_load"] > 0.01, error
    for name in ("hook_load", "wob_downhole", "hook_heave_residual"):
        assert error[f"{name}@period"] < 0.005 and error[f"{name}@swing"] < 0.005, (name, error)
