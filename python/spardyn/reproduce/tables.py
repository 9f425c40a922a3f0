"""Tables 4-8: the maximum response of each pair of variants, the paper's way (abrupt start,
largest excursion over the record, signed) and in the true steady state (ramped start), with the
percentage changes the paper reports; each row's note says why ours differs, citing a
demonstration."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from spardyn.reproduce.demonstrations import drag_damps
from spardyn.reproduce.paper import (
    NO_TREND_PERCENT,
    RESPONSE_DOFS,
    TOLERANCE_PERCENT,
    UNITS,
    is_far,
    percent_change,
    table_row,
)
from spardyn.reproduce.runs import ABRUPT, Runs
from spardyn.reproduce.verdicts import between

__all__ = ["response_tables"]


def _response_note(
    table: str, dof: str, row: Mapping[str, Any], facts: Mapping[str, Any], name: str
) -> tuple[str, list[str]]:
    """The note of a paper's-way row (abrupt start, record peak)."""
    estimate = facts["estimate"][name]
    when = estimate[f"{dof}_peak_time_s"] if dof in ("surge", "pitch") else None
    base = "abrupt start, largest excursion over the record, signed"
    if when is not None:
        base += f" (at t = {when:.1f} s)"
    if not is_far(row):
        if dof == "surge":
            return base + ": the slow surge mode's start-up swing", ["surge_startup"]
        return base, []
    if dof == "surge":
        if table == "table8":
            drag = facts["drag"]
            damping = "its main damping" if drag_damps(drag) else "some damping, not its main"
            return (
                base + f": without drag the slow mode's start-up swing loses {damping} (abrupt peak "
                f"{drag['abrupt_change']:+.1f} % against {drag['steady_change']:+.1f} % in the steady amplitude)",
                ["surge_startup", "drag"],
            )
        return (
            base + f": the start-up swing of the slow surge mode, whose size follows the mode's period "
            f"({estimate['surge_period_s']:.1f} s with added mass; linear free-mode estimate "
            f"{estimate['surge_estimate']:.2f} m, cut by the stiffening past the Fig. 7 crossover)",
            ["surge_startup", "startup_estimate"],
        )
    if dof == "heave":
        heave = facts["heave"]
        return (
            base
            + f": not reproduced. Ours is a start-up transient about a steady heave of {heave['steady_mean']:+.4f} m "
            f"mean and {heave['steady_amplitude']:.4f} m amplitude; no tested reading (design start "
            f"{heave['design_peak']:+.2f} m from the design position, lateral heave added mass {heave['lateral_peak']:+.3f} m, spring mooring "
            f"{heave['paper_model_peak']:+.3f} m) gives the paper's within {TOLERANCE_PERCENT:g} %, and the mooring "
            "could supply at most "
            f"{heave['mooring_heave']:+.4f} m of it",
            ["heave_offset"],
        )
    lies = (
        "lies between the two"
        if between(abs(row["paper"]), estimate["pitch_estimate"], estimate["pitch_steady_amplitude"])
        else "lies outside them"
    )
    return (
        base
        + f": ours is the pitch mode's start-up swing (free-mode estimate {estimate['pitch_estimate']:.4f} rad from "
        f"its {estimate['pitch_period_s']:.1f} s period; steady amplitude {estimate['pitch_steady_amplitude']:.4f} rad). "
        f"The paper's value {lies}; its pitch inertia is not given (ours: solid cylinder). Not explained",
        ["startup_estimate"],
    )


def _trend_note(table: str, dof: str, paper_change: float, ours: float, facts: Mapping[str, Any]) -> str:
    """The note of a percentage-change row: whether the paper's trend is reproduced, and why not."""
    if abs(paper_change) < NO_TREND_PERCENT and abs(ours) < NO_TREND_PERCENT:
        return f"no trend in either (both changes under {NO_TREND_PERCENT:g} %)"
    same = (paper_change > 0) == (ours > 0)
    text = "trend reproduced (same direction)" if same else "trend not reproduced (opposite direction)"
    if same and abs(ours - paper_change) <= max(TOLERANCE_PERCENT, 0.1 * abs(paper_change)):
        return text
    periods_a, periods_b = (facts["estimate"][name]["surge_period_s"] for name in ("paper-A", "paper-B"))
    mooring_heave = facts["heave"]["mooring_heave"]
    reasons = {
        ("table4", "surge"): (
            f"the lower H0 {'softens' if periods_b > periods_a else 'stiffens'} the mooring at small offsets (t = 0 "
            f"surge period {periods_b:.0f} s against {periods_a:.0f} s with added mass), so the start-up swing "
            f"{'grows' if ours > 0 else 'shrinks'}; the stiffening past the Fig. 7 crossover limits it "
            "(demonstration startup_estimate)"
        ),
        ("table5", "heave"): (
            "our heave is not driven by the stiffness coupling: the mooring's vertical pull "
            f"{'barely changes' if abs(mooring_heave) < 0.1 * abs(facts['heave']['abrupt_peak']) else 'changes'} "
            f"with surge ({mooring_heave:+.4f} m of heave at the paper's surge maximum, against our "
            f"{facts['heave']['abrupt_peak']:+.3f} m maximum; demonstration heave_offset)"
        ),
        ("table6", "surge"): (
            f"less damping gives a {'larger' if ours > 0 else 'smaller'} swing in our model; the paper's change is "
            + (f"under {NO_TREND_PERCENT:g} %" if abs(paper_change) < NO_TREND_PERCENT else f"{paper_change:+.2f} %")
        ),
        ("table8", "surge"): (
            f"drag {'is the main damping of' if drag_damps(facts['drag']) else 'damps'} the slow surge mode in our "
            "relative-velocity Morison drag (demonstration drag)"
        ),
    }
    reason = reasons.get((table, dof))
    if reason is None:
        if dof == "heave":
            reason = "our heave maxima are start-up transients of a small heave response (demonstration heave_offset)"
        elif dof == "pitch":
            reason = "our pitch maxima are the pitch mode's start-up swing (demonstration startup_estimate)"
        else:
            reason = "the maxima are start-up swings, set by the excited mode's period (demonstration startup_estimate)"
    return f"{text}; magnitude differs: {reason}" if same else f"{text}: {reason}"


def response_tables(paper: Mapping[str, Any], runs: Runs, facts: Mapping[str, Any]) -> dict[str, list[dict[str, Any]]]:
    """The rows of Tables 4-8 by table id; ``facts``: those of the demonstrations, by name."""
    out: dict[str, list[dict[str, Any]]] = {}
    for table in paper["tables"]:
        rows = []
        maxima: list[dict[str, float]] = []
        steady_amplitudes: list[dict[str, float]] = []
        for variant in table["variants"]:
            name = variant["case"]
            abrupt, ramped = runs.get(name, ABRUPT), runs.get(name)
            window = runs.case(name).native()["simulation"]["output_window"]
            maxima.append({dof: abrupt.summary[dof]["record_peak"] for dof in RESPONSE_DOFS})
            steady_amplitudes.append({dof: ramped.summary[dof]["amplitude"] for dof in RESPONSE_DOFS})
            for dof in RESPONSE_DOFS:
                row = table_row(variant["variant"], dof, UNITS[dof], variant[dof], maxima[-1][dof])
                row["note"], row["demonstrations"] = _response_note(table["id"], dof, row, facts, name)
                rows.append(row)
            for dof in RESPONSE_DOFS:
                where = (
                    f"ramped start, over t = {window[0]:g} to {window[1]:g} s; the paper gives no steady-state value"
                )
                rows.append(
                    table_row(
                        variant["variant"],
                        f"{dof}_steady_amplitude",
                        UNITS[dof],
                        None,
                        ramped.summary[dof]["amplitude"],
                        where,
                    )
                )
                rows.append(
                    table_row(
                        variant["variant"],
                        f"{dof}_steady_mean",
                        UNITS[dof],
                        None,
                        ramped.summary[dof]["mean"],
                        where,
                    )
                )
        first, second = (variant["variant"] for variant in table["variants"])
        label = f"{second} against {first}"
        for dof in RESPONSE_DOFS:
            paper_change = float(table["percent"][dof])
            ours = percent_change(maxima[0][dof], maxima[1][dof])
            note = _trend_note(table["id"], dof, paper_change, ours, facts)
            if "paper_text_percent" in table:
                note += (
                    f"; the paper's text states {float(table['paper_text_percent'][dof]):+.2f} % (the first variant against "
                    "the second)"
                )
            row = table_row(label, f"{dof}_change_percent", "%", paper_change, ours, note)
            row["difference_percent"] = None  # a change of a change is no measure: the note compares the trends
            rows.append(row)
        for dof in RESPONSE_DOFS:
            ours = percent_change(steady_amplitudes[0][dof], steady_amplitudes[1][dof])
            rows.append(
                table_row(
                    label,
                    f"{dof}_steady_amplitude_change_percent",
                    "%",
                    None,
                    ours,
                    "true steady state, ramped start",
                )
            )
        out[table["id"]] = rows
    return out
