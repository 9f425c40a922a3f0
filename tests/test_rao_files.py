"""The RAO on disk: netCDF (real and imaginary parts, amplitude and phase) read back bit for
bit, the ``spardyn rao`` command, its CSV and the WAMIT ``.4`` table."""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

import spardyn
from spardyn import cli, netcdf
from spardyn.commands.rao import parse_periods
from spardyn.dofs import DOFS
from spardyn.rao_files import load_rao, rao_dataset, save_rao, write_wamit4

PERIODS = [50.0, 20.0, 12.5, 8.0, 5.0]


@pytest.fixture(scope="module")
def rao() -> object:
    return spardyn.rao("paper-A", 1.0 / np.array(PERIODS))


@pytest.mark.parametrize("file_format", netcdf.FORMATS)
def test_save_and_load_give_the_same_complex_rao_bit_for_bit(tmp_path: Path, rao, file_format: str) -> None:
    path = save_rao(rao, tmp_path / "rao.nc", spardyn.load_case("paper-A"), format=file_format)
    back = load_rao(path)
    assert back.dims == ("frequency", "dof") and list(back["dof"].values) == list(DOFS)
    for part in ("real", "imag"):
        a, b = getattr(rao.values, part), getattr(back.values, part)
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), part
    assert np.array_equal(back["frequency"].values, rao["frequency"].values)
    assert back.attrs["drag"] == "linearized"


def test_the_rao_dataset_holds_amplitude_and_phase_with_units(rao) -> None:
    dataset = rao_dataset(rao, spardyn.load_case("paper-A"))
    amplitude, phase = dataset["rao_amplitude"].values, dataset["rao_phase"].values
    # The polar form gives the complex value back to rounding (a few ulps).
    np.testing.assert_allclose(amplitude * np.exp(1j * phase), rao.values, rtol=1e-14, atol=1e-300)
    assert dataset["rao_phase"].attrs["units"] == "rad"
    assert list(dataset["dof_unit"].values) == ["m/m"] * 3 + ["rad/m"] * 3
    np.testing.assert_array_equal(dataset["period"].values, 1.0 / rao["frequency"].values)
    assert dataset.attrs["wave_heading"] == 0.0 and dataset.attrs["Conventions"] == "CF-1.10"


def test_heave_follows_a_long_wave() -> None:
    # As omega -> 0 the spar rides the wave: heave RAO -> K_hydrostatic / (K_hydrostatic +
    # K_mooring, vertical), 1 less the lines' share (under 1 % for paper-A), in phase with it.
    heave = complex(spardyn.rao("paper-A", [1.0 / 500.0]).sel(dof="heave").values[0])
    assert abs(heave) == pytest.approx(1.0, abs=0.01)
    assert abs(math.atan2(heave.imag, heave.real)) < 0.02


def test_the_command_prints_and_writes_netcdf(tmp_path: Path, rao, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "rao.nc"
    periods = ",".join(f"{period:g}" for period in PERIODS)
    assert cli.main(["rao", "--periods", periods, "--out", str(out)]) == 0
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert lines[0].startswith("RAO of case paper-A") and lines[1].split()[:4] == ["period", "(s)", "freq", "(Hz)"]
    assert [float(line.split()[0]) for line in lines[2:]] == PERIODS  # longest first
    assert f"wrote {out}" in captured.err
    back = load_rao(out)
    # The command asks the core for the same frequencies: the same values, exactly.
    np.testing.assert_array_equal(back.values, rao.values)


def test_the_command_json_and_csv_in_degrees(tmp_path: Path, rao, capsys: pytest.CaptureFixture[str]) -> None:
    table = tmp_path / "rao.csv"
    argv = ["rao", "--periods", "50,20,12.5,8,5", "--out", str(table), "--csv", "--degrees", "--json"]
    assert cli.main(argv) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["period_s"] == PERIODS and printed["drag"] == "linearized"
    np.testing.assert_array_equal(printed["pitch"]["amplitude"], np.abs(rao.sel(dof="pitch").values))  # JSON: rad
    with table.open(newline="") as file:
        rows = list(csv.DictReader(file))
    assert list(rows[0])[:4] == ["period_s", "frequency_Hz", "surge_amplitude_m_per_m", "surge_phase_deg"]
    assert [float(row["period_s"]) for row in rows] == PERIODS
    pitch = rao.sel(dof="pitch").values
    np.testing.assert_allclose([float(row["pitch_amplitude_deg_per_m"]) for row in rows], np.abs(pitch) * 180 / np.pi, rtol=1e-15)
    np.testing.assert_allclose([float(row["pitch_phase_deg"]) for row in rows], np.degrees(np.angle(pitch)), rtol=1e-15)


def test_the_wamit_table(tmp_path: Path, rao) -> None:
    path = write_wamit4(rao, tmp_path / "rao.4", heading=30.0)
    rows = [line.split() for line in path.read_text().splitlines()]
    assert len(rows) == 6 * len(PERIODS) and all(len(row) == 7 for row in rows)
    assert [float(row[0]) for row in rows[::6]] == PERIODS  # by decreasing period
    assert [int(row[2]) for row in rows[:6]] == [1, 2, 3, 4, 5, 6]
    assert {float(row[1]) for row in rows} == {30.0}
    for row in rows:
        period, mode = float(row[0]), int(row[2])
        modulus, phase, real, imag = map(float, row[3:])
        value = complex(rao.sel(dof=DOFS[mode - 1]).values[PERIODS.index(period)])
        # E format with 7 significant digits: each number within half a unit of the 7th.
        assert real == pytest.approx(value.real, rel=6e-7, abs=1e-300)
        assert imag == pytest.approx(value.imag, rel=6e-7, abs=1e-300)
        assert modulus == pytest.approx(math.hypot(real, imag), rel=2e-6)
        if modulus > 1e-12:
            difference = (phase - math.degrees(math.atan2(imag, real)) + 180.0) % 360.0 - 180.0
            assert abs(difference) < 1e-4


def test_the_command_writes_the_wamit_table_at_the_case_heading(tmp_path: Path, capsys) -> None:
    path = tmp_path / "rao.4"
    assert cli.main(["rao", "--periods", "10", "--set", "waves.heading=45", "--wamit", str(path)]) == 0
    assert {float(line.split()[1]) for line in path.read_text().splitlines()} == {45.0}
    assert f"wrote {path}" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("spec", "expected"),
    [("5,10,20", [5.0, 10.0, 20.0]), ("2:500:3", [2.0, math.sqrt(1000.0), 500.0]), ("12.5", [12.5])],
)
def test_periods(spec: str, expected: list[float]) -> None:
    np.testing.assert_allclose(parse_periods(spec), expected, rtol=1e-14)


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("a,b", "expected periods in s"),
        ("0,5", "finite and > 0"),
        ("10:5:3", "0 < START < STOP"),
        ("5:10:1", "COUNT must be in"),
        ("5:10", "expected periods in s"),
    ],
)
def test_bad_periods(spec: str, message: str) -> None:
    with pytest.raises(argparse.ArgumentTypeError, match=message):
        parse_periods(spec)


def test_csv_without_out_is_an_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["rao", "--periods", "10", "--csv"]) == 2
    assert "spardyn: error: --csv: needs --out FILE" in capsys.readouterr().err


def test_loading_a_file_that_is_no_rao_names_it(tmp_path: Path) -> None:
    import xarray as xr

    path = netcdf.write(xr.Dataset({"x": ("t", [1.0])}), tmp_path / "other.nc")
    with pytest.raises(spardyn.InputError, match="not an RAO file: no variable rao_real, rao_imag"):
        load_rao(path)
