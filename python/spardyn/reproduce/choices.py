"""Model choices where the paper is silent (docs/validation.md): each choice's shipped value,
why, and its effect on paper-A measured for each alternative reading.

The choices' prose and readings are data (``spardyn/data/choices.toml``); this module holds what
is computed: the metrics (:data:`METRICS`, a column heading, the kind of evaluation and its
function) and the evaluation of every reading.
"""

from __future__ import annotations

import json
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import resources
from typing import Any

import numpy as np

from spardyn import _native
from spardyn.cases import Case
from spardyn.errors import InputError, SpardynError
from spardyn.reproduce.independent import cylinder_inertia
from spardyn.reproduce.paper import RESPONSE_DOFS, TABLE3_CASES
from spardyn.reproduce.runs import ABRUPT, Runs, window_stats
from spardyn.simulation import periods

__all__ = ["CHOICES", "METRICS", "Choice", "case_name_of", "choices"]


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
    """The case a metric's run is of (paper-A unless the overrides name another)."""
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


def _load_choices() -> tuple[tuple[Choice, ...], dict[str, str]]:
    """The choices of ``spardyn/data/choices.toml``, each metric checked against :data:`METRICS`,
    and the strain limit's entry (its title, key and reason)."""
    text = resources.files("spardyn").joinpath("data", "choices.toml").read_text(encoding="utf-8")
    data = tomllib.loads(text)
    loaded = []
    for entry in data["choices"]:
        unknown = [metric for metric in entry["metrics"] if metric not in METRICS]
        if unknown:
            raise InputError(f"choices.toml: choice {entry['id']!r} has unknown metrics {unknown}")
        loaded.append(
            Choice(
                entry["id"],
                entry["title"],
                entry["key"],
                entry["reason"],
                tuple((item["reading"], dict(item["overrides"])) for item in entry.get("alternatives", ())),
                tuple(entry["metrics"]),
                tuple(entry.get("windows", ())),
            )
        )
    return tuple(loaded), dict(data["maximum_strain"])


CHOICES, _STRAIN = _load_choices()
"""The model choices where the paper is silent, in the order of docs/validation.md."""


def _choice_overrides(choice_overrides: Mapping[str, Any], runs: Runs) -> dict[str, Any]:
    """A reading's overrides, the computed ones (``__half_step__``, ``__inertia__``) evaluated."""
    case = runs.case(TABLE3_CASES["A"])
    if choice_overrides.get("__half_step__"):
        return {"simulation.time_step": float(case.get("simulation.time_step")) / 2.0}
    if "__inertia__" in choice_overrides:
        return {"spar.inertia": cylinder_inertia(case, str(choice_overrides["__inertia__"]))}
    return dict(choice_overrides)


def plan_choices(runs: Runs) -> None:
    """Declare the runs every choice's metrics need."""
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
                surge, heave, pitch = (window_stats(ramped, dof, window) for dof in RESPONSE_DOFS)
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
    largest, where = 0.0, []
    for key, result in runs.results.items():
        if isinstance(result, SpardynError):
            continue
        tension = float(np.nanmax(result.dataset["fairlead_tension"].values))
        if tension / stiffness > largest:
            largest, where = tension / stiffness, json.loads(key)
    return {
        "id": "maximum_strain",
        "title": _STRAIN["title"],
        "key": _STRAIN["key"],
        "reason": _STRAIN["reason"],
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
