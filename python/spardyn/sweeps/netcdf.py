"""A sweep's dataset on disk, as netCDF."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import xarray as xr


def write_netcdf(dataset: xr.Dataset, path: str | os.PathLike[str]) -> Path:
    """Write a sweep's dataset as netCDF 3 (scipy engine), atomically: the file appears complete
    or not at all. ``xr.open_dataset(path)`` reads it back equal."""
    path = Path(path)
    partial = path.with_name(f".{path.name}.partial-{os.getpid()}")
    try:
        dataset.to_netcdf(partial, engine="scipy")
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)
    return path
