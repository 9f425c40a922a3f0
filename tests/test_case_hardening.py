"""Input that cannot hurt: deeply nested values, files that are not case files, wrong argument
types, rounding at the output window's length, and the shipped cases' defaults that follow the
duration. Each is a clear spardyn error naming the file and the key, never a traceback, a hang or
a read without end."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import spardyn
from spardyn.cases import Case, load_case
from spardyn.errors import CaseError, InputError

DEEP = "[" * 3000 + "]" * 3000


def test_a_deeply_nested_override_is_a_case_error() -> None:
    with pytest.raises(CaseError) as info:
        load_case("paper-A", [f"waves.height={DEEP}"])
    assert info.value.field == "waves.height"
    assert "nested" in info.value.reason


def test_a_deeply_nested_mapping_override_is_a_case_error() -> None:
    value: list = []
    for _ in range(3000):
        value = [value]
    with pytest.raises(CaseError) as info:
        load_case("paper-A", {"waves.height": value})
    assert (info.value.field, info.value.reason.split(",")[0]) == ("waves.height", "arrays or tables nested 3000 levels deep")


def test_a_deeply_nested_file_is_a_case_error(tmp_path: Path) -> None:
    path = tmp_path / "deep.toml"
    path.write_text(f'extends = "paper-A"\n[waves]\nheight = {DEEP}\n')
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert info.value.file == str(path) and "nested" in info.value.reason


def test_the_cli_reports_a_deep_override_in_one_line() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "run", "--set", f"waves.height={DEEP}", "--json"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode != 0
    assert "Traceback" not in done.stderr
    assert "waves.height" in done.stderr and "nested" in done.stderr


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_extends_of_a_device_is_refused_without_reading_it(tmp_path: Path) -> None:
    path = tmp_path / "zero.toml"
    path.write_text('extends = "/dev/zero"\n')
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert (info.value.file, info.value.field) == (str(path), "extends")
    assert "not a regular file" in info.value.reason


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "case.toml"
    os.mkfifo(fifo)
    with pytest.raises(CaseError) as info:
        load_case(fifo)
    assert "not a regular file" in info.value.reason


def test_a_file_larger_than_a_case_is_refused(tmp_path: Path) -> None:
    from spardyn.cases._reading import MAXIMUM_FILE_BYTES

    path = tmp_path / "huge.toml"
    with path.open("wb") as stream:
        stream.truncate(MAXIMUM_FILE_BYTES + 1)  # sparse: no disk used
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert f"more than the {MAXIMUM_FILE_BYTES}" in info.value.reason


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: load_case(123), "got 123 (int)"),  # type: ignore[arg-type]
        (lambda: load_case("paper-A", 5), "got 5 (int)"),  # type: ignore[arg-type]
        (lambda: Case(5), "got 5 (int)"),  # type: ignore[arg-type]
        (lambda: spardyn.simulate(None), "got nothing"),  # type: ignore[arg-type]
        (lambda: spardyn.rao("paper-A", "x"), "frequencies: must be numbers (Hz), got 'x'"),  # type: ignore[arg-type]
        (lambda: spardyn.rao("paper-A", [0.1, 10**400]), "frequencies: must be numbers (Hz)"),
    ],
)
def test_python_api_misuse_raises_spardyns_errors(call, words: str) -> None:
    with pytest.raises(InputError) as info:
        call()
    assert words in str(info.value)


def test_a_window_one_step_long_up_to_rounding_is_accepted() -> None:
    # 60 - 59.95 = 0.04999999999999716 in doubles: one step of 0.05 s all the same.
    overrides = {"simulation.duration": 60.0, "simulation.output_window": [59.95, 60.0], "simulation.ramp_duration": 10.0}
    result = spardyn.simulate("paper-A", overrides)
    # The window holds the samples at 59.95 s and 60 s.
    surge = result.dataset["displacement"].sel(dof="surge").sel(time=slice(59.9499, 60.0001)).values
    assert len(surge) == 2
    assert result.summary["surge"]["max"] == pytest.approx(surge.max(), rel=1e-12)


@pytest.mark.parametrize("duration", [3000.0, 300.0])
def test_the_duration_alone_can_be_changed_on_the_shipped_case(duration: float) -> None:
    case = load_case("paper-A", {"simulation.duration": duration})
    assert case.get("simulation.output_window") == [duration * 2.0 / 3.0, duration]
    assert case.get("simulation.ramp_duration") == min(400.0, duration / 3.0)
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "run", "--set", f"simulation.duration={duration}", "--json"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    # The command ran the case the override describes: the same numbers as the Python API's.
    expected = spardyn.simulate(case).summary
    assert json.loads(done.stdout)["surge"]["max"] == expected["surge"]["max"]


def test_paper_a_keeps_its_window_and_ramp() -> None:
    case = load_case("paper-A")
    assert case.get("simulation.output_window") == [2400.0, 3600.0]
    assert case.get("simulation.ramp_duration") == 400.0


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ("mooring.segments[0].axial_stiffness=1e7", "mooring.segments[0].axial_stiffness"),
        (f"mooring.initial_horizontal_force={2**64}", "mooring.initial_horizontal_force"),
    ],
)
def test_a_line_without_an_initial_configuration_names_the_key(override: str, field: str) -> None:
    # EA = 1e7 N stretches paper-A's wire past its strain limit under H0 (2.9 MN > 0.02 EA); an
    # H0 of 2**64 N asks a vertical force of 1e19 N the line's weight cannot give.
    case = load_case("paper-A", [override])
    with pytest.raises(CaseError) as info:
        spardyn.simulate(case)
    assert (info.value.file, info.value.field) == ("shipped:paper-A", field)
    assert "set by an override" in info.value.reason
