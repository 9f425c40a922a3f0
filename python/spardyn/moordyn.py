"""MoorDyn input files as a case's ``[mooring]`` table (``spardyn import moordyn``).

A MoorDyn input file (v2; v1's naming tolerated) describes a mooring system as line types,
points and lines (docs/moordyn.md). spardyn's lines are quasi-static catenaries from a fairlead
on the platform to an anchor on the seabed, made of segments joined at points that may carry a
mass and a displaced volume. The import follows each chain of MoorDyn lines from a fairlead
(a ``Vessel``/``Coupled`` point, or a point on a coupled body) through free points joining two
lines each to a ``Fixed`` point on the seabed, and writes it as one ``[[mooring.lines]]`` entry:

- ``fairlead = [x, y, z]``: the fairlead point's coordinates (m), relative to the platform's
  reference point (the still-water level on the axis) at the undisplaced pose;
- ``anchor = [x, y]``: the anchor point's horizontal coordinates (m);
- ``segments``: one a MoorDyn line, from the fairlead down: ``length`` = UnstrLen,
  ``diameter`` = Diam, ``axial_stiffness`` = EA and the weight in water
  ``weight_per_length = (MassDen - rho pi Diam^2 / 4) g`` (N/m; Diam is MoorDyn's
  volume-equivalent diameter);
- ``points``: a free point between two segments with a mass M (kg) or a volume V (m^3),
  ``after`` the segment above it.

Segments and points the same on every line are written once, in ``[mooring]``. Whatever the
file holds that a quasi-static catenary cannot carry (line hydrodynamics, internal damping,
bending stiffness, the discretisation, options such as the time step, points and lines off a
fairlead-to-anchor chain, rods and bodies) is listed in a comment block at the top of the
output and returned in :attr:`MoorDynImport.not_carried`, never dropped silently.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from spardyn._format import toml_dumps
from spardyn.errors import SpardynError

__all__ = [
    "DEFAULT_GRAVITY",
    "DEFAULT_WATER_DENSITY",
    "MoorDynError",
    "MoorDynImport",
    "main",
    "parse_moordyn",
    "read_moordyn",
]

DEFAULT_WATER_DENSITY = 1025.0  # kg/m^3, MoorDyn's rho default
DEFAULT_GRAVITY = 9.80665  # m/s^2, standard gravity (OpenFAST's; MoorDyn-C's own default is 9.81)
SEABED_TOLERANCE = 1e-3  # m: a fixed point within this of z = -depth is on the seabed


class MoorDynError(SpardynError, ValueError):
    """A MoorDyn input file that cannot be read: ``FILE:LINE: REASON`` (``line`` is ``None``
    when the problem concerns the file as a whole)."""

    def __init__(self, file: str, line: int | None, reason: str) -> None:
        self.file, self.line, self.reason = str(file), line, reason
        super().__init__(f"{self.file}:{line}: {reason}" if line is not None else f"{self.file}: {reason}")

    def __reduce__(self) -> tuple[type, tuple[str, int | None, str]]:
        return (type(self), (self.file, self.line, self.reason))


# ---------------------------------------------------------------------------------------------
# Sections and rows.

# A header line: dashes, a key phrase, optionally more dashes ("---- LINE TYPES ----").
_HEADER = re.compile(r"^\s*-{3,}\s*(?P<phrase>[^-].*?)?\s*-*\s*$")
_COMMENT = re.compile(r"[!#%]")

# The key phrases of each section, upper case; v1's names beside v2's.
_SECTIONS: dict[str, tuple[str, ...]] = {
    "line_types": ("LINE TYPES", "LINE TYPE", "LINE DICTIONARY"),
    "rod_types": ("ROD TYPES", "ROD DICTIONARY"),
    "bodies": ("BODIES", "BODY LIST", "BODY PROPERTIES"),
    "rods": ("RODS", "ROD LIST", "ROD PROPERTIES"),
    "points": ("POINTS", "POINT LIST", "POINT PROPERTIES", "CONNECTION PROPERTIES", "CONNECTIONS", "NODE PROPERTIES"),
    "lines": ("LINES", "LINE LIST", "LINE PROPERTIES"),
    "failure": ("FAILURE",),
    "control": ("CONTROL",),
    "external_loads": ("EXTERNAL LOADS",),
    "options": ("OPTIONS", "SOLVER OPTIONS"),
    "outputs": ("OUTPUTS", "OUTPUT", "OUTPUT LIST"),
    "end": ("NEED THIS LINE", ""),  # the last line; "": a line of dashes alone
}
_KIND_OF_PHRASE = {phrase: kind for kind, phrases in _SECTIONS.items() for phrase in phrases}
# Sections that are tables: a column-name line and a units line come before the rows.
_TABLES = ("line_types", "rod_types", "bodies", "rods", "points", "lines", "failure", "control", "external_loads")
_SECTION_NAMES = {kind: phrases[0] for kind, phrases in _SECTIONS.items()}


@dataclass(frozen=True)
class _Row:
    line: int  # 1-based line number in the file
    tokens: tuple[str, ...]


@dataclass
class _Section:
    kind: str
    phrase: str
    line: int
    columns: tuple[str, ...] = ()  # the column-name line of a table
    rows: list[_Row] = field(default_factory=list)


def _split_sections(text: str, source: str) -> tuple[dict[str, _Section], list[_Section]]:
    """The file's sections by kind, and the others: those whose key phrase is not MoorDyn's and
    what follows the last line (``need this line``, dashes alone), whose rows are skipped. The
    title section (``MoorDyn Input File``) and the text before it are free text."""
    sections: dict[str, _Section] = {}
    skipped: list[_Section] = []
    current: _Section | None = None
    preamble = 0  # lines of a table's column names and units still to skip
    for number, raw in enumerate(text.splitlines(), start=1):
        header = _HEADER.match(raw)
        if header:
            phrase = " ".join((header["phrase"] or "").upper().split())
            kind = "front" if phrase.startswith("MOORDYN") else _KIND_OF_PHRASE.get(phrase, "unknown")
            current = _Section(kind, phrase, number)
            if kind in ("unknown", "end"):
                skipped.append(current)
            elif kind != "front":
                if kind in sections:
                    first = sections[kind]
                    raise MoorDynError(source, number, f"a second {phrase} section (the first is at line {first.line})")
                sections[kind] = current
            preamble = 2 if kind in _TABLES else 0
            continue
        if current is None or current.kind == "front":
            continue  # free text: the title, notes, the Echo flag
        if preamble:
            if raw.strip():
                if preamble == 2:
                    current.columns = tuple(raw.split())
                preamble -= 1
            continue
        tokens = tuple(_COMMENT.split(raw, maxsplit=1)[0].split())
        if not tokens:
            continue
        if current.kind == "outputs" and tokens[0].upper() == "END":
            current = None
            continue
        current.rows.append(_Row(number, tokens))
    return sections, skipped


def _number(token: str, source: str, row: _Row, what: str) -> float:
    try:
        value = float(token.replace("D", "E").replace("d", "e"))  # Fortran's 1.0D6 too
    except ValueError:
        raise MoorDynError(source, row.line, f"{what} must be a number, got {token!r}") from None
    if not math.isfinite(value):
        raise MoorDynError(source, row.line, f"{what} must be a finite number, got {token!r}")
    return value


def _positive(token: str, source: str, row: _Row, what: str) -> float:
    value = _number(token, source, row, what)
    if value <= 0.0:
        raise MoorDynError(source, row.line, f"{what} must be > 0, got {token}")
    return value


def _integer(token: str, source: str, row: _Row, what: str) -> int:
    if not re.fullmatch(r"[+-]?\d+", token):
        raise MoorDynError(source, row.line, f"{what} must be a whole number, got {token!r}")
    return int(token)


def _nonzero(names: Sequence[str], tokens: Sequence[str]) -> list[str]:
    """``"NAME = VALUE"`` for each token that is not a zero (an unreadable one is shown as is)."""
    out = []
    for name, token in zip(names, tokens, strict=False):
        try:
            if float(token.replace("D", "E").replace("d", "e")) == 0.0:
                continue
        except ValueError:
            pass
        out.append(f"{name} = {token}")
    return out


# ---------------------------------------------------------------------------------------------
# Line types, points, lines.

# The columns after Name, Diam, MassDen and EA: v1's (9 columns in all) and v2's (10 to 13).
_V1_TYPE_EXTRAS = ("BA/-zeta", "Can", "Cat", "Cdn", "Cdt")
_V2_TYPE_EXTRAS = ("BA/-zeta", "EI", "Cd", "Ca", "CdAx", "CaAx", "Cl", "dF", "cF")


@dataclass(frozen=True)
class _LineType:
    name: str
    diameter: float  # m, volume-equivalent
    mass_density: float  # kg/m, in air
    axial_stiffness: float  # N
    line: int
    dropped: tuple[str, ...]  # "NAME = VALUE" of what is not carried over


def _line_types(section: _Section, source: str) -> dict[str, _LineType]:
    types: dict[str, _LineType] = {}
    for row in section.rows:
        count = len(row.tokens)
        if count < 4 or count > 4 + len(_V2_TYPE_EXTRAS):
            raise MoorDynError(
                source,
                row.line,
                f"LINE TYPES: expected Name Diam MassDen EA and up to 9 more columns, got {count} values",
            )
        name, diameter, mass, stiffness = row.tokens[:4]
        if name in types:
            raise MoorDynError(
                source, row.line, f"LINE TYPES: duplicate type {name!r} (first at line {types[name].line})"
            )
        stiffnesses = stiffness.split("|")
        extras = _V1_TYPE_EXTRAS if count == 4 + len(_V1_TYPE_EXTRAS) else _V2_TYPE_EXTRAS
        dropped = _nonzero(extras, row.tokens[4:])
        if len(stiffnesses) > 1:
            dropped.insert(
                0, f"EA = {stiffness} (the static EA {stiffnesses[0]} is taken; the dynamic part is dropped)"
            )
        types[name] = _LineType(
            name,
            _positive(diameter, source, row, f"LINE TYPES {name}: Diam (m)"),
            _positive(mass, source, row, f"LINE TYPES {name}: MassDen (kg/m)"),
            _positive(
                stiffnesses[0], source, row, f"LINE TYPES {name}: EA (N; a nonlinear stiffness table is not supported)"
            ),
            row.line,
            tuple(dropped),
        )
    return types


# Attachment words of points, upper case.
_FIXED = ("FIXED", "FIX", "ANCHOR")
_VESSEL = ("VESSEL", "VES", "COUPLED", "CPLD", "FAIRLEAD")
_FREE = ("FREE", "CONNECT", "CON", "POINT")
_BODY = re.compile(r"BODY(\d+)")
_TURBINE = re.compile(r"TURBINE(\d+)")
_V2_POINT_EXTRAS: tuple[str, ...] = ("CdA", "Ca")
_V1_POINT_EXTRAS: tuple[str, ...] = ("FX", "FY", "FZ", "CdA", "CA")


@dataclass(frozen=True)
class _Point:
    id: int
    attachment: str  # as written
    kind: str  # "fixed", "vessel", "free", "body", "turbine"
    body: int | None
    position: tuple[float, float, float]  # m, as written
    mass: float  # kg
    volume: float  # m^3
    line: int
    dropped: tuple[str, ...]


def _points(section: _Section, source: str) -> dict[int, _Point]:
    points: dict[int, _Point] = {}
    for row in section.rows:
        count = len(row.tokens)
        if count == 7 + len(_V1_POINT_EXTRAS):
            extras = _V1_POINT_EXTRAS
        elif count == 7 + len(_V2_POINT_EXTRAS):
            extras = _V2_POINT_EXTRAS
        else:
            raise MoorDynError(
                source,
                row.line,
                f"POINTS: expected ID Attachment X Y Z Mass Volume CdA Ca (v2) or v1's 12 columns "
                f"(Node Type X Y Z M V FX FY FZ CdA CA), got {count} values",
            )
        number = _integer(row.tokens[0], source, row, "POINTS: ID")
        if number in points:
            raise MoorDynError(source, row.line, f"POINTS: duplicate ID {number} (first at line {points[number].line})")
        attachment = row.tokens[1]
        word = attachment.upper()
        body = None
        if word in _FIXED:
            kind = "fixed"
        elif word in _VESSEL:
            kind = "vessel"
        elif word in _FREE:
            kind = "free"
        elif match := _BODY.fullmatch(word):
            kind, body = "body", int(match[1])
        elif _TURBINE.fullmatch(word):
            kind = "turbine"
        else:
            raise MoorDynError(
                source,
                row.line,
                f"POINTS {number}: unknown attachment {attachment!r} (expected Fixed, Vessel or Coupled, Free or "
                f"Connect, Body#, Turbine#)",
            )
        x, y, z = (
            _number(token, source, row, f"POINTS {number}: {axis} (m)") for token, axis in zip(row.tokens[2:5], "XYZ")
        )
        mass = _number(row.tokens[5], source, row, f"POINTS {number}: Mass (kg)")
        volume = _number(row.tokens[6], source, row, f"POINTS {number}: Volume (m^3)")
        if mass < 0.0 or volume < 0.0:
            raise MoorDynError(
                source, row.line, f"POINTS {number}: Mass and Volume must be >= 0, got {mass:g} and {volume:g}"
            )
        dropped = _nonzero(extras, row.tokens[7:])
        points[number] = _Point(number, attachment, kind, body, (x, y, z), mass, volume, row.line, tuple(dropped))
    return points


# A line's end: a point ID, written bare or after P, Point, C or Con ("3", "P3"), or a rod end
# ("R1A", "Rod1B").
_POINT_END = re.compile(r"(?:P|POINT|C|CON)?(\d+)", re.IGNORECASE)
_ROD_END = re.compile(r"(?:R|ROD)(\d+)([AB])", re.IGNORECASE)


@dataclass(frozen=True)
class _Line:
    id: int
    type: str
    ends: tuple[int | str, int | str]  # (AttachA, AttachB): a point ID or a rod end "R1A"
    length: float  # m, unstretched
    segments: str  # NumSegs as written
    outputs: str
    line: int


def _lines(section: _Section, source: str, types: Mapping[str, _LineType], points: Mapping[int, _Point]) -> list[_Line]:
    # v1 (LINE PROPERTIES): Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags;
    # v2 (LINES): ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs. The column names
    # tell them apart, else the section's name.
    names = " ".join(section.columns).upper()
    v1 = "NODEANCH" in names or "NODEFAIR" in names or ("ATTACH" not in names and section.phrase == "LINE PROPERTIES")
    order = ("length", "segments", "a", "b") if v1 else ("a", "b", "length", "segments")
    lines: list[_Line] = []
    seen: dict[int, int] = {}
    for row in section.rows:
        if len(row.tokens) not in (6, 7):
            columns = (
                "Line LineType UnstrLen NumSegs NodeAnch NodeFair"
                if v1
                else "ID LineType AttachA AttachB UnstrLen NumSegs"
            )
            raise MoorDynError(
                source, row.line, f"LINES: expected {columns} and the outputs, got {len(row.tokens)} values"
            )
        number = _integer(row.tokens[0], source, row, "LINES: ID")
        if number in seen:
            raise MoorDynError(source, row.line, f"LINES: duplicate ID {number} (first at line {seen[number]})")
        seen[number] = row.line
        kind = row.tokens[1]
        if kind not in types:
            known = ", ".join(types) or "none"
            raise MoorDynError(source, row.line, f"LINES {number}: LineType {kind!r} is not in LINE TYPES ({known})")
        value = dict(zip(order, row.tokens[2:6], strict=True))
        ends: list[int | str] = []
        for key, label in (("a", "AttachA"), ("b", "AttachB")):
            token = value[key]
            if rod := _ROD_END.fullmatch(token):
                ends.append(f"R{int(rod[1])}{rod[2].upper()}")
                continue
            if not (match := _POINT_END.fullmatch(token)):
                raise MoorDynError(
                    source, row.line, f"LINES {number}: {label} must be a point ID or a rod end R#A/R#B, got {token!r}"
                )
            point = int(match[1])
            if point not in points:
                raise MoorDynError(source, row.line, f"LINES {number}: {label} = {point}: no such point in POINTS")
            ends.append(point)
        length = _positive(value["length"], source, row, f"LINES {number}: UnstrLen (m)")
        _integer(value["segments"], source, row, f"LINES {number}: NumSegs")
        outputs = row.tokens[6] if len(row.tokens) == 7 else "-"
        lines.append(_Line(number, kind, (ends[0], ends[1]), length, value["segments"], outputs, row.line))
    return lines


@dataclass(frozen=True)
class _Body:
    id: int
    attachment: str
    pose: tuple[float, ...]  # X0 Y0 Z0 (m) r0 p0 y0 (deg)
    line: int


def _bodies(section: _Section | None, source: str) -> dict[int, _Body]:
    bodies: dict[int, _Body] = {}
    for row in section.rows if section else ():
        if len(row.tokens) < 8:
            raise MoorDynError(
                source, row.line, f"BODIES: expected ID Attachment X0 Y0 Z0 r0 p0 y0 ..., got {len(row.tokens)} values"
            )
        number = _integer(row.tokens[0], source, row, "BODIES: ID")
        pose = tuple(_number(token, source, row, f"BODIES {number}: pose") for token in row.tokens[2:8])
        bodies[number] = _Body(number, row.tokens[1], pose, row.line)
    return bodies


# ---------------------------------------------------------------------------------------------
# The environment.


@dataclass(frozen=True)
class _Setting:
    value: float
    source: str  # where the value came from, for the comment block


def _options(section: _Section | None, source: str) -> dict[str, tuple[str, _Row]]:
    """OPTIONS rows ``VALUE KEY [description]`` by lower-case key."""
    options: dict[str, tuple[str, _Row]] = {}
    for row in section.rows if section else ():
        if len(row.tokens) < 2:
            raise MoorDynError(source, row.line, f"OPTIONS: expected VALUE KEY, got {' '.join(row.tokens)!r}")
        options[row.tokens[1].lower()] = (row.tokens[0], row)
    return options


_OPTION_KEYS = {
    "water_density": ("rho", "rhow", "wtrdnsty"),
    "gravity": ("g", "gravity"),
    "water_depth": ("wtrdpth", "depth"),
}


def _setting(name: str, given: float | None, options: Mapping[str, tuple[str, _Row]], source: str) -> _Setting | None:
    """The flag's value, else the file's OPTIONS entry, else ``None``."""
    found = next((options[key] for key in _OPTION_KEYS[name] if key in options), None)
    flag = "--" + name.replace("_", "-")
    if given is not None:
        if not (math.isfinite(given) and given > 0.0):
            raise MoorDynError(source, None, f"{name} ({flag}) must be a finite number > 0, got {given!r}")
        return _Setting(given, f"{flag}; the file's {found[1].tokens[1]} = {found[0]} not used" if found else flag)
    if found is None:
        return None
    token, row = found
    hint = f" (a bathymetry file is not supported: give {flag})" if name == "water_depth" else ""
    return _Setting(
        _positive(token, source, row, f"OPTIONS {row.tokens[1]}{hint}"), f"OPTIONS {row.tokens[1]}, line {row.line}"
    )


# ---------------------------------------------------------------------------------------------
# Chains of lines from a fairlead to an anchor.


@dataclass(frozen=True)
class _Chain:
    lines: tuple[_Line, ...]  # from the fairlead down
    points: tuple[int | str, ...]  # fairlead, links..., anchor (a rod end where a chain failed)


def _fmt(value: float) -> str:
    return f"{value:.10g}"


def _ids(lines: Sequence[_Line]) -> str:
    return ", ".join(str(line.id) for line in lines)


def _named(lines: Sequence[_Line]) -> str:
    """``"line 2"`` or ``"lines 2, 1"``."""
    return f"line{'s' if len(lines) > 1 else ''} {_ids(lines)}"


class _System:
    """The file's points and lines with each point's role on a chain."""

    def __init__(
        self,
        points: Mapping[int, _Point],
        lines: Sequence[_Line],
        bodies: Mapping[int, _Body],
        depth: float,
        source: str,
    ) -> None:
        self.points, self.lines, self.depth = points, lines, depth
        self.at: dict[int, list[_Line]] = {number: [] for number in points}
        for line in lines:
            for end in line.ends:
                if isinstance(end, int):
                    self.at[end].append(line)
        self.fairleads: dict[int, tuple[float, float, float]] = {}
        self.problems: dict[int, str] = {}  # why a point is neither a fairlead, a link nor an anchor
        for point in points.values():
            self._classify(point, bodies, source)

    def _classify(self, point: _Point, bodies: Mapping[int, _Body], source: str) -> None:
        x, y, z = point.position
        if point.kind == "vessel":
            self.fairleads[point.id] = point.position
        elif point.kind == "fixed" and abs(z + self.depth) > SEABED_TOLERANCE:
            self.problems[point.id] = (
                f"point {point.id} ({point.attachment}) at z = {_fmt(z)} m is fixed but not on the seabed "
                f"(z = -{_fmt(self.depth)} m): not an anchor"
            )
        elif point.kind == "turbine":
            self.problems[point.id] = (
                f"point {point.id} ({point.attachment}): a FAST.Farm turbine's point, not imported"
            )
        elif point.kind == "body":
            body = bodies.get(point.body or 0)
            if body is None:
                raise MoorDynError(source, point.line, f"POINTS {point.id}: {point.attachment}: no such body in BODIES")
            if body.attachment.upper() not in _VESSEL:
                self.problems[point.id] = (
                    f"point {point.id} ({point.attachment}) is on body {body.id} ({body.attachment}), "
                    f"not a body coupled to the platform: not a fairlead"
                )
            elif any(body.pose[3:]):
                self.problems[point.id] = (
                    f"point {point.id} ({point.attachment}) is on body {body.id}, rotated by r0 p0 y0 = "
                    f"{', '.join(_fmt(angle) for angle in body.pose[3:])} deg: not imported (give the body unrotated)"
                )
            else:
                self.fairleads[point.id] = (x + body.pose[0], y + body.pose[1], z + body.pose[2])

    def role(self, number: int | str) -> str:
        if isinstance(number, str):
            return "rod"
        if number in self.problems:
            return "other"
        if number in self.fairleads:
            return "fairlead"
        return {"fixed": "anchor", "free": "free"}.get(self.points[number].kind, "other")

    def chains(self) -> tuple[list[_Chain], list[str]]:
        """The fairlead-to-anchor chains, and what stopped the other lines."""
        chains: list[_Chain] = []
        problems: list[str] = []
        visited: set[int] = set()
        for start in self.lines:
            for fairlead in start.ends:
                if start.id in visited or self.role(fairlead) != "fairlead":
                    continue
                chain, problem = self._walk(int(fairlead), start, visited)
                if problem is None:
                    chains.append(chain)
                else:
                    problems.append(f"{_named(chain.lines)} from fairlead point {fairlead}: {problem}; not imported")
        for line in self.lines:
            if line.id not in visited:
                problems.append(
                    f"line {line.id} (points {line.ends[0]} to {line.ends[1]}): not on a chain from a fairlead "
                    f"through free points joining two lines each to an anchor on the seabed; not imported"
                )
        return chains, problems

    def _walk(self, fairlead: int, line: _Line, visited: set[int]) -> tuple[_Chain, str | None]:
        lines: list[_Line] = [line]
        points: list[int | str] = [fairlead]
        here: int | str = fairlead
        while True:
            visited.add(line.id)
            there = line.ends[1] if line.ends[0] == here else line.ends[0]
            points.append(there)
            chain = _Chain(tuple(lines), tuple(points))
            role = self.role(there)
            if there == here:
                return chain, f"line {line.id} starts and ends at point {here}"
            if role == "anchor":
                return chain, None
            if role == "rod":
                return chain, f"line {line.id} ends at the rod end {there} (rods are not carried over)"
            if role == "fairlead":
                return (
                    chain,
                    f"line {line.id} ends at point {there}, another fairlead (a line between two platform points)",
                )
            if role == "other":
                return chain, self.problems[int(there)]
            joined = self.at[int(there)]
            if len(joined) != 2:
                what = (
                    "ends in the water (a free end)"
                    if len(joined) == 1
                    else f"joins {len(joined)} lines ({_ids(joined)}): a branch"
                )
                return chain, f"free point {there} {what}, not a link between two segments"
            following = joined[1] if joined[0] is line else joined[0]
            if following.id in visited:
                return chain, f"line {following.id} after free point {there} is on another chain (a loop)"
            here, line = there, following
            lines.append(line)


# ---------------------------------------------------------------------------------------------
# The import.


@dataclass
class MoorDynImport:
    """A MoorDyn file's mooring in case keys.

    Attributes
    ----------
    mooring:
        The ``[mooring]`` table: ``lines`` (one table a chain, with ``fairlead`` and
        ``anchor``) and, where every line has the same, ``segments`` and ``points``.
    not_carried:
        What the file holds that the table does not, one sentence an item.
    notes:
        Where the table's numbers came from: the water density, gravity and depth used, and
        which MoorDyn lines and points each ``mooring.lines`` entry is.
    source:
        The file read.
    """

    mooring: dict[str, Any]
    not_carried: list[str]
    notes: list[str]
    source: str

    def to_toml(self) -> str:
        """The ``[mooring]`` table as TOML, the notes and what was not carried over first as
        comments."""
        header = [*self.notes, "", "Not carried over:"]
        header += [f"- {item}" for item in self.not_carried] or ["- nothing"]
        return toml_dumps({"mooring": self.mooring}, header="\n".join(header))


def read_moordyn(
    path: str | Path,
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    water_depth: float | None = None,
) -> MoorDynImport:
    """Read a MoorDyn input file (:func:`parse_moordyn`)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise MoorDynError(str(path), None, f"cannot read: {error}") from None
    return parse_moordyn(text, str(path), water_density=water_density, gravity=gravity, water_depth=water_depth)


def parse_moordyn(
    text: str,
    source: str = "<text>",
    *,
    water_density: float | None = None,
    gravity: float | None = None,
    water_depth: float | None = None,
) -> MoorDynImport:
    """A MoorDyn input file's text as a ``[mooring]`` table.

    ``water_density`` (kg/m^3), ``gravity`` (m/s^2) and ``water_depth`` (m) take the place of
    the file's OPTIONS ``rho``, ``g`` and ``WtrDpth``; without either the density is 1025 and
    gravity 9.80665, and the depth is the deepest fixed point's. Raises :class:`MoorDynError`
    naming the file, the line and the reason.
    """
    sections, skipped = _split_sections(text, source)
    for kind in ("line_types", "points", "lines"):
        if kind not in sections:
            raise MoorDynError(
                source,
                None,
                f"no {_SECTION_NAMES[kind]} section (a header line like '---- {_SECTION_NAMES[kind]} ----')",
            )
    types = _line_types(sections["line_types"], source)
    points = _points(sections["points"], source)
    lines = _lines(sections["lines"], source, types, points)
    bodies = _bodies(sections.get("bodies"), source)
    options = _options(sections.get("options"), source)

    rho = _setting("water_density", water_density, options, source) or _Setting(DEFAULT_WATER_DENSITY, "the default")
    g = _setting("gravity", gravity, options, source) or _Setting(DEFAULT_GRAVITY, "the default")
    depth = _setting("water_depth", water_depth, options, source) or _deepest_fixed_point(points, source)

    system = _System(points, lines, bodies, depth.value, source)
    chains, problems = system.chains()
    not_carried = list(system.problems.values())
    not_carried += problems
    if not chains:
        raise MoorDynError(
            source, None, "no line runs from a fairlead to an anchor on the seabed: " + "; ".join(not_carried)
        )

    used = {line.type for chain in chains for line in chain.lines}
    entries = [_entry(chain, types, points, system, rho.value, g.value, source, not_carried) for chain in chains]
    mooring = _hoisted(entries)

    not_carried += _not_carried(types, used, points, chains, lines, options, sections, skipped)
    notes = [
        f"[mooring] imported from the MoorDyn file {source} by `spardyn import moordyn`.",
        (
            f"Water density {_fmt(rho.value)} kg/m^3 ({rho.source}), gravity {_fmt(g.value)} m/s^2 ({g.source}), "
            f"water depth {_fmt(depth.value)} m ({depth.source}): give [site] the same."
        ),
        "weight_per_length = (MassDen - rho pi Diam^2 / 4) g, the weight in water (N/m).",
        "fairlead: relative to the platform's reference point (the still-water level on the axis) at the zero pose.",
    ]
    for index, chain in enumerate(chains):
        via = f" via points {', '.join(map(str, chain.points[1:-1]))}" if len(chain.points) > 2 else ""
        notes.append(
            f"mooring.lines[{index}]: MoorDyn {_named(chain.lines)}, "
            f"fairlead point {chain.points[0]} to anchor point {chain.points[-1]}{via}"
        )
    return MoorDynImport(mooring, not_carried, notes, source)


def _deepest_fixed_point(points: Mapping[int, _Point], source: str) -> _Setting:
    """The water depth when neither a flag nor the file gives it: the deepest fixed point's."""
    deepest = min(
        (point for point in points.values() if point.kind == "fixed"), key=lambda point: point.position[2], default=None
    )
    if deepest is None or deepest.position[2] >= 0.0:
        raise MoorDynError(
            source, None, "no water depth: no OPTIONS WtrDpth, no --water-depth and no fixed point under water"
        )
    return _Setting(-deepest.position[2], f"point {deepest.id}'s, the deepest fixed point; the file gives no WtrDpth")


def _unique(name: str, taken: set[str]) -> str:
    candidate, count = name, 1
    while candidate in taken:
        count += 1
        candidate = f"{name}_{count}"
    taken.add(candidate)
    return candidate


def _entry(
    chain: _Chain,
    types: Mapping[str, _LineType],
    points: Mapping[int, _Point],
    system: _System,
    rho: float,
    g: float,
    source: str,
    not_carried: list[str],
) -> dict[str, Any]:
    """One ``[[mooring.lines]]`` table: fairlead, anchor, segments and points."""
    names: set[str] = set()
    segments: list[dict[str, Any]] = []
    for line in chain.lines:
        kind = types[line.type]
        weight = (kind.mass_density - rho * math.pi * kind.diameter**2 / 4.0) * g
        if weight <= 0.0:
            raise MoorDynError(
                source,
                kind.line,
                f"LINE TYPES {kind.name}: weight in water (MassDen - rho pi Diam^2/4) g = {weight:.6g} N/m "
                f"(used by LINES {line.id}): a line that floats cannot be a segment",
            )
        segments.append(
            {
                "name": _unique(kind.name, names),
                "length": line.length,
                "weight_per_length": weight,
                "diameter": kind.diameter,
                "axial_stiffness": kind.axial_stiffness,
            }
        )
    loads: list[dict[str, Any]] = []
    for index, number in enumerate(chain.points[1:-1]):
        point = points[int(number)]
        if point.mass == 0.0 and point.volume == 0.0:
            continue
        net = point.mass - rho * point.volume
        if net == 0.0:
            not_carried.append(
                f"point {point.id}: its mass and volume cancel in water (no net weight): taken as a plain joint"
            )
            continue
        loads.append(
            {
                "name": _unique("clump" if net > 0.0 else "buoy", names),
                "after": segments[index]["name"],
                "mass": point.mass,
                "volume": point.volume,
            }
        )
    fairlead = system.fairleads[int(chain.points[0])]
    anchor = points[int(chain.points[-1])].position
    entry: dict[str, Any] = {"fairlead": list(fairlead), "anchor": [anchor[0], anchor[1]], "segments": segments}
    if loads:
        entry["points"] = loads
    return entry


def _hoisted(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """``[mooring]`` with the segments and points every line shares written once."""
    mooring: dict[str, Any] = {}
    for key in ("segments", "points"):
        values = [entry.get(key) for entry in entries]
        if values[0] is not None and all(value == values[0] for value in values):
            mooring[key] = values[0]
            for entry in entries:
                del entry[key]
    mooring["lines"] = entries
    return mooring


_OTHER_SECTIONS = {
    "rod_types": "rod types",
    "rods": "rods (a line ending at a rod is not imported)",
    "bodies": "6-DOF bodies: their mass, volume and hydrodynamics (points on an unrotated coupled body are taken as "
    "fairleads at the body's position plus their own coordinates)",
    "failure": "line failures",
    "control": "line tension control",
    "external_loads": "external loads and damping",
}


def _not_carried(
    types: Mapping[str, _LineType],
    used: set[str],
    points: Mapping[int, _Point],
    chains: Sequence[_Chain],
    lines: Sequence[_Line],
    options: Mapping[str, tuple[str, _Row]],
    sections: Mapping[str, _Section],
    skipped: Sequence[_Section],
) -> list[str]:
    out: list[str] = []
    for kind in types.values():
        if kind.name not in used:
            out.append(f"line type {kind.name}: not used by an imported line")
        elif kind.dropped:
            out.append(
                f"line type {kind.name}: {', '.join(kind.dropped)} (internal damping, bending stiffness and "
                f"hydrodynamic coefficients: a quasi-static catenary has none)"
            )
    on_chain = {number for chain in chains for number in chain.points}
    ends = {chain.points[0] for chain in chains} | {chain.points[-1] for chain in chains}
    for point in points.values():
        if not any(end == point.id for line in lines for end in line.ends):
            out.append(f"point {point.id} ({point.attachment}): no line is attached to it")
        if point.id not in on_chain:
            continue
        if point.dropped:
            out.append(
                f"point {point.id} ({point.attachment}): {', '.join(point.dropped)} (point drag, added mass, steady forces)"
            )
        loads = [f"{name} = {_fmt(value)}" for name, value in (("Mass", point.mass), ("Volume", point.volume)) if value]
        if point.id in ends and loads:
            out.append(
                f"point {point.id} ({point.attachment}): {', '.join(loads)} (a fairlead or an anchor takes no load of its own)"
            )
    imported = [line for chain in chains for line in chain.lines]
    counts = {line.segments for line in imported}
    if len(counts) == 1:
        out.append(f"NumSegs (the lumped-mass discretisation): {counts.pop()} on lines {_ids(imported)}")
    else:
        out.append(
            "NumSegs (the lumped-mass discretisation): "
            + ", ".join(f"line {line.id}: {line.segments}" for line in imported)
        )
    outputs = [f"line {line.id}: {line.outputs}" for line in lines if line.outputs != "-"]
    if outputs:
        out.append("LineOutputs (per-line output files): " + ", ".join(outputs))
    used_keys = {key for keys in _OPTION_KEYS.values() for key in keys}
    rest = [f"{row.tokens[1]} = {value}" for key, (value, row) in options.items() if key not in used_keys]
    if rest:
        out.append(f"OPTIONS: {', '.join(rest)} (simulation settings of a dynamic model)")
    for name, what in _OTHER_SECTIONS.items():
        section = sections.get(name)
        if section is not None and section.rows:
            first, last = section.rows[0].line, section.rows[-1].line
            rows = (
                f"1 row, line {first}" if len(section.rows) == 1 else f"{len(section.rows)} rows, lines {first}-{last}"
            )
            out.append(f"{section.phrase} ({rows}): {what}")
    if "outputs" in sections and sections["outputs"].rows:
        channels = ", ".join(row.tokens[0] for row in sections["outputs"].rows)
        out.append(f"OUTPUTS: {channels} (output channels)")
    for section in skipped:
        if section.rows:
            header = f"'{section.phrase}'" if section.kind == "unknown" else "the end of the file's sections"
            count = len(section.rows)
            out.append(f"{count} line{'s' if count > 1 else ''} after {header} at line {section.line}: skipped")
    return out


def main(args: argparse.Namespace) -> int:
    """``spardyn import moordyn FILE [--out CASE.toml]``: the table on stdout or into a file,
    what is not carried over also as warnings on stderr."""
    imported = read_moordyn(
        args.file, water_density=args.water_density, gravity=args.gravity, water_depth=args.water_depth
    )
    for item in imported.not_carried:
        print(f"spardyn: warning: not carried over: {item}", file=sys.stderr)
    text = imported.to_toml()
    if args.out is None:
        sys.stdout.write(text)
    else:
        Path(args.out).write_text(text, encoding="utf-8")
        print(f"wrote {args.out}", file=sys.stderr)
    return 0
