"""Friction calibration against synthetic measurements: the model's own static hook loads at
a known friction factor plus Gaussian noise (fixed seed). The fit must recover the factor
within its standard error, and say when the data cannot determine it."""

import json

import numpy as np
import pytest

from dtd.studies import calibrate, measured, synthetic

TRUE_MU = 0.23
NOISE_N = 3000.0  # 3 kN, a good weight indicator's scatter
DEPTHS = [1500.0, 1800.0, 2100.0, 2400.0, 2700.0]


@pytest.fixture(scope="module")
def points(tmp_path_factory, model, scenario):
    path = tmp_path_factory.mktemp("measured") / "measured.csv"
    synthetic.write(path, synthetic.measurements(model, scenario, DEPTHS, {"mu_dynamic": TRUE_MU}, NOISE_N, seed=11))
    return measured.read(path, 2700.0)


def test_calibration_recovers_the_friction_factor_within_its_standard_error(tmp_path, cluster, model, scenario, points):
    document = calibrate.run(cluster, model, scenario, points, tmp_path)
    mu, se = document["parameters"]["mu_dynamic"], document["standard_errors"]["mu_dynamic"]
    assert document["converged"]
    # 15 points with 3 kN noise pin the factor to a few thousandths: the linearised
    # standard error, the spread a repeated noisy survey would show.
    assert 0.0 < se < 0.01
    assert abs(mu - TRUE_MU) < 3.0 * se
    # The residuals are the noise: their standard deviation estimates the 3 kN.
    assert 0.5 * NOISE_N < document["residual_standard_deviation"] < 1.5 * NOISE_N
    written = json.loads((tmp_path / "calibration.json").read_text())
    assert written["parameters"] == {"mu_dynamic": mu}
    assert written["fmu"]["guid"] == model.identity.guid
    assert written["fmu_parameters"]["mu_dynamic"] == mu
    assert (tmp_path / "calibration.png").stat().st_size > 10_000
    residuals = np.genfromtxt(tmp_path / "residuals.csv", delimiter=",", names=True, dtype=None, encoding=None)
    assert len(residuals) == len(points)
    np.testing.assert_allclose(residuals["model_hook_load"] - residuals["measured_hook_load"], residuals["residual"])


def test_standard_error_shrinks_with_less_noise(tmp_path, cluster, model, scenario):
    # Same depths, a tenth of the noise: the error of a linear fit scales with the noise.
    rows = synthetic.measurements(model, scenario, DEPTHS, {"mu_dynamic": TRUE_MU}, NOISE_N / 10, seed=11)
    path = tmp_path / "quiet.csv"
    synthetic.write(path, rows)
    document = calibrate.run(cluster, model, scenario, measured.read(path, 2700.0), tmp_path / "out")
    mu, se = document["parameters"]["mu_dynamic"], document["standard_errors"]["mu_dynamic"]
    assert se < 0.002 and abs(mu - TRUE_MU) < max(3.0 * se, 2e-4)


def test_rotating_loads_alone_leave_the_factor_undetermined(tmp_path, cluster, model, scenario, capsys):
    # Rotating off bottom the axial friction is zero: the loads carry no information on mu.
    rows = synthetic.measurements(model, scenario, DEPTHS, {"mu_dynamic": TRUE_MU}, NOISE_N, 11, ("rotating",))
    path = tmp_path / "rotating.csv"
    synthetic.write(path, rows)
    document = calibrate.run(cluster, model, scenario, measured.read(path, 2700.0), tmp_path / "out")
    assert document["standard_errors"]["mu_dynamic"] is None
    assert "mu_dynamic = " in capsys.readouterr().out
    assert "not determined by these measurements" in calibrate.report(document)


def test_calibration_recovers_cased_and_open_hole_factors(tmp_path, cluster, model, shoe_scenario):
    # Shoe at 1500 m: the cased factor acts in the build (1000-1500 m), the open-hole
    # factor in the horizontal section; measurements from 1200 m (above the shoe) to TD.
    truth = {"mu_cased": 0.17, "mu_open": 0.31}
    depths = [1200.0 + 300.0 * k for k in range(6)]
    path = tmp_path / "measured.csv"
    synthetic.write(path, synthetic.measurements(model, shoe_scenario, depths, truth, NOISE_N, seed=5))
    document = calibrate.run(cluster, model, shoe_scenario, measured.read(path, 2700.0), tmp_path / "out")
    assert set(document["parameters"]) == {"mu_cased", "mu_open"}
    for name, value in truth.items():
        se = document["standard_errors"][name]
        assert 0.0 < se < 0.02 and abs(document["parameters"][name] - value) < 3.0 * se
    assert -1.0 <= document["correlation"][0][1] <= 1.0
