"""docs/validation.md: the model choices where the paper is silent, their computed effect, the
reproduction's findings and the remaining gaps, rendered from the report dict."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from spardyn import validation_oc3
from spardyn.reproduce.paper import NO_TREND_PERCENT, TABLES, TOLERANCE_PERCENT
from spardyn.reproduce.report import demonstration_markdown, markdown_records, summary_markdown
from spardyn.reproduce.verdicts import SAME_PERCENT, agrees, same_sign, thresholds_markdown

__all__ = ["validation_markdown"]


def _choices_markdown(entries: Sequence[Mapping[str, Any]]) -> list[str]:
    """Each choice: its heading, key and shipped value, its reason and its table of readings."""
    lines = []
    for entry in entries:
        lines += [
            f"### {entry['title']}",
            "",
            f"`{entry['key']}`: shipped {entry['shipped']}.",
            "",
            entry["reason"],
            "",
        ]
        if entry["rows"]:
            lines += [*markdown_records(entry["rows"]), ""]
    return lines


def _find(rows: Sequence[Mapping[str, Any]], quantity: str, variant_index: int = 0) -> Mapping[str, Any]:
    """The ``variant_index``-th row of ``quantity``."""
    matches = [row for row in rows if row["quantity"] == quantity]
    return matches[variant_index]


def _gaps(report: Mapping[str, Any]) -> list[tuple[str, str, str]]:
    """The remaining gaps, each (title, demonstration, text), with their numbers from ``report``."""
    # The coupled variants (Table 5's second is the uncoupled stiffness, a gap of its own).
    heave = [_find(report[key], "heave", i) for key in TABLES[1:] for i in (0, 1) if (key, i) != ("table5", 1)]
    pitch = [_find(report[key], "pitch", i) for key in TABLES[1:] for i in (0, 1)]
    steady_pitch = _find(report["table4"], "pitch_steady_amplitude")
    paper_heave = [abs(row["paper"]) for row in heave]
    ours_heave = [abs(row["ours"]) for row in heave]
    pitch_ratio = [row["ours"] / row["paper"] for row in pitch]
    budget = report["demonstrations"]["heave_offset"]["force_budget"]
    slack = [row for row in report["fig7"] if row["quantity"].startswith("horizontal_force_at_-")]
    slack_text = ", ".join(
        f"{row['variant']}: {row['ours']:.0f} kN at {row['quantity'].split('_at_')[1].replace('_', ' ')}"
        + ("" if row["paper"] is None else f" (paper {row['paper']:.0f} kN)")
        for row in slack
    )
    checks = report["demonstrations"]["fig7_slack_side"]["rows"]
    slack_agreement = max(
        abs(row["core_inextensible_kN"] / row["independent_inextensible_kN"] - 1.0) * 100.0 for row in checks
    )
    slack_elasticity = max(abs(row["core_elastic_kN"] / row["core_inextensible_kN"] - 1.0) * 100.0 for row in checks)
    table3 = report["table3"]
    steady_heave = [row for row in table3 if row["quantity"] == "heave_period" and row["variant"].startswith("steady")]
    demo = report["demonstrations"]["steady_periods"]
    lateral = [row["with_added_mass_s"] for row in demo["heave_rows"] if row["heave_added_mass"] == "lateral"]
    trends = []
    for key in ("table4", "table8"):
        row = _find(report[key], "surge_change_percent")
        trends.append(f"{key} paper {row['paper']:+.2f} %, ours {row['ours']:+.2f} %")
    coupling = _find(report["table5"], "heave_change_percent")
    heave_demo = report["demonstrations"]["heave_offset"]
    explaining = [
        row["run"]
        for row in heave_demo["rows"][1:]
        if "record_peak_m" in row and agrees(row["record_peak_m"], heave[0]["paper"])
    ]
    heave_reproduced = all(agrees(row["ours"], row["paper"]) for row in heave)
    heave_verdict = ("reproduced" if heave_reproduced else "not reproduced") + (
        f" and explained by {'; '.join(explaining)}" if explaining else " and not explained"
    )
    mooring_supplies = abs(budget["vertical_pull_change_at_paper_surge_kN"]) * 1e3 >= (
        budget["force_for_paper_heave_MN"] * 1e6
    )
    design_supplies = any(
        agrees(row["record_peak_m"], heave[0]["paper"])
        for row in heave_demo["rows"]
        if row.get("measured_from") == "design position"
    )
    options = (
        (
            (
                f"the mooring (its pull changes by {budget['vertical_pull_change_at_paper_surge_kN']:+.0f} kN at the "
                "paper's surge maximum)"
            ),
            mooring_supplies,
        ),
        ("a start from the design position", design_supplies),
    )
    could = [name for name, supplies in options if supplies]
    cannot = [name for name, supplies in options if not supplies]
    supply = (
        f"which neither {cannot[0]} nor {cannot[1]} supplies"
        if not could
        else "which " + " and ".join(could) + " could supply" + (f", not {cannot[0]}" if cannot else "")
    )
    pitch_reproduced = all(agrees(row["ours"], row["paper"]) for row in pitch)
    pitch_paper = [abs(row["paper"]) for row in pitch]
    steady_below = abs(steady_pitch["ours"]) < min(pitch_paper)
    trend_rows = {key: _find(report[key], "surge_change_percent") for key in ("table4", "table8")}
    trend_same = {
        key: same_sign(row["paper"], row["ours"])
        or (abs(row["paper"]) < NO_TREND_PERCENT and abs(row["ours"]) < NO_TREND_PERCENT)
        for key, row in trend_rows.items()
    }
    if all(trend_same.values()):
        trend_verdict = "are reproduced, ours going the same way"
    elif any(trend_same.values()):
        trend_verdict = "are reproduced only in " + ", ".join(key for key, same in trend_same.items() if same)
    else:
        trend_verdict = "are not reproduced, ours going the other way"
    larger = [key for key, row in trend_rows.items() if row["ours"] > 0.0]
    why = {
        "table4": "for the softer mooring (longer surge period)",
        "table8": "for the slow mode left without drag damping",
    }
    swings = (
        "our maxima are start-up swings, larger " + " and ".join(why[key] for key in larger)
        if larger
        else "our maxima are start-up swings"
    )
    coupling_driven = abs(coupling["ours"]) >= TOLERANCE_PERCENT
    lateral_verdict = (
        f"reproduced by ours ({steady_heave[0]['ours']:.2f} s)"
        if agrees(steady_heave[0]["ours"], steady_heave[0]["paper"], SAME_PERCENT)
        else (
            f"reproduced only with the lateral added mass applied in heave ({lateral[0]:.2f} s), a reading we consider "
            f"unsound and do not ship; ours is {steady_heave[0]['ours']:.2f} s"
            if agrees(lateral[0], steady_heave[0]["paper"], SAME_PERCENT)
            else f"not reproduced by ours ({steady_heave[0]['ours']:.2f} s) nor by the lateral added mass applied in "
            f"heave ({lateral[0]:.2f} s)"
        )
    )
    return [
        (
            "Heave maxima (Tables 4-8)",
            "heave_offset",
            (
                f"{heave_verdict}. The paper's maxima are {min(paper_heave):.3g} to {max(paper_heave):.3g} m, "
                f"ours {min(ours_heave):.3g} to {max(ours_heave):.3g} m (start-up transients of a small keel-pressure "
                f"response with a second-order mean). Sinking {paper_heave[0]:.3g} m needs "
                f"{budget['force_for_paper_heave_MN']:.1f} MN more downward force, {supply}."
            ),
        ),
        (
            "Pitch maxima (Tables 4-8)",
            "startup_estimate",
            (
                f"{'reproduced' if pitch_reproduced else 'not reproduced'}: ours (the abrupt start's pitch swing) are "
                f"{min(pitch_ratio):.2f} to {max(pitch_ratio):.2f} times the paper's; the true steady amplitude "
                f"({steady_pitch['ours']:.4f} rad) is {'smaller' if steady_below else 'not smaller'} than the paper's "
                "maxima. The pitch inertia is a choice (solid cylinder); no tested reading explains the difference."
            ),
        ),
        (
            "Trends in H0 (Table 4) and Cd (Table 8)",
            "startup_estimate",
            (
                f"the paper's lower surge maxima with the lower H0 and without drag {trend_verdict} "
                f"({'; '.join(trends)}): {swings}."
            ),
        ),
        (
            "Heave coupling (Table 5)",
            "heave_offset",
            (
                f"the uncoupled stiffness changes our heave maximum by {coupling['ours']:+.1f} % (paper "
                f"{coupling['paper']:+.2f} %): our heave is {'' if coupling_driven else 'not '}driven by the coupling "
                f"terms (a change of {TOLERANCE_PERCENT:g} % or more would be)."
            ),
        ),
        (
            "Fig. 7, slack side",
            "fig7_slack_side",
            (
                f"{slack_text}. An independent inextensible catenary "
                f"{'agrees' if slack_agreement < SAME_PERCENT else 'disagrees'} with the core's inextensible limit "
                f"({slack_agreement:.2g} % apart), and elasticity raises the slack side by at most "
                f"{slack_elasticity:.0f} %: the slack branch "
                f"{'follows' if slack_agreement < SAME_PERCENT else 'does not follow'} from Table 1's line data. A "
                "reading of the paper's figure, where the data file holds one, is in the Fig. 7 rows."
            ),
        ),
        (
            "Table 3, steady-state heave",
            "steady_periods",
            f"the paper's {steady_heave[0]['paper']:.2f} s is {lateral_verdict}.",
        ),
    ]


def validation_markdown(report: Mapping[str, Any]) -> str:
    """docs/validation.md: the model choices where the paper is silent, their computed effect,
    the reproduction's findings and the remaining gaps. Generated; not edited by hand."""
    settings = report["settings"]
    lines = [
        "# Validation notes: spardyn against Agarwal & Jain (2003) and OC3-Hywind",
        "",
        (
            "<!-- Generated by `spardyn reproduce --out DIR` (DIR/validation.md); scripts/regenerate-validation "
            "copies a full run's here. Do not edit by hand: change python/spardyn/reproduce/ or "
            "python/spardyn/data/choices.toml and rerun the script. -->"
        ),
        "",
        "This page is written by `spardyn reproduce`"
        + (" in quick mode: its numbers are a smoke test, not the reproduction" if settings["quick"] else "")
        + f" ({settings['runs']} runs). Every number on it is computed by that command "
        "from the shipped cases (`python/spardyn/cases/`), except the paper's, which come from "
        "`python/spardyn/data/paper_results.toml` or are cited to its tables, and the few fixed statements "
        "cited to their source (a material constant, another code); the choices' text is "
        "`python/spardyn/data/choices.toml`, its figures filled in by the run. "
        "The model is stated in `docs/model.md`; the case keys in `docs/case-format.md`. To regenerate it, run "
        "`scripts/regenerate-validation` in this checkout (a full `spardyn reproduce --out` into a temporary "
        "directory, whose `validation.md` replaces this file); `spardyn reproduce --out DIR` writes only into DIR.",
        "",
        thresholds_markdown(),
        "",
        "## The reproduction at a glance",
        "",
        *summary_markdown(report),
        "",
        (
            "The full tables, with a note on every row, are in the report `spardyn reproduce --out DIR` writes "
            "(`DIR/report.md`, `DIR/reproduction.csv`, figures in `DIR/figures/`)."
        ),
        "",
        "## How the paper got its maxima",
        "",
        report["demonstrations"]["surge_startup"]["finding"],
        "",
        "## Model choices where the paper is silent",
        "",
        (
            "Each choice is a named case option (`docs/case-format.md`); the shipped value is the physically sound reading. "
            "The tables give its effect on paper-A, computed by this command (steady values: ramped start, output window; "
            "peaks: abrupt start, whole record)."
        ),
        "",
        *_choices_markdown(report["choices"]),
        "## Demonstrations",
        "",
    ]
    for key, demo in report["demonstrations"].items():
        lines += demonstration_markdown(key, demo)
    lines += ["## Remaining gaps", ""]
    for title, demo, text in _gaps(report):
        lines += [f"- **{title}** (demonstration `{demo}`): {text}"]
    lines += [
        "",
        "## A second validation",
        "",
        ("The field's reference spar, computed by the same command (`--set` and `--quick` apply to the paper's "
        "cases only: this is the shipped `oc3-hywind` as it is)."),
        "",
        validation_oc3.markdown(report["oc3_hywind"], level=3),
    ]
    return "\n".join(lines)
