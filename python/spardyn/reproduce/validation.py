"""docs/validation.md: the model choices where the paper is silent, their computed effect, the
reproduction's findings and the remaining gaps, rendered from the report dict."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from spardyn.reproduce.paper import TABLES
from spardyn.reproduce.report import demonstration_markdown, markdown_records, summary_markdown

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
    return [
        (
            "Heave maxima (Tables 4-8)",
            "heave_offset",
            (
                f"not reproduced and not explained. The paper's maxima are {min(paper_heave):.3g} to {max(paper_heave):.3g} m, "
                f"ours {min(ours_heave):.3g} to {max(ours_heave):.3g} m (start-up transients of a small keel-pressure "
                f"response with a second-order mean). Sinking {paper_heave[0]:.3g} m needs "
                f"{budget['force_for_paper_heave_MN']:.1f} MN more downward force, which neither the mooring (its pull "
                f"changes by {budget['vertical_pull_change_at_paper_surge_kN']:+.0f} kN at the paper's surge maximum) nor a "
                "start from the design position supplies."
            ),
        ),
        (
            "Pitch maxima (Tables 4-8)",
            "startup_estimate",
            (
                f"ours (the abrupt start's pitch swing) are {min(pitch_ratio):.2f} to {max(pitch_ratio):.2f} times the "
                f"paper's; the true steady amplitude ({steady_pitch['ours']:.4f} rad) is smaller than the paper's maxima. "
                "The pitch inertia is a choice (solid cylinder); not explained further."
            ),
        ),
        (
            "Trends in H0 (Table 4) and Cd (Table 8)",
            "startup_estimate",
            (
                f"the paper's lower surge maxima with the lower H0 and without drag are not reproduced ({'; '.join(trends)}): "
                "our maxima are start-up swings, larger for the softer mooring (longer surge period) and for the slow mode "
                "left without drag damping."
            ),
        ),
        (
            "Heave coupling (Table 5)",
            "heave_offset",
            (
                f"the uncoupled stiffness changes our heave maximum by {coupling['ours']:+.1f} % (paper "
                f"{coupling['paper']:+.2f} %): our heave is not driven by the coupling terms."
            ),
        ),
        (
            "Fig. 7, slack side",
            "fig7_slack_side",
            (
                f"{slack_text}. An independent inextensible catenary agrees with the core's inextensible limit to "
                f"{slack_agreement:.2g} %, and elasticity raises the slack side by at most {slack_elasticity:.0f} %: "
                "the slack branch follows from Table 1's line data. A reading of the paper's figure, where the data "
                "file holds one, is in the Fig. 7 rows."
            ),
        ),
        (
            "Table 3, steady-state heave",
            "steady_periods",
            (
                f"the paper's {steady_heave[0]['paper']:.2f} s is reproduced only with the lateral added mass applied in heave "
                f"({lateral[0]:.2f} s), a reading we consider unsound and do not ship; ours is {steady_heave[0]['ours']:.2f} s."
            ),
        ),
    ]


def validation_markdown(report: Mapping[str, Any]) -> str:
    """docs/validation.md: the model choices where the paper is silent, their computed effect,
    the reproduction's findings and the remaining gaps. Generated; not edited by hand."""
    settings = report["settings"]
    lines = [
        "# Validation notes: spardyn against Agarwal & Jain (2003)",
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
        "`python/spardyn/data/paper_results.toml`; the choices' text is `python/spardyn/data/choices.toml`. "
        "The model is stated in `docs/model.md`; the case keys in `docs/case-format.md`. To regenerate it, run "
        "`scripts/regenerate-validation` in this checkout (a full `spardyn reproduce --out` into a temporary "
        "directory, whose `validation.md` replaces this file); `spardyn reproduce --out DIR` writes only into DIR.",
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
    lines.append("")
    return "\n".join(lines)
