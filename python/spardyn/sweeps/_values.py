"""What the parts of a sweep share: its limits, the error of a bad description, and how values
are checked and named in messages."""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.cases._fields import _kind
from spardyn.errors import InputError

if TYPE_CHECKING:
    from spardyn.cases import Case

_MAXIMUM_MEMBERS = 1_000_000  # a larger study is several sweeps: its result would not fit in memory
_MAXIMUM_THREADS = 1024  # far past any machine's cores; more only slows the run down
# The defaults of the Dask waits (seconds): to reach the scheduler, and to go without workers.
_CONNECT_TIMEOUT = 5.0
_WORKER_TIMEOUT = 60.0
# The largest value of each whole-number option (``sweep`` arguments and ``[options]`` keys).
_MAXIMA = {"threads": _MAXIMUM_THREADS, "chunk_size": _MAXIMUM_MEMBERS}


class _SpecError(Exception):
    """A bad sweep description: ``field`` (e.g. ``grid."waves.height"``) and the reason."""

    def __init__(self, field: str, reason: str) -> None:
        super().__init__(reason)
        self.field = field
        self.reason = reason


def _check_parameter(base: Case, path: str, field_name: str) -> None:
    """A swept path must name a value of the base case (a typo would fail every member)."""
    try:
        base.get(path)
    except KeyError:
        raise _SpecError(
            field_name, f"is not a parameter of case {base.name} (no such key; see docs/case-format.md)"
        ) from None


def _check_member_count(field_name: str, count: int) -> None:
    if count > _MAXIMUM_MEMBERS:
        raise _SpecError(field_name, f"{count} members: at most {_MAXIMUM_MEMBERS} in one sweep (split the study)")


def _quoted(section: str, path: str) -> str:
    return f'{section}."{path}"'


def _plain(value: Any) -> Any:
    """numpy scalars and arrays as Python numbers and lists (overrides, JSON, pickles)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    if isinstance(value, Mapping):
        return {key: _plain(item) for key, item in value.items()}
    return value


def _finite(value: Any) -> float | None:
    """A real number as a float, ``None`` when it is not finite or beyond a float's range
    (``10**400``)."""
    try:
        number = float(value)
    except OverflowError:
        return None
    return number if math.isfinite(number) else None


def _value_problem(value: Any) -> str | None:
    """Why ``value`` cannot be a swept value (``None`` when it can): a TOML value (a boolean, a
    number within a float's range, a string, or arrays and tables of those, nested at most as
    deep as a case's), or ``None`` (the key back to its default, as in an override)."""
    from spardyn.cases._reading import MAXIMUM_NESTING, nesting_depth

    depth = nesting_depth(value)
    if depth > MAXIMUM_NESTING:
        return f"arrays or tables nested {depth} levels deep, more than the {MAXIMUM_NESTING} a case may have"
    pending = [value]
    while pending:
        item = pending.pop()
        if item is None or isinstance(item, (bool, str)) or (_is_real(item) and not _is_integer(item)):
            continue
        if _is_integer(item):
            if _finite(item) is None:
                return f"{_kind(item)} is beyond the range of a number (about 1.8e308)"
        elif isinstance(item, Mapping) and all(isinstance(key, str) for key in item):
            pending.extend(item.values())
        elif isinstance(item, (list, tuple)):
            pending.extend(item)
        else:
            return f"must be a TOML value (a number, string, boolean, or an array or table of those), got {_kind(item)}"
    return None


def _is_integer(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _is_real(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def _positive(name: str, value: Any) -> int | None:
    """A whole-number option (``threads``, ``chunk_size``) checked against its range."""
    if value is None:
        return None
    if not _is_integer(value) or not 1 <= value <= _MAXIMA[name]:
        raise InputError(f"sweep: {name} must be a whole number in [1, {_MAXIMA[name]}] or None, got {_kind(value)}")
    return int(value)


def _seconds(name: str, value: Any, default: float) -> float:
    """A wait in seconds (``connect_timeout``, ``worker_timeout``): a finite number > 0."""
    if value is None:
        return default
    if not _is_real(value) or not (math.isfinite(value) and value > 0):
        raise InputError(f"sweep: {name} must be a number of seconds > 0, or None for {default:g}, got {_kind(value)}")
    return float(value)


@dataclasses.dataclass(frozen=True)
class _Cluster:
    """Where a sweep runs on Dask (a scheduler address, ``"local"`` or a ``distributed.Client``)
    and how long it waits: ``connect_timeout`` to reach the scheduler, ``worker_timeout``
    without any worker before it gives up (s)."""

    dask: Any
    connect_timeout: float = _CONNECT_TIMEOUT
    worker_timeout: float = _WORKER_TIMEOUT

    @classmethod
    def of(cls, dask: Any, connect_timeout: Any, worker_timeout: Any) -> _Cluster | None:
        """The checked settings; ``None`` for a local run (``dask`` is ``None``)."""
        connect = _seconds("connect_timeout", connect_timeout, _CONNECT_TIMEOUT)
        workers = _seconds("worker_timeout", worker_timeout, _WORKER_TIMEOUT)
        return None if dask is None else cls(dask, connect, workers)
