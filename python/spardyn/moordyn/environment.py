"""The water density, gravity and water depth of a MoorDyn import: a flag, else the file's
OPTIONS entry, else a default (the depth: the deepest fixed point's)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from spardyn.moordyn.components import _Point
from spardyn.moordyn.sections import MoorDynError, _positive, _Row, _Section

DEFAULT_WATER_DENSITY = 1025.0  # kg/m^3, MoorDyn's rho default
DEFAULT_GRAVITY = 9.80665  # m/s^2, standard gravity (OpenFAST's; MoorDyn-C's own default is 9.81)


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

