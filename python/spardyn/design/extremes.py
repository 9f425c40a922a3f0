"""Short-term extremes across seeds: a Gumbel fit of per-seed maxima.

A response's maximum over one realisation of a sea state (one ``waves.seed``) is a random
variable; over many seeds it is close to a Gumbel (type I largest) distribution, with CDF

    F(x) = exp(-exp(-(x - mu) / beta))          (mu: location, beta > 0: scale, units of x)

as DNV-OS-E301 (Ch.2 Sec.2, characteristic line tension) and DNV-RP-C205 (3.5.11) use for the
short-term extreme of a design sea state. From the fit:

- the most probable maximum (MPM) is the mode of the distribution, ``mu``;
- the ``p`` fractile (90 % by default) is ``F^-1(p) = mu - beta ln(-ln p)``.

Minima (``*_min``) are fitted as the maxima of the negated values and negated back, so the
"MPM" of a minimum is its most probable (lowest) value.

Two estimators (``method``):

- ``"mle"`` (the default): maximum likelihood, :func:`scipy.stats.gumbel_r.fit`. It is the
  asymptotically efficient estimator: for Gumbel data its location and scale have the smallest
  variance of any consistent estimator as the seed count grows, so its fractile is the tighter
  one for a given number of simulations.
- ``"moments"``: the method of moments, ``beta = sqrt(6) s / pi`` and ``mu = m - gamma_E beta``
  (``m``, ``s``: the sample mean and standard deviation with ``n - 1``, ``gamma_E`` = 0.5772...
  Euler's constant), closed form and robust to one outlying seed.

A fit needs at least :data:`MINIMUM_SEEDS` finite maxima.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Collection, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import scipy.stats
import xarray as xr

from spardyn.design.line_tensions import MEAN_TENSION
from spardyn.design.utilisation import partial_factors, segment_uls
from spardyn.errors import CaseError, InputError

if TYPE_CHECKING:
    from spardyn.cases import Case

__all__ = [
    "METHODS",
    "MINIMUM_SEEDS",
    "GumbelFit",
    "ReduceSpec",
    "extremes_summary",
    "extremes_table",
    "fit_gumbel",
    "gumbel_extremes",
    "reduce_over",
    "reduce_spec",
]

MINIMUM_SEEDS = 3
"""The fewest maxima a two-parameter fit is made from (two would fit any pair exactly)."""

METHODS = ("mle", "moments")
_EULER_GAMMA = 0.5772156649015329


@dataclasses.dataclass(frozen=True)
class GumbelFit:
    """A Gumbel distribution of maxima: ``location`` (mu) and ``scale`` (beta), in the
    units of the maxima; ``count``: how many maxima it was fitted to."""

    location: float
    scale: float
    count: int

    @property
    def most_probable_maximum(self) -> float:
        """The mode, ``mu``."""
        return self.location

    def fractile(self, p: float) -> float:
        """The value not exceeded with probability ``p``: ``mu - beta ln(-ln p)``."""
        _check_probability(p, "fractile")
        return self.location - self.scale * math.log(-math.log(p))


def _check_probability(p: Any, name: str) -> float:
    if isinstance(p, bool) or not isinstance(p, (int, float, np.floating)) or not 0.0 < float(p) < 1.0:
        raise InputError(f"{name}: must be a probability strictly between 0 and 1, got {p!r}")
    return float(p)


def _check_method(method: str) -> str:
    if method not in METHODS:
        raise InputError(f"method: must be one of {', '.join(METHODS)}, got {method!r}")
    return method


def fit_gumbel(maxima: Sequence[float] | np.ndarray, method: str = "mle") -> GumbelFit:
    """Fit a Gumbel distribution to per-seed maxima (NaNs, e.g. failed members, left out).

    Raises :class:`~spardyn.errors.InputError` for fewer than :data:`MINIMUM_SEEDS` finite
    values, an infinite value or an unknown ``method``.
    """
    _check_method(method)
    values = np.asarray(maxima, dtype=float).ravel()
    if np.isinf(values).any():
        raise InputError(f"maxima: must be finite (NaN for a missing seed), got {values[np.isinf(values)][0]!r}")
    values = values[~np.isnan(values)]
    if values.size < MINIMUM_SEEDS:
        raise InputError(f"maxima: a Gumbel fit needs at least {MINIMUM_SEEDS} seeds, got {values.size} finite values")
    if np.ptp(values) == 0.0:  # every seed the same maximum: a point mass
        return GumbelFit(float(values[0]), 0.0, int(values.size))
    if method == "moments":
        scale = math.sqrt(6.0) * float(np.std(values, ddof=1)) / math.pi
        return GumbelFit(float(np.mean(values)) - _EULER_GAMMA * scale, scale, int(values.size))
    location, scale = scipy.stats.gumbel_r.fit(values)
    return GumbelFit(float(location), float(scale), int(values.size))


def _row_extremes(values: np.ndarray, fractile: float, method: str, sign: float) -> tuple[float, ...]:
    finite = values[np.isfinite(values)]
    if finite.size < MINIMUM_SEEDS:
        return (math.nan, math.nan, math.nan, math.nan, float(finite.size))
    fit = fit_gumbel(sign * finite, method)
    return (
        sign * fit.most_probable_maximum,
        sign * fit.fractile(fractile),
        sign * fit.location,
        fit.scale,
        float(fit.count),
    )


_OUTPUTS = ("mpm", "fractile", "gumbel_location", "gumbel_scale", "seeds")


def gumbel_extremes(
    values: np.ndarray, axis: int = -1, fractile: float = 0.9, method: str = "mle", kind: str = "max"
) -> dict[str, np.ndarray]:
    """Gumbel fits along ``axis`` of ``values`` (the seeds), for every other index.

    ``kind``: ``"max"`` fits maxima, ``"min"`` minima (as maxima of ``-values``). Returns arrays
    of the other axes' shape: ``mpm``, ``fractile`` (the ``fractile`` quantile of the extreme:
    for minima, the value undershot with probability ``1 - fractile``), ``gumbel_location``
    (signed like the values), ``gumbel_scale`` and ``seeds`` (the finite values each fit used).
    Where fewer than :data:`MINIMUM_SEEDS` are finite the numbers are NaN.
    """
    fractile = _check_probability(fractile, "fractile")
    _check_method(method)
    if kind not in ("max", "min"):
        raise InputError(f'kind: must be "max" or "min", got {kind!r}')
    array = np.moveaxis(np.asarray(values, dtype=float), axis, -1)
    if np.isinf(array).any():
        raise InputError("values: must be finite (NaN for a missing seed)")
    rows = array.reshape(-1, array.shape[-1])
    sign = 1.0 if kind == "max" else -1.0
    out = np.array([_row_extremes(row, fractile, method, sign) for row in rows]).reshape(-1, len(_OUTPUTS))
    return {name: out[:, column].reshape(array.shape[:-1]) for column, name in enumerate(_OUTPUTS)}


def _extreme_kind(name: str) -> str | None:
    if name.endswith("max"):
        return "max"
    if name.endswith("min"):
        return "min"
    return None


def reduce_over(
    dataset: xr.Dataset,
    dim: str = "waves.seed",
    variables: Sequence[str] | None = None,
    fractile: float = 0.9,
    method: str = "mle",
) -> xr.Dataset:
    """A sweep's dataset reduced over its seed dimension to design extremes.

    For each variable (default: every numeric one along ``dim`` whose name ends in ``max`` or
    ``min``, e.g. ``surge_max``, ``tension_max``), a Gumbel fit over ``dim`` for every other
    index (swept parameter, line): ``<name>_mpm``, ``<name>_fractile``,
    ``<name>_gumbel_location``, ``<name>_gumbel_scale`` (units of the variable) and
    ``<name>_seeds`` (finite maxima used: a failed member's NaN is left out). Each line's mean
    tension (:data:`~spardyn.design.line_tensions.MEAN_TENSION`), where the dataset has it, is
    averaged over ``dim`` as ``fairlead_tension_mean_average`` (N). The attributes record
    ``reduced_over``, ``fractile`` and ``gumbel_method``.

    Raises :class:`~spardyn.errors.InputError` naming ``reduce.over`` when ``dim`` is not a
    dimension or has fewer than :data:`MINIMUM_SEEDS` entries, ``reduce.variables`` for a
    variable that is not there or not an extreme.
    """
    if dim not in dataset.dims:
        raise InputError(
            f"reduce.over: {dim!r} is not a dimension of the sweep (its dimensions: {', '.join(map(str, dataset.dims))})"
        )
    if dataset.sizes[dim] < MINIMUM_SEEDS:
        raise InputError(
            f"reduce.over: a Gumbel fit needs at least {MINIMUM_SEEDS} seeds, the sweep has {dataset.sizes[dim]} along {dim!r}"
        )
    if variables is None:
        variables = [
            str(name)
            for name, variable in dataset.data_vars.items()
            if dim in variable.dims and np.issubdtype(variable.dtype, np.floating) and _extreme_kind(str(name))
        ]
    data: dict[str, Any] = {}
    for name in variables:
        if name not in dataset.data_vars:
            raise InputError(f"reduce.variables: no variable {name!r} in the sweep")
        variable = dataset[name]
        kind = _extreme_kind(name)
        if kind is None or dim not in variable.dims or not np.issubdtype(variable.dtype, np.floating):
            raise InputError(f"reduce.variables: {name!r} is not a maximum or minimum along {dim!r}")
        results = xr.apply_ufunc(
            lambda array, k=kind: tuple(gumbel_extremes(array, -1, fractile, method, k).values()),
            variable,
            input_core_dims=[[dim]],
            output_core_dims=[[]] * len(_OUTPUTS),
        )
        units = variable.attrs.get("units", "")
        for output, result in zip(_OUTPUTS, results, strict=True):
            attrs = {"units": "1" if output == "seeds" else units, "long_name": f"{output} of {name} over {dim}"}
            data[f"{name}_{output}"] = result.assign_attrs(attrs)
    if MEAN_TENSION in dataset.data_vars and dim in dataset[MEAN_TENSION].dims:
        average = dataset[MEAN_TENSION].mean(dim, skipna=True)
        average.attrs = {"units": "N", "long_name": f"{MEAN_TENSION} averaged over {dim}"}
        data[f"{MEAN_TENSION}_average"] = average
    reduced = xr.Dataset(data)
    reduced.attrs.update({"reduced_over": dim, "fractile": fractile, "gumbel_method": method})
    return reduced


@dataclasses.dataclass(frozen=True)
class ReduceSpec:
    """The ``[reduce]`` table of a sweep spec: :func:`reduce_over` with these arguments, and
    the ULS check's partial factors (:func:`~spardyn.design.utilisation.partial_factors`)."""

    over: str = "waves.seed"
    fractile: float = 0.9
    method: str = "mle"
    variables: tuple[str, ...] | None = None
    consequence_class: int | None = 1
    gamma_mean: float | None = None
    gamma_dyn: float | None = None

    def apply(self, dataset: xr.Dataset, case: Case | None = None) -> xr.Dataset:
        """:func:`reduce_over` the sweep; when ``case`` (the sweep's base) gives a
        ``minimum_breaking_load``, also the ULS check of every line and segment
        (:func:`~spardyn.design.utilisation.segment_uls`) as ``uls_<name>`` variables. It needs
        each line's mean tension: a sweep without it says why in the attribute ``uls``."""
        reduced = reduce_over(dataset, self.over, self.variables, self.fractile, self.method)
        if case is None or not any("minimum_breaking_load" in segment for segment in case.data["mooring"]["segments"]):
            return reduced
        if f"{MEAN_TENSION}_average" not in reduced:
            reduced.attrs["uls"] = (
                f"not checked: the sweep has no {MEAN_TENSION} (each line's mean tension; "
                "spardyn.design.seed_study gives it)"
            )
            return reduced
        if "tension_max_mpm" not in reduced:
            reduced.attrs["uls"] = "not checked: reduce.variables leaves out tension_max"
            return reduced
        check = segment_uls(reduced, case, self.consequence_class, self.gamma_mean, self.gamma_dyn)
        reduced = reduced.merge(check.rename({name: f"uls_{name}" for name in check.data_vars}))
        reduced.attrs.update(
            uls="checked", uls_gamma_mean=check.attrs["gamma_mean"], uls_gamma_dyn=check.attrs["gamma_dyn"]
        )
        return reduced

    def check(self, sizes: Mapping[str, int], source: str, names: Collection[str] | None = None) -> None:
        """Before a sweep runs: ``over`` must be one of its dimensions (``sizes``: each
        dimension's length) with at least :data:`MINIMUM_SEEDS` entries, and each of the
        ``variables`` a maximum or minimum among ``names`` (the sweep's numeric variables, when
        given); a :class:`CaseError` naming ``source`` and ``reduce.over`` or
        ``reduce.variables[k]``."""
        for index, name in enumerate((self.variables or ()) if names is not None else ()):
            if name not in (names or ()):
                raise CaseError(source, f"reduce.variables[{index}]", f"no variable {name!r} in a sweep's dataset")
            if _extreme_kind(name) is None:
                raise CaseError(source, f"reduce.variables[{index}]", f"{name!r} is not a maximum or minimum")
        if self.over not in sizes:
            raise CaseError(
                source,
                "reduce.over",
                f"{self.over!r} is not a dimension of the sweep (a [grid] key; its dimensions: {', '.join(sizes)})",
            )
        if sizes[self.over] < MINIMUM_SEEDS:
            raise CaseError(
                source,
                "reduce.over",
                f"a Gumbel fit needs at least {MINIMUM_SEEDS} seeds, the sweep has {sizes[self.over]} along {self.over!r}",
            )


_REDUCE_KEYS = ("over", "fractile", "method", "variables", "consequence_class", "gamma_mean", "gamma_dyn")


def reduce_spec(table: Any, source: str) -> ReduceSpec:
    """A sweep spec's ``[reduce]`` table (``over``, ``fractile``, ``method``, ``variables``,
    ``consequence_class``, ``gamma_mean``, ``gamma_dyn``; all optional) checked; a
    :class:`CaseError` naming ``source`` and ``reduce.KEY``."""
    if not isinstance(table, Mapping):
        raise CaseError(source, "reduce", f"must be a table, got {table!r}")
    for key in table:
        if key not in _REDUCE_KEYS:
            raise CaseError(source, f"reduce.{key}", f"unknown key; valid keys of [reduce]: {', '.join(_REDUCE_KEYS)}")
    over = table.get("over", ReduceSpec.over)
    if not isinstance(over, str) or not over:
        raise CaseError(source, "reduce.over", f"must be the name of the seed dimension, got {over!r}")
    consequence_class = table.get("consequence_class", None if {"gamma_mean", "gamma_dyn"} <= set(table) else 1)
    try:
        fractile = _check_probability(table.get("fractile", ReduceSpec.fractile), "fractile")
        method = _check_method(table.get("method", ReduceSpec.method))
        partial_factors(consequence_class, table.get("gamma_mean"), table.get("gamma_dyn"))
    except InputError as error:
        key, _, reason = str(error).partition(": ")
        raise CaseError(source, f"reduce.{key}", reason) from None
    variables = table.get("variables")
    if variables is not None:
        if (
            isinstance(variables, str)
            or not isinstance(variables, Sequence)
            or not variables
            or not all(isinstance(name, str) for name in variables)
        ):
            raise CaseError(
                source, "reduce.variables", f"must be a non-empty array of variable names, got {variables!r}"
            )
        variables = tuple(variables)
    return ReduceSpec(
        over, fractile, method, variables, consequence_class, table.get("gamma_mean"), table.get("gamma_dyn")
    )


def _reduced_names(reduced: xr.Dataset) -> list[str]:
    return [str(name)[: -len("_mpm")] for name in reduced.data_vars if str(name).endswith("_mpm")]


def extremes_summary(reduced: xr.Dataset) -> dict[str, Any]:
    """A reduction as plain data (``spardyn sweep --json``'s ``extremes``): ``over``,
    ``fractile``, ``method`` and, per reduced variable, its ``mpm``, ``fractile``,
    ``gumbel_location``, ``gumbel_scale`` and ``seeds`` (numbers, or nested lists over the
    variable's other dimensions, e.g. ``line``), with its ``dims`` and ``units``."""
    variables = {}
    for name in _reduced_names(reduced):
        mpm = reduced[f"{name}_mpm"]
        entry: dict[str, Any] = {"dims": [str(dim) for dim in mpm.dims], "units": mpm.attrs.get("units", "")}
        entry.update({output: reduced[f"{name}_{output}"].values.tolist() for output in _OUTPUTS})
        entry["seeds"] = reduced[f"{name}_seeds"].values.astype(int).tolist()  # a count
        variables[name] = entry
    summary = {
        "over": reduced.attrs["reduced_over"],
        "fractile": reduced.attrs["fractile"],
        "method": reduced.attrs["gumbel_method"],
        "variables": variables,
    }
    if f"{MEAN_TENSION}_average" in reduced:
        summary[f"{MEAN_TENSION}_average"] = reduced[f"{MEAN_TENSION}_average"].values.tolist()
    if "uls" in reduced.attrs:
        summary["uls"] = _uls_summary(reduced)
    return summary


def _uls_summary(reduced: xr.Dataset) -> dict[str, Any]:
    if "uls_utilisation" not in reduced:
        return {"checked": False, "reason": reduced.attrs["uls"]}
    utilisation = reduced["uls_utilisation"]
    return {
        "checked": True,
        "gamma_mean": reduced.attrs["uls_gamma_mean"],
        "gamma_dyn": reduced.attrs["uls_gamma_dyn"],
        "dims": [str(dim) for dim in utilisation.dims],
        "segments": [str(name) for name in reduced["segment"].values],
        **{
            key: reduced[f"uls_{key}"].values.tolist()
            for key in ("design_tension", "characteristic_strength", "utilisation", "passes", "governing_segment")
        },
    }


def _number(value: float, width: int) -> str:
    return f"{value:>{width}.6g}" if math.isfinite(value) else f"{'-':>{width}}"


def extremes_table(reduced: xr.Dataset) -> str:
    """The text ``spardyn sweep`` prints after a ``[reduce]``: one row a reduced variable (and
    index of its other dimensions, e.g. ``tension_max[2]`` for line 2), with its MPM, fractile,
    Gumbel scale and the seeds used."""
    fractile = f"{reduced.attrs['fractile']:g} fractile"
    lines = [
        f"Gumbel extremes over {reduced.attrs['reduced_over']} ({reduced.attrs['gumbel_method']}):",
        f"  {'variable':<24}{'mpm':>14}{fractile:>16}{'scale':>14}{'seeds':>7}  units",
    ]
    for name in _reduced_names(reduced):
        columns = [reduced[f"{name}_{output}"].values for output in ("mpm", "fractile", "gumbel_scale", "seeds")]
        units = reduced[f"{name}_mpm"].attrs.get("units", "")
        for index in np.ndindex(columns[0].shape):
            label = name + "".join(f"[{i}]" for i in index)
            mpm, upper, scale, seeds = (float(column[index]) for column in columns)
            lines.append(
                f"  {label:<24}{_number(mpm, 14)}{_number(upper, 16)}{_number(scale, 14)}{int(seeds):>7}  {units}"
            )
    if "uls_utilisation" in reduced:
        utilisation = reduced["uls_utilisation"].transpose(..., "segment")
        segments = [str(name) for name in reduced["segment"].values]
        lines.append(
            f"ULS utilisation T_d / (0.95 MBS) (gamma_mean {reduced.attrs['uls_gamma_mean']:g}, "
            f"gamma_dyn {reduced.attrs['uls_gamma_dyn']:g}):"
        )
        lines.append(f"  {'line':<24}" + "".join(f"{name:>16}" for name in segments))
        values = utilisation.values
        for index in np.ndindex(values.shape[:-1]):
            label = "line" + "".join(f"[{i}]" for i in index)
            lines.append(f"  {label:<24}" + "".join(_number(float(value), 16) for value in values[index]))
    elif "uls" in reduced.attrs:
        lines.append(f"ULS: {reduced.attrs['uls']}")
    return "\n".join(lines)
