"""The FMU in OSP libcosim (libcosimpy), as a system simulator runs it: libcosim reads every
variable in initialization mode and steps from worker threads. Its hook load must equal
fmpy's for the same inputs."""

import math

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from dtd import STRING_FMU as FMU

STEP = 0.01
STEPS = 600


def hook(t):
    """Trip out at 0.5 m/s after a 1 s wait."""
    return -0.5 * max(0.0, t - 1.0)


def test_libcosim_hook_load_equals_fmpy(unpacked):
    execution = CosimExecution.from_step_size(step_size=int(STEP * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=str(FMU), instance_name="dtd"))
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator)
    assert execution.add_observer(observer)
    hook_vr, load_vr = unpacked.vr("hook_displacement"), unpacked.vr("hook_load")
    cosim = []
    for k in range(STEPS):
        manipulator.slave_real_values(index, [hook_vr], [hook(k * STEP)])
        assert execution.step(), f"libcosim step {k} failed"
        cosim.append(observer.last_real_values(index, [load_vr])[0])

    fmu = unpacked.instantiate()
    fmu.start()
    reference = []
    for k in range(STEPS):
        fmu.setReal([hook_vr], [hook(k * STEP)])
        fmu.doStep(k * STEP, STEP)
        reference.append(fmu.getReal([load_vr])[0])
    fmu.freeInstance()

    assert all(math.isfinite(x) for x in cosim)
    assert cosim[-1] > cosim[0] + 10e3, "the trip out raised the hook load"
    for a, b in zip(cosim, reference):
        assert abs(a - b) <= 1e-3 * abs(b), (a, b)
