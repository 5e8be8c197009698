"""Fixtures of the fmpy tests: the built DynamicTorqueDrag FMU, unpacked, and its model
description, once per session."""

import shutil

import pytest
from fmpy import extract, read_model_description

from fmu_slave import FMU


@pytest.fixture(scope="session")
def unzipped(tmp_path_factory):
    """The built FMU, unpacked once per session."""
    assert FMU.exists(), "build the FMU first: cargo run --release -p fmu_build"
    folder = extract(str(FMU), str(tmp_path_factory.mktemp("fmu")))
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture(scope="session")
def md():
    """The built FMU's model description."""
    return read_model_description(str(FMU))
