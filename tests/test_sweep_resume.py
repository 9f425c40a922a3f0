"""Sweeps that survive their own crash: ``spardyn sweep --out FILE`` keeps each finished chunk in
``FILE.journal`` as it goes; a run killed with SIGKILL is resumed with ``--resume``, computes only
the members missing and writes the uninterrupted run's dataset."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from spardyn import _native
from spardyn.cases import load_case
from spardyn.errors import InputError
from spardyn.sweeps import load_sweep_spec, sweep
from spardyn.sweeps.journal import journal_path, kept_members
from subprocesses import python_env

pytestmark = pytest.mark.timeout(300)

# 600 s records of paper-A: about 0.05 s a member, so a sweep of 24 is killed well before its end.
DURATION = "simulation.duration=600"
SPEC = """\
base = "paper-A"
[grid]
"waves.height" = [3.0, 4.0, 5.0, 6.0]
"waves.period" = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0]
[options]
threads = 1
chunk_size = 1
"""


def assert_identical(first: xr.Dataset, second: xr.Dataset) -> None:
    """Every variable, coordinate and attribute equal, bit for bit (NaN equal to NaN), but the
    run's own ``wall_seconds`` and ``history``."""
    assert set(first.variables) == set(second.variables)
    for name in first.variables:
        a, b = first[name], second[name]
        assert a.dims == b.dims and a.attrs == b.attrs, name
        assert np.array_equal(a.values, b.values, equal_nan=a.dtype.kind == "f"), name
    skip = {"wall_seconds", "history"}  # history: the command that wrote the file, stamped
    assert {k: v for k, v in first.attrs.items() if k not in skip} == {
        k: v for k, v in second.attrs.items() if k not in skip
    }


def spardyn(*arguments: str) -> subprocess.Popen[str]:
    env = python_env()
    command = [sys.executable, "-m", "spardyn.cli", *arguments]
    return subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def chunks(journal: Path) -> list[Path]:
    return sorted(journal.glob("chunk-*.npz"))


def test_a_sweep_killed_mid_run_resumes_to_the_uninterrupted_result(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC, encoding="utf-8")
    out = tmp_path / "sweep.nc"
    journal = journal_path(out)
    assert journal == tmp_path / "sweep.nc.journal"

    running = spardyn("sweep", str(spec), "--set", DURATION, "--out", str(out))
    deadline = time.monotonic() + 120
    while len(chunks(journal)) < 4 and running.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    os.kill(running.pid, signal.SIGKILL)
    running.communicate(timeout=30)
    assert running.returncode == -signal.SIGKILL, "the sweep ended before it was killed"
    kept = kept_members(journal)
    assert 4 <= kept < 24, kept
    assert not out.exists()

    resumed = spardyn("sweep", str(spec), "--set", DURATION, "--out", str(out), "--resume", "--json")
    _stdout, stderr = resumed.communicate(timeout=240)
    assert resumed.returncode == 0, stderr
    assert f"resuming from {journal}: {kept} members kept" in stderr
    assert not journal.exists()  # removed once the output is written
    assert {path.name for path in tmp_path.iterdir()} == {"spec.toml", "sweep.nc"}  # no partial left

    loaded = load_sweep_spec(spec)
    uninterrupted = loaded.with_base(load_case("paper-A", [DURATION])).run()
    with xr.open_dataset(out) as written:
        written.load()
    assert (written["status"] == "ok").all()
    assert_identical(uninterrupted, written)


def test_resume_computes_only_what_the_journal_lacks(tmp_path, monkeypatch):
    base = load_case("paper-A", {"simulation.duration": 300.0})
    grid = {"waves.height": [3.0, 4.0, 5.0], "waves.period": [10.0, 12.0, 14.0, 16.0]}
    journal = tmp_path / "journal"
    first = sweep(base, grid=grid, chunk_size=2, threads=1, journal=journal)
    files = chunks(journal)
    assert len(files) == 6 and kept_members(journal) == 12
    for lost in files[1::2]:  # three chunks of two members lost
        lost.unlink()
    (journal / "chunk-0-99.npz").write_bytes(b"PK\x03\x04 cut short")  # a torn file: ignored

    computed: list[int] = []
    ensemble = _native.ensemble

    def counting(cases, **options):
        computed.append(len(cases))
        return ensemble(cases, **options)

    monkeypatch.setattr(_native, "ensemble", counting)
    again = sweep(base, grid=grid, chunk_size=2, threads=1, journal=journal, resume=True)
    assert sum(computed) == 6
    assert_identical(first, again)
    computed.clear()
    # Without resume the journal starts afresh, and everything is computed.
    sweep(base, grid=grid, chunk_size=4, threads=1, journal=journal)
    assert sum(computed) == 12 and kept_members(journal) == 12


def test_a_journal_of_another_sweep_is_refused(tmp_path):
    base = load_case("paper-A", {"simulation.duration": 300.0})
    journal = tmp_path / "journal"
    sweep(base, grid={"waves.height": [3.0]}, journal=journal)
    with pytest.raises(InputError, match="is of another sweep"):
        sweep(base, grid={"waves.height": [4.0]}, journal=journal, resume=True)
    with pytest.raises(InputError, match="is of another sweep"):
        sweep(base.with_overrides({"damping.ratio": 0.02}), grid={"waves.height": [3.0]}, journal=journal, resume=True)
    # Another build: its last bits differ, so its chunks are not this sweep's.
    first = sweep(base, grid={"waves.height": [3.0]}, journal=journal, instruction_set="baseline")
    assert first.attrs["instruction_set"] == "baseline"
    with pytest.raises(InputError, match="is of another sweep"):
        sweep(base, grid={"waves.height": [3.0]}, journal=journal, resume=True)
    again = sweep(base, grid={"waves.height": [3.0]}, journal=journal, resume=True, instruction_set="baseline")
    assert_identical(first, again)  # its build too, read back from the journal
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="not a sweep journal"):
        sweep(base, grid={"waves.height": [3.0]}, journal=tmp_path / "plain", resume=True)
    with pytest.raises(InputError, match="exists and is not a sweep journal"):
        sweep(base, grid={"waves.height": [3.0]}, journal=tmp_path / "plain")
    assert (tmp_path / "plain" / "notes.txt").read_text() == "mine"


def test_resume_needs_out(tmp_path, capsys):
    from spardyn.cli import main

    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC, encoding="utf-8")
    assert main(["sweep", str(spec), "--resume"]) == 2
    assert "--resume: needs --out FILE.nc" in capsys.readouterr().err


def test_histories_and_failures_come_back_from_the_journal(tmp_path):
    # The time histories, a member refused in Python and one refused by the core over a key
    # (blamed on it, as a single run is) read back as they were computed.
    base = load_case("paper-A", {"simulation.duration": 120.0})
    members = [{"waves.height": 3.0}, {"waves.height": "tall"}, {"spar.mass": 1e12}, {"waves.period": 12.0}]
    journal = tmp_path / "journal"
    first = sweep(base, members=members, histories=True, chunk_size=1, journal=journal)
    assert list(first["status"].values) == ["ok", "failed", "failed", "ok"]
    for lost in chunks(journal)[:1]:
        lost.unlink()
    again = sweep(base, members=members, histories=True, chunk_size=1, journal=journal, resume=True)
    assert_identical(first, again)
    assert again["message"].values[2] == first["message"].values[2] != ""
