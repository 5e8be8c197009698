"""Shared fixtures: the built FMU, a coarse paper-well scenario, a local model instance."""

import pytest

from dtd import ROOT, STRING_FMU as DEFAULT_FMU, scenario as scenario_file
from dtd.studies.model import Model

#: The paper's trip out (scenarios/) with 30 m segments: the static loads differ from 9 m
#: ones by discretisation only, and every case runs three times faster.
COARSE = "\n[model.numerics]\nsegment_length = 30.0\n"


@pytest.fixture(scope="session")
def fmu_path():
    assert DEFAULT_FMU.exists(), "build the FMU first: cargo run --release -p fmu_build"
    return DEFAULT_FMU


@pytest.fixture(scope="session")
def scenario_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("scenario") / "coarse.toml"
    path.write_text((ROOT / "scenarios" / "trip_out_trapezoidal.toml").read_text() + COARSE)
    return path


@pytest.fixture(scope="session")
def model(fmu_path):
    m = Model(fmu_path)
    yield m
    m.close()


@pytest.fixture(scope="session")
def scenario(scenario_path, model):
    return scenario_file.load(scenario_path, model.has)


@pytest.fixture
def repo():
    return ROOT


@pytest.fixture(scope="session")
def cluster(fmu_path):
    """A local Dask cluster of two worker processes with the FMU plugin."""
    from dtd.studies.cluster import Cluster

    with Cluster(fmu_path, workers=2) as c:
        yield c


#: Casing to just below the end of the build (1471 m): cased-hole factors in the build, open
#: hole in the horizontal section.
SHOE = "[model.friction]\nshoe_depth = 1500.0\nmu_cased = 0.2\nmu_cased_static = 0.25\nmu_open = 0.3\nmu_open_static = 0.35\n"


@pytest.fixture(scope="session")
def shoe_scenario(scenario_path, model):
    path = scenario_path.with_name("shoe.toml")
    path.write_text(scenario_path.read_text().replace("[model.friction]\n", SHOE))
    return scenario_file.load(path, model.has)
