"""The checks of a validated case table that are Python's: which of a section's diameter keys
are given. Every other rule across fields (of the hull, its masses and its mooring lines, of
``[hydrodynamics]``, ``[waves]``, ``[damping]`` and ``[simulation]``) is the core's
(``spardyn._native.check_case``, called by :class:`~spardyn.cases.Case`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from spardyn.cases._fields import _FieldError, _KeyPath


def _cross_check(data: Mapping[str, Any]) -> None:
    """A section's diameter: ``diameter``, or both ``bottom_diameter`` and ``top_diameter``
    (:meth:`~spardyn.cases.Case.native` gives the core both)."""
    for index, section in enumerate(data["spar"]["sections"]):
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


def line_count(data: Mapping[str, Any]) -> int:
    """How many mooring lines a case has: one a ``[[mooring.lines]]`` table, else one a
    heading."""
    mooring = data["mooring"]
    return len(mooring["lines"]) if "lines" in mooring else len(mooring["headings"])
