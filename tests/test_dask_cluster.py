"""Sweeps on a Dask cluster as users run one: ``dask scheduler`` and ``dask worker`` started as
separate processes on 127.0.0.1, the sweep given the scheduler's address (the command line and
``spardyn.sweep``), workers killed under it, and addresses where no scheduler listens.

Every process started here is stopped at the end of its test, and every wait is bounded.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator

import pytest

from spardyn.cases import load_case
from spardyn.errors import ClusterError, InputError
from spardyn.sweeps import sweep
from subprocesses import python_env
from test_dask import assert_same  # the same comparison as on a LocalCluster

distributed = pytest.importorskip("distributed")

pytestmark = pytest.mark.timeout(240)

# Waves of paper-A's own 3,600 s records (0.3 s a member on this machine): long enough that a
# worker is killed while tasks are still queued.
WAVES = [{"waves.height": 3.0 + 0.25 * index, "waves.period": 10.0 + 0.3 * index} for index in range(16)]
START_SECONDS = 60.0  # the longest a scheduler or worker may take to start on a loaded machine


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


class Cluster:
    """``dask scheduler`` and ``dask worker`` processes (one thread each, no nanny, so killing a
    worker's process kills the worker)."""

    def __init__(self, workers: int) -> None:
        self.address = f"tcp://127.0.0.1:{free_port()}"
        self.processes: list[subprocess.Popen[bytes]] = []
        port = self.address.rsplit(":", 1)[1]
        self.scheduler = self._start("scheduler", "--host", "127.0.0.1", "--port", port, "--no-dashboard")
        self.workers = [
            self._start("worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", f"w{n}")
            for n in range(workers)
        ]
        self.wait_for_workers(workers)

    def _start(self, *command: str) -> subprocess.Popen[bytes]:
        process = subprocess.Popen(
            [sys.executable, "-m", "dask", *command],
            env=python_env(),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            start_new_session=True,
        )
        self.processes.append(process)
        return process

    def workers_seen(self) -> int:
        with distributed.Client(self.address, set_as_default=False, timeout=START_SECONDS) as client:
            return len(client.nthreads())

    def wait_for_workers(self, count: int) -> None:
        deadline = time.monotonic() + START_SECONDS
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError, TimeoutError):
                if self.workers_seen() == count:
                    return
            time.sleep(0.2)
        raise AssertionError(f"the cluster at {self.address} has not {count} workers after {START_SECONDS:g} s")

    def kill(self, process: subprocess.Popen[bytes]) -> None:
        with contextlib.suppress(ProcessLookupError):
            os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=30)

    def close(self) -> None:
        """The workers first, then the scheduler (a worker whose scheduler has gone retries)."""
        for group in (self.workers, [self.scheduler]):
            for process in group:
                if process.poll() is None:
                    process.terminate()
            for process in group:
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.kill(process)


@pytest.fixture
def cluster() -> Iterator[Cluster]:
    running = Cluster(workers=2)
    try:
        yield running
    finally:
        running.close()


@pytest.fixture(scope="module")
def base():
    return load_case("paper-A")


@pytest.fixture(scope="module")
def local(base):
    return sweep(base, members=WAVES, threads=2)


def test_the_command_by_address_equals_the_local_run(cluster, local, tmp_path):
    xr = pytest.importorskip("xarray")
    spec = tmp_path / "spec.toml"
    lines = [f'{{ "waves.height" = {m["waves.height"]!r}, "waves.period" = {m["waves.period"]!r} }}' for m in WAVES]
    spec.write_text('base = "paper-A"\nmembers = [\n' + ",\n".join(lines) + ",\n]\n", encoding="utf-8")
    out = tmp_path / "sweep.nc"
    command = [sys.executable, "-m", "spardyn.cli", "sweep", str(spec), "--dask", cluster.address, "--out", str(out)]
    finished = subprocess.run(command, env=python_env(), capture_output=True, text=True, check=False, timeout=180)
    assert finished.returncode == 0, finished.stderr
    assert "on 2 threads" in finished.stdout
    with xr.open_dataset(out) as remote:
        remote.load()
        assert remote.attrs["dask_scheduler"] == cluster.address and remote.attrs["dask_workers"] == 2
        assert_same(local, remote)
    assert not (tmp_path / "sweep.nc.journal").exists()
    # Resumed on the cluster from a journal that lost half its chunks: the same result again.
    journal = tmp_path / "journal"
    sweep(load_case("paper-A"), members=WAVES, dask=cluster.address, chunk_size=2, journal=journal)
    chunks = sorted(journal.glob("chunk-*.npz"))
    assert len(chunks) == 8
    for lost in chunks[::2]:
        lost.unlink()
    resumed = sweep(load_case("paper-A"), members=WAVES, dask=cluster.address, journal=journal, resume=True)
    assert len(list(journal.glob("chunk-*.npz"))) > 4  # the lost members computed, and kept
    assert_same(local, resumed)


def test_a_worker_killed_mid_sweep_changes_nothing(cluster, base, local):
    killed: list[float] = []

    def progress(fraction: float) -> None:
        if not killed and 0.0 < fraction < 1.0:  # the first chunk back; the others queued
            cluster.kill(cluster.workers[0])
            killed.append(fraction)

    remote = sweep(base, members=WAVES, dask=cluster.address, chunk_size=1, progress=progress)
    assert killed and killed[0] < 0.5, killed
    assert remote.attrs["dask_workers"] == 1
    assert (remote["status"] == "ok").all()
    assert_same(local, remote)


def test_losing_every_worker_fails_after_the_worker_timeout(cluster, base):
    lost: list[float] = []

    def progress(fraction: float) -> None:
        if not lost and fraction > 0.0:
            for worker in cluster.workers:
                cluster.kill(worker)
            lost.append(time.monotonic())

    with pytest.raises(ClusterError, match=r"has had no workers for 2 s \(\d+ of 16 members done\)"):
        sweep(base, members=WAVES, dask=cluster.address, chunk_size=1, progress=progress, worker_timeout=2.0)
    assert lost
    waited = time.monotonic() - lost[0]
    assert 2.0 <= waited < 30.0, waited


def test_a_scheduler_without_workers_fails_after_the_worker_timeout(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0, 5.0]\n', encoding="utf-8")
    empty = Cluster(workers=0)
    try:
        command = [sys.executable, "-m", "spardyn.cli", "sweep", str(spec), "--dask", empty.address]
        finished = subprocess.run(
            [*command, "--worker-timeout", "1.5"],
            env=python_env(),
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
    finally:
        empty.close()
    assert finished.returncode == 2, finished.stderr
    assert f"the Dask cluster at {empty.address} has had no workers for 1.5 s (0 of 2 members done)" in finished.stderr
    assert "Traceback" not in finished.stderr


def test_losing_the_scheduler_fails_at_once(cluster, base):
    lost: list[float] = []

    def progress(fraction: float) -> None:
        if not lost and fraction > 0.0:
            cluster.kill(cluster.scheduler)
            lost.append(time.monotonic())

    with pytest.raises(
        ClusterError, match=r"lost the Dask scheduler at tcp://127\.0\.0\.1:\d+ \(\d+ of 16 members done\)"
    ):
        sweep(base, members=WAVES, dask=cluster.address, chunk_size=1, progress=progress)
    assert lost and time.monotonic() - lost[0] < 30.0


def test_nothing_listening_fails_within_the_connect_timeout(base):
    start = time.monotonic()
    with pytest.raises(ClusterError, match=r"no Dask scheduler at 'tcp://127\.0\.0\.1:\d+' \(connect timeout 1 s\)"):
        sweep(base, members=[{}], dask=f"tcp://127.0.0.1:{free_port()}", connect_timeout=1.0)
    assert time.monotonic() - start < 20.0


@pytest.mark.parametrize(
    ("address", "message"),
    [
        ("tcp://127.0.0.1:99999", "port 99999 is not in 1 to 65535"),
        ("tcp://127.0.0.1", "missing port number"),
        ("inproc://nothing", "no such scheduler in this process"),
    ],
)
def test_an_address_without_a_scheduler_fails_and_the_command_exits(tmp_path, address, message):
    # inproc://nothing used to fail, then hang the interpreter's exit for a minute.
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0]\n', encoding="utf-8")
    command = [sys.executable, "-m", "spardyn.cli", "sweep", str(spec), "--dask", address]
    start = time.monotonic()
    finished = subprocess.run(command, env=python_env(), capture_output=True, text=True, check=False, timeout=60)
    assert finished.returncode == 2, finished.stderr
    assert finished.stderr.startswith(f"spardyn: error: sweep: no Dask scheduler at '{address}'")
    assert message in finished.stderr and "Traceback" not in finished.stderr
    assert time.monotonic() - start < 30.0


@pytest.mark.parametrize("value", [0.0, -1.0, float("nan"), float("inf"), "5", True])
def test_a_timeout_must_be_seconds(base, value):
    for name in ("connect_timeout", "worker_timeout"):
        with pytest.raises(InputError, match=f"{name} must be a number of seconds > 0"):
            sweep(base, members=[{}], dask="tcp://127.0.0.1:1", **{name: value})


def test_the_timeouts_from_the_spec_and_the_command_line(tmp_path, base):
    spec = tmp_path / "spec.toml"
    spec.write_text(
        'base = "paper-A"\n[grid]\n"waves.height" = [3.0]\n[options]\nconnect_timeout = 1.5\nworker_timeout = 7\n',
        encoding="utf-8",
    )
    from spardyn.sweeps import load_sweep_spec

    loaded = load_sweep_spec(spec)
    assert (loaded.connect_timeout, loaded.worker_timeout) == (1.5, 7)
    port = free_port()
    with pytest.raises(ClusterError, match=r"connect timeout 1\.5 s"):
        loaded.run(dask=f"tcp://127.0.0.1:{port}")
    command = [sys.executable, "-m", "spardyn.cli", "sweep", str(spec), "--dask", f"tcp://127.0.0.1:{port}"]
    finished = subprocess.run(
        [*command, "--connect-timeout", "0.5"],
        env=python_env(),
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    assert finished.returncode == 2 and "connect timeout 0.5 s" in finished.stderr, finished.stderr
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0]\n[options]\nworker_timeout = 0\n', "utf-8")
    from spardyn.errors import CaseError

    with pytest.raises(CaseError, match="options.worker_timeout: must be a number of seconds > 0, got 0"):
        load_sweep_spec(spec)
