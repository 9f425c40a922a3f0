"""The second validation: the shipped ``oc3-hywind`` case against FAST's published numbers.

Natural periods of the full system (the generalized eigenproblem with the added mass, about the
undisplaced position) against FAST's eigen-analysis of OC3-Hywind (NREL/TP-500-47535; WISDEM's
verification table: surge 124.3 s, heave 30.8 s, roll and pitch 29.2 s, yaw 8.26 s), within
2 % (surge, heave, yaw) and 3 % (roll, pitch); the lines' stiffness about the undisplaced position
against the definition's (its eq. 5-3: K11 = 41,180 N/m, K33 = 11,940 N/m, K66 = 11.56e6
N m/rad), within 1 %. The still-water equilibrium and the fairlead tensions are reported beside.

``spardyn validate oc3-hywind [--json]`` prints it; :func:`markdown` is its section of
docs/validation.md (``spardyn reproduce`` writes it there).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from spardyn.cases import Case, load_case
from spardyn.dofs import DOFS
from spardyn.simulation import periods
from spardyn.structure import info

__all__ = ["CASE", "PERIODS", "STIFFNESS", "Check", "Row", "check", "markdown"]

CASE = "oc3-hywind"

# FAST's eigen-analysis (s) and the tolerance of each.
PERIODS = {
    "surge": (124.3, 0.02),
    "sway": (124.3, 0.02),
    "heave": (30.8, 0.02),
    "roll": (29.2, 0.03),
    "pitch": (29.2, 0.03),
    "yaw": (8.26, 0.02),
}

# The lines' stiffness about the undisplaced position (N/m, N m/rad), entry (i, j), and the
# tolerance. K11, K33 and K66 are the same about the CG as about the still-water point.
STIFFNESS = {
    "K11": ((0, 0), 41_180.0, 0.01),
    "K22": ((1, 1), 41_180.0, 0.01),
    "K33": ((2, 2), 11_940.0, 0.01),
    "K66": ((5, 5), 11.56e6, 0.01),
}


@dataclass(frozen=True)
class Row:
    """One compared quantity."""

    name: str
    unit: str
    model: float
    published: float
    tolerance: float

    @property
    def error(self) -> float:
        """``model / published - 1``."""
        return self.model / self.published - 1.0

    @property
    def passed(self) -> bool:
        return abs(self.error) <= self.tolerance


@dataclass(frozen=True)
class Check:
    """The comparison and the still-water state it was made at."""

    rows: list[Row]
    equilibrium: np.ndarray
    periods_at_equilibrium: dict[str, float]
    fairlead_tensions: np.ndarray
    fairlead_tensions_undisplaced: np.ndarray
    mass: float
    cg: np.ndarray

    @property
    def passed(self) -> bool:
        return all(row.passed for row in self.rows)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: ``rows`` (``name``, ``unit``, ``model``, ``published``, ``error``,
        ``tolerance``, ``passed``), ``passed`` and the still-water state."""
        return {
            "case": CASE,
            "passed": self.passed,
            "rows": [
                {
                    "name": row.name,
                    "unit": row.unit,
                    "model": row.model,
                    "published": row.published,
                    "error": row.error,
                    "tolerance": row.tolerance,
                    "passed": row.passed,
                }
                for row in self.rows
            ],
            "equilibrium": dict(zip(DOFS, map(float, self.equilibrium), strict=True)),
            "periods_at_equilibrium": self.periods_at_equilibrium,
            "fairlead_tensions": self.fairlead_tensions.tolist(),
            "fairlead_tensions_undisplaced": self.fairlead_tensions_undisplaced.tolist(),
            "mass": self.mass,
            "cg": self.cg.tolist(),
        }


def check(case: Case | str = CASE) -> Check:
    """Compares ``case`` (the shipped ``oc3-hywind`` by default) with the published numbers."""
    case = case if isinstance(case, Case) else load_case(case)
    state = info(case)
    undisplaced = periods(case, about=[0.0] * 6)["eigen"]
    rows = [
        Row(f"T {dof}", "s", undisplaced[dof], published, tolerance) for dof, (published, tolerance) in PERIODS.items()
    ]
    stiffness = state["undisplaced"]["mooring_stiffness"]
    unit = {"K11": "N/m", "K22": "N/m", "K33": "N/m", "K66": "N m/rad"}
    rows += [
        Row(name, unit[name], float(stiffness[index]), published, tolerance)
        for name, (index, published, tolerance) in STIFFNESS.items()
    ]
    return Check(
        rows=rows,
        equilibrium=state["equilibrium"]["pose"],
        periods_at_equilibrium=state["periods"],
        fairlead_tensions=state["equilibrium"]["fairlead_tensions"],
        fairlead_tensions_undisplaced=state["undisplaced"]["fairlead_tensions"],
        mass=state["mass"],
        cg=state["cg"],
    )


def _figure(value: float, unit: str) -> str:
    return f"{value:.2f}" if unit == "s" else f"{value:,.0f}"


def markdown(result: Mapping[str, Any], level: int = 2) -> str:
    """The comparison (:meth:`Check.as_dict`) as a Markdown section headed at ``level``."""
    rows = result["rows"]
    lines = [
        "#" * level + " OC3-Hywind against FAST",
        "",
        "The shipped case `oc3-hywind` (J. Jonkman, NREL/TP-500-47535, 2010: the NREL 5-MW turbine on",
        "the OC3 spar, rigid, three catenary chains; `spardyn validate oc3-hywind`). Natural periods:",
        "the generalized eigenproblem with the added mass about the undisplaced position, against FAST's",
        "eigen-analysis; the lines' stiffness about the undisplaced position against the definition's.",
        "",
        "| quantity | unit | spardyn | published | error | tolerance | |",
        "|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        mark = "pass" if row["passed"] else "**outside**"
        lines.append(
            f"| {row['name']} | {row['unit']} | {_figure(row['model'], row['unit'])} | "
            f"{_figure(row['published'], row['unit'])} | {100 * row['error']:+.2f} % | {100 * row['tolerance']:g} % | {mark} |"
        )
    worst = max((row for row in rows if row["unit"] == "s"), key=lambda row: abs(row["error"]))
    lines += ["", f"The largest gap in the periods is {worst['name']}'s, {100 * worst['error']:+.1f} %."]
    if worst["name"] in ("T roll", "T pitch"):
        lines += [
            "FAST takes the hull's added mass from WAMIT's potential flow, which falls off toward the keel and",
            "the free surface, where the Morison strips keep one Ca over the whole draft; the deep strips",
            "carry most of the pitch added inertia about the CG.",
        ]
    pose = [result["equilibrium"][dof] for dof in DOFS]
    tensions = ", ".join(f"{value / 1e3:,.1f}" for value in result["fairlead_tensions"])
    undisplaced = ", ".join(f"{value / 1e3:,.1f}" for value in result["fairlead_tensions_undisplaced"])
    lines += [
        "",
        f"System: {result['mass']:,.0f} kg, CG at z = {result['cg'][2]:.3f} m (from the still-water level, up).",
        (f"Still-water equilibrium from the undisplaced position: surge {pose[0]:.3f} m, heave {pose[2]:.4f} m, "
        f"pitch {np.degrees(pose[4]):.3f} deg. Fairlead tensions: {tensions} kN there, {undisplaced} kN undisplaced."),
    ]
    return "\n".join(lines) + "\n"
