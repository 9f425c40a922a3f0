"""The rows of a MoorDyn file's LINE TYPES, POINTS, LINES and BODIES sections as typed records.

Each record keeps its 1-based line in the file (for errors and notes) and, as ``"NAME = VALUE"``
strings, the columns a quasi-static catenary cannot carry (drag and added-mass coefficients,
internal damping, bending stiffness), which the import lists as not carried over.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass

from spardyn.moordyn.sections import MoorDynError, _integer, _nonzero, _number, _positive, _Section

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
