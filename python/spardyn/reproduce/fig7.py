"""Fig. 7: the force-excursion curve of one mooring line for H0 = 2500 and 2000 kN, the rows
sampling it beside the paper's readings (where the data file holds one), where the two curves
cross, and the demonstrations behind the slack side and the crossover."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from spardyn import _native
from spardyn.cases import Case
from spardyn.reproduce.independent import inextensible_curve
from spardyn.reproduce.paper import TABLE3_CASES, table_row
from spardyn.reproduce.runs import Runs
from spardyn.reproduce.verdicts import MODEST_PERCENT, SAME_PERCENT, closer

__all__ = ["FIG7_EXCURSIONS", "FIG7_SAMPLES", "INEXTENSIBLE_FACTOR", "fig7"]


# Fig. 7: the excursions (m) of the curves, and where the rows sample them.
FIG7_EXCURSIONS = np.linspace(-60.0, 60.0, 241)
FIG7_SAMPLES = (-60.0, -20.0, 20.0, 60.0)
# Axial stiffness factor standing in for an inextensible line in the core.
INEXTENSIBLE_FACTOR = 1e5


def h0_label(case: Case) -> str:
    """The legend label of a case's curve, e.g. ``H0 = 2500 kN``."""
    return f"H0 = {float(case.get('mooring.initial_horizontal_force')) / 1e3:g} kN"


def _crossover(excursion: np.ndarray, first: np.ndarray, second: np.ndarray) -> float | None:
    """The smallest positive excursion past which ``second`` exceeds ``first`` (linear between
    samples), or None."""
    gap = second - first
    for i in range(len(excursion) - 1):
        if excursion[i + 1] > 0.0 and gap[i] <= 0.0 < gap[i + 1]:
            return float(excursion[i] - gap[i] * (excursion[i + 1] - excursion[i]) / (gap[i + 1] - gap[i]))
    return None


def _inextensible(case: Case) -> Case:
    """The case with its lines :data:`INEXTENSIBLE_FACTOR` times stiffer: the core's stand-in for
    an inextensible line."""
    return case.with_overrides(
        {"mooring.youngs_modulus": float(case.get("mooring.youngs_modulus")) * INEXTENSIBLE_FACTOR}
    )


def _fig7_readings(paper: Mapping[str, Any], force: float, excursion: float, key: str) -> float | None:
    for reading in paper.get("fig7", {}).get("readings", []):
        if reading.get("initial_horizontal_force") == force and reading.get("excursion") == excursion:
            value = reading.get(key)
            return None if value is None else float(value) / 1e3
    return None


def fig7(paper: Mapping[str, Any], runs: Runs) -> tuple[list[dict[str, Any]], dict[str, Any], dict[str, Any]]:
    """Fig. 7 rows, the curves (label -> ``mooring_curve`` dict), and the slack-side demonstration."""
    cases = [runs.case(name) for name in TABLE3_CASES.values()]
    curves = {h0_label(case): _native.mooring_curve(case.native(), FIG7_EXCURSIONS.copy()) for case in cases}
    slack = [x for x in FIG7_SAMPLES if x < 0.0]
    demo_rows: list[dict[str, Any]] = []
    for case, (label, curve) in zip(cases, curves.items(), strict=True):
        core_stiff = _native.mooring_curve(_inextensible(case).native(), np.asarray(slack, dtype=float))
        independent = inextensible_curve(case, slack)
        for i, x in enumerate(slack):
            elastic = float(np.interp(x, curve["excursion_m"], curve["horizontal_force_N"]))
            demo_rows.append(
                {
                    "case": label,
                    "excursion_m": x,
                    "core_elastic_kN": elastic / 1e3,
                    "core_inextensible_kN": float(core_stiff["horizontal_force_N"][i]) / 1e3,
                    "independent_inextensible_kN": float(independent["horizontal_force_N"][i]) / 1e3,
                    "core_elastic_vertical_kN": float(np.interp(x, curve["excursion_m"], curve["vertical_force_N"]))
                    / 1e3,
                    "independent_inextensible_vertical_kN": float(independent["vertical_force_N"][i]) / 1e3,
                }
            )
    agreement = max(
        abs(row["core_inextensible_kN"] / row["independent_inextensible_kN"] - 1.0) * 100.0 for row in demo_rows
    )
    elasticity = max(abs(row["core_elastic_kN"] / row["core_inextensible_kN"] - 1.0) * 100.0 for row in demo_rows)
    demo = {
        "title": "Fig. 7, slack side: elastic core, inextensible core, independent inextensible catenary",
        "question": "Is the negative (slack) branch of our force-excursion curve right?",
        "rows": demo_rows,
        "finding": (
            f"The core with the line made {INEXTENSIBLE_FACTOR:g} times stiffer and an independent "
            f"inextensible catenary written for this check (paper eqs. 1-7 and section 6 only) "
            f"{'agree' if agreement < SAME_PERCENT else 'disagree'} ({agreement:.1g} % apart); elasticity changes "
            f"the slack branch by at most {elasticity:.1f} %. The slack branch is set by the line's geometry and "
            "weight (Table 1): its force falls as the clump settles on the seabed; the elasticity "
            + ("only modifies it." if elasticity < MODEST_PERCENT else "changes it markedly.")
        ),
    }
    rows = []
    first, second = curves.values()
    for case, (label, curve) in zip(cases, curves.items(), strict=True):
        force = float(case.get("mooring.initial_horizontal_force"))
        for x in FIG7_SAMPLES:
            for key, name in (
                ("horizontal_force_N", "horizontal"),
                ("vertical_force_N", "vertical"),
            ):
                ours = float(np.interp(x, curve["excursion_m"], curve[key])) / 1e3
                reading = _fig7_readings(paper, force, x, key.removesuffix("_N"))
                note = "our curve; the data file holds no reading of the paper's figure here" if reading is None else ""
                row = table_row(label, f"{name}_force_at_{x:+g}_m", "kN", reading, ours, note)
                if x < 0.0 and name == "horizontal":
                    row["note"] = (note + "; " if note else "") + (
                        "slack side checked by an independent inextensible catenary (demonstration fig7_slack_side)"
                    )
                    row["demonstrations"] = ["fig7_slack_side"]
                rows.append(row)
    crossing = _crossover(FIG7_EXCURSIONS, first["horizontal_force_N"], second["horizontal_force_N"])
    paper_crossing = paper.get("fig7", {}).get("crossover_excursion")
    crossover_demo = _crossover_demonstration(cases, crossing, paper_crossing)
    row = table_row(
        f"{list(curves)[1]} against {next(iter(curves))}",
        "crossover_excursion",
        "m",
        paper_crossing,
        crossing,
        "excursion beyond which the lower H0 gives the higher horizontal force (the paper's section 11 text: "
        "a value read off its own figure); the line's elasticity moves it by metres "
        "(demonstration fig7_crossover)"
        + ("" if paper_crossing is not None else "; the data file holds no paper value"),
    )
    row["demonstrations"] = ["fig7_crossover"]
    rows.append(row)
    return rows, curves, {"fig7_slack_side": demo, "fig7_crossover": crossover_demo}


def _crossover_demonstration(cases: Sequence[Case], exact: float | None, paper_value: float | None) -> dict[str, Any]:
    """Where the two H0 curves cross, with the exact elastic, the paper's approximate and an
    inextensible line."""
    variants: dict[str, dict[str, Any] | None] = {
        "exact elastic catenary (default)": {},
        "the paper's approximate stretch (eqs. 8-9)": {"mooring.stretch": "paper"},
        f"inextensible (EA x {INEXTENSIBLE_FACTOR:g})": None,
    }
    rows: list[dict[str, Any]] = []
    for label, overrides in variants.items():
        if label.startswith("exact"):
            value = exact
        else:
            forces = []
            for case in cases:
                changed = case.with_overrides(overrides) if overrides is not None else _inextensible(case)
                forces.append(_native.mooring_curve(changed.native(), FIG7_EXCURSIONS.copy())["horizontal_force_N"])
            value = _crossover(FIG7_EXCURSIONS, forces[0], forces[1])
        rows.append({"line_model": label, "crossover_excursion_m": value})
    exact_value, paper_stretch, rigid = (r["crossover_excursion_m"] for r in rows)
    return {
        "title": "Fig. 7: where the 2000 kN curve overtakes the 2500 kN curve",
        "question": "Does the line model explain the gap between our crossover and the paper's?",
        "rows": rows,
        "finding": (
            f"The crossover is set by the lines' elasticity: {rigid:.2f} m for an inextensible line, "
            f"{exact_value:.2f} m for the exact elastic catenary and {paper_stretch:.2f} m with the paper's own "
            f"approximate stretch.{_crossover_verdict(exact_value, paper_stretch, paper_value)}"
        ),
    }


# The resolution of the paper's crossover, a statement in words ("beyond 12 m") read off a plotted
# curve: whole metres, so a gap under this (m) is within what it resolves.
CROSSOVER_RESOLUTION = 2.0


def _crossover_verdict(exact: float | None, paper_stretch: float | None, paper_value: float | None) -> str:
    """Whether the paper's stretch moves our crossover toward the paper's, and whether what remains
    is within the resolution of a statement in words."""
    if paper_value is None or exact is None or paper_stretch is None:
        return ""
    direction = "toward" if closer(paper_value, exact, paper_stretch) else "away from"
    remaining = paper_value - paper_stretch
    resolved = "within" if abs(remaining) < CROSSOVER_RESOLUTION else "beyond"
    return (
        f" The paper's stretch moves ours {direction} its value; the remaining {remaining:.1f} m is {resolved} what "
        f"a statement in words ('beyond {paper_value:g} m'), read off a plotted curve, resolves (taken as "
        f"{CROSSOVER_RESOLUTION:g} m)."
    )
