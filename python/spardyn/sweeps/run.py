"""``spardyn.sweep``: a sweep described in Python, planned, run here or on Dask, and returned as
one dataset."""

from __future__ import annotations

import contextlib
import json
import os
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.cases import Case, line_count, load_case
from spardyn.cases._fields import _kind
from spardyn.errors import CaseError, InputError
from spardyn.sweeps._values import _Cluster, _positive, _SpecError
from spardyn.sweeps.chunks import _blame_failures, _Progress
from spardyn.sweeps.dataset import _Results
from spardyn.sweeps.journal import Journal
from spardyn.sweeps.local import _local_chunk, _run_local
from spardyn.sweeps.plan import _Plan, _plan

if TYPE_CHECKING:
    import xarray as xr
    from distributed import Client


def _as_case(base_case: Case | str | os.PathLike[str]) -> Case:
    if isinstance(base_case, Case):
        return base_case
    if isinstance(base_case, str):
        return load_case(base_case)
    if isinstance(base_case, os.PathLike):
        return load_case(Path(base_case))
    raise InputError(f"sweep: base_case must be a Case, a shipped case name or a path, got {_kind(base_case)}")


def sweep(
    base_case: Case | str | os.PathLike[str],
    grid: Mapping[str, Sequence[Any]] | None = None,
    members: Sequence[Mapping[str, Any] | Sequence[str]] | None = None,
    random: Mapping[str, Any] | None = None,
    *,
    threads: int | None = None,
    histories: bool = False,
    dask: str | Client | None = None,
    chunk_size: int | None = None,
    progress: bool | Callable[[float], None] = False,
    connect_timeout: float | None = None,
    worker_timeout: float | None = None,
    journal: str | os.PathLike[str] | None = None,
    resume: bool = False,
    instruction_set: str | None = None,
) -> xr.Dataset:
    """Run every member of a sweep and return the labelled results.

    Parameters
    ----------
    base_case:
        A :class:`~spardyn.cases.Case`, a shipped case name or the path of a case file.
    grid, members, random:
        Exactly one: ``{path: [values]}`` (full factorial, one dimension per parameter), a list
        of override mappings (or of ``"path=VALUE"`` lists) along ``member``, or
        ``{"count": n, "seed": s, "parameters": {path: [low, high]}}`` (uniform samples along
        ``member``; ``"method": "lhs"`` or ``"sobol"`` and distribution tables as parameters:
        :mod:`spardyn.sweeps.sampling`). See the module documentation.
    threads:
        Locally, the rayon threads (``None``: all cores). On Dask, the ensemble threads of each
        task (``None``: 1, as each worker thread runs a task).
    histories:
        Also return ``displacement`` (..., time, dof), m and rad. Needs memory for every step of
        every member.
    dask:
        ``None`` runs here; ``"local"`` starts a ``distributed.LocalCluster`` for the run;
        another string is the address of a running scheduler; or a ``distributed.Client``.
        The result is the same dataset, bit for bit, as the local run's.
    chunk_size:
        Members per ensemble call (one Dask task each). Default: 1024 locally; on Dask each
        task a quarter of the members still to send per worker thread (at most 1024), so the
        tasks shrink to single members at the end and no thread waits on another's last one.
    progress:
        ``True`` draws a progress bar on stderr; a callable gets the fraction of members done.
    connect_timeout:
        With a scheduler address, the seconds to reach it (``None``: 5) before
        :class:`~spardyn.errors.ClusterError`.
    worker_timeout:
        On Dask, the seconds the sweep waits while the cluster has no worker (before the first
        joins, or after all are lost; ``None``: 60) before :class:`~spardyn.errors.ClusterError`.
        A worker lost while others remain costs nothing: its tasks run again elsewhere.
    journal:
        A directory where each finished chunk is kept as it comes back
        (:mod:`spardyn.sweeps.journal`; ``spardyn sweep --out FILE`` uses ``FILE.journal``).
        Started afresh unless ``resume``. Locally the chunks are then 32 members a thread.
    resume:
        With ``journal``: take the chunks it kept (of this same sweep, else
        :class:`~spardyn.errors.InputError`) and compute only the other members. The dataset
        is the uninterrupted run's, value for value.
    instruction_set:
        The hot loops' build every member runs, ``"baseline"``, ``"avx2"`` or ``"avx512"``, as
        :func:`spardyn.simulate`'s; ``None``: the default (:data:`spardyn.instruction_set`
        here; on Dask each worker's own). Locally it is checked before any member runs. The
        dataset's ``instruction_set`` attribute names the build that ran.

    Returns
    -------
    xarray.Dataset
        Variables ``<dof>_<stat>``, ``tension_max``/``tension_min`` (N, ``line`` dimension),
        ``mean_iterations``, ``status``, ``error_kind``, ``message`` and, with ``histories``,
        ``displacement``; attributes ``base_case``, ``threads``, ``instruction_set``,
        ``wall_seconds`` and more.
        A member that does not validate, or fails in the core, has status ``"failed"``, its
        error and NaN numbers; the others are unaffected.

    Raises
    ------
    CaseError
        A bad sweep description (no or several member kinds, an empty grid axis, a parameter
        the base case does not have, a bad random range) or a base case that does not load.
    InputError
        ``threads`` (1 to 1024) or ``chunk_size`` (1 to 1e6) not a whole number in range; a bad
        ``dask`` value, or a timeout that is not a number of seconds > 0; an
        ``instruction_set`` of no build, or of one the processor lacks.
    ClusterError
        No scheduler at the address within ``connect_timeout``, or no workers for
        ``worker_timeout`` (an ``InputError`` too).
    """
    start = time.perf_counter()
    base = _as_case(base_case)
    threads = _positive("threads", threads)
    chunk_size = _positive("chunk_size", chunk_size)
    cluster = _Cluster.of(dask, connect_timeout, worker_timeout)
    try:
        plan = _plan(base, grid, members, random)
    except _SpecError as error:
        raise CaseError("sweep()", error.field, error.reason) from None
    return _execute(
        base, plan, threads, bool(histories), cluster, chunk_size, progress, start, {}, journal, resume, instruction_set
    )


def _opened_journal(
    path: str | os.PathLike[str],
    resume: bool,
    base: Case,
    plan: _Plan,
    histories: bool,
    instruction_set: str | None,
) -> Journal:
    from spardyn import _native

    version = str(getattr(_native, "__version__", ""))
    return Journal.open(
        path,
        base_toml=base.to_toml(),
        overrides=plan.overrides,
        histories=histories,
        version=version,
        resume=resume,
        instruction_set=instruction_set,
    )


def _build(instruction_set: str | None, local: bool) -> str:
    """The hot loops' build ``instruction_set`` names (``None``: the default). Locally it is
    checked now, before any member runs (:func:`~spardyn.simulation.check_instruction_set`); on
    Dask each worker checks it against its own processor."""
    from spardyn import _native
    from spardyn.simulation import check_instruction_set

    if local or not isinstance(instruction_set, (str, type(None))):  # a wrong type: refused here too
        return check_instruction_set(instruction_set)
    return instruction_set or str(_native.instruction_set)


def _replayed(journal: Journal, base: Case, plan: _Plan, results: _Results) -> np.ndarray:
    """The chunks ``journal`` kept, taken into ``results`` as when they were computed; returns
    the members still to run."""
    done = np.zeros(len(plan.overrides), dtype=bool)
    for indices, result in journal.chunks():
        if not (len(indices) and 0 <= indices.min() and indices.max() < len(done)):
            continue  # not this sweep's members (the fingerprint matched): computed again
        results.add(indices, result)
        _blame_failures(base, plan, results, indices, result)
        done[indices] = True
    return np.flatnonzero(~done)


@contextlib.contextmanager
def _callback(
    progress: bool | Callable[[float], None], total: int, name: str
) -> Iterator[Callable[[float], None] | None]:
    """``progress`` as a callable (or ``None``): ``True`` draws the command line's bar on stderr."""
    if callable(progress) or not progress:
        yield progress if callable(progress) else None
        return
    from spardyn.sweeps.cli import member_bar

    with member_bar(total, f"sweep of {name}") as bar:
        yield bar


def _execute(
    base: Case,
    plan: _Plan,
    threads: int | None,
    histories: bool,
    cluster: _Cluster | None,
    chunk_size: int | None,
    progress: bool | Callable[[float], None],
    start: float,
    extra_attrs: Mapping[str, Any],
    journal: str | os.PathLike[str] | None = None,
    resume: bool = False,
    instruction_set: str | None = None,
) -> xr.Dataset:
    from spardyn import _native

    build = _build(instruction_set, cluster is None)
    count = len(plan.overrides)
    results = _Results(count, line_count(base.data), histories)
    todo = np.arange(count, dtype=np.intp)
    if journal is not None:
        kept = _opened_journal(journal, resume, base, plan, histories, instruction_set)
        todo = _replayed(kept, base, plan, results)
        results.journal = kept
    with _callback(progress, count, base.name) as callback:
        counted = _Progress(callback, count)
        counted.set(count - len(todo))
        if cluster is None:
            size = chunk_size or _local_chunk(threads, journal is not None)
            run = _run_local(base, plan, results, threads, size, counted, todo, instruction_set)
        else:
            from spardyn.sweeps.cluster import _run_dask

            run = _run_dask(base, plan, results, threads, chunk_size, counted, cluster, todo, instruction_set)

    failed = int(np.count_nonzero(results.status != "ok"))
    attrs: dict[str, Any] = {
        "title": f"spardyn sweep of {base.name}",
        "base_case": base.name,
        "base_case_source": base.source,
        "base_case_toml": base.to_toml(),
        "sweep_kind": plan.kind,
        "parameters": json.dumps(plan.parameters),
        **plan.attrs,
        "members": count,
        "failed": failed,
        "warned": int(np.count_nonzero(results.warning != "")),
        "histories": int(histories),
        "spardyn_version": str(getattr(_native, "__version__", "")),
        # The builds the members ran (several only on a Dask cluster of unlike workers left to
        # their defaults); with no member in the core, the one asked for.
        "instruction_set": ", ".join(sorted(results.instruction_sets)) or build,
        **extra_attrs,
        **run,
        "wall_seconds": time.perf_counter() - start,
    }
    return results.dataset(plan, attrs)
