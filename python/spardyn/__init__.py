"""spardyn: moored offshore spar platforms in waves.

A Rust core (``spardyn._native``) with a Python front: validated TOML case files, the
time-domain simulation of Agarwal & Jain (2003), natural periods and mode shapes, free decays,
the mooring on its own (``spardyn.mooring``: force-excursion curves, tensions, stiffness,
profiles), the frequency-domain RAO (``rao``, saved and loaded with ``save_rao``/``load_rao``),
parametric sweeps (locally on all cores, or on a Dask cluster), CF-1.10 netCDF files
(``open_dataset`` reads any of them back) and plots.
"""

from spardyn import mooring
from spardyn._native import __version__, instruction_set
from spardyn.cases import Case, load_case, shipped_cases
from spardyn.decay import Decay, decay
from spardyn.errors import CaseError, CatenaryError, ConvergenceError, InputError, SpardynError
from spardyn.netcdf import open_dataset
from spardyn.rao_files import load_rao, save_rao
from spardyn.simulation import Result, periods, simulate, steady_periods
from spardyn.spectra import rao
from spardyn.structure import info, mass_properties
from spardyn.sweeps import SweepSpec, load_sweep_spec, sweep

__all__ = [
    "Case",
    "CaseError",
    "CatenaryError",
    "ConvergenceError",
    "Decay",
    "InputError",
    "Result",
    "SpardynError",
    "SweepSpec",
    "__version__",
    "decay",
    "info",
    "instruction_set",
    "load_case",
    "load_rao",
    "load_sweep_spec",
    "mass_properties",
    "mooring",
    "open_dataset",
    "periods",
    "rao",
    "save_rao",
    "shipped_cases",
    "simulate",
    "steady_periods",
    "sweep",
]
