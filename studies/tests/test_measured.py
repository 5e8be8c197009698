"""Measured files: good ones read, bad ones refused naming the file, line and column,
both by the reader and by the command line (before any cluster starts)."""

import subprocess
import sys
from pathlib import Path

import pytest

from dtd.studies.measured import MeasuredFileError, read

GOOD = "bit_depth,operation,hook_load,comment\n1500,pick_up,380000,first\n\n2700,rotating,3.2e5,\n"


def write(tmp_path, text):
    path = tmp_path / "measured.csv"
    path.write_text(text)
    return path


def test_good_file_reads_every_point_with_its_line(tmp_path):
    points = read(write(tmp_path, GOOD), 2700.0)
    assert [(p.bit_depth, p.operation, p.hook_load, p.line) for p in points] == [
        (1500.0, "pick_up", 380000.0, 2),
        (2700.0, "rotating", 320000.0, 4),
    ]


@pytest.mark.parametrize(
    "text, line, column, words",
    [
        ("bit_depth,hook_load\n1500,380000\n", 1, "operation", "missing column"),
        ("bit_depth,operation,hook_load\n1500,pick_up,380000\n1800,slack_off,3x5000\n", 3, "hook_load", "not a number"),
        ("bit_depth,operation,hook_load\nabc,pick_up,380000\n", 2, "bit_depth", "not a number"),
        ("bit_depth,operation,hook_load\n1500,pick_up,380000\n2800,pick_up,400000\n", 3, "bit_depth", "outside the well"),
        ("bit_depth,operation,hook_load\n1500,tripping,380000\n", 2, "operation", "allowed are pick_up"),
        ("bit_depth,operation,hook_load\n1500,pick_up,nan\n", 2, "hook_load", "not finite"),
        ("bit_depth,operation,hook_load\n1500,pick_up\n", 2, "hook_load", "fields"),
    ],
)
def test_bad_file_is_refused_naming_line_and_column(tmp_path, text, line, column, words):
    path = write(tmp_path, text)
    with pytest.raises(MeasuredFileError) as e:
        read(path, 2700.0)
    assert (e.value.line, e.value.column) == (line, column)
    message = str(e.value)
    assert str(path) in message and f"line {line}" in message and f"column `{column}`" in message and words in message


def test_installed_command_answers_help():
    # scripts/setup.sh installs the package into .venv: the console script sits beside python.
    run = subprocess.run([str(Path(sys.executable).with_name("dtd-studies")), "--help"], capture_output=True, text=True)
    assert run.returncode == 0
    assert all(study in run.stdout for study in ("broomstick", "calibrate", "trip-envelope"))


def test_command_line_refuses_a_depth_beyond_the_well(tmp_path, scenario_path, repo):
    path = write(tmp_path, "bit_depth,operation,hook_load\n2000,pick_up,400000\n2701,slack_off,300000\n")
    run = subprocess.run(
        [sys.executable, "-m", "dtd.studies", "calibrate", str(scenario_path), "--measured", str(path), "--out", str(tmp_path / "out")],
        capture_output=True, text=True, cwd=repo,
    )  # fmt: skip
    assert run.returncode != 0
    assert f"{path}, line 3, column `bit_depth`: 2701.0 m is outside the well (0, 2700] m MD" in run.stderr
    assert "Traceback" not in run.stderr
    assert not (tmp_path / "out").exists()
