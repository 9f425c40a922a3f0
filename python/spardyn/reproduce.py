"""``spardyn reproduce``: the numerical study of Agarwal & Jain (2003), section 11, beside ours.

::

    spardyn reproduce [--out DIR] [--json] [--quick] [--set DOTTED.PATH=VALUE]...

Runs every study of the paper's section 11 from the shipped cases: Fig. 7 (force-excursion of one
line, H0 = 2500 and 2000 kN), Table 3 (natural periods at t = 0 and at the "steady state", cases A
and B) and Tables 4-8 (maximum response of each pair of variants), and prints them beside the
paper's numbers. The paper's numbers are data (``spardyn/data/paper_results.toml``), never
literals here.

How the paper got its maxima matters, so Tables 4-8 carry two kinds of rows:

- ``surge``, ``heave``, ``pitch``: computed the paper's way, the wave applied abruptly at t = 0 to
  the platform at rest (``simulation.start = "abrupt"``) and the largest excursion over the whole
  record, signed (``record_peak``; x along the wave, z up, from the still-water equilibrium);
- ``surge_steady_amplitude``, ``surge_steady_mean`` (and heave, pitch): the true steady state,
  the shipped ramped start, over the case's output window.

Where ours and the paper's differ by more than 10 % the row's note says why, citing a
*demonstration*: a set of runs whose numbers are part of the output (``demonstrations``).

Outputs: tables on the terminal; ``--json`` one object ``{"table3": [...], ..., "table8": [...],
"fig7": [...], "demonstrations": {...}, "choices": [...], "settings": {...}}``, each row with
``variant``, ``quantity``, ``unit``, ``paper``, ``ours``, ``difference_percent`` (100 (ours -
paper) / |paper|), ``note`` and ``demonstrations``; ``--out DIR``: ``report.md``,
``reproduction.csv``, ``validation.md`` and the figures (``figures/*.png``: Fig. 7 and the
equivalents of Figs. 8-18, over the paper's first wave period and over the whole record). A full
run (not ``--quick``, no ``--set``) with ``--out`` also rewrites ``docs/validation.md`` of the
source checkout this module belongs to, when there is one (an editable install): that file is
generated, never edited by hand.

``--set`` overrides apply to every run, before the study's own settings (a study that needs the
abrupt start sets it). ``--quick`` runs a coarse time step over a short record: a smoke test
whose numbers are not the reproduction.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import csv
import json
import math
import os
import sys
import time
import tomllib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import brentq

from spardyn import _native
from spardyn._format import jsonable
from spardyn.cases import Case, load_case
from spardyn.errors import InputError, SpardynError
from spardyn.simulation import DOFS, Result, periods, simulate

__all__ = ["main", "paper_results", "reproduce"]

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
UNITS = {
    "surge": "m",
    "sway": "m",
    "heave": "m",
    "roll": "rad",
    "pitch": "rad",
    "yaw": "rad",
}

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

ABRUPT = {"simulation.start": "abrupt"}
DESIGN_START = {"simulation.start": "abrupt", "simulation.initial_position": "design"}
QUICK = {
    "simulation.time_step": 0.1,
    "simulation.duration": 600.0,
    "simulation.ramp_duration": 200.0,
    "simulation.output_window": [400.0, 600.0],
}
# Ramp lengths (s) of the start-up study, besides the case's own.
RAMPS = (12.5, 50.0, 100.0, 200.0)
# Structural damping ratios of the start-up study, besides the cases' 5 % and 3 %.
DAMPING_RATIOS = (0.01, 0.10, 0.20)
# Fig. 7: the excursions (m) of the curves, and where the rows sample them.
FIG7_EXCURSIONS = np.linspace(-60.0, 60.0, 241)
FIG7_SAMPLES = (-60.0, -20.0, 20.0, 60.0)
# A relative difference beyond which a row's note must say why.
TOLERANCE_PERCENT = 10.0
# Percentage changes below which neither the paper's nor ours is a trend.
NO_TREND_PERCENT = 1.0
# Axial stiffness factor standing in for an inextensible line in the core.
INEXTENSIBLE_FACTOR = 1e5


def paper_results() -> dict[str, Any]:
    """The paper's published numbers (``spardyn/data/paper_results.toml``)."""
    text = resources.files("spardyn").joinpath("data", "paper_results.toml").read_text(encoding="utf-8")
    return tomllib.loads(text)


# ---------------------------------------------------------------------------------------------
# Runs: every simulation the studies need, declared first and run in parallel (the core releases
# the GIL), then looked up by (case, overrides).


def _key(name: str, overrides: Mapping[str, Any]) -> str:
    return json.dumps([name, sorted(overrides.items())], default=str)


@dataclass
class Runs:
    """The runs of one reproduction. ``case(name, overrides)`` builds a case the way every study
    does (``--set`` first, then the quick settings, then the study's overrides)."""

    quick: bool = False
    user_overrides: tuple[str, ...] = ()
    results: dict[str, Result | SpardynError] = field(default_factory=dict)
    planned: list[tuple[str, dict[str, Any]]] = field(default_factory=list)
    unplanned: int = 0

    def case(self, name: str, overrides: Mapping[str, Any] = ()) -> Case:
        base = load_case(name, list(self.user_overrides))
        return base.with_overrides({**(QUICK if self.quick else {}), **dict(overrides)})

    def want(self, name: str, overrides: Mapping[str, Any] = ()) -> None:
        overrides = dict(overrides)
        if all(_key(name, overrides) != _key(*known) for known in self.planned):
            self.planned.append((name, overrides))

    def execute(self, progress: Callable[[int], None] | None = None) -> None:
        """Run every planned case not run yet, on all cores; ``progress(done)`` after each."""
        todo = [(name, overrides) for name, overrides in self.planned if _key(name, overrides) not in self.results]
        cases = {_key(name, overrides): self.case(name, overrides) for name, overrides in todo}
        workers = max(1, min(len(cases), os.cpu_count() or 1))
        with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(simulate, case): key for key, case in cases.items()}
            try:
                for done, future in enumerate(concurrent.futures.as_completed(futures), start=1):
                    try:
                        self.results[futures[future]] = future.result()
                    except SpardynError as error:
                        self.results[futures[future]] = error
                    if progress is not None:
                        progress(done)
            except BaseException:
                # Ctrl-C or a bug: do not start the queued runs on the way out.
                for future in futures:
                    future.cancel()
                raise

    def attempt(self, name: str, overrides: Mapping[str, Any] = ()) -> Result | SpardynError:
        """The run's result, or the error it failed with (run now if it was not planned)."""
        key = _key(name, dict(overrides))
        if key not in self.results:
            self.unplanned += 1
            try:
                self.results[key] = simulate(self.case(name, overrides))
            except SpardynError as error:
                self.results[key] = error
        return self.results[key]

    def get(self, name: str, overrides: Mapping[str, Any] = ()) -> Result:
        """The run's result; re-raises the error it failed with."""
        result = self.attempt(name, overrides)
        if isinstance(result, SpardynError):
            raise result
        return result


# ---------------------------------------------------------------------------------------------
# Small measurements on runs.


def _series(result: Result, dof: str) -> tuple[np.ndarray, np.ndarray]:
    response = result.dataset["displacement"].sel(dof=dof)
    return response["time"].values, response.values


def _peak(result: Result, dof: str, window: Sequence[float] | None = None) -> tuple[float, float]:
    """(value, time) of the largest excursion from the equilibrium, signed, within ``window``."""
    t, x = _series(result, dof)
    if window is not None:
        inside = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
        t, x = t[inside], x[inside]
    index = int(np.argmax(np.abs(x)))
    return float(x[index]), float(t[index])


def _window_stats(result: Result, dof: str, window: Sequence[float]) -> dict[str, float]:
    t, x = _series(result, dof)
    x = x[(t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)]
    return {"mean": float(x.mean()), "amplitude": float(0.5 * (x.max() - x.min()))}


def _pose_at_peak(result: Result, dof: str = "surge") -> tuple[np.ndarray, float]:
    """The pose (from the design position) at the record's largest ``dof`` excursion, and when."""
    t, x = _series(result, dof)
    index = int(np.argmax(np.abs(x)))
    pose = result.equilibrium + result.dataset["displacement"].values[index]
    return pose, float(t[index])


def _change(first: float, second: float) -> float:
    """The paper's percentage change of a maximum: of the magnitude, second against first."""
    return 100.0 * (abs(second) - abs(first)) / abs(first)


def _difference(ours: float | None, paper: float | None) -> float | None:
    if ours is None or paper is None or paper == 0.0 or not math.isfinite(ours):
        return None
    return 100.0 * (ours - paper) / abs(paper)


def _row(
    variant: str,
    quantity: str,
    unit: str,
    paper: float | None,
    ours: float | None,
    note: str = "",
    demonstrations: Iterable[str] = (),
) -> dict[str, Any]:
    return {
        "variant": variant,
        "quantity": quantity,
        "unit": unit,
        "paper": None if paper is None else float(paper),
        "ours": None if ours is None else float(ours),
        "difference_percent": _difference(ours, paper),
        "note": note,
        "demonstrations": list(demonstrations),
    }


def _far(row: Mapping[str, Any]) -> bool:
    difference = row["difference_percent"]
    return difference is not None and abs(difference) > TOLERANCE_PERCENT


def _wave_period(case: Case) -> float:
    return float(case.get("waves.period"))


def _waterplane_stiffness(case: Case) -> float:
    """rho g A_wp (N/m) of the section that pierces the still water level."""
    draft = float(case.get("spar.draft"))
    below = 0.0
    for section in case.native()["spar"]["sections"]:
        if below + section["length"] >= draft:
            fraction = (draft - below) / section["length"]
            diameter = section["bottom_diameter"] + fraction * (section["top_diameter"] - section["bottom_diameter"])
            break
        below += section["length"]
    else:  # the validation keeps the draft below the hull's top
        raise InputError("the hull does not reach the still water level")
    return float(case.get("site.water_density")) * float(case.get("site.gravity")) * math.pi * diameter**2 / 4.0


# ---------------------------------------------------------------------------------------------
# An independent inextensible catenary (no code shared with the core), for Fig. 7's slack side.


def _hanging(
    horizontal: float,
    suspended: float,
    weights: Sequence[float],
    lengths: Sequence[float],
) -> tuple:
    """(X, Y, V_top) of a line hanging from its top with ``suspended`` m off a flat seabed, the
    touch-down slope zero; ``weights``/``lengths`` are its segments from the top."""
    pieces, start = [], 0.0
    for weight, length in zip(weights, lengths, strict=True):
        piece = min(max(suspended - start, 0.0), length)
        if piece > 0.0:
            pieces.append((weight, piece))
        start += length
    span = height = bottom = 0.0
    for weight, piece in reversed(pieces):
        top = bottom + weight * piece
        scale = horizontal / weight
        span += scale * (math.asinh(top / horizontal) - math.asinh(bottom / horizontal))
        height += scale * (math.hypot(1.0, top / horizontal) - math.hypot(1.0, bottom / horizontal))
        bottom = top
    return span, height, bottom


def inextensible_curve(case: Case, excursions: Sequence[float]) -> dict[str, Any]:
    """Force-excursion of one inextensible line, for excursions that slacken it (<= 0).

    The paper's section 6 initial state (H0, the fairlead angle from the horizontal, zero slope at
    touch-down in the clump) fixes the hanging mooring-line length; then for each excursion the
    horizontal force is found for which the line, its total length fixed, spans from the moved
    fairlead to the fixed anchor. Catenary segment formulas (paper eqs. 1-7), nothing else.
    """
    mooring = case.native()["mooring"]
    if mooring["fairlead_angle_from"] != "horizontal":
        raise InputError("inextensible_curve: only fairlead_angle_from = horizontal is handled")
    segments = mooring["segments"]
    weights = [float(segment["weight_per_length"]) for segment in segments]
    tail = [float(segment["length"]) for segment in segments[1:]]
    fairlead = float(case.get("site.water_depth")) - (
        float(case.get("spar.draft")) - float(case.get("spar.cg_above_keel")) - float(mooring["fairlead_above_cg"])
    )
    h0 = float(mooring["initial_horizontal_force"])
    v0 = h0 * math.tan(math.radians(float(mooring["fairlead_angle"])))

    def initial_height(first: float) -> float:
        lengths = [first, *tail]
        clump = (v0 - weights[0] * first) / weights[1]
        return _hanging(h0, first + clump, weights, lengths)[1] - fairlead

    low = max((v0 - weights[1] * tail[0]) / weights[0], 1e-6)
    first = brentq(initial_height, low, v0 / weights[0] * (1 - 1e-12), xtol=1e-10)
    lengths = [first, *tail]
    total = sum(lengths)
    suspended0 = first + (v0 - weights[0] * first) / weights[1]
    distance0 = _hanging(h0, suspended0, weights, lengths)[0] + total - suspended0

    def suspended(horizontal: float) -> float:
        return brentq(
            lambda s: _hanging(horizontal, s, weights, lengths)[1] - fairlead,
            1e-9,
            total,
            xtol=1e-10,
        )

    def mismatch(horizontal: float, excursion: float) -> float:
        s = suspended(horizontal)
        return _hanging(horizontal, s, weights, lengths)[0] + total - s - (distance0 + excursion)

    horizontal_forces, vertical_forces = [], []
    for excursion in excursions:
        if excursion > 0.0:
            raise InputError(f"inextensible_curve: excursion {excursion:g} m > 0 would need the line's elasticity")
        force = h0 if excursion == 0.0 else brentq(mismatch, 1e-3 * h0, h0, args=(excursion,), xtol=1e-6)
        horizontal_forces.append(force)
        vertical_forces.append(_hanging(force, suspended(force), weights, lengths)[2])
    return {
        "excursion_m": np.asarray(excursions, dtype=float),
        "horizontal_force_N": np.asarray(horizontal_forces),
        "vertical_force_N": np.asarray(vertical_forces),
        "mooring_line_length_m": first,
    }


# ---------------------------------------------------------------------------------------------
# Fig. 7.


def _h0_label(case: Case) -> str:
    return f"H0 = {float(case.get('mooring.initial_horizontal_force')) / 1e3:g} kN"


def _crossover(excursion: np.ndarray, first: np.ndarray, second: np.ndarray) -> float | None:
    """The smallest positive excursion past which ``second`` exceeds ``first`` (linear between
    samples), or None."""
    gap = second - first
    for i in range(len(excursion) - 1):
        if excursion[i + 1] > 0.0 and gap[i] <= 0.0 < gap[i + 1]:
            return float(excursion[i] - gap[i] * (excursion[i + 1] - excursion[i]) / (gap[i + 1] - gap[i]))
    return None


def _fig7_readings(paper: Mapping[str, Any], force: float, excursion: float, key: str) -> float | None:
    for reading in paper.get("fig7", {}).get("readings", []):
        if reading.get("initial_horizontal_force") == force and reading.get("excursion") == excursion:
            value = reading.get(key)
            return None if value is None else float(value) / 1e3
    return None


def fig7(paper: Mapping[str, Any], runs: Runs) -> tuple[list[dict[str, Any]], dict[str, Any], dict[str, Any]]:
    """Fig. 7 rows, the curves (label -> ``mooring_curve`` dict), and the slack-side demonstration."""
    cases = [runs.case(name) for name in TABLE3_CASES.values()]
    curves = {_h0_label(case): _native.mooring_curve(case.native(), FIG7_EXCURSIONS.copy()) for case in cases}
    slack = [x for x in FIG7_SAMPLES if x < 0.0]
    demo_rows = []
    for case, (label, curve) in zip(cases, curves.items(), strict=True):
        stiff = case.with_overrides(
            {"mooring.youngs_modulus": float(case.get("mooring.youngs_modulus")) * INEXTENSIBLE_FACTOR}
        )
        core_stiff = _native.mooring_curve(stiff.native(), np.asarray(slack, dtype=float))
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
            f"inextensible catenary written for this check (paper eqs. 1-7 and section 6 only) agree to "
            f"{agreement:.1g} %; elasticity changes the slack branch by at most {elasticity:.1f} %. The slack "
            "branch is set by the line's geometry and weight (Table 1): its force falls as the clump settles "
            "on the seabed; the elasticity only modifies it."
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
                row = _row(label, f"{name}_force_at_{x:+g}_m", "kN", reading, ours, note)
                if x < 0.0 and name == "horizontal":
                    row["note"] = (note + "; " if note else "") + (
                        "slack side checked by an independent inextensible catenary (demonstration fig7_slack_side)"
                    )
                    row["demonstrations"] = ["fig7_slack_side"]
                rows.append(row)
    crossing = _crossover(FIG7_EXCURSIONS, first["horizontal_force_N"], second["horizontal_force_N"])
    paper_crossing = paper.get("fig7", {}).get("crossover_excursion")
    crossover_demo = _crossover_demonstration(cases, crossing, paper_crossing)
    row = _row(
        f"{list(curves)[1]} against {next(iter(curves))}",
        "crossover_excursion",
        "m",
        paper_crossing,
        crossing,
        "excursion beyond which the lower H0 gives the higher horizontal force (the paper's section 11 text: "
        "a value read off its own figure); the line's elasticity moves it by metres "
        "(demonstration fig7_crossover)" + ("" if paper_crossing is not None else "; the data file holds no paper value"),
    )
    row["demonstrations"] = ["fig7_crossover"]
    rows.append(row)
    return rows, curves, {"fig7_slack_side": demo, "fig7_crossover": crossover_demo}


def _crossover_demonstration(cases: Sequence[Case], exact: float | None, paper_value: float | None) -> dict[str, Any]:
    """Where the two H0 curves cross, with the exact elastic, the paper's approximate and an
    inextensible line."""
    variants = {
        "exact elastic catenary (default)": {},
        "the paper's approximate stretch (eqs. 8-9)": {"mooring.stretch": "paper"},
        f"inextensible (EA x {INEXTENSIBLE_FACTOR:g})": None,
    }
    rows = []
    for label, overrides in variants.items():
        if label.startswith("exact"):
            value = exact
        else:
            forces = []
            for case in cases:
                changed = (
                    case.with_overrides(overrides)
                    if overrides is not None
                    else case.with_overrides(
                        {"mooring.youngs_modulus": float(case.get("mooring.youngs_modulus")) * INEXTENSIBLE_FACTOR}
                    )
                )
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
            "approximate stretch. The paper's stretch moves ours toward its value"
            + (
                f"; the remaining {paper_value - paper_stretch:.1f} m is within what a statement in words "
                f"('beyond {paper_value:g} m'), read off a plotted curve, resolves."
                if paper_value is not None and paper_stretch is not None
                else "."
            )
        ),
    }


# ---------------------------------------------------------------------------------------------
# Table 3: natural periods.


def _periods_about_offset(case: Case, surge: float) -> dict[str, dict[str, float]]:
    equilibrium = np.array([periods(case)["equilibrium"][dof] for dof in DOFS])
    equilibrium[0] += surge
    return periods(case, about=equilibrium)


def _variant_surge(paper: Mapping[str, Any], case_name: str) -> float | None:
    for table in paper["tables"]:
        for variant in table["variants"]:
            if variant["case"] == case_name:
                return float(variant["surge"])
    return None


def table3(paper: Mapping[str, Any], runs: Runs) -> tuple[list[dict[str, Any]], dict[str, Any]]:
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
        pose, when = _pose_at_peak(abrupt)
        at_peak = periods(case, about=pose)
        ramped = runs.get(name)
        at_mean = periods(case, about=ramped.mean_offset)
        paper_surge = _variant_surge(paper, name)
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
        }
        variant0 = f"t = 0, case {label} ({_h0_label(case)})"
        variant1 = f"steady state, case {label} ({_h0_label(case)})"
        for dof in DOFS:
            note = "diagonal K and dry mass about the still-water equilibrium (the paper's method)"
            if dof in ("surge", "sway", "pitch", "roll"):
                note += f"; with the added mass and the full K (eigen): {initial['eigen'][dof]:.2f} s"
            rows.append(
                _row(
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
                    f"about the true steady-state mean (ramped start): {steady[label]['at_mean']:.2f} s, no change "
                    "from t = 0: the paper's steady-state surge period is the tangent stiffness at its start-up swing"
                )
                demos = ["steady_periods"]
            if dof == "heave":
                note += (
                    f"; the paper's value is the period with the lateral added mass applied in heave "
                    f"(heave_added_mass = lateral: {steady[label]['lateral']:.2f} s; our keel-disk added mass gives "
                    f"{steady[label]['keel_disk']:.2f} s). The lateral added mass (Cm - 1) rho pi D^2/4 per length is "
                    "the fluid entrained by motion across the axis; axial motion entrains only the fluid at the keel, so "
                    "that reading is unsound and not our default"
                )
                demos = ["steady_periods"]
            rows.append(
                _row(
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
    demo = {
        "title": "Table 3 'steady state': periods about which pose, and with which heave added mass",
        "question": "What do the paper's steady-state surge and heave periods correspond to?",
        "rows": demo_rows,
        "heave_rows": heave_rows,
        "finding": (
            "The surge period about the true steady-state mean is the t = 0 period (A "
            f"{a['at_mean']:.2f} s, B {b['at_mean']:.2f} s): the wave-frequency motion leaves the mooring's "
            "tangent stiffness unchanged. The paper's steady-state surge periods are those of the tangent "
            f"stiffness about its own surge maxima (ours about them: A {a['at_paper']:.2f} s, B {b['at_paper']:.2f} s), "
            "i.e. about the start-up swing, where both lines along the surge axis are softer (the one moved toward its "
            "anchor slackens, the one moved away has lifted its clump). Its steady-state heave "
            f"period is what the lateral added mass gives (A {a['lateral']:.2f} s)."
        ),
    }
    return rows, {"steady_periods": demo}


# ---------------------------------------------------------------------------------------------
# Demonstrations behind Tables 4-8.


def _startup_demo(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    name = TABLE3_CASES["A"]
    case = runs.case(name)
    period = _wave_period(case)
    abrupt = runs.get(name, ABRUPT)
    ramped = runs.get(name)
    eigen = periods(case)["eigen"]
    window = case.native()["simulation"]["output_window"]
    duration = float(case.get("simulation.duration"))
    ramp = float(case.get("simulation.ramp_duration"))
    rows = []
    for label, result in (
        ("abrupt start", abrupt),
        (f"ramp {ramp:g} s (default)", ramped),
    ):
        value, when = _peak(result, "surge")
        rows.append(
            {
                "start": label,
                "record_peak_m": value,
                "peak_time_s": when,
                "first_period_peak_m": _peak(result, "surge", (0.0, period))[0],
                "half_surge_period_peak_m": _peak(result, "surge", (0.0, eigen["surge"] / 2.0))[0],
                "window_peak_m": _peak(result, "surge", window)[0],
                "steady_amplitude_m": result.summary["surge"]["amplitude"],
                "steady_mean_m": result.summary["surge"]["mean"],
            }
        )
    ramps = []
    for length in RAMPS:
        if length >= duration or length == ramp:
            continue
        result = runs.get(name, {"simulation.ramp_duration": length})
        value, when = _peak(result, "surge")
        ramps.append({"ramp_s": length, "record_peak_m": value, "peak_time_s": when})
    ramps.append(
        {
            "ramp_s": ramp,
            "record_peak_m": rows[1]["record_peak_m"],
            "peak_time_s": rows[1]["peak_time_s"],
        }
    )
    ramps.append(
        {
            "ramp_s": 0.0,
            "record_peak_m": rows[0]["record_peak_m"],
            "peak_time_s": rows[0]["peak_time_s"],
        }
    )
    ramps.sort(key=lambda row: row["ramp_s"])
    damping = []
    for ratio in sorted({*DAMPING_RATIOS, float(case.get("damping.ratio"))}):
        result = (
            runs.get(name, {**ABRUPT, "damping.ratio": ratio}) if ratio != float(case.get("damping.ratio")) else abrupt
        )
        value, when = _peak(result, "surge")
        damping.append({"damping_ratio": ratio, "record_peak_m": value, "peak_time_s": when})
    amplitude = ramped.summary["surge"]["amplitude"]
    estimate = amplitude * eigen["surge"] / period
    peak, when = rows[0]["record_peak_m"], rows[0]["peak_time_s"]
    facts = {
        "abrupt_peak": peak,
        "abrupt_time": when,
        "ramped_peak": rows[1]["record_peak_m"],
        "first_period_peak": rows[0]["first_period_peak_m"],
        "amplitude": amplitude,
        "mean": ramped.summary["surge"]["mean"],
        "estimate": estimate,
        "eigen_surge": eigen["surge"],
        "ratio": abs(peak) / amplitude,
        "short_ramp_peak": ramps[1]["record_peak_m"] if len(ramps) > 1 else float("nan"),
        "short_ramp": ramps[1]["ramp_s"] if len(ramps) > 1 else float("nan"),
        "low_damping_peak": damping[0]["record_peak_m"],
        "high_damping_peak": damping[-1]["record_peak_m"],
    }
    paper_surge = _variant_surge(paper, name)
    verified = (
        facts["ratio"] > 10.0 and abs(estimate / abs(peak) - 1.0) < 0.25 and abs(when / eigen["surge"] - 0.25) < 0.1
    )
    verdict = "verified" if verified else "not verified"
    demo = {
        "title": "Surge maxima: the slow surge mode's start-up swing (abrupt start)",
        "question": (
            "Do the paper's surge maxima come from applying the wave abruptly to a platform at rest "
            "(the start-up transient of the slow surge mode)?"
        ),
        "rows": rows,
        "ramps": ramps,
        "damping": damping,
        "finding": (
            f"Hypothesis {verdict}. With the abrupt start the surge swings to {peak:+.2f} m at t = {when:.1f} s "
            f"(the paper: {paper_surge:+.3f} m), {facts['ratio']:.0f} times the true steady-state amplitude "
            f"({amplitude:.3f} m about a mean of {facts['mean']:+.3f} m, ramped start), and the swing peaks at "
            f"{when / eigen['surge']:.2f} of the surge period ({eigen['surge']:.1f} s with added mass), as a free "
            f"oscillation started by a velocity does. Its size is that of the free mode the start leaves: the "
            f"wave-frequency velocity the platform should have at t = 0, amplitude x 2 pi / T, over the surge mode's "
            f"frequency, gives {estimate:.2f} m. Structural damping trims the first swing only modestly: 1 % to 20 % "
            f"damping gives {facts['low_damping_peak']:+.2f} to {facts['high_damping_peak']:+.2f} m. A ramp removes "
            f"it ({rows[1]['record_peak_m']:+.3f} m over the whole record with the {ramp:g} s ramp); a "
            f"{facts['short_ramp']:g} s ramp leaves {facts['short_ramp_peak']:+.2f} m, of the other sign: the size "
            "and the sign of such a 'maximum' are set by how the wave is switched on, not by the sea state. Within "
            f"the first wave period ({period:g} s, the span of the paper's Figs. 8-18) our abrupt-start surge only "
            f"reaches {facts['first_period_peak']:+.2f} m: the paper's maxima are not first-period values of our model."
        ),
    }
    return demo, facts


def _estimate_demo(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, dict[str, float]]]:
    rows = []
    facts: dict[str, dict[str, float]] = {}
    names = []
    for table in paper["tables"]:
        for variant in table["variants"]:
            if variant["case"] not in names:
                names.append(variant["case"])
    for name in names:
        case = runs.case(name)
        eigen = periods(case)["eigen"]
        period = _wave_period(case)
        abrupt, ramped = runs.get(name, ABRUPT), runs.get(name)
        row = {"case": name}
        for dof in ("surge", "pitch"):
            amplitude = ramped.summary[dof]["amplitude"]
            row[f"{dof}_period_s"] = eigen[dof]
            row[f"{dof}_steady_amplitude"] = amplitude
            row[f"{dof}_estimate"] = amplitude * eigen[dof] / period
            row[f"{dof}_abrupt_peak"] = abrupt.summary[dof]["record_peak"]
            row[f"{dof}_peak_time_s"] = _peak(abrupt, dof)[1]
        rows.append(row)
        facts[name] = row
    return (
        {
            "title": "Start-up swing of every variant against its free-mode estimate",
            "question": (
                "Does each variant's abrupt-start maximum follow from its slow-mode period and its wave-frequency "
                "response (estimate: steady amplitude x mode period / wave period)?"
            ),
            "rows": rows,
            "finding": (
                "The abrupt-start surge and pitch maxima follow the free-mode estimate within "
                + f"{max(abs(abs(r['surge_abrupt_peak']) / r['surge_estimate'] - 1) for r in rows) * 100:.0f} % (surge) and "
                + f"{max(abs(abs(r['pitch_abrupt_peak']) / r['pitch_estimate'] - 1) for r in rows) * 100:.0f} % (pitch): "
                "a variant changes its maximum mainly through the period of the mode the start excites (H0 through "
                "the mooring stiffness, Cm through the added mass), and through the damping of that mode's first "
                "swing (drag), not through the wave force it carries."
            ),
        },
        facts,
    )


def _heave_demo(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    name = TABLE3_CASES["A"]
    case = runs.case(name)
    period = _wave_period(case)
    uncoupled = next(
        v["case"] for t in paper["tables"] for v in t["variants"] if v["case"] != name and t["id"] == "table5"
    )
    rows = []

    def add(label: str, result: Result | SpardynError, from_design: bool = False) -> None:
        if isinstance(result, SpardynError):
            rows.append({"run": label, "error": str(result)})
            return
        shift = float(result.equilibrium[2]) if from_design else 0.0
        t, x = _series(result, "heave")
        x = x + shift
        index = int(np.argmax(np.abs(x)))
        first = t <= period + 1e-9
        rows.append(
            {
                "run": label,
                "measured_from": "design position" if from_design else "equilibrium",
                "record_peak_m": float(x[index]),
                "peak_time_s": float(t[index]),
                "first_period_extreme_m": float(x[first][np.argmax(np.abs(x[first]))]),
                "equilibrium_heave_m": float(result.equilibrium[2]),
                "steady_mean_m": result.summary["heave"]["mean"] + shift,
                "steady_amplitude_m": result.summary["heave"]["amplitude"],
            }
        )

    add("ramped start (true steady state)", runs.get(name))
    add("abrupt start", runs.get(name, ABRUPT))
    add("abrupt start, uncoupled K", runs.get(uncoupled, ABRUPT))
    add(
        "abrupt start from the design position",
        runs.attempt(name, DESIGN_START),
        from_design=True,
    )
    add(
        "abrupt start, weight ballasted to balance (imbalance = ballast)",
        runs.attempt(name, {**ABRUPT, "spar.imbalance": "ballast"}),
    )
    add(
        "abrupt start, lateral added mass in heave",
        runs.attempt(name, {**ABRUPT, "hydrodynamics.heave_added_mass": "lateral"}),
    )
    add(
        "abrupt start, the paper's spring mooring (model = paper)",
        runs.attempt(name, {**ABRUPT, "mooring.model": "paper"}),
    )
    height = float(case.get("waves.height"))
    half = runs.get(name, {"waves.height": height / 2.0})
    full = runs.get(name)
    mean_ratio = half.summary["heave"]["mean"] / full.summary["heave"]["mean"]
    # The most the mooring can do: the change of the lines' total vertical pull at the paper's
    # surge maximum (lines along the surge axis see -x and +x; the two across it, second order).
    paper_surge = _variant_surge(paper, name)
    paper_heave = next(v["heave"] for t in paper["tables"] for v in t["variants"] if v["case"] == name)
    paper_uncoupled = next(v["heave"] for t in paper["tables"] for v in t["variants"] if v["case"] == uncoupled)
    curve = _native.mooring_curve(case.native(), np.array([-abs(paper_surge), 0.0, abs(paper_surge)]))
    vertical = curve["vertical_force_N"]
    stiffness = _waterplane_stiffness(case)
    mooring_change = float(vertical[0] + vertical[2] - 2.0 * vertical[1])
    needed = stiffness * abs(paper_heave)
    total_pull = float(len(case.get("mooring.headings")) * vertical[1])
    facts = {
        "steady_mean": rows[0]["steady_mean_m"],
        "steady_amplitude": rows[0]["steady_amplitude_m"],
        "abrupt_peak": rows[1]["record_peak_m"],
        "uncoupled_peak": rows[2]["record_peak_m"],
        "design_peak": rows[3].get("record_peak_m", float("nan")),
        "design_first": rows[3].get("first_period_extreme_m", float("nan")),
        "sink": rows[3].get("equilibrium_heave_m", float("nan")),
        "lateral_peak": rows[5].get("record_peak_m", float("nan")),
        "paper_model_peak": rows[6].get("record_peak_m", float("nan")),
        "mean_ratio": mean_ratio,
        "mooring_change_kN": mooring_change / 1e3,
        "mooring_heave": -mooring_change / stiffness,
        "needed_MN": needed / 1e6,
        "total_pull_MN": total_pull / 1e6,
    }
    demo = {
        "title": "Heave: what could give the paper's heave maxima?",
        "question": (
            f"The paper's heave maxima ({paper_heave:+.3f} m in case A, nearly removed by the uncoupled stiffness) are "
            "far from ours: which reading of its model gives them?"
        ),
        "rows": rows,
        "force_budget": {
            "waterplane_stiffness_N_per_m": stiffness,
            "paper_surge_m": paper_surge,
            "vertical_pull_change_at_paper_surge_kN": mooring_change / 1e3,
            "heave_from_that_change_m": -mooring_change / stiffness,
            "force_for_paper_heave_MN": needed / 1e6,
            "total_vertical_pull_at_rest_MN": total_pull / 1e6,
        },
        "wave_height_scaling": {
            "height_m": [height / 2.0, height],
            "steady_mean_m": [
                half.summary["heave"]["mean"],
                full.summary["heave"]["mean"],
            ],
        },
        "finding": (
            f"Not explained. Our heave is small: {facts['steady_amplitude']:.4f} m amplitude about a mean of "
            f"{facts['steady_mean']:+.4f} m in the steady state (that mean is second order in the wave: half the "
            f"wave height gives {mean_ratio:.3f} of it), {facts['abrupt_peak']:+.3f} m at most with the abrupt start, "
            f"and about the same with the uncoupled stiffness ({facts['uncoupled_peak']:+.3f} m). The paper's uncoupled "
            f"maximum ({paper_uncoupled:+.4f} m) is {abs(paper_uncoupled) / facts['steady_amplitude']:.1f} times our "
            f"steady heave amplitude, so it is not our keel-pressure response either. No tested reading gives {paper_heave:+.3f} m: "
            f"starting from the design position, where weight and mooring pull exceed the buoyancy and the spar sinks "
            f"{-facts['sink']:.2f} m to its equilibrium, swings to {facts['design_peak']:+.2f} m from the design "
            f"position ({facts['design_first']:+.2f} m within the first wave period); the lateral added mass in heave "
            f"gives {facts['lateral_peak']:+.3f} m, the paper's spring mooring {facts['paper_model_peak']:+.3f} m. The "
            f"mooring cannot supply it: {abs(paper_heave):.3f} m of sink needs {facts['needed_MN']:.1f} MN more "
            f"downward pull (waterplane stiffness {stiffness / 1e6:.2f} MN/m), while at the paper's surge maximum "
            f"the lines' total vertical pull changes by {facts['mooring_change_kN']:+.0f} kN (a heave of "
            f"{facts['mooring_heave']:+.4f} m) and is only {facts['total_pull_MN']:.2f} MN at rest."
        ),
    }
    return demo, facts


def _drag_demo(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    table = next(t for t in paper["tables"] if t["id"] == "table8")
    (base, without) = (v["case"] for v in table["variants"])
    rows = []
    for name in (base, without):
        case = runs.case(name)
        abrupt, ramped = runs.get(name, ABRUPT), runs.get(name)
        rows.append(
            {
                "case": name,
                "drag_coefficient": float(case.get("hydrodynamics.drag_coefficient")),
                "abrupt_surge_peak_m": abrupt.summary["surge"]["record_peak"],
                "peak_time_s": _peak(abrupt, "surge")[1],
                "steady_surge_amplitude_m": ramped.summary["surge"]["amplitude"],
                "steady_surge_mean_m": ramped.summary["surge"]["mean"],
                "abrupt_window_surge_amplitude_m": abrupt.summary["surge"]["amplitude"],
            }
        )
    facts = {
        "steady_change": _change(rows[0]["steady_surge_amplitude_m"], rows[1]["steady_surge_amplitude_m"]),
        "abrupt_change": _change(rows[0]["abrupt_surge_peak_m"], rows[1]["abrupt_surge_peak_m"]),
        "window_change": _change(
            rows[0]["abrupt_window_surge_amplitude_m"],
            rows[1]["abrupt_window_surge_amplitude_m"],
        ),
    }
    demo = {
        "title": "Drag: excitation or damping?",
        "question": "Why does Cd = 0 raise our surge maximum when the paper's falls?",
        "rows": rows,
        "finding": (
            f"Removing drag changes the true steady-state surge amplitude by {facts['steady_change']:+.1f} % (drag is a "
            f"small part of the wave force on a 40 m cylinder) but the abrupt-start swing by {facts['abrupt_change']:+.1f} % "
            f"and the amplitude left in the abrupt run's output window by {facts['window_change']:+.0f} %: drag on the "
            "hull's own velocity (relative-velocity Morison, eq. 30) is the main damping of the slow surge mode. A model in "
            "which drag only adds force would lose surge without it, as the paper reports; ours loses damping."
        ),
    }
    return demo, facts


# ---------------------------------------------------------------------------------------------
# Tables 4-8.


def _response_note(
    table: str, dof: str, row: Mapping[str, Any], facts: Mapping[str, Any], name: str
) -> tuple[str, list[str]]:
    """The note of a paper's-way row (abrupt start, record peak)."""
    estimate = facts["estimate"][name]
    when = estimate[f"{dof}_peak_time_s"] if dof in ("surge", "pitch") else None
    base = "abrupt start, largest excursion over the record, signed"
    if when is not None:
        base += f" (at t = {when:.1f} s)"
    if not _far(row):
        if dof == "surge":
            return base + ": the slow surge mode's start-up swing", ["surge_startup"]
        return base, []
    if dof == "surge":
        if table == "table8":
            drag = facts["drag"]
            return (
                base + f": without drag the slow mode's start-up swing loses its main damping (abrupt peak "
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
            f"{heave['paper_model_peak']:+.3f} m) gives the paper's, and the mooring could supply at most "
            f"{heave['mooring_heave']:+.4f} m of it",
            ["heave_offset"],
        )
    return (
        base
        + f": ours is the pitch mode's start-up swing (free-mode estimate {estimate['pitch_estimate']:.4f} rad from "
        f"its {estimate['pitch_period_s']:.1f} s period; steady amplitude {estimate['pitch_steady_amplitude']:.4f} rad). "
        "The paper's value lies between the two; its pitch inertia is not given (ours: solid cylinder). Not explained",
        ["startup_estimate"],
    )


def _trend_note(table: str, dof: str, paper_change: float, ours: float, facts: Mapping[str, Any]) -> str:
    if abs(paper_change) < NO_TREND_PERCENT and abs(ours) < NO_TREND_PERCENT:
        return f"no trend in either (both changes under {NO_TREND_PERCENT:g} %)"
    same = (paper_change > 0) == (ours > 0)
    text = "trend reproduced (same direction)" if same else "trend not reproduced (opposite direction)"
    if same and abs(ours - paper_change) <= max(TOLERANCE_PERCENT, 0.1 * abs(paper_change)):
        return text
    reasons = {
        ("table4", "surge"): (
            "the lower H0 softens the mooring at small offsets (t = 0 surge period "
            f"{facts['estimate']['paper-B']['surge_period_s']:.0f} s against {facts['estimate']['paper-A']['surge_period_s']:.0f} s "
            "with added mass), so the start-up swing grows; the stiffening past the Fig. 7 crossover limits it "
            "(demonstration startup_estimate)"
        ),
        ("table5", "heave"): (
            "our heave is not driven by the stiffness coupling: the mooring's vertical pull barely changes with surge "
            f"({facts['heave']['mooring_heave']:+.4f} m of heave at the paper's surge maximum; demonstration heave_offset)"
        ),
        ("table6", "surge"): (
            "less damping gives a larger swing in our model; the paper's change is a fraction of a percent"
        ),
        ("table8", "surge"): (
            "drag damps the slow surge mode in our relative-velocity Morison drag (demonstration drag)"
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
                row = _row(variant["variant"], dof, UNITS[dof], variant[dof], maxima[-1][dof])
                row["note"], row["demonstrations"] = _response_note(table["id"], dof, row, facts, name)
                rows.append(row)
            for dof in RESPONSE_DOFS:
                where = (
                    f"ramped start, over t = {window[0]:g} to {window[1]:g} s; the paper gives no steady-state value"
                )
                rows.append(
                    _row(
                        variant["variant"],
                        f"{dof}_steady_amplitude",
                        UNITS[dof],
                        None,
                        ramped.summary[dof]["amplitude"],
                        where,
                    )
                )
                rows.append(
                    _row(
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
            ours = _change(maxima[0][dof], maxima[1][dof])
            note = _trend_note(table["id"], dof, paper_change, ours, facts)
            if "paper_text_percent" in table:
                note += (
                    f"; the paper's text states {float(table['paper_text_percent'][dof]):+.2f} % (the first variant against "
                    "the second)"
                )
            row = _row(label, f"{dof}_change_percent", "%", paper_change, ours, note)
            row["difference_percent"] = None  # a change of a change is no measure: the note compares the trends
            rows.append(row)
        for dof in RESPONSE_DOFS:
            ours = _change(steady_amplitudes[0][dof], steady_amplitudes[1][dof])
            rows.append(
                _row(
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


# ---------------------------------------------------------------------------------------------
# Model choices where the paper is silent (docs/validation.md).


@dataclass(frozen=True)
class Choice:
    """A model input the paper does not give, the readings compared and what is measured."""

    id: str
    title: str
    key: str
    reason: str
    alternatives: tuple[tuple[str, dict[str, Any]], ...] = ()
    metrics: tuple[str, ...] = ()
    windows: tuple[str, ...] = ()


# metric -> (column heading, kind of evaluation, function)
def _metric_periods(kind: str, dof: str) -> Callable[[Case, Runs, dict[str, Any]], float]:
    return lambda case, runs, overrides: periods(case)[kind][dof]


def _metric_equilibrium(case: Case, runs: Runs, overrides: dict[str, Any]) -> float:
    return periods(case)["equilibrium"]["heave"]


def _metric_curve(excursion: float) -> Callable[[Case, Runs, dict[str, Any]], float]:
    def value(case: Case, runs: Runs, overrides: dict[str, Any]) -> float:
        curve = _native.mooring_curve(case.native(), np.array([excursion]))
        return float(curve["horizontal_force_N"][0]) / 1e3

    return value


def _metric_steady(dof: str, stat: str) -> Callable[[Case, Runs, dict[str, Any]], float]:
    return lambda case, runs, overrides: runs.get(case_name_of(overrides), _strip(overrides)).summary[dof][stat]


def _metric_abrupt(dof: str) -> Callable[[Case, Runs, dict[str, Any]], float]:
    return lambda case, runs, overrides: runs.get(case_name_of(overrides), {**_strip(overrides), **ABRUPT}).summary[
        dof
    ]["record_peak"]


def _metric_iterations(case: Case, runs: Runs, overrides: dict[str, Any]) -> float:
    return float(runs.get(case_name_of(overrides), {**_strip(overrides), **ABRUPT}).dataset.attrs["mean_iterations"])


_CASE_KEY = "__case__"


def case_name_of(overrides: Mapping[str, Any]) -> str:
    return str(overrides.get(_CASE_KEY, TABLE3_CASES["A"]))


def _strip(overrides: Mapping[str, Any]) -> dict[str, Any]:
    return {key: value for key, value in overrides.items() if key != _CASE_KEY}


METRICS: dict[str, tuple[str, str, Callable[[Case, Runs, dict[str, Any]], float]]] = {
    "t0_surge": (
        "surge period t = 0 (s)",
        "periods",
        _metric_periods("diagonal", "surge"),
    ),
    "t0_heave": (
        "heave period t = 0 (s)",
        "periods",
        _metric_periods("diagonal", "heave"),
    ),
    "t0_pitch": (
        "pitch period t = 0 (s)",
        "periods",
        _metric_periods("diagonal", "pitch"),
    ),
    "t0_yaw": ("yaw period t = 0 (s)", "periods", _metric_periods("diagonal", "yaw")),
    "eigen_surge": (
        "surge period, added mass (s)",
        "periods",
        _metric_periods("eigen", "surge"),
    ),
    "eigen_pitch": (
        "pitch period, added mass (s)",
        "periods",
        _metric_periods("eigen", "pitch"),
    ),
    "heave_added": (
        "heave period, added mass (s)",
        "periods",
        _metric_periods("diagonal_added_mass", "heave"),
    ),
    "equilibrium": ("equilibrium heave (m)", "periods", _metric_equilibrium),
    "h_minus60": ("H at -60 m (kN)", "curve", _metric_curve(-60.0)),
    "h_plus60": ("H at +60 m (kN)", "curve", _metric_curve(60.0)),
    "surge_amplitude": (
        "steady surge amplitude (m)",
        "steady",
        _metric_steady("surge", "amplitude"),
    ),
    "surge_mean": ("steady surge mean (m)", "steady", _metric_steady("surge", "mean")),
    "heave_amplitude": (
        "steady heave amplitude (m)",
        "steady",
        _metric_steady("heave", "amplitude"),
    ),
    "heave_mean": ("steady heave mean (m)", "steady", _metric_steady("heave", "mean")),
    "pitch_amplitude": (
        "steady pitch amplitude (rad)",
        "steady",
        _metric_steady("pitch", "amplitude"),
    ),
    "surge_peak": ("abrupt-start surge peak (m)", "abrupt", _metric_abrupt("surge")),
    "heave_peak": ("abrupt-start heave peak (m)", "abrupt", _metric_abrupt("heave")),
    "pitch_peak": ("abrupt-start pitch peak (rad)", "abrupt", _metric_abrupt("pitch")),
    "iterations": ("iterations per step (abrupt)", "abrupt", _metric_iterations),
}

_STEADY = ("surge_amplitude", "surge_mean", "heave_mean", "pitch_amplitude")
_ABRUPT_PEAKS = ("surge_peak", "heave_peak", "pitch_peak")

CHOICES: tuple[Choice, ...] = (
    Choice(
        "youngs_modulus",
        "Young's modulus of the lines",
        "mooring.youngs_modulus",
        "Table 1 gives the lines' effective areas but not their modulus; steel (2.0e11 Pa) is the material of wire "
        "and chain. Half of it shows the sensitivity.",
        (("half: 1.0e11 Pa", {"mooring.youngs_modulus": 1.0e11}),),
        ("h_minus60", "h_plus60", "t0_surge", "t0_yaw"),
    ),
    Choice(
        "water_density",
        "Density of the water",
        "site.water_density",
        "Not given; sea water, 1025 kg/m3. Fresh water (1000) shows the sensitivity: it changes the buoyancy and so the "
        "static imbalance the spar settles by.",
        (("fresh water: 1000 kg/m3", {"site.water_density": 1000.0}),),
        ("equilibrium", "t0_heave", "t0_pitch", "surge_amplitude", "heave_mean"),
    ),
    Choice(
        "draft",
        "Draft and the weight-buoyancy imbalance",
        "spar.draft, spar.imbalance",
        "Not given. 198.14 m = 2 x (92.4 + 6.67) m is the uniform cylinder whose centre of buoyancy is 6.67 m above the CG, "
        "as Table 2 says. At that draft the weight (2.6e6 kN) plus the lines' pull exceeds the buoyancy; 'sink' (default) "
        "keeps the stated weight and solves the equilibrium (the spar settles), 'ballast' adjusts the weight to balance "
        "at the stated draft.",
        (("imbalance = ballast", {"spar.imbalance": "ballast"}),),
        ("equilibrium", "t0_heave", "t0_pitch", *_ABRUPT_PEAKS),
    ),
    Choice(
        "fairlead_height",
        "Fairlead height: Table 1 against the spar's geometry",
        "mooring.fairlead_above_cg",
        "Table 1 puts the fairleads 808.8 m above the seabed; Table 2's geometry, with the draft above, puts them at "
        "914.4 - (198.14 - 92.4 - 0.2) = 808.86 m. The two tables disagree by 6 cm. The case takes the geometry (the "
        "fairlead height is not an input of its own); 0.14 m instead of Table 2's 0.2 m above the CG puts them at "
        "Table 1's height and shows that the 6 cm matter little.",
        (("fairleads at Table 1's 808.8 m: 0.14 m above the CG", {"mooring.fairlead_above_cg": 0.14}),),
        ("equilibrium", "t0_surge", "h_plus60", "surge_mean", "surge_amplitude"),
    ),
    Choice(
        "inertia",
        "Roll, pitch and yaw inertias",
        "spar.inertia",
        "Not given; those of a uniform solid cylinder of the spar's height and diameter, about the CG. The readings "
        "below are computed here from the case's weight and hull: the solid cylinder written out (it must repeat the "
        "shipped numbers: a check of the core), the same about the cylinder's mid-height instead of the CG, and a "
        "thin-walled cylinder (the mass at the hull's skin). The paper's t = 0 pitch period (Table 3) suggests a "
        "somewhat larger pitch inertia or a smaller pitch stiffness; no parameter is fitted to it.",
        (
            ("solid cylinder, about the CG (written out)", {"__inertia__": "solid"}),
            ("solid cylinder, about its mid-height", {"__inertia__": "solid_mid_height"}),
            ("thin-walled cylinder, about the CG", {"__inertia__": "shell"}),
        ),
        ("t0_pitch", "t0_yaw", "eigen_pitch"),
    ),
    Choice(
        "fairlead_angle_from",
        "Reference of the fairlead angle",
        "mooring.fairlead_angle_from",
        "Table 1's 30 degrees could be measured from the horizontal or from the vertical; from the vertical the initial "
        "configuration has no solution (more than the 40 m of clump would have to hang), so it is from the horizontal.",
        (("from the vertical", {"mooring.fairlead_angle_from": "vertical"}),),
        ("t0_surge", "h_plus60"),
    ),
    Choice(
        "fairlead_radius",
        "Radial position of the fairleads",
        "mooring.fairlead_radius",
        "Not given; on the hull (20.26 m). It sets the mooring's yaw stiffness; half of it shows how much.",
        (("half the hull radius: 10.13 m", {"mooring.fairlead_radius": 10.13}),),
        ("t0_surge", "t0_yaw"),
    ),
    Choice(
        "stretch",
        "Elastic stretch: exact elastic catenary or the paper's approximation",
        "mooring.stretch",
        "The paper stretches each segment on its mean tension (eqs. 8-9); the exact elastic catenary integrates the "
        "tension-dependent stretch along the line (as MoorPy and MAP++ do) and is the default.",
        (("paper (eqs. 8-9)", {"mooring.stretch": "paper"}),),
        ("h_minus60", "h_plus60", "t0_surge", "surge_peak"),
    ),
    Choice(
        "mooring_model",
        "Mooring on the spar: exact geometry or the paper's springs",
        "mooring.model",
        "The paper models the lines as nonlinear horizontal springs at the fairleads with a 6x6 stiffness described in "
        "words (eqs. 15-17); the default computes each fairlead's position from the 6-DOF pose and the line forces from "
        "the catenary, the stiffness being the Jacobian of that restoring force.",
        (("paper (springs)", {"mooring.model": "paper"}),),
        ("t0_surge", "t0_yaw", "surge_amplitude", *_ABRUPT_PEAKS),
    ),
    Choice(
        "stretching",
        "Wave kinematics up to the free surface",
        "hydrodynamics.stretching",
        "The paper says only 'stretching modifications'. Wheeler stretching (default) maps the linear profile onto the "
        "instantaneous wetted length; 'none' integrates linear theory up to z = 0; 'extrapolation' extends it vertically "
        "above z = 0.",
        (
            ("none (to z = 0)", {"hydrodynamics.stretching": "none"}),
            ("extrapolation", {"hydrodynamics.stretching": "extrapolation"}),
        ),
        _STEADY + ("surge_peak",),
    ),
    Choice(
        "heave_added_mass",
        "Heave added mass",
        "hydrodynamics.heave_added_mass",
        "The paper is silent, yet its steady-state heave period grows 'because mass is increased by added mass'. The "
        "default is the added mass of the keel disk (axial motion entrains the fluid at the keel); 'lateral' applies the "
        "lateral Morison added mass in heave, which is what the paper's Table 3 implies and is unsound.",
        (
            ("none", {"hydrodynamics.heave_added_mass": "none"}),
            ("lateral", {"hydrodynamics.heave_added_mass": "lateral"}),
        ),
        ("heave_added", "heave_amplitude", "heave_peak"),
    ),
    Choice(
        "heave_force",
        "Heave wave force",
        "(no option)",
        "The paper does not say how it gets a heave force from Morison's equation, which is written for forces across "
        "the axis. Ours is the dynamic (Froude-Krylov) pressure on the keel plus the vertical Morison terms at the keel; "
        "no alternative is implemented, so its effect is not computed: the heave demonstration shows the size of the "
        "heave this gives.",
        (),
        ("heave_amplitude", "heave_mean"),
    ),
    Choice(
        "damping_form",
        "Form of the structural damping",
        "damping.form",
        "Eq. 19 defines the damping modally from the initial M and K (default); Rayleigh damping fitted at the lowest and "
        "highest natural periods is the usual alternative.",
        (("rayleigh", {"damping.form": "rayleigh"}),),
        ("surge_amplitude", "pitch_amplitude", *_ABRUPT_PEAKS),
    ),
    Choice(
        "iteration",
        "Iteration within a time step",
        "simulation.iteration",
        "The paper iterates each step with a constant K, moving (K_new - K_old) x to the load side, to 0.01 %; Newton's "
        "iteration on the nonlinear restoring force with the tangent stiffness (default) is the sound equivalent. The "
        "paper does not say where a step's iteration starts; both start from the acceleration extrapolated linearly, "
        "2 a_n - a_(n-1), whose error is O(dt^4): paper-A then passes the 0.01 % test after one correction a step, and "
        "its statistics lie within 1e-6 of a run iterated to 1e-10 (1.7e-4 from the constant-acceleration start, "
        "which took 1.047 corrections a step).",
        (("paper", {"simulation.iteration": "paper"}),),
        (*_ABRUPT_PEAKS, "iterations"),
    ),
    Choice(
        "tangent_interval",
        "Newton's tangent kept between steps",
        "simulation.tangent_interval",
        "The paper never updates its K, so it is silent on how often Newton's tangent should be. It is evaluated at the "
        "first iteration of the first step and of every 20th step after it, and at every iteration after a step's first "
        "(a step the kept tangent does not settle at once); the inverse of the effective stiffness is reused in "
        "between, as implicit integrators do (CVODE rebuilds its Newton matrix at least every 20 steps). Both converge to the same solution of each "
        "step; a kept tangent leaves about rho / (1 - rho) of the last correction, rho = |K_eff^-1 (K_t - K_kept)|, "
        "and a0 M (1,600 times the mass at dt = 0.05 s, above 4.2e11 N/m in surge) dominates the mooring's tangent "
        "(about 2.4e5 N/m in surge) by six orders: paper-A's statistics agree with a tangent at every iteration (1) to "
        "about 1e-11, for 1.3x fewer instructions a run than that.",
        (("1", {"simulation.tangent_interval": 1}),),
        (*_ABRUPT_PEAKS, "iterations"),
    ),
    Choice(
        "start",
        "Start-up: ramp or abrupt",
        "simulation.start, simulation.ramp_duration",
        "The paper applies the wave at t = 0 to the platform at rest; that excites the slow surge mode (the "
        "demonstration surge_startup). The default ramps the wave up over 400 s (about two surge periods with added mass) "
        "so that the steady state is reached within the record; the abrupt start is kept for the paper's maxima.",
        (("abrupt", {"simulation.start": "abrupt"}),),
        ("surge_amplitude", "surge_mean", "pitch_amplitude"),
    ),
    Choice(
        "output_window",
        "Window of the steady-state statistics",
        "simulation.output_window",
        "The paper reports 'maximum steady-state response' without a window. The default is the last third of the "
        "3600 s record (after the ramp and several surge periods); windows of twice and half that length show the "
        "statistics are settled.",
        (),
        (),
        ("double", "half"),
    ),
    Choice(
        "initial_position",
        "Where the platform rests at t = 0",
        "simulation.initial_position",
        "At rest at the solved still-water equilibrium (default), or at the design position, from which it sinks to "
        "its equilibrium (one reading of the paper's start). Responses are measured from the equilibrium either way.",
        (("design", {"simulation.initial_position": "design"}),),
        _ABRUPT_PEAKS,
    ),
    Choice(
        "strip_count",
        "Integration intervals along the draft",
        "hydrodynamics.strip_count",
        "A numerical choice: the Morison loads are integrated along the wetted hull by Simpson's rule on 22 "
        "intervals; 80 shows the integration is converged.",
        (("80 intervals", {"hydrodynamics.strip_count": 80}),),
        _STEADY,
    ),
    Choice(
        "line_evaluation",
        "Mooring lines: tabulated or solved at every evaluation",
        "mooring.evaluation",
        "A numerical choice: by default each line's fairlead force and stiffness come from a lazily filled "
        "table of exact catenary solutions (bicubic patches accepted only where they put the fairlead within "
        "mooring.table_tolerance = 1e-6 m of an exact solution, solved where they do not); 'solve' solves every "
        "line at every evaluation. The two give the same response to the table's tolerance.",
        (("solved at every evaluation", {"mooring.evaluation": "solve"}),),
        (*_STEADY, *_ABRUPT_PEAKS),
    ),
    Choice(
        "time_step",
        "Time step",
        "simulation.time_step",
        "A numerical choice: 0.05 s is 250 steps per wave period; half of it shows the response is converged.",
        (("half the time step", {"__half_step__": True}),),
        ("surge_amplitude", "pitch_amplitude", *_ABRUPT_PEAKS),
    ),
)


def cylinder_inertia(case: Case, form: str) -> dict[str, float]:
    """Roll, pitch and yaw inertias (kg m^2) of a uniform cylinder of the case's weight, hull length
    and diameter: ``"solid"`` about the CG, ``"solid_mid_height"`` about the cylinder's centre (the
    parallel-axis term left out), ``"shell"`` thin-walled about the CG."""
    sections = case.native()["spar"]["sections"]
    if len(sections) != 1 or sections[0]["bottom_diameter"] != sections[0]["top_diameter"]:
        raise InputError("cylinder_inertia: the hull must be one cylindrical section")
    mass = float(case.get("spar.weight")) / float(case.get("site.gravity"))
    length, radius = float(sections[0]["length"]), float(sections[0]["bottom_diameter"]) / 2.0
    offset = length / 2.0 - float(case.get("spar.cg_above_keel"))
    if form == "shell":
        tilt, yaw = mass * (radius**2 / 2.0 + length**2 / 12.0), mass * radius**2
    else:
        tilt, yaw = mass * (radius**2 / 4.0 + length**2 / 12.0), mass * radius**2 / 2.0
    if form != "solid_mid_height":
        tilt += mass * offset**2
    return {"roll": tilt, "pitch": tilt, "yaw": yaw}


def _choice_overrides(choice_overrides: Mapping[str, Any], runs: Runs) -> dict[str, Any]:
    case = runs.case(TABLE3_CASES["A"])
    if choice_overrides.get("__half_step__"):
        return {"simulation.time_step": float(case.get("simulation.time_step")) / 2.0}
    if "__inertia__" in choice_overrides:
        return {"spar.inertia": cylinder_inertia(case, str(choice_overrides["__inertia__"]))}
    return dict(choice_overrides)


def _plan_choices(runs: Runs) -> None:
    name = TABLE3_CASES["A"]
    for choice in CHOICES:
        kinds = {METRICS[metric][1] for metric in choice.metrics}
        for overrides in [
            {},
            *(_choice_overrides(o, runs) for _, o in choice.alternatives),
        ]:
            if "steady" in kinds:
                runs.want(name, overrides)
            if "abrupt" in kinds:
                runs.want(name, {**overrides, **ABRUPT})


def choices(runs: Runs) -> list[dict[str, Any]]:
    """Each choice's value, reason and measured effect (rows: the shipped value, then each
    alternative; an alternative that fails is reported with its error)."""
    name = TABLE3_CASES["A"]
    base = runs.case(name)
    out = []
    for choice in CHOICES:
        entry: dict[str, Any] = {
            "id": choice.id,
            "title": choice.title,
            "key": choice.key,
            "reason": choice.reason,
        }
        value: Any
        try:
            value = "; ".join(f"{key.strip()} = {base.get(key.strip())}" for key in choice.key.split(","))
        except KeyError:
            value = "built in"
        entry["shipped"] = value
        columns = [METRICS[metric][0] for metric in choice.metrics]
        rows = []
        for label, overrides in (("shipped (paper-A)", {}), *choice.alternatives):
            overrides = _choice_overrides(overrides, runs)
            cells: dict[str, Any] = {"reading": label}
            try:
                case = base.with_overrides(overrides) if overrides else base
                for metric, column in zip(choice.metrics, columns, strict=True):
                    cells[column] = float(METRICS[metric][2](case, runs, {**overrides, _CASE_KEY: name}))
            except SpardynError as error:
                cells["error"] = str(error)
            rows.append(cells)
        if choice.windows:
            ramped = runs.get(name)
            t0, t1 = base.native()["simulation"]["output_window"]
            length = t1 - t0
            windows = {
                "shipped": (t0, t1),
                "double": (max(0.0, t1 - 2 * length), t1),
                "half": (t1 - length / 2, t1),
            }
            columns = [
                "surge amplitude (m)",
                "surge mean (m)",
                "heave mean (m)",
                "pitch amplitude (rad)",
            ]
            rows = []
            for label in ("shipped", *choice.windows):
                window = windows[label]
                surge, heave, pitch = (_window_stats(ramped, dof, window) for dof in RESPONSE_DOFS)
                rows.append(
                    {
                        "reading": f"t = {window[0]:g} to {window[1]:g} s",
                        columns[0]: surge["amplitude"],
                        columns[1]: surge["mean"],
                        columns[2]: heave["mean"],
                        columns[3]: pitch["amplitude"],
                    }
                )
        entry["columns"] = columns
        entry["rows"] = rows
        out.append(entry)
    out.append(_strain_entry(runs))
    return out


def _strain_entry(runs: Runs) -> dict[str, Any]:
    """The largest line strain any run of this reproduction reached, against the limit."""
    base = runs.case(TABLE3_CASES["A"])
    stiffness = float(base.native()["mooring"]["segments"][0]["axial_stiffness"])
    limit = float(base.get("mooring.maximum_strain"))
    largest, where = 0.0, ""
    for key, result in runs.results.items():
        if isinstance(result, SpardynError):
            continue
        tension = float(np.nanmax(result.dataset["fairlead_tension"].values))
        if tension / stiffness > largest:
            largest, where = tension / stiffness, json.loads(key)
    return {
        "id": "maximum_strain",
        "title": "Largest admissible line strain",
        "key": "mooring.maximum_strain",
        "reason": (
            "The paper stops its curves at a permissible tension it does not give. Past 2 % mean strain (beyond the "
            "breaking strain of steel wire and chain) a segment is reported overstretched instead of following the "
            "linear-elastic law beyond its range."
        ),
        "shipped": f"mooring.maximum_strain = {limit}",
        "columns": ["largest fairlead strain in any run", "limit"],
        "rows": [
            {
                "reading": f"{where[0]} {dict(where[1])}" if where else "no run",
                "largest fairlead strain in any run": largest,
                "limit": limit,
            }
        ],
    }


# ---------------------------------------------------------------------------------------------
# The whole reproduction.


def _plan(paper: Mapping[str, Any], runs: Runs) -> None:
    names = []
    for table in paper["tables"]:
        for variant in table["variants"]:
            if variant["case"] not in names:
                names.append(variant["case"])
    for name in [*TABLE3_CASES.values(), *names]:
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
    _plan_choices(runs)


def reproduce(
    out: str | Path | None = None,
    quick: bool = False,
    progress: bool = True,
    *,
    overrides: Sequence[str] = (),
    docs: str | Path | None = None,
) -> dict[str, Any]:
    """Run the paper's section 11 and compare; returns ``{"table3": rows, ..., "table8": rows,
    "fig7": rows, "demonstrations": {...}, "choices": [...], "settings": {...}}``.

    ``out``: a directory for ``report.md``, ``reproduction.csv``, ``validation.md`` and
    ``figures/``. ``quick``: coarse time step and short record (a smoke test). ``progress``: a
    tqdm bar on stderr when it is a terminal. ``overrides``: ``--set`` strings applied to every
    run. ``docs``: also write the validation notes to this path.
    """
    from spardyn.cli import progress_callback

    started = time.perf_counter()
    if out is not None and Path(out).exists() and not Path(out).is_dir():
        raise InputError(f"--out {out}: not a directory")
    paper = paper_results()
    runs = Runs(quick=quick, user_overrides=tuple(overrides))
    _plan(paper, runs)
    figures = _figure_count(paper) if out is not None else 0
    total = len(runs.planned) + figures
    with progress_callback("reproducing Agarwal & Jain (2003)") if progress else contextlib.nullcontext() as bar:

        def step(done: int) -> None:
            if bar is not None:
                bar(done / total)

        runs.execute(step)
        fig7_rows, curves, demonstrations = fig7(paper, runs)
        table3_rows, steady_demo = table3(paper, runs)
        demonstrations.update(steady_demo)
        startup, startup_facts = _startup_demo(paper, runs)
        estimate, estimate_facts = _estimate_demo(paper, runs)
        heave, heave_facts = _heave_demo(paper, runs)
        drag, drag_facts = _drag_demo(paper, runs)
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
        report["choices"] = choices(runs)
        report["settings"] = {
            "quick": quick,
            "overrides": list(overrides),
            "runs": len(runs.results),
            "unplanned_runs": runs.unplanned,
            "source": paper.get("source", ""),
        }
        report["settings"]["elapsed_s"] = time.perf_counter() - started
        if out is not None:
            _write(
                report,
                runs,
                curves,
                Path(out),
                lambda done: step(len(runs.planned) + done),
            )
        if docs is not None:
            Path(docs).write_text(validation_markdown(report), encoding="utf-8")
    return report


# ---------------------------------------------------------------------------------------------
# Output: terminal tables, Markdown, CSV, figures.


def _format(value: Any, unit: str = "") -> str:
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


def _percent(value: float | None) -> str:
    return "-" if value is None else f"{value:+.1f}"


TITLES = {
    "fig7": "Fig. 7: force-excursion of one mooring line",
    "table3": "Table 3: natural periods",
}


def _titles(paper: Mapping[str, Any]) -> dict[str, str]:
    return {**TITLES, **{table["id"]: table["title"] for table in paper["tables"]}}


def terminal_tables(report: Mapping[str, Any]) -> str:
    """The tables as plain text, each row's note numbered below its table."""
    lines = []
    titles = _titles(paper_results())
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
                f"{_format(row['paper'], row['unit']):>10} {_format(row['ours'], row['unit']):>10} "
                f"{_percent(row['difference_percent']):>7}  {marker}"
            )
        for number, note in enumerate(notes, start=1):
            lines.append(f"    [{number}] {note}")
    settings = report["settings"]
    lines += [
        "",
        f"{settings['runs']} runs in {settings['elapsed_s']:.1f} s"
        + (" (quick: not the reproduction)" if settings["quick"] else ""),
    ]
    return "\n".join(lines).lstrip("\n")


def _markdown_rows(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    lines = [
        "| variant | quantity | unit | paper | ours | difference % | note |",
        "|---|---|---|---:|---:|---:|---|",
    ]
    for row in rows:
        note = row["note"].replace("|", "\\|")
        lines.append(
            f"| {row['variant']} | {row['quantity']} | {row['unit']} | {_format(row['paper'], row['unit'])} | "
            f"{_format(row['ours'], row['unit'])} | {_percent(row['difference_percent'])} | {note} |"
        )
    return lines


def _markdown_records(records: Sequence[Mapping[str, Any]]) -> list[str]:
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


def _demonstration_markdown(key: str, demo: Mapping[str, Any]) -> list[str]:
    lines = [f"### {demo['title']} (`{key}`)", "", f"*{demo['question']}*", ""]
    for part in ("rows", "ramps", "damping", "heave_rows"):
        if demo.get(part):
            lines += [*_markdown_records(demo[part]), ""]
    if demo.get("force_budget"):
        lines += [*_markdown_records([demo["force_budget"]]), ""]
    if demo.get("wave_height_scaling"):
        scaling = demo["wave_height_scaling"]
        lines += [
            *_markdown_records(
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
    return f"{_format(row['paper'], row['unit'])} / {_format(row['ours'], row['unit'])}"


def _summary_markdown(report: Mapping[str, Any]) -> list[str]:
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


def report_markdown(report: Mapping[str, Any], figures: Mapping[str, Sequence[str]] | None = None) -> str:
    """The Markdown report: every table with its notes, the figures, the demonstrations."""
    figures = figures or {}
    titles = _titles(paper_results())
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
        *_summary_markdown(report),
        "",
    ]
    for key in ("fig7", *TABLES):
        lines += [f"## {titles.get(key, key)}", "", *_markdown_rows(report[key]), ""]
        for path in figures.get(key, ()):
            lines += [f"![{key}]({path})", ""]
    lines += ["## Demonstrations", ""]
    for key, demo in report["demonstrations"].items():
        lines += _demonstration_markdown(key, demo)
        for path in figures.get(key, ()):
            lines += [f"![{key}]({path})", ""]
    return "\n".join(lines)


def _choices_markdown(entries: Sequence[Mapping[str, Any]]) -> list[str]:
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
            lines += [*_markdown_records(entry["rows"]), ""]
    return lines


def _find(rows: Sequence[Mapping[str, Any]], quantity: str, variant_index: int = 0) -> Mapping[str, Any]:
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
            "<!-- Generated by `spardyn reproduce --out DIR` (a full run from a source checkout also rewrites this file, "
            "docs/validation.md). Do not edit by hand: change python/spardyn/reproduce.py and rerun. -->"
        ),
        "",
        "This page is written by `spardyn reproduce`"
        + (" in quick mode: its numbers are a smoke test, not the reproduction" if settings["quick"] else "")
        + f" ({settings['runs']} runs). Every number on it is computed by that command "
        "from the shipped cases (`python/spardyn/cases/`), except the paper's, which come from "
        "`python/spardyn/data/paper_results.toml`. The model is restated in `MODEL.md`; the case keys in "
        "`docs/case-format.md`. To regenerate it, run `spardyn reproduce --out results` with spardyn installed "
        "from this checkout (`pip install -e .`): a full run without `--set` rewrites this file.",
        "",
        "## The reproduction at a glance",
        "",
        *_summary_markdown(report),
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
        lines += _demonstration_markdown(key, demo)
    lines += ["## Remaining gaps", ""]
    for title, demo, text in _gaps(report):
        lines += [f"- **{title}** (demonstration `{demo}`): {text}"]
    lines.append("")
    return "\n".join(lines)


def write_csv(report: Mapping[str, Any], path: Path) -> None:
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(["table", *ROW_KEYS])
        for key in (*TABLES, "fig7"):
            for row in report[key]:
                values = jsonable([row[column] for column in ROW_KEYS])
                values[-1] = " ".join(values[-1])
                writer.writerow([key, *("" if value is None else value for value in values)])


# Samples per wave period kept in the whole-record figures (the peaks drawn within 1 %).
RECORD_SAMPLES_PER_PERIOD = 25


def _thinned(dataset: Any, period: float) -> Any:
    """Every n-th sample of a run's dataset, about ``RECORD_SAMPLES_PER_PERIOD`` per wave period: a
    whole-record figure of 72,000 samples renders slowly and shows no more."""
    time_values = dataset["time"].values
    step = float(time_values[1] - time_values[0]) if time_values.size > 1 else period
    stride = max(1, int(period / step / RECORD_SAMPLES_PER_PERIOD))
    return dataset.isel(time=slice(None, None, stride))


def _figure_count(paper: Mapping[str, Any]) -> int:
    return 2 + 2 * len(paper["tables"])


def _write(
    report: dict[str, Any],
    runs: Runs,
    curves: Mapping[str, Any],
    out: Path,
    progress: Callable[[int], None],
) -> None:
    from spardyn import plots

    paper = paper_results()
    (out / "figures").mkdir(parents=True, exist_ok=True)
    figures: dict[str, list[str]] = {}
    done = 0

    def saved(key: str, name: str, figure: Any) -> None:
        nonlocal done
        figure.savefig(out / "figures" / name, dpi=110)
        figures.setdefault(key, []).append(f"figures/{name}")
        done += 1
        progress(done)

    saved("fig7", "fig07_force_excursion.png", plots.force_excursion(curves))
    period = _wave_period(runs.case(TABLE3_CASES["A"]))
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
    (out / "report.md").write_text(report_markdown(report, figures), encoding="utf-8")
    write_csv(report, out / "reproduction.csv")
    (out / "validation.md").write_text(validation_markdown(report), encoding="utf-8")
    report["files"] = {
        "report": str(out / "report.md"),
        "csv": str(out / "reproduction.csv"),
        "validation": str(out / "validation.md"),
        "figures": [str(out / path) for paths in figures.values() for path in paths],
    }


def _checkout_docs() -> Path | None:
    """docs/validation.md of the source checkout this module lives in (an editable install), if any."""
    root = Path(__file__).resolve().parents[2]
    if (root / "docs" / "case-format.md").is_file() and (root / "python" / "spardyn" / "reproduce.py").is_file():
        return root / "docs" / "validation.md"
    return None


def main(args: argparse.Namespace) -> int:
    """The ``spardyn reproduce`` command."""
    if getattr(args, "case", "paper-A") not in (None, "paper-A"):
        raise InputError(
            "reproduce runs the paper's shipped cases; --case does not apply (use --set to change them all)"
        )
    overrides = tuple(getattr(args, "set", None) or ())
    docs = _checkout_docs() if args.out is not None and not args.quick and not overrides else None
    report = reproduce(args.out, quick=args.quick, progress=True, overrides=overrides, docs=docs)
    if args.json:
        print(json.dumps(jsonable(report), allow_nan=False))
    else:
        print(terminal_tables(report))
    for path in [*report.get("files", {}).values(), *([docs] if docs else [])]:
        for item in path if isinstance(path, list) else [path]:
            print(f"wrote {item}", file=sys.stderr)
    return 0
