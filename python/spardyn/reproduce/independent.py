"""Deliberately independent cross-checks: hand computations that share no code with the core.

Each repeats, from the paper's equations and the case's numbers alone, something the Rust core
also computes, so that the reproduction can set two implementations side by side (a test that
cannot share a bug with the code it checks):

- :func:`inextensible_curve`: the force-excursion of one inextensible line from the catenary
  segment formulas (paper eqs. 1-7) and the section 6 initial state, against the core's line made
  very stiff (Fig. 7's slack side, demonstration ``fig7_slack_side``);
- :func:`waterplane_stiffness`: ``rho g A_wp`` of the section that pierces the still water level
  (the heave force budget of demonstration ``heave_offset``, beside the core's heave stiffness
  from its dry heave period);
- :func:`cylinder_inertia`: a uniform cylinder's roll, pitch and yaw inertias, written out (the
  choice ``inertia``: the solid cylinder about the CG must repeat the core's default).

Do not replace these by calls into the core: their independence is their purpose.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.optimize import brentq

from spardyn.cases import Case
from spardyn.errors import InputError

__all__ = ["cylinder_inertia", "inextensible_curve", "waterplane_stiffness"]


def _hanging(
    horizontal: float,
    suspended: float,
    weights: Sequence[float],
    lengths: Sequence[float],
) -> tuple:
    """(X, Y, V_top) of a line hanging from its top with ``suspended`` m off a flat seabed, the
    touch-down slope zero; ``weights``/``lengths`` are its segments from the top."""
    pieces, start = [], 0.0
    for weight, length in zip(weights, lengths, strict=True):
        piece = min(max(suspended - start, 0.0), length)
        if piece > 0.0:
            pieces.append((weight, piece))
        start += length
    span = height = bottom = 0.0
    for weight, piece in reversed(pieces):
        top = bottom + weight * piece
        scale = horizontal / weight
        span += scale * (math.asinh(top / horizontal) - math.asinh(bottom / horizontal))
        height += scale * (math.hypot(1.0, top / horizontal) - math.hypot(1.0, bottom / horizontal))
        bottom = top
    return span, height, bottom


def inextensible_curve(case: Case, excursions: Sequence[float]) -> dict[str, Any]:
    """Force-excursion of one inextensible line, for excursions that slacken it (<= 0).

    The paper's section 6 initial state (H0, the fairlead angle from the horizontal, zero slope at
    touch-down in the clump) fixes the hanging mooring-line length; then for each excursion the
    horizontal force is found for which the line, its total length fixed, spans from the moved
    fairlead to the fixed anchor. Catenary segment formulas (paper eqs. 1-7), nothing else.
    """
    mooring = case.native()["mooring"]
    if mooring["fairlead_angle_from"] != "horizontal":
        raise InputError("inextensible_curve: only fairlead_angle_from = horizontal is handled")
    segments = mooring["segments"]
    weights = [float(segment["weight_per_length"]) for segment in segments]
    tail = [float(segment["length"]) for segment in segments[1:]]
    fairlead = float(case.get("site.water_depth")) - (
        float(case.get("spar.draft")) - float(case.get("spar.cg_above_keel")) - float(mooring["fairlead_above_cg"])
    )
    h0 = float(mooring["initial_horizontal_force"])
    v0 = h0 * math.tan(math.radians(float(mooring["fairlead_angle"])))

    def initial_height(first: float) -> float:
        lengths = [first, *tail]
        clump = (v0 - weights[0] * first) / weights[1]
        return _hanging(h0, first + clump, weights, lengths)[1] - fairlead

    low = max((v0 - weights[1] * tail[0]) / weights[0], 1e-6)
    first = brentq(initial_height, low, v0 / weights[0] * (1 - 1e-12), xtol=1e-10)
    lengths = [first, *tail]
    total = sum(lengths)
    suspended0 = first + (v0 - weights[0] * first) / weights[1]
    distance0 = _hanging(h0, suspended0, weights, lengths)[0] + total - suspended0

    def suspended(horizontal: float) -> float:
        return brentq(
            lambda s: _hanging(horizontal, s, weights, lengths)[1] - fairlead,
            1e-9,
            total,
            xtol=1e-10,
        )

    def mismatch(horizontal: float, excursion: float) -> float:
        s = suspended(horizontal)
        return _hanging(horizontal, s, weights, lengths)[0] + total - s - (distance0 + excursion)

    horizontal_forces, vertical_forces = [], []
    for excursion in excursions:
        if excursion > 0.0:
            raise InputError(f"inextensible_curve: excursion {excursion:g} m > 0 would need the line's elasticity")
        force = h0 if excursion == 0.0 else brentq(mismatch, 1e-3 * h0, h0, args=(excursion,), xtol=1e-6)
        horizontal_forces.append(force)
        vertical_forces.append(_hanging(force, suspended(force), weights, lengths)[2])
    return {
        "excursion_m": np.asarray(excursions, dtype=float),
        "horizontal_force_N": np.asarray(horizontal_forces),
        "vertical_force_N": np.asarray(vertical_forces),
        "mooring_line_length_m": first,
    }


def waterplane_stiffness(case: Case) -> float:
    """rho g A_wp (N/m) of the section that pierces the still water level (its diameter
    interpolated linearly along a tapered section)."""
    draft = float(case.get("spar.draft"))
    below = 0.0
    for section in case.native()["spar"]["sections"]:
        if below + section["length"] >= draft:
            fraction = (draft - below) / section["length"]
            diameter = section["bottom_diameter"] + fraction * (section["top_diameter"] - section["bottom_diameter"])
            break
        below += section["length"]
    else:  # the validation keeps the draft below the hull's top
        raise InputError("the hull does not reach the still water level")
    return float(case.get("site.water_density")) * float(case.get("site.gravity")) * math.pi * diameter**2 / 4.0


def cylinder_inertia(case: Case, form: str) -> dict[str, float]:
    """Roll, pitch and yaw inertias (kg m^2) of a uniform cylinder of the case's weight, hull length
    and diameter: ``"solid"`` about the CG, ``"solid_mid_height"`` about the cylinder's centre (the
    parallel-axis term left out), ``"shell"`` thin-walled about the CG.

    Solid: ``I_tilt = m (r^2/4 + L^2/12)``, ``I_yaw = m r^2/2``; thin-walled: ``m (r^2/2 + L^2/12)``
    and ``m r^2``; about the CG the parallel-axis term ``m d^2`` is added, ``d = L/2 - z_CG``."""
    sections = case.native()["spar"]["sections"]
    if len(sections) != 1 or sections[0]["bottom_diameter"] != sections[0]["top_diameter"]:
        raise InputError("cylinder_inertia: the hull must be one cylindrical section")
    mass = float(case.get("spar.weight")) / float(case.get("site.gravity"))
    length, radius = float(sections[0]["length"]), float(sections[0]["bottom_diameter"]) / 2.0
    offset = length / 2.0 - float(case.get("spar.cg_above_keel"))
    if form == "shell":
        tilt, yaw = mass * (radius**2 / 2.0 + length**2 / 12.0), mass * radius**2
    else:
        tilt, yaw = mass * (radius**2 / 4.0 + length**2 / 12.0), mass * radius**2 / 2.0
    if form != "solid_mid_height":
        tilt += mass * offset**2
    return {"roll": tilt, "pitch": tilt, "yaw": yaw}
