"""The platform's six degrees of freedom: their names, in the order the core uses, and units.

The DOFs are taken at the centre of gravity: translations surge, sway, heave (m) along the global
x, y, z axes (z up), rotations roll, pitch, yaw (rad) about them.
"""

from __future__ import annotations

__all__ = ["DOFS", "TRANSLATIONS", "UNITS"]

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
TRANSLATIONS = DOFS[:3]
UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
