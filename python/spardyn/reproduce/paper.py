"""The paper's published numbers, and the rows that set ours beside them.

The numbers are data (``spardyn/data/paper_results.toml``), never literals here. A row compares
one quantity: ``paper``, ``ours`` and ``difference_percent = 100 (ours - paper) / |paper|``.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Iterable, Mapping
from importlib import resources
from typing import Any

from spardyn.dofs import UNITS

__all__ = [
    "NO_TREND_PERCENT",
    "PAPER_FIGURES",
    "RESPONSE_DOFS",
    "ROW_KEYS",
    "TABLE3_CASES",
    "TABLES",
    "TOLERANCE_PERCENT",
    "UNITS",
    "paper_results",
]

TABLES = ("table3", "table4", "table5", "table6", "table7", "table8")
ROW_KEYS = (
    "variant",
    "quantity",
    "unit",
    "paper",
    "ours",
    "difference_percent",
    "note",
    "demonstrations",
)
RESPONSE_DOFS = ("surge", "heave", "pitch")

# The cases of Table 3 (the paper's "case A" and "case B").
TABLE3_CASES = {"A": "paper-A", "B": "paper-B"}
# The paper's figures of each table's time histories (bibliographic, for the report's captions).
PAPER_FIGURES = {
    "table4": "8-9",
    "table5": "10-11",
    "table6": "12-13",
    "table7": "14-16",
    "table8": "17-18",
}
# A relative difference beyond which a row's note must say why.
TOLERANCE_PERCENT = 10.0
# Percentage changes below which neither the paper's nor ours is a trend.
NO_TREND_PERCENT = 1.0


def paper_results() -> dict[str, Any]:
    """The paper's published numbers (``spardyn/data/paper_results.toml``)."""
    text = resources.files("spardyn").joinpath("data", "paper_results.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)


def variant_cases(paper: Mapping[str, Any]) -> list[str]:
    """The shipped case of every variant of Tables 4-8, each once, in the tables' order."""
    names: list[str] = []
    for table in paper["tables"]:
        for variant in table["variants"]:
            if variant["case"] not in names:
                names.append(variant["case"])
    return names


def variant_surge(paper: Mapping[str, Any], case_name: str) -> float | None:
    """The paper's surge maximum (m) of the first variant run with ``case_name``, or None."""
    for table in paper["tables"]:
        for variant in table["variants"]:
            if variant["case"] == case_name:
                return float(variant["surge"])
    return None


def percent_change(first: float, second: float) -> float:
    """The paper's percentage change of a maximum: of the magnitude, second against first."""
    return 100.0 * (abs(second) - abs(first)) / abs(first)


def relative_difference(ours: float | None, paper: float | None) -> float | None:
    """``100 (ours - paper) / |paper|``, or None where either is missing or ours is not finite."""
    if ours is None or paper is None or paper == 0.0 or not math.isfinite(ours):
        return None
    return 100.0 * (ours - paper) / abs(paper)


def table_row(
    variant: str,
    quantity: str,
    unit: str,
    paper: float | None,
    ours: float | None,
    note: str = "",
    demonstrations: Iterable[str] = (),
) -> dict[str, Any]:
    """One row of a table, its keys :data:`ROW_KEYS`."""
    return {
        "variant": variant,
        "quantity": quantity,
        "unit": unit,
        "paper": None if paper is None else float(paper),
        "ours": None if ours is None else float(ours),
        "difference_percent": relative_difference(ours, paper),
        "note": note,
        "demonstrations": list(demonstrations),
    }


def is_far(row: Mapping[str, Any]) -> bool:
    """Whether ours and the paper's differ by more than :data:`TOLERANCE_PERCENT`."""
    value = row["difference_percent"]
    return value is not None and abs(value) > TOLERANCE_PERCENT
