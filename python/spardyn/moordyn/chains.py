"""Chains of MoorDyn lines from a fairlead to an anchor: each point's role (fairlead, free link,
anchor on the seabed, or why it is none) and the walk from each fairlead through free points
joining two lines each."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from spardyn.moordyn.components import _VESSEL, _Body, _Line, _Point
from spardyn.moordyn.sections import MoorDynError

SEABED_TOLERANCE = 1e-3  # m: a fixed point within this of z = -depth is on the seabed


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

