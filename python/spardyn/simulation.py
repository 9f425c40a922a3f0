"""Running one case: the time-domain response, natural periods and their summaries.

The physics is in the Rust core (`spardyn._native`); this module converts a validated
:class:`~spardyn.cases.Case` into the core's plain dict, calls it, and labels the arrays it returns.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from spardyn import _native
from spardyn.cases import Case, load_case
from spardyn.dofs import DOFS
from spardyn.results import dataset_from_arrays

if TYPE_CHECKING:
    import xarray as xr


@dataclass(frozen=True)
class Result:
    """One simulated case.

    Attributes
    ----------
    case : the case that was run.
    summary : per DOF (m or rad, relative to the still-water equilibrium), over the output
        window the :data:`WINDOW_STATISTICS` (``mean``, ``std``, ``max``, ``min``,
        ``significant``, ``tz``, ``upcrossings``, ``mpm``) and ``amplitude`` (half the
        peak-to-peak), over the whole record ``record_max``, ``record_min``, ``record_peak``.
    dataset : the time histories (``displacement``, ``velocity``, ``wave_elevation``,
        ``fairlead_tension``, ``iterations``) as an xarray Dataset: every
        ``simulation.record_interval``-th step from t = 0 (its attributes ``record_interval``
        and ``recorded_time_step``, s); the summary is over every step.
    equilibrium : the still-water equilibrium pose from the design position (m, rad).
    statistics : ``tensions``: per line (keyed by its index, as the dataset's ``line``), the
        window statistics of the fairlead tension (N) with ``record_max`` and ``record_min``
        over the whole record, and under ``anchor`` those of the anchor tension;
        ``wave_elevation``: the elevation's window statistics (m) with ``hs`` (4 sigma) and
        ``tp`` (s, the peak of its Welch spectrum). ``tz`` and ``mpm`` are NaN for a response
        that never crosses its mean upwards in the window.
    """

    case: Case
    summary: dict[str, dict[str, float]]
    dataset: xr.Dataset
    equilibrium: np.ndarray
    statistics: dict[str, Any] = field(default_factory=dict)

    @property
    def mean_offset(self) -> np.ndarray:
        """The mean pose over the output window, from the design position (m, rad)."""
        return self.equilibrium + np.array([self.summary[d]["mean"] for d in DOFS])


def _as_case(case: Case | str, overrides: Sequence[str] | dict[str, Any]) -> Case:
    if isinstance(case, Case):
        return case.with_overrides(overrides) if overrides else case
    return load_case(case, overrides)


def check_instruction_set(instruction_set: str | None = None) -> str:
    """The hot loops' build ``instruction_set`` names (``None``: the default,
    :data:`spardyn.instruction_set`), checked by the core as a run checks it (an empty
    ensemble: nothing runs). Raises :class:`~spardyn.errors.InputError` naming
    ``instruction_set`` (or ``SPARDYN_ISA``, for the default) for a name of no build, or of one
    the processor lacks: what runs many members calls it first, so that a bad name is one error,
    not every member's."""
    from spardyn.errors import InputError

    if instruction_set is not None and not isinstance(instruction_set, str):
        kind = type(instruction_set).__name__
        raise InputError(f"instruction_set: must be a build's name (baseline, avx2, avx512) or None, got {kind}")
    return str(_native.ensemble([], instruction_set=instruction_set)["instruction_set"])


def simulate(
    case: Case | str = "paper-A",
    overrides: Sequence[str] | dict[str, Any] = (),
    *,
    progress: Callable[[float], None] | None = None,
    instruction_set: str | None = None,
) -> Result:
    """Runs a case in the time domain.

    Parameters
    ----------
    case : a :class:`Case`, a shipped case name or a TOML path.
    overrides : ``"dotted.path=value"`` strings or a ``{path: value}`` mapping applied first.
    progress : called now and then with the fraction done (0 to 1), from the calling thread.
    instruction_set : the build of the hot loops, ``"baseline"``, ``"avx2"`` or ``"avx512"``;
        ``None`` for the default, :data:`spardyn.instruction_set` (the environment variable
        ``SPARDYN_ISA`` read at import, else the best the processor has). A name of no build,
        or of one the processor lacks, raises :class:`~spardyn.errors.InputError`. The dataset's
        ``instruction_set`` attribute records the build that ran.

    Physically doubtful input (:attr:`Case.warnings`) is warned of first, with
    :class:`~spardyn.errors.CaseWarning`; the case runs all the same.
    """
    case = _as_case(case, overrides)
    doubtful = case.warnings
    for warning in doubtful:
        warnings.warn(warning, stacklevel=2)
    raw = case.core(_native.simulate, progress=progress, instruction_set=instruction_set)
    simulation = case.native()["simulation"]
    attrs = {
        "case": case.name,
        "case_source": str(case.source),
        "case_toml": case.to_toml(),
        "equilibrium": np.asarray(raw["equilibrium"], dtype=float),
        "mean_iterations": float(raw["mean_iterations"]),
        "instruction_set": str(raw["instruction_set"]),
        "warnings": "\n".join(str(warning) for warning in doubtful),
        # What the histories hold: every record_interval-th step from t = 0 (the summary: every step).
        "time_step": float(simulation["time_step"]),
        "record_interval": int(simulation["record_interval"]),
        "recorded_time_step": float(simulation["time_step"]) * int(simulation["record_interval"]),
    }
    dataset = dataset_from_arrays(
        raw["time"],
        raw["displacement"],
        raw["velocity"],
        raw["wave_elevation"],
        raw["fairlead_tension"],
        raw["iterations"],
        attrs,
    )
    summary = {dof: _numbers(raw["summary"][dof]) for dof in DOFS}
    return Result(case, summary, dataset, np.asarray(raw["equilibrium"], dtype=float), _response_statistics(raw))


WINDOW_STATISTICS = ("mean", "std", "max", "min", "significant", "tz", "upcrossings", "mpm")
"""The statistics of every response over the output window (docs/model.md, "Statistics")."""


def _numbers(statistics: dict[str, Any]) -> dict[str, Any]:
    """Floats, but the up-crossing count, an int."""
    return {key: int(value) if key == "upcrossings" else float(value) for key, value in statistics.items()}


def _response_statistics(raw: dict[str, Any]) -> dict[str, Any]:
    """:attr:`Result.statistics` from the core's ``statistics``, ``tension_max`` and ``tension_min``."""
    core = raw["statistics"]
    tensions = {}
    for line, (fairlead, anchor) in enumerate(zip(core["fairlead"], core["anchor"], strict=True)):
        tensions[str(line)] = {
            **_numbers(fairlead),
            "record_max": float(raw["tension_max"][line]),
            "record_min": float(raw["tension_min"][line]),
            "anchor": _numbers(anchor),
        }
    return {"tensions": tensions, "wave_elevation": _numbers(core["wave_elevation"])}


def periods(
    case: Case | str = "paper-A", about: Sequence[float] | npt.NDArray[np.float64] | None = None
) -> dict[str, dict[str, Any]]:
    """Natural periods (s) about the still-water equilibrium, or about the pose ``about``.

    ``diagonal`` is the paper's method (each DOF alone, dry mass and the diagonal of the tangent
    stiffness); ``diagonal_added_mass`` the same with the added mass on the diagonal; ``eigen``
    the generalized eigenproblem with the full mass (added mass included) and the full tangent
    stiffness, the physical answer. ``modes`` holds that eigenproblem's mode shapes, ``{mode:
    {dof: component}}`` (m, rad), each mode (named by the DOF it is the period of) scaled so
    that its own DOF's component is 1.
    """
    case = _as_case(case, ())
    pose = None if about is None else np.ascontiguousarray(about, dtype=float)
    raw = case.core(_native.periods, about=pose)
    shapes = raw.pop("modes")
    labelled: dict[str, Any] = {kind: _by_dof(values) for kind, values in raw.items()}
    labelled["modes"] = {mode: _by_dof(shape) for mode, shape in zip(DOFS, shapes, strict=True)}
    return labelled


def _by_dof(values: Sequence[float]) -> dict[str, float]:
    return dict(zip(DOFS, map(float, values), strict=True))


def steady_periods(case: Case | str = "paper-A", result: Result | None = None) -> dict[str, dict[str, float]]:
    """Natural periods about the mean offset of a finished run (Table 3, "steady state")."""
    case = _as_case(case, ())
    result = result if result is not None else simulate(case)
    return periods(case, about=result.mean_offset)
