"""The plan of a sweep: its members (each a mapping of overrides of the base case) and the
layout of its dataset (dimensions, coordinates), from a grid, a list of members or a random
sample."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from spardyn._format import jsonable
from spardyn.cases import Case, parse_override
from spardyn.cases._fields import _kind
from spardyn.errors import CaseError
from spardyn.sweeps._values import (
    _MAXIMUM_MEMBERS,
    _finite,
    _is_integer,
    _is_real,
    _plain,
    _quoted,
    _SpecError,
    _value_problem,
)

_KINDS = ("grid", "members", "random")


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
        problem = _value_problem(value)
        if problem:
            raise _SpecError(f"{field_name}[{index}]", problem)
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
            value = _plain(value)
            problem = _value_problem(value)
            if problem:
                raise _SpecError(_quoted(field_name, path), problem)
            overrides[path] = value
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
        low, high = (_finite(value) for value in pair)
        if low is None or high is None or not low < high:
            raise _SpecError(field_name, f"must be [low, high] with finite low < high, got {_kind(pair)}")
        if not math.isfinite(high - low):  # low + (high - low) u would be infinite
            raise _SpecError(field_name, f"high - low must be a finite number (at most about 1.8e308), got {_kind(pair)}")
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
