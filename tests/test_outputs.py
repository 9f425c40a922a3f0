"""Outputs that are never half-written: files written under a temporary name and renamed, the
places given with --out/--csv/--plot checked before any computing, and a run's directory that
never mixes an earlier run's files with its own."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import xarray as xr

from spardyn import cli
from spardyn.errors import InputError
from spardyn.outputs import check_directory, check_file, replacing
from subprocesses import python_env


def test_replacing_leaves_the_earlier_file_when_the_writer_fails(tmp_path):
    path = tmp_path / "timeseries.nc"
    path.write_text("earlier, complete")
    with pytest.raises(OSError, match="disk full"), replacing(path) as partial:
        assert partial.parent == tmp_path and partial.suffix == ".nc" and partial.name.startswith(".")
        partial.write_text("half")
        raise OSError("disk full")
    assert path.read_text() == "earlier, complete"
    assert sorted(tmp_path.iterdir()) == [path]
    with replacing(path) as partial:
        partial.write_text("new")
    assert path.read_text() == "new" and sorted(tmp_path.iterdir()) == [path]


def test_a_killed_writers_temporary_file_is_removed_by_the_next(tmp_path):
    path = tmp_path / "sweep.nc"
    dead = subprocess.Popen([sys.executable, "-c", ""])
    dead.wait()
    left = tmp_path / f".sweep.partial-{dead.pid}.nc"  # what SIGKILL mid-write leaves
    left.write_bytes(b"")
    alive = tmp_path / f".sweep.partial-{os.getppid()}.nc"  # a writer still at work
    alive.write_bytes(b"")
    with replacing(path) as partial:
        partial.write_text("complete")
    assert sorted(entry.name for entry in tmp_path.iterdir()) == [alive.name, "sweep.nc"]


def test_run_out_written_file_by_file_through_a_temporary_name(fake_core: Any, tmp_path, monkeypatch, capsys):
    out = tmp_path / "run"
    assert cli.main(["run", "--out", str(out)]) == 0
    earlier = (out / "timeseries.nc").read_bytes()

    def failing(self: xr.Dataset, path: Any, **options: Any) -> None:
        Path(path).write_bytes(earlier[:100])  # cut short, as SIGKILL or a full disk would
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", failing)
    assert cli.main(["run", "--out", str(out), "--force"]) == 1
    assert "No space left on device" in capsys.readouterr().err
    assert (out / "timeseries.nc").read_bytes() == earlier  # the complete earlier file stays
    assert not [entry for entry in out.iterdir() if entry.name.startswith(".")]


def test_run_out_refuses_a_directory_that_is_not_empty(fake_core: Any, tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "rao.png").write_bytes(b"a JONSWAP run's figure")
    (out / "notes.txt").write_text("mine")
    assert cli.main(["run", "--out", str(out)]) == 2
    assert "the directory is not empty (notes.txt, rao.png); give an empty or new directory, or --force" in (
        capsys.readouterr().err
    )
    assert fake_core.simulate == []  # refused before the run
    # --force: the regular-wave run removes the stale figure it does not draw, keeps notes.txt.
    assert cli.main(["run", "--out", str(out), "--force"]) == 0
    names = {entry.name for entry in out.iterdir()}
    assert "rao.png" not in names and "notes.txt" in names and "timeseries.nc" in names


@pytest.mark.parametrize(
    ("where", "message"),
    [
        ("/proc/x", "--out /proc/x: cannot create the directory"),
        ("/proc", "--out /proc: the directory is not empty"),
        ("file", "exists and is not a directory"),
    ],
)
def test_run_out_unwritable_is_found_before_the_run(fake_core: Any, tmp_path, capsys, where, message):
    (tmp_path / "file").write_text("")
    target = where if where.startswith("/") else str(tmp_path / where)
    assert cli.main(["run", "--out", target]) == 2
    assert message in capsys.readouterr().err
    assert fake_core.simulate == []


def test_check_file(tmp_path):
    with pytest.raises(InputError, match=r"--out /proc/x\.nc: cannot write in /proc"):
        check_file("/proc/x.nc", "--out")
    with pytest.raises(InputError, match="is a directory; give a file name"):
        check_file(tmp_path, "--out")
    with pytest.raises(InputError, match="no such directory"):
        check_file(tmp_path / "missing" / "x.nc", "--out")
    assert check_file(tmp_path / "x.nc", "--out") == tmp_path / "x.nc"
    assert list(tmp_path.iterdir()) == []  # the probe is gone
    with pytest.raises(InputError, match="not a directory"):
        (tmp_path / "f").write_text("")
        check_directory(tmp_path / "f", "--out", [], force=True, ours=[])


@pytest.mark.parametrize(
    ("flag", "where", "message"),
    [
        ("--plot", "x.xyz", "cannot draw an image with its suffix .xyz; use one of"),
        ("--plot", "x", "cannot draw an image with no suffix"),
        ("--plot", "/proc/x.png", "cannot write in /proc"),
        ("--csv", "/proc/x.csv", "cannot write in /proc"),
        ("--csv", ".", "is a directory"),
    ],
)
def test_mooring_outputs_are_checked_before_the_curve(fake_core: Any, tmp_path, capsys, flag, where, message):
    target = where if where.startswith("/") or where == "." else str(tmp_path / where)
    assert cli.main(["mooring", flag, target]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"spardyn: error: {flag} ") and message in err and "Traceback" not in err
    assert fake_core.mooring == []


def test_sweep_out_is_checked_before_the_sweep(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0]\n', encoding="utf-8")
    for target, message in (("/proc/x.nc", "cannot write in /proc"), (str(tmp_path), "is a directory")):
        assert cli.main(["sweep", str(spec), "--out", target]) == 2
        assert message in capsys.readouterr().err


def test_run_out_killed_mid_write_leaves_no_truncated_file(tmp_path):
    # A real run killed as it writes: timeseries.nc is the earlier complete file, or the new one.
    from spardyn.simulation import simulate

    out = tmp_path / "run"
    out.mkdir()
    overrides = ["simulation.duration=600"]
    simulate("paper-A", overrides).dataset.to_netcdf(out / "timeseries.nc", engine="scipy")
    with xr.open_dataset(out / "timeseries.nc") as dataset:
        complete = dict(dataset.load().sizes)
    env = python_env()
    command = [sys.executable, "-m", "spardyn.cli", "run", "--set", overrides[0], "--out", str(out), "--force"]
    running = subprocess.Popen(command, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # Killed as soon as it begins to write into the directory (its temporary file appears).
    while running.poll() is None and [entry.name for entry in out.iterdir()] == ["timeseries.nc"]:
        time.sleep(0.001)
    os.kill(running.pid, signal.SIGKILL)
    running.wait(timeout=30)
    assert running.returncode == -signal.SIGKILL
    with xr.open_dataset(out / "timeseries.nc") as dataset:
        assert dict(dataset.load().sizes) == complete
