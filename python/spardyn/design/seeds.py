"""The design sea state over seeds: per-seed maxima, their Gumbel extremes and the ULS check of
each line (DNV-OS-E301 Ch.2 Sec.2).

:func:`seed_study` runs one case with each ``waves.seed`` (:mod:`spardyn.design.sea_states`)
and keeps, per seed, each DOF's ``max`` and ``min`` and each line's fairlead tension ``max``,
``min`` and ``mean`` over the output window (:mod:`spardyn.design.line_tensions`); the extremes
are :func:`~spardyn.design.extremes.reduce_over` those seeds. :func:`uls` checks every line and
segment against the case's ``minimum_breaking_load``: ``T_c`` the MPM of the fairlead tension
maxima, ``T_c,mean`` the mean tension averaged over the seeds.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import xarray as xr

from spardyn.cases import Case, line_count, load_case
from spardyn.design.extremes import MINIMUM_SEEDS, reduce_over
from spardyn.design.line_tensions import MEAN_TENSION, STATISTICS, tension_statistics
from spardyn.design.sea_states import run_members
from spardyn.design.utilisation import segment_uls
from spardyn.dofs import DOFS, UNITS
from spardyn.errors import InputError
from spardyn.simulation import check_instruction_set

__all__ = ["SEED", "SeedStudy", "seed_study", "uls"]

SEED = "waves.seed"


@dataclasses.dataclass(frozen=True)
class SeedStudy:
    """``case``: the base case; ``seeds``: the per-seed dataset (dimensions ``waves.seed`` and
    ``line``: ``<dof>_max``, ``<dof>_min``, ``tension_max``, ``tension_min``, ``fairlead_tension_mean``,
    ``status``, ``message``); ``extremes``: their Gumbel reduction over the seeds
    (:func:`~spardyn.design.extremes.reduce_over`), with ``fairlead_tension_mean_average``, each line's
    mean tension averaged over the seeds that ran."""

    case: Case
    seeds: xr.Dataset
    extremes: xr.Dataset


def seed_study(
    base: Case | str,
    seeds: Sequence[int],
    fractile: float = 0.9,
    method: str = "mle",
    threads: int | None = None,
    instruction_set: str | None = None,
) -> SeedStudy:
    """Run ``base`` (an irregular sea) once per seed and fit the extremes. Failed seeds keep
    NaN and their message and are left out of the fits; fewer than
    :data:`~spardyn.design.extremes.MINIMUM_SEEDS` seeds, or a regular sea, is an
    :class:`~spardyn.errors.InputError` naming ``seeds`` or ``waves.kind``. ``instruction_set``:
    the hot loops' build of every seed (``None``: the default), as :func:`spardyn.simulate`'s,
    named by the per-seed dataset's attribute ``instruction_set``."""
    case = base if isinstance(base, Case) else load_case(base)
    if case.data["waves"]["kind"] == "regular":
        raise InputError(f"waves.kind: case {case.name} has a regular wave, the same for every seed")
    seeds = list(seeds)
    if len(seeds) < MINIMUM_SEEDS or len(set(seeds)) != len(seeds):
        raise InputError(f"seeds: a Gumbel fit needs at least {MINIMUM_SEEDS} distinct seeds, got {seeds!r}")
    runs = run_members(case, [{SEED: seed} for seed in seeds], threads, instruction_set)
    lines = line_count(case.data)
    data: dict[str, Any] = {}
    for dof in DOFS:
        for stat in ("max", "min"):
            extremes = [run.result.summary[dof][stat] if run.result else math.nan for run in runs]
            data[f"{dof}_{stat}"] = ((SEED,), np.array(extremes), {"units": UNITS[dof]})
    missing = dict.fromkeys(STATISTICS, np.full(lines, math.nan))
    tensions = [tension_statistics(run.result) if run.result else missing for run in runs]
    for stat in STATISTICS:
        name = MEAN_TENSION if stat == "mean" else f"tension_{stat}"
        data[name] = ((SEED, "line"), np.array([per_run[stat] for per_run in tensions]), {"units": "N"})
    data["status"] = ((SEED,), np.array(["ok" if run.ok else "failed" for run in runs], dtype=object))
    data["message"] = ((SEED,), np.array([run.error for run in runs], dtype=object))
    per_seed = xr.Dataset(data, coords={SEED: np.array(seeds), "line": np.arange(lines)})
    per_seed.attrs["base_case"] = case.name
    per_seed.attrs["instruction_set"] = check_instruction_set(instruction_set)
    return SeedStudy(case, per_seed, reduce_over(per_seed, SEED, fractile=fractile, method=method))


def uls(
    study: SeedStudy,
    consequence_class: int | None = 1,
    gamma_mean: float | None = None,
    gamma_dyn: float | None = None,
) -> xr.Dataset:
    """The ULS check of every line and segment of ``study``
    (:func:`~spardyn.design.utilisation.segment_uls` of its extremes and case)."""
    return segment_uls(study.extremes, study.case, consequence_class, gamma_mean, gamma_dyn)
