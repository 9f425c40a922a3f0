"""Fatigue of mooring lines: T-N curves, Miner's sum, damage-equivalent loads and the damage
over a design life from a scatter diagram.

**T-N curves** (DNV-OS-E301 Ch.2 Sec.2, fatigue limit state). The number of cycles to failure
at a stress range ``s`` is

    n_c(s) = a_D s^-m

with ``s`` the range (double amplitude) of the tension divided by the nominal cross-section
area, in MPa: ``s = Delta T / A`` (``Delta T`` in N, ``A`` in mm^2, or ``1e-6 Delta T / A``
with ``A`` in m^2). For chain, ``A`` is the area of the two bars of a link,
``2 pi d^2 / 4`` (:func:`chain_area`, ``d`` the nominal bar diameter); for wire rope the
nominal (metallic) area of the rope as its maker states it. The presets (:data:`TN_CURVES`):

=================  =========  =====
preset             a_D        m
=================  =========  =====
``stud_chain``     1.2e11     3.0
``studless_chain`` 6.0e10     3.0
``stranded_rope``  3.4e14     4.0   (six-strand wire rope)
``spiral_rope``    1.7e17     4.8
=================  =========  =====

**Miner's sum** of rainflow cycles (:mod:`spardyn.design.cycle_counting`):
``D = sum_i n_i / n_c(s_i)`` (``n_i``: the count of cycle ``i``, 1 or 0.5); failure at ``D = 1``.

**Damage-equivalent load** of cycles of ranges ``S_i`` and counts ``n_i``, for a slope ``m``
and a reference cycle count ``N_ref``: the constant range that does the same Miner damage in
``N_ref`` cycles on any curve of slope ``m``,

    DEL = (sum_i n_i S_i^m / N_ref)^(1/m)          (units of S, e.g. N)

**Design-life damage** from a scatter diagram of sea states ``k`` (``Hs``, ``Tp``,
probability of occurrence ``p_k``, summing to 1), each simulated for ``T_k`` seconds with
damage ``D_k``: ``D_life = T_life sum_k p_k D_k / T_k`` (the damage per second of each sea
state weighted by the share of time it occurs); the fatigue life is ``T_life / D_life``.
DNV-OS-E301 asks ``D_life`` times the design fatigue factor to stay below 1.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from spardyn.design._numbers import positive
from spardyn.design.cycle_counting import rainflow_cycles
from spardyn.errors import CaseError, InputError

__all__ = [
    "SCATTER_TOLERANCE",
    "SECONDS_PER_YEAR",
    "TN_CURVES",
    "FatigueSpec",
    "TNCurve",
    "chain_area",
    "damage_equivalent_load",
    "design_life_damage",
    "fatigue_spec",
    "miner_damage",
    "scatter_members",
    "tension_damage",
    "tn_curve",
]

SECONDS_PER_YEAR = 365.25 * 86400.0
"""A Julian year, s: design lives are given in years."""
SCATTER_TOLERANCE = 1e-6
"""How far a scatter diagram's probabilities may sum from 1."""


@dataclasses.dataclass(frozen=True)
class TNCurve:
    """``n_c(s) = a_d s^-m``, ``s`` the nominal stress range in MPa."""

    a_d: float
    m: float
    name: str = ""

    def cycles_to_failure(self, stress_range: Any) -> np.ndarray:
        """``n_c(s)`` for stress ranges ``s`` (MPa); infinite at ``s = 0``."""
        s = np.asarray(stress_range, dtype=float)
        with np.errstate(divide="ignore"):
            return self.a_d * s ** (-self.m)


TN_CURVES = {
    "stud_chain": TNCurve(1.2e11, 3.0, "stud_chain"),
    "studless_chain": TNCurve(6.0e10, 3.0, "studless_chain"),
    "stranded_rope": TNCurve(3.4e14, 4.0, "stranded_rope"),
    "spiral_rope": TNCurve(1.7e17, 4.8, "spiral_rope"),
}
"""DNV-OS-E301's T-N curves for chain and steel wire rope."""


def tn_curve(preset: str | None = None, a_d: float | None = None, m: float | None = None) -> TNCurve:
    """A preset of :data:`TN_CURVES` by name, or the curve of ``a_d`` and ``m`` given."""
    if preset is not None:
        if a_d is not None or m is not None:
            raise InputError("tn_curve: give a preset or a_d and m, not both")
        if preset not in TN_CURVES:
            raise InputError(f"tn_curve: unknown preset {preset!r}; presets: {', '.join(TN_CURVES)}")
        return TN_CURVES[preset]
    if a_d is None or m is None:
        raise InputError("tn_curve: give a preset name, or both a_d and m")
    return TNCurve(positive(a_d, "a_d"), positive(m, "m"))


def chain_area(diameter: float) -> float:
    """The nominal area of a chain link's two bars, ``2 pi d^2 / 4`` (m^2, ``d`` in m)."""
    d = positive(diameter, "diameter")
    return 2.0 * math.pi * d * d / 4.0


def _cycles(ranges: Any, counts: Any) -> tuple[np.ndarray, np.ndarray]:
    s, n = np.asarray(ranges, dtype=float).ravel(), np.asarray(counts, dtype=float).ravel()
    if s.shape != n.shape:
        raise InputError(f"counts: one per range, got {n.size} counts for {s.size} ranges")
    if not (np.isfinite(s).all() and (s >= 0.0).all()):
        raise InputError("ranges: must be finite and >= 0")
    if not (np.isfinite(n).all() and (n >= 0.0).all()):
        raise InputError("counts: must be finite and >= 0")
    return s, n


def miner_damage(tension_ranges: Any, counts: Any, area: float, curve: TNCurve) -> float:
    """Miner's sum of tension cycles (ranges in N, counts) on a line of nominal ``area`` (m^2)."""
    s, n = _cycles(tension_ranges, counts)
    stress = 1e-6 * s / positive(area, "area")  # MPa
    return float(np.sum(n / curve.cycles_to_failure(stress)))


def damage_equivalent_load(ranges: Any, counts: Any, m: float, reference_cycles: float) -> float:
    """``(sum n_i S_i^m / N_ref)^(1/m)``, in the units of the ranges."""
    s, n = _cycles(ranges, counts)
    m = positive(m, "m")
    reference = positive(reference_cycles, "reference_cycles")
    return float((np.sum(n * s**m) / reference) ** (1.0 / m))


def tension_damage(tension: Any, area: float, curve: TNCurve) -> float:
    """Miner's sum of a tension history (N): rainflow-counted, then :func:`miner_damage`."""
    ranges, _, counts = rainflow_cycles(tension)
    return miner_damage(ranges, counts, area, curve)


def _probabilities(probabilities: Any, field: str) -> np.ndarray:
    p = np.asarray(probabilities, dtype=float).ravel()
    if p.size == 0:
        raise InputError(f"{field}: a scatter diagram needs at least one sea state")
    bad = np.flatnonzero(~(np.isfinite(p) & (p >= 0.0) & (p <= 1.0)))
    if bad.size:
        raise InputError(f"{field}[{bad[0]}].probability: must be in [0, 1], got {p[bad[0]]!r}")
    if abs(p.sum() - 1.0) > SCATTER_TOLERANCE:
        raise InputError(f"{field}: the probabilities must sum to 1, they sum to {p.sum():.9g}")
    return p


def design_life_damage(
    damages: Any, durations: Any, probabilities: Any, design_life: float, field: str = "scatter"
) -> float:
    """``T_life sum_k p_k D_k / T_k``: the damage over ``design_life`` (s) of sea states of
    damage ``D_k`` over their simulated ``durations`` ``T_k`` (s) occurring with
    ``probabilities`` ``p_k`` (summing to 1 to within :data:`SCATTER_TOLERANCE`). A sea state of
    probability 0 may have a NaN damage (not run, or failed); another with NaN is an error."""
    p = _probabilities(probabilities, field)
    d = np.asarray(damages, dtype=float).ravel()
    if d.shape != p.shape:
        raise InputError(f"{field}: one damage per sea state, got {d.size} for {p.size}")
    t = np.asarray(durations, dtype=float).ravel()
    if t.size not in (1, p.size):
        raise InputError(f"{field}: one duration, or one per sea state, got {t.size} for {p.size}")
    t = np.broadcast_to(t, p.shape)
    if not (np.isfinite(t).all() and (t > 0.0).all()):
        raise InputError(f"{field}: durations must be finite and > 0 s")
    used = p > 0.0
    missing = np.flatnonzero(used & ~np.isfinite(d))
    if missing.size:
        raise InputError(
            f"{field}[{missing[0]}]: no damage (a failed member?) for a sea state of probability {p[missing[0]]:g}"
        )
    life = positive(design_life, "design_life")
    return float(life * np.sum(p[used] * d[used] / t[used]))


def scatter_members(
    rows: Sequence[Mapping[str, Any]], field: str = "scatter"
) -> tuple[list[dict[str, float]], np.ndarray]:
    """A scatter diagram's rows (``{"hs": m, "tp": s, "probability": p}``) as sweep members
    (``waves.significant_height``, ``waves.peak_period`` overrides) and their probabilities."""
    if isinstance(rows, (str, bytes, Mapping)) or not isinstance(rows, Sequence) or not rows:
        raise InputError(f"{field}: must be a non-empty array of {{hs, tp, probability}} tables")
    members, probabilities = [], []
    for index, row in enumerate(rows):
        if not isinstance(row, Mapping) or set(row) != {"hs", "tp", "probability"}:
            raise InputError(f"{field}[{index}]: must be a table of exactly hs, tp and probability, got {row!r}")
        members.append(
            {
                "waves.significant_height": positive(row["hs"], f"{field}[{index}].hs"),
                "waves.peak_period": positive(row["tp"], f"{field}[{index}].tp"),
            }
        )
        probabilities.append(row["probability"])
    return members, _probabilities(probabilities, field)


@dataclasses.dataclass(frozen=True)
class FatigueSpec:
    """The ``[fatigue]`` table of a sweep spec (:func:`fatigue_spec`): the T-N ``curve``, the
    nominal ``area`` (m^2), the ``design_life`` (s), the ``reference_cycles`` of the DEL (with
    the curve's ``m``), the scatter diagram's ``members`` (overrides) and ``probabilities``."""

    curve: TNCurve
    area: float
    design_life: float
    reference_cycles: float
    members: tuple[dict[str, float], ...]
    probabilities: np.ndarray

    def evaluate(self, tensions: Sequence[Any], duration: Any) -> dict[str, Any]:
        """One line's fatigue from its tension history (N) in each sea state (member order),
        each ``duration`` s long (one number, or one a sea state): ``damage`` (each record's Miner sum), ``del`` (N, each
        record's damage-equivalent range for the curve's ``m`` and ``reference_cycles``),
        ``life_damage`` (over the design life) and ``life_years`` (when ``D_life`` reaches 1).
        A sea state of probability 0 may have no record (``None`` or NaN: a failed member);
        another is an error naming ``fatigue.scatter[k]``."""
        if len(tensions) != len(self.members):
            raise InputError(f"fatigue: one tension record per sea state, got {len(tensions)} for {len(self.members)}")
        damage, equivalent = [], []
        for record in tensions:
            if record is None or not np.isfinite(np.asarray(record, dtype=float)).all():  # a failed member
                damage.append(math.nan)
                equivalent.append(math.nan)
                continue
            ranges, _, counts = rainflow_cycles(record)
            damage.append(miner_damage(ranges, counts, self.area, self.curve))
            equivalent.append(damage_equivalent_load(ranges, counts, self.curve.m, self.reference_cycles))
        life_damage = design_life_damage(damage, duration, self.probabilities, self.design_life, "fatigue.scatter")
        life = math.inf if life_damage == 0.0 else self.design_life / life_damage / SECONDS_PER_YEAR
        return {"damage": np.array(damage), "del": np.array(equivalent), "life_damage": life_damage, "life_years": life}


_FATIGUE_KEYS = ("curve", "a_d", "m", "area", "diameter", "design_life", "reference_cycles", "scatter")


def fatigue_spec(table: Any, source: str) -> FatigueSpec:
    """A sweep spec's ``[fatigue]`` table checked (docs/design.md): ``curve`` (a preset) or
    ``a_d`` and ``m``; ``area`` (m^2) or a chain's bar ``diameter`` (m); ``design_life``
    (years); ``reference_cycles`` (default 1e7); ``[[fatigue.scatter]]`` rows of ``hs``,
    ``tp``, ``probability``. A :class:`CaseError` naming ``source`` and ``fatigue.KEY``."""
    if not isinstance(table, Mapping):
        raise CaseError(source, "fatigue", f"must be a table, got {table!r}")
    for key in table:
        if key not in _FATIGUE_KEYS:
            raise CaseError(
                source, f"fatigue.{key}", f"unknown key; valid keys of [fatigue]: {', '.join(_FATIGUE_KEYS)}"
            )
    for required in ("design_life", "scatter"):
        if required not in table:
            raise CaseError(source, f"fatigue.{required}", "required key missing")
    if ("area" in table) == ("diameter" in table):
        raise CaseError(source, "fatigue.area", "give the nominal area (m^2) or a chain's diameter (m), one of the two")
    try:
        curve = tn_curve(table.get("curve"), table.get("a_d"), table.get("m"))
        area = positive(table["area"], "area") if "area" in table else chain_area(table["diameter"])
        life = positive(table["design_life"], "design_life") * SECONDS_PER_YEAR
        reference = positive(table.get("reference_cycles", 1e7), "reference_cycles")
        members, probabilities = scatter_members(table["scatter"], "scatter")
    except InputError as error:
        key, _, reason = str(error).partition(": ")
        key = "curve" if key == "tn_curve" else key
        raise CaseError(source, f"fatigue.{key}", reason) from None
    return FatigueSpec(curve, area, life, reference, tuple(members), probabilities)
