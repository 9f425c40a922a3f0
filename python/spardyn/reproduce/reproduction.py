"""The whole reproduction: plan every run, run them in parallel, build the studies' rows and
demonstrations into one report dict, and write the files of ``--out DIR`` (only into DIR)."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from spardyn import validation_oc3
from spardyn.errors import InputError
from spardyn.reproduce.choices import choices, plan_choices
from spardyn.reproduce.demonstrations import (
    DAMPING_RATIOS,
    RAMPS,
    drag_demonstration,
    estimate_demonstration,
    heave_demonstration,
    startup_demonstration,
)
from spardyn.reproduce.fig7 import fig7
from spardyn.reproduce.figures import draw_figures, figure_count
from spardyn.reproduce.paper import TABLE3_CASES, paper_results, variant_cases
from spardyn.reproduce.report import report_markdown, write_csv
from spardyn.reproduce.runs import ABRUPT, DESIGN_START, Runs
from spardyn.reproduce.table3 import table3
from spardyn.reproduce.tables import response_tables
from spardyn.reproduce.validation import validation_markdown
from spardyn.simulation import check_instruction_set

__all__ = ["reproduce", "write_files"]


def plan(paper: Mapping[str, Any], runs: Runs) -> None:
    """Declare every run the studies need (each variant abrupt and ramped, the start-up, heave
    and choices' runs)."""
    for name in [*TABLE3_CASES.values(), *variant_cases(paper)]:
        runs.want(name, ABRUPT)
        runs.want(name)
    first = TABLE3_CASES["A"]
    duration = float(runs.case(first).get("simulation.duration"))
    base_ratio = float(runs.case(first).get("damping.ratio"))
    ramp = float(runs.case(first).get("simulation.ramp_duration"))
    for length in RAMPS:
        if length < duration and length != ramp:
            runs.want(first, {"simulation.ramp_duration": length})
    for ratio in DAMPING_RATIOS:
        if ratio != base_ratio:
            runs.want(first, {**ABRUPT, "damping.ratio": ratio})
    runs.want(first, DESIGN_START)
    runs.want(first, {**ABRUPT, "spar.imbalance": "ballast"})
    runs.want(first, {**ABRUPT, "hydrodynamics.heave_added_mass": "lateral"})
    runs.want(first, {**ABRUPT, "mooring.model": "paper"})
    runs.want(first, {"waves.height": float(runs.case(first).get("waves.height")) / 2.0})
    plan_choices(runs)


def reproduce(
    out: str | Path | None = None,
    quick: bool = False,
    progress: Callable[[float], None] | bool | None = None,
    *,
    overrides: Sequence[str] = (),
    docs: str | Path | None = None,
    paper: Mapping[str, Any] | None = None,
    instruction_set: str | None = None,
) -> dict[str, Any]:
    """Run the paper's section 11 and compare; returns ``{"table3": rows, ..., "table8": rows,
    "fig7": rows, "demonstrations": {...}, "choices": [...], "oc3_hywind": {...}, "settings": {...}}``
    (``oc3_hywind``: the second validation, :func:`spardyn.validation_oc3.check` of the shipped
    case as it is, whatever ``overrides`` and ``quick``).

    ``out``: a directory for ``report.md``, ``reproduction.csv``, ``validation.md`` and
    ``figures/`` (nothing is written elsewhere). ``quick``: coarse time step and short record (a
    smoke test). ``progress``: called with the fraction done (0 to 1) after each run and figure;
    a bool is accepted and draws nothing (the command line draws the bar). ``overrides``:
    ``--set`` strings applied to every run. ``docs``: also write the validation notes to this
    path. ``paper``: the paper's numbers (default :func:`paper_results`, the shipped data file).
    ``instruction_set``: the hot loops' build of every run (``None``: the default), as
    :func:`spardyn.simulate`'s.
    """
    callback = progress if callable(progress) else None
    started = time.perf_counter()
    if out is not None and Path(out).exists() and not Path(out).is_dir():
        raise InputError(f"--out {out}: not a directory")
    paper = paper_results() if paper is None else paper
    build = check_instruction_set(instruction_set)  # one error for a bad name, not one a run
    runs = Runs(quick=quick, user_overrides=tuple(overrides), instruction_set=instruction_set)
    plan(paper, runs)
    total = len(runs.planned) + (figure_count(paper) if out is not None else 0)

    def step(done: int) -> None:
        if callback is not None:
            callback(done / total)

    runs.execute(step)
    fig7_rows, curves, demonstrations = fig7(paper, runs)
    table3_rows, steady_demo = table3(paper, runs)
    demonstrations.update(steady_demo)
    startup, startup_facts = startup_demonstration(paper, runs)
    estimate, estimate_facts = estimate_demonstration(paper, runs)
    heave, heave_facts = heave_demonstration(paper, runs)
    drag, drag_facts = drag_demonstration(paper, runs)
    demonstrations.update(
        {
            "surge_startup": startup,
            "startup_estimate": estimate,
            "heave_offset": heave,
            "drag": drag,
        }
    )
    facts = {
        "startup": startup_facts,
        "estimate": estimate_facts,
        "heave": heave_facts,
        "drag": drag_facts,
    }
    report: dict[str, Any] = {
        "table3": table3_rows,
        **response_tables(paper, runs, facts),
        "fig7": fig7_rows,
    }
    report["demonstrations"] = demonstrations
    report["choices"] = choices(runs, paper)
    report["oc3_hywind"] = validation_oc3.check().as_dict()
    report["settings"] = {
        "quick": quick,
        "overrides": list(overrides),
        "runs": len(runs.results),
        "unplanned_runs": runs.unplanned,
        "source": paper.get("source", ""),
        "instruction_set": build,
    }
    report["settings"]["elapsed_s"] = time.perf_counter() - started
    if out is not None:
        figures = draw_figures(paper, runs, curves, Path(out), lambda done: step(len(runs.planned) + done))
        write_files(report, Path(out), figures, paper)
    if docs is not None:
        Path(docs).write_text(validation_markdown(report), encoding="utf-8")
    return report


def write_files(
    report: dict[str, Any],
    out: Path,
    figures: Mapping[str, Sequence[str]] | None = None,
    paper: Mapping[str, Any] | None = None,
) -> None:
    """Write ``report.md`` (citing ``figures``, paths relative to ``out``), ``reproduction.csv``
    and ``validation.md`` into ``out`` (created if needed), and list them in ``report["files"]``."""
    figures = figures or {}
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.md").write_text(report_markdown(report, figures, paper), encoding="utf-8")
    write_csv(report, out / "reproduction.csv")
    (out / "validation.md").write_text(validation_markdown(report), encoding="utf-8")
    report["files"] = {
        "report": str(out / "report.md"),
        "csv": str(out / "reproduction.csv"),
        "validation": str(out / "validation.md"),
        "figures": [str(out / path) for paths in figures.values() for path in paths],
    }
