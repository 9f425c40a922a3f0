"""A MoorDyn file's chains as a case's ``[mooring]`` table: segments, points, fairleads and
anchors in case keys, and what the table does not carry (:class:`MoorDynImport`)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from spardyn._format import toml_dumps
from spardyn.moordyn.chains import _Chain, _fmt, _ids, _named, _System
from spardyn.moordyn.components import _bodies, _Line, _line_types, _lines, _LineType, _Point, _points
from spardyn.moordyn.environment import (
    _OPTION_KEYS,
    DEFAULT_GRAVITY,
    DEFAULT_WATER_DENSITY,
    _deepest_fixed_point,
    _options,
    _Setting,
    _setting,
)
from spardyn.moordyn.sections import _SECTION_NAMES, MoorDynError, _Row, _Section, _split_sections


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

