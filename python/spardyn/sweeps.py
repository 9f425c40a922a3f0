"""Parametric sweeps: many variants of one case, on all cores or on a Dask cluster.

A sweep is a base case and a set of members, each member the base case with some overrides
(``{"waves.height": 5.0}``, dotted paths as in ``--set``). Three ways to name the members:

- ``grid={"waves.height": [3, 5, 7], "waves.period": [10, 12.5]}``: the full factorial, in C
  order (the last parameter varies fastest); each parameter is a *dimension* of the result with
  its values as the coordinate.
- ``members=[{"waves.height": 3.0}, {"waves.height": 5.0, "damping.ratio": 0.02}]``: the members
  listed, along a ``member`` dimension, with one coordinate per parameter any member sets
  (a member that does not set it shows the base case's value).
- ``random={"count": 1000, "seed": 7, "parameters": {"waves.height": [3.0, 7.0]}}``: uniform
  samples from ``numpy.random.Generator(PCG64(seed))``, along ``member``. Row ``i`` of the sample
  matrix is member ``i``, so a larger ``count`` with the same seed extends the sample.

Every member is validated in Python first (:meth:`spardyn.cases.Case.with_overrides`); one that
does not validate is a *failed member* (status ``"failed"``, error kind ``"CaseError"``, NaN
numbers) and never reaches the core, and the others run. The valid members go in chunks to
``spardyn._native.ensemble`` (rayon, the GIL released, the same numbers on any thread count),
locally or as one Dask task per chunk; chunking bounds memory (only one chunk's case dicts exist
at a time), and the result does not depend on it.

The result is one ``xarray.Dataset``: ``<dof>_<stat>`` for each degree of freedom (surge, sway,
heave, roll, pitch, yaw; m or rad from the still-water equilibrium) and statistic (``max``,
``min``, ``mean``, ``amplitude`` over the output window; ``record_max``, ``record_min``,
``record_peak`` over the record), ``tension_max`` and ``tension_min`` (N, with a ``line``
dimension), ``mean_iterations``, ``status``, ``error_kind`` and ``message`` (strings), and, with
``histories=True``, ``displacement`` (..., ``time``, ``dof``). It writes to netCDF with the scipy
engine and reads back equal (``xr.open_dataset``).

A sweep spec is a TOML file (:func:`load_sweep_spec`)::

    base = "paper-A"            # a shipped case name, or a path relative to this file

    [grid]                      # or [random] / [[members]], exactly one of the three
    "waves.height" = [3.0, 5.0, 7.0]
    "waves.period" = [10.0, 12.5]

    [options]                   # all optional
    threads = 2                 # rayon threads, 1 to 1024 (default: all cores)
    histories = false           # keep the displacement time histories
    chunk_size = 256            # members per ensemble call / Dask task, 1 to 1e6

A sweep has at most 1e6 members (a larger study is several sweeps).

with ``[random]`` as ``count = 1000``, ``seed = 7`` and ``[random.parameters]``
``"waves.height" = [3.0, 7.0]`` (low, high); or ``[[members]]`` tables of overrides.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import itertools
import json
import math
import numbers
import os
import sys
import time
import tomllib
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import xarray as xr

from spardyn._format import jsonable
from spardyn.cases import Case, load_case, parse_override
from spardyn.errors import CaseError, InputError

if TYPE_CHECKING:
    from distributed import Client

__all__ = ["SweepSpec", "load_sweep_spec", "main", "sweep", "sweep_summary", "sweep_table", "write_netcdf"]

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
STATS = ("max", "min", "mean", "amplitude", "record_max", "record_min", "record_peak")
"""The statistics of each degree of freedom, as the core names them."""

_UNITS = ("m", "m", "m", "rad", "rad", "rad")
_STAT_NAMES = {
    "max": "maximum over the output window",
    "min": "minimum over the output window",
    "mean": "mean over the output window",
    "amplitude": "steady-state amplitude (half the peak-to-peak over the output window)",
    "record_max": "maximum over the record",
    "record_min": "minimum over the record",
    "record_peak": "signed value of largest magnitude over the record",
}
_LOCAL_CHUNK = 1024  # members per local ensemble call: a few MB of case dicts
_MAXIMUM_MEMBERS = 1_000_000  # a larger study is several sweeps: its result would not fit in memory
_MAXIMUM_THREADS = 1024  # far past any machine's cores; more only slows the run down
# The largest value of each whole-number option (``sweep`` arguments and ``[options]`` keys).
_MAXIMA = {"threads": _MAXIMUM_THREADS, "chunk_size": _MAXIMUM_MEMBERS}
_TASKS_PER_THREAD = 4  # Dask chunks per worker thread, so a slow worker does not hold the end
_WORKER_WAIT_SECONDS = 60.0
_KINDS = ("grid", "members", "random")


class _SpecError(Exception):
    """A bad sweep description: ``field`` (e.g. ``grid."waves.height"``) and the reason."""

    def __init__(self, field: str, reason: str) -> None:
        super().__init__(reason)
        self.field = field
        self.reason = reason


def _quoted(section: str, path: str) -> str:
    return f'{section}."{path}"'


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, str):
        return f'the string "{value}"'
    if isinstance(value, Mapping):
        return "a table"
    if isinstance(value, (list, tuple)):
        return "an array"
    return f"{value!r} ({type(value).__name__})"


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


def _is_integer(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _is_real(value: Any) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


# ---------------------------------------------------------------------------------------------
# The plan: which members, and how they are labelled.


@dataclasses.dataclass
class _Plan:
    """The members of a sweep and the layout of its dataset."""

    kind: str  # "grid", "members" or "random"
    overrides: list[dict[str, Any]]  # one mapping per member, in member order
    dims: tuple[str, ...]  # the member dimensions: the grid parameters, or ("member",)
    shape: tuple[int, ...]
    coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = dataclasses.field(default_factory=dict)
    attrs: dict[str, Any] = dataclasses.field(default_factory=dict)

    @property
    def parameters(self) -> list[str]:
        return [name for name in self.coords if name != "member"]


def _check_parameter(base: Case, path: str, field_name: str) -> None:
    """A swept path must name a value of the base case (a typo would fail every member)."""
    try:
        base.get(path)
    except KeyError:
        raise _SpecError(
            field_name, f"is not a parameter of case {base.name} (no such key; see docs/case-format.md)"
        ) from None


def _values(raw: Any, field_name: str) -> list[Any]:
    if isinstance(raw, np.ndarray):
        raw = raw.tolist()
    if isinstance(raw, (str, bytes, Mapping)) or not isinstance(raw, Sequence):
        raise _SpecError(field_name, f"must be an array of values, got {_kind(raw)}")
    values = _plain(list(raw))
    if not values:
        raise _SpecError(field_name, "must be a non-empty array of values, got an empty array")
    seen: dict[str, int] = {}
    for index, value in enumerate(values):
        key = json.dumps(float(value) if _is_real(value) else value, sort_keys=True, default=repr)
        if key in seen:
            raise _SpecError(field_name, f"values must be distinct: entries {seen[key]} and {index} are both {value!r}")
        seen[key] = index
    return values


# The range of an integer coordinate; larger integers (a seed up to 2**64 - 1) are kept as text,
# exactly (as floats they would round).
_INT64 = (-(2**63), 2**63 - 1)


def _column(values: Sequence[Any]) -> np.ndarray:
    """A coordinate array: booleans, integers, floats (NaN for a missing value) or strings;
    anything else (arrays, tables, mixed kinds) as its JSON text."""
    present = [value for value in values if value is not None]
    if present and all(isinstance(value, (bool, np.bool_)) for value in values):
        return np.array(values, dtype=bool)
    if present and all(_is_integer(value) for value in values):
        if all(_INT64[0] <= int(value) <= _INT64[1] for value in values):
            return np.array(values, dtype=np.int64)
        return np.array([str(int(value)) for value in values], dtype=object)  # exact, as text
    if present and all(_is_real(value) for value in present):
        return np.array([math.nan if value is None else float(value) for value in values], dtype=np.float64)
    if present and all(isinstance(value, str) for value in present):
        return np.array(["" if value is None else value for value in values], dtype=object)
    return np.array([json.dumps(jsonable(value)) for value in values], dtype=object)


def _check_member_count(field_name: str, count: int) -> None:
    if count > _MAXIMUM_MEMBERS:
        raise _SpecError(field_name, f"{count} members: at most {_MAXIMUM_MEMBERS} in one sweep (split the study)")


def _grid_plan(base: Case, grid: Any) -> _Plan:
    if not isinstance(grid, Mapping) or not grid:
        raise _SpecError("grid", f"must be a non-empty table of parameter = [values], got {_kind(grid)}")
    axes: dict[str, list[Any]] = {}
    for path, raw in grid.items():
        field_name = _quoted("grid", str(path))
        if not isinstance(path, str):
            raise _SpecError(field_name, "parameter names must be dotted paths like waves.height")
        axes[path] = _values(raw, field_name)
        _check_parameter(base, path, field_name)
    paths = list(axes)
    _check_member_count("grid", math.prod(len(values) for values in axes.values()))
    overrides = [dict(zip(paths, combination, strict=True)) for combination in itertools.product(*axes.values())]
    coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = {
        path: ((path,), _column(values)) for path, values in axes.items()
    }
    shape = tuple(len(values) for values in axes.values())
    return _Plan("grid", overrides, tuple(paths), shape, coords)


def _member_overrides(raw: Any, index: int) -> dict[str, Any]:
    field_name = f"members[{index}]"
    if isinstance(raw, Mapping):
        overrides = {}
        for path, value in raw.items():
            if not isinstance(path, str):
                raise _SpecError(field_name, f"override keys must be dotted paths, got {path!r}")
            overrides[path] = _plain(value)
        return overrides
    if isinstance(raw, Sequence) and not isinstance(raw, (str, bytes)):
        overrides = {}
        for text in raw:
            try:
                path, value = parse_override(text)
            except CaseError as error:
                raise _SpecError(field_name, f"{error.field}: {error.reason}") from None
            overrides[path] = value
        return overrides
    raise _SpecError(field_name, f"must be a table of overrides, got {_kind(raw)}")


def _members_plan(base: Case, members: Any) -> _Plan:
    if isinstance(members, (str, bytes, Mapping)) or not isinstance(members, Sequence) or not members:
        raise _SpecError("members", f"must be a non-empty array of override tables, got {_kind(members)}")
    _check_member_count("members", len(members))
    overrides = [_member_overrides(raw, index) for index, raw in enumerate(members)]
    paths = list(dict.fromkeys(path for member in overrides for path in member))
    coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = {
        "member": (("member",), np.arange(len(overrides), dtype=np.int64))
    }
    for path in paths:
        try:
            default = base.get(path)
        except KeyError:
            default = None  # a bad path: the members that set it fail, the others show nothing
        coords[path] = (("member",), _column([member.get(path, default) for member in overrides]))
    return _Plan("members", overrides, ("member",), (len(overrides),), coords)


def _random_plan(base: Case, random: Any) -> _Plan:
    if not isinstance(random, Mapping):
        raise _SpecError("random", f"must be a table with count, seed and parameters, got {_kind(random)}")
    for key in random:
        if key not in ("count", "seed", "parameters"):
            raise _SpecError(f"random.{key}", "unknown key; valid keys of [random]: count, seed, parameters")
    for key in ("count", "seed", "parameters"):
        if key not in random:
            raise _SpecError(f"random.{key}", "required key missing")
    count, seed, parameters = random["count"], random["seed"], random["parameters"]
    if not _is_integer(count) or count < 1:
        raise _SpecError("random.count", f"must be an integer >= 1, got {_kind(count)}")
    _check_member_count("random.count", count)
    if not _is_integer(seed) or seed < 0:
        raise _SpecError("random.seed", f"must be an integer >= 0, got {_kind(seed)}")
    if not isinstance(parameters, Mapping) or not parameters:
        raise _SpecError(
            "random.parameters", f"must be a non-empty table of parameter = [low, high], got {_kind(parameters)}"
        )
    bounds = []
    for path, raw in parameters.items():
        field_name = _quoted("random.parameters", str(path))
        pair = _plain(raw)
        if not (isinstance(pair, list) and len(pair) == 2 and all(_is_real(value) for value in pair)):
            raise _SpecError(field_name, f"must be [low, high], two numbers, got {_kind(pair)}")
        low, high = (float(value) for value in pair)
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise _SpecError(field_name, f"must be [low, high] with finite low < high, got [{low!r}, {high!r}]")
        _check_parameter(base, str(path), field_name)
        bounds.append((low, high))
    count = int(count)
    low, high = np.array(bounds).T
    samples = low + (high - low) * np.random.Generator(np.random.PCG64(int(seed))).random((count, len(bounds)))
    paths = list(parameters)
    overrides = [dict(zip(paths, (float(value) for value in row), strict=True)) for row in samples]
    coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = {"member": (("member",), np.arange(count, dtype=np.int64))}
    coords.update({path: (("member",), samples[:, column].copy()) for column, path in enumerate(paths)})
    # netCDF 3 attributes hold 32-bit integers: a larger seed is kept as its decimal text.
    seed_attribute: int | str = int(seed) if seed < 2**31 else str(seed)
    return _Plan("random", overrides, ("member",), (count,), coords, {"seed": seed_attribute})


def _plan(base: Case, grid: Any, members: Any, random: Any) -> _Plan:
    given = [name for name, value in zip(_KINDS, (grid, members, random), strict=True) if value is not None]
    if len(given) != 1:
        what = "none" if not given else " and ".join(given)
        raise _SpecError("", f"give exactly one of grid, members or random, got {what}")
    if grid is not None:
        return _grid_plan(base, grid)
    if members is not None:
        return _members_plan(base, members)
    return _random_plan(base, random)


# ---------------------------------------------------------------------------------------------
# Results, member by member, into labelled arrays.


def _strings(values: Any) -> np.ndarray:
    # Object arrays: a fixed-width one would be as wide as the longest message for every member.
    return np.array([str(value) for value in values], dtype=object)


class _Results:
    """Collects per-member results in member order, whatever order the chunks finish in."""

    def __init__(self, count: int, lines: int, histories: bool) -> None:
        self.count = count
        self.lines = lines
        self.histories = histories
        self.stats = {(dof, stat): np.full(count, np.nan) for dof in DOFS for stat in STATS}
        self.mean_iterations = np.full(count, np.nan)
        self.status = np.full(count, "", dtype=object)
        self.error_kind = np.full(count, "", dtype=object)
        self.message = np.full(count, "", dtype=object)
        self.warning = np.full(count, "", dtype=object)
        self.tension: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (members, max, min)
        self.history: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []  # (members, time, x)
        self.threads: set[int] = set()

    def fail(self, member: int, kind: str, message: str) -> None:
        self.status[member] = "failed"
        self.error_kind[member] = kind
        self.message[member] = message

    def add(self, members: np.ndarray, result: Mapping[str, Any]) -> None:
        """The native ensemble's result for ``members`` (indices, in the order they were sent)."""
        self.status[members] = _strings(result["status"])
        self.error_kind[members] = _strings("" if kind is None else kind for kind in result["error_kind"])
        self.message[members] = _strings(result["message"])
        summary = result["summary"]
        for dof in DOFS:
            for stat in STATS:
                self.stats[dof, stat][members] = summary[dof][stat]
        self.mean_iterations[members] = result["mean_iterations"]
        self.tension.append(
            (members, np.asarray(result["tension_max"], dtype=float), np.asarray(result["tension_min"], dtype=float))
        )
        if self.histories:
            self.history.append(
                (members, np.asarray(result["time"], dtype=float), np.asarray(result["displacement"], dtype=float))
            )
        self.threads.add(int(result["threads"]))

    def _tensions(self) -> tuple[np.ndarray, np.ndarray]:
        lines = max([self.lines, *(maximum.shape[1] for _, maximum, _ in self.tension)])
        maximum = np.full((self.count, lines), np.nan)
        minimum = np.full((self.count, lines), np.nan)
        for members, piece_max, piece_min in self.tension:
            maximum[members, : piece_max.shape[1]] = piece_max
            minimum[members, : piece_min.shape[1]] = piece_min
        return maximum, minimum

    def _histories(self) -> tuple[np.ndarray, np.ndarray]:
        steps = max([0, *(times.shape[1] for _, times, _ in self.history)])
        times = np.full((self.count, steps), np.nan)
        displacement = np.full((self.count, steps, 6), np.nan)
        for members, piece_time, piece_x in self.history:
            times[members, : piece_time.shape[1]] = piece_time
            displacement[members, : piece_x.shape[1]] = piece_x
        return times, displacement

    def dataset(self, plan: _Plan, attrs: Mapping[str, Any]) -> xr.Dataset:
        dims, shape = plan.dims, plan.shape

        def shaped(array: np.ndarray) -> np.ndarray:
            return array.reshape(shape + array.shape[1:])

        data: dict[str, Any] = {}
        for (dof, stat), values in self.stats.items():
            unit = _UNITS[DOFS.index(dof)]
            data[f"{dof}_{stat}"] = (dims, shaped(values), {"long_name": f"{dof} {_STAT_NAMES[stat]}", "units": unit})
        maximum, minimum = self._tensions()
        data["tension_max"] = (
            (*dims, "line"),
            shaped(maximum),
            {"long_name": "maximum fairlead tension over the record", "units": "N"},
        )
        data["tension_min"] = (
            (*dims, "line"),
            shaped(minimum),
            {"long_name": "minimum fairlead tension over the record", "units": "N"},
        )
        data["mean_iterations"] = (
            dims,
            shaped(self.mean_iterations),
            {"long_name": "mean Newmark iterations per time step", "units": "1"},
        )
        data["status"] = (dims, shaped(self.status), {"long_name": 'member status: "ok", "failed" or "cancelled"'})
        data["error_kind"] = (dims, shaped(self.error_kind), {"long_name": "error class of a failed member"})
        data["message"] = (dims, shaped(self.message), {"long_name": "error message of a failed member"})
        data["warning"] = (
            dims,
            shaped(self.warning),
            {"long_name": "physically doubtful input of a member (spardyn.errors.CaseWarning), empty when none"},
        )

        coords: dict[str, Any] = dict(plan.coords)
        coords["line"] = ("line", np.arange(maximum.shape[1], dtype=np.int64), {"long_name": "mooring line index"})
        if self.histories:
            times, displacement = self._histories()
            data["displacement"] = (
                (*dims, "time", "dof"),
                shaped(displacement),
                {
                    "long_name": "displacement of the centre of gravity from the still-water equilibrium",
                    "units": "m (surge, sway, heave), rad (roll, pitch, yaw)",
                },
            )
            ok = self.status == "ok"
            rows = times[ok] if ok.any() else times[:0]
            if len(rows) and all(np.array_equal(row, rows[0], equal_nan=True) for row in rows):
                coords["time"] = ("time", rows[0].copy(), {"long_name": "time", "units": "s"})
            else:  # members with different time steps or durations: each its own times
                data["member_time"] = ((*dims, "time"), shaped(times), {"long_name": "time", "units": "s"})
            coords["dof"] = ("dof", list(DOFS), {"long_name": "degree of freedom"})
            coords["dof_unit"] = ("dof", list(_UNITS), {"long_name": "unit of the displacement"})
        return xr.Dataset(data, coords=coords, attrs=dict(attrs))


# ---------------------------------------------------------------------------------------------
# Running.


class _Progress:
    """Members done so far, shown as a tqdm bar (``True``) or passed to a callable as a fraction."""

    def __init__(self, progress: bool | Callable[[float], None], total: int, description: str) -> None:
        self.total = max(total, 1)
        self.done = 0
        self.bar = None
        self.callback: Callable[[float], None] | None = None
        if callable(progress):
            self.callback = progress
        elif progress:
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=description, unit="member", file=sys.stderr, leave=False)

    @property
    def wanted(self) -> bool:
        return self.bar is not None or self.callback is not None

    def set(self, done: int) -> None:
        if done <= self.done:
            return
        if self.bar is not None:
            self.bar.update(done - self.done)
        self.done = done
        if self.callback is not None:
            self.callback(min(done / self.total, 1.0))

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _validated(base: Case, plan: _Plan, members: range, results: _Results) -> tuple[list[dict[str, Any]], np.ndarray]:
    """The native dicts of the members of ``members`` that validate, and their indices; the
    others are recorded as failed."""
    natives, indices = [], []
    for member in members:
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


def _chunks(count: int, size: int) -> Iterator[range]:
    for start in range(0, count, size):
        yield range(start, min(start + size, count))


def _run_chunk(cases: list[dict[str, Any]], threads: int | None, histories: bool) -> dict[str, Any]:
    """One Dask task: a chunk of native case dicts through the rayon ensemble on the worker."""
    from spardyn import _native

    return _native.ensemble(cases, threads=threads, histories=histories)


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


def _as_case(base_case: Case | str | os.PathLike[str]) -> Case:
    if isinstance(base_case, Case):
        return base_case
    if isinstance(base_case, (str, os.PathLike)):
        return load_case(base_case)
    raise InputError(f"sweep: base_case must be a Case, a shipped case name or a path, got {_kind(base_case)}")


def _positive(name: str, value: Any) -> int | None:
    if value is None:
        return None
    if not _is_integer(value) or not 1 <= value <= _MAXIMA[name]:
        raise InputError(f"sweep: {name} must be a whole number in [1, {_MAXIMA[name]}] or None, got {_kind(value)}")
    return int(value)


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
        ``member``). See the module documentation.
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
        Members per ensemble call (one Dask task each). Default: 1024 locally, on Dask enough
        for about four tasks per worker thread.
    progress:
        ``True`` draws a progress bar on stderr; a callable gets the fraction of members done.

    Returns
    -------
    xarray.Dataset
        Variables ``<dof>_<stat>``, ``tension_max``/``tension_min`` (N, ``line`` dimension),
        ``mean_iterations``, ``status``, ``error_kind``, ``message`` and, with ``histories``,
        ``displacement``; attributes ``base_case``, ``threads``, ``wall_seconds`` and more.
        A member that does not validate, or fails in the core, has status ``"failed"``, its
        error and NaN numbers; the others are unaffected.

    Raises
    ------
    CaseError
        A bad sweep description (no or several member kinds, an empty grid axis, a parameter
        the base case does not have, a bad random range) or a base case that does not load.
    InputError
        ``threads`` (1 to 1024) or ``chunk_size`` (1 to 1e6) not a whole number in range; a bad
        ``dask`` value, or a cluster without workers.
    """
    start = time.perf_counter()
    base = _as_case(base_case)
    threads = _positive("threads", threads)
    chunk_size = _positive("chunk_size", chunk_size)
    try:
        plan = _plan(base, grid, members, random)
    except _SpecError as error:
        raise CaseError("sweep()", error.field, error.reason) from None
    return _execute(base, plan, threads, bool(histories), dask, chunk_size, progress, start, {})


def _execute(
    base: Case,
    plan: _Plan,
    threads: int | None,
    histories: bool,
    dask: Any,
    chunk_size: int | None,
    progress: bool | Callable[[float], None],
    start: float,
    extra_attrs: Mapping[str, Any],
) -> xr.Dataset:
    count = len(plan.overrides)
    results = _Results(count, len(base.data["mooring"]["headings"]), histories)
    bar = _Progress(progress, count, f"sweep of {base.name}")
    try:
        if dask is None:
            run = _run_local(base, plan, results, threads, chunk_size or _LOCAL_CHUNK, bar)
        else:
            run = _run_dask(base, plan, results, threads, chunk_size, bar, dask)
    finally:
        bar.close()
    from spardyn import _native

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
        **extra_attrs,
        **run,
        "wall_seconds": time.perf_counter() - start,
    }
    return results.dataset(plan, attrs)


# ---------------------------------------------------------------------------------------------
# Sweep specs (TOML).


@dataclasses.dataclass(frozen=True)
class SweepSpec:
    """A sweep read from TOML by :func:`load_sweep_spec`.

    Attributes
    ----------
    path: the spec file.
    base: the base case (``base`` key), validated.
    grid, members, random: the one member description the file gives (the others ``None``),
        in the form :func:`sweep` takes.
    threads, histories, chunk_size: the ``[options]`` (``None``/``False`` when absent).
    text: the file's text.
    """

    path: Path
    base: Case
    grid: dict[str, list[Any]] | None = None
    members: list[dict[str, Any]] | None = None
    random: dict[str, Any] | None = None
    threads: int | None = None
    histories: bool = False
    chunk_size: int | None = None
    text: str = ""

    @property
    def kind(self) -> str:
        return "grid" if self.grid is not None else "members" if self.members is not None else "random"

    def with_base(self, base: Case) -> SweepSpec:
        """The same sweep from another base case (e.g. the spec's base with ``--set`` applied)."""
        return dataclasses.replace(self, base=base)

    def run(
        self,
        *,
        threads: int | None = None,
        dask: str | Client | None = None,
        chunk_size: int | None = None,
        histories: bool | None = None,
        progress: bool | Callable[[float], None] = False,
    ) -> xr.Dataset:
        """:func:`sweep` of this spec; arguments given here win over the ``[options]``."""
        start = time.perf_counter()
        threads = _positive("threads", threads if threads is not None else self.threads)
        chunk_size = _positive("chunk_size", chunk_size if chunk_size is not None else self.chunk_size)
        try:
            plan = _plan(self.base, self.grid, self.members, self.random)
        except _SpecError as error:
            raise CaseError(str(self.path), error.field, error.reason) from None
        keep = self.histories if histories is None else bool(histories)
        extra = {"spec": str(self.path), "spec_toml": self.text}
        return _execute(self.base, plan, threads, keep, dask, chunk_size, progress, start, extra)


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"waves": {"height": v}}`` (an unquoted dotted key) -> ``{"waves.height": v}``."""
    out: dict[str, Any] = {}
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, Mapping):
            out.update(_flatten(value, path))
        else:
            out[path] = value
    return out


_SPEC_KEYS = ("base", *_KINDS, "options")
_OPTIONS = {
    "threads": f"an integer in [1, {_MAXIMA['threads']}]",
    "histories": "true or false",
    "chunk_size": f"an integer in [1, {_MAXIMA['chunk_size']}]",
}


def _spec_options(raw: Any) -> dict[str, Any]:
    if not isinstance(raw, Mapping):
        raise _SpecError("options", f"must be a table, got {_kind(raw)}")
    options: dict[str, Any] = {}
    for key, value in raw.items():
        if key not in _OPTIONS:
            raise _SpecError(f"options.{key}", f"unknown key; valid keys of [options]: {', '.join(_OPTIONS)}")
        good = isinstance(value, bool) if key == "histories" else _is_integer(value) and 1 <= value <= _MAXIMA[key]
        if not good:
            raise _SpecError(f"options.{key}", f"must be {_OPTIONS[key]}, got {_kind(value)}")
        options[key] = value
    return options


def load_sweep_spec(path: str | os.PathLike[str]) -> SweepSpec:
    """Read and check a sweep spec (TOML; see the module documentation).

    ``base`` is a shipped case name or a case file, relative to the spec's directory. Exactly
    one of ``[grid]``, ``[random]`` or ``[[members]]``; parameter paths may be quoted
    (``"waves.height" = [...]``) or plain dotted keys. Each grid or random parameter must name a
    value of the base case, and the grid and random values are checked here; the members'
    overrides are checked member by member when the sweep runs.

    Raises :class:`~spardyn.errors.CaseError` naming the spec file and the key (or the base
    case file, when that is what does not validate).
    """
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CaseError(source, "", "no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise CaseError(source, "", f"cannot read: {error}") from None
    try:
        table = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise CaseError(source, "", f"not valid TOML: {error}") from None
    try:
        for key in table:
            if key not in _SPEC_KEYS:
                raise _SpecError(key, f"unknown key; valid keys of a sweep spec: {', '.join(_SPEC_KEYS)}")
        name = table.get("base")
        if not isinstance(name, str) or not name.strip():
            reason = "required key missing" if name is None else f"must be a case name or path, got {_kind(name)}"
            raise _SpecError("base", f"{reason} (a shipped case such as paper-A, or a case file)")
        options = _spec_options(table.get("options", {}))
        grid = _flatten(table["grid"]) if isinstance(table.get("grid"), Mapping) else table.get("grid")
        members = table.get("members")
        if isinstance(members, list):
            members = [_flatten(member) if isinstance(member, Mapping) else member for member in members]
        random = table.get("random")
        if isinstance(random, Mapping) and isinstance(random.get("parameters"), Mapping):
            random = {**random, "parameters": _flatten(random["parameters"])}
    except _SpecError as error:
        raise CaseError(source, error.field, error.reason) from None

    shipped = not (name.endswith(".toml") or "/" in name or os.sep in name)
    try:
        base = load_case(name if shipped else path.parent / name)
    except CaseError as error:
        if error.field:  # a value of the base case: its own file and field say it best
            raise
        raise CaseError(source, "base", f"{error.file}: {error.reason}") from None
    try:
        plan = _plan(base, grid, members, random)  # checks the description now, not at run time
    except _SpecError as error:
        raise CaseError(source, error.field, error.reason) from None
    return SweepSpec(
        path=path,
        base=base,
        grid=grid if plan.kind == "grid" else None,
        members=plan.overrides if plan.kind == "members" else None,
        random=random if plan.kind == "random" else None,
        threads=options.get("threads"),
        histories=options.get("histories", False),
        chunk_size=options.get("chunk_size"),
        text=text,
    )


# ---------------------------------------------------------------------------------------------
# The ``spardyn sweep`` command.


def write_netcdf(dataset: xr.Dataset, path: str | os.PathLike[str]) -> Path:
    """Write a sweep's dataset as netCDF 3 (scipy engine), atomically: the file appears complete
    or not at all. ``xr.open_dataset(path)`` reads it back equal."""
    path = Path(path)
    partial = path.with_name(f".{path.name}.partial-{os.getpid()}")
    try:
        dataset.to_netcdf(partial, engine="scipy")
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)
    return path


def _member_dims(dataset: xr.Dataset) -> tuple[str, ...]:
    return tuple(str(dim) for dim in dataset["status"].dims)


def _flat(dataset: xr.Dataset, name: str) -> np.ndarray:
    """A variable with its member dimensions flattened into one, in C (member) order."""
    variable = dataset[name]
    members = len(_member_dims(dataset))
    return variable.values.reshape(-1, *variable.shape[members:])


def _parameters_of(dataset: xr.Dataset, flat_members: Sequence[int] | np.ndarray) -> list[dict[str, Any]]:
    """The swept parameter values of the members at ``flat_members`` (flat, C order)."""
    dims = _member_dims(dataset)
    shape = dataset["status"].shape
    names = json.loads(dataset.attrs.get("parameters", "[]"))
    out = []
    for member in flat_members:
        position = dict(zip(dims, np.unravel_index(int(member), shape), strict=True))
        out.append(
            {name: _plain(dataset[name].values[tuple(position[dim] for dim in dataset[name].dims)]) for name in names}
        )
    return out


def _warned(dataset: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Each member's ``warning`` (flat, C order; empty for a dataset written before sweeps kept
    them) and the flat indices of the members that have one."""
    status = _flat(dataset, "status")
    warning = _flat(dataset, "warning") if "warning" in dataset else np.full(status.size, "", dtype=object)
    return warning, np.flatnonzero(warning != "")


def sweep_summary(dataset: xr.Dataset) -> dict[str, Any]:
    """What ``spardyn sweep --json`` prints of a sweep's dataset: ``members``, ``ok``,
    ``failed`` (counts), ``wall_seconds``, ``threads``, the member ``dimensions``, and
    ``failures``: each failed member's flat index (C order), parameters, error kind and message;
    ``warned`` and ``warnings``: the same of the members with physically doubtful input
    (their ``warning``)."""
    status = _flat(dataset, "status")
    failed = np.flatnonzero(status != "ok")
    warning, warned = _warned(dataset)
    kinds, messages = _flat(dataset, "error_kind"), _flat(dataset, "message")
    return {
        "base": dataset.attrs.get("base_case"),
        "kind": dataset.attrs.get("sweep_kind"),
        "dimensions": {dim: int(dataset.sizes[dim]) for dim in _member_dims(dataset)},
        "parameters": json.loads(dataset.attrs.get("parameters", "[]")),
        "members": int(status.size),
        "ok": int(status.size - len(failed)),
        "failed": len(failed),
        "wall_seconds": float(dataset.attrs["wall_seconds"]),
        "threads": int(dataset.attrs["threads"]),
        "dask": dataset.attrs.get("dask_scheduler"),
        "failures": [
            {
                "index": int(member),
                "parameters": parameters,
                "status": str(status[member]),
                "error_kind": str(kinds[member]),
                "message": str(messages[member]),
            }
            for member, parameters in zip(failed, _parameters_of(dataset, failed), strict=True)
        ],
        "warned": len(warned),
        "warnings": [
            {"index": int(member), "parameters": parameters, "warning": str(warning[member])}
            for member, parameters in zip(warned, _parameters_of(dataset, warned), strict=True)
        ],
    }


_TABLE_ROWS = 20  # up to this many members, one row each
_FAILURES_SHOWN = 10


def _cell(value: Any) -> str:
    if isinstance(value, (float, np.floating)):
        return "-" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def _peak_tension(dataset: xr.Dataset) -> np.ndarray:
    """Each member's largest fairlead tension (kN), NaN when it has none."""
    peak = np.fmax.reduce(_flat(dataset, "tension_max"), axis=1, initial=-np.inf)
    return np.where(np.isneginf(peak), np.nan, peak) / 1e3


def sweep_table(dataset: xr.Dataset) -> str:
    """The text ``spardyn sweep`` prints: a header line; one row a member (the swept values,
    surge, heave and pitch amplitudes, the largest fairlead tension, the status) for up to 20
    members, else the range of those over the members; then the failed members' messages."""
    facts = sweep_summary(dataset)
    dims = ", ".join(f"{dim} x{size}" for dim, size in facts["dimensions"].items())
    header_line = (
        f"sweep of {facts['base']} ({facts['kind']}: {dims}): {facts['members']} members, {facts['ok']} ok, "
        f"{facts['failed']} failed, {facts['wall_seconds']:.3g} s on {facts['threads']} threads"
    )
    lines = [header_line]
    columns = {
        "surge amp (m)": _flat(dataset, "surge_amplitude"),
        "heave amp (m)": _flat(dataset, "heave_amplitude"),
        "pitch amp (deg)": np.degrees(_flat(dataset, "pitch_amplitude")),
        "max tension (kN)": _peak_tension(dataset),
    }
    status = _flat(dataset, "status")
    if facts["members"] <= _TABLE_ROWS:
        header = [*facts["parameters"], *columns, "status"]
        rows = [
            [*map(_cell, parameters.values()), *(_cell(values[member]) for values in columns.values()), status[member]]
            for member, parameters in enumerate(_parameters_of(dataset, range(facts["members"])))
        ]
    else:
        header = ["over the members", *columns]
        ok = status == "ok"
        rows = [
            [label, *(_cell(reduce(values[ok]) if ok.any() else math.nan) for values in columns.values())]
            for label, reduce in (("min", np.nanmin), ("max", np.nanmax))
        ]
    widths = [max(len(str(row[column])) for row in [header, *rows]) for column in range(len(header))]
    for row in [header, *rows]:
        lines.append("  ".join(str(cell).rjust(width) for cell, width in zip(row, widths, strict=True)).rstrip())
    failures = facts["failures"]
    if failures:
        lines.append("failed members:")
        for failure in failures[:_FAILURES_SHOWN]:
            where = ", ".join(f"{name}={_cell(value)}" for name, value in failure["parameters"].items())
            lines.append(f"  {failure['index']} ({where}): {failure['message']}")
        if len(failures) > _FAILURES_SHOWN:
            lines.append(f"  ... and {len(failures) - _FAILURES_SHOWN} more (--json lists them all)")
    return "\n".join(lines)


def _report_warnings(dataset: xr.Dataset) -> None:
    """One line on stderr for the members with physically doubtful input, naming the first."""
    warning, warned = _warned(dataset)
    if len(warned):
        first = int(warned[0])
        print(
            f"spardyn: warning: {len(warned)} of {warning.size} members have physically doubtful input "
            f"(the dataset's warning variable); member {first}: {warning[first]}",
            file=sys.stderr,
        )


def main(args: argparse.Namespace) -> int:
    """``spardyn sweep SPEC.toml [--threads N] [--dask ADDRESS] [--out FILE.nc] [--json]``.

    ``args`` has ``spec``, ``threads``, ``dask``, ``out`` and ``json`` (and ``set``: overrides
    applied to the spec's base case). Returns the exit status: 0 when the sweep ran (failed
    members are reported, not fatal), 2 on a bad spec, 130 when interrupted.
    """
    out = getattr(args, "out", None)
    try:
        spec = load_sweep_spec(args.spec)
        overrides = getattr(args, "set", None)
        if overrides:
            spec = spec.with_base(spec.base.with_overrides(overrides))
        if out is not None and not Path(out).parent.is_dir():  # before the run, not after it
            raise InputError(f"--out {out}: no such directory {Path(out).parent}")
    except InputError as error:
        print(f"spardyn: error: {error}", file=sys.stderr)
        return 2
    try:
        dataset = spec.run(threads=args.threads, dask=args.dask, progress=sys.stderr.isatty())
    except KeyboardInterrupt:
        print("spardyn: sweep interrupted", file=sys.stderr)
        return 130
    if out is not None:
        write_netcdf(dataset, out)
    _report_warnings(dataset)
    if args.json:
        print(json.dumps(jsonable({**sweep_summary(dataset), "spec": str(spec.path), "out": out}), allow_nan=False))
    else:
        print(sweep_table(dataset))
    if out is not None:
        print(f"wrote {out}", file=sys.stderr)
    return 0
