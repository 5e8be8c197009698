"""The built DynamicTorqueDrag FMU as the fmpy tests drive it: a slave instantiated from the
unpacked FMU, its initialization, value references by name, and the log it writes."""

from ctypes import byref
from pathlib import Path

from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

FMU = Path(__file__).resolve().parents[2] / "target" / "fmu" / "DynamicTorqueDrag.fmu"


def vr(md, name):
    """The value reference of the variable `name`."""
    return next(v.valueReference for v in md.modelVariables if v.name == name)


class Messages:
    """Collects what the FMU logs through the fmi2CallbackLogger."""

    def __init__(self):
        self.lines = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, name, status, category, message):
        self.lines.append(message.decode())

    def text(self):
        """Everything logged so far, one message a line."""
        return "\n".join(self.lines)


def slave(unzipped, md, name="dtd", messages=None):
    """An instantiated FMU (its log into `messages`, when given)."""
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate(callbacks=None if messages is None else messages.callbacks)
    return fmu


def start(fmu, md, parameters=None):
    """Sets the Real `parameters` (name: value) and runs the initialization."""
    fmu.setupExperiment(startTime=0.0)
    for name, value in (parameters or {}).items():
        fmu.setReal([vr(md, name)], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
