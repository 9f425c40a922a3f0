"""RAFT's YAML design files (WISDEM/RAFT, ``designs/*.yaml``) as spardyn cases, for the subset
spardyn models: a rigid spar whose hull is circular members on its vertical axis, moored by
catenary lines from seabed anchors to fairleads on the body.

What is carried over (docs/raft.md):

- ``site``: ``water_depth`` (else ``mooring.water_depth``), ``rho_water``; gravity 9.81 m/s^2
  (RAFT's);
- ``platform.members`` on the axis (``rA``, ``rB`` at x = y = 0, ``shape: circ``), stacked from
  the keel up: the hull's ``[[spar.sections]]`` between stations (``d`` per station: a
  cylinder or a taper), ``Cd`` and ``1 + Ca`` per section, ``CaEnd``/``CdEnd`` as the ends'
  axial coefficients; and their mass: the steel shell (``t``, ``rho_shell``), the ballast
  (``l_fill``, ``rho_fill`` per segment, from its bottom up) and the end caps (``cap_stations``,
  ``cap_t``, ``cap_d_in``), integrated as thin annular slices (:func:`member_mass`) into
  ``spar.weight``, ``cg_above_keel`` and the inertia about the CG;
- ``platform.yaw_stiffness`` as ``additional_stiffness[5][5]`` about the reference point;
- ``turbine.tower`` as a ``[[spar.masses]]`` entry (its shell integrated the same way) and the
  rotor-nacelle assembly (``mRNA``, ``IxRNA``, ``IrRNA`` at ``xCG_RNA``, ``hHub``) as another;
- ``mooring``: each line from a ``fixed`` point on the seabed to a ``vessel`` point, one
  segment of its ``line_type`` (``length``; ``mass_density`` in air, ``diameter``,
  ``stiffness`` as EA, ``breaking_load`` as the MBS): the weight in water
  ``w = (m - rho pi d^2 / 4) g``;
- ``cases``: the sea state of one row (``--case-index``, default the first): ``JONSWAP`` with
  ``wave_height`` as Hs, ``wave_period`` as Tp (``wave_gamma`` if given), ``wave_heading``;
  ``still`` as still water.

Everything else is listed by :attr:`RaftImport.not_carried` (and written as comments at the
head of the case): members off the axis or not circular (pontoons, offset columns, heave
plates; their mass too), the turbine's aerodynamics and control, wind, the BEM settings, the
lines' hydrodynamic coefficients and anchors, lines through intermediate points, the other
environmental cases.
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from spardyn._format import toml_dumps
from spardyn.errors import InputError
from spardyn.terminal import emit_text

__all__ = ["MassProperties", "RaftImport", "main", "member_mass", "parse_raft", "read_raft"]

GRAVITY = 9.81  # m/s^2, RAFT's
_GAUSS = np.polynomial.legendre.leggauss(5)  # exact for polynomials up to degree 9 in z


@dataclass(frozen=True)
class MassProperties:
    """A body's mass (kg), the height of its CG (m, z up) and its moments of inertia about its
    CG (kg m^2): ``transverse`` about a horizontal axis, ``axial`` about the vertical."""

    mass: float
    cg: float
    transverse: float
    axial: float

    def __add__(self, other: MassProperties) -> MassProperties:
        mass = self.mass + other.mass
        if mass == 0.0:
            return self
        cg = (self.mass * self.cg + other.mass * other.cg) / mass
        transverse = sum(
            part.transverse + part.mass * (part.cg - cg) ** 2 for part in (self, other)
        )
        return MassProperties(mass, cg, transverse, self.axial + other.axial)


_NOTHING = MassProperties(0.0, 0.0, 0.0, 0.0)


def _slices(z0: float, z1: float, outer: Any, inner: Any, density: float) -> MassProperties:
    """Annular slices between ``z0`` and ``z1`` (m) of outer and inner diameters
    ``outer(z)``, ``inner(z)`` (m), density ``density`` (kg/m^3): with ``dm = rho A dz``,
    ``A = pi (Do^2 - Di^2) / 4``, the axial inertia ``int rho pi (Do^4 - Di^4) / 32 dz`` and the
    transverse about the CG ``int (rho pi (Do^4 - Di^4) / 64 + dm (z - zcg)^2)``, by 5-point
    Gauss-Legendre quadrature (exact for linear diameters)."""
    if z1 <= z0 or density == 0.0:
        return _NOTHING
    nodes, weights = _GAUSS
    z = 0.5 * (z1 - z0) * nodes + 0.5 * (z1 + z0)
    w = 0.5 * (z1 - z0) * weights
    do, di = outer(z), inner(z)
    area = math.pi * (do**2 - di**2) / 4.0
    polar = math.pi * (do**4 - di**4) / 32.0
    mass = float(np.sum(w * density * area))
    if mass == 0.0:
        return _NOTHING
    cg = float(np.sum(w * density * area * z)) / mass
    transverse = float(np.sum(w * density * (polar / 2.0 + area * (z - cg) ** 2)))
    return MassProperties(mass, cg, transverse, float(np.sum(w * density * polar)))


def _per_station(value: Any, count: int, what: str) -> np.ndarray:
    """A scalar or one value a station, as an array of ``count``."""
    array = np.atleast_1d(np.asarray(value, dtype=float))
    if array.size == 1:
        return np.full(count, float(array[0]))
    if array.size != count:
        raise InputError(f"{what}: must be one number or one a station ({count}), got {array.size}")
    return array


def _per_segment(value: Any, count: int) -> np.ndarray:
    array = np.atleast_1d(np.asarray(0.0 if value is None else value, dtype=float))
    return np.full(count, float(array[0])) if array.size == 1 else np.resize(array, count)


@dataclass(frozen=True)
class _Member:
    """A vertical circular member on the axis: stations ``z`` (m, increasing), outer diameters
    ``d`` and wall thicknesses ``t`` at them (m)."""

    name: str
    z: np.ndarray
    d: np.ndarray
    t: np.ndarray
    raw: Mapping[str, Any]

    def diameter(self, segment: int) -> Any:
        z0, z1, d0, d1 = self.z[segment], self.z[segment + 1], self.d[segment], self.d[segment + 1]
        return lambda z: d0 + (d1 - d0) * (z - z0) / (z1 - z0)

    def inner(self, segment: int) -> Any:
        z0, z1 = self.z[segment], self.z[segment + 1]
        i0 = self.d[segment] - 2.0 * self.t[segment]
        i1 = self.d[segment + 1] - 2.0 * self.t[segment + 1]
        return lambda z: i0 + (i1 - i0) * (z - z0) / (z1 - z0)


def member_mass(member: Mapping[str, Any], where: str = "member") -> MassProperties:
    """The mass properties of a RAFT member on the vertical axis: its shell, ballast and caps
    (module docstring)."""
    return _mass(_axial_member(member, where))


def _mass(member: _Member) -> MassProperties:
    raw = member.raw
    segments = len(member.z) - 1
    shell_density = float(raw.get("rho_shell", 0.0))
    fills = _per_segment(raw.get("l_fill"), segments)
    fill_densities = _per_segment(raw.get("rho_fill"), segments)
    total = _NOTHING
    for segment in range(segments):
        z0, z1 = member.z[segment], member.z[segment + 1]
        outer, inner = member.diameter(segment), member.inner(segment)
        total = total + _slices(z0, z1, outer, inner, shell_density)
        top = min(z1, z0 + fills[segment])
        total = total + _slices(z0, top, inner, lambda z: 0.0 * z, fill_densities[segment])
    stations = list(np.atleast_1d(raw.get("cap_stations", [])))
    thicknesses = _per_station(raw.get("cap_t", 0.0), max(1, len(stations)), "cap_t")
    holes = _per_station(raw.get("cap_d_in", 0.0), max(1, len(stations)), "cap_d_in")
    scale = (member.z[-1] - member.z[0]) / (float(raw["stations"][-1]) - float(raw["stations"][0]))  # m a station unit
    for station, thickness, hole in zip(stations, thicknesses, holes, strict=False):
        at = member.z[0] + (float(station) - float(raw["stations"][0])) * scale
        segment = min(int(np.searchsorted(member.z, at, side="right")) - 1, segments - 1)
        start = min(at, member.z[-1] - thickness)  # a cap at the top end lies below it
        inner = member.inner(segment)
        total = total + _slices(start, start + thickness, inner, lambda z, h=hole: h + 0.0 * z, shell_density)
    return total


def _axial_member(raw: Mapping[str, Any], where: str) -> _Member:
    name = str(raw.get("name", where))
    try:
        a, b = (np.asarray(raw[key], dtype=float) for key in ("rA", "rB"))
        stations = np.asarray(raw["stations"], dtype=float)
    except KeyError as missing:
        raise InputError(f"{where} ({name}): no {missing.args[0]}") from None
    if a.shape != (3,) or b.shape != (3,) or stations.ndim != 1 or len(stations) < 2:
        raise InputError(f"{where} ({name}): rA and rB must be [x, y, z], stations at least two numbers")
    length = float(np.linalg.norm(b - a))
    span = stations[-1] - stations[0]
    if length == 0.0 or span == 0.0 or np.any(np.diff(stations) <= 0.0):
        raise InputError(f"{where} ({name}): stations must increase and rA differ from rB")
    fraction = (stations - stations[0]) / span
    z = a[2] + (b[2] - a[2]) * fraction
    if z[-1] <= z[0]:  # RAFT fills ballast and places caps from end A: A is the lower end here
        raise InputError(f"{where} ({name}): rA must be the lower end of a member on the axis (z {a[2]:g} to {b[2]:g} m)")
    d = _per_station(raw.get("d"), len(stations), f"{where} ({name}).d")
    t = _per_station(raw.get("t", 0.0), len(stations), f"{where} ({name}).t")
    return _Member(name, z, d, t, raw)


def _on_axis(raw: Mapping[str, Any]) -> bool:
    a, b = (np.asarray(raw.get(key, [1.0, 0.0, 0.0]), dtype=float) for key in ("rA", "rB"))
    circular = str(raw.get("shape", "circ")).startswith("circ")
    return circular and a.shape == b.shape == (3,) and np.allclose(a[:2], 0.0) and np.allclose(b[:2], 0.0)


@dataclass
class RaftImport:
    """A RAFT design as a spardyn case: :attr:`case` (the case tables), :attr:`not_carried`
    (what the case leaves out, one item a line)."""

    case: dict[str, Any]
    not_carried: list[str] = field(default_factory=list)
    source: str = ""

    def to_toml(self) -> str:
        header = [f"Imported from the RAFT design {self.source} by spardyn import raft (docs/raft.md)."]
        if self.not_carried:
            header.append("Not carried over:")
            header += [f"- {item}" for item in self.not_carried]
        return toml_dumps(self.case, header="\n".join(header))


def _hull(members: Sequence[_Member]) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The sections from the keel up, and the hydrodynamic keys, of members stacked on the axis."""
    sections: list[dict[str, Any]] = []
    coefficients: dict[str, Any] = {}
    for member in members:
        raw = member.raw
        count = len(member.z)
        cd = _per_station(raw.get("Cd", 0.6), count, f"{member.name}.Cd")
        ca = _per_station(raw.get("Ca", 1.0), count, f"{member.name}.Ca")
        for segment in range(count - 1):
            length = float(member.z[segment + 1] - member.z[segment])
            bottom, top = float(member.d[segment]), float(member.d[segment + 1])
            section: dict[str, Any] = {"length": length}
            if bottom == top:
                section["diameter"] = bottom
            else:
                section.update(bottom_diameter=bottom, top_diameter=top)
            section["drag_coefficient"] = 0.5 * float(cd[segment] + cd[segment + 1])
            section["inertia_coefficient"] = 1.0 + 0.5 * float(ca[segment] + ca[segment + 1])
            sections.append(section)
        for key, name in (("CaEnd", "axial_added_mass_coefficient"), ("CdEnd", "axial_drag_coefficient")):
            if key in raw and name not in coefficients:
                coefficients[name] = float(np.atleast_1d(raw[key])[0])
    if "axial_added_mass_coefficient" in coefficients:
        coefficients["heave_added_mass"] = "ends"
    return sections, coefficients


def _lines(mooring: Mapping[str, Any], depth: float, water_density: float, not_carried: list[str]) -> list[dict[str, Any]]:
    points = {str(point.get("name")): point for point in mooring.get("points", [])}
    types = {str(kind.get("name")): kind for kind in mooring.get("line_types", [])}
    lines = []
    for index, line in enumerate(mooring.get("lines", [])):
        name = str(line.get("name", f"line {index}"))
        ends = [points.get(str(line.get(key))) for key in ("endA", "endB")]
        kinds = [str(end.get("type", "")) if end else "" for end in ends]
        if sorted(kinds) != ["fixed", "vessel"]:
            not_carried.append(f"mooring line {name}: from {kinds[0] or '?'} to {kinds[1] or '?'} points (only anchor to vessel lines)")
            continue
        anchor, fairlead = (ends[kinds.index(kind)] for kind in ("fixed", "vessel"))
        assert anchor is not None and fairlead is not None
        at = np.asarray(anchor["location"], dtype=float)
        if not math.isclose(at[2], -depth, rel_tol=1e-6, abs_tol=1e-6):
            not_carried.append(f"mooring line {name}: its anchor at z = {at[2]:g} m is not on the seabed (z = {-depth:g} m)")
            continue
        kind = types.get(str(line.get("type")))
        if kind is None:
            raise InputError(f"mooring.lines[{index}] ({name}): no line_type named {line.get('type')!r}")
        diameter = float(kind["diameter"])
        weight = (float(kind["mass_density"]) - water_density * math.pi * diameter**2 / 4.0) * GRAVITY
        segment = {
            "name": f"{name}_{kind['name']}",
            "length": float(line["length"]),
            "weight_per_length": weight,
            "diameter": diameter,
            "axial_stiffness": float(kind["stiffness"]),
        }
        if "breaking_load" in kind:
            segment["minimum_breaking_load"] = float(kind["breaking_load"])
        lines.append(
            {
                "anchor": [float(at[0]), float(at[1])],
                "fairlead": [float(value) for value in fairlead["location"]],
                "segments": [segment],
            }
        )
    if mooring.get("line_types") and any(
        key in kind for kind in mooring["line_types"] for key in ("transverse_drag", "transverse_added_mass")
    ):
        not_carried.append("the lines' drag and added-mass coefficients (spardyn's lines are quasi-static)")
    if mooring.get("anchor_types"):
        not_carried.append("anchor_types (the anchors are fixed points)")
    return lines


def _sea(cases: Mapping[str, Any] | None, index: int, not_carried: list[str]) -> dict[str, Any]:
    if not cases or not cases.get("data"):
        not_carried.append("no environmental case: still water")
        return {"kind": "regular", "height": 0.0, "period": 10.0}
    keys = [str(key) for key in cases.get("keys", [])]
    rows = list(cases["data"])
    if not 0 <= index < len(rows):
        raise InputError(f"--case-index {index}: the design has cases 0 to {len(rows) - 1}")
    row = dict(zip(keys, rows[index], strict=False))
    others = [str(number) for number in range(len(rows)) if number != index]
    if others:
        not_carried.append(f"environmental cases {', '.join(others)} (this file holds case {index}; --case-index picks another)")
    if any(float(row.get(key, 0) or 0) for key in ("wind_speed",)):
        not_carried.append(f"case {index}'s wind ({row.get('wind_speed')} m/s) and rotor loads")
    spectrum = str(row.get("wave_spectrum", "still")).lower()
    heading = float(row.get("wave_heading", 0.0))
    if spectrum == "jonswap":
        sea: dict[str, Any] = {
            "kind": "jonswap",
            "significant_height": float(row["wave_height"]),
            "peak_period": float(row["wave_period"]),
            "heading": heading,
        }
        if "wave_gamma" in row and float(row["wave_gamma"]) > 0.0:
            sea["gamma"] = float(row["wave_gamma"])
        return sea
    if spectrum != "still":
        not_carried.append(f"case {index}'s wave spectrum {row.get('wave_spectrum')!r}: still water instead")
    return {"kind": "regular", "height": 0.0, "period": 10.0, "heading": heading}


def _tower_and_rna(turbine: Mapping[str, Any] | None, not_carried: list[str]) -> list[dict[str, Any]]:
    if not turbine:
        return []
    masses = []
    towers = turbine.get("tower")
    for index, tower in enumerate(towers if isinstance(towers, list) else [towers] if towers else []):
        if _on_axis(tower):
            part = member_mass(tower, f"turbine.tower[{index}]")
            masses.append(
                {
                    "name": str(tower.get("name", "tower")),
                    "mass": part.mass,
                    "position": [0.0, 0.0, part.cg],
                    "inertia": {"roll": part.transverse, "pitch": part.transverse, "yaw": part.axial},
                }
            )
        else:
            not_carried.append(f"turbine tower {tower.get('name', index)}: not on the axis")
    if "mRNA" in turbine:
        lateral = float(turbine.get("IrRNA", 0.0))
        masses.append(
            {
                "name": "rna",
                "mass": float(turbine["mRNA"]),
                "position": [float(turbine.get("xCG_RNA", 0.0)), 0.0, float(turbine.get("hHub", 0.0))],
                "inertia": {"roll": float(turbine.get("IxRNA", 0.0)), "pitch": lateral, "yaw": lateral},
            }
        )
    aero = [key for key in ("blade", "airfoils", "pitch_control", "torque_control", "wt_ops", "Fthrust") if key in turbine]
    if aero:
        not_carried.append(f"the turbine's aerodynamics and control ({', '.join(aero)}): the rotor is a rigid mass")
    return masses


def parse_raft(design: Mapping[str, Any], source: str = "", case_index: int = 0) -> RaftImport:
    """The case of a RAFT design (the YAML read into a mapping)."""
    not_carried: list[str] = []
    site = dict(design.get("site") or {})
    mooring = dict(design.get("mooring") or {})
    depth = float(site.get("water_depth", mooring.get("water_depth", 0.0)))
    if depth <= 0.0:
        raise InputError(f"{source}: site.water_depth: must be given and > 0")
    water_density = float(site.get("rho_water", 1025.0))
    platform = dict(design.get("platform") or {})
    axial: list[tuple[int, Mapping[str, Any]]] = []
    others: list[tuple[int, Mapping[str, Any]]] = []
    for index, raw in enumerate(platform.get("members", [])):
        (axial if _on_axis(raw) else others).append((index, raw))
    if not axial:
        raise InputError(f"{source}: platform.members: no circular member on the vertical axis (x = y = 0) to make the hull of")
    members = sorted((_axial_member(raw, f"platform.members[{index}]") for index, raw in axial), key=lambda m: m.z[0])
    for below, above in itertools.pairwise(members):
        if not math.isclose(below.z[-1], above.z[0], abs_tol=1e-6):
            raise InputError(
                f"{source}: platform.members {below.name} and {above.name}: the hull's members must follow one "
                f"another up the axis, got a gap or overlap from z = {below.z[-1]:g} to {above.z[0]:g} m"
            )
    for index, raw in others:
        not_carried.append(f"platform member {raw.get('name', index)}: off the axis or not circular (its mass and loads)")
    keel = float(members[0].z[0])
    if keel >= 0.0:
        raise InputError(f"{source}: platform.members: the hull's lowest point z = {keel:g} m must be under water")
    body = _NOTHING
    for member in members:
        body = body + _mass(member)
    sections, coefficients = _hull(members)
    spar: dict[str, Any] = {
        "weight": body.mass * GRAVITY,
        "draft": -keel,
        "cg_above_keel": body.cg - keel,
        "inertia": {"roll": body.transverse, "pitch": body.transverse, "yaw": body.axial},
        "imbalance": "sink",
    }
    if float(platform.get("yaw_stiffness", 0.0)):
        stiffness = [[0.0] * 6 for _ in range(6)]
        stiffness[5][5] = float(platform["yaw_stiffness"])
        spar.update(additional_stiffness=stiffness, additional_about="reference_point")
    spar["sections"] = sections
    masses = _tower_and_rna(design.get("turbine"), not_carried)
    if masses:
        spar["masses"] = masses
    ignored = [key for key in ("potModMaster", "min_freq_BEM", "dz_BEM", "da_BEM") if key in platform]
    if ignored:
        not_carried.append(f"platform BEM settings ({', '.join(ignored)}): Morison strips only")
    lines = _lines(mooring, depth, water_density, not_carried)
    if not lines:
        raise InputError(f"{source}: mooring.lines: no line from an anchor on the seabed to the vessel")
    name = str(design.get("name", Path(source).stem or "raft-design"))
    case: dict[str, Any] = {
        "name": "".join(char if char.isalnum() or char in "-_." else "-" for char in name).strip("-") or "raft-design",
        "description": f"{name} (imported from RAFT)",
        "site": {"water_depth": depth, "water_density": water_density, "gravity": GRAVITY},
        "spar": spar,
        "mooring": {"model": "exact", "stretch": "exact", "lines": lines},
        "hydrodynamics": {"strip_count": max(22, 2 * len(sections)), **coefficients},
        "waves": _sea(design.get("cases"), case_index, not_carried),
        "damping": {"ratio": 0.0},
        "simulation": {"time_step": 0.05, "duration": 3600.0},
    }
    if "settings" in design:
        not_carried.append("settings (the frequency-domain solver's)")
    return RaftImport(case, not_carried, source)


def read_raft(path: str | Path, case_index: int = 0) -> RaftImport:
    """:func:`parse_raft` of a RAFT YAML file; :class:`InputError` naming the file otherwise."""
    import yaml

    path = Path(path)
    try:
        design = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read it: {error}") from None
    except yaml.YAMLError as error:
        raise InputError(f"{path}: not YAML: {error}") from None
    if not isinstance(design, Mapping):
        raise InputError(f"{path}: not a RAFT design (a YAML mapping with site, platform, mooring)")
    try:
        return parse_raft(design, str(path), case_index)
    except (KeyError, TypeError, ValueError) as error:
        raise InputError(f"{path}: a key RAFT requires is missing or malformed: {error!r}") from None


def main(args: argparse.Namespace) -> int:
    """``spardyn import raft FILE.yaml [--case-index N] [--out CASE.toml]``: the case on stdout or
    into a file, what is not carried over also as warnings on stderr."""
    imported = read_raft(args.file, case_index=args.case_index)
    for item in imported.not_carried:
        print(f"spardyn: warning: not carried over: {item}", file=sys.stderr)
    emit_text(imported.to_toml(), args.out)
    return 0
