"""Measured hook loads: a CSV with the columns `bit_depth` [m MD], `operation` (pick_up,
slack_off, rotating) and `hook_load` [N], in any order, optionally `time` (ISO 8601, as
`dtd-studies strokes` writes it), more columns ignored. Anything else is refused with the
file, the line and the column."""

import csv
import math
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from .loads import OPERATIONS

COLUMNS = ("bit_depth", "operation", "hook_load")


class MeasuredFileError(ValueError):
    """A measured file that cannot be used: says where (file, line, column) and why."""

    def __init__(self, path, line, column, message):
        where = f"{path}, line {line}" + (f", column `{column}`" if column else "")
        super().__init__(f"{where}: {message}")
        self.path, self.line, self.column = path, line, column


@dataclass(frozen=True)
class Point:
    """One measured hook load."""

    bit_depth: float
    operation: str
    hook_load: float
    line: int
    time: float | None = None  # s since 1970 UTC, where the file gives it


def read(path, well_depth):
    """Points of the measured file `path`; depths must lie in (0, well_depth]."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise MeasuredFileError(path, 0, None, str(e)) from None
    rows = csv.reader(text.splitlines())
    header = next(rows, None)
    if header is None:
        raise MeasuredFileError(path, 1, None, f"empty file; expected the header {','.join(COLUMNS)}")
    header = [h.strip() for h in header]
    for column in COLUMNS:
        if column not in header:
            raise MeasuredFileError(path, 1, column, f"missing column (the header has: {', '.join(header)})")
    index = {c: header.index(c) for c in COLUMNS}
    points = []
    for line, row in enumerate(rows, start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) < len(header):
            missing = header[len(row)]
            raise MeasuredFileError(path, line, missing, f"{len(row)} fields, the header has {len(header)}")
        depth = _number(path, line, "bit_depth", row[index["bit_depth"]])
        if not 0.0 < depth <= well_depth:
            raise MeasuredFileError(path, line, "bit_depth", f"{depth} m is outside the well (0, {well_depth:g}] m MD")
        operation = row[index["operation"]].strip()
        if operation not in OPERATIONS:
            allowed = ", ".join(OPERATIONS)
            raise MeasuredFileError(path, line, "operation", f"{operation!r}: allowed are {allowed}")
        load = _number(path, line, "hook_load", row[index["hook_load"]])
        time = _time(path, line, row[header.index("time")]) if "time" in header else None
        points.append(Point(depth, operation, load, line, time))
    if not points:
        raise MeasuredFileError(path, 2, None, "no measured point")
    return points


def _number(path, line, column, cell):
    try:
        value = float(cell)
    except ValueError:
        raise MeasuredFileError(path, line, column, f"{cell.strip()!r} is not a number") from None
    if not math.isfinite(value):
        raise MeasuredFileError(path, line, column, f"{cell.strip()!r} is not finite")
    return value


def utc_seconds(text):
    """An ISO 8601 time (UTC unless it says otherwise) as seconds since 1970 UTC."""
    t = datetime.fromisoformat(text.strip())
    return (t if t.tzinfo else t.replace(tzinfo=timezone.utc)).timestamp()


def _time(path, line, cell):
    try:
        return utc_seconds(cell)
    except ValueError:
        raise MeasuredFileError(path, line, "time", f"{cell.strip()!r} is not an ISO 8601 time") from None
