"""Field data (issue 22): WITSML time logs read in SI units, bad logs refused naming the
file, curve and row; strokes taken from the shared Volve F-4 day; and the whole chain
(survey, strokes, calibration on the upper half, prediction of the lower) on it."""

import json
import subprocess
import sys

import numpy as np
import pytest

from dtd import ROOT, field_data
from dtd import scenario as scenario_file
from dtd.studies import calibrate, cli, measured, strokes
from dtd.fmu import FmuError
from dtd.studies.loads import StudyError
from dtd.witsml import Log, WitsmlError, trajectory_depth


def volve():
    """The shared Volve data (`dtd.field_data`)."""
    found = field_data()
    if not found.is_dir():
        pytest.fail(f"the Volve field data: no folder {found} (data/volve in the checkout, or set DTD_FIELD_DATA)")
    return found


def logs():
    return sorted((volve() / "F-4").glob("*Time_2016-10-04.xml")) + [volve() / "F-4" / "GenTime2_2016-10-04.xml"]


LOG = """<?xml version="1.0"?>
<logs xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1"><log uid="l">
<name>test</name><indexType>date time</indexType><indexCurve>Time</indexCurve><nullValue>-999.25</nullValue>
<logData><mnemonicList>Time,HKLD,BLOCKCOMP</mnemonicList><unitList>unitless,{hkld_unit},ft</unitList>
<data>2016-10-04T12:00:00.000Z,{first},10</data>
<data>{second_time},500,20</data>
</logData></log></logs>
"""


def write_log(tmp_path, hkld_unit="klbf", first="100", second_time="2016-10-04T12:00:05.000Z"):
    path = tmp_path / "log.xml"
    path.write_text(LOG.format(hkld_unit=hkld_unit, first=first, second_time=second_time))
    return path


def test_a_log_reads_its_curves_in_si_units(tmp_path):
    log = Log(write_log(tmp_path))
    np.testing.assert_allclose(log.index - log.index[0], [0.0, 5.0])
    np.testing.assert_allclose(log.curve("HKLD", "force"), [444822.16152605, 2224110.8076302])
    np.testing.assert_allclose(log.curve("BLOCKCOMP", "length"), [3.048, 6.096])
    # The shared logs: hook load in N, rotary speed in cycles per second -> rad/s.
    gwd = Log(volve() / "F-4" / "GwdTime_2016-10-04.xml")
    assert len(gwd.index) == 3054 and gwd.units["SURF_RPM"] == "c/s"
    assert 5e5 < np.median(gwd.curve("HKLD", "force")) < 2e6


@pytest.mark.parametrize(
    "change, curve, row, words",
    [
        ({"hkld_unit": "furlong"}, "HKLD", None, "unknown unit `furlong`"),
        ({"hkld_unit": "m"}, "HKLD", None, "unit `m` is a length, expected a force"),
        ({"first": "-999.25"}, "HKLD", 1, "null value (-999.25)"),
        ({"first": ""}, "HKLD", 1, "null value (empty)"),
        ({"first": "12x"}, "HKLD", 1, "'12x' is not a number"),
    ],
)
def test_bad_curves_are_refused_naming_file_curve_and_row(tmp_path, change, curve, row, words):
    log = Log(write_log(tmp_path, **change))
    with pytest.raises(WitsmlError) as e:
        log.curve("HKLD", "force")
    message = str(e.value)
    assert str(tmp_path / "log.xml") in message and f"curve `{curve}`" in message and words in message
    assert (f"data row {row}" in message) == (row is not None)


def test_missing_curves_rows_and_time_going_back_are_refused(tmp_path):
    with pytest.raises(WitsmlError, match=r"curve `BITDEP`: missing curve \(the log has: Time, HKLD, BLOCKCOMP\)"):
        Log(write_log(tmp_path)).curve("BITDEP", "length")
    with pytest.raises(WitsmlError, match=r"log.xml, curve `Time`, data row 2: the index does not increase"):
        Log(write_log(tmp_path, second_time="2016-10-04T11:59:00.000Z"))
    path = tmp_path / "short.xml"
    path.write_text(LOG.format(hkld_unit="N", first="1", second_time="x").replace(",500,20", ",500"))
    with pytest.raises(WitsmlError, match=r"short.xml, data row 2: 2 values, the mnemonicList has 3"):
        Log(path)
    depth_log = tmp_path / "depth.xml"
    depth_log.write_text(LOG.format(hkld_unit="N", first="1", second_time="110").replace("date time", "measured depth")
                         .replace("2016-10-04T12:00:00.000Z", "100").replace("<unitList>unitless,", "<unitList>m,"))
    assert not Log(depth_log).time_indexed
    with pytest.raises(WitsmlError, match=r"depth.xml, curve `Time`: a depth-indexed log; strokes need time logs"):
        strokes.curves([depth_log])
    path.write_text("<logs><log>")
    with pytest.raises(WitsmlError, match="cannot read the file as XML"):
        Log(path)


def test_strokes_of_the_f4_day(tmp_path):
    found, slips, curves = strokes.run(logs(), tmp_path)
    pick_ups = [s for s in found if s.operation == "pick_up"]
    # The day pulls 7 in tubing in singles from 2580 m: one pick-up per single once the
    # depth tracking starts (17:00 UTC); the block goes down empty (no slack-off with the
    # string on the hook), and the top drive does not turn.
    assert len(pick_ups) >= 35 and len(found) == len(pick_ups)
    depths = [s.bit_depth for s in pick_ups]
    assert 2050 < min(depths) and max(depths) < 2580
    # Travelling equipment 60-70 t; the net load is the buoyed string's weight and drag.
    assert 600e3 < np.median(slips[1]) < 700e3
    assert all(0.05 <= s.trip_speed < 1.0 and s.hook_load_samples >= 1 for s in found)
    assert all(700e3 < s.hook_load < 1100e3 for s in pick_ups)
    points = measured.read(tmp_path / "measured.csv", 3510.0)
    assert len(points) == len(found)
    # After most pick-ups the string hangs on the hook at rest, lighter than when pulled.
    rests = strokes.hangs(curves, found)
    assert len(rests) >= 25
    assert np.median([h.hook_load for h in rests]) < np.median([s.hook_load for s in pick_ups]) - 30e3
    assert len((tmp_path / "hangs.csv").read_text().splitlines()) == len(rests) + 1
    assert (tmp_path / "strokes.png").stat().st_size > 20_000


def test_strokes_command_writes_the_measured_file(tmp_path):
    out = subprocess.run([sys.executable, "-m", "dtd.studies", "strokes", *map(str, logs()), "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "pick_up: " in out.stdout and "tare (in slips" in out.stdout
    bad = subprocess.run([sys.executable, "-m", "dtd.studies", "strokes", str(logs()[0]), "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "curve `BLOCKCOMP`: missing curve in every log" in bad.stderr, bad.stderr


def test_the_f4_survey_depth_is_read_from_witsml():
    assert trajectory_depth(volve() / "F-4" / "trajectory.xml") == 3510.0


def test_the_chain_fits_the_upper_half_and_predicts_the_lower(tmp_path, cluster, model):
    # The F-4 day end to end: strokes, one friction factor on the upper half of the
    # pick-ups, its prediction of the lower half; then a factor with a weight factor.
    found, _, _ = strokes.run(logs(), tmp_path)
    case = scenario_file.load(ROOT / "scenarios" / "field" / "volve_f4.toml", model.has)
    points = measured.read(tmp_path / "measured.csv", case.well_depth(0.0))
    depths = sorted(p.bit_depth for p in points)
    middle = 0.5 * (depths[len(depths) // 2 - 1] + depths[len(depths) // 2])
    upper, lower = calibrate.Span(0.0, middle), calibrate.Span(middle, 3510.0)
    one = calibrate.run(cluster, model, case, points, tmp_path / "one", train=upper, predict=lower)
    assert one["converged"]
    # Every stroke is above the casing shoe (2630 m): the cased-hole factor is determined,
    # the open-hole one is not.
    mu, se = one["parameters"]["mu_cased"], one["standard_errors"]["mu_cased"]
    assert 0.05 < mu < 0.6 and 0 < se < 0.05
    assert one["standard_errors"]["mu_open"] is None
    prediction = one["prediction_errors"]["pick_up"]
    assert prediction["points"] == len(points) - one["points"]
    # A soft-string line through the upper pick-ups predicts the lower within 5 %.
    assert prediction["relative_rms_percent"] < 5.0
    # Pick-ups alone: a factor per direction leaves slack-off undetermined.
    params = calibrate.parameters(model, case, per_direction=True)
    both = calibrate.run(cluster, model, case, points, tmp_path / "both", params, train=upper, predict=lower)
    assert both["standard_errors"]["mu_cased_slack_off"] is None
    assert both["standard_errors"]["mu_cased_pick_up"] == pytest.approx(se, rel=1e-3)
    written = json.loads((tmp_path / "both" / "calibration.json").read_text())
    assert set(written["fmu_parameters_by_direction"]) == {"pick_up", "slack_off"}


def test_time_ranges_select_the_strokes_taken_then(tmp_path):
    strokes.run(logs(), tmp_path)
    points = measured.read(tmp_path / "measured.csv", 3510.0)
    # The trip pulls out of the hole: the first two hours of strokes are the deepest.
    early = cli.span("2016-10-04T17:00/2016-10-04T19:00")
    chosen = calibrate.in_range(points, early)
    assert 0 < len(chosen) < len(points) and min(p.bit_depth for p in chosen) > 2400
    assert str(early) == "2016-10-04T17:00:00Z to 2016-10-04T19:00:00Z"
    assert calibrate.in_range(points, cli.span("2400:2600")) == [p for p in points if p.bit_depth >= 2400]
    # A measured file without times cannot be cut by time.
    (tmp_path / "depths.csv").write_text("bit_depth,operation,hook_load\n2500,pick_up,9e5\n")
    with pytest.raises(StudyError, match="line 2: a time range needs the measured file's `time` column"):
        calibrate.in_range(measured.read(tmp_path / "depths.csv", 3510.0), early)
    with pytest.raises(Exception, match="expected A:B in m MD"):
        cli.span("2016-10-04")


def test_the_fmu_takes_a_witsml_survey_and_refuses_a_bad_one(tmp_path, model):
    good = (volve() / "F-4" / "trajectory.xml").read_text()
    parameters = {"survey_file": str(volve() / "F-4" / "trajectory.xml"), "bit_depth": 2500.0,
                  "friction_model": "static", "initial_friction": "none"}
    # The FMU's default string (the paper's 5 in pipe, in mud) hung to 2500 m in F-4: the
    # survey replaces the paper's horizontal well, in which 2500 m of string weigh less.
    in_f4 = model.initial_hook_load(parameters)
    in_paper_well = model.initial_hook_load({k: v for k, v in parameters.items() if k != "survey_file"})
    assert 4e5 < in_f4 < 8e5 and in_f4 > in_paper_well + 1e5
    # The tie-in's inclination in an unknown unit: refused through the FMI with
    # the file, the station and the field in the log.
    bad = tmp_path / "trajectory.xml"
    bad.write_text(good.replace('<incl uom="rad">0</incl>', '<incl uom="furlong">0</incl>', 1))
    with pytest.raises(FmuError, match=r"trajectory.xml:1: station 1 \(uid `5VIRG33_TIE_POINT`\), `incl`: unknown unit `furlong`"):
        model.initial_hook_load({**parameters, "survey_file": str(bad)})


def synthetic_curves(flow_during_pick_up=0.0):
    """Ten minutes of a made-up rig: a pick-up (block 2 -> 14 m at 0.2 m/s, the bit
    following), a slack-off back, the block up and down empty with the string in the
    slips, then rotating at 60 rpm with the block still; hook loads 650 kN of travelling
    equipment plus 900 (pick-up), 750 (slack-off), 820 (rotating) kN."""
    def series(knots, values, step):
        t = np.arange(0.0, 600.0 + step / 2, step)
        return strokes.Series(t, np.interp(t, knots, values), "synthetic", 0)

    block = series([0, 20, 80, 100, 160, 180, 240, 260, 320], [2, 2, 14, 14, 2, 2, 14, 14, 2], 5.0)
    bit = series([0, 20, 80, 100, 160], [2000, 2000, 1988, 1988, 2000], 5.0)
    t = np.arange(0.0, 601.0, 15.0)
    load = np.select([(t > 25) & (t < 80), (t > 105) & (t < 160), (t > 180) & (t < 340), (t >= 360) & (t <= 440)],
                     [1550e3, 1400e3, 650e3, 1470e3], 1480e3)
    rpm = np.where((t >= 350) & (t <= 450), 2 * np.pi, 0.0)
    flow = np.where((t > 20) & (t < 80), flow_during_pick_up, 0.0)
    return {
        "hook_load": strokes.Series(t, load, "synthetic", 0),
        "block": block,
        "bit_depth": bit,
        "hole_depth": strokes.Series(t, np.full_like(t, 3000.0), "synthetic", 0),
        "flow_in": strokes.Series(t, flow, "synthetic", 0),
        "rotary_speed": strokes.Series(t, rpm, "synthetic", 0),
    }


def test_the_rules_find_pick_up_slack_off_and_rotating_and_the_tare():
    found, (_, tare) = strokes.extract(synthetic_curves())
    assert [s.operation for s in found] == ["pick_up", "slack_off", "rotating"]
    assert np.median(tare) == 650e3
    for stroke, net in zip(found, [900e3, 750e3, 820e3]):
        assert stroke.hook_load == pytest.approx(net) and stroke.tare == 650e3
    assert found[0].trip_speed == pytest.approx(0.2) and found[1].trip_speed == pytest.approx(0.2)
    assert found[0].bit_depth < 2000 and found[2].bit_depth == 2000
    # Pumps on during the pick-up: no pick-up any more (the pump-open force and the
    # circulation are not the static model's).
    found, _ = strokes.extract(synthetic_curves(flow_during_pick_up=0.02))
    assert [s.operation for s in found] == ["slack_off", "rotating"]
