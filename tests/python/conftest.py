"""Fixtures of the fmpy tests: the built DynamicTorqueDrag FMU unpacked by the `dtd.fmu`
driver, its folder and its model description, once per session."""

import pytest

from dtd import STRING_FMU
from dtd.fmu import Fmu


@pytest.fixture(scope="session")
def unpacked(tmp_path_factory):
    """The built FMU, unpacked once per session (`unpacked.instantiate()` makes instances)."""
    assert STRING_FMU.exists(), "build the FMU first: cargo run --release -p fmu_build"
    with Fmu(STRING_FMU, folder=tmp_path_factory.mktemp("fmu")) as fmu:
        yield fmu


@pytest.fixture(scope="session")
def unzipped(unpacked):
    """The folder of the unpacked FMU."""
    return unpacked.unzipped


@pytest.fixture(scope="session")
def md(unpacked):
    """The built FMU's model description."""
    return unpacked.md
