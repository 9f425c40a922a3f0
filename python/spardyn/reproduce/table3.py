"""Table 3: the natural periods at t = 0 and at the paper's "steady state", cases A and B, and
the demonstration of which pose and which heave added mass the paper's steady-state periods
correspond to (``steady_periods``)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from spardyn.cases import Case
from spardyn.dofs import DOFS
from spardyn.errors import InputError
from spardyn.reproduce.fig7 import h0_label
from spardyn.reproduce.paper import TABLE3_CASES, TOLERANCE_PERCENT, table_row, variant_surge
from spardyn.reproduce.runs import ABRUPT, Runs, pose_at_peak
from spardyn.reproduce.verdicts import SAME_PERCENT, agrees
from spardyn.simulation import periods

__all__ = ["table3"]


def _periods_about_offset(case: Case, surge: float) -> dict[str, dict[str, float]]:
    """The periods about the still-water equilibrium moved by ``surge`` m."""
    equilibrium = np.array([periods(case)["equilibrium"][dof] for dof in DOFS])
    equilibrium[0] += surge
    return periods(case, about=equilibrium)


def table3(paper: Mapping[str, Any], runs: Runs) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Table 3's rows and the demonstration ``steady_periods``."""
    rows: list[dict[str, Any]] = []
    demo_rows: list[dict[str, Any]] = []
    heave_rows: list[dict[str, Any]] = []
    steady: dict[str, dict[str, float]] = {}
    for label, name in TABLE3_CASES.items():
        case = runs.case(name)
        expected = paper["table3"]["t0"][label]["initial_horizontal_force"]
        if float(case.get("mooring.initial_horizontal_force")) != float(expected):
            raise InputError(
                f"case {name} has H0 = {case.get('mooring.initial_horizontal_force')} N, Table 3 {label} {expected} N"
            )
        initial = periods(case)
        abrupt = runs.get(name, ABRUPT)
        pose, when = pose_at_peak(abrupt)
        at_peak = periods(case, about=pose)
        ramped = runs.get(name)
        at_mean = periods(case, about=ramped.mean_offset)
        paper_surge = variant_surge(paper, name)
        at_paper = _periods_about_offset(case, paper_surge) if paper_surge is not None else None
        offset = pose[0] - initial["equilibrium"]["surge"]
        for where, surge, about in (
            ("still-water equilibrium (t = 0)", 0.0, initial),
            (
                "mean of the ramped run (true steady state)",
                float(ramped.mean_offset[0] - initial["equilibrium"]["surge"]),
                at_mean,
            ),
            (f"our abrupt-start surge peak (t = {when:.1f} s)", float(offset), at_peak),
            *([("the paper's own surge maximum (Table 4)", paper_surge, at_paper)] if at_paper else []),
        ):
            demo_rows.append(
                {
                    "case": label,
                    "about": where,
                    "surge_offset_m": surge,
                    "diagonal_s": about["diagonal"]["surge"],
                    "eigen_s": about["eigen"]["surge"],
                }
            )
        added = {}
        for option in ("keel_disk", "none", "lateral"):
            alternative = periods(case.with_overrides({"hydrodynamics.heave_added_mass": option}))
            added[option] = alternative["diagonal_added_mass"]["heave"]
            heave_rows.append(
                {
                    "case": label,
                    "heave_added_mass": option,
                    "dry_mass_s": alternative["diagonal"]["heave"],
                    "with_added_mass_s": added[option],
                }
            )
        steady[label] = {
            "at_paper": at_paper["diagonal"]["surge"] if at_paper else float("nan"),
            "at_mean": at_mean["diagonal"]["surge"],
            "lateral": added["lateral"],
            "keel_disk": added["keel_disk"],
            "t0": initial["diagonal"]["surge"],
            "paper_surge": float(paper["table3"]["steady"][label]["surge"]),
            "paper_heave": float(paper["table3"]["steady"][label]["heave"]),
        }
        verdict = _verdicts(steady[label])
        variant0 = f"t = 0, case {label} ({h0_label(case)})"
        variant1 = f"steady state, case {label} ({h0_label(case)})"
        for dof in DOFS:
            note = "diagonal K and dry mass about the still-water equilibrium (the paper's method)"
            if dof in ("surge", "sway", "pitch", "roll"):
                note += f"; with the added mass and the full K (eigen): {initial['eigen'][dof]:.2f} s"
            rows.append(
                table_row(
                    variant0,
                    f"{dof}_period",
                    "s",
                    paper["table3"]["t0"][label][dof],
                    initial["diagonal"][dof],
                    note,
                )
            )
        for dof in DOFS:
            note = (
                f"diagonal K and dry mass about the pose at our abrupt-start surge maximum ({offset:+.2f} m at "
                f"t = {when:.1f} s), the paper's 'steady state'"
            )
            demos: list[str] = []
            if dof == "surge":
                note += (
                    f"; about the paper's own maximum ({paper_surge:+.3f} m): {steady[label]['at_paper']:.2f} s; "
                    f"about the true steady-state mean (ramped start): {steady[label]['at_mean']:.2f} s, "
                    f"{verdict['mean']}: the paper's steady-state surge period {verdict['is_paper']} the tangent "
                    "stiffness at its start-up swing"
                )
                demos = ["steady_periods"]
            if dof == "heave":
                note += (
                    f"; the paper's value {verdict['is_lateral']} the period with the lateral added mass applied in heave "
                    f"(heave_added_mass = lateral: {steady[label]['lateral']:.2f} s; our keel-disk added mass gives "
                    f"{steady[label]['keel_disk']:.2f} s). The lateral added mass (Cm - 1) rho pi D^2/4 per length is "
                    "the fluid entrained by motion across the axis; axial motion entrains only the fluid at the keel, so "
                    "that reading is unsound and not our default"
                )
                demos = ["steady_periods"]
            rows.append(
                table_row(
                    variant1,
                    f"{dof}_period",
                    "s",
                    paper["table3"]["steady"][label][dof],
                    at_peak["diagonal"][dof],
                    note,
                    demos,
                )
            )
    a, b = steady["A"], steady["B"]
    both = _verdicts(a, b)
    demo = {
        "title": "Table 3 'steady state': periods about which pose, and with which heave added mass",
        "question": "What do the paper's steady-state surge and heave periods correspond to?",
        "rows": demo_rows,
        "heave_rows": heave_rows,
        "finding": (
            f"The surge period about the true steady-state mean {both['is_t0']} the t = 0 period (A "
            f"{a['at_mean']:.2f} s against {a['t0']:.2f} s, B {b['at_mean']:.2f} s against {b['t0']:.2f} s; the same "
            f"within {SAME_PERCENT:g} %): the wave-frequency motion leaves the mooring's tangent stiffness "
            f"{'unchanged' if both['is_t0'] == 'is' else 'changed'}. The paper's steady-state surge periods "
            f"(A {a['paper_surge']:.2f} s, B {b['paper_surge']:.2f} s) {both['are_paper']} those of the "
            f"tangent stiffness about its own surge maxima (ours about them: A {a['at_paper']:.2f} s, B "
            f"{b['at_paper']:.2f} s; within {TOLERANCE_PERCENT:g} %), i.e. about the start-up swing, where both lines "
            "along the surge axis are softer (the one moved toward its anchor slackens, the one moved away has "
            f"lifted its clump). Its steady-state heave period ({a['paper_heave']:.2f} s) "
            f"{_verdicts(a)['is_lateral']} what the lateral added mass gives (A {a['lateral']:.2f} s; within "
            f"{SAME_PERCENT:g} %)."
        ),
    }
    return rows, {"steady_periods": demo}


def _verdicts(*cases: Mapping[str, float]) -> dict[str, str]:
    """The verbs of the steady-state periods' notes, chosen from the numbers of ``cases`` (one
    case's, or all of them for a statement about all): ``is_t0`` (the period about the steady mean
    is the t = 0 period, within SAME_PERCENT), ``mean`` (that change in words), ``is_paper`` and
    ``are_paper`` (the period about the paper's own maximum reproduces the paper's, within
    TOLERANCE_PERCENT), ``is_lateral`` (the lateral heave added mass gives the paper's heave
    period, within SAME_PERCENT)."""
    at_mean = all(agrees(case["at_mean"], case["t0"], SAME_PERCENT) for case in cases)
    at_paper = all(agrees(case["at_paper"], case["paper_surge"]) for case in cases)
    lateral = all(agrees(case["lateral"], case["paper_heave"], SAME_PERCENT) for case in cases)
    change = 100.0 * (cases[0]["at_mean"] / cases[0]["t0"] - 1.0)
    return {
        "is_t0": "is" if at_mean else "is not",
        "mean": "no change from t = 0" if at_mean else f"{change:+.1f} % from t = 0",
        "is_paper": "is" if at_paper else "is not",
        "are_paper": "are" if at_paper else "are not",
        "is_lateral": "is" if lateral else "is not",
    }
