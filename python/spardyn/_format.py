"""Small writers the standard library lacks: TOML out, and values made fit for JSON.

``tomllib`` reads TOML but nothing in the standard library writes it; case files only need
tables, arrays of tables, strings, booleans, integers, floats and (nested) arrays of those.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from pathlib import PurePath
from typing import Any

__all__ = ["jsonable", "toml_dumps"]

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")
_ESCAPES = {'"': '\\"', "\\": "\\\\", "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f", "\r": "\\r"}


def toml_dumps(table: Mapping[str, Any], header: str = "") -> str:
    """Serialise a nested mapping as TOML text that ``tomllib.loads`` reads back equal.

    ``header`` (possibly several lines) is written first as ``#`` comments.
    """
    lines = [f"# {_comment(line)}".rstrip() for line in header.splitlines()]
    _write_table(lines, [], table)
    return "\n".join(lines).lstrip("\n") + "\n"


def _is_array_of_tables(value: Any) -> bool:
    return (
        isinstance(value, Sequence)
        and not isinstance(value, str)
        and len(value) > 0
        and all(isinstance(item, Mapping) for item in value)
    )


def _write_table(lines: list[str], prefix: list[str], table: Mapping[str, Any]) -> None:
    # Plain keys first: after a [header] line every key belongs to that header's table.
    subtables = []
    arrays = []
    for key, value in table.items():
        if isinstance(value, Mapping):
            subtables.append((key, value))
        elif _is_array_of_tables(value):
            arrays.append((key, value))
        else:
            lines.append(f"{_key(key)} = {_value(value)}")
    for key, value in subtables:
        lines += ["", f"[{_dotted([*prefix, key])}]"]
        _write_table(lines, [*prefix, key], value)
    for key, items in arrays:
        for item in items:
            lines += ["", f"[[{_dotted([*prefix, key])}]]"]
            _write_table(lines, [*prefix, key], item)


def _dotted(keys: Sequence[str]) -> str:
    return ".".join(_key(key) for key in keys)


def _key(key: str) -> str:
    return key if _BARE_KEY.fullmatch(key) else _string(key)


def _comment(text: str) -> str:
    """``text`` as a comment may hold it: control characters (but tab) as ``\\uXXXX``."""
    return "".join(f"\\u{ord(char):04x}" if _control(char) and char != "\t" else char for char in text)


def _control(char: str) -> bool:
    return ord(char) < 0x20 or ord(char) == 0x7F


def _string(text: str) -> str:
    out = []
    for char in text:
        if char in _ESCAPES:
            out.append(_ESCAPES[char])
        elif _control(char):
            out.append(f"\\u{ord(char):04x}")
        else:
            out.append(char)
    return '"' + "".join(out) + '"'


def _value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return _string(value)
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, Sequence):
        items = [_value(item) for item in value]
        if any(isinstance(item, Sequence) and not isinstance(item, str) for item in value):
            # A matrix: one row a line.
            return "[\n" + "".join(f"    {item},\n" for item in items) + "]"
        return "[" + ", ".join(items) + "]"
    raise TypeError(f"cannot write {type(value).__name__} {value!r} as TOML")


def jsonable(value: Any) -> Any:
    """``value`` with numpy arrays and scalars as lists and numbers, tuples as lists, paths as
    strings, and NaN or infinite floats as ``None`` (JSON has no such numbers)."""
    if isinstance(value, Mapping):
        return {str(key): jsonable(item) for key, item in value.items()}
    if hasattr(value, "tolist") and callable(value.tolist):  # numpy arrays and scalars
        return jsonable(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, PurePath):
        return str(value)
    if isinstance(value, (list, tuple)):
        return [jsonable(item) for item in value]
    return value
