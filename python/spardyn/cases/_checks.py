"""Checks across the fields of a validated case table: of the hull and the mooring. Those of
the axial models of ``[hydrodynamics]``, of ``[waves]``, ``[damping]`` and ``[simulation]`` are
the core's (``spardyn._native.check_case``, called by :class:`~spardyn.cases.Case`), with the
ranges of those tables' values the core checks."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from spardyn.cases._fields import _FieldError, _format_path, _KeyPath


def _cross_check(data: Mapping[str, Any]) -> None:
    for check in (_check_spar, _check_mooring):
        check(data)


def _check_spar(data: Mapping[str, Any]) -> None:
    spar = data["spar"]
    for index, section in enumerate(spar["sections"]):
        here: _KeyPath = ("spar", "sections", index)
        given = {key for key in ("diameter", "bottom_diameter", "top_diameter") if key in section}
        if "diameter" in given and len(given) > 1:
            raise _FieldError(
                (*here, "diameter"), "give either diameter or both bottom_diameter and top_diameter, not both forms"
            )
        if not given:
            raise _FieldError((*here, "diameter"), "required key missing (or give bottom_diameter and top_diameter)")
        if "diameter" not in given and len(given) == 1:
            (missing,) = {"bottom_diameter", "top_diameter"} - given
            raise _FieldError((*here, missing), f"required key missing (it goes with {given.pop()})")

    strips, sections = data["hydrodynamics"]["strip_count"], len(spar["sections"])
    if strips < sections:
        raise _FieldError(
            ("hydrodynamics", "strip_count"),
            f"must be at least the number of hull sections ({sections}: one interval each), got {strips}",
            involves=[("spar", "sections")],
        )
    total = sum(section["length"] for section in spar["sections"])
    if not spar["draft"] < total:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than the spar's length {total:.6g} m (the sum of the section lengths), "
            f"got {spar['draft']!r}",
            involves=[("spar", "sections")],
        )
    depth = data["site"]["water_depth"]
    if not spar["draft"] < depth:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than site.water_depth = {depth!r} m (keel above the seabed), got {spar['draft']!r}",
            involves=[("site", "water_depth")],
        )
    if not spar["cg_above_keel"] < total:
        raise _FieldError(
            ("spar", "cg_above_keel"),
            f"must be less than the spar's length {total:.6g} m, got {spar['cg_above_keel']!r}",
            involves=[("spar", "sections")],
        )
    _check_masses(data, total)


def system_centre(data: Mapping[str, Any]) -> tuple[float, float, float]:
    """The system's CG (m, from the still-water level on the axis at the zero pose, z up): the
    platform's and ``spar.masses``' (docs/model.md section 5), where the DOFs are taken and
    ``mooring.fairlead_above_cg`` is measured from."""
    spar = data["spar"]
    masses = spar.get("masses", [])
    platform = spar["weight"] / data["site"]["gravity"]
    z_platform = spar["cg_above_keel"] - spar["draft"]
    if not masses:
        return 0.0, 0.0, z_platform
    total = platform + sum(lumped["mass"] for lumped in masses)
    moments = [sum(lumped["mass"] * lumped["position"][k] for lumped in masses) for k in range(3)]
    moments[2] += platform * z_platform
    x, y, z = (moment / total for moment in moments)
    return x, y, z


def _check_masses(data: Mapping[str, Any], height: float) -> None:
    """``[[spar.masses]]``: unique names, not with ``imbalance = "ballast"``, and the system's CG
    (the platform's and the masses', docs/model.md "The structure") on the hull's axis (the
    DOFs are taken at it, the hull placed along the axis from it) and within the hull's
    ``height`` (m)."""
    spar = data["spar"]
    masses = spar.get("masses", [])
    if not masses:
        return
    seen: dict[str, int] = {}
    for index, lumped in enumerate(masses):
        name = lumped["name"]
        if name in seen:
            raise _FieldError(
                ("spar", "masses", index, "name"), f'duplicate name "{name}": spar.masses[{seen[name]}] has it too'
            )
        seen[name] = index
    if spar["imbalance"] == "ballast":
        raise _FieldError(
            ("spar", "imbalance"),
            'cannot be "ballast" with spar.masses: give the platform\'s weight (the ballast is the '
            "platform's, and the system's CG, which places the hull and fairleads, would move with it)",
            involves=[("spar", "masses")],
        )
    x, y, z = system_centre(data)
    if abs(complex(x, y)) > 1e-9 * height:
        raise _FieldError(
            ("spar", "masses"),
            f"put the system's CG at [{x:.6g}, {y:.6g}, {z:.6g}] m, {abs(complex(x, y)):.6g} m off the hull's axis: "
            "the DOFs are taken at the CG, with the hull placed along the axis from it, so masses off the "
            "axis must balance about it",
            involves=[("spar", "weight"), ("spar", "cg_above_keel")],
        )
    above_keel = z + spar["draft"]
    if not 0.0 < above_keel < height:
        raise _FieldError(
            ("spar", "masses"),
            f"put the system's CG {above_keel:.6g} m above the keel, outside the hull's height (0, {height:.6g}) m",
            involves=[("spar", "weight"), ("spar", "cg_above_keel"), ("spar", "draft"), ("spar", "sections")],
        )


def line_count(data: Mapping[str, Any]) -> int:
    """How many mooring lines a validated case has: one a ``[[mooring.lines]]`` table, else one a
    heading."""
    mooring = data["mooring"]
    return len(mooring["lines"]) if "lines" in mooring else len(mooring["headings"])


def _check_mooring(data: Mapping[str, Any]) -> None:
    mooring = data["mooring"]
    lines, headings = mooring.get("lines"), mooring.get("headings")
    if lines is not None and headings is not None:
        raise _FieldError(
            ("mooring", "headings"),
            "give either mooring.headings (identical lines at these headings) or [[mooring.lines]] (one table a "
            "line), not both",
            involves=[("mooring", "lines")],
        )
    if lines is None and headings is None:
        raise _FieldError(("mooring", "headings"), "required key missing (or give [[mooring.lines]], one table a line)")
    for index in range(len(lines) if lines is not None else len(headings)):
        _MooringLine(data, index).check()


def _show(value: float) -> str:
    return f"{value:.6g}"


class _MooringLine:
    """Line ``index`` of the case resolved from its ``[[mooring.lines]]`` table and ``[mooring]``
    (a line's own key wins), with the checks the core makes, each naming the key it blames."""

    def __init__(self, data: Mapping[str, Any], index: int) -> None:
        self.data, self.index = data, index
        self.mooring = data["mooring"]
        lines = self.mooring.get("lines")
        self.own: Mapping[str, Any] = lines[index] if lines is not None else {}
        self.here: _KeyPath = ("mooring", "lines", index) if lines is not None else ("mooring",)

    def pick(self, key: str) -> tuple[_KeyPath, Any] | None:
        """The key's path and value, the line's own before ``[mooring]``'s, or ``None``."""
        if key in self.own:
            return (*self.here, key), self.own[key]
        if key in self.mooring:
            return ("mooring", key), self.mooring[key]
        return None

    def check(self) -> None:
        heading = self._heading()
        fairlead, depth, depth_path = self._fairlead(heading)
        depth_of_water = self.data["site"]["water_depth"]
        if not 0.0 < depth < depth_of_water:
            where = "at or above the water" if depth <= 0.0 else "at or below the seabed"
            spar = self.data["spar"]
            if depth_path[-1] == "fairlead_above_cg" and spar.get("masses"):
                above = self.own.get("fairlead_above_cg", self.mooring.get("fairlead_above_cg"))
                detail = (
                    f"the depth of the system's CG (the platform's and spar.masses') - {_format_path(depth_path)} = "
                    f"{_show(-system_centre(self.data)[2])} - {above!r} = {_show(depth)} m"
                )
            elif depth_path[-1] == "fairlead_above_cg":
                above = self.own.get("fairlead_above_cg", self.mooring.get("fairlead_above_cg"))
                detail = (
                    f"spar.draft - spar.cg_above_keel - {_format_path(depth_path)} = {spar['draft']!r} - "
                    f"{spar['cg_above_keel']!r} - {above!r} = {_show(depth)} m"
                )
            elif depth_path[-1] == "fairlead":
                detail = f"minus its z = {_show(depth)} m"
            else:
                detail = f"{_show(depth)} m"
            raise _FieldError(
                depth_path,
                f"puts the fairlead {where}: its depth below the still water at the zero pose, {detail}, must be "
                f"between 0 and site.water_depth = {depth_of_water!r} m",
                involves=[("spar", "draft"), ("spar", "cg_above_keel"), ("site", "water_depth")],
            )
        segments_path, segments = self._segments()
        way = self._way()
        if way is None:
            self._check_paper_line(segments_path, segments)
        else:
            self._check_anchored_line(way, heading, fairlead, depth_of_water - depth, segments_path, segments)

    def _heading(self) -> float:
        if self.here == ("mooring",):
            return math.radians(self.mooring["headings"][self.index])
        if "heading" in self.own and "anchor" in self.own:
            raise _FieldError(
                (*self.here, "heading"),
                f"give either {_format_path(self.here)}.heading or its anchor = [x, y], not both (the anchor "
                "fixes the heading)",
                involves=[(*self.here, "anchor")],
            )
        if "anchor" in self.own:
            x, y = self.own["anchor"]
            return math.atan2(y, x)
        if "heading" not in self.own:
            raise _FieldError(
                (*self.here, "heading"), "required key missing (or give the line's anchor = [x, y])"
            )
        return math.radians(self.own["heading"])

    def _fairlead(self, heading: float) -> tuple[tuple[float, float], float, _KeyPath]:
        """The fairlead's horizontal position (m, from the axis), its depth below the still water
        at the zero pose (m) and the key that set the depth."""
        cg_depth = -system_centre(self.data)[2]
        if "fairlead" in self.own:
            for key in ("fairlead_radius", "fairlead_above_cg", "fairlead_depth"):
                if key in self.own:
                    raise _FieldError(
                        (*self.here, key),
                        f"{_format_path(self.here)}.fairlead = [x, y, z] gives the fairlead already: leave this out",
                        involves=[(*self.here, "fairlead")],
                    )
            x, y, z = self.own["fairlead"]
            return (x, y), -z, (*self.here, "fairlead")
        radius = self.pick("fairlead_radius")
        if radius is None:
            raise _FieldError(
                ("mooring", "fairlead_radius"), "required key missing (or give a line's fairlead = [x, y, z])"
            )
        for prefix, table in ((self.here, self.own), (("mooring",), self.mooring)):
            above, depth = table.get("fairlead_above_cg"), table.get("fairlead_depth")
            if above is not None and depth is not None:
                raise _FieldError(
                    (*prefix, "fairlead_depth"),
                    f"give either {_format_path(prefix)}.fairlead_above_cg or {_format_path(prefix)}.fairlead_depth, "
                    "not both",
                    involves=[(*prefix, "fairlead_above_cg")],
                )
            point = (radius[1] * math.cos(heading), radius[1] * math.sin(heading))
            if above is not None:
                return point, cg_depth - above, (*prefix, "fairlead_above_cg")
            if depth is not None:
                return point, depth, (*prefix, "fairlead_depth")
        raise _FieldError(("mooring", "fairlead_above_cg"), "required key missing (or give mooring.fairlead_depth)")

    def _segments(self) -> tuple[_KeyPath, list[Mapping[str, Any]]]:
        picked = self.pick("segments")
        if picked is None:
            raise _FieldError(("mooring", "segments"), "required key missing (a line needs at least one segment)")
        path, segments = picked
        seen: dict[str, int] = {}
        for index, segment in enumerate(segments):
            here = (*path, index)
            name = segment["name"]
            if name in seen:
                raise _FieldError(
                    (*here, "name"), f'duplicate name "{name}": {_format_path((*path, seen[name]))} has it too'
                )
            seen[name] = index
            if "effective_area" not in segment and "axial_stiffness" not in segment:
                raise _FieldError((*here, "effective_area"), "required key missing (or give axial_stiffness)")
        return path, segments

    def _way(self) -> tuple[_KeyPath, Any] | None:
        """The anchor's key and value (``anchor`` or ``anchor_radius``), or ``None`` for a line
        given the paper's way; a line's own keys decide before ``[mooring]``'s."""
        for prefix, table in ((self.here, self.own), (("mooring",), self.mooring)):
            if "anchor" in table and "anchor_radius" in table:
                raise _FieldError(
                    (*prefix, "anchor_radius"),
                    f"{_format_path(prefix)}.anchor gives the anchor already: give one of them",
                    involves=[(*prefix, "anchor")],
                )
            anchor = next(((*prefix, key) for key in ("anchor", "anchor_radius") if key in table), None)
            paper = next(
                ((*prefix, key) for key in ("initial_horizontal_force", "fairlead_angle") if key in table), None
            )
            if anchor is not None and paper is not None:
                raise _FieldError(
                    paper,
                    f"the anchor is given too ({_format_path(anchor)}): a line is given either by every segment's "
                    "length and its anchor, or the paper's way by initial_horizontal_force and fairlead_angle, "
                    "not both",
                    involves=[anchor],
                )
            if anchor is not None:
                return anchor, table[str(anchor[-1])]
            if paper is not None:
                for key, partner in (
                    ("initial_horizontal_force", "fairlead_angle"),
                    ("fairlead_angle", "initial_horizontal_force"),
                ):
                    if self.pick(key) is None:
                        raise _FieldError(
                            ("mooring", key),
                            f"required key missing (it goes with {partner}: the paper's initial configuration)",
                        )
                return None
        raise _FieldError(
            ("mooring", "anchor_radius"),
            "required key missing: give the anchor (mooring.anchor_radius, or a line's anchor or anchor_radius) "
            "with every segment's length, or mooring.initial_horizontal_force and mooring.fairlead_angle "
            "(the paper's way)",
        )

    def _check_paper_line(self, path: _KeyPath, segments: list[Mapping[str, Any]]) -> None:
        points = self.pick("points")
        if points is not None:
            raise _FieldError(
                points[0],
                "points need every segment's length and the anchor (mooring.anchor_radius), not the paper's "
                "initial configuration (mooring.initial_horizontal_force)",
            )
        if len(segments) < 2:
            raise _FieldError(
                path,
                f"needs at least 2 segments, got {len(segments)} (the paper's initial configuration touches down in a "
                "segment after the first; or give every length and the anchor)",
            )
        for index, segment in enumerate(segments):
            if index == 0 and "length" in segment:
                raise _FieldError(
                    (*path, 0, "length"),
                    f"is derived from the initial configuration (initial_horizontal_force and fairlead_angle, paper "
                    f"section 6), not given: leave it out, or give the anchor (mooring.anchor_radius) instead of "
                    f"H0 and the angle; got {segment['length']!r}",
                )
            if index > 0 and "length" not in segment:
                raise _FieldError(
                    (*path, index, "length"),
                    "required key missing (only the first segment's length is left out: it is derived from the "
                    "initial configuration)",
                )

    def _check_anchored_line(
        self,
        anchor: tuple[_KeyPath, Any],
        heading: float,
        fairlead: tuple[float, float],
        height: float,
        path: _KeyPath,
        segments: list[Mapping[str, Any]],
    ) -> None:
        for index, segment in enumerate(segments):
            if "length" not in segment:
                raise _FieldError(
                    (*path, index, "length"),
                    "required key missing (every segment's length is given where the line's anchor is)",
                    involves=[anchor[0]],
                )
        anchor_path, value = anchor
        if anchor_path[-1] == "anchor":
            x, y = value
        else:
            x, y = value * math.cos(heading), value * math.sin(heading)
        radius, fairlead_radius = math.hypot(x, y), math.hypot(*fairlead)
        if not radius > fairlead_radius:
            raise _FieldError(
                anchor_path,
                f"puts the anchor {_show(radius)} m from the axis, inside the fairlead's radius {_show(fairlead_radius)} m: "
                "the anchor must lie beyond the fairlead",
                involves=[(*self.here, "fairlead"), ("mooring", "fairlead_radius")],
            )
        buoys = self._check_points(path, segments)
        span = math.hypot(x - fairlead[0], y - fairlead[1])
        length = sum(segment["length"] for segment in segments)
        chord, strain = math.hypot(span, height), self.mooring["maximum_strain"]
        if length * (1.0 + strain) <= chord:
            raise _FieldError(
                path,
                f"the line's length {_show(length)} m is too short to reach its anchor ({_format_path(anchor_path)}), "
                f"{_show(chord)} m away ({_show(span)} m horizontally, {_show(height)} m down), even stretched to the "
                f"strain limit (mooring.maximum_strain = {strain!r})",
                involves=[anchor_path, ("mooring", "maximum_strain"), ("site", "water_depth")],
            )
        if not buoys and length >= span + height:
            raise _FieldError(
                path,
                f"the line's length {_show(length)} m is at least the span {_show(span)} m plus the fairlead height "
                f"{_show(height)} m: it would pile up on the seabed beyond its anchor with no horizontal force "
                f"(slack); shorten it or move the anchor ({_format_path(anchor_path)}) out",
                involves=[anchor_path, ("site", "water_depth")],
            )

    def _check_points(self, path: _KeyPath, segments: list[Mapping[str, Any]]) -> bool:
        """Checks the line's points against its segments; returns whether it has buoys."""
        site = self.data["site"]
        weight = sum(segment["weight_per_length"] * segment["length"] for segment in segments)
        picked = self.pick("points")
        buoys = False
        if picked is None:
            return buoys
        points_path, points = picked
        names = [segment["name"] for segment in segments]
        seen: dict[str, int] = {}
        for index, point in enumerate(points):
            here = (*points_path, index)
            if point["name"] in seen:
                raise _FieldError(
                    (*here, "name"),
                    f'duplicate name "{point["name"]}": {_format_path((*points_path, seen[point["name"]]))} has it too',
                )
            seen[point["name"]] = index
            after = point["after"]
            if after not in names:
                raise _FieldError(
                    (*here, "after"),
                    f'"{after}" is not one of the line\'s segments ({_format_path(path)}: {", ".join(names)})',
                    involves=[path],
                )
            if names.index(after) == len(names) - 1:
                raise _FieldError(
                    (*here, "after"),
                    f'"{after}" is the line\'s last segment: a point sits at a connection between two segments',
                    involves=[path],
                )
            net = (point["mass"] - site["water_density"] * point["volume"]) * site["gravity"]
            if net == 0.0:
                raise _FieldError(
                    (*here, "mass"),
                    f"equals site.water_density x volume ({point['volume']!r} m3): the point has no net weight, "
                    "neither a clump nor a buoy",
                    involves=[(*here, "volume"), ("site", "water_density")],
                )
            buoys = buoys or net < 0.0
            weight += net
        if not weight > 0.0:
            raise _FieldError(
                points_path,
                f"the buoys outweigh the line: its net weight in water, segments and points, is {_show(weight)} N, "
                "so it would float to the surface",
                involves=[path, ("site", "water_density")],
            )
        return buoys
