"""The Python side of DynamicTorqueDrag: one fmpy driver of the built FMUs (`dtd.fmu`), the
scripts that regenerate docs/ (`python -m dtd.paper`, `dtd.pumps`, `dtd.rotation`,
`dtd.rig_masters`, `dtd.trip_master`, `dtd.vibrating_wob`, `dtd.run_default`, `dtd.field`, `dtd.fmi3_profile`) and the studies on Dask
(`dtd.studies`, the `dtd-studies` command). This module owns where the checkout's files are."""

import os
from pathlib import Path

#: The repository checkout this package is installed from (editable, by scripts/setup.sh).
ROOT = Path(__file__).resolve().parents[2]
#: Where `cargo run --release -p fmu_build` writes the FMUs and the SSP files.
FMU_DIR = ROOT / "target" / "fmu"
#: The string model's FMU.
STRING_FMU = FMU_DIR / "DynamicTorqueDrag.fmu"
#: The drawworks model's FMU.
DRAWWORKS_FMU = FMU_DIR / "Drawworks.fmu"
#: The string model's FMI 3.0 FMU (the profiles along the string as arrays).
STRING_FMU3 = FMU_DIR / "fmi3" / "DynamicTorqueDrag.fmu"
#: The drawworks model's FMI 3.0 FMU.
DRAWWORKS_FMU3 = FMU_DIR / "fmi3" / "Drawworks.fmu"
#: The `dtd` command line (`cargo build --release --bins`).
DTD = ROOT / "target" / "release" / "dtd"


def field_data():
    """The Volve field data (WITSML, docs/field.md): `$DTD_FIELD_DATA`, else the copy
    checked in at `data/volve`."""
    if os.environ.get("DTD_FIELD_DATA"):
        return Path(os.environ["DTD_FIELD_DATA"])
    return ROOT / "data" / "volve"
