"""Fatigue of every mooring line over a scatter diagram: each sea state of the ``[fatigue]``
table run once (:mod:`spardyn.design.sea_states`), each line's fairlead tension over the output
window (:mod:`spardyn.design.line_tensions`) counted and summed
(:meth:`~spardyn.design.fatigue.FatigueSpec.evaluate`); a study file names the case and the
table (:func:`load_fatigue_study`)."""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

import numpy as np
import xarray as xr

from spardyn.cases import Case, line_count, load_case
from spardyn.design.fatigue import SECONDS_PER_YEAR, FatigueSpec, fatigue_spec
from spardyn.design.line_tensions import window_tension
from spardyn.design.sea_states import run_members
from spardyn.errors import CaseError

__all__ = ["load_fatigue_study", "scatter_fatigue"]


def scatter_fatigue(base: Case | str, spec: FatigueSpec, threads: int | None = None) -> xr.Dataset:
    """Each line's fatigue over the design life of ``spec`` (dimensions ``sea_state`` and
    ``line``): ``damage`` (each sea state's record, Miner's sum), ``del`` (N), ``life_damage``
    and ``life_years`` per line; ``hs``, ``tp``, ``probability`` and the members' ``status`` and
    ``message`` per sea state. A failed sea state of probability 0 is left out; another is an
    :class:`~spardyn.errors.InputError` naming ``fatigue.scatter[k]``."""
    case = base if isinstance(base, Case) else load_case(base)
    runs = run_members(case, spec.members, threads)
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
        },
    )


_STUDY_KEYS = ("base", "fatigue")


def load_fatigue_study(path: str | os.PathLike[str]) -> tuple[Case, FatigueSpec]:
    """A fatigue study file (TOML): ``base``, a shipped case name or a case file relative to
    the study, and the ``[fatigue]`` table (:func:`~spardyn.design.fatigue.fatigue_spec`).
    Returns the base case and the checked table; a :class:`~spardyn.errors.CaseError` names
    the file and the key."""
    path = Path(path)
    source = str(path)
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CaseError(source, "", "no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise CaseError(source, "", f"cannot read: {error}") from None
    except tomllib.TOMLDecodeError as error:
        raise CaseError(source, "", f"not valid TOML: {error}") from None
    for key in table:
        if key not in _STUDY_KEYS:
            raise CaseError(source, key, f"unknown key; valid keys of a fatigue study: {', '.join(_STUDY_KEYS)}")
    for key in _STUDY_KEYS:
        if key not in table:
            raise CaseError(source, key, "required key missing")
    name = table["base"]
    if not isinstance(name, str) or not name.strip():
        raise CaseError(source, "base", f"must be a case name or path, got {name!r}")
    shipped = not (name.endswith(".toml") or "/" in name or os.sep in name)
    return load_case(name if shipped else path.parent / name), fatigue_spec(table["fatigue"], source)
