"""Fatigue of every mooring line over a scatter diagram: each sea state of the ``[fatigue]``
table run once (:mod:`spardyn.design.sea_states`), each line's fairlead tension over the output
window (:mod:`spardyn.design.line_tensions`) counted and summed
(:meth:`~spardyn.design.fatigue.FatigueSpec.evaluate`). A study file, which is also a sweep spec
(``spardyn sweep``), names the case and the table (:func:`load_fatigue_study`); the command
prints :func:`fatigue_table` or, with ``--json``, :func:`fatigue_summary`."""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
import xarray as xr

from spardyn.cases import Case, line_count, load_case
from spardyn.design.fatigue import SECONDS_PER_YEAR, FatigueSpec
from spardyn.design.line_tensions import window_tension
from spardyn.design.sea_states import run_members
from spardyn.errors import CaseError, InputError
from spardyn.simulation import check_instruction_set

__all__ = ["fatigue_summary", "fatigue_table", "load_fatigue_study", "scatter_fatigue"]


def scatter_fatigue(
    base: Case | str, spec: FatigueSpec, threads: int | None = None, instruction_set: str | None = None
) -> xr.Dataset:
    """Each line's fatigue over the design life of ``spec`` (dimensions ``sea_state`` and
    ``line``): ``damage`` (each sea state's record, Miner's sum), ``del`` (N), ``life_damage``
    and ``life_years`` per line; ``hs``, ``tp``, ``probability`` and the members' ``status`` and
    ``message`` per sea state. A failed sea state of probability 0 is left out; another is an
    :class:`~spardyn.errors.InputError` naming ``fatigue.scatter[k]`` and why it failed.
    ``instruction_set``: the hot loops' build of every sea state (``None``: the default), as
    :func:`spardyn.simulate`'s; the attribute ``instruction_set`` names it."""
    case = base if isinstance(base, Case) else load_case(base)
    runs = run_members(case, spec.members, threads, instruction_set)
    for index, (run, probability) in enumerate(zip(runs, spec.probabilities, strict=True)):
        if not run.ok and probability > 0.0:
            raise InputError(
                f"fatigue.scatter[{index}]: no damage (a failed member) for a sea state of probability "
                f"{probability:g}: {run.error}"
            )
    lines = line_count(case.data)
    records = [window_tension(run.result) if run.result else None for run in runs]
    durations = []
    for run in runs:
        start, end = (run.result.case if run.result else case).native()["simulation"]["output_window"]
        durations.append(end - start)
    per_line = [
        spec.evaluate([None if record is None else record[:, line] for record in records], np.array(durations))
        for line in range(lines)
    ]
    states = ("sea_state",)
    return xr.Dataset(
        {
            "damage": (("sea_state", "line"), np.array([r["damage"] for r in per_line]).T, {"units": "1"}),
            "del": (("sea_state", "line"), np.array([r["del"] for r in per_line]).T, {"units": "N"}),
            "life_damage": (("line",), np.array([r["life_damage"] for r in per_line]), {"units": "1"}),
            "life_years": (("line",), np.array([r["life_years"] for r in per_line]), {"units": "year"}),
            "hs": (states, [m["waves.significant_height"] for m in spec.members], {"units": "m"}),
            "tp": (states, [m["waves.peak_period"] for m in spec.members], {"units": "s"}),
            "probability": (states, spec.probabilities, {"units": "1"}),
            "duration": (states, durations, {"units": "s"}),
            "status": (states, np.array(["ok" if run.ok else "failed" for run in runs], dtype=object)),
            "message": (states, np.array([run.error for run in runs], dtype=object)),
        },
        coords={"sea_state": np.arange(len(runs)), "line": np.arange(lines)},
        attrs={
            "base_case": case.name,
            "curve": spec.curve.name or f"a_d={spec.curve.a_d:g}, m={spec.curve.m:g}",
            "area": spec.area,
            "design_life_years": spec.design_life / SECONDS_PER_YEAR,
            "m": spec.curve.m,
            "reference_cycles": spec.reference_cycles,
            "instruction_set": check_instruction_set(instruction_set),
        },
    )


def fatigue_summary(fatigue: xr.Dataset) -> dict[str, Any]:
    """:func:`scatter_fatigue`'s dataset as plain data (``spardyn sweep --json``'s
    ``fatigue``): the curve, ``area`` (m^2), ``design_life_years``, ``m`` and
    ``reference_cycles`` of the DEL; per line ``life_damage`` and ``life_years``; per sea state
    its ``hs`` (m), ``tp`` (s), ``probability``, ``duration`` (s), ``status``, ``message`` and,
    per line, ``damage`` and ``del`` (N). A NaN (a failed sea state) or an infinite life is
    ``null`` in JSON."""
    sea_states = [
        {
            **{key: fatigue[key].values[index].item() for key in ("hs", "tp", "probability", "duration")},
            "status": str(fatigue["status"].values[index]),
            "message": str(fatigue["message"].values[index]),
            "damage": fatigue["damage"].values[index].tolist(),
            "del": fatigue["del"].values[index].tolist(),
        }
        for index in range(fatigue.sizes["sea_state"])
    ]
    return {
        "base_case": fatigue.attrs["base_case"],
        **{key: fatigue.attrs[key] for key in ("curve", "area", "design_life_years", "m", "reference_cycles")},
        "life_damage": fatigue["life_damage"].values.tolist(),
        "life_years": fatigue["life_years"].values.tolist(),
        "sea_states": sea_states,
    }


def _cell(value: float, width: int) -> str:
    return f"{'-' if math.isnan(value) else f'{value:.4g}':>{width}}"


def fatigue_table(fatigue: xr.Dataset) -> str:
    """The text ``spardyn sweep`` prints for a ``[fatigue]`` spec: each sea state's damage per
    line (Miner's sum of its record), then each line's damage-equivalent loads, its damage over
    the design life and its fatigue life."""
    attrs = fatigue.attrs
    lines = range(fatigue.sizes["line"])
    columns = "".join(f"{f'line {line}':>12}" for line in lines)
    out = [
        (f"fatigue of {attrs['base_case']}'s lines over {fatigue.sizes['sea_state']} sea states "
        f"({attrs['curve']}, area {attrs['area']:g} m^2, design life {attrs['design_life_years']:g} years)"),
        "damage of each record (Miner's sum):",
        f"  {'sea state':<10}{'hs (m)':>8}{'tp (s)':>8}{'p':>8}  {'status':<8}" + columns,
    ]
    for index in range(fatigue.sizes["sea_state"]):
        hs, tp, p = (float(fatigue[key].values[index]) for key in ("hs", "tp", "probability"))
        damage = "".join(_cell(float(value), 12) for value in fatigue["damage"].values[index])
        out.append(f"  {index:<10}{hs:>8g}{tp:>8g}{p:>8g}  {fatigue['status'].values[index]!s:<8}" + damage)
    out.append(f"damage-equivalent load (N; m = {attrs['m']:g}, N_ref = {attrs['reference_cycles']:g}):")
    for index in range(fatigue.sizes["sea_state"]):
        out.append(f"  {index:<44}" + "".join(_cell(float(value), 12) for value in fatigue["del"].values[index]))
    out.append("over the design life:")
    for label, name in (("life damage", "life_damage"), ("life (years)", "life_years")):
        out.append(f"  {label:<44}" + "".join(_cell(float(value), 12) for value in fatigue[name].values))
    return "\n".join(out)


def load_fatigue_study(path: str | os.PathLike[str]) -> tuple[Case, FatigueSpec]:
    """A fatigue study file (TOML), a sweep spec with a ``[fatigue]`` table
    (:func:`spardyn.sweeps.load_sweep_spec`): ``base``, a shipped case name or a case file
    relative to the study, and the table (:func:`~spardyn.design.fatigue.fatigue_spec`).
    Returns the base case and the checked table; a :class:`~spardyn.errors.CaseError` names
    the file and the key."""
    from spardyn.sweeps.spec import load_sweep_spec

    spec = load_sweep_spec(path)
    if spec.fatigue is None:
        raise CaseError(str(path), "fatigue", "required key missing (a fatigue study is a [fatigue] table)")
    return spec.base, spec.fatigue
