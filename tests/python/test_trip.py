"""A trip stand by stand through Rig.ssp in OSP libcosim, the driller's sequence driven by
the master script (`dtd.trip_master`, the contract of docs/rig.md §11), against `dtd rig` on
the same scenario: per stand the peak and mean hook load of the pull within 0.5 % and the
bit depth after the connection within 5 cm (dtd rig's driller stops on the tool joint a
stand below the top and on the string's own top, which the FMU does not show: the master
stops on `top_displacement`, 1.5-2.7 cm off, docs/rig.md §11). Three stands of
trip_out_stands.toml and two of
trip_in_stands.toml (about a minute of CPU; the full ten take about two minutes each, their
numbers are in docs/rig.md §11), at 2 ms: at 5 ms the peaks of the trip out are up to
0.63 % off."""

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from dtd import STRING_FMU, trip_master

STEP = 0.002


@pytest.mark.parametrize("direction, stands", [("out", 3), ("in", 2)])
def test_libcosim_trip_equals_dtd_rig_per_stand(tmp_path, direction, stands):
    scenario = trip_master.short_scenario(trip_master.SCENARIOS[direction], stands, tmp_path)
    native, _ = trip_master.run_native(scenario)
    sheet, events, _ = trip_master.run_libcosim(scenario, h=STEP)
    assert len(sheet) == len(native) == stands
    for row in trip_master.compare(sheet, native):
        print(row)
        for name in ["peak_hook_load", "mean_hook_load"]:
            assert abs(row[f"{name}_rel"]) <= 0.005, (row["stand"], name, row)
        assert abs(row["bit_depth_libcosim"] - row["bit_depth_native"]) <= 0.05, row
        # The same sequence: lift-off within 0.2 s of dtd rig's (1 cm at the creep speed).
        assert abs(row["lift_off_time_libcosim"] - row["lift_off_time_native"]) <= 0.2, row
    # A stand changed only at a point where in_slips had been true since an earlier one.
    for before, after in zip(events, events[1:]):
        if after[5] != before[5]:
            assert before[3] == 1 and after[3] == 1, (before, after)
    # Pulling a stand out raises the bit by about a stand; running one in lowers it.
    sign = -1 if direction == "out" else 1
    depths = [s.bit_depth for s in sheet]
    for a, b in zip(depths, depths[1:]):
        assert 27.0 < sign * (b - a) < 29.0, depths


@pytest.mark.parametrize("same_point", [True, False])
def test_libcosim_sets_integers_before_booleans(same_point):
    """Why the master changes stands_removed only at a later point than in_slips (docs/rig.md
    §11): set together at one communication point, libcosim sets the Integer first, while
    in_slips is still false, and the FMU refuses it (the step fails)."""
    execution = CosimExecution.from_step_size(step_size=int(0.01 * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(STRING_FMU), instance_name="string"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    manipulator, observer = CosimManipulator.create_override(), CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator) and execution.add_observer(observer)
    assert execution.step()
    manipulator.slave_boolean_values(index, [refs["in_slips"]], [True])
    if same_point:
        manipulator.slave_integer_values(index, [refs["stands_removed"]], [1])
        assert not execution.step(), "libcosim set in_slips before stands_removed"
        return
    assert execution.step()
    held = observer.last_real_values(index, [refs["slips_load"]])[0]
    manipulator.slave_integer_values(index, [refs["stands_removed"]], [1])
    assert execution.step()
    lighter = observer.last_real_values(index, [refs["slips_load"]])[0]
    assert 0.9 * held < lighter < held, (held, lighter)
