"""A sweep's dataset on disk, as netCDF."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from spardyn import netcdf

if TYPE_CHECKING:
    import xarray as xr


def write_netcdf(
    dataset: xr.Dataset, path: str | os.PathLike[str], *, format: str = "NETCDF4", history: str | None = None
) -> Path:
    """Write a sweep's dataset as netCDF4 (or ``format="NETCDF3_64BIT"``), atomically: the file
    appears complete or not at all (:func:`spardyn.netcdf.write`). ``xr.open_dataset(path)``
    reads it back equal."""
    return netcdf.write(dataset, path, format=format, history=history)
