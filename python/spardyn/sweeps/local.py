"""A sweep run here: chunks of members through the core's rayon ensemble on this machine's
cores (the GIL released, the same numbers on any thread count)."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.sweeps.chunks import _chunks, _collected, _Progress, _validated

if TYPE_CHECKING:
    from spardyn.cases import Case
    from spardyn.sweeps.dataset import _Results
    from spardyn.sweeps.plan import _Plan

_LOCAL_CHUNK = 1024  # members per local ensemble call: a few MB of case dicts
# With a journal, a chunk of 32 members a thread: what a crash can lose, at a cost of about 1 %
# (the threads idle at a chunk's end).
_JOURNALED_CHUNK_PER_THREAD = 32


def _local_chunk(threads: int | None, journaled: bool) -> int:
    """The default members of a local ensemble call."""
    if not journaled:
        return _LOCAL_CHUNK
    return min(_LOCAL_CHUNK, _JOURNALED_CHUNK_PER_THREAD * (threads or _available_cores()))


def _available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _run_local(
    base: Case,
    plan: _Plan,
    results: _Results,
    threads: int | None,
    chunk_size: int,
    progress: _Progress,
    todo: np.ndarray,
    instruction_set: str | None = None,
) -> dict[str, Any]:
    """Run the members ``todo`` (indices; the others are done already) in chunks, each on the
    hot loops' build ``instruction_set`` (``None``: this process's default)."""
    from spardyn import _native

    done = len(plan.overrides) - len(todo)
    for members in _chunks(todo, chunk_size):
        natives, indices = _validated(base, plan, members, results)
        done += len(members) - len(natives)  # failed validation: done already
        progress.set(done)
        if natives:
            report = (lambda n, d=done: progress.set(d + n)) if progress.wanted else None
            result = _native.ensemble(
                natives,
                threads=threads,
                histories=results.histories,
                progress=report,
                instruction_set=instruction_set,
            )
            _collected(base, plan, results, indices, result)
            done += len(natives)
        progress.set(done)
    used = max(results.threads) if results.threads else (threads or _available_cores())
    return {"threads": used}
