"""The distribution of a study parameter, from its spec table.

A parameter of a sensitivity study (:mod:`spardyn.design.sensitivity`) or of a random sweep
(:mod:`spardyn.sweeps.sampling`) is a case key with one of:

- ``{ range = [low, high] }`` or ``{ distribution = "uniform", range = [low, high] }``: uniform
  on ``[low, high]`` (finite, ``low < high`` and ``high - low`` finite);
- ``{ distribution = "normal", mean = m, std = s }``: normal of mean ``m`` and standard
  deviation ``s > 0``;
- ``{ distribution = "lognormal", mean = m, std = s }``: lognormal whose own mean is ``m > 0``
  and standard deviation ``s > 0`` (``ln X`` is normal with ``sigma^2 = ln(1 + (s/m)^2)`` and
  mean ``ln m - sigma^2 / 2``);
- ``{ distribution = "truncated_normal", mean = m, std = s, range = [low, high] }``: the normal
  of ``m`` and ``s`` cut to ``[low, high]`` (``low < high``, renormalised).

Each is a frozen :mod:`scipy.stats` distribution; a study samples the unit hypercube and maps
each coordinate ``u`` to ``ppf(u)`` (its quantile), so any of them fits any sampling scheme.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import scipy.stats

from spardyn.errors import CaseError

__all__ = ["BOUNDED", "DISTRIBUTIONS", "parameter_distribution"]

_KEYS = {
    "uniform": ("range",),
    "normal": ("mean", "std"),
    "lognormal": ("mean", "std"),
    "truncated_normal": ("mean", "std", "range"),
}
DISTRIBUTIONS = tuple(_KEYS)
BOUNDED = ("uniform", "truncated_normal")
"""The distributions with finite 0 and 1 quantiles (Morris levels need them)."""


def _number(value: Any, source: str, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CaseError(source, field, f"must be a finite number, got {value!r}")
    return float(value)


def _range(value: Any, source: str, field: str) -> tuple[float, float]:
    if not (isinstance(value, (list, tuple)) and len(value) == 2):
        raise CaseError(source, field, f"must be [low, high], two numbers, got {value!r}")
    low, high = (_number(item, source, f"{field}[{index}]") for index, item in enumerate(value))
    if not low < high:
        raise CaseError(source, field, f"must be [low, high] with low < high, got [{low!r}, {high!r}]")
    if not math.isfinite(high - low):  # low + (high - low) u would be infinite
        raise CaseError(
            source, field, f"high - low must be a finite number (at most about 1.8e308), got [{low!r}, {high!r}]"
        )
    return low, high


def parameter_distribution(table: Any, source: str, field: str) -> tuple[str, Any]:
    """``(kind, frozen scipy distribution)`` of the parameter table at ``field`` (e.g.
    ``parameters."waves.height"``) of ``source``; a :class:`CaseError` naming the key when the
    table is not one of the forms in the module documentation."""
    if not isinstance(table, Mapping):
        raise CaseError(source, field, f"must be a table such as {{ range = [low, high] }}, got {table!r}")
    kind = table.get("distribution", "uniform")
    if kind not in _KEYS:
        raise CaseError(source, f"{field}.distribution", f"must be one of {', '.join(DISTRIBUTIONS)}, got {kind!r}")
    allowed = ("distribution", *_KEYS[kind])
    for key in table:
        if key not in allowed:
            raise CaseError(
                source, f"{field}.{key}", f"unknown key for a {kind} parameter; its keys: {', '.join(allowed)}"
            )
    for key in _KEYS[kind]:
        if key not in table:
            raise CaseError(source, f"{field}.{key}", f"required key missing for a {kind} parameter")
    if kind == "uniform":
        low, high = _range(table["range"], source, f"{field}.range")
        return kind, scipy.stats.uniform(loc=low, scale=high - low)
    mean = _number(table["mean"], source, f"{field}.mean")
    std = _number(table["std"], source, f"{field}.std")
    if std <= 0.0:
        raise CaseError(source, f"{field}.std", f"must be > 0, got {std!r}")
    if kind == "normal":
        return kind, scipy.stats.norm(loc=mean, scale=std)
    if kind == "lognormal":
        if mean <= 0.0:
            raise CaseError(source, f"{field}.mean", f"must be > 0 for a lognormal parameter, got {mean!r}")
        sigma = math.sqrt(math.log1p((std / mean) ** 2))
        return kind, scipy.stats.lognorm(s=sigma, scale=mean * math.exp(-0.5 * sigma * sigma))
    low, high = _range(table["range"], source, f"{field}.range")
    return kind, scipy.stats.truncnorm((low - mean) / std, (high - mean) / std, loc=mean, scale=std)
