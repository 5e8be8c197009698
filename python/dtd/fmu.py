"""The one fmpy driver of the built FMUs (DynamicTorqueDrag and Drawworks), used by the
scripts, the tests and the studies: the model description read once (variables, their
types, each Enumeration's items by name, the FMU's identity), the FMU unpacked once, and
instances that set and get variables by name (an Enumeration by the item name its own
declared type lists), log through the fmi2CallbackLogger, start a case and run it: the
inputs and their slopes per communication step (fmi2SetRealInputDerivatives), fmi2DoStep,
the outputs read back."""

import hashlib
import shutil
import tempfile
import zipfile
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from . import STRING_FMU


class FmuError(RuntimeError):
    """The FMU refused something (a name, an item, parameters, a step): the message says
    what and, where the FMU logged one, its reason."""


@dataclass(frozen=True)
class Identity:
    """What identifies the model that made a result: the model description's GUID and
    version, and the SHA-256 of the FMU file (which also tells two builds apart)."""

    guid: str
    version: str
    sha256: str


class Description:
    """An FMU's model description: its identity, its variables by name, each Enumeration
    type's items (name -> value) and the start values."""

    def __init__(self, path=STRING_FMU):
        if not zipfile.is_zipfile(path):
            raise FmuError(f"{path}: not an FMU (build it with: cargo run --release -p fmu_build)")
        self.path = Path(path)
        self.md = read_model_description(str(path))
        sha256 = hashlib.sha256(self.path.read_bytes()).hexdigest()
        self.identity = Identity(self.md.guid, self.md.version or "", sha256)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.enums = {t.name: {i.name: int(i.value) for i in t.items} for t in self.md.typeDefinitions}

    def has(self, name):
        """Whether the FMU declares a variable `name`."""
        return name in self.vars

    def variable(self, name):
        """The model variable `name`; FmuError if the FMU has none."""
        if name not in self.vars:
            raise FmuError(f"the FMU has no variable `{name}`")
        return self.vars[name]

    def vr(self, name):
        """The value reference of variable `name`."""
        return self.variable(name).valueReference

    def start(self, name):
        """Start value of Real variable `name`."""
        return float(self.vars[name].start)

    def items(self, name):
        """The items (name -> value) of Enumeration variable `name`, from its declared type."""
        return self.enums[self.variable(name).declaredType.name]

    def enum_value(self, name, value):
        """Enumeration variable `name`'s value for `value`: an item name of its declared
        type, or the integer itself."""
        if not isinstance(value, str):
            return int(value)
        items = self.items(name)
        if value not in items:
            raise FmuError(f"`{name}` = {value!r}: allowed are {', '.join(items)}")
        return items[value]


class Messages:
    """Collects what an FMU logs through the fmi2CallbackLogger (pass as `messages` to
    `Fmu.instantiate`)."""

    def __init__(self):
        self.lines = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, name, status, category, message):
        self.lines.append(message.decode(errors="replace"))

    def clear(self):
        """Forgets what was logged so far."""
        self.lines.clear()

    def text(self):
        """Everything logged so far, one message a line."""
        return "\n".join(self.lines)


class Fmu(Description):
    """An FMU unpacked once (from `path`, or from `fmu_bytes` as a Dask worker receives
    it); `instantiate` makes instances of it. A context manager: `close` removes the
    unpacked files."""

    def __init__(self, path=STRING_FMU, fmu_bytes=None, folder=None):
        self.dir = tempfile.mkdtemp(prefix="dtd-fmu-", dir=folder)
        if fmu_bytes is not None:
            path = Path(self.dir) / "model.fmu"
            path.write_bytes(fmu_bytes)
        super().__init__(path)
        self.unzipped = extract(str(path), str(Path(self.dir) / "unzipped"))

    def instantiate(self, name="dtd", messages=None):
        """A new instance named `name`; what it logs goes into `messages` (a `Messages`),
        or to fmpy's default logger when None."""
        return Instance(self, name, messages)

    def close(self):
        """Removes the unpacked FMU (free its instances first)."""
        shutil.rmtree(self.dir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Instance:
    """One instance of an `Fmu`, in the Instantiated state; variables by name. Every other
    attribute is fmpy's FMU2Slave's (`doStep`, `getFMUstate`, ..., the raw `fmi2...` calls),
    so a test can make any FMI call."""

    def __init__(self, fmu, name, messages=None):
        self.description = fmu
        self.messages = messages
        self.parameters = {}
        self.fmu = FMU2Slave(
            guid=fmu.md.guid,
            unzipDirectory=fmu.unzipped,
            modelIdentifier=fmu.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=None if messages is None else messages.callbacks)

    def __getattr__(self, attribute):
        return getattr(self.fmu, attribute)

    def vr(self, name):
        """The value reference of variable `name`."""
        return self.description.vr(name)

    def set(self, name, value):
        """Sets variable `name` by its type: an Enumeration by item name (or integer), a
        Boolean, a String, an Integer or a Real. fmpy's FMICallException if the FMU refuses."""
        v = self.description.variable(name)
        if v.type == "Enumeration":
            self.fmu.setInteger([v.valueReference], [self.description.enum_value(name, value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        elif v.type == "String":
            self.fmu.setString([v.valueReference], [str(value)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(value)])
        else:
            self.fmu.setReal([v.valueReference], [float(value)])

    def get(self, name):
        """The value of variable `name` by its type (a String decoded)."""
        v = self.description.variable(name)
        if v.type in ("Enumeration", "Integer"):
            return self.fmu.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return self.fmu.getBoolean([v.valueReference])[0]
        if v.type == "String":
            return self.fmu.getString([v.valueReference])[0].decode()
        return self.fmu.getReal([v.valueReference])[0]

    def refusal(self, what, error):
        """FmuError with what the FMU logged (its reason) and the case's parameters."""
        said = "; ".join(self.messages.lines) if self.messages is not None and self.messages.lines else str(error)
        return FmuError(f"{what}: {said} (case: {self.parameters})")

    def start(self, parameters=None, start_time=0.0):
        """fmi2SetupExperiment, `parameters` (name: value) set by name, initialization: the
        instance is ready to step from `start_time`. FmuError with the FMU's reason if it
        refuses."""
        self.parameters = dict(parameters or {})
        if self.messages is not None:
            self.messages.clear()
        try:
            self.fmu.setupExperiment(startTime=start_time)
            for name, value in self.parameters.items():
                self.set(name, value)
            self.fmu.enterInitializationMode()
            self.fmu.exitInitializationMode()
        except FmuError as e:
            raise FmuError(f"{e} (case: {self.parameters})") from None
        except Exception as e:  # fmpy raises FMICallException with the FMI status
            raise self.refusal("the FMU refused the parameters", e) from None

    def run(self, t, inputs, outputs, held=None, step=None):
        """Steps the started instance through the communication points `t`: at each t[k]
        the Real `inputs` (name -> values at t) with their slopes to t[k + 1] as input
        derivatives and the `held` ones (name -> values, held over the step) set, then
        fmi2DoStep to t[k + 1]. `step`: the step size when constant (t[k] = k step), else
        t[k + 1] - t[k]. Returns {name: values at every t} of the Real and Boolean `outputs`."""
        names = list(inputs)
        vrs = [self.vr(n) for n in names]
        values = np.array([np.asarray(inputs[n], dtype=float) for n in names]).reshape(len(names), len(t))
        reals = [n for n in outputs if self.description.variable(n).type == "Real"]
        booleans = [n for n in outputs if n not in reals]
        real_vrs, boolean_vrs = [self.vr(n) for n in reals], [self.vr(n) for n in booleans]
        read_reals = np.empty((len(t), len(reals)))
        read_booleans = np.zeros((len(t), len(booleans)), dtype=bool)

        def read(k):
            if reals:
                read_reals[k] = self.fmu.getReal(real_vrs)
            if booleans:
                read_booleans[k] = self.fmu.getBoolean(boolean_vrs)

        read(0)
        for k in range(len(t) - 1):
            h = step if step is not None else t[k + 1] - t[k]
            if names:
                self.fmu.setReal(vrs, list(values[:, k]))
            for name, series in (held or {}).items():
                self.set(name, series[k])
            if names:
                self.fmu.setRealInputDerivatives(vrs, [1] * len(names), list((values[:, k + 1] - values[:, k]) / h))
            try:
                self.fmu.doStep(t[k], h)
            except Exception as e:
                raise self.refusal(f"fmi2DoStep at t = {t[k]:.2f} s failed", e) from None
            read(k + 1)
        result = {n: read_reals[:, i] for i, n in enumerate(reals)}
        result.update({n: read_booleans[:, i] for i, n in enumerate(booleans)})
        return {n: result[n] for n in outputs}

    def free(self):
        """fmi2Terminate (if it can) and fmi2FreeInstance."""
        try:
            self.fmu.terminate()
        except FMICallException:  # not initialized, or in the error state: freeing is what is left
            pass
        self.fmu.freeInstance()
