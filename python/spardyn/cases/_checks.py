"""Checks across the fields of a validated case table."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from spardyn.cases._fields import _FieldError, _KeyPath


def _fairlead_depth(data: Mapping[str, Any]) -> float:
    """Depth of the fairleads below the still water level, m (positive down)."""
    spar = data["spar"]
    return spar["draft"] - spar["cg_above_keel"] - data["mooring"]["fairlead_above_cg"]


def _cross_check(data: Mapping[str, Any]) -> None:
    for check in (_check_spar, _check_mooring, _check_waves, _check_damping, _check_simulation):
        check(data)


def _check_spar(data: Mapping[str, Any]) -> None:
    spar = data["spar"]
    for index, section in enumerate(spar["sections"]):
        here: _KeyPath = ("spar", "sections", index)
        given = {key for key in ("diameter", "bottom_diameter", "top_diameter") if key in section}
        if "diameter" in given and len(given) > 1:
            raise _FieldError(
                (*here, "diameter"), "give either diameter or both bottom_diameter and top_diameter, not both forms"
            )
        if not given:
            raise _FieldError((*here, "diameter"), "required key missing (or give bottom_diameter and top_diameter)")
        if "diameter" not in given and len(given) == 1:
            (missing,) = {"bottom_diameter", "top_diameter"} - given
            raise _FieldError((*here, missing), f"required key missing (it goes with {given.pop()})")

    strips, sections = data["hydrodynamics"]["strip_count"], len(spar["sections"])
    if strips < sections:
        raise _FieldError(
            ("hydrodynamics", "strip_count"),
            f"must be at least the number of hull sections ({sections}: one interval each), got {strips}",
            involves=[("spar", "sections")],
        )
    total = sum(section["length"] for section in spar["sections"])
    if not spar["draft"] < total:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than the spar's length {total:.6g} m (the sum of the section lengths), "
            f"got {spar['draft']!r}",
            involves=[("spar", "sections")],
        )
    depth = data["site"]["water_depth"]
    if not spar["draft"] < depth:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than site.water_depth = {depth!r} m (keel above the seabed), got {spar['draft']!r}",
            involves=[("site", "water_depth")],
        )
    if not spar["cg_above_keel"] < total:
        raise _FieldError(
            ("spar", "cg_above_keel"),
            f"must be less than the spar's length {total:.6g} m, got {spar['cg_above_keel']!r}",
            involves=[("spar", "sections")],
        )


def _check_mooring(data: Mapping[str, Any]) -> None:
    spar, mooring, depth = data["spar"], data["mooring"], data["site"]["water_depth"]
    if len(mooring["segments"]) < 2:
        raise _FieldError(
            ("mooring", "segments"),
            f"needs at least 2 segments, got {len(mooring['segments'])} (the initial configuration "
            "touches down in a segment after the first)",
        )
    seen: dict[str, int] = {}
    for index, segment in enumerate(mooring["segments"]):
        here = ("mooring", "segments", index)
        name = segment["name"]
        if name in seen:
            raise _FieldError((*here, "name"), f'duplicate name "{name}": mooring.segments[{seen[name]}] has it too')
        seen[name] = index
        if index > 0 and "length" not in segment:
            raise _FieldError(
                (*here, "length"),
                "required key missing (only the first segment's length is left out: "
                "it is derived from the initial configuration)",
            )
        if index == 0 and "length" in segment:
            raise _FieldError(
                (*here, "length"),
                f"is derived from the initial configuration (mooring.initial_horizontal_force and "
                f"mooring.fairlead_angle, paper section 6), not given: leave it out, got {segment['length']!r}",
            )
        if "effective_area" not in segment and "axial_stiffness" not in segment:
            raise _FieldError((*here, "effective_area"), "required key missing (or give axial_stiffness)")

    fairlead = _fairlead_depth(data)
    if not 0.0 < fairlead < depth:
        where = "above the water" if fairlead <= 0.0 else "below the seabed"
        raise _FieldError(
            ("mooring", "fairlead_above_cg"),
            f"puts the fairleads {where}: their depth, spar.draft - spar.cg_above_keel - mooring.fairlead_above_cg "
            f"= {spar['draft']!r} - {spar['cg_above_keel']!r} - {mooring['fairlead_above_cg']!r} = {fairlead:.6g} m, "
            f"must be between 0 and site.water_depth = {depth!r} m",
            involves=[("spar", "draft"), ("spar", "cg_above_keel"), ("site", "water_depth")],
        )


def _check_waves(data: Mapping[str, Any]) -> None:
    waves = data["waves"]
    if waves["kind"] == "regular":
        return
    if waves["kind"] == "table":
        frequencies, densities = waves["frequencies"], waves["densities"]
        if len(densities) != len(frequencies):
            raise _FieldError(
                ("waves", "densities"),
                f"must have as many entries as waves.frequencies ({len(frequencies)}), got {len(densities)}",
                involves=[("waves", "frequencies")],
            )
        for index in range(1, len(frequencies)):
            if not frequencies[index] > frequencies[index - 1]:
                raise _FieldError(
                    ("waves", "frequencies", index),
                    f"frequencies must be strictly increasing, got {frequencies[index]!r} after "
                    f"{frequencies[index - 1]!r}",
                )
        if not any(density > 0.0 for density in densities):
            raise _FieldError(("waves", "densities"), "the spectrum has no energy (all densities are zero)")
    if "frequency_min" in waves and "frequency_max" in waves and not waves["frequency_min"] < waves["frequency_max"]:
        raise _FieldError(
            ("waves", "frequency_max"),
            f"must be above waves.frequency_min = {waves['frequency_min']!r} Hz, got {waves['frequency_max']!r}",
            involves=[("waves", "frequency_min")],
        )
    if "spreading_exponent" in waves and waves["direction_count"] < 2:
        raise _FieldError(
            ("waves", "direction_count"),
            f"must be at least 2 with waves.spreading_exponent, got {waves['direction_count']}",
            involves=[("waves", "spreading_exponent")],
        )


def _check_damping(data: Mapping[str, Any]) -> None:
    damping = data["damping"]
    if "rayleigh_periods" in damping:
        first, second = damping["rayleigh_periods"]
        if not first < second:
            raise _FieldError(
                ("damping", "rayleigh_periods"), f"must be [T1, T2] with T1 < T2, got [{first!r}, {second!r}]"
            )


# The ramp when a case gives none: about two surge periods of a deep-water spar, and never more
# than a third of the run, so that the default output window (the last third) starts after it.
DEFAULT_RAMP_SECONDS = 400.0


def default_ramp_duration(duration: float) -> float:
    """``simulation.ramp_duration``'s default (s): 400 s, or a third of ``duration`` if shorter."""
    return min(DEFAULT_RAMP_SECONDS, duration / 3.0)


def window_slack(end: float) -> float:
    """The rounding a window's length may carry (s): the core takes a sample as inside the window
    within ``1e-9 max(|t1|, 1)`` of its ends, so ``[59.95, 60]`` spans a step of 0.05 s."""
    return 1e-9 * max(abs(end), 1.0)


def _check_simulation(data: Mapping[str, Any]) -> None:
    simulation = data["simulation"]
    step, duration = simulation["time_step"], simulation["duration"]
    if not step < duration:
        raise _FieldError(
            ("simulation", "time_step"),
            f"must be less than simulation.duration = {duration!r} s, got {step!r}",
            involves=[("simulation", "duration")],
        )
    ramp = simulation.get("ramp_duration", default_ramp_duration(duration))
    if not ramp <= duration:
        raise _FieldError(
            ("simulation", "ramp_duration"),
            f"must be at most simulation.duration = {duration!r} s, got {ramp!r}",
            involves=[("simulation", "duration")],
        )
    if "output_window" in simulation:
        start, end = simulation["output_window"]
        if not start < end:
            raise _FieldError(
                ("simulation", "output_window"), f"must be [t0, t1] with t0 < t1, got [{start!r}, {end!r}]"
            )
        if not end <= duration:
            raise _FieldError(
                ("simulation", "output_window"),
                f"must end by simulation.duration = {duration!r} s, got [{start!r}, {end!r}]",
                involves=[("simulation", "duration")],
            )
        if end - start < step - window_slack(end):
            raise _FieldError(
                ("simulation", "output_window"),
                f"must span at least one time step (simulation.time_step = {step!r} s), got [{start!r}, {end!r}]",
                involves=[("simulation", "time_step")],
            )

