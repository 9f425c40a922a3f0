"""Reading case files: shipped cases and paths, ``extends``, overrides, and the provenance of
every value (which file or override set it)."""

from __future__ import annotations

import copy
import os
import re
import stat
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from spardyn.cases._fields import _format_path, _Invalid, _KeyPath, _kind
from spardyn.errors import CaseError, InputError

_KEY = r"[A-Za-z0-9_-]+"
_PATH = re.compile(rf"{_KEY}(?:\[\d+\])*(?:\.{_KEY}(?:\[\d+\])*)*")
_OVERRIDE = "override"  # provenance of a value set by an override
# A case file is a few kilobytes (a spectrum table some hundreds): anything larger is not one, and
# reading it whole (``extends = "/dev/zero"``) would exhaust the memory.
MAXIMUM_FILE_BYTES = 16 * 1024 * 1024
# Deeper arrays or tables than any case key has (a 6x6 matrix is two levels): the parser and the
# checks recurse, and thousands of levels would exhaust the interpreter's stack.
MAXIMUM_NESTING = 32
_UNSET = "unset"  # provenance of a key an override removed (``None``: back to its default)


def _parse_path(text: str) -> _KeyPath | None:
    if not _PATH.fullmatch(text):
        return None
    path: list[str | int] = []
    for part in text.split("."):
        key, *indices = part.split("[")
        path.append(key)
        path.extend(int(index.rstrip("]")) for index in indices)
    return tuple(path)


def nesting_depth(value: Any) -> int:
    """How many arrays and tables ``value`` has inside each other (a number: 0), found without
    recursion, so that any depth can be measured."""
    deepest, pending = 0, [(value, 0)]
    while pending:
        item, depth = pending.pop()
        deepest = max(deepest, depth)
        if isinstance(item, Mapping):
            pending.extend((child, depth + 1) for child in item.values())
        elif isinstance(item, (list, tuple)):
            pending.extend((child, depth + 1) for child in item)
    return deepest


def _too_deep(value: Any) -> str | None:
    depth = nesting_depth(value)
    if depth > MAXIMUM_NESTING:
        return f"arrays or tables nested {depth} levels deep, more than the {MAXIMUM_NESTING} a case may have"
    return None


def _parse_value(text: str) -> Any:
    """A TOML value (``5``, ``false``, ``[0, 120]``, ``"x"``), or else the text itself; a value
    nested too deeply to parse is an :class:`_Invalid`."""
    try:
        return tomllib.loads(f"value = {text}")["value"]
    except tomllib.TOMLDecodeError:
        return text
    except RecursionError:
        raise _Invalid(f"arrays or tables nested more than the {MAXIMUM_NESTING} levels a case may have") from None


def parse_override(text: str) -> tuple[str, Any]:
    """Split ``"dotted.path=VALUE"`` into the path and the value read as TOML (else a string).

    Raises :class:`CaseError` (file ``"override"``) when the text is not of that form.
    """
    if not isinstance(text, str) or "=" not in text:
        raise CaseError(_OVERRIDE, str(text), "an override is DOTTED.PATH=VALUE, e.g. waves.height=5")
    path, _, value = text.partition("=")
    path = path.strip()
    if _parse_path(path) is None:
        raise CaseError(_OVERRIDE, path, "is not a dotted path like waves.height or mooring.segments[1].length")
    try:
        return path, _parse_value(value.strip())
    except _Invalid as error:
        raise CaseError(_OVERRIDE, path, error.reason) from None


def _overrides(overrides: Sequence[str] | Mapping[str, Any] | str) -> list[tuple[_KeyPath, Any]]:
    if isinstance(overrides, str):
        overrides = [overrides]
    if not isinstance(overrides, (Mapping, list, tuple)):
        raise InputError(
            "overrides must be DOTTED.PATH=VALUE strings or a mapping {dotted.path: value}, "
            f"got {_kind(overrides)}"
        )
    items = list(overrides.items()) if isinstance(overrides, Mapping) else [parse_override(text) for text in overrides]
    out = []
    for dotted, value in items:
        path = _parse_path(dotted) if isinstance(dotted, str) else None
        if path is None:
            raise CaseError(
                _OVERRIDE, str(dotted), "is not a dotted path like waves.height or mooring.segments[1].length"
            )
        if path[0] == "extends":
            raise CaseError(_OVERRIDE, dotted, "cannot be overridden: load the other case instead")
        too_deep = _too_deep(value)
        if too_deep:
            raise CaseError(_OVERRIDE, dotted, too_deep)
        out.append((path, value))
    return out


def _apply(table: dict[str, Any], path: _KeyPath, value: Any, source: str) -> None:
    node: Any = table
    for depth, key in enumerate(path):
        last = depth == len(path) - 1
        if isinstance(key, int):
            if not isinstance(node, list):
                raise CaseError(source, _format_path(path), f"{_format_path(path[:depth])} is not an array")
            if key >= len(node):
                raise CaseError(
                    source, _format_path(path), f"{_format_path(path[:depth])} has {len(node)} entries, no index {key}"
                )
        elif not isinstance(node, dict):
            raise CaseError(source, _format_path(path), f"{_format_path(path[:depth])} is {_kind(node)}, not a table")
        elif not last and key not in node:
            node[key] = [] if isinstance(path[depth + 1], int) else {}
        if last:
            if value is None:  # back to the default
                if isinstance(node, dict):
                    node.pop(key, None)
                else:
                    raise CaseError(source, _format_path(path), "an array entry cannot be removed")
            else:
                node[key] = copy.deepcopy(value)
        else:
            node = node[key]


def _is_shipped_name(name: str | os.PathLike[str]) -> bool:
    return isinstance(name, str) and not name.endswith(".toml") and "/" not in name and os.sep not in name


def _shipped_dir() -> Traversable:
    return resources.files("spardyn").joinpath("cases")


def shipped_cases() -> list[str]:
    """Names of the cases shipped with spardyn, sorted (``load_case(name)`` reads one)."""
    return sorted(
        entry.name.removesuffix(".toml")
        for entry in _shipped_dir().iterdir()
        if entry.is_file() and entry.name.endswith(".toml")
    )


@dataclass
class _File:
    text: str
    source: str  # a path, or "shipped:NAME"
    base: Traversable | Path  # what a relative ``extends`` is relative to
    stem: str


def _read(name_or_path: str | os.PathLike[str], base: Traversable | Path | None, referrer: tuple[str, str] | None) -> _File:
    """Read a shipped case or a file, a relative path being relative to ``base`` (as given when
    ``None``); ``referrer`` = (file, field) that named it, for errors."""
    if _is_shipped_name(name_or_path):
        name = str(name_or_path)
        entry = _shipped_dir().joinpath(f"{name}.toml")
        if not entry.is_file():
            reason = f'no shipped case named "{name}"; shipped cases: {", ".join(shipped_cases())}'
            raise CaseError(*(referrer or (f"shipped:{name}", "")), reason)
        return _File(entry.read_text(encoding="utf-8"), f"shipped:{name}", _shipped_dir(), name)
    path = Path(name_or_path)
    if base is not None and not path.is_absolute():
        path = Path(os.path.normpath(Path(str(base.joinpath(str(path))))))

    def refused(reason: str) -> CaseError:
        return CaseError(*referrer, f"{reason}: {path}") if referrer else CaseError(str(path), "", reason)

    try:
        # Only a regular file: a FIFO would block the read, a device never end it.
        status = path.stat()
        if not stat.S_ISREG(status.st_mode):
            raise refused("not a regular file")
        if status.st_size > MAXIMUM_FILE_BYTES:
            raise refused(f"{status.st_size} bytes, more than the {MAXIMUM_FILE_BYTES} a case file may have")
        with path.open("rb") as stream:
            data = stream.read(MAXIMUM_FILE_BYTES + 1)
        if len(data) > MAXIMUM_FILE_BYTES:
            raise refused(f"more than the {MAXIMUM_FILE_BYTES} bytes a case file may have")
        text = data.decode("utf-8")
    except FileNotFoundError:
        raise refused("no such file") from None
    except UnicodeDecodeError:
        raise CaseError(str(path), "", "not UTF-8 text") from None
    except OSError as error:
        raise CaseError(str(path), "", f"cannot read: {error.strerror or error}") from None
    return _File(text, str(path), path.parent, path.stem)


def _parse_toml(file: _File) -> dict[str, Any]:
    try:
        table = tomllib.loads(file.text)
    except tomllib.TOMLDecodeError as error:
        raise CaseError(file.source, "", f"not valid TOML: {error}") from None
    except RecursionError:
        table = None
    too_deep = _too_deep(table) if table is not None else f"nested more than the {MAXIMUM_NESTING} levels a case may have"
    if too_deep or table is None:
        raise CaseError(file.source, "", f"not a case: {too_deep}")
    return table


def _leaves(table: Mapping[str, Any], path: _KeyPath = ()) -> list[_KeyPath]:
    """Paths of the values a file sets; arrays (of tables too) count as one value."""
    out: list[_KeyPath] = []
    for key, value in table.items():
        if isinstance(value, Mapping):
            out += _leaves(value, (*path, key)) or [(*path, key)]
        else:
            out.append((*path, key))
    return out


def _record(provenance: dict[_KeyPath, str], path: _KeyPath, source: str) -> None:
    """Note that ``source`` set ``path``, forgetting the records of whatever it replaced. The
    record of an array it sets one entry of stays: the other entries are still that source's."""
    for known in list(provenance):
        if known[: len(path)] == path:
            del provenance[known]
    provenance[path] = source


def _merge(parent: Mapping[str, Any], child: Mapping[str, Any]) -> dict[str, Any]:
    """Tables merge key by key; any other value of the child replaces the parent's. A table that
    changes its ``kind`` (``[waves]``) replaces the parent's: the kinds have different keys."""
    out = dict(parent)
    for key, value in child.items():
        parent_value = out.get(key)
        if isinstance(value, Mapping) and isinstance(parent_value, Mapping):
            if "kind" in value and value["kind"] != parent_value.get("kind"):
                out[key] = value
            else:
                out[key] = _merge(parent_value, value)
        else:
            out[key] = value
    return out


def _resolve(
    table: dict[str, Any], source: str, base: Traversable | Path, chain: tuple[str, ...]
) -> tuple[dict[str, Any], dict[_KeyPath, str]]:
    """Apply ``extends`` (recursively): the merged table and which file set each value."""
    own = {key: value for key, value in table.items() if key != "extends"}
    provenance: dict[_KeyPath, str] = {}
    merged: dict[str, Any] = {}
    if "extends" in table:
        parent_name = table["extends"]
        if not isinstance(parent_name, str) or not parent_name.strip():
            raise CaseError(
                source, "extends", f"must be a shipped case name or a path to a .toml file, got {_kind(parent_name)}"
            )
        parent = _read(parent_name, base, (source, "extends"))
        if parent.source in chain:
            cycle = " -> ".join((*chain, parent.source))
            raise CaseError(source, "extends", f"extends itself: {cycle}")
        merged, provenance = _resolve(_parse_toml(parent), parent.source, parent.base, (*chain, parent.source))
        for key in ("name", "description"):  # never inherited
            merged.pop(key, None)
            provenance.pop((key,), None)
    for path in _leaves(own):
        _record(provenance, path, source)
    return _merge(merged, own), provenance

