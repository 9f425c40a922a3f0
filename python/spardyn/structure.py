"""The structure and the still-water state of a case, as ``spardyn info`` reports them.

:func:`mass_properties` assembles the platform (``spar.weight``, ``spar.cg_above_keel``,
``spar.inertia``) and the lumped masses of ``[[spar.masses]]`` by the parallel-axis theorem
(docs/model.md, "The structure"); :func:`info` builds the model and adds the hydrostatics, the
lines at the undisplaced position and at the still-water equilibrium, and the natural periods.
Positions are in the body frame at the zero pose, from the still-water level on the axis (the
reference point), z up; matrices about the system's CG, where the model's DOFs are.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from spardyn import _native
from spardyn.cases import Case, load_case
from spardyn.dofs import DOFS

__all__ = ["info", "info_text", "mass_properties"]


def _as_case(case: Case | str, overrides: Sequence[str] | dict[str, Any]) -> Case:
    if isinstance(case, Case):
        return case.with_overrides(overrides) if overrides else case
    return load_case(case, overrides)


def mass_properties(case: Case | str = "paper-A", overrides: Sequence[str] | dict[str, Any] = ()) -> dict[str, Any]:
    """The system's ``mass`` (kg), ``cg`` (``[x, y, z]`` m, off the axis too) and ``inertia``
    (3x3 kg m2 about the CG, products of inertia included), without building the model."""
    case = _as_case(case, overrides)
    raw = case.core(_native.mass_properties)
    return {"mass": raw["mass"], "cg": np.array(raw["cg"]), "inertia": np.array(raw["inertia"])}


def info(case: Case | str = "paper-A", overrides: Sequence[str] | dict[str, Any] = ()) -> dict[str, Any]:
    """The model of a case in still water.

    Returns ``mass``, ``cg``, ``inertia`` (as :func:`mass_properties`, the model's: with
    ``spar.imbalance = "ballast"`` the weight it carries), ``weight`` and ``buoyancy`` (N),
    ``displaced_volume`` (m3), ``structural_mass``, ``added_mass``, ``hydrostatic_stiffness`` and
    ``additional_stiffness`` (6x6 about the CG), ``undisplaced`` and ``equilibrium`` (each with
    ``pose`` (m, rad from the design position), ``fairlead_tensions`` and ``horizontal_forces``
    (N, one per line), ``mooring_force`` (6) and ``mooring_stiffness`` (6x6, the lines only,
    ``-dQ/dx`` about the CG)) and ``periods`` (``{dof: s}``, the generalized eigenproblem with
    the added mass at the equilibrium).
    """
    case = _as_case(case, overrides)
    raw = case.core(_native.still_water)
    out: dict[str, Any] = {}
    for key, value in raw.items():
        if key in ("undisplaced", "equilibrium"):
            out[key] = {name: np.array(entry) for name, entry in value.items()}
        elif key == "periods":
            out[key] = dict(zip(DOFS, map(float, value), strict=True))
        elif isinstance(value, list):
            out[key] = np.array(value)
        else:
            out[key] = value
    return out


def info_text(name: str, state: dict[str, Any]) -> str:
    """:func:`info`'s answer as the lines ``spardyn info`` prints."""
    cg = state["cg"]
    inertia = state["inertia"]
    lines = [
        f"case {name}",
        (f"system mass {state['mass']:.6g} kg, weight {state['weight']:.6g} N, buoyancy {state['buoyancy']:.6g} N "
        f"(displaced volume {state['displaced_volume']:.6g} m3)"),
        f"CG [{cg[0]:.6g}, {cg[1]:.6g}, {cg[2]:.6g}] m from the still-water level on the axis",
        "inertia about the CG (kg m2): "
        f"roll {inertia[0, 0]:.6g}, pitch {inertia[1, 1]:.6g}, yaw {inertia[2, 2]:.6g}"
        + (
            f"; products xy {inertia[0, 1]:.6g}, xz {inertia[0, 2]:.6g}, yz {inertia[1, 2]:.6g}"
            if np.any(inertia - np.diag(np.diag(inertia)))
            else ""
        ),
    ]
    for key, title in (("undisplaced", "undisplaced position"), ("equilibrium", "still-water equilibrium")):
        at = state[key]
        pose = ", ".join(f"{dof} {value:.6g}" for dof, value in zip(DOFS, at["pose"], strict=True))
        tensions = ", ".join(f"{value / 1e3:.6g}" for value in at["fairlead_tensions"])
        k = at["mooring_stiffness"]
        lines += [
            f"{title}: {pose} (m, rad)",
            f"  fairlead tensions (kN): {tensions}",
            (f"  mooring stiffness (lines only, about the CG): K11 {k[0, 0]:.6g} N/m, K33 {k[2, 2]:.6g} N/m, "
            f"K55 {k[4, 4]:.6g} N m/rad, K66 {k[5, 5]:.6g} N m/rad"),
        ]
    periods = ", ".join(f"{dof} {value:.4g}" for dof, value in state["periods"].items())
    lines.append(f"natural periods (s, eigen, at the equilibrium): {periods}")
    return "\n".join(lines)
