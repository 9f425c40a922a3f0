"""The demonstrations behind Tables 4-8: sets of runs whose numbers explain where ours and the
paper's differ (each returns the demonstration and the facts the tables' notes quote).

- ``surge_startup``: the paper's surge maxima are the slow surge mode's start-up swing;
- ``startup_estimate``: every variant's swing against its free-mode estimate;
- ``heave_offset``: the readings of the paper's model tested against its heave maxima;
- ``drag``: drag as the slow mode's damping rather than its excitation.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from spardyn import _native
from spardyn.errors import InputError, SpardynError
from spardyn.reproduce.independent import waterplane_stiffness
from spardyn.reproduce.paper import (
    NO_TREND_PERCENT,
    TABLE3_CASES,
    TOLERANCE_PERCENT,
    percent_change,
    variant_cases,
    variant_surge,
)
from spardyn.reproduce.runs import ABRUPT, DESIGN_START, Runs, largest_excursion, response_series, wave_period
from spardyn.reproduce.verdicts import MODEST_PERCENT, SAME_PERCENT, agrees, same_sign
from spardyn.simulation import Result, periods

__all__ = [
    "DAMPING_RATIOS",
    "RAMPS",
    "drag_damps",
    "drag_demonstration",
    "estimate_demonstration",
    "heave_demonstration",
    "startup_demonstration",
]


# Ramp lengths (s) of the start-up study, besides the case's own.
RAMPS = (12.5, 50.0, 100.0, 200.0)
# Structural damping ratios of the start-up study, besides the cases' 5 % and 3 %.
DAMPING_RATIOS = (0.01, 0.10, 0.20)
# The tests of the start-up hypothesis: the abrupt-start maximum is more than STARTUP_RATIO times
# the steady amplitude, the free-mode estimate is within STARTUP_ESTIMATE_PERCENT % of it, and it
# comes within STARTUP_PHASE_MARGIN (of the surge period) of a quarter period, as the first swing
# of a free oscillation started by a velocity does.
STARTUP_RATIO = 10.0
STARTUP_ESTIMATE_PERCENT = 25.0
STARTUP_PHASE_MARGIN = 0.1


def startup_demonstration(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    """``surge_startup``: case A's abrupt start against the ramped one, other ramps and damping ratios."""
    name = TABLE3_CASES["A"]
    case = runs.case(name)
    period = wave_period(case)
    abrupt = runs.get(name, ABRUPT)
    ramped = runs.get(name)
    eigen = periods(case)["eigen"]
    window = case.native()["simulation"]["output_window"]
    duration = float(case.get("simulation.duration"))
    ramp = float(case.get("simulation.ramp_duration"))
    rows: list[dict[str, Any]] = []
    for label, result in (
        ("abrupt start", abrupt),
        (f"ramp {ramp:g} s (default)", ramped),
    ):
        value, when = largest_excursion(result, "surge")
        rows.append(
            {
                "start": label,
                "record_peak_m": value,
                "peak_time_s": when,
                "first_period_peak_m": largest_excursion(result, "surge", (0.0, period))[0],
                "half_surge_period_peak_m": largest_excursion(result, "surge", (0.0, eigen["surge"] / 2.0))[0],
                "window_peak_m": largest_excursion(result, "surge", window)[0],
                "steady_amplitude_m": result.summary["surge"]["amplitude"],
                "steady_mean_m": result.summary["surge"]["mean"],
            }
        )
    ramps: list[dict[str, Any]] = []
    for length in RAMPS:
        if length >= duration or length == ramp:
            continue
        result = runs.get(name, {"simulation.ramp_duration": length})
        value, when = largest_excursion(result, "surge")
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
    damping: list[dict[str, Any]] = []
    for ratio in sorted({*DAMPING_RATIOS, float(case.get("damping.ratio"))}):
        result = (
            runs.get(name, {**ABRUPT, "damping.ratio": ratio}) if ratio != float(case.get("damping.ratio")) else abrupt
        )
        value, when = largest_excursion(result, "surge")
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
    paper_surge = variant_surge(paper, name)
    tests = (
        f"more than {STARTUP_RATIO:g} times the steady amplitude, the free-mode estimate within "
        f"{STARTUP_ESTIMATE_PERCENT:g} % of it and its time within {STARTUP_PHASE_MARGIN:g} of a quarter surge period"
    )
    verified = (
        facts["ratio"] > STARTUP_RATIO
        and agrees(estimate, abs(peak), STARTUP_ESTIMATE_PERCENT)
        and abs(when / eigen["surge"] - 0.25) < STARTUP_PHASE_MARGIN
    )
    spread = abs(facts["high_damping_peak"] - facts["low_damping_peak"]) / abs(peak) * 100.0
    trim = (
        f"trims the first swing only modestly ({spread:.0f} % of it)"
        if spread < MODEST_PERCENT
        else f"changes the first swing markedly ({spread:.0f} % of it)"
    )
    short_sign = (
        "of the other sign: the size and the sign"
        if not same_sign(facts["short_ramp_peak"], peak)
        else "of the same sign: the size"
    )
    removed = abs(rows[1]["record_peak_m"]) < 2.0 * amplitude
    first = facts["first_period_peak"]
    first_text = (
        f"our abrupt-start surge reaches {first:+.2f} m, the paper's maximum within {TOLERANCE_PERCENT:g} %"
        if paper_surge is not None and agrees(abs(first), abs(paper_surge))
        else f"our abrupt-start surge only reaches {first:+.2f} m: the paper's maxima are not first-period values "
        "of our model"
    )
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
            f"Hypothesis {'verified' if verified else 'not verified'} (its tests: the abrupt-start maximum "
            f"{tests}). With the abrupt start the surge swings to {peak:+.2f} m at t = {when:.1f} s "
            f"(the paper: {paper_surge:+.3f} m), {facts['ratio']:.0f} times the true steady-state amplitude "
            f"({amplitude:.3f} m about a mean of {facts['mean']:+.3f} m, ramped start), and the swing peaks at "
            f"{when / eigen['surge']:.2f} of the surge period ({eigen['surge']:.1f} s with added mass), as a free "
            f"oscillation started by a velocity does. Its size is that of the free mode the start leaves: the "
            f"wave-frequency velocity the platform should have at t = 0, amplitude x 2 pi / T, over the surge mode's "
            f"frequency, gives {estimate:.2f} m. Structural damping {trim}: {100 * damping[0]['damping_ratio']:g} % "
            f"to {100 * damping[-1]['damping_ratio']:g} % damping gives {facts['low_damping_peak']:+.2f} to "
            f"{facts['high_damping_peak']:+.2f} m. A ramp "
            f"{'removes' if removed else 'does not remove'} it ({rows[1]['record_peak_m']:+.3f} m over the whole "
            f"record with the {ramp:g} s ramp, {'within' if removed else 'beyond'} twice the steady amplitude); a "
            f"{facts['short_ramp']:g} s ramp leaves {facts['short_ramp_peak']:+.2f} m, {short_sign} of such a "
            "'maximum' are set by how the wave is switched on, not by the sea state. Within "
            f"the first wave period ({period:g} s, the span of the paper's Figs. 8-18) {first_text}."
        ),
    }
    return demo, facts


def estimate_demonstration(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, dict[str, float]]]:
    """``startup_estimate``: each variant's abrupt-start maximum against steady amplitude x mode period / wave
    period."""
    rows: list[dict[str, Any]] = []
    facts: dict[str, dict[str, float]] = {}
    for name in variant_cases(paper):
        case = runs.case(name)
        eigen = periods(case)["eigen"]
        period = wave_period(case)
        abrupt, ramped = runs.get(name, ABRUPT), runs.get(name)
        row: dict[str, Any] = {"case": name}
        for dof in ("surge", "pitch"):
            amplitude = ramped.summary[dof]["amplitude"]
            row[f"{dof}_period_s"] = eigen[dof]
            row[f"{dof}_steady_amplitude"] = amplitude
            row[f"{dof}_estimate"] = amplitude * eigen[dof] / period
            row[f"{dof}_abrupt_peak"] = abrupt.summary[dof]["record_peak"]
            row[f"{dof}_peak_time_s"] = largest_excursion(abrupt, dof)[1]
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
            "finding": _estimate_finding(rows),
        },
        facts,
    )


def _estimate_finding(rows: list[dict[str, Any]]) -> str:
    """The estimate demonstration's finding: whether every maximum follows its free-mode estimate
    within STARTUP_ESTIMATE_PERCENT, and what follows from that."""
    gaps = {
        dof: 100.0 * max(abs(abs(row[f"{dof}_abrupt_peak"]) / row[f"{dof}_estimate"] - 1.0) for row in rows)
        for dof in ("surge", "pitch")
    }
    follows = all(gap < STARTUP_ESTIMATE_PERCENT for gap in gaps.values())
    numbers = f"{gaps['surge']:.0f} % (surge) and {gaps['pitch']:.0f} % (pitch)"
    if follows:
        return (
            f"The abrupt-start surge and pitch maxima follow the free-mode estimate within {numbers}, inside "
            f"{STARTUP_ESTIMATE_PERCENT:g} %: a variant changes its maximum mainly through the period of the mode the "
            "start excites (H0 through the mooring stiffness, Cm through the added mass), and through the damping of "
            "that mode's first swing (drag), not through the wave force it carries."
        )
    return (
        f"The abrupt-start surge and pitch maxima depart from the free-mode estimate by up to {numbers}, beyond "
        f"{STARTUP_ESTIMATE_PERCENT:g} % for at least one: the excited mode's period does not explain every "
        "variant's maximum."
    )


def heave_demonstration(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    """``heave_offset``: the readings of the paper's model tested against its heave maxima, and the force
    budget of its heave."""
    name = TABLE3_CASES["A"]
    case = runs.case(name)
    period = wave_period(case)
    uncoupled = next(
        v["case"] for t in paper["tables"] for v in t["variants"] if v["case"] != name and t["id"] == "table5"
    )
    rows: list[dict[str, Any]] = []

    def add(label: str, result: Result | SpardynError, from_design: bool = False) -> None:
        if isinstance(result, SpardynError):
            rows.append({"run": label, "error": str(result)})
            return
        shift = float(result.equilibrium[2]) if from_design else 0.0
        t, x = response_series(result, "heave")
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
    paper_surge = variant_surge(paper, name)
    if paper_surge is None:
        raise InputError(f"the paper's data give no variant of case {name}")
    paper_heave = next(v["heave"] for t in paper["tables"] for v in t["variants"] if v["case"] == name)
    paper_uncoupled = next(v["heave"] for t in paper["tables"] for v in t["variants"] if v["case"] == uncoupled)
    curve = _native.mooring_curve(case.native(), np.array([-abs(paper_surge), 0.0, abs(paper_surge)]))
    vertical = curve["vertical_force_N"]
    stiffness = waterplane_stiffness(case)
    # The core's heave stiffness, from its dry heave period (hydrostatics and the lines'
    # vertical tangent): K33 = m (2 pi / T3)^2, beside the waterplane written out independently.
    mass = float(case.get("spar.weight")) / float(case.get("site.gravity"))
    core_stiffness = mass * (2.0 * np.pi / periods(case)["diagonal"]["heave"]) ** 2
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
        "core_stiffness": core_stiffness,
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
            "core_heave_stiffness_N_per_m": core_stiffness,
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
        "finding": _heave_finding(facts, paper_heave, paper_uncoupled, stiffness, mean_ratio, rows),
    }
    return demo, facts


def _heave_finding(
    facts: Mapping[str, float],
    paper_heave: float,
    paper_uncoupled: float,
    stiffness: float,
    mean_ratio: float,
    rows: list[dict[str, Any]],
) -> str:
    """The heave demonstration's finding, its verdicts chosen from the numbers."""
    readings = [row for row in rows[1:] if "record_peak_m" in row]
    explaining = [row["run"] for row in readings if agrees(row["record_peak_m"], paper_heave)]
    verdict = (
        f"Explained by {'; '.join(explaining)} (within {TOLERANCE_PERCENT:g} % of the paper's {paper_heave:+.3f} m)."
        if explaining
        else f"Not explained: no tested reading comes within {TOLERANCE_PERCENT:g} % of the paper's {paper_heave:+.3f} m."
    )
    size = (
        "small (under a tenth of the paper's maximum)"
        if facts["steady_amplitude"] < abs(paper_heave) / 10.0
        else "not small (a tenth of the paper's maximum or more)"
    )
    uncoupled = (
        f"the same within {TOLERANCE_PERCENT:g} %"
        if agrees(facts["uncoupled_peak"], facts["abrupt_peak"])
        else f"{percent_change(facts['abrupt_peak'], facts['uncoupled_peak']):+.0f} % from it"
    )
    order = "second" if agrees(mean_ratio, 0.25) else "not second"
    ratio = abs(paper_uncoupled) / facts["steady_amplitude"]
    keel = (
        "so it is not our keel-pressure response either"
        if not agrees(ratio, 1.0)
        else f"as our keel-pressure response is (within {TOLERANCE_PERCENT:g} %)"
    )
    supplies = abs(facts["mooring_change_kN"]) * 1e3 >= facts["needed_MN"] * 1e6
    return (
        f"{verdict} Our heave is {size}: {facts['steady_amplitude']:.4f} m amplitude "
        f"about a mean of {facts['steady_mean']:+.4f} m in the steady state (that mean is {order} order in the wave: "
        f"half the wave height gives {mean_ratio:.3f} of it, a quarter being second order), {facts['abrupt_peak']:+.3f} m at most with the abrupt "
        f"start, and {uncoupled} with the uncoupled stiffness ({facts['uncoupled_peak']:+.3f} m). The paper's uncoupled "
        f"maximum ({paper_uncoupled:+.4f} m) is {ratio:.1f} times our steady heave amplitude, {keel}. Starting from "
        f"the design position, where weight and mooring pull exceed the buoyancy and the spar sinks "
        f"{-facts['sink']:.2f} m to its equilibrium, swings to {facts['design_peak']:+.2f} m from the design "
        f"position ({facts['design_first']:+.2f} m within the first wave period); the lateral added mass in heave "
        f"gives {facts['lateral_peak']:+.3f} m, the paper's spring mooring {facts['paper_model_peak']:+.3f} m. The "
        f"mooring {'could' if supplies else 'cannot'} supply it: {abs(paper_heave):.3f} m of sink needs "
        f"{facts['needed_MN']:.1f} MN more downward pull (waterplane stiffness {stiffness / 1e6:.2f} MN/m, written out "
        f"independently; the core's heave stiffness, from its dry heave period, is "
        f"{facts['core_stiffness'] / 1e6:.2f} MN/m with the lines' vertical tangent, "
        f"{'within' if agrees(facts['core_stiffness'], stiffness, SAME_PERCENT) else 'not within'} "
        f"{SAME_PERCENT:g} %), while at "
        f"the paper's surge maximum the lines' total vertical pull changes by {facts['mooring_change_kN']:+.0f} kN (a "
        f"heave of {facts['mooring_heave']:+.4f} m) and is {facts['total_pull_MN']:.2f} MN at rest."
    )


def drag_demonstration(paper: Mapping[str, Any], runs: Runs) -> tuple[dict[str, Any], dict[str, float]]:
    """``drag``: the Table 8 pair (Cd and Cd = 0), abrupt and ramped."""
    table = next(t for t in paper["tables"] if t["id"] == "table8")
    (base, without) = (v["case"] for v in table["variants"])
    rows: list[dict[str, Any]] = []
    for name in (base, without):
        case = runs.case(name)
        abrupt, ramped = runs.get(name, ABRUPT), runs.get(name)
        rows.append(
            {
                "case": name,
                "drag_coefficient": float(case.get("hydrodynamics.drag_coefficient")),
                "abrupt_surge_peak_m": abrupt.summary["surge"]["record_peak"],
                "peak_time_s": largest_excursion(abrupt, "surge")[1],
                "steady_surge_amplitude_m": ramped.summary["surge"]["amplitude"],
                "steady_surge_mean_m": ramped.summary["surge"]["mean"],
                "abrupt_window_surge_amplitude_m": abrupt.summary["surge"]["amplitude"],
            }
        )
    facts = {
        "steady_change": percent_change(rows[0]["steady_surge_amplitude_m"], rows[1]["steady_surge_amplitude_m"]),
        "abrupt_change": percent_change(rows[0]["abrupt_surge_peak_m"], rows[1]["abrupt_surge_peak_m"]),
        "window_change": percent_change(
            rows[0]["abrupt_window_surge_amplitude_m"],
            rows[1]["abrupt_window_surge_amplitude_m"],
        ),
    }
    demo = {
        "title": "Drag: excitation or damping?",
        "question": "Why does Cd = 0 raise our surge maximum when the paper's falls?",
        "rows": rows,
        "finding": _drag_finding(facts, float(table["percent"]["surge"])),
    }
    return demo, facts


def drag_damps(facts: Mapping[str, float]) -> bool:
    """Whether drag is the slow surge mode's main damping: without it the free surge left in the
    abrupt run's output window more than doubles (structural damping alone leaves it)."""
    return facts["window_change"] > 100.0


def _drag_finding(facts: Mapping[str, float], paper_change: float) -> str:
    """The drag demonstration's finding, its verdicts chosen from the numbers."""
    small = abs(facts["steady_change"]) < TOLERANCE_PERCENT
    if drag_damps(facts):
        role = "is the main damping of the slow surge mode (without it the free surge left in the window more than doubles)"
    elif facts["window_change"] > NO_TREND_PERCENT:
        role = "damps the slow surge mode, though not mainly (without it the free surge left in the window grows, but less than double)"
    else:
        role = "does not damp the slow surge mode (without it the free surge left in the window does not grow)"
    ours_loses = facts["abrupt_change"] < -NO_TREND_PERCENT
    contrast = (
        "A model in which drag only adds force would lose surge without it, "
        + ("as the paper reports" if paper_change < -NO_TREND_PERCENT else "which the paper does not report")
        + ("; ours does too." if ours_loses else "; ours loses damping.")
    )
    return (
        f"Removing drag changes the true steady-state surge amplitude by {facts['steady_change']:+.1f} % "
        + (
            f"(under {TOLERANCE_PERCENT:g} %: drag is a small part of the wave force on the hull) "
            if small
            else f"(at least {TOLERANCE_PERCENT:g} %: drag is a sizeable part of the wave force on the hull) "
        )
        + f"but the abrupt-start swing by {facts['abrupt_change']:+.1f} % and the amplitude left in the abrupt run's "
        f"output window by {facts['window_change']:+.0f} %: drag on the hull's own velocity (relative-velocity "
        f"Morison, eq. 30) {role}. {contrast}"
    )
