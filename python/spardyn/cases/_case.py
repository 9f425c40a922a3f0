"""The validated case, and how an error is blamed on the file or override that set a key."""

from __future__ import annotations

import copy
import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, TypeVar

from spardyn._format import toml_dumps
from spardyn.cases._checks import _cross_check
from spardyn.cases._fields import _FieldError, _format_path, _KeyPath, _kind
from spardyn.cases._reading import (
    _OVERRIDE,
    _UNSET,
    _apply,
    _File,
    _overrides,
    _parse_path,
    _parse_toml,
    _read,
    _record,
    _resolve,
    _too_deep,
)
from spardyn.cases._schema import _SCHEMA, _validate_node
from spardyn.errors import CaseError, CaseWarning, InputError

_T = TypeVar("_T")

# The ramp when a case gives none: about two surge periods of a deep-water spar, and never more
# than a third of the run, so that the default output window (the last third) starts after it.
DEFAULT_RAMP_SECONDS = 400.0


def default_ramp_duration(duration: float) -> float:
    """``simulation.ramp_duration``'s default (s): 400 s, or a third of ``duration`` if shorter."""
    return min(DEFAULT_RAMP_SECONDS, duration / 3.0)


class Case:
    """A validated case.

    Attributes
    ----------
    data:
        The validated table: a plain nested dict with every constant default filled in and
        nothing derived (treat it as read-only; :meth:`with_overrides` makes a changed copy).
    source:
        Where it came from: a file path, ``"shipped:NAME"``, or ``"<dict>"``.
    name:
        ``data["name"]``.

    ``Case(table, source)`` validates a table (a dict as read from TOML; a relative ``extends``
    is relative to the working directory); :func:`load_case` reads a file.
    """

    __slots__ = ("_provenance", "_raw", "data", "source")
    __hash__ = None  # type: ignore[assignment]  # mutable data: compared by value, not hashable

    data: dict[str, Any]
    source: str

    def __init__(
        self, table: Mapping[str, Any], source: str = "<dict>", overrides: Sequence[str] | Mapping[str, Any] = ()
    ) -> None:
        if not isinstance(table, Mapping):
            raise InputError(f"Case: the table must be a mapping of the case's keys, got {_kind(table)}")
        too_deep = _too_deep(table)
        if too_deep:
            raise CaseError(source, "", f"not a case: {too_deep}")
        raw, provenance = _resolve(copy.deepcopy(dict(table)), source, Path.cwd(), (source,))
        self._set(raw, provenance, source, overrides, default_name=None)

    @classmethod
    def from_toml(cls, text: str, source: str = "<string>", overrides: Sequence[str] | Mapping[str, Any] = ()) -> Case:
        """The case a TOML text describes (a relative ``extends`` is relative to the working
        directory)."""
        file = _File(text, source, Path.cwd(), source)
        return cls._build(file, overrides, default_name=None)

    @classmethod
    def _build(cls, file: _File, overrides: Sequence[str] | Mapping[str, Any], default_name: str | None) -> Case:
        raw, provenance = _resolve(_parse_toml(file), file.source, file.base, (file.source,))
        case = cls.__new__(cls)
        case._set(raw, provenance, file.source, overrides, default_name)
        return case

    def _set(
        self,
        raw: dict[str, Any],
        provenance: dict[_KeyPath, str],
        source: str,
        overrides: Sequence[str] | Mapping[str, Any],
        default_name: str | None,
    ) -> None:
        raw = copy.deepcopy(raw)
        provenance = dict(provenance)
        if default_name is not None and "name" not in raw:
            raw["name"] = default_name
        try:
            changes = _overrides(overrides)
        except CaseError as error:
            raise CaseError(source, error.field, error.reason) from None
        for path, value in changes:
            try:
                _apply(raw, path, value, source)
            except CaseError as error:
                raise CaseError(source, error.field, f"cannot override: {error.reason}") from None
            _record(provenance, path, _UNSET if value is None else _OVERRIDE)
        try:
            data = _validate_node(_SCHEMA, raw, ())
            _cross_check(data)
        except _FieldError as error:
            raise _case_error(error, provenance, source) from None
        self.data = data
        self.source = source
        self._raw = raw
        self._provenance = provenance
        self._check()

    def _check(self) -> None:
        """The core's rules of single values and across fields (``spardyn._native.check_case``),
        the first one broken raised as a :class:`~spardyn.errors.CaseError` against the file or
        override that set its key (:meth:`core`)."""
        from spardyn import _native

        try:
            self.core(_native.check_case)
        except CaseError:
            raise
        except InputError as error:  # about no key of the case: its own file
            raise CaseError(self.source, error.field or "", error.reason or str(error)) from None

    @property
    def name(self) -> str:
        return str(self.data["name"])

    def get(self, dotted: str) -> Any:
        """The value at ``dotted`` (``"waves.height"``, ``"mooring.segments[1].length"``).

        Looks in :attr:`data`, then in :meth:`native` for derived values (the output window,
        section coefficients, axial stiffness). Raises ``KeyError`` for a path in neither.
        """
        path = _parse_path(dotted)
        if path is None:
            raise KeyError(dotted)
        for table in (self.data, self.native()):
            node: Any = table
            try:
                for key in path:
                    node = node[key]
            except (KeyError, IndexError, TypeError):
                continue
            return copy.deepcopy(node)
        raise KeyError(dotted)

    def with_overrides(self, overrides: Sequence[str] | Mapping[str, Any]) -> Case:
        """A new validated case: this one with ``overrides`` applied. Derived defaults (the
        output window, section coefficients) follow the new values."""
        case = Case.__new__(Case)
        case._set(self._raw, self._provenance, self.source, overrides, default_name=None)
        return case

    def to_toml(self) -> str:
        """The case as a self-contained TOML text (no ``extends``, every default written out)."""
        return toml_dumps(self.data, header=f"spardyn case {self.name}, saved from {self.source}")

    def save(self, path: str | Path) -> Path:
        """Write :meth:`to_toml` to ``path``; returns the path."""
        path = Path(path)
        path.write_text(self.to_toml(), encoding="utf-8")
        return path

    def native(self) -> dict[str, Any]:
        """The plain dict the Rust core reads (keys are the TOML keys).

        The validated data with, besides every default: each section's ``bottom_diameter``,
        ``top_diameter``, ``drag_coefficient`` and ``inertia_coefficient`` explicit (the
        ``diameter`` shorthand expanded, the coefficients defaulting to ``[hydrodynamics]``);
        each segment's (of ``[mooring]`` and of every ``[[mooring.lines]]``) ``axial_stiffness``
        explicit (``youngs_modulus * effective_area`` when not given; ``None`` without either,
        which the core refuses), its optional keys present
        as ``None`` when absent and ``minimum_breaking_load`` (a design key,
        :mod:`spardyn.design.utilisation`) left out (the first segment's ``length`` is ``None``
        when it is derived from the initial configuration); the mooring's optional keys left out
        when absent;
        ``damping.rayleigh_periods`` ``None`` when absent; ``simulation.ramp_duration``
        400 s, or a third of the duration when that is shorter, when absent;
        ``simulation.output_window`` a 2-list (the last third of the duration when absent). Angles stay in degrees.
        """
        data = copy.deepcopy(self.data)
        hydrodynamics = data["hydrodynamics"]
        sections = []
        for section in data["spar"]["sections"]:
            diameter = section.get("diameter")
            sections.append(
                {
                    "length": section["length"],
                    "bottom_diameter": section.get("bottom_diameter", diameter),
                    "top_diameter": section.get("top_diameter", diameter),
                    "drag_coefficient": section.get("drag_coefficient", hydrodynamics["drag_coefficient"]),
                    "inertia_coefficient": section.get("inertia_coefficient", hydrodynamics["inertia_coefficient"]),
                }
            )
        data["spar"]["sections"] = sections
        mooring = data["mooring"]
        modulus = mooring["youngs_modulus"]
        for table in (mooring, *mooring.get("lines", ())):
            for segment in table.get("segments", ()):
                segment.pop("minimum_breaking_load", None)  # a design key: the core has no use for it
                for key in ("length", "effective_area", "maximum_tension"):
                    segment.setdefault(key, None)
                if segment.get("axial_stiffness") is None and segment["effective_area"] is not None:
                    segment["axial_stiffness"] = modulus * segment["effective_area"]
        if data["waves"]["kind"] != "regular":
            for key in ("frequency_min", "frequency_max", "spreading_exponent"):
                data["waves"].setdefault(key, None)
        data["damping"].setdefault("rayleigh_periods", None)
        simulation = data["simulation"]
        duration = simulation["duration"]
        simulation.setdefault("ramp_duration", default_ramp_duration(duration))
        simulation.setdefault("output_window", [duration * 2.0 / 3.0, duration])
        return data

    def core(self, function: Callable[..., _T], *args: Any, **kwargs: Any) -> _T:
        """``function(self.native(), *args, **kwargs)``, a function of ``spardyn._native``,
        with an :class:`~spardyn.errors.InputError` it raises about one of this case's keys (its
        ``field``, judged with its ``involves``: a spar heavier than its hull afloat, an inertia
        too small for the mass matrix, one frequency limit against the other's default) raised
        again as a :class:`~spardyn.errors.CaseError` against the file or override that set the
        last of those keys. Errors about the call's other arguments stay as they are."""
        try:
            return function(self.native(), *args, **kwargs)
        except CaseError:
            raise
        except InputError as error:
            blamed = self.blamed(error.field, error.reason, error.involves)
            if blamed is None:
                raise
            raise blamed from error

    def blamed(self, field: str | None, reason: str | None, involves: Sequence[str] = ()) -> CaseError | None:
        """The core's complaint ``reason`` about this case's key ``field`` (dotted), judged with
        the keys ``involves``, as a :class:`~spardyn.errors.CaseError` against the file or
        override that set the last of them (its notes say where each came from); ``None`` when
        ``field`` is not a key of the case (an argument of the call, say)."""
        path = _parse_path(field) if field is not None else None
        if path is None or reason is None or not self._has(path):
            return None
        keys = [_key_path(key) for key in involves]
        judged = _FieldError(path, reason, [key for key in keys if self._has(key)])
        return _case_error(judged, self._provenance, self.source)

    def _has(self, path: _KeyPath) -> bool:
        """Whether ``path`` is a key of the case, given or derived (:meth:`get`)."""
        try:
            self.get(_format_path(path))
        except KeyError:
            return False
        return True

    @property
    def warnings(self) -> list[CaseWarning]:
        """The case's physically doubtful inputs (:class:`~spardyn.errors.CaseWarning`), each
        against the file or override that set its field; empty for a plausible case.
        :func:`spardyn.simulate` issues them with :func:`warnings.warn`."""
        from spardyn import _native

        found = []
        for name, reason, involves in self.core(_native.case_warnings):
            blamed = self.blamed(name, reason, involves)
            if blamed is None:  # no key of the case: the case's own file
                found.append(CaseWarning(self.source, name, reason))
            else:
                found.append(CaseWarning(blamed.file, blamed.field, blamed.reason))
        return found

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Case):
            return NotImplemented
        return self.data == other.data

    def __repr__(self) -> str:
        return f"Case({self.name!r}, source={self.source!r})"


def _key_path(dotted: str) -> _KeyPath:
    """The path of a dotted key the core names (a key of its own, e.g. ``drag``, is one part)."""
    return _parse_path(dotted) or (dotted,)


def _origin(provenance: Mapping[_KeyPath, str], path: _KeyPath) -> tuple[int, str] | None:
    """Which file (or override) set ``path`` last: the record of ``path`` or of the table or
    array holding it, or of a part of it (one entry of an array), whichever is latest, with its
    position in ``provenance``. Records are made in the order the values were applied (the
    furthest parent first, the overrides last, :func:`_record`), so a later position is a more
    derived source."""
    found = None
    for position, (known, source) in enumerate(provenance.items()):
        if known == path[: len(known)] or known[: len(path)] == path:
            found = (position, source)
    return found


# Defaults derived from another key (Case.native): such a value comes from where that key does.
_DERIVED: dict[_KeyPath, _KeyPath] = {
    ("simulation", "output_window"): ("simulation", "duration"),
    ("simulation", "ramp_duration"): ("simulation", "duration"),
}


def _case_error(error: _FieldError, provenance: Mapping[_KeyPath, str], source: str) -> CaseError:
    """The CaseError for a failed check, blamed on the file that set the value; for a check
    across fields, on the one that set the last of them (a child case, an override), with where
    each came from when that was not one place (or a value was derived from another key)."""
    origins: dict[_KeyPath, tuple[int, str] | None] = {}
    notes: dict[_KeyPath, str] = {}
    for path in (error.path, *error.involves):
        origin = _origin(provenance, path)
        if origin is None and path in _DERIVED:
            origin = _origin(provenance, _DERIVED[path])
            notes[path] = f"{_format_path(path)} derived from {_format_path(_DERIVED[path])} {_set_by(origin)}"
        origins[path] = origin
    latest = max((origin for origin in origins.values() if origin is not None), default=None)
    by_override = latest is not None and latest[1] in (_OVERRIDE, _UNSET)
    reason = error.reason
    if notes or len({origin[1] if origin else None for origin in origins.values()}) > 1:
        described = [
            notes.get(path, f"{_format_path(path)} {_set_by(origin)}") for path, origin in origins.items()
        ]
        reason = f"{reason} ({'; '.join(described)})"
    elif by_override:
        reason = f"{reason} ({_set_by(latest)})"
    blamed = source if latest is None or by_override else latest[1]
    return CaseError(blamed, _format_path(error.path), reason)


def _set_by(origin: tuple[int, str] | None) -> str:
    if origin is None:
        return "is the default"
    return {_OVERRIDE: "set by an override", _UNSET: "unset by an override"}.get(origin[1], f"set in {origin[1]}")


def load_case(name_or_path: str | os.PathLike[str], overrides: Sequence[str] | Mapping[str, Any] = ()) -> Case:
    """Read and validate a case.

    ``name_or_path``: a shipped case name (no ``.toml`` suffix, no path separator, e.g.
    ``"paper-B"``; see :func:`shipped_cases`) or the path of a TOML file. ``overrides``:
    ``"dotted.path=VALUE"`` strings or a ``{dotted.path: value}`` mapping, applied after loading
    and validated like the file. ``name`` defaults to the file's stem.

    Raises :class:`~spardyn.errors.CaseError` naming the file, the field and the reason.
    """
    if not isinstance(name_or_path, (str, os.PathLike)):
        raise InputError(f"load_case: the case must be a shipped case name or a path, got {_kind(name_or_path)}")
    file = _read(name_or_path, None, None)
    return Case._build(file, overrides, default_name=file.stem)
