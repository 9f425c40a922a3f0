"""Members in chunks, as both ways of running a sweep send them: validated in Python first (a
member that does not validate never reaches the core), the core's refusals blamed on the key
that caused them, and the progress counted in members."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.errors import CaseError

if TYPE_CHECKING:
    from spardyn.cases import Case
    from spardyn.sweeps.dataset import _Results
    from spardyn.sweeps.plan import _Plan


class _Progress:
    """Members done so far, passed to ``callback`` (when given) as a fraction of ``total``."""

    def __init__(self, callback: Callable[[float], None] | None, total: int) -> None:
        self.total = max(total, 1)
        self.done = 0
        self.callback = callback

    @property
    def wanted(self) -> bool:
        return self.callback is not None

    def set(self, done: int) -> None:
        if done <= self.done:
            return
        self.done = done
        if self.callback is not None:
            self.callback(min(done / self.total, 1.0))


def _validated(
    base: Case, plan: _Plan, members: np.ndarray, results: _Results
) -> tuple[list[dict[str, Any]], np.ndarray]:
    """The native dicts of the members of ``members`` (indices) that validate, and their
    indices; the others are recorded as failed."""
    natives, indices = [], []
    for member in map(int, members):
        try:
            case = base.with_overrides(plan.overrides[member])
        except CaseError as error:
            results.fail(member, type(error).__name__, str(error))
            continue
        natives.append(case.native())
        indices.append(member)
        results.warning[member] = "; ".join(f"{w.field}: {w.reason}" for w in case.warnings)
    return natives, np.array(indices, dtype=np.intp)


def _blame_failures(base: Case, plan: _Plan, results: _Results, indices: np.ndarray, result: Mapping[str, Any]) -> None:
    """The members the core refused over one of their keys (a spar heavier than its hull
    afloat), reported as a single run reports them: a ``CaseError`` against the file or
    override that set the key (:meth:`Case.blamed`). The member's case is rebuilt for it, only
    for those."""
    for member, field, reason, involves in zip(indices, result["field"], result["reason"], result["involves"]):
        if field is None:
            continue
        blamed = base.with_overrides(plan.overrides[member]).blamed(field, reason, involves)
        if blamed is not None:
            results.fail(int(member), type(blamed).__name__, str(blamed))


def _collected(base: Case, plan: _Plan, results: _Results, indices: np.ndarray, result: Mapping[str, Any]) -> None:
    """A chunk's result taken in: kept in the sweep's journal first (when it has one), then
    in ``results``, its failures blamed."""
    if results.journal is not None:
        results.journal.add(indices, result)
    results.add(indices, result)
    _blame_failures(base, plan, results, indices, result)


def _chunks(todo: np.ndarray, size: int) -> Iterator[np.ndarray]:
    """The members ``todo`` (indices, in order) in chunks of ``size``."""
    for start in range(0, len(todo), size):
        yield todo[start : start + size]


def _guided_chunks(todo: np.ndarray, threads: int, per_thread: int, largest: int) -> Iterator[np.ndarray]:
    """Chunks of ``todo`` that shrink as the sweep goes: each ``1 / (per_thread * threads)`` of
    the members still to send (at most ``largest``, at least one), so the first tasks are large
    and the last ones are single members, and no thread waits long at the end for another's
    last task."""
    start, count = 0, len(todo)
    while start < count:
        size = min(largest, max(1, math.ceil((count - start) / (per_thread * threads))))
        yield todo[start : start + size]
        start += size
