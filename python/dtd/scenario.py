"""A `dtd run` scenario file (TOML, see README) read as FMU parameters: each field of
`[model.*]` becomes the FMU parameter of the same name (the model description says which
exist); a field `X_deg` in degrees becomes `X` in radians; a one-section
`[[model.string.sections]]` field `F` is the FMU's `pipe_F` where it has one; file names
resolve against the scenario's folder. A field named before the scenario fields took their
FMU names (`[model.friction] model`, `initial`, `[model.fluid] enabled`) still reads, as
`dtd run` reads it, with a warning naming the FMU parameter, `T_F` or `F_T` of its table
`T`. A field the FMU has no parameter for is refused by name."""

import math
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from . import witsml

FILES = {"survey_file", "string_file"}


class ScenarioError(ValueError):
    """A scenario the studies cannot use; the message names the file and the field."""


@dataclass
class Scenario:
    """A scenario's name, FMU parameters and hook profile."""

    path: Path
    name: str
    parameters: dict = field(default_factory=dict)
    hook: dict = field(default_factory=dict)

    def acceleration(self):
        """Largest hook acceleration of the scenario's hook profile [m/s²]:
        trapezoidal v_max / ramp_time, parabolic 6 D / T²."""
        h = self.hook
        profile = h.get("profile", "still")
        try:
            if profile == "trapezoidal":
                v_max = abs(h["distance"]) / (h["duration"] - h["ramp_time"])
                return v_max / h["ramp_time"]
            if profile == "parabolic":
                return 6.0 * abs(h["distance"]) / h["duration"] ** 2
        except KeyError as e:
            raise ScenarioError(f"{self.path}: [hook] needs `{e.args[0]}`") from None
        raise ScenarioError(
            f"{self.path}: [hook] profile {profile!r} has no acceleration; "
            "use a trapezoidal or parabolic scenario or give --acceleration"
        )

    def well_depth(self, fmu_start):
        """Deepest MD of the well [m]: the survey's last station, else `total_depth`
        (the scenario's or the FMU's default `fmu_start`)."""
        survey = self.parameters.get("survey_file")
        if survey:
            return _last_survey_md(Path(survey))
        return float(self.parameters.get("total_depth", fmu_start))


def _last_survey_md(path):
    if path.read_text().lstrip().startswith("<"):
        return witsml.trajectory_depth(path)
    rows = [line.split(",") for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")]
    for row in reversed(rows):
        try:
            return float(row[0])
        except ValueError:
            continue
    raise ScenarioError(f"{path}: no survey station")


def load(path, has_parameter):
    """Reads scenario `path`; `has_parameter(name)` says whether the FMU declares it."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ScenarioError(f"{path}: {e}") from None
    parameters = {}
    for table, fields in data.get("model", {}).items():
        if not isinstance(fields, dict):
            raise ScenarioError(f"{path}: [model.{table}] must be a table")
        for key, value in fields.items():
            if table == "string" and key == "sections":
                named = _one_section(path, value, has_parameter)
            else:
                named = [(key, _renamed(path, table, key, fields, has_parameter), value)]
            for field_name, name, value in named:
                if name.endswith("_deg"):
                    name, value = name[: -len("_deg")], math.radians(value)
                if name in FILES:
                    value = str((path.parent / value).resolve())
                if not has_parameter(name):
                    raise ScenarioError(f"{path}: [model.{table}] `{field_name}`: the FMU has no parameter `{name}`")
                parameters[name] = value
    return Scenario(path, data.get("name", path.stem), parameters, data.get("hook", {}))


def _renamed(path, table, key, fields, has_parameter):
    """The FMU parameter of field `key` of `[model.table]`: `key` itself, or for a field
    named the old way the FMU's `table_key` or `key_table` (with a warning; refused if the
    table also gives the new name)."""
    if has_parameter(key) or key.endswith("_deg"):
        return key
    for new in (f"{table}_{key}", f"{key}_{table}"):
        if has_parameter(new):
            if new in fields:
                raise ScenarioError(f"{path}: [model.{table}] gives both `{key}` and `{new}`: keep `{new}`")
            warnings.warn(f"{path}: [model.{table}] `{key}` is deprecated: write `{new}`", FutureWarning, stacklevel=3)
            return new
    return key


def _one_section(path, sections, has_parameter):
    """(field, FMU parameter, value) of the one section (`length` is the string's, which
    reaches the surface): field `F` is the FMU's `pipe_F` where it has one, else `F`."""
    if len(sections) != 1:
        raise ScenarioError(
            f"{path}: [[model.string.sections]]: the FMU takes one section as parameters; "
            "put several in a string table and give `string_file`"
        )
    return [
        (f"sections.{k}", f"pipe_{k}" if has_parameter(f"pipe_{k}") else k, v)
        for k, v in sections[0].items()
        if k not in ("name", "length")
    ]
