"""Field checks of a case file: each takes the value given and returns it normalised (ints where
floats are expected become floats, arrays become lists) or raises :class:`_Invalid` with the
reason; and the dotted key paths errors are reported with."""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping, Sequence
from typing import Any

_KeyPath = tuple[str | int, ...]


JSON_SCHEMAS: dict[Callable[[Any], Any], dict[str, Any]] = {}
"""Each field check's JSON Schema (draft 2020-12), the same rule as the check applies, for
:mod:`spardyn.cases.json_schema`."""


def _described(check: Callable[[Any], Any], **schema: Any) -> Any:
    """``check``, its JSON Schema recorded in :data:`JSON_SCHEMAS` (bounds left out when
    ``None``)."""
    JSON_SCHEMAS[check] = {key: value for key, value in schema.items() if value is not None}
    return check


class _Invalid(Exception):
    """A value that fails its check; ``at`` is the offending part below the checked field."""

    def __init__(self, reason: str, at: _KeyPath = ()) -> None:
        super().__init__(reason)
        self.reason = reason
        self.at = at


class _FieldError(Exception):
    """A failed check with the full path of the field, before the file is attached.

    ``involves``: the other fields a check across fields compared it with (the error is then
    blamed on whichever file or override set the last of them, :func:`_case_error`).
    """

    def __init__(self, path: _KeyPath, reason: str, involves: Sequence[_KeyPath] = ()) -> None:
        super().__init__(reason)
        self.path = path
        self.reason = reason
        self.involves = tuple(involves)


def _show(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, Mapping):
        return "a table"
    if isinstance(value, (list, tuple)):
        return "an array"
    return repr(value)


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return f"the boolean {_show(value)}"
    if isinstance(value, str):
        return f"the string {_show(value)}"
    if value is None:
        return "nothing"
    if isinstance(value, (Mapping, list, tuple)):
        return _show(value)
    return f"{_show(value)} ({type(value).__name__})"


def _as_float(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _Invalid(f"must be a number, got {_kind(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise _Invalid(f"must be a finite number, got {_show(number)}")
    return number


def _number(
    *, gt: float | None = None, ge: float | None = None, lt: float | None = None, le: float | None = None
) -> Callable[[Any], float]:
    def check(value: Any) -> float:
        number = _as_float(value)
        for bound, ok, symbol in (
            (gt, lambda b: number > b, ">"),
            (ge, lambda b: number >= b, ">="),
            (lt, lambda b: number < b, "<"),
            (le, lambda b: number <= b, "<="),
        ):
            if bound is not None and not ok(bound):
                raise _Invalid(f"must be {symbol} {bound:g}, got {number!r}")
        return number

    return _described(check, type="number", exclusiveMinimum=gt, minimum=ge, exclusiveMaximum=lt, maximum=le)


def _integer(*, ge: int | None = None, le: int | None = None) -> Callable[[Any], int]:
    def check(value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise _Invalid(f"must be an integer, got {_kind(value)}")
        number = int(value)
        if ge is not None and number < ge:
            raise _Invalid(f"must be >= {ge}, got {number}")
        if le is not None and number > le:
            raise _Invalid(f"must be <= {le}, got {number}")
        return number

    return _described(check, type="integer", minimum=ge, maximum=le)


def _boolean(value: Any) -> bool:
    # numpy booleans are not bool subclasses; accept them, reject 0/1.
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return bool(value)
    raise _Invalid(f"must be true or false, got {_kind(value)}")


def _string(*, nonempty: bool = False) -> Callable[[Any], str]:
    def check(value: Any) -> str:
        if not isinstance(value, str):
            raise _Invalid(f"must be a string, got {_kind(value)}")
        if nonempty and not value.strip():
            raise _Invalid("must not be empty")
        return value

    return _described(check, type="string", pattern=r"\S" if nonempty else None)


def _choice(*options: str) -> Callable[[Any], str]:
    listed = ", ".join(f'"{option}"' for option in options)

    def check(value: Any) -> str:
        if not isinstance(value, str) or value not in options:
            raise _Invalid(f"must be one of {listed}, got {_kind(value)}")
        return value

    return _described(check, enum=list(options))


def _as_list(value: Any, what: str) -> list[Any]:
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):  # numpy arrays
        value = value.tolist()
    if not isinstance(value, (list, tuple)):
        raise _Invalid(f"must be {what}, got {_kind(value)}")
    return list(value)


def _numbers(
    element: Callable[[Any], float],
    *,
    length: int | None = None,
    min_length: int = 0,
    what: str = "an array of numbers",
) -> Callable[[Any], list[float]]:
    def check(value: Any) -> list[float]:
        items = _as_list(value, what)
        if length is not None and len(items) != length:
            raise _Invalid(f"must be {what}, got {len(items)} numbers")
        if len(items) < min_length:
            raise _Invalid(f"must be {what}, got an empty array")
        out = []
        for index, item in enumerate(items):
            try:
                out.append(element(item))
            except _Invalid as error:
                raise _Invalid(error.reason, (index,)) from None
        return out

    return _described(
        check,
        type="array",
        items=JSON_SCHEMAS[element],
        minItems=length if length is not None else (min_length or None),
        maxItems=length,
        description=what,
    )


_described(_boolean, type="boolean")


def _matrix6(value: Any) -> list[list[float]]:
    rows = _as_list(value, "a 6x6 array of numbers")
    if len(rows) != 6:
        raise _Invalid(f"must be a 6x6 array of numbers, got {len(rows)} row{'s' if len(rows) != 1 else ''}")
    row_check = _numbers(_number(), length=6, what="a row of 6 numbers")
    out = []
    for index, row in enumerate(rows):
        try:
            out.append(row_check(row))
        except _Invalid as error:
            raise _Invalid(error.reason, (index, *error.at)) from None
    return out


_ROW6 = {"type": "array", "items": {"type": "number"}, "minItems": 6, "maxItems": 6}
_described(_matrix6, type="array", items=_ROW6, minItems=6, maxItems=6, description="a 6x6 array of numbers")


def _join(path: _KeyPath, key: str | int) -> _KeyPath:
    return (*path, key)


def _format_path(path: Sequence[str | int]) -> str:
    """``("mooring", "segments", 1, "length")`` -> ``"mooring.segments[1].length"``."""
    text = ""
    for key in path:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else key)
    return text


def _table_name(path: _KeyPath) -> str:
    return f"[{_format_path(path)}]" if path else "the top level"

