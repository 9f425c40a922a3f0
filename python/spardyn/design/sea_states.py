"""Runs of one case in several sea states or seeds, with what the design checks need of each.

A design answer needs each member's tension histories (fatigue) or per-line statistics beyond
the maximum (the mean tension of the ULS check), which a summary-only sweep does not keep, so
the members run here through :func:`spardyn.simulate`, several at a time on threads (the core
releases the GIL). A member that does not validate or fails in the core is recorded with its
error and left out of what follows, as a sweep's failed member is.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING, Any

from spardyn.errors import InputError, SpardynError

if TYPE_CHECKING:
    from spardyn.cases import Case
    from spardyn.simulation import Result

__all__ = ["MemberRun", "run_members"]


@dataclasses.dataclass(frozen=True)
class MemberRun:
    """One member: its ``overrides``, the ``result`` (``None`` when it failed) and the
    ``error`` (``""`` when it ran)."""

    overrides: dict[str, Any]
    result: Result | None
    error: str = ""

    @property
    def ok(self) -> bool:
        return self.result is not None


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _run(base: Case, overrides: Mapping[str, Any], instruction_set: str | None) -> MemberRun:
    from spardyn.simulation import simulate

    try:
        case = base.with_overrides(dict(overrides))
        return MemberRun(dict(overrides), simulate(case, instruction_set=instruction_set))
    except SpardynError as error:
        return MemberRun(dict(overrides), None, f"{type(error).__name__}: {error}")


def run_members(
    base: Case, members: Sequence[Mapping[str, Any]], threads: int | None = None, instruction_set: str | None = None
) -> list[MemberRun]:
    """Simulate ``base`` with each member's overrides, ``threads`` at a time (default: all
    cores), in member order whatever order they finish in, each on the hot loops' build
    ``instruction_set`` (``None``: the default; a bad name is one
    :class:`~spardyn.errors.InputError`, raised before any member runs)."""
    from spardyn.simulation import check_instruction_set

    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
        raise InputError(f"threads: must be a whole number >= 1, got {threads!r}")
    check_instruction_set(instruction_set)
    workers = min(threads or _cores(), max(len(members), 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda overrides: _run(base, overrides, instruction_set), members))
