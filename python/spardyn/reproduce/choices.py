"""Model choices where the paper is silent (docs/validation.md): each choice's shipped value,
why, and its effect on paper-A measured for each alternative reading.

The choices' prose and readings are data (``spardyn/data/choices.toml``); this module holds what
is computed: the metrics (:data:`METRICS`, a column heading, the kind of evaluation and its
function), the evaluation of every reading, and the figures the prose quotes (:func:`fill`
replaces its ``{case.key}`` and ``{figure}`` placeholders, so the text is true for the run,
``--set`` included).
"""

from __future__ import annotations

import json
import math
import re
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
from spardyn.reproduce.verdicts import SAME_PERCENT, agrees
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
    """A reading's overrides, the computed ones evaluated on paper-A (after ``--set``):
    ``{"times": f}`` (f times the case's value), ``{"fairlead_height": h}`` (the fairlead height
    above the CG that puts the fairleads h m above the seabed) and ``__inertia__`` (a cylinder's
    inertias, :func:`~spardyn.reproduce.independent.cylinder_inertia`)."""
    case = runs.case(TABLE3_CASES["A"])
    out: dict[str, Any] = {}
    for key, value in choice_overrides.items():
        if key == "__inertia__":
            out["spar.inertia"] = cylinder_inertia(case, str(value))
        elif isinstance(value, Mapping) and set(value) == {"times"}:
            out[key] = float(value["times"]) * float(case.get(key))
        elif isinstance(value, Mapping) and set(value) == {"fairlead_height"} and key == "mooring.fairlead_above_cg":
            out[key] = float(value["fairlead_height"]) - _fairlead_height(case) + float(case.get(key))
        elif isinstance(value, Mapping):
            raise InputError(f"choices.toml: override {key} = {dict(value)}: not a computed override")
        else:
            out[key] = value
    return out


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


# ---------------------------------------------------------------------------------------------
# The prose: placeholders filled from the run.

_PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_.]*)(?::([^{}]*))?\}")


def number_text(value: Any, spec: str = "") -> str:
    """``value`` formatted by ``spec``, exponents written short (``2.0e11``, ``1e-6``)."""
    if isinstance(value, str):
        return value
    text = format(value, spec)
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), text)


def fill(text: str, values: Mapping[str, Any], case: Case, where: str) -> str:
    """``text`` with each ``{name}`` or ``{name:spec}`` replaced: a dotted name by the case's value
    of that key, a plain one by ``values[name]`` (a figure of the run)."""

    def one(match: re.Match[str]) -> str:
        name, spec = match.group(1), match.group(2) or ""
        if "." in name:
            try:
                value = case.get(name)
            except KeyError:
                raise InputError(f"choices.toml: {where}: {{{name}}} is not a case key") from None
        elif name in values:
            value = values[name]
        else:
            raise InputError(f"choices.toml: {where}: {{{name}}} is not a figure the run computes") from None
        return number_text(value, spec)

    return _PLACEHOLDER.sub(one, text)


def _fairlead_height(case: Case) -> float:
    """The fairleads' height above the seabed (m) at the design position:
    ``water_depth - (draft - cg_above_keel - fairlead_above_cg)``."""
    return float(case.get("site.water_depth")) - (
        float(case.get("spar.draft"))
        - float(case.get("spar.cg_above_keel"))
        - float(case.get("mooring.fairlead_above_cg"))
    )


def _case_figures(case: Case, paper: Mapping[str, Any]) -> dict[str, Any]:
    """The figures of paper-A the choices' prose quotes (units in the names; see choices.toml)."""
    native = case.native()
    sections = native["spar"]["sections"]
    mass = float(case.get("spar.weight")) / float(case.get("site.gravity"))
    modes = periods(case)
    time_step = float(case.get("simulation.time_step"))
    # Newmark's average acceleration: the effective stiffness carries a0 M, a0 = 1 / (beta dt^2).
    a0 = 4.0 / time_step**2
    # The mooring's surge tangent from the t = 0 diagonal period: K11 = M (2 pi / T)^2 (dry mass).
    surge_stiffness = mass * (2.0 * math.pi / modes["diagonal"]["surge"]) ** 2
    draft, cg = float(case.get("spar.draft")), float(case.get("spar.cg_above_keel"))
    t0, t1 = native["simulation"]["output_window"]
    sink = modes["equilibrium"]["heave"]
    paper_pitch = float(paper["table3"]["t0"]["A"]["pitch"])
    pitch = modes["diagonal"]["pitch"]
    lateral = periods(case.with_overrides({"hydrodynamics.heave_added_mass": "lateral"}))
    lateral_heave = lateral["diagonal_added_mass"]["heave"]
    paper_heave = float(paper["table3"]["steady"]["A"]["heave"])
    return {
        "weight_kN": float(case.get("spar.weight")) / 1e3,
        "buoyancy_above_cg_m": draft / 2.0 - cg if len(sections) == 1 else float("nan"),
        "imbalance": "exceeds" if sink < 0.0 else ("falls short of" if sink > 0.0 else "balances"),
        "sink_m": -sink,
        "fairlead_height_m": _fairlead_height(case),
        "hull_radius_m": float(sections[-1]["top_diameter"]) / 2.0,
        "steps_per_period": float(case.get("waves.period")) / time_step,
        "tolerance_percent": 100.0 * float(case.get("simulation.tolerance")),
        "a0": a0,
        "a0_mass_N_per_m": a0 * mass,
        "surge_tangent_N_per_m": surge_stiffness,
        "orders": math.log10(a0 * mass / surge_stiffness),
        "ramp_surge_periods": float(case.get("simulation.ramp_duration")) / modes["eigen"]["surge"],
        "window_start_s": t0,
        "window_end_s": t1,
        "window_surge_periods": (t1 - t0) / modes["eigen"]["surge"],
        "paper_pitch_s": paper_pitch,
        "pitch_s": pitch,
        "pitch_inertia_percent": 100.0 * abs((paper_pitch / pitch) ** 2 - 1.0),
        "pitch_inertia_direction": "more" if paper_pitch > pitch else "less",
        "pitch_stiffness_direction": "less" if paper_pitch > pitch else "more",
        "paper_steady_heave_s": paper_heave,
        "lateral_heave_s": lateral_heave,
        "lateral_matches": "within" if agrees(lateral_heave, paper_heave, SAME_PERCENT) else "not within",
        "same_percent": SAME_PERCENT,
        "strain_limit_percent": 100.0 * float(case.get("mooring.maximum_strain")),
    }


def _reading_figures(rows: list[dict[str, Any]], metrics: tuple[str, ...]) -> dict[str, Any]:
    """The figures of a choice's readings: ``shipped_<metric>``, ``<metric>_<k>``, ``change_<k>``
    (the largest relative change of any metric but the iteration count against the shipped
    reading), ``effect_<k>`` and ``converged_<k>`` (that change in words, against
    :data:`~spardyn.reproduce.verdicts.SAME_PERCENT`) and ``outcome_<k>`` (whether reading k ran)."""
    values: dict[str, Any] = {}
    columns = [METRICS[metric][0] for metric in metrics]
    shipped = rows[0]
    for metric, column in zip(metrics, columns, strict=True):
        values[f"shipped_{metric}"] = shipped.get(column, float("nan"))
    for k, row in enumerate(rows[1:], start=1):
        values[f"reading_{k}"] = f"'{row['reading']}'"
        values[f"outcome_{k}"] = f"fails ({row['error']})" if "error" in row else "runs"
        changes = []
        for metric, column in zip(metrics, columns, strict=True):
            values[f"{metric}_{k}"] = row.get(column, float("nan"))
            if metric != "iterations" and column in row and column in shipped and shipped[column] != 0.0:
                changes.append(abs(row[column] / shipped[column] - 1.0))
        change = max(changes) if changes else float("nan")
        values[f"change_{k}"] = change
        small = change < SAME_PERCENT / 100.0
        values[f"effect_{k}"] = (
            f"changes no measure by {SAME_PERCENT:g} % or more (at most {100.0 * change:.2g} %)"
            if small
            else f"changes a measure by {100.0 * change:.2g} %"
        )
        values[f"converged_{k}"] = "converged" if small else f"not converged to {SAME_PERCENT:g} %"
        values[f"repeats_{k}"] = (
            f"repeats them (to {change:.0e}, within 1e-9)" if change < 1e-9 else f"does not repeat them ({change:.1e})"
        )
    return values


def choices(runs: Runs, paper: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Each choice's value, reason and measured effect (rows: the shipped value, then each
    alternative; an alternative that fails is reported with its error). The reason's and the
    readings' placeholders are filled from the run (:func:`fill`)."""
    name = TABLE3_CASES["A"]
    base = runs.case(name)
    figures = _case_figures(base, paper)
    out = []
    for choice in CHOICES:
        entry: dict[str, Any] = {
            "id": choice.id,
            "title": choice.title,
            "key": choice.key,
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
            case = base.with_overrides(overrides) if overrides else base
            cells: dict[str, Any] = {"reading": fill(label, figures, case, f"{choice.id}: reading {label!r}")}
            try:
                for metric, column in zip(choice.metrics, columns, strict=True):
                    cells[column] = float(METRICS[metric][2](case, runs, {**overrides, _CASE_KEY: name}))
            except SpardynError as error:
                cells["error"] = str(error)
            rows.append(cells)
        values = {**figures, **_reading_figures(rows, choice.metrics)}
        if choice.windows:
            columns, rows = _window_rows(runs, base, choice.windows)
            values.update(_window_figures(rows, columns))
        entry["reason"] = fill(choice.reason, values, base, f"{choice.id}: reason")
        entry["columns"] = columns
        entry["rows"] = rows
        out.append(entry)
    out.append(_strain_entry(runs, figures))
    return out


_WINDOW_COLUMNS = ["surge amplitude (m)", "surge mean (m)", "heave mean (m)", "pitch amplitude (rad)"]


def _window_rows(runs: Runs, base: Case, labels: tuple[str, ...]) -> tuple[list[str], list[dict[str, Any]]]:
    """The ramped run's statistics over the shipped output window and over ``labels`` ("double":
    twice as long, "half": half as long, each ending at the window's end)."""
    ramped = runs.get(TABLE3_CASES["A"])
    t0, t1 = base.native()["simulation"]["output_window"]
    length = t1 - t0
    windows = {
        "shipped": (t0, t1),
        "double": (max(0.0, t1 - 2 * length), t1),
        "half": (t1 - length / 2, t1),
    }
    rows = []
    for label in ("shipped", *labels):
        window = windows[label]
        surge, heave, pitch = (window_stats(ramped, dof, window) for dof in RESPONSE_DOFS)
        rows.append(
            {
                "reading": f"t = {window[0]:g} to {window[1]:g} s",
                _WINDOW_COLUMNS[0]: surge["amplitude"],
                _WINDOW_COLUMNS[1]: surge["mean"],
                _WINDOW_COLUMNS[2]: heave["mean"],
                _WINDOW_COLUMNS[3]: pitch["amplitude"],
            }
        )
    return list(_WINDOW_COLUMNS), rows


def _window_figures(rows: list[dict[str, Any]], columns: list[str]) -> dict[str, Any]:
    """``windows_settled``: for each other window, the largest relative change of a statistic
    against the shipped window, in words against SAME_PERCENT."""
    parts = []
    for row in rows[1:]:
        change = max(abs(row[column] / rows[0][column] - 1.0) for column in columns)
        within = "within" if change < SAME_PERCENT / 100.0 else "not within"
        parts.append(f"over {row['reading']} by at most {100.0 * change:.2g} % ({within} {SAME_PERCENT:g} %)")
    return {"windows_settled": "; ".join(parts)}


def _strain_entry(runs: Runs, figures: Mapping[str, Any]) -> dict[str, Any]:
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
        "reason": fill(_STRAIN["reason"], figures, base, "maximum_strain: reason"),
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
