"""The report's renderings: the terminal tables, the Markdown report (``report.md``) and the
CSV of every row (``reproduction.csv``). Pure functions of the report dict (and the paper's
table titles), writing nowhere but the path they are given."""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from spardyn._format import jsonable
from spardyn.dofs import DOFS
from spardyn.reproduce.paper import RESPONSE_DOFS, ROW_KEYS, TABLES, paper_results

__all__ = ["TITLES", "report_markdown", "terminal_tables", "write_csv"]


def format_value(value: Any, unit: str = "") -> str:
    """A table cell: ``-`` for none, periods (s) to 0.01, percentages signed, kN to 0.1, else 5
    significant digits."""
    if value is None:
        return "-"
    if isinstance(value, str):
        return value
    value = float(value)
    if not math.isfinite(value):
        return "nan"
    if unit == "s":
        return f"{value:.2f}"
    if unit in ("%", "kN"):
        return f"{value:+.2f}" if unit == "%" else f"{value:.1f}"
    return f"{value:.5g}"


def format_percent(value: float | None) -> str:
    """A difference in percent, signed to 0.1, or ``-``."""
    return "-" if value is None else f"{value:+.1f}"


TITLES = {
    "fig7": "Fig. 7: force-excursion of one mooring line",
    "table3": "Table 3: natural periods",
}


def table_titles(paper: Mapping[str, Any]) -> dict[str, str]:
    """Each table's title by id: Fig. 7's and Table 3's fixed, Tables 4-8's from the data file."""
    return {**TITLES, **{table["id"]: table["title"] for table in paper["tables"]}}


def terminal_tables(report: Mapping[str, Any], paper: Mapping[str, Any] | None = None) -> str:
    """The tables as plain text, each row's note numbered below its table; ``paper`` (default
    :func:`paper_results`) titles Tables 4-8."""
    lines = []
    titles = table_titles(paper_results() if paper is None else paper)
    for key in (*TABLES, "fig7"):
        rows = report[key]
        lines += ["", titles.get(key, key)]
        width = max(len(row["variant"]) for row in rows)
        qwidth = max(len(row["quantity"]) for row in rows)
        lines.append(
            f"  {'variant':<{width}}  {'quantity':<{qwidth}}  {'unit':<4} {'paper':>10} {'ours':>10} {'diff %':>7}  note"
        )
        notes: list[str] = []
        for row in rows:
            marker = ""
            if row["note"]:
                if row["note"] not in notes:
                    notes.append(row["note"])
                marker = f"[{notes.index(row['note']) + 1}]"
            lines.append(
                f"  {row['variant']:<{width}}  {row['quantity']:<{qwidth}}  {row['unit']:<4} "
                f"{format_value(row['paper'], row['unit']):>10} {format_value(row['ours'], row['unit']):>10} "
                f"{format_percent(row['difference_percent']):>7}  {marker}"
            )
        for number, note in enumerate(notes, start=1):
            lines.append(f"    [{number}] {note}")
    settings = report["settings"]
    lines += [
        "",
        f"{settings['runs']} runs in {settings['elapsed_s']:.1f} s on the {settings['instruction_set']} build"
        + (" (quick: not the reproduction)" if settings["quick"] else ""),
    ]
    return "\n".join(lines).lstrip("\n")


def _markdown_rows(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """A table's rows as a Markdown table, notes included."""
    lines = [
        "| variant | quantity | unit | paper | ours | difference % | note |",
        "|---|---|---|---:|---:|---:|---|",
    ]
    for row in rows:
        note = row["note"].replace("|", "\\|")
        lines.append(
            f"| {row['variant']} | {row['quantity']} | {row['unit']} | {format_value(row['paper'], row['unit'])} | "
            f"{format_value(row['ours'], row['unit'])} | {format_percent(row['difference_percent'])} | {note} |"
        )
    return lines


def markdown_records(records: Sequence[Mapping[str, Any]]) -> list[str]:
    """A list of flat dicts as a Markdown table (numbers to 5 significant digits)."""
    if not records:
        return []
    columns: list[str] = []
    for record in records:
        columns += [key for key in record if key not in columns]
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for record in records:
        cells = []
        for column in columns:
            value = record.get(column, "")
            if isinstance(value, float):
                cells.append("0" if abs(value) < 1e-9 else f"{value:.5g}")
            else:
                cells.append(str(value).replace("|", "\\|"))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def demonstration_markdown(key: str, demo: Mapping[str, Any]) -> list[str]:
    """A demonstration: its question, its tables of runs and its finding."""
    lines = [f"### {demo['title']} (`{key}`)", "", f"*{demo['question']}*", ""]
    for part in ("rows", "ramps", "damping", "heave_rows"):
        if demo.get(part):
            lines += [*markdown_records(demo[part]), ""]
    if demo.get("force_budget"):
        lines += [*markdown_records([demo["force_budget"]]), ""]
    if demo.get("wave_height_scaling"):
        scaling = demo["wave_height_scaling"]
        lines += [
            *markdown_records(
                [
                    {"wave height (m)": h, "steady heave mean (m)": m}
                    for h, m in zip(scaling["height_m"], scaling["steady_mean_m"], strict=True)
                ]
            ),
            "",
        ]
    lines += [f"**Finding.** {demo['finding']}", ""]
    return lines


def _pair(row: Mapping[str, Any] | None) -> str:
    if row is None:
        return "-"
    return f"{format_value(row['paper'], row['unit'])} / {format_value(row['ours'], row['unit'])}"


def summary_markdown(report: Mapping[str, Any]) -> list[str]:
    """Compact paper-against-ours tables: each cell is "paper / ours"."""
    lines = ["Table 3, natural periods (s), the paper's diagonal method:", ""]
    lines += ["| instant, case | " + " | ".join(DOFS) + " |", "|---|" + "---:|" * len(DOFS)]
    variants = list(dict.fromkeys(row["variant"] for row in report["table3"]))
    for variant in variants:
        cells = {row["quantity"]: row for row in report["table3"] if row["variant"] == variant}
        lines.append(f"| {variant} | " + " | ".join(_pair(cells.get(f"{dof}_period")) for dof in DOFS) + " |")
    lines += [
        "",
        (
            "Tables 4-8, maxima the paper's way (abrupt start, whole record, signed), and our true steady state "
            "(ramped start, amplitude about the mean):"
        ),
        "",
        "| table | variant | surge (m) | heave (m) | pitch (rad) | steady surge (m) | steady heave (m) | steady pitch (rad) |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for key in TABLES[1:]:
        rows = report[key]
        for variant in dict.fromkeys(row["variant"] for row in rows if not row["quantity"].endswith("_percent")):
            cells = {row["quantity"]: row for row in rows if row["variant"] == variant}
            steady = [
                f"{cells[f'{dof}_steady_amplitude']['ours']:.4g} about {cells[f'{dof}_steady_mean']['ours']:+.3g}"
                for dof in RESPONSE_DOFS
            ]
            lines.append(
                f"| {key} | {variant} | "
                + " | ".join(_pair(cells[dof]) for dof in RESPONSE_DOFS)
                + " | "
                + " | ".join(steady)
                + " |"
            )
    lines += [
        "",
        "Trends, percentage change of the second variant's maximum against the first's (paper / ours):",
        "",
        "| table | change | surge | heave | pitch |",
        "|---|---|---:|---:|---:|",
    ]
    for key in TABLES[1:]:
        cells = {row["quantity"]: row for row in report[key] if row["quantity"].endswith("_change_percent")}
        variant = cells["surge_change_percent"]["variant"]
        lines.append(
            f"| {key} | {variant} | "
            + " | ".join(_pair(cells[f"{dof}_change_percent"]) for dof in RESPONSE_DOFS)
            + " |"
        )
    return lines


def report_markdown(
    report: Mapping[str, Any],
    figures: Mapping[str, Sequence[str]] | None = None,
    paper: Mapping[str, Any] | None = None,
) -> str:
    """The Markdown report: every table with its notes, the figures (``{table or demonstration:
    [relative paths]}``), the demonstrations; ``paper`` (default :func:`paper_results`) titles
    Tables 4-8."""
    figures = figures or {}
    titles = table_titles(paper_results() if paper is None else paper)
    settings = report["settings"]
    lines = [
        "# Agarwal & Jain (2003), section 11, reproduced by spardyn",
        "",
        "Written by `spardyn reproduce`"
        + (
            " in quick mode (coarse time step, short record): a smoke test, not the reproduction."
            if settings["quick"]
            else "."
        )
        + (f" Overrides: `{' '.join(settings['overrides'])}`." if settings["overrides"] else ""),
        f"The paper's numbers come from `spardyn/data/paper_results.toml` ({settings['source']}).",
        "",
        (
            "Tables 4-8: `surge`, `heave`, `pitch` are computed the paper's way (the wave applied abruptly at t = 0 to the "
            "platform at rest, the largest excursion over the whole record, signed, from the still-water equilibrium); the "
            "`_steady_` rows are the true steady state with the default ramped start. `difference %` is "
            "100 (ours - paper) / |paper|; a note explains every difference beyond 10 %, citing a demonstration below."
        ),
        "",
        "## Summary",
        "",
        *summary_markdown(report),
        "",
    ]
    for key in ("fig7", *TABLES):
        lines += [f"## {titles.get(key, key)}", "", *_markdown_rows(report[key]), ""]
        for path in figures.get(key, ()):
            lines += [f"![{key}]({path})", ""]
    lines += ["## Demonstrations", ""]
    for key, demo in report["demonstrations"].items():
        lines += demonstration_markdown(key, demo)
        for path in figures.get(key, ()):
            lines += [f"![{key}]({path})", ""]
    return "\n".join(lines)


def write_csv(report: Mapping[str, Any], path: Path) -> None:
    """Every row of Fig. 7 and Tables 3-8 as CSV: ``table`` then :data:`ROW_KEYS` (the
    demonstrations space-separated)."""
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(["table", *ROW_KEYS])
        for key in (*TABLES, "fig7"):
            for row in report[key]:
                values = jsonable([row[column] for column in ROW_KEYS])
                values[-1] = " ".join(values[-1])
                writer.writerow([key, *("" if value is None else value for value in values)])
