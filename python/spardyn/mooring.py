"""The case's mooring lines on their own, as MoorPy users script a mooring system.

A *pose* is the platform's ``[surge, sway, heave, roll, pitch, yaw]`` (m, rad) of its centre of
gravity from the design position (the zero pose, where the case's geometry is given), the pose
:func:`spardyn.periods` takes as ``about``; ``pose=None`` is the case's still-water equilibrium.
Positions are ``[x, y, z]`` (m) in the global frame with its origin at the still water level on
the platform's design axis, ``z`` up, so that anchors lie at ``z = -site.water_depth``.

Every function solves each line exactly (the quasi-static catenary of the run, without its
interpolation table) for whatever lines the case has; the physics is in the Rust core
(``spardyn._native``), this module names and shapes what it returns.

>>> import spardyn.mooring as mooring
>>> K = mooring.stiffness("paper-A")                # 6x6 (N/m, N, N m/rad), the lines only
>>> T = mooring.tensions("paper-A")["fairlead"]     # N, one a line
>>> points = mooring.profile("paper-A", line=1)     # (n, 3), anchor to fairlead
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from spardyn import _native
from spardyn.cases import Case, load_case

__all__ = ["curve", "force", "profile", "profile_figure", "state", "stiffness", "tensions"]


def _case(case: Case | str) -> Case:
    return case if isinstance(case, Case) else load_case(case)


def _pose(pose: Sequence[float] | np.ndarray | None) -> list[float] | None:
    return None if pose is None else [float(value) for value in np.asarray(pose, dtype=float).ravel()]


def state(case: Case | str = "paper-A", pose: Sequence[float] | None = None) -> dict[str, Any]:
    """Everything the lines are at ``pose``: ``pose``, ``equilibrium`` (6), ``force`` (6),
    ``stiffness`` (6x6), and per line (arrays, one row a line) ``fairlead`` and ``anchor``
    ((n, 3) m), ``fairlead_tension``, ``anchor_tension``, ``horizontal_force``,
    ``vertical_force`` (N), ``span``, ``height``, ``grounded_length`` (m) and ``regime`` (names).

    The anchor tension is ``sqrt(H^2 + max(V - w L, 0)^2)``: ``H`` alone where line lies on the
    seabed, ``w L`` the line's submerged weight.
    """
    raw = _case(case).core(_native.mooring_at, _pose(pose))
    return {key: value if key == "regime" else np.asarray(value, dtype=float) for key, value in raw.items()}


def tensions(case: Case | str = "paper-A", pose: Sequence[float] | None = None) -> dict[str, np.ndarray]:
    """The ``fairlead`` and ``anchor`` tension (N) of every line at ``pose`` (arrays, one entry
    a line)."""
    lines = state(case, pose)
    return {"fairlead": lines["fairlead_tension"], "anchor": lines["anchor_tension"]}


def stiffness(case: Case | str = "paper-A", pose: Sequence[float] | None = None) -> np.ndarray:
    """The 6x6 tangent stiffness ``K = -dQ/dx`` (N/m, N, N m/rad) of the lines alone about
    ``pose`` (no hydrostatics, no ``spar.additional_stiffness``); symmetric with
    ``mooring.model = "exact"`` (the lines are then conservative), not in general with the
    paper's springs."""
    return state(case, pose)["stiffness"]


def force(case: Case | str, pose: Sequence[float] | None) -> np.ndarray:
    """The lines' generalized force ``Q = sum J^T F`` on the platform at ``pose`` (N, N m about
    the centre of gravity)."""
    return state(case, pose)["force"]


def profile(
    case: Case | str = "paper-A", pose: Sequence[float] | None = None, line: int = 0, points_per_segment: int = 50
) -> np.ndarray:
    """Points ``(n, 3)`` (m) along line ``line`` at ``pose`` from its anchor to its fairlead,
    ``points_per_segment`` a segment plus the touchdown, the grounded part included."""
    raw = _case(case).core(_native.mooring_line_profile, _pose(pose), line, points_per_segment)
    return np.asarray(raw, dtype=float)


def curve(case: Case | str, excursions: Sequence[float] | np.ndarray, line: int = 0) -> dict[str, Any]:
    """The force-excursion curve of line ``line`` (paper section 7, as ``spardyn mooring``
    prints it): its fairlead moved horizontally by each of ``excursions`` (m, positive away
    from its anchor) from the design position at that position's fairlead height. Keys
    ``excursion_m``, ``horizontal_force_N``, ``vertical_force_N``,
    ``horizontal_stiffness_N_per_m``, ``vertical_stiffness_N_per_m``, ``fairlead_tension_N``
    (arrays), ``regime`` and ``touchdown_segment`` (lists), and ``initial`` (the line at the
    design position: its forces, hanging and grounded lengths, span and fairlead height)."""
    values = np.ascontiguousarray(np.asarray(excursions, dtype=np.float64).ravel())
    return _case(case).core(_native.mooring_curve, values, line)


def profile_figure(
    case: Case | str = "paper-A", pose: Sequence[float] | None = None, path: str | Path | None = None
) -> Any:
    """Every line's shape at ``pose``: in elevation (each line in its own vertical plane,
    horizontal distance from the platform's axis against ``z``) and in plan; a matplotlib
    ``Figure``, saved to ``path`` when given."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    case = _case(case)
    lines = state(case, pose)
    figure = Figure(figsize=(10.0, 4.5), layout="constrained")
    FigureCanvasAgg(figure)
    elevation, plan = figure.subplots(1, 2, width_ratios=[2.0, 1.0])
    for index in range(len(lines["fairlead_tension"])):
        points = profile(case, lines["pose"], index)
        label = f"line {index}: {lines['fairlead_tension'][index] / 1e3:.4g} kN"
        elevation.plot(np.hypot(points[:, 0], points[:, 1]), points[:, 2], label=label)
        plan.plot(points[:, 0], points[:, 1])
    depth = case.data["site"]["water_depth"]
    elevation.axhline(0.0, color="C0", alpha=0.4, linewidth=0.8)
    elevation.axhline(-depth, color="0.4", linewidth=0.8)
    elevation.set_xlabel("distance from the platform's axis (m)")
    elevation.set_ylabel("z (m)")
    elevation.set_title(f"{case.name}: the lines at the {'equilibrium' if pose is None else 'given pose'}")
    elevation.legend(fontsize="small", title="fairlead tension")
    elevation.grid(True, alpha=0.3)
    plan.set_aspect("equal")
    plan.set_xlabel("x (m)")
    plan.set_ylabel("y (m)")
    plan.set_title("plan")
    plan.grid(True, alpha=0.3)
    if path is not None:
        figure.savefig(path, dpi=150)
    return figure
