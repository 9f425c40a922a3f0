"""The members of a random sweep: a seeded sample of the unit hypercube, drawn by one of three
methods, mapped through each parameter's distribution.

``random={"count": n, "seed": s, "method": m, "parameters": {...}}`` (a spec's ``[random]``):

- ``method = "uniform"`` (the default): independent uniform draws,
  ``numpy.random.Generator(PCG64(seed)).random((count, D))``. Row ``i`` is member ``i``, so a
  larger ``count`` with the same seed extends the sample.
- ``method = "lhs"``: a Latin hypercube (``scipy.stats.qmc.LatinHypercube``, the same seeded
  generator): each coordinate's ``count`` equal slices ``[k/count, (k+1)/count)`` hold one
  member each. Another ``count`` is another design.
- ``method = "sobol"``: a scrambled Sobol sequence (``scipy.stats.qmc.Sobol(scramble=True)``,
  the same seeded generator; Owen scrambling with a digital shift). Its balance (each dyadic
  box of volume ``2^k / count`` holds ``2^k`` points) holds for ``count = 2^m`` only, so another
  count is refused. The sequence's points are multiples of ``2^-30``: each is moved to the
  middle of its cell (``+ 2^-31``), which keeps the balance and keeps every coordinate off 0,
  whose quantile is infinite for an unbounded distribution. A larger power of 2 with the same
  seed extends the sample.

Each coordinate ``u`` of a member is mapped to its parameter's quantile ``x = F^-1(u)``. A
parameter is ``[low, high]`` (uniform: ``x = low + (high - low) u``, finite, ``low < high``) or
a table of :mod:`spardyn.parameter_distributions` (``{ range = [low, high] }``,
``{ distribution = "normal", mean = m, std = s }``, ``"lognormal"``, ``"truncated_normal"``).
The sample is drawn once, in Python, before any member runs: the members do not depend on the
threads, the chunks or Dask. The dataset records ``sampling_method``, ``seed`` and
``sampling_distributions`` (each parameter's form, as JSON).
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.cases._fields import _kind
from spardyn.errors import CaseError
from spardyn.sweeps._values import (
    _check_member_count,
    _check_parameter,
    _finite,
    _is_integer,
    _is_real,
    _plain,
    _quoted,
    _SpecError,
)

if TYPE_CHECKING:
    from spardyn.cases import Case

METHODS = ("uniform", "lhs", "sobol")
_KEYS = ("count", "seed", "parameters", "method")
_REQUIRED = ("count", "seed", "parameters")
_SOBOL_BITS = 30  # scipy's default: the points are multiples of 2^-30
_SOBOL_DIMENSIONS = 21201  # the direction numbers scipy's Sobol engine has (Joe and Kuo)


@dataclasses.dataclass(frozen=True)
class _Sample:
    """The sampled members: ``values[i, j]`` is parameter ``paths[j]`` of member ``i``."""

    paths: list[str]
    values: np.ndarray  # (count, D), float64
    attrs: dict[str, Any]


def _pair_distribution(pair: Any, field_name: str) -> Any:
    """``[low, high]``: the uniform distribution on it (``ppf(u) = low + (high - low) u``)."""
    if not (isinstance(pair, list) and len(pair) == 2 and all(_is_real(value) for value in pair)):
        raise _SpecError(
            field_name,
            "must be [low, high], two numbers, or a distribution table such as "
            f'{{ distribution = "normal", mean = 1.0, std = 0.1 }}, got {_kind(pair)}',
        )
    low, high = (_finite(value) for value in pair)
    if low is None or high is None or not low < high:
        raise _SpecError(field_name, f"must be [low, high] with finite low < high, got {_kind(pair)}")
    if not math.isfinite(high - low):  # low + (high - low) u would be infinite
        raise _SpecError(field_name, f"high - low must be a finite number (at most about 1.8e308), got {_kind(pair)}")
    import scipy.stats  # here: the command line starts without scipy

    return scipy.stats.uniform(loc=low, scale=high - low)


def _distribution(raw: Any, field_name: str) -> Any:
    """The frozen :mod:`scipy.stats` distribution of one parameter's entry."""
    entry = _plain(raw)
    if not isinstance(entry, Mapping):
        return _pair_distribution(entry, field_name)
    from spardyn.parameter_distributions import parameter_distribution  # scipy.stats

    try:
        return parameter_distribution(entry, "", field_name)[1]
    except CaseError as error:
        raise _SpecError(error.field, error.reason) from None


def _sobol_count(count: int) -> None:
    if count & (count - 1):
        lower = 1 << (count.bit_length() - 1)
        raise _SpecError(
            "random.count",
            f'must be a power of 2 with method = "sobol" (the sequence is balanced for 2^m points), '
            f"got {count}: take {lower} or {2 * lower}",
        )


def unit_sample(method: str, count: int, dimensions: int, seed: int) -> np.ndarray:
    """``(count, dimensions)`` points of ``[0, 1)^dimensions`` by ``method`` (see the module
    documentation), from ``numpy.random.Generator(PCG64(seed))``."""
    generator = np.random.Generator(np.random.PCG64(seed))
    if method == "uniform":
        return generator.random((count, dimensions))
    from scipy.stats import qmc

    if method == "lhs":
        return qmc.LatinHypercube(dimensions, rng=generator).random(count)
    points = qmc.Sobol(dimensions, scramble=True, bits=_SOBOL_BITS, rng=generator).random(count)
    return points + 2.0 ** -(_SOBOL_BITS + 1)


def _random_sample(base: Case, random: Any) -> _Sample:
    """The checked ``random`` description's members (a :class:`_SpecError` naming the key)."""
    if not isinstance(random, Mapping):
        raise _SpecError("random", f"must be a table with count, seed and parameters, got {_kind(random)}")
    for key in random:
        if key not in _KEYS:
            raise _SpecError(f"random.{key}", f"unknown key; valid keys of [random]: {', '.join(_KEYS)}")
    for key in _REQUIRED:
        if key not in random:
            raise _SpecError(f"random.{key}", "required key missing")
    count, seed, parameters = random["count"], random["seed"], random["parameters"]
    method = random.get("method", "uniform")
    if not isinstance(method, str) or method not in METHODS:
        raise _SpecError("random.method", f"must be one of {', '.join(METHODS)}, got {_kind(method)}")
    if not _is_integer(count) or count < 1:
        raise _SpecError("random.count", f"must be an integer >= 1, got {_kind(count)}")
    _check_member_count("random.count", count)
    if method == "sobol":
        _sobol_count(int(count))
    if not _is_integer(seed) or seed < 0:
        raise _SpecError("random.seed", f"must be an integer >= 0, got {_kind(seed)}")
    if not isinstance(parameters, Mapping) or not parameters:
        raise _SpecError(
            "random.parameters",
            f"must be a non-empty table of parameter = [low, high] or a distribution table, got {_kind(parameters)}",
        )
    if method == "sobol" and len(parameters) > _SOBOL_DIMENSIONS:
        raise _SpecError(
            "random.parameters", f'at most {_SOBOL_DIMENSIONS} parameters with method = "sobol", got {len(parameters)}'
        )
    distributions = []
    for path, raw in parameters.items():
        field_name = _quoted("random.parameters", str(path))
        distributions.append(_distribution(raw, field_name))
        _check_parameter(base, str(path), field_name)
    unit = unit_sample(method, int(count), len(distributions), int(seed))
    values = np.column_stack([dist.ppf(unit[:, column]) for column, dist in enumerate(distributions)])
    # netCDF 3 attributes hold 32-bit integers: a larger seed is kept as its decimal text.
    seed_attribute: int | str = int(seed) if seed < 2**31 else str(seed)
    attrs = {
        "seed": seed_attribute,
        "sampling_method": method,
        "sampling_distributions": json.dumps({str(path): _plain(raw) for path, raw in parameters.items()}),
    }
    return _Sample([str(path) for path in parameters], values.astype(np.float64, copy=False), attrs)
