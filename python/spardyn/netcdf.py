"""spardyn's datasets on disk: CF-1.10 metadata, netCDF4/HDF5 files (h5netcdf), and reading
them back.

- :func:`provenance`: the global attributes every dataset spardyn makes carries:
  ``Conventions = "CF-1.10"``, ``source`` (``spardyn VERSION``), ``history`` (one line a step:
  how the data was made, then each file write stamped with its ISO 8601 UTC time and the
  command), ``references`` and ``instruction_set``. The first line has no time, so two runs of
  the same case make equal datasets.
- :func:`write`: a dataset as netCDF4 (HDF5 through h5netcdf, each numeric variable
  gzip-compressed with the shuffle filter and chunked along ``time``) or, with
  ``format="NETCDF3_64BIT"``, the old netCDF-3 file (scipy); either is written under a temporary
  name and renamed (:func:`spardyn.outputs.replacing`). Compression is lossless and no fill
  value is set, so the values read back are the same bits.
- :func:`open_dataset`: any file :func:`write` made (either format), with the sweep parameters'
  plain names (``waves_height`` for ``waves.height``, :func:`plain_names`) usable in
  ``ds.sel(waves_height=5.0)``.
- :func:`by_dof`: a ``(..., dof)`` variable split into one variable a DOF, each with its own
  unit (``surge`` in m, ``pitch`` in rad), the form pint-xarray converts
  (``ds.pint.quantify().pitch.pint.to("degree")``).
"""

from __future__ import annotations

import datetime
import os
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.units import CASE_STANDARD_NAMES, case_key_unit

if TYPE_CHECKING:
    import xarray as xr

__all__ = [
    "CONVENTIONS",
    "FORMATS",
    "by_dof",
    "describe_parameter",
    "open_dataset",
    "plain_name",
    "plain_names",
    "provenance",
    "with_history",
    "write",
]

CONVENTIONS = "CF-1.10"
FORMATS = ("NETCDF4", "NETCDF3_64BIT")
"""The file formats :func:`write` takes: netCDF4 (HDF5, compressed; the default) and netCDF-3
64-bit offset (uncompressed, for tools that read nothing newer)."""

REFERENCES = (
    "Agarwal, A. K. and Jain, A. K. (2003), Dynamic behavior of offshore spar platforms under "
    "regular sea waves, Ocean Engineering 30, 487-516"
)

TIME_CHUNK = 8192
"""Samples of ``time`` in one HDF5 chunk (64 KiB of float64 a DOF): a window of a long record
reads a few chunks, not the file."""

_COMPRESSION_LEVEL = 4


def _version() -> str:
    from spardyn import _native

    return str(getattr(_native, "__version__", "unknown"))


def history_line(what: str, *, stamped: bool = True) -> str:
    """``"2026-12-25T12:00:00Z spardyn 0.1.0: WHAT"`` (without the time unless ``stamped``):
    one line of a ``history`` attribute."""
    line = f"spardyn {_version()}: {what}"
    if not stamped:
        return line
    now = datetime.datetime.now(datetime.UTC).replace(microsecond=0)
    return f"{now.strftime('%Y-%m-%dT%H:%M:%SZ')} {line}"


def provenance(what: str) -> dict[str, str]:
    """The global attributes of a dataset spardyn makes by ``what`` (``"simulate(paper-A)"``)."""
    from spardyn import _native

    return {
        "Conventions": CONVENTIONS,
        "source": f"spardyn {_version()}",
        "history": history_line(what, stamped=False),
        "references": REFERENCES,
        "instruction_set": str(getattr(_native, "instruction_set", "unknown")),
    }


def with_history(dataset: xr.Dataset, what: str) -> xr.Dataset:
    """``dataset`` (a shallow copy) with ``what`` added as the newest line of its ``history``."""
    earlier = str(dataset.attrs.get("history", ""))
    copy = dataset.copy()
    copy.attrs["history"] = "\n".join(filter(None, [earlier, history_line(what)]))
    return copy


def plain_name(name: str) -> str:
    """A name ``ds.sel`` takes as a keyword: a sweep parameter's dots and brackets as
    underscores (``mooring.segments[1].length`` -> ``mooring_segments_1_length``)."""
    return "".join(char if char.isalnum() or char == "_" else "_" for char in name).strip("_").replace("__", "_")


def describe_parameter(path: str) -> dict[str, str]:
    """The CF attributes of a sweep coordinate named by its case key ``path``: ``long_name``,
    ``units`` (when the key has one), ``standard_name`` (when CF has one) and ``case_key``."""
    attributes = {"long_name": f"case key {path}", "case_key": path}
    unit = case_key_unit(path)
    if unit is not None:
        attributes["units"] = unit
    if path in CASE_STANDARD_NAMES:
        attributes["standard_name"] = CASE_STANDARD_NAMES[path]
    return attributes


def plain_names(dataset: xr.Dataset) -> xr.Dataset:
    """``dataset`` with, beside each dimension coordinate whose name ``ds.sel`` cannot take as
    a keyword (``waves.height``), the same values under its :func:`plain_name` as a second index
    on that dimension: ``ds.sel(waves_height=5.0)`` and ``ds.sel({"waves.height": 5.0})`` alike."""
    aliases = {}
    for name in dataset.dims:
        alias = plain_name(str(name))
        if alias != name and name in dataset.coords and alias not in dataset.variables and alias not in aliases:
            aliases[alias] = (name, dataset[name].values, dict(dataset[name].attrs))
    if not aliases:
        return dataset
    dataset = dataset.assign_coords(aliases)
    for alias in aliases:
        dataset = dataset.set_xindex(alias)
    return dataset


def by_dof(dataset: xr.Dataset, name: str = "displacement", unit_coordinate: str = "dof_unit") -> xr.Dataset:
    """The variable ``name`` over ``dof`` split into one variable a DOF (``surge``, ...,
    ``yaw``), each with its unit from the coordinate ``unit_coordinate`` and the variable's
    ``long_name``; the other dimensions and coordinates are kept."""
    variable = dataset[name]
    units = dict(zip(map(str, variable["dof"].values), map(str, dataset[unit_coordinate].values), strict=True))
    drop = [coordinate for coordinate in variable.coords if "dof" in variable[coordinate].dims]
    split = {}
    for dof, unit in units.items():
        part = variable.sel(dof=dof).drop_vars(drop, errors="ignore")
        part.attrs = {"long_name": f"{dof}: {variable.attrs.get('long_name', name)}", "units": unit}
        split[dof] = part
    import xarray as xr

    return xr.Dataset(split, attrs=dict(dataset.attrs))


def _encoding(dataset: xr.Dataset) -> dict[str, dict[str, Any]]:
    """Per variable: gzip with shuffle, chunked along ``time`` (one member of a sweep a chunk),
    no fill value; strings and other non-numeric variables as they are."""
    encoding: dict[str, dict[str, Any]] = {}
    for name, variable in dataset.variables.items():
        if variable.dtype.kind not in "biuf" or variable.ndim == 0:
            continue
        options: dict[str, Any] = {"zlib": True, "complevel": _COMPRESSION_LEVEL, "shuffle": True}
        if variable.dtype.kind == "f":
            options["_FillValue"] = None
        if "time" in variable.dims and variable.sizes["time"] > 0:
            options["chunksizes"] = tuple(
                min(TIME_CHUNK, size) if dim == "time" else (size if dim in ("dof", "line") else 1)
                for dim, size in variable.sizes.items()
            )
        encoding[str(name)] = options
    return encoding


def write(
    dataset: xr.Dataset, path: str | os.PathLike[str], *, format: str = "NETCDF4", history: str | None = None
) -> Path:
    """Write ``dataset`` to ``path`` as ``format`` (:data:`FORMATS`), atomically; ``history``:
    a line to add to its ``history`` attribute in the file (the command that wrote it).
    Returns the path. Raises :class:`spardyn.errors.InputError` for an unknown format."""
    from spardyn.errors import InputError
    from spardyn.outputs import replacing

    if format not in FORMATS:
        raise InputError(f"format: must be one of {', '.join(FORMATS)}, got {format!r}")
    if history is not None:
        dataset = with_history(dataset, history)
    path = Path(path)
    with replacing(path) as partial:
        if format == "NETCDF4":
            dataset.to_netcdf(partial, engine="h5netcdf", format="NETCDF4", encoding=_encoding(dataset))
        else:
            dataset.to_netcdf(partial, engine="scipy", format="NETCDF3_64BIT")
    return path


_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def engine_of(path: str | os.PathLike[str]) -> str:
    """The xarray engine that reads ``path``: ``h5netcdf`` for netCDF4/HDF5, ``scipy`` for
    netCDF-3 (by the file's first bytes)."""
    with open(path, "rb") as file:
        return "h5netcdf" if file.read(8) == _HDF5_SIGNATURE else "scipy"


def open_dataset(path: str | os.PathLike[str], **options: Any) -> xr.Dataset:
    """A file :func:`write` made, loaded into memory and closed, with the sweep parameters'
    :func:`plain_names`. ``options`` go to ``xarray.open_dataset``."""
    import xarray as xr

    with xr.open_dataset(path, engine=engine_of(path), **options) as opened:
        return plain_names(opened.load())


def attributes_of(values: Mapping[str, Any]) -> dict[str, Any]:
    """Attributes both netCDF formats store: text, numbers, 1-D numeric arrays; booleans as
    ``"true"``/``"false"``, anything else as JSON text."""
    import json

    from spardyn._format import jsonable

    out: dict[str, Any] = {}
    for key, value in values.items():
        if value is None:
            continue
        if isinstance(value, (bool, np.bool_)):
            out[key] = "true" if value else "false"
        elif isinstance(value, (str, int, float, np.number)):
            out[key] = value
        elif isinstance(value, (list, tuple, np.ndarray)) and all(
            isinstance(item, (int, float, np.number)) and not isinstance(item, bool) for item in value
        ):
            out[key] = np.asarray(value)
        else:
            out[key] = json.dumps(jsonable(value))
    return out
