"""A sweep's dataset on disk, as netCDF."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from spardyn.outputs import replacing

if TYPE_CHECKING:
    import xarray as xr


def write_netcdf(dataset: xr.Dataset, path: str | os.PathLike[str]) -> Path:
    """Write a sweep's dataset as netCDF 3 (scipy engine), atomically: the file appears complete
    or not at all. ``xr.open_dataset(path)`` reads it back equal."""
    path = Path(path)
    with replacing(path) as partial:
        dataset.to_netcdf(partial, engine="scipy")
    return path
