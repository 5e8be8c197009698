"""WITSML 1.4.1 logs read as curves in SI units: the `logData` rows (`mnemonicList`,
`unitList`, `data`), the log's `nullValue`, a time or depth index that must increase; and
the measured depth of a trajectory's last station. A file that cannot be used is refused
naming the file, the curve and the data row."""

import math
import xml.etree.ElementTree as ET
from datetime import datetime
from pathlib import Path

import numpy as np

#: WITSML unit -> (quantity, SI unit, factor to SI).
UNITS = {
    "m": ("length", "m", 1.0),
    "cm": ("length", "m", 0.01),
    "mm": ("length", "m", 0.001),
    "km": ("length", "m", 1000.0),
    "ft": ("length", "m", 0.3048),
    "ftUS": ("length", "m", 1200.0 / 3937.0),
    "in": ("length", "m", 0.0254),
    "N": ("force", "N", 1.0),
    "kN": ("force", "N", 1e3),
    "daN": ("force", "N", 10.0),
    "kgf": ("force", "N", 9.80665),
    "1000 kgf": ("force", "N", 9806.65),
    "lbf": ("force", "N", 4.4482216152605),
    "1000 lbf": ("force", "N", 4448.2216152605),
    "klbf": ("force", "N", 4448.2216152605),
    "N.m": ("torque", "N.m", 1.0),
    "kN.m": ("torque", "N.m", 1e3),
    "ft.lbf": ("torque", "N.m", 1.3558179483314004),
    "1000 ft.lbf": ("torque", "N.m", 1355.8179483314004),
    "c/s": ("rotary speed", "rad/s", 2.0 * math.pi),
    "rpm": ("rotary speed", "rad/s", 2.0 * math.pi / 60.0),
    "rad/s": ("rotary speed", "rad/s", 1.0),
    "m3/s": ("flow rate", "m3/s", 1.0),
    "m3/min": ("flow rate", "m3/s", 1.0 / 60.0),
    "L/min": ("flow rate", "m3/s", 1e-3 / 60.0),
    "galUS/min": ("flow rate", "m3/s", 3.785411784e-3 / 60.0),
    "m/s": ("speed", "m/s", 1.0),
    "m/h": ("speed", "m/s", 1.0 / 3600.0),
    "ft/h": ("speed", "m/s", 0.3048 / 3600.0),
    "ft/min": ("speed", "m/s", 0.3048 / 60.0),
    "Pa": ("pressure", "Pa", 1.0),
    "kPa": ("pressure", "Pa", 1e3),
    "bar": ("pressure", "Pa", 1e5),
    "psi": ("pressure", "Pa", 6894.757293168361),
    "kg/m3": ("density", "kg/m3", 1.0),
    "g/cm3": ("density", "kg/m3", 1000.0),
    "s": ("time", "s", 1.0),
    "min": ("time", "s", 60.0),
    "h": ("time", "s", 3600.0),
    "unitless": ("dimensionless", "", 1.0),
    "Euc": ("dimensionless", "", 1.0),
}


class WitsmlError(ValueError):
    """A WITSML file that cannot be used: says where (file, curve, data row) and why."""

    def __init__(self, path, message, curve=None, row=None):
        where = str(path) + (f", curve `{curve}`" if curve else "") + (f", data row {row}" if row else "")
        super().__init__(f"{where}: {message}")
        self.path, self.curve, self.row = path, curve, row


def _local(tag):
    return tag.rsplit("}", 1)[-1]


def _child(element, name):
    return next((c for c in element if _local(c.tag) == name), None)


def _parse(path):
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise WitsmlError(path, f"cannot read the file as XML: {e}") from None


class Log:
    """One WITSML log: its index (seconds since 1970 UTC for time logs, metres for depth
    logs) and the text of each curve's cells, converted on request by `curve`."""

    def __init__(self, path):
        self.path = path = Path(path)
        root = _parse(path)
        logs = [e for e in root.iter() if _local(e.tag) == "log"]
        if len(logs) != 1:
            raise WitsmlError(path, f"{len(logs)} `log` elements; a WITSML log file holds one")
        log = logs[0]
        self.name = (_child(log, "name").text or "").strip() if _child(log, "name") is not None else path.stem
        null = _child(log, "nullValue")
        self.null = null.text.strip() if null is not None and null.text else None
        index_type = (_child(log, "indexType").text or "").strip() if _child(log, "indexType") is not None else ""
        data = _child(log, "logData")
        if data is None:
            raise WitsmlError(path, "no `logData`")
        mnemonics, units = (_child(data, tag) for tag in ("mnemonicList", "unitList"))
        if mnemonics is None or units is None:
            raise WitsmlError(path, "`logData` needs a `mnemonicList` and a `unitList`")
        self.mnemonics = [m.strip() for m in (mnemonics.text or "").split(",")]
        unit_list = [u.strip() for u in (units.text or "").split(",")]
        if len(unit_list) != len(self.mnemonics):
            raise WitsmlError(path, f"{len(self.mnemonics)} mnemonics but {len(unit_list)} units")
        self.units = dict(zip(self.mnemonics, unit_list))
        rows = [(d.text or "").split(",") for d in data if _local(d.tag) == "data"]
        if not rows:
            raise WitsmlError(path, "no `data` rows")
        for k, row in enumerate(rows, start=1):
            if len(row) != len(self.mnemonics):
                raise WitsmlError(path, f"{len(row)} values, the mnemonicList has {len(self.mnemonics)}", row=k)
        self.cells = {m: [row[i] for row in rows] for i, m in enumerate(self.mnemonics)}
        index_curve = _child(log, "indexCurve")
        self.index_curve = index_curve.text.strip() if index_curve is not None else self.mnemonics[0]
        if self.index_curve not in self.cells:
            raise WitsmlError(path, "the index curve is not in the mnemonicList", curve=self.index_curve)
        #: Whether the index is a time (seconds since 1970 UTC) rather than a depth [m].
        self.time_indexed = "time" in index_type
        if self.time_indexed:
            self.index = np.array([self._time(c, k) for k, c in enumerate(self.cells[self.index_curve], start=1)])
        else:
            self.index = self.curve(self.index_curve, "length")
        step = np.diff(self.index)
        if (step <= 0).any():
            k = int(np.argmax(step <= 0)) + 2
            raise WitsmlError(path, "the index does not increase", curve=self.index_curve, row=k)

    def _time(self, cell, row):
        try:
            return datetime.fromisoformat(cell.strip()).timestamp()
        except ValueError:
            raise WitsmlError(self.path, f"{cell.strip()!r} is not an ISO 8601 time", self.index_curve, row) from None

    def has(self, mnemonic):
        """Whether the log has the curve `mnemonic`."""
        return mnemonic in self.cells

    def curve(self, mnemonic, quantity, nulls="refuse"):
        """Values of curve `mnemonic` in SI units; its unit must measure `quantity` (a
        quantity of UNITS). Null cells (the log's nullValue, empty) are refused naming
        the row, or with nulls="nan" become NaN."""
        if mnemonic not in self.cells:
            raise WitsmlError(self.path, f"missing curve (the log has: {', '.join(self.mnemonics)})", mnemonic)
        unit = self.units[mnemonic]
        if unit not in UNITS:
            raise WitsmlError(self.path, f"unknown unit `{unit}`", mnemonic)
        kind, _, factor = UNITS[unit]
        if kind != quantity:
            raise WitsmlError(self.path, f"unit `{unit}` is a {kind}, expected a {quantity}", mnemonic)
        values = np.empty(len(self.cells[mnemonic]))
        for k, cell in enumerate(self.cells[mnemonic]):
            text = cell.strip()
            if text == "" or text == self.null:
                if nulls == "refuse":
                    raise WitsmlError(self.path, f"null value ({text or 'empty'})", mnemonic, k + 1)
                values[k] = math.nan
                continue
            try:
                values[k] = float(text)
            except ValueError:
                raise WitsmlError(self.path, f"{text!r} is not a number", mnemonic, k + 1) from None
            if not math.isfinite(values[k]):
                raise WitsmlError(self.path, f"{text!r} is not finite", mnemonic, k + 1)
        return values * factor


def trajectory_depth(path):
    """Measured depth of the last station of a WITSML trajectory [m]."""
    root = _parse(path)
    depths = []
    for station in (e for e in root.iter() if _local(e.tag).lower() == "trajectorystation"):
        md = next((c for c in station if _local(c.tag).lower() == "md"), None)
        unit = md.get("uom") if md is not None else None
        if unit not in UNITS or UNITS[unit][0] != "length":
            raise WitsmlError(path, f"station `{station.get('uid')}`: `md` needs a length `uom`, found {unit!r}")
        try:
            depths.append(float(md.text) * UNITS[unit][2])
        except (TypeError, ValueError):
            raise WitsmlError(path, f"station `{station.get('uid')}`: `md` {md.text!r} is not a number") from None
    if not depths:
        raise WitsmlError(path, "no trajectory station")
    return max(depths)
