"""Global sensitivity of a case's responses to its parameters, with SALib.

A study varies ``D`` case keys over ranges or distributions
(:mod:`spardyn.parameter_distributions`) and asks which matter for each output (a
statistic of the sweep dataset, e.g. ``surge_amplitude``, or ``tension_max[0]`` for one line):

- **Sobol** (``method = "sobol"``): variance-based indices. ``S1_i = V[E(Y|X_i)] / V(Y)``, the
  share of the output's variance due to ``X_i`` alone; ``ST_i = E[V(Y|X_~i)] / V(Y)``, its
  share with all its interactions; ``S2_ij``, the pair's interaction alone. Saltelli's
  sampling on a scrambled Sobol sequence (``SALib.sample.sobol``) of ``N`` base points,
  ``N (2D + 2)`` members with second-order indices (``N (D + 2)`` without); the estimators of
  Saltelli et al. (2010) and Jansen (1999) (``SALib.analyze.sobol``), with bootstrap
  confidence intervals (95 %). ``N`` must be a power of 2 (the sequence's balance).
- **Morris** (``method = "morris"``): elementary-effects screening. ``N`` trajectories of
  ``D + 1`` members on a grid of ``levels`` (4) in the unit hypercube (``SALib.sample.morris``);
  ``mu_star_i``, the mean absolute elementary effect ``|Delta Y / Delta u_i|`` (output units
  per unit quantile of ``X_i``, i.e. per whole range of a uniform parameter), and ``sigma_i``,
  the standard deviation of the effects (non-linearity and interactions), with a 95 %
  bootstrap interval of ``mu_star`` (``SALib.analyze.morris``).

The sampling is done in the unit hypercube and each coordinate mapped to its parameter through
the distribution's quantile function. Sobol indices are properties of the output's variance
over the input distribution, the same in either space; a parameter whose base value is an
integer is rounded to the nearest one. The members run as one sweep
(``spardyn.sweep(base, members=[...])``, locally or on Dask).

**Failed members** (a member that does not validate or fails in the core, or an output NaN)
are left out with the whole sampling block they belong to: a Saltelli block of ``2D + 2`` (or
``D + 2``) members for one base point, a Morris trajectory of ``D + 1``. The estimators are
averages over blocks, so the estimate is that of the remaining base points (``used`` members),
unbiased as long as the failures do not depend on the output.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import tomllib
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.cases import Case, load_case
from spardyn.errors import CaseError, InputError
from spardyn.parameter_distributions import BOUNDED, parameter_distribution

if TYPE_CHECKING:
    import xarray as xr
    from distributed import Client

__all__ = [
    "METHODS",
    "SensitivityResult",
    "SensitivitySpec",
    "StudyParameter",
    "analyse",
    "load_sensitivity_spec",
    "member_overrides",
    "run_sensitivity",
    "sensitivity_spec",
    "sweep_evaluator",
    "unit_samples",
]

METHODS = ("sobol", "morris")
_SPEC_KEYS = ("base", "method", "samples", "seed", "outputs", "second_order", "levels", "parameters", "options")
_OPTIONS = ("threads", "chunk_size")
_RESAMPLES = 100  # bootstrap resamples of the confidence intervals
_CONFIDENCE = 0.95
_OUTPUT = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$")


@dataclasses.dataclass(frozen=True)
class StudyParameter:
    """A varied case key: ``path``, its distribution's ``kind`` and the frozen scipy
    ``distribution``; ``integer`` when the base value is an integer (values are rounded)."""

    path: str
    kind: str
    distribution: Any
    integer: bool = False


@dataclasses.dataclass(frozen=True)
class SensitivitySpec:
    """A sensitivity study (:func:`load_sensitivity_spec` or :func:`sensitivity_spec`)."""

    base: Case
    method: str
    samples: int
    seed: int
    outputs: tuple[str, ...]
    parameters: tuple[StudyParameter, ...]
    second_order: bool = True
    levels: int = 4
    threads: int | None = None
    chunk_size: int | None = None
    source: str = "sensitivity_spec()"

    @property
    def problem(self) -> dict[str, Any]:
        """SALib's problem: the parameters on the unit hypercube."""
        return {
            "num_vars": len(self.parameters),
            "names": [parameter.path for parameter in self.parameters],
            "bounds": [[0.0, 1.0]] * len(self.parameters),
        }

    @property
    def block(self) -> int:
        """Members per sampling block: a Saltelli base point, or a Morris trajectory."""
        d = len(self.parameters)
        if self.method == "morris":
            return d + 1
        return 2 * d + 2 if self.second_order else d + 2

    @property
    def members(self) -> int:
        """How many members the study runs."""
        return self.samples * self.block

    def with_base(self, base: Case) -> SensitivitySpec:
        return dataclasses.replace(self, base=base)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def sensitivity_spec(
    base: Case | str | os.PathLike[str],
    parameters: Mapping[str, Mapping[str, Any]],
    outputs: Sequence[str],
    method: str = "sobol",
    samples: int = 512,
    seed: int = 0,
    second_order: bool = True,
    levels: int = 4,
    threads: int | None = None,
    chunk_size: int | None = None,
    source: str = "sensitivity_spec()",
) -> SensitivitySpec:
    """A checked study: ``parameters`` maps case keys to their tables (see
    :mod:`spardyn.parameter_distributions`), ``outputs`` names dataset statistics.
    A :class:`CaseError` naming ``source`` and the key for anything invalid."""
    base = base if isinstance(base, Case) else load_case(base if isinstance(base, str) else Path(base))
    if method not in METHODS:
        raise CaseError(source, "method", f"must be one of {', '.join(METHODS)}, got {method!r}")
    if not _is_int(samples) or samples < 2:
        raise CaseError(source, "samples", f"must be an integer >= 2, got {samples!r}")
    if method == "sobol" and samples & (samples - 1):
        raise CaseError(
            source, "samples", f"must be a power of 2 for a Sobol study (the sequence's balance), got {samples}"
        )
    if not _is_int(seed) or not 0 <= seed < 2**32:
        raise CaseError(source, "seed", f"must be an integer in [0, 2^32), got {seed!r}")
    if not isinstance(second_order, bool):
        raise CaseError(source, "second_order", f"must be true or false, got {second_order!r}")
    if not _is_int(levels) or levels < 2 or levels % 2:
        raise CaseError(source, "levels", f"must be an even integer >= 2 (Morris grid levels), got {levels!r}")
    if isinstance(outputs, str) or not isinstance(outputs, Sequence) or not outputs:
        raise CaseError(source, "outputs", f"must be a non-empty array of statistic names, got {outputs!r}")
    for index, output in enumerate(outputs):
        if not isinstance(output, str) or not _OUTPUT.match(output):
            raise CaseError(
                source,
                f"outputs[{index}]",
                f'must be a statistic name such as "surge_amplitude" or "tension_max[0]", got {output!r}',
            )
    if not isinstance(parameters, Mapping) or len(parameters) < 1:
        raise CaseError(
            source, "parameters", "must be a non-empty table of case key = { range = [low, high] } or a distribution"
        )
    study = []
    for path, table in parameters.items():
        field = f'parameters."{path}"'
        try:
            value = base.get(path)
        except KeyError:
            raise CaseError(
                source, field, f"is not a parameter of case {base.name} (no such key; see docs/case-format.md)"
            ) from None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CaseError(source, field, f"must name a number of the case, its value is {value!r}")
        kind, distribution = parameter_distribution(table, source, field)
        if method == "morris" and kind not in BOUNDED:
            raise CaseError(
                source,
                f"{field}.distribution",
                f"a Morris grid reaches the 0 and 1 quantiles, which a {kind} distribution does not have: "
                "use a range or a truncated_normal",
            )
        study.append(StudyParameter(path, kind, distribution, _is_int(value)))
    return SensitivitySpec(
        base, method, samples, seed, tuple(outputs), tuple(study), second_order, levels, threads, chunk_size, source
    )


def load_sensitivity_spec(path: str | os.PathLike[str], method: str | None = None) -> SensitivitySpec:
    """Read and check a sensitivity spec (TOML; docs/design.md). ``base`` is a shipped case name
    or a case file relative to the spec; ``method``, when given, replaces the spec's. A
    :class:`CaseError` names the file and the key."""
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
        if key not in _SPEC_KEYS:
            raise CaseError(source, key, f"unknown key; valid keys of a sensitivity spec: {', '.join(_SPEC_KEYS)}")
    for key in ("base", "outputs", "parameters"):
        if key not in table:
            raise CaseError(source, key, "required key missing")
    name = table["base"]
    if not isinstance(name, str) or not name.strip():
        raise CaseError(source, "base", f"must be a case name or path, got {name!r}")
    options = table.get("options", {})
    if not isinstance(options, Mapping):
        raise CaseError(source, "options", f"must be a table, got {options!r}")
    for key, value in options.items():
        if key not in _OPTIONS:
            raise CaseError(source, f"options.{key}", f"unknown key; valid keys of [options]: {', '.join(_OPTIONS)}")
        if not _is_int(value) or value < 1:
            raise CaseError(source, f"options.{key}", f"must be an integer >= 1, got {value!r}")
    shipped = not (name.endswith(".toml") or "/" in name or os.sep in name)
    base = load_case(name if shipped else path.parent / name)
    return sensitivity_spec(
        base,
        _flatten(table["parameters"]) if isinstance(table["parameters"], Mapping) else table["parameters"],
        table["outputs"],
        method=table.get("method", "sobol") if method is None else method,
        samples=table.get("samples", 512),
        seed=table.get("seed", 0),
        second_order=table.get("second_order", True),
        levels=table.get("levels", 4),
        threads=options.get("threads"),
        chunk_size=options.get("chunk_size"),
        source=source,
    )


def _flatten(parameters: Mapping[str, Any]) -> dict[str, Any]:
    """``waves.height = {range = ...}`` written unquoted nests as ``{"waves": {"height": ...}}``:
    back to dotted keys (a parameter's own table is the one with ``range`` or ``distribution``)."""
    out: dict[str, Any] = {}
    for key, value in parameters.items():
        if isinstance(value, Mapping) and value and not ({"range", "distribution"} & set(value)):
            out.update({f"{key}.{inner}": item for inner, item in _flatten(value).items()})
        else:
            out[key] = value
    return out


def unit_samples(spec: SensitivitySpec) -> np.ndarray:
    """The design in the unit hypercube, ``(members, D)``, in SALib's block order."""
    if spec.method == "morris":
        from SALib.sample import morris

        return morris.sample(spec.problem, spec.samples, num_levels=spec.levels, seed=spec.seed)
    from SALib.sample import sobol

    return sobol.sample(spec.problem, spec.samples, calc_second_order=spec.second_order, seed=spec.seed)


def member_overrides(spec: SensitivitySpec, unit: np.ndarray) -> list[dict[str, Any]]:
    """Each design row as case overrides: ``ppf(u)`` of each parameter (rounded for integers)."""
    columns = [parameter.distribution.ppf(unit[:, index]) for index, parameter in enumerate(spec.parameters)]
    members = []
    for row in range(unit.shape[0]):
        member: dict[str, Any] = {}
        for parameter, column in zip(spec.parameters, columns, strict=True):
            value = float(column[row])
            member[parameter.path] = round(value) if parameter.integer and math.isfinite(value) else value
        members.append(member)
    return members


def _kept_blocks(ok: np.ndarray, block: int) -> np.ndarray:
    """Which sampling blocks have every member usable."""
    return np.asarray(ok.reshape(-1, block).all(axis=1))


def analyse(spec: SensitivitySpec, unit: np.ndarray, outputs: Mapping[str, np.ndarray]) -> dict[str, Any]:
    """The indices of each output from its values at the design ``unit`` (NaN: failed).

    Returns ``{output: {"used": members used, "indices": {parameter: {...}}}}``: Sobol ``S1``,
    ``S1_conf``, ``ST``, ``ST_conf`` (and ``S2``, ``S2_conf``: ``{other parameter: value}``),
    Morris ``mu_star``, ``mu_star_conf``, ``sigma``, ``mu``. An output with fewer than two
    complete blocks, or no variance, has NaN indices.
    """
    names = [parameter.path for parameter in spec.parameters]
    result: dict[str, Any] = {}
    for output, values in outputs.items():
        y = np.asarray(values, dtype=float)
        keep = _kept_blocks(np.isfinite(y), spec.block)
        rows = np.repeat(keep, spec.block)
        used = int(rows.sum())
        if keep.sum() < 2 or np.ptp(y[rows]) == 0.0:
            indices = _nan_indices(spec, names)
        elif spec.method == "morris":
            indices = _morris(spec, unit[rows], y[rows], names)
        else:
            indices = _sobol(spec, y[rows], names)
        result[output] = {"used": used, "indices": indices}
    return result


def _nan_indices(spec: SensitivitySpec, names: list[str]) -> dict[str, dict[str, Any]]:
    keys = ("mu_star", "mu_star_conf", "sigma", "mu") if spec.method == "morris" else ("S1", "S1_conf", "ST", "ST_conf")
    out: dict[str, dict[str, Any]] = {name: dict.fromkeys(keys, math.nan) for name in names}
    if spec.method == "sobol" and spec.second_order:
        for name in names:
            out[name]["S2"] = {other: math.nan for other in names if other != name}
            out[name]["S2_conf"] = {other: math.nan for other in names if other != name}
    return out


def _sobol(spec: SensitivitySpec, y: np.ndarray, names: list[str]) -> dict[str, dict[str, Any]]:
    from SALib.analyze import sobol

    found = sobol.analyze(
        spec.problem,
        y,
        calc_second_order=spec.second_order,
        num_resamples=_RESAMPLES,
        conf_level=_CONFIDENCE,
        seed=spec.seed,
    )
    out: dict[str, dict[str, Any]] = {}
    for i, name in enumerate(names):
        entry: dict[str, Any] = {key: float(found[key][i]) for key in ("S1", "S1_conf", "ST", "ST_conf")}
        if spec.second_order:
            for key in ("S2", "S2_conf"):
                matrix = found[key]  # upper triangle filled
                entry[key] = {other: float(matrix[min(i, j), max(i, j)]) for j, other in enumerate(names) if j != i}
        out[name] = entry
    return out


def _morris(spec: SensitivitySpec, x: np.ndarray, y: np.ndarray, names: list[str]) -> dict[str, dict[str, Any]]:
    from SALib.analyze import morris

    found = morris.analyze(
        spec.problem, x, y, num_resamples=_RESAMPLES, conf_level=_CONFIDENCE, num_levels=spec.levels, seed=spec.seed
    )
    return {
        name: {key: float(found[key][i]) for key in ("mu_star", "mu_star_conf", "sigma", "mu")}
        for i, name in enumerate(names)
    }


def output_values(dataset: xr.Dataset, output: str) -> np.ndarray:
    """An output's value for each member (NaN where the member failed): a variable along
    ``member`` alone, or ``name[i]`` for entry ``i`` of its second dimension (a line)."""
    match = _OUTPUT.match(output)
    if match is None or match.group(1) not in dataset.data_vars:
        numeric = [str(n) for n, v in dataset.data_vars.items() if np.issubdtype(v.dtype, np.floating)]
        raise InputError(f"outputs: no statistic {output!r}; the sweep has {', '.join(numeric)}")
    variable = dataset[match.group(1)]
    if not np.issubdtype(variable.dtype, np.floating):
        raise InputError(f"outputs: {output!r} is not a number")
    extra = [dim for dim in variable.dims if dim != "member"]
    if match.group(2) is None:
        if extra:
            raise InputError(f"outputs: {output!r} has a {extra[0]} dimension: name one entry, e.g. {output}[0]")
        values = variable.values
    else:
        index = int(match.group(2))
        if len(extra) != 1 or index >= variable.sizes[extra[0]]:
            raise InputError(f"outputs: {output!r}: no entry {index} (the variable's dimensions: {variable.dims})")
        values = variable.isel({extra[0]: index}).values
    values = np.asarray(values, dtype=float).copy()
    values[np.asarray(dataset["status"].values) != "ok"] = math.nan
    return values


@dataclasses.dataclass
class SensitivityResult:
    """A study's outcome: ``summary`` (what ``--json`` prints) and the sweep's ``dataset``."""

    summary: dict[str, Any]
    dataset: xr.Dataset


Evaluate = Callable[[list[dict[str, Any]]], "xr.Dataset"]
"""Runs a study's members (case overrides, in design order) and returns a dataset along
``member`` with each output's variable and ``status`` (``"ok"`` or not)."""


def sweep_evaluator(
    spec: SensitivitySpec,
    threads: int | None = None,
    dask: str | Client | None = None,
    progress: bool | Callable[[float], None] | None = None,
    instruction_set: str | None = None,
) -> Evaluate:
    """The members run as one sweep of the spec's base case (``spardyn.sweep``), locally on
    ``threads`` or on Dask, on the hot loops' build ``instruction_set`` (``None``: the
    default). The outputs are checked first on a one-member sweep of the base case, so a name
    that is not a statistic fails before the study runs."""
    from spardyn.sweeps import sweep

    probe = sweep(spec.base, members=[{}], threads=threads, instruction_set=instruction_set)
    _output_values(spec, probe)

    def evaluate(members: list[dict[str, Any]]) -> xr.Dataset:
        return sweep(
            spec.base,
            members=members,
            threads=threads,
            dask=dask,
            chunk_size=spec.chunk_size,
            progress=progress or False,
            instruction_set=instruction_set,
        )

    return evaluate


def _output_values(spec: SensitivitySpec, dataset: xr.Dataset) -> dict[str, np.ndarray]:
    values = {}
    for index, output in enumerate(spec.outputs):
        try:
            values[output] = output_values(dataset, output)
        except InputError as error:
            raise CaseError(spec.source, f"outputs[{index}]", str(error).removeprefix("outputs: ")) from None
    return values


def run_sensitivity(
    spec: SensitivitySpec,
    threads: int | None = None,
    dask: str | Client | None = None,
    progress: bool | Callable[[float], None] | None = None,
    evaluate: Evaluate | None = None,
    instruction_set: str | None = None,
) -> SensitivityResult:
    """Sample, run the members, analyse: what ``spardyn sensitivity`` does.

    ``evaluate`` runs the members (default: :func:`sweep_evaluator` of ``threads``, ``dask``,
    ``progress`` and ``instruction_set``, the hot loops' build, ``None`` the default; a test passes a closed-form function instead). ``summary``: ``method``,
    ``members``, ``failed``, ``samples``, ``parameters``, ``outputs``, ``used`` (members in each
    output's estimate) and ``indices`` ``{output: {parameter: {...}}}`` (:func:`analyse`);
    :func:`json_summary` is the part ``--json`` prints.
    """
    threads = spec.threads if threads is None else threads
    if evaluate is None:
        evaluate = sweep_evaluator(spec, threads, dask, progress, instruction_set)
    unit = unit_samples(spec)
    dataset = evaluate(member_overrides(spec, unit))
    analysed = analyse(spec, unit, _output_values(spec, dataset))
    summary = {
        "method": spec.method,
        "base": spec.base.name,
        "samples": spec.samples,
        "members": int(unit.shape[0]),
        "failed": int(np.count_nonzero(dataset["status"].values != "ok")),
        "parameters": {p.path: p.kind for p in spec.parameters},
        "outputs": list(spec.outputs),
        "used": {output: entry["used"] for output, entry in analysed.items()},
        "indices": {output: entry["indices"] for output, entry in analysed.items()},
        "wall_seconds": float(dataset.attrs.get("wall_seconds", math.nan)),
        "threads": int(dataset.attrs.get("threads", 0)),
    }
    return SensitivityResult(summary, dataset)
