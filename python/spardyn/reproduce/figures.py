"""The report's figures: Fig. 7, and for each of Tables 4-8 the equivalents of the paper's Figs.
8-18 over its first wave period and over the whole record, and the start-up comparison. Drawn by
:mod:`spardyn.plots` from the runs; saved into the directory they are given."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from spardyn.reproduce.paper import PAPER_FIGURES, RESPONSE_DOFS, TABLE3_CASES
from spardyn.reproduce.runs import ABRUPT, Runs, wave_period

__all__ = ["RECORD_SAMPLES_PER_PERIOD", "draw_figures", "figure_count"]

# Samples per wave period kept in the whole-record figures (the peaks drawn within 1 %).
RECORD_SAMPLES_PER_PERIOD = 25


def _thinned(dataset: Any, period: float) -> Any:
    """Every n-th sample of a run's dataset, about ``RECORD_SAMPLES_PER_PERIOD`` per wave period: a
    whole-record figure of 72,000 samples renders slowly and shows no more."""
    time_values = dataset["time"].values
    step = float(time_values[1] - time_values[0]) if time_values.size > 1 else period
    stride = max(1, int(period / step / RECORD_SAMPLES_PER_PERIOD))
    return dataset.isel(time=slice(None, None, stride))


def figure_count(paper: Mapping[str, Any]) -> int:
    """How many figures :func:`draw_figures` draws."""
    return 2 + 2 * len(paper["tables"])


def draw_figures(
    paper: Mapping[str, Any],
    runs: Runs,
    curves: Mapping[str, Any],
    out: Path,
    progress: Callable[[int], None] | None = None,
) -> dict[str, list[str]]:
    """Draw every figure into ``out / "figures"`` (created); ``progress(done)`` after each.
    Returns the figures' paths relative to ``out``, by the table or demonstration they belong to."""
    from spardyn import plots  # matplotlib only when figures are wanted

    (out / "figures").mkdir(parents=True, exist_ok=True)
    figures: dict[str, list[str]] = {}
    done = 0

    def saved(key: str, name: str, figure: Any) -> None:
        nonlocal done
        figure.savefig(out / "figures" / name, dpi=110)
        figures.setdefault(key, []).append(f"figures/{name}")
        done += 1
        if progress is not None:
            progress(done)

    saved("fig7", "fig07_force_excursion.png", plots.force_excursion(curves))
    period = wave_period(runs.case(TABLE3_CASES["A"]))
    for table in paper["tables"]:
        (first, second) = table["variants"]
        a, b = runs.get(first["case"], ABRUPT), runs.get(second["case"], ABRUPT)
        for suffix, window, span in (
            ("first_period", (0.0, period), f"t = 0 to {period:g} s"),
            ("record", None, "whole record"),
        ):
            figure = plots.time_histories(
                a.dataset if window else _thinned(a.dataset, period),
                None,
                RESPONSE_DOFS,
                window,
                compare=(b.dataset if window else _thinned(b.dataset, period), second["variant"]),
                label=first["variant"],
            )
            figure.axes[0].set_title(
                f"{table['id'].replace('table', 'Table ')}, abrupt start, {span} "
                f"(cf. the paper's Figs. {PAPER_FIGURES.get(table['id'], '')})"
            )
            saved(table["id"], f"{table['id']}_{suffix}.png", figure)
    name = TABLE3_CASES["A"]
    figure = plots.time_histories(
        _thinned(runs.get(name, ABRUPT).dataset, period),
        None,
        RESPONSE_DOFS,
        None,
        compare=(_thinned(runs.get(name).dataset, period), "ramped start (default)"),
        label="abrupt start",
    )
    figure.axes[0].set_title(f"{name}: abrupt start against the ramped start")
    saved("surge_startup", "startup_abrupt_vs_ramp.png", figure)
    return figures
