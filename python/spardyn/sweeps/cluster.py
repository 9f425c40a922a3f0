"""A sweep run on a Dask cluster: one task per chunk of validated members, each task the
core's ensemble on a worker; a running scheduler by address, a ``distributed.Client``, or a
``LocalCluster`` started for the run."""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.errors import InputError
from spardyn.sweeps._values import _kind
from spardyn.sweeps.chunks import _blame_failures, _chunks, _Progress, _validated

if TYPE_CHECKING:
    from distributed import Client

    from spardyn.cases import Case
    from spardyn.sweeps.dataset import _Results
    from spardyn.sweeps.plan import _Plan

_TASKS_PER_THREAD = 4  # Dask chunks per worker thread, so a slow worker does not hold the end
_WORKER_WAIT_SECONDS = 60.0


def _run_chunk(cases: list[dict[str, Any]], threads: int | None, histories: bool) -> dict[str, Any]:
    """One Dask task: a chunk of native case dicts through the rayon ensemble on the worker."""
    from spardyn import _native

    return _native.ensemble(cases, threads=threads, histories=histories)


@contextlib.contextmanager
def _dask_client(dask: Any) -> Iterator[Client]:
    """The client for ``dask``: a ``distributed.Client`` as is, ``"local"`` a LocalCluster for
    this run, any other string a scheduler address. What this opens, it closes."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise InputError(
            'sweep: dask needs the distributed package: pip install "spardyn[dask]" (or "dask[distributed]")'
        ) from None
    if isinstance(dask, Client):
        yield dask
    elif dask == "local":
        # Port 0: the scheduler's HTTP server on any free port, as 8787 may be taken.
        options = {"processes": True, "dashboard_address": ":0", "scheduler_kwargs": {"dashboard": False}}
        with LocalCluster(**options) as cluster, Client(cluster) as client:
            yield client
    elif isinstance(dask, str) and dask.strip():
        from distributed.comm import get_address_host_port, parse_address

        address = dask.strip()
        try:
            # A malformed address fails here: a Client half-built on it hangs the interpreter's
            # exit for a minute in its destructor.
            if parse_address(address)[0] != "inproc":
                get_address_host_port(address)
            # Not the default client: the sweep submits to it directly, and a default one that
            # fails to start would leave dask's global scheduler set to a client that is not there.
            client = Client(address, set_as_default=False)
        except (ValueError, OSError) as error:  # a malformed address, no scheduler there
            raise InputError(f"sweep: no Dask scheduler at {address!r}: {error}") from None
        with client:
            yield client
    else:
        raise InputError(f'sweep: dask must be a scheduler address, "local" or a distributed.Client, got {_kind(dask)}')


def _run_dask(
    base: Case,
    plan: _Plan,
    results: _Results,
    threads: int | None,
    chunk_size: int | None,
    progress: _Progress,
    dask: Any,
) -> dict[str, Any]:
    from distributed import as_completed

    with _dask_client(dask) as client:
        if not client.nthreads():  # a cluster just started: its workers may still be joining
            try:
                client.wait_for_workers(1, timeout=_WORKER_WAIT_SECONDS)
            except TimeoutError:
                raise InputError(
                    f"sweep: the Dask cluster at {client.scheduler.address} has no workers "
                    f"(waited {_WORKER_WAIT_SECONDS:g} s)"
                ) from None
        worker_threads = sum(client.nthreads().values())
        count = len(plan.overrides)
        size = chunk_size or max(1, math.ceil(count / (_TASKS_PER_THREAD * worker_threads)))
        # Each task's ensemble runs on one thread unless told otherwise: the worker's threads
        # already run tasks side by side.
        per_task = threads or 1
        in_flight = 2 * worker_threads  # bounds what waits on the scheduler, and client memory
        pending: dict[Any, tuple[np.ndarray, int]] = {}
        finished = as_completed()
        done = 0

        def collect(future: Any) -> None:
            nonlocal done
            indices, sent = pending.pop(future)
            result = future.result()
            results.add(indices, result)
            _blame_failures(base, plan, results, indices, result)
            done += sent
            progress.set(done)

        try:
            for members in _chunks(count, size):
                natives, indices = _validated(base, plan, members, results)
                done += len(members) - len(natives)
                progress.set(done)
                if not natives:
                    continue
                future = client.submit(_run_chunk, natives, per_task, results.histories, pure=False)
                pending[future] = (indices, len(natives))
                finished.add(future)
                while len(pending) >= in_flight:
                    collect(next(finished))
            for future in finished:
                collect(future)
        finally:
            if pending:
                client.cancel(list(pending))
        return {
            "threads": worker_threads * per_task,
            "dask_scheduler": str(client.scheduler.address),
            "dask_workers": len(client.nthreads()),
            "chunk_size": size,
        }
