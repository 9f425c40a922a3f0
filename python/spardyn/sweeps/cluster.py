"""A sweep run on a Dask cluster: one task per chunk of validated members, each task the
core's ensemble on a worker; a running scheduler by address, a ``distributed.Client``, or a
``LocalCluster`` started for the run."""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Iterator
from concurrent.futures import CancelledError
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.cases._fields import _kind
from spardyn.errors import ClusterError, InputError
from spardyn.sweeps._values import _Cluster
from spardyn.sweeps.chunks import _chunks, _collected, _guided_chunks, _Progress, _validated

if TYPE_CHECKING:
    from distributed import Client

    from spardyn.cases import Case
    from spardyn.sweeps.dataset import _Results
    from spardyn.sweeps.plan import _Plan

# The first task of a sweep holds 1 / (4 x worker threads) of its members, each next one as much
# of those left (at most 1024 members: a few MB of case dicts), down to single members at the end.
_TASKS_PER_THREAD = 4
_LARGEST_TASK = 1024
_POLL_SECONDS = 0.5  # how often a sweep waiting on its tasks checks that the cluster has workers


def _run_chunk(
    cases: list[dict[str, Any]], threads: int | None, histories: bool, instruction_set: str | None = None
) -> dict[str, Any]:
    """One Dask task: a chunk of native case dicts through the rayon ensemble on the worker, on
    the hot loops' build ``instruction_set`` (``None``: the worker's default, its own
    ``SPARDYN_ISA`` or the best its processor has)."""
    from spardyn import _native

    return _native.ensemble(cases, threads=threads, histories=histories, instruction_set=instruction_set)


def _checked_address(address: str) -> str:
    """A scheduler address that can be tried: well formed, a port in range, and for
    ``inproc://`` a scheduler in this process (a ``Client`` half-built on anything else hangs
    the interpreter's exit in its destructor)."""
    from distributed.comm import get_address_host_port, parse_address
    from distributed.comm.inproc import global_manager

    try:
        scheme, location = parse_address(address)
    except ValueError as error:
        raise InputError(f"sweep: no Dask scheduler at {address!r}: {error}") from None
    if scheme == "inproc":
        try:
            listening = global_manager.get_listener_for(location) is not None
        except ValueError:  # not an address of this process
            listening = False
        if not listening:
            raise ClusterError(f"sweep: no Dask scheduler at {address!r}: no such scheduler in this process")
        return address
    try:
        port = get_address_host_port(address)[1]
    except ValueError as error:
        raise InputError(f"sweep: no Dask scheduler at {address!r}: {error}") from None
    if not 1 <= port <= 65535:
        raise InputError(f"sweep: no Dask scheduler at {address!r}: port {port} is not in 1 to 65535")
    return address


@contextlib.contextmanager
def _dask_client(cluster: _Cluster) -> Iterator[Client]:
    """The client for ``cluster.dask``: a ``distributed.Client`` as is, ``"local"`` a
    LocalCluster for this run, any other string a scheduler address, reached within
    ``cluster.connect_timeout``. What this opens, it closes."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise InputError(
            'sweep: dask needs the distributed package: pip install "spardyn[dask]" (or "dask[distributed]")'
        ) from None
    dask = cluster.dask
    if isinstance(dask, Client):
        yield dask
    elif dask == "local":
        # Port 0: the scheduler's HTTP server on any free port, as 8787 may be taken.
        options = {"processes": True, "dashboard_address": ":0", "scheduler_kwargs": {"dashboard": False}}
        with LocalCluster(**options) as local, Client(local) as client:
            yield client
    elif isinstance(dask, str) and dask.strip():
        address = _checked_address(dask.strip())
        try:
            # Not the default client: the sweep submits to it directly, and a default one that
            # fails to start would leave dask's global scheduler set to a client that is not there.
            client = Client(address, set_as_default=False, timeout=cluster.connect_timeout)
        except (OSError, TimeoutError) as error:  # nothing listening, or not a scheduler
            raise ClusterError(
                f"sweep: no Dask scheduler at {address!r} (connect timeout {cluster.connect_timeout:g} s): {error}"
            ) from None
        with client:
            yield client
    else:
        raise InputError(f'sweep: dask must be a scheduler address, "local" or a distributed.Client, got {_kind(dask)}')


class _Workers:
    """Watches that the cluster has workers: :meth:`check` raises :class:`ClusterError` once
    it has been seen without any for ``timeout`` seconds."""

    def __init__(self, client: Client, timeout: float, count: int) -> None:
        self.client = client
        self.timeout = timeout
        self.count = count
        self.lost: float | None = None  # when it was first seen without workers

    def check(self, done: int) -> None:
        if self.client.nthreads():
            self.lost = None
            return
        now = time.monotonic()
        if self.lost is None:
            self.lost = now
        elif now - self.lost >= self.timeout:
            raise ClusterError(
                f"sweep: the Dask cluster at {self.client.scheduler.address} has had no workers for "
                f"{self.timeout:g} s ({done} of {self.count} members done); start workers, or wait "
                "longer with worker_timeout (--worker-timeout)"
            )


def _run_dask(
    base: Case,
    plan: _Plan,
    results: _Results,
    threads: int | None,
    chunk_size: int | None,
    progress: _Progress,
    cluster: _Cluster,
    todo: np.ndarray,
    instruction_set: str | None = None,
) -> dict[str, Any]:
    """Run the members ``todo`` (indices; the others are done already) as Dask tasks, each on
    the hot loops' build ``instruction_set`` (:func:`_run_chunk`)."""
    from distributed import wait
    from distributed.scheduler import KilledWorker

    # The client current in this block: distributed.wait finds it there (it is not the default).
    with _dask_client(cluster) as client, client.as_current():
        count = len(plan.overrides)
        address = client.scheduler.address
        workers = _Workers(client, cluster.worker_timeout, count)
        while not client.nthreads():  # a cluster just started: its workers may still be joining
            workers.check(count - len(todo))
            time.sleep(_POLL_SECONDS)
        worker_threads = sum(client.nthreads().values())
        if chunk_size is None:
            chunks = _guided_chunks(todo, worker_threads, _TASKS_PER_THREAD, _LARGEST_TASK)
            size = min(_LARGEST_TASK, max(1, math.ceil(len(todo) / (_TASKS_PER_THREAD * worker_threads))))
        else:
            chunks, size = _chunks(todo, chunk_size), chunk_size
        # Each task's ensemble runs on one thread unless told otherwise: the worker's threads
        # already run tasks side by side.
        per_task = threads or 1
        in_flight = 2 * worker_threads  # bounds what waits on the scheduler, and client memory
        pending: dict[Any, tuple[np.ndarray, int]] = {}
        done = count - len(todo)

        def collect(most: int) -> None:
            """Wait until at most ``most`` tasks are pending, taking in those that finish."""
            nonlocal done
            while len(pending) > most:
                try:
                    finished = wait(list(pending), timeout=_POLL_SECONDS, return_when="FIRST_COMPLETED").done
                    results_of = [(future, future.result()) for future in finished]
                except TimeoutError:
                    workers.check(done)
                    continue
                except KilledWorker as error:
                    raise ClusterError(f"sweep: Dask workers died running a task: {error}") from None
                except (CancelledError, OSError) as error:  # the scheduler gone: its tasks cancelled
                    reason = str(error).strip().splitlines()[-1] if str(error).strip() else type(error).__name__
                    raise ClusterError(
                        f"sweep: lost the Dask scheduler at {address} ({done} of {count} members done): {reason}"
                    ) from None
                for future, result in results_of:
                    indices, sent = pending.pop(future)
                    _collected(base, plan, results, indices, result)
                    done += sent
                    progress.set(done)

        try:
            for members in chunks:
                natives, indices = _validated(base, plan, members, results)
                done += len(members) - len(natives)
                progress.set(done)
                if not natives:
                    continue
                future = client.submit(
                    _run_chunk, natives, per_task, results.histories, instruction_set, pure=False
                )
                pending[future] = (indices, len(natives))
                collect(in_flight - 1)
            collect(0)
        finally:
            if pending:
                client.cancel(list(pending))
        return {
            "threads": worker_threads * per_task,
            "dask_scheduler": str(client.scheduler.address),
            "dask_workers": len(client.nthreads()),
            "chunk_size": size,
        }
