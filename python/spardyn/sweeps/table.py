"""What ``spardyn sweep`` reports of a sweep's dataset: the summary (``--json``) and the table."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.sweeps._values import _plain

if TYPE_CHECKING:
    import xarray as xr


def _member_dims(dataset: xr.Dataset) -> tuple[str, ...]:
    return tuple(str(dim) for dim in dataset["status"].dims)


def _flat(dataset: xr.Dataset, name: str) -> np.ndarray:
    """A variable with its member dimensions flattened into one, in C (member) order."""
    variable = dataset[name]
    members = len(_member_dims(dataset))
    return variable.values.reshape(-1, *variable.shape[members:])


def _parameters_of(dataset: xr.Dataset, flat_members: Sequence[int] | np.ndarray) -> list[dict[str, Any]]:
    """The swept parameter values of the members at ``flat_members`` (flat, C order)."""
    dims = _member_dims(dataset)
    shape = dataset["status"].shape
    names = json.loads(dataset.attrs.get("parameters", "[]"))
    out = []
    for member in flat_members:
        position = dict(zip(dims, np.unravel_index(int(member), shape), strict=True))
        out.append(
            {name: _plain(dataset[name].values[tuple(position[dim] for dim in dataset[name].dims)]) for name in names}
        )
    return out


def _warned(dataset: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Each member's ``warning`` (flat, C order; empty for a dataset written before sweeps kept
    them) and the flat indices of the members that have one."""
    status = _flat(dataset, "status")
    warning = _flat(dataset, "warning") if "warning" in dataset else np.full(status.size, "", dtype=object)
    return warning, np.flatnonzero(warning != "")


def _sampling(dataset: xr.Dataset) -> dict[str, Any] | None:
    """A random sweep's method and seed (a seed past 2^31 is an attribute's text: as a number)."""
    if dataset.attrs.get("sweep_kind") != "random":
        return None
    seed = dataset.attrs.get("seed")
    return {"method": dataset.attrs.get("sampling_method", "uniform"), "seed": None if seed is None else int(seed)}


def sweep_summary(dataset: xr.Dataset) -> dict[str, Any]:
    """What ``spardyn sweep --json`` prints of a sweep's dataset: ``members``, ``ok``,
    ``failed`` (counts), ``wall_seconds``, ``threads``, the member ``dimensions``, and
    ``failures``: each failed member's flat index (C order), parameters, error kind and message;
    ``warned`` and ``warnings``: the same of the members with physically doubtful input
    (their ``warning``); ``sampling``: a random sweep's ``{"method", "seed"}``, else ``None``."""
    status = _flat(dataset, "status")
    failed = np.flatnonzero(status != "ok")
    warning, warned = _warned(dataset)
    kinds, messages = _flat(dataset, "error_kind"), _flat(dataset, "message")
    return {
        "base": dataset.attrs.get("base_case"),
        "kind": dataset.attrs.get("sweep_kind"),
        "dimensions": {dim: int(dataset.sizes[dim]) for dim in _member_dims(dataset)},
        "parameters": json.loads(dataset.attrs.get("parameters", "[]")),
        "members": int(status.size),
        "ok": int(status.size - len(failed)),
        "failed": len(failed),
        "wall_seconds": float(dataset.attrs["wall_seconds"]),
        "threads": int(dataset.attrs["threads"]),
        "dask": dataset.attrs.get("dask_scheduler"),
        "sampling": _sampling(dataset),
        "failures": [
            {
                "index": int(member),
                "parameters": parameters,
                "status": str(status[member]),
                "error_kind": str(kinds[member]),
                "message": str(messages[member]),
            }
            for member, parameters in zip(failed, _parameters_of(dataset, failed), strict=True)
        ],
        "warned": len(warned),
        "warnings": [
            {"index": int(member), "parameters": parameters, "warning": str(warning[member])}
            for member, parameters in zip(warned, _parameters_of(dataset, warned), strict=True)
        ],
    }


_TABLE_ROWS = 20  # up to this many members, one row each
_FAILURES_SHOWN = 10


def _cell(value: Any) -> str:
    if isinstance(value, (float, np.floating)):
        return "-" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def _peak_tension(dataset: xr.Dataset) -> np.ndarray:
    """Each member's largest fairlead tension (kN), NaN when it has none."""
    peak = np.fmax.reduce(_flat(dataset, "tension_max"), axis=1, initial=-np.inf)
    return np.where(np.isneginf(peak), np.nan, peak) / 1e3


def sweep_table(dataset: xr.Dataset, *, degrees: bool = False) -> str:
    """The text ``spardyn sweep`` prints: a header line; one row a member (the swept values,
    surge, heave and pitch amplitudes, the largest fairlead tension, the status) for up to 20
    members, else the range of those over the members; then the failed members' messages.
    SI with the pitch in rad, as ``spardyn run`` prints it; in degrees with ``degrees``."""
    facts = sweep_summary(dataset)
    dims = ", ".join(f"{dim} x{size}" for dim, size in facts["dimensions"].items())
    header_line = (
        f"sweep of {facts['base']} ({facts['kind']}: {dims}): {facts['members']} members, {facts['ok']} ok, "
        f"{facts['failed']} failed, {facts['wall_seconds']:.3g} s on {facts['threads']} threads"
    )
    lines = [header_line]
    columns = {
        "surge amp (m)": _flat(dataset, "surge_amplitude"),
        "heave amp (m)": _flat(dataset, "heave_amplitude"),
        f"pitch amp ({'deg' if degrees else 'rad'})": (np.degrees if degrees else np.asarray)(
            _flat(dataset, "pitch_amplitude")
        ),
        "max tension (kN)": _peak_tension(dataset),
    }
    status = _flat(dataset, "status")
    if facts["members"] <= _TABLE_ROWS:
        header = [*facts["parameters"], *columns, "status"]
        rows = [
            [*map(_cell, parameters.values()), *(_cell(values[member]) for values in columns.values()), status[member]]
            for member, parameters in enumerate(_parameters_of(dataset, range(facts["members"])))
        ]
    else:
        header = ["over the members", *columns]
        ok = status == "ok"
        rows = [
            [label, *(_cell(reduce(values[ok]) if ok.any() else math.nan) for values in columns.values())]
            for label, reduce in (("min", np.nanmin), ("max", np.nanmax))
        ]
    widths = [max(len(str(row[column])) for row in [header, *rows]) for column in range(len(header))]
    for row in [header, *rows]:
        lines.append("  ".join(str(cell).rjust(width) for cell, width in zip(row, widths, strict=True)).rstrip())
    failures = facts["failures"]
    if failures:
        lines.append("failed members:")
        for failure in failures[:_FAILURES_SHOWN]:
            where = ", ".join(f"{name}={_cell(value)}" for name, value in failure["parameters"].items())
            lines.append(f"  {failure['index']} ({where}): {failure['message']}")
        if len(failures) > _FAILURES_SHOWN:
            lines.append(f"  ... and {len(failures) - _FAILURES_SHOWN} more (--json lists them all)")
    return "\n".join(lines)
