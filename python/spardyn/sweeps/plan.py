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
    _check_member_count,
    _check_parameter,
    _is_integer,
    _is_real,
    _plain,
    _quoted,
    _SpecError,
    _value_problem,
)
from spardyn.sweeps.sampling import _random_sample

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
    sample = _random_sample(base, random)
    count = len(sample.values)
    overrides = [dict(zip(sample.paths, (float(value) for value in row), strict=True)) for row in sample.values]
    coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = {"member": (("member",), np.arange(count, dtype=np.int64))}
    coords.update({path: (("member",), sample.values[:, column].copy()) for column, path in enumerate(sample.paths)})
    return _Plan("random", overrides, ("member",), (count,), coords, sample.attrs)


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
