"""The ``spardyn`` command: argument parsing, output formats, error exits (native core faked)."""

from __future__ import annotations

import argparse
import csv
import io
import json
import subprocess
import sys
import time
import types
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

from spardyn import cli
from spardyn.cases import load_case
from spardyn.errors import CatenaryError, ConvergenceError

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


# --- excursion grids -----------------------------------------------------------------------


def test_default_excursions_include_both_ends() -> None:
    excursions = cli.parse_excursions("-60:60:1")
    assert excursions.dtype == np.float64
    assert excursions.size == 121
    assert (excursions[0], excursions[60], excursions[-1]) == (-60.0, 0.0, 60.0)


@pytest.mark.parametrize(
    ("spec", "expected"),
    [
        ("0:0.3:0.1", [0.0, 0.1, 0.2, 0.3]),  # 0.3 / 0.1 = 2.9999999999999996 in floats
        ("0:1:0.3", [0.0, 0.3, 0.6, 0.9]),  # STOP off the grid: not included
        ("5:5:1", [5.0]),
        ("-2.5:2.5:2.5", [-2.5, 0.0, 2.5]),
    ],
)
def test_excursion_grids(spec: str, expected: list[float]) -> None:
    excursions = cli.parse_excursions(spec)
    np.testing.assert_allclose(excursions, expected, rtol=0, atol=1e-12)
    assert excursions[-1] <= float(spec.split(":")[1])


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("1:2", "START:STOP:STEP"),
        ("a:b:c", "START:STOP:STEP"),
        ("0:10:1:2", "START:STOP:STEP"),
        ("0:10:0", "STEP must be > 0"),
        ("0:10:-1", "STEP must be > 0"),
        ("10:0:1", "STOP must not be less than START"),
        ("0:inf:1", "finite"),
        ("nan:1:1", "finite"),
        ("0:1e9:1e-3", "more than"),
        # The count shown to six digits, not written out in 300.
        ("0:1e300:1", r"gives 1e\+300 excursions, more than"),
    ],
)
def test_bad_excursion_specs(spec: str, message: str) -> None:
    with pytest.raises(argparse.ArgumentTypeError, match=message):
        cli.parse_excursions(spec)


# --- parsing -------------------------------------------------------------------------------


def test_no_command_is_run_on_paper_a() -> None:
    args = cli.parse_args([])
    assert (args.command, args.case, args.set, args.out, args.json) == ("run", "paper-A", [], None, False)
    args = cli.parse_args(["--case", "paper-B", "--set", "waves.height=5", "--json"])
    assert (args.command, args.case, args.set, args.json) == ("run", "paper-B", ["waves.height=5"], True)


def test_every_command_takes_case_and_set() -> None:
    for command in ("run", "mooring", "periods", "reproduce"):
        args = cli.parse_args([command, "--case", "x.toml", "--set", "a=1", "--set", "b.c=[1, 2]"])
        assert (args.command, args.case, args.set) == (command, "x.toml", ["a=1", "b.c=[1, 2]"])
    args = cli.parse_args(["decay", "--dof", "heave", "--case", "x.toml", "--set", "a=1"])
    assert (args.dof, args.case, args.set, args.amplitude) == ("heave", "x.toml", ["a=1"], None)
    args = cli.parse_args(["sweep", "spec.toml", "--case", "paper-B", "--set", "a=1"])
    assert (args.case, args.set) == ("paper-B", ["a=1"])


def test_mooring_arguments(tmp_path: Path) -> None:
    args = cli.parse_args(["mooring"])
    assert args.excursions.size == 121 and not args.json and args.csv is None and args.plot is None
    for argv in (["mooring", "--excursions", "-10:10:5"], ["mooring", "--excursions=-10:10:5"]):
        np.testing.assert_array_equal(cli.parse_args(argv).excursions, [-10.0, -5.0, 0.0, 5.0, 10.0])
    args = cli.parse_args(["mooring", "--json", "--csv", str(tmp_path / "c.csv"), "--plot", "f.png"])
    assert args.json and args.csv == tmp_path / "c.csv" and args.plot == Path("f.png")
    assert args.line == 0 and args.profile is None
    args = cli.parse_args(["mooring", "--line", "3", "--profile", "lines.png"])
    assert args.line == 3 and args.profile == Path("lines.png")


def test_reproduce_and_sweep_arguments() -> None:
    args = cli.parse_args(["reproduce", "--out", "out", "--json", "--quick"])
    assert (args.out, args.json, args.quick) == (Path("out"), True, True)
    assert not cli.parse_args(["reproduce"]).quick
    args = cli.parse_args(
        ["sweep", "s.toml", "--threads", "4", "--dask", "tcp://127.0.0.1:8786", "--out", "s.nc", "--json"]
    )
    assert (args.spec, args.threads, args.dask, args.out, args.json) == (
        Path("s.toml"),
        4,
        "tcp://127.0.0.1:8786",
        Path("s.nc"),
        True,
    )
    args = cli.parse_args(["sweep", "s.toml"])
    assert (args.threads, args.dask, args.out, args.json) == (None, None, None, False)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["mooring", "--excursions", "1:2"], "START:STOP:STEP"),
        (["mooring", "--excursions", "-1:-2:1"], "STOP must not be less than START"),
        (["mooring", "--line", "-1"], "must be a line index 0, 1, ..., got '-1'"),
        (["mooring", "--line", "first"], "must be a line index 0, 1, ..., got 'first'"),
        (["decay"], "the following arguments are required: --dof"),
        (["sweep", "s.toml", "--threads", "0"], "must be at least 1"),
        (["sweep", "s.toml", "--threads", "two"], "whole number"),
        (["sweep"], "SPEC.toml"),
        (["run", "--colour"], "unrecognized arguments"),
        (["periods", "--set"], "expected one argument"),
    ],
)
def test_bad_arguments_exit_2(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        cli.main(argv)
    assert info.value.code == 2
    assert message in capsys.readouterr().err


# --- errors --------------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["run", "mooring", "periods"])
@pytest.mark.parametrize(
    ("options", "expected"),
    [
        (["--case", "paper-Z"], 'spardyn: error: shipped:paper-Z: no shipped case named "paper-Z"'),
        (["--set", "waves.height=-1"], "spardyn: error: shipped:paper-A: waves.height: must be >= 0 (got -1)"),
        (["--set", "waves.height"], "spardyn: error: shipped:paper-A: waves.height: an override is DOTTED.PATH=VALUE"),
        (["--set", "waves.hieght=1"], "spardyn: error: shipped:paper-A: waves.hieght: unknown key"),
    ],
)
def test_case_errors_exit_2_without_a_traceback(
    command: str, options: list[str], expected: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main([command, *options]) == 2
    captured = capsys.readouterr()
    assert captured.err.startswith(expected)
    assert "Traceback" not in captured.err
    assert captured.out == ""


@pytest.mark.parametrize(
    "error", [CatenaryError("line 2 is taut at excursion 61 m"), ConvergenceError("no convergence")]
)
def test_core_errors_exit_2(
    error: Exception, fake_core: Any, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import spardyn._native

    def fail(*args: Any, **kwargs: Any) -> None:
        raise error

    monkeypatch.setattr(spardyn._native, "mooring_curve", fail)
    assert cli.main(["mooring"]) == 2
    assert capsys.readouterr().err == f"spardyn: error: {error}\n"


def test_the_installed_command_exits_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('extends = "paper-A"\n[waves]\nperiod = -3\n')
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "mooring", "--case", str(bad)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 2
    assert done.stderr == f"spardyn: error: {bad}: waves.period: must be > 0 (got -3)\n"


# --- mooring -------------------------------------------------------------------------------


def test_mooring_prints_the_initial_configuration_and_the_curve(
    fake_core: Any, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main(["mooring", "--excursions", "-20:20:10", "--set", "mooring.initial_horizontal_force=2e6"]) == 0
    ((native, excursions, line),) = fake_core.mooring
    assert native == load_case("paper-A", ["mooring.initial_horizontal_force=2e6"]).native()
    assert excursions.tolist() == [-20.0, -10.0, 0.0, 10.0, 20.0] and line == 0
    out = capsys.readouterr().out
    assert out.startswith("case paper-A (shipped:paper-A)\ninitial configuration of one line:\n")
    assert "force-excursion curve of line 0:" in out
    assert "horizontal force              2000 kN" in out
    assert "hanging clump                 12.5 m" in out
    lines = out.splitlines()
    header = lines.index(next(line for line in lines if line.lstrip().startswith("excursion (m)")))
    rows = [line.split() for line in lines[header + 1 :]]
    assert [row[0] for row in rows] == ["-20", "-10", "0", "10", "20"]
    assert rows[2] == ["0", "2000.0", "1154.0", "clump_grounded"]
    assert rows[-1][-1] == "clump_lifted"


def test_mooring_json_is_one_object(fake_core: Any, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["mooring", "--json", "--excursions", "0:2:1"]) == 0
    curve = json.loads(capsys.readouterr().out)
    assert curve["excursion_m"] == [0.0, 1.0, 2.0]
    assert len(curve["horizontal_force_N"]) == len(curve["vertical_force_N"]) == 3
    assert curve["initial"]["horizontal_force_N"] == 2.5e6
    assert curve["touchdown_segment"] == ["clump"] * 3
    assert curve["case"] == "paper-A" and curve["line"] == 0
    assert cli.main(["mooring", "--json", "--excursions", "0:2:1", "--line", "2"]) == 0
    assert json.loads(capsys.readouterr().out)["line"] == 2
    assert fake_core.mooring[-1][2] == 2


def test_mooring_csv_and_plot(fake_core: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    table, figure = tmp_path / "curve.csv", tmp_path / "fig7.png"
    assert cli.main(["mooring", "--excursions", "0:30:10", "--csv", str(table), "--plot", str(figure)]) == 0
    with table.open() as file:
        rows = list(csv.DictReader(file))
    assert [float(row["excursion_m"]) for row in rows] == [0.0, 10.0, 20.0, 30.0]
    assert float(rows[0]["horizontal_force_N"]) == 2.5e6
    assert [row["touchdown_segment"] for row in rows] == ["clump", "clump", "", ""]
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"wrote {table}" in capsys.readouterr().err


# --- run -----------------------------------------------------------------------------------


def test_run_prints_the_summary(fake_core: Any, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["--case", "paper-B"]) == 0
    (case,) = fake_core.simulate
    assert case == load_case("paper-B")
    assert fake_core.progress == [None]  # stderr is not a terminal under pytest
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "case paper-B (shipped:paper-B): response over t = 2400 to 3600 s"
    assert out[1].split()[:4] == ["dof", "unit", "max", "min"]
    assert [line.split()[0] for line in out[2:8]] == list(DOFS)
    # Then each line's fairlead and anchor tension, and the wave elevation's Hs and Tp.
    assert out[9] == "line tensions (kN; tz in s)"
    assert [line.split()[:2] for line in out[11:19]] == [[str(k), end] for k in range(4) for end in ("fairlead", "anchor")]
    assert out[20].startswith("wave elevation at the spar: Hs 2.83 m (4 sigma), Tp 12.5 s")


def test_run_json_and_outputs(fake_core: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    assert cli.main(["run", "--json", "--out", str(out)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary) == {*DOFS, "tensions", "wave_elevation", "instruction_set"}
    assert summary["surge"]["amplitude"] == 0.5 and fake_core.instruction_set == [None]  # the default
    assert summary["tensions"]["0"]["anchor"]["mean"] == 2.9e6 and summary["wave_elevation"]["hs"] == 2.83
    assert json.loads((out / "summary.json").read_text()) == summary
    with xr.open_dataset(out / "timeseries.nc", engine="h5netcdf") as dataset:  # netCDF4 by default
        assert list(dataset["dof"].values) == list(DOFS)
        assert dataset["displacement"].dims == ("time", "dof")
        assert dataset.attrs["case"] == "paper-A"
        assert dataset["time"].attrs["units"] == "s"
    assert load_case(out / "case.toml") == load_case("paper-A")
    for name in ("time_histories.png", "time_histories_window.png", "tension_histories.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"


# --- periods -------------------------------------------------------------------------------


def test_periods_table_and_json(fake_core: Any, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["periods"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].split() == ["instant", "method", *DOFS]
    assert lines[2].split() == ["t", "=", "0", "diagonal", "111.11", "111.12", "22.22", "33.33", "33.34", "44.44"]
    assert lines[5].startswith("steady state  eigen")
    assert len(fake_core.steady) == 1 and fake_core.steady[0] is not None  # the run is reused

    assert cli.main(["periods", "--json"]) == 0
    periods = json.loads(capsys.readouterr().out)
    assert set(periods) == {"t0", "steady", "modes"}
    assert periods["modes"]["pitch"] == {dof: float(dof == "pitch") for dof in DOFS}
    assert periods["t0"]["diagonal"] == dict(zip(DOFS, [111.11, 111.12, 22.22, 33.33, 33.34, 44.44], strict=True))
    assert periods["steady"]["eigen"]["yaw"] == 6.5


# --- dispatch ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "module", "status"),
    [
        (["sweep", "s.toml", "--threads", "2"], "spardyn.sweeps", 0),
        (["sweep", "s.toml"], "spardyn.sweeps", 3),
    ],
)
def test_sweep_dispatch(
    argv: list[str], module: str, status: int | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    seen = []
    fake = types.ModuleType(module)
    fake.main = lambda args: seen.append(args) or status  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, module, fake)
    assert cli.main(argv) == (status or 0)
    (args,) = seen
    assert args.command == argv[0] and args.case == ("paper-A" if argv[0] == "reproduce" else None)


# --- progress ------------------------------------------------------------------------------


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_only_on_a_terminal() -> None:
    with cli.progress_callback("x", io.StringIO()) as progress:
        assert progress is None
    terminal = _Terminal()
    with cli.progress_callback("simulating", terminal) as progress:
        assert progress is not None
        for fraction in (0.0, 0.25, 0.2, 1.0, 1.5):  # going back or past the end is harmless
            time.sleep(0.11)  # tqdm redraws at most every 0.1 s
            progress(fraction)
    drawn = terminal.getvalue()
    assert "simulating:  25%" in drawn and "simulating: 100%" in drawn and "150%" not in drawn


# --- the results and figures the commands write ----------------------------------------------


def test_dataset_from_arrays_checks_shapes() -> None:
    from spardyn.errors import InputError
    from spardyn.results import dataset_from_arrays

    n = 5
    good = {
        "time": np.arange(n),
        "displacement": np.zeros((n, 6)),
        "velocity": np.zeros((n, 6)),
        "wave_elevation": np.zeros(n),
        "fairlead_tension": np.zeros((n, 3)),
        "iterations": np.ones(n, dtype=int),
    }
    dataset = dataset_from_arrays(**good, attrs={"coupled": True, "window": [1.0, 2.0], "none": None})
    assert dataset.sizes == {"time": n, "dof": 6, "line": 3}
    assert list(dataset["dof_unit"].values) == ["m", "m", "m", "rad", "rad", "rad"]
    assert dataset.attrs["coupled"] == "true" and "none" not in dataset.attrs
    for name, bad in (
        ("displacement", np.zeros((n, 5))),
        ("velocity", np.zeros((n + 1, 6))),
        ("wave_elevation", np.zeros((n, 1))),
        ("fairlead_tension", np.zeros(n)),
        ("iterations", np.ones(n - 1)),
    ):
        with pytest.raises(InputError, match=name):
            dataset_from_arrays(**{**good, name: bad})


def test_summary_table_marks_missing_values() -> None:
    from spardyn.results import summary_table

    table = summary_table({"pitch": {"max": -0.0385, "min": float("nan")}, "surge": {"max": -15.769}})
    _header, surge, pitch = table.splitlines()
    assert surge.split() == ["surge", "m", "-15.769", "-", "-", "-", "-", "-"]
    assert pitch.split() == ["pitch", "rad", "-0.0385", "-", "-", "-", "-", "-"]


def test_time_histories_overlays_variants(fake_core: Any, tmp_path: Path) -> None:
    from conftest import FakeResult
    from spardyn import plots
    from spardyn.errors import InputError

    a, b = FakeResult(load_case("paper-A")).dataset, FakeResult(load_case("paper-B")).dataset
    for compare in ((b, "B"), [(b, "B")], {"B": b}, [("B", b)]):
        figure = plots.time_histories(a, tmp_path / "f.png", window=(10.0, 30.0), compare=compare)
        surge = figure.axes[0]
        assert [line.get_label() for line in surge.get_lines()] == ["paper-A", "B"]
        assert surge.get_lines()[0].get_xdata().min() >= 10.0
    figure = plots.time_histories(a, dofs=("pitch",))
    assert len(figure.axes) == 1 and figure.axes[0].get_ylabel() == "pitch (rad)"
    with pytest.raises(InputError, match="unknown degrees of freedom"):
        plots.time_histories(a, dofs=("bob",))
    with pytest.raises(InputError):
        plots.force_excursion({})


# --- start-up ------------------------------------------------------------------------------


def test_import_leaves_scipy_signal_to_the_spectra() -> None:
    # scipy.signal was 1.6 s of `import spardyn`'s 2.4 s, which every `spardyn` command pays;
    # only the Welch spectra need it, and they import it themselves.
    code = "import sys, spardyn, spardyn.cli; print('scipy.signal' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_ctrl_c_is_one_line_and_exit_130(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    # The core stops at its next cancel check and raises KeyboardInterrupt: no traceback.
    def interrupted(args: argparse.Namespace) -> int:
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "parse_args", lambda argv: argparse.Namespace(handler=interrupted))
    assert cli.main([]) == 130
    assert capsys.readouterr().err == "spardyn: interrupted\n"
