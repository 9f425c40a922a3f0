"""A sweep run here: chunks of members through the core's rayon ensemble on this machine's
cores (the GIL released, the same numbers on any thread count)."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

from spardyn.sweeps.chunks import _blame_failures, _chunks, _Progress, _validated

if TYPE_CHECKING:
    from spardyn.cases import Case
    from spardyn.sweeps.dataset import _Results
    from spardyn.sweeps.plan import _Plan

_LOCAL_CHUNK = 1024  # members per local ensemble call: a few MB of case dicts


def _available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _run_local(
    base: Case, plan: _Plan, results: _Results, threads: int | None, chunk_size: int, progress: _Progress
) -> dict[str, Any]:
    from spardyn import _native

    for members in _chunks(len(plan.overrides), chunk_size):
        natives, indices = _validated(base, plan, members, results)
        done = members.start + len(members) - len(natives)  # failed validation: done already
        progress.set(done)
        if natives:
            report = (lambda n, d=done: progress.set(d + n)) if progress.wanted else None
            result = _native.ensemble(natives, threads=threads, histories=results.histories, progress=report)
            results.add(indices, result)
            _blame_failures(base, plan, results, indices, result)
        progress.set(members.stop)
    used = max(results.threads) if results.threads else (threads or _available_cores())
    return {"threads": used}
