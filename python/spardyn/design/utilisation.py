"""Line tension utilisation: the ULS check of DNV-OS-E301 (Ch.2 Sec.2).

The design tension of a line is its characteristic mean and dynamic tensions with partial
factors, checked against the characteristic strength of the line (all in N):

    T_d = gamma_mean T_c,mean + gamma_dyn T_c,dyn
    S_c = 0.95 S_mbs                          (S_mbs: the minimum breaking strength)
    utilisation u = T_d / S_c                 (the check passes when u <= 1)

``T_c,mean`` is the mean tension in the design sea state (pretension and mean environmental
loads), ``T_c,dyn = T_c - T_c,mean`` the dynamic part of the characteristic extreme ``T_c``
(the most probable maximum of a Gumbel fit over seeds, :mod:`spardyn.design.extremes`). The
partial factors of DNV-OS-E301 for a dynamic analysis:

- consequence class 1 (a line's failure is unlikely to lead to unacceptable consequences):
  gamma_mean = 1.1, gamma_dyn = 1.5;
- consequence class 2 (a failure may well lead to them): gamma_mean = 1.4, gamma_dyn = 2.1.

A line of several segments is checked segment by segment against each segment's
``minimum_breaking_load`` with the fairlead tension, which bounds every segment's tension in a
quasi-static catenary (the tension falls by the submerged weight of the line below it); the
governing segment is the one of largest utilisation.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import xarray as xr

from spardyn.design._numbers import positive
from spardyn.errors import CaseError, InputError

if TYPE_CHECKING:
    from spardyn.cases import Case

__all__ = [
    "CONSEQUENCE_CLASSES",
    "PartialFactors",
    "UlsCheck",
    "line_utilisation",
    "partial_factors",
    "segment_uls",
    "uls_check",
]

STRENGTH_FACTOR = 0.95
"""S_c = 0.95 S_mbs (DNV-OS-E301)."""


@dataclasses.dataclass(frozen=True)
class PartialFactors:
    """The partial factors on the mean and the dynamic tension."""

    gamma_mean: float
    gamma_dyn: float


CONSEQUENCE_CLASSES = {1: PartialFactors(1.1, 1.5), 2: PartialFactors(1.4, 2.1)}
"""DNV-OS-E301's ULS factors for a dynamic analysis, by consequence class."""


@dataclasses.dataclass(frozen=True)
class UlsCheck:
    """The ULS check's numbers (arrays broadcast from the inputs): ``design_tension`` T_d (N),
    ``characteristic_strength`` S_c (N) and ``utilisation`` T_d / S_c."""

    design_tension: Any
    characteristic_strength: Any
    utilisation: Any

    @property
    def passes(self) -> Any:
        """``utilisation <= 1`` (False where it is NaN)."""
        return np.asarray(self.utilisation) <= 1.0


def partial_factors(
    consequence_class: int | None = 1, gamma_mean: float | None = None, gamma_dyn: float | None = None
) -> PartialFactors:
    """The factors of ``consequence_class`` (1 or 2), with ``gamma_mean``/``gamma_dyn`` given
    instead where not ``None`` (``consequence_class=None`` needs both)."""
    if consequence_class is None:
        if gamma_mean is None or gamma_dyn is None:
            raise InputError("consequence_class: without a class, give both gamma_mean and gamma_dyn")
        default = PartialFactors(gamma_mean, gamma_dyn)
    elif consequence_class in CONSEQUENCE_CLASSES and not isinstance(consequence_class, bool):
        default = CONSEQUENCE_CLASSES[consequence_class]
    else:
        raise InputError(f"consequence_class: must be 1 or 2 (DNV-OS-E301), got {consequence_class!r}")
    return PartialFactors(
        positive(default.gamma_mean if gamma_mean is None else gamma_mean, "gamma_mean"),
        positive(default.gamma_dyn if gamma_dyn is None else gamma_dyn, "gamma_dyn"),
    )


def uls_check(
    mean_tension: Any,
    extreme_tension: Any,
    minimum_breaking_load: Any,
    consequence_class: int | None = 1,
    gamma_mean: float | None = None,
    gamma_dyn: float | None = None,
) -> UlsCheck:
    """The ULS check of a line (or of arrays of them, broadcast; xarray DataArrays keep their
    labels): ``mean_tension`` T_c,mean and ``extreme_tension`` T_c (N), the
    ``minimum_breaking_load`` S_mbs (N). NaN (a failed member) gives NaN.

    Raises :class:`~spardyn.errors.InputError` for a breaking load not finite and > 0, or an
    extreme below the mean (the dynamic tension would be negative).
    """
    factors = partial_factors(consequence_class, gamma_mean, gamma_dyn)
    strength = np.asarray(minimum_breaking_load, dtype=float)
    if not (np.isfinite(strength).all() and (strength > 0.0).all()):
        raise InputError(f"minimum_breaking_load: must be finite and > 0 N, got {minimum_breaking_load!r}")
    mean, extreme = np.asarray(mean_tension, dtype=float), np.asarray(extreme_tension, dtype=float)
    below = np.broadcast_to(extreme < mean, np.broadcast_shapes(mean.shape, extreme.shape))
    if below.any():
        index = np.unravel_index(int(np.argmax(below)), below.shape)
        raise InputError(
            f"extreme_tension: below the mean tension at {tuple(map(int, index))}: "
            f"{np.broadcast_to(extreme, below.shape)[index]:.6g} N < {np.broadcast_to(mean, below.shape)[index]:.6g} N"
        )
    design = factors.gamma_mean * mean_tension + factors.gamma_dyn * (extreme_tension - mean_tension)
    characteristic = STRENGTH_FACTOR * minimum_breaking_load
    return UlsCheck(design, characteristic, design / characteristic)


def line_utilisation(
    mean_tension: float,
    extreme_tension: float,
    minimum_breaking_loads: Sequence[float],
    consequence_class: int | None = 1,
    gamma_mean: float | None = None,
    gamma_dyn: float | None = None,
) -> tuple[np.ndarray, int]:
    """Each segment's utilisation under the fairlead tension (see the module documentation)
    and the index of the governing segment (the largest)."""
    loads = np.asarray(minimum_breaking_loads, dtype=float)
    if loads.ndim != 1 or loads.size == 0:
        raise InputError(f"minimum_breaking_loads: must be one load per segment (N), got {minimum_breaking_loads!r}")
    check = uls_check(mean_tension, extreme_tension, loads, consequence_class, gamma_mean, gamma_dyn)
    utilisation = np.asarray(check.utilisation, dtype=float)
    return utilisation, int(np.argmax(utilisation))


def segment_uls(
    extremes: xr.Dataset,
    case: Case,
    consequence_class: int | None = 1,
    gamma_mean: float | None = None,
    gamma_dyn: float | None = None,
) -> xr.Dataset:
    """The ULS check of every line and segment from a reduction over seeds
    (:func:`~spardyn.design.extremes.reduce_over`): ``T_c`` its ``tension_max_mpm``,
    ``T_c,mean`` its ``fairlead_tension_mean_average``, each segment's ``minimum_breaking_load`` from
    ``case``. Returns ``design_tension`` and ``characteristic_strength`` (N), ``utilisation``
    and ``passes`` over the extremes' dimensions and ``segment``, and the
    ``governing_segment`` (the largest utilisation). A segment without a breaking load is not
    checked (NaN, ``passes`` false); a case with none is a :class:`CaseError` naming
    ``mooring.segments[0].minimum_breaking_load``. A case of ``[[mooring.lines]]`` is checked
    with the segments of its first line, and every line must have the same segments (names and
    breaking loads): a heterogeneous system is a :class:`CaseError` naming the first line that
    differs."""
    factors = partial_factors(consequence_class, gamma_mean, gamma_dyn)
    segments, field = _checked_segments(case)
    loads = np.array([segment.get("minimum_breaking_load", math.nan) for segment in segments], dtype=float)
    if np.isnan(loads).all():
        raise CaseError(
            str(case.source),
            f"{field}[0].minimum_breaking_load",
            "no segment has a minimum breaking load (N): the ULS check needs one",
        )
    for name in ("tension_max_mpm", "fairlead_tension_mean_average"):
        if name not in extremes:
            raise InputError(f"extremes: no {name} (the ULS check needs the lines' maxima and mean tensions)")
    mbs = xr.DataArray(loads, dims="segment", coords={"segment": [segment["name"] for segment in segments]})
    given = mbs.notnull()
    check = uls_check(
        extremes["fairlead_tension_mean_average"],
        extremes["tension_max_mpm"],
        mbs.fillna(1.0),  # a placeholder where none is given, masked below
        None,
        factors.gamma_mean,
        factors.gamma_dyn,
    )
    utilisation = check.utilisation.where(given)

    def plain(array: xr.DataArray, units: str, long_name: str) -> xr.DataArray:
        array = array.copy()
        array.attrs = {"units": units, "long_name": long_name}
        return array

    out = xr.Dataset(
        {
            "design_tension": plain(
                check.design_tension.broadcast_like(utilisation), "N", "T_d = gamma_mean T_mean + gamma_dyn T_dyn"
            ),
            "characteristic_strength": plain(check.characteristic_strength.where(given), "N", "S_c = 0.95 MBS"),
            "utilisation": plain(utilisation, "1", "T_d / S_c"),
            "passes": plain(utilisation <= 1.0, "1", "checked (a breaking load given) and T_d <= S_c"),
            "governing_segment": plain(utilisation.fillna(-1.0).idxmax("segment"), "", "the largest utilisation"),
        }
    )
    out.attrs.update(gamma_mean=factors.gamma_mean, gamma_dyn=factors.gamma_dyn)
    return out


def _checked_segments(case: Case) -> tuple[list[dict[str, Any]], str]:
    """The segments every line shares and the field naming them: ``mooring.segments``, or for
    ``[[mooring.lines]]`` the first line's (a line without ``segments`` takes ``[mooring]``'s)."""
    mooring = case.data["mooring"]
    if "lines" not in mooring:
        return list(mooring["segments"]), "mooring.segments"

    def key(segments: Sequence[dict[str, Any]]) -> list[tuple[Any, Any]]:
        return [(segment["name"], segment.get("minimum_breaking_load")) for segment in segments]

    lines = [line.get("segments", mooring.get("segments", [])) for line in mooring["lines"]]
    field = "mooring.lines[0].segments" if "segments" in mooring["lines"][0] else "mooring.segments"
    for index, segments in enumerate(lines[1:], start=1):
        if key(segments) != key(lines[0]):
            raise CaseError(
                str(case.source),
                f"mooring.lines[{index}].segments",
                "the ULS check takes one set of segments for every line; this line's names or "
                "minimum breaking loads differ from line 0's",
            )
    return list(lines[0]), field
