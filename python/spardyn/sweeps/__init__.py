"""Parametric sweeps: many variants of one case, on all cores or on a Dask cluster.

A sweep is a base case and a set of members, each member the base case with some overrides
(``{"waves.height": 5.0}``, dotted paths as in ``--set``). Three ways to name the members:

- ``grid={"waves.height": [3, 5, 7], "waves.period": [10, 12.5]}``: the full factorial, in C
  order (the last parameter varies fastest); each parameter is a *dimension* of the result with
  its values as the coordinate.
- ``members=[{"waves.height": 3.0}, {"waves.height": 5.0, "damping.ratio": 0.02}]``: the members
  listed, along a ``member`` dimension, with one coordinate per parameter any member sets
  (a member that does not set it shows the base case's value).
- ``random={"count": 1000, "seed": 7, "parameters": {"waves.height": [3.0, 7.0]}}``: uniform
  samples from ``numpy.random.Generator(PCG64(seed))``, along ``member``. Row ``i`` of the sample
  matrix is member ``i``, so a larger ``count`` with the same seed extends the sample.
  ``"method": "lhs"`` or ``"sobol"`` draws a Latin hypercube or a scrambled Sobol sequence
  instead, and a parameter may be a distribution table
  (``{"distribution": "normal", "mean": 5.0, "std": 0.5}``): :mod:`spardyn.sweeps.sampling`.

Every member is validated in Python first (:meth:`spardyn.cases.Case.with_overrides`); one that
does not validate is a *failed member* (status ``"failed"``, error kind ``"CaseError"``, NaN
numbers) and never reaches the core, and the others run. The valid members go in chunks to
``spardyn._native.ensemble`` (rayon, the GIL released, the same numbers on any thread count),
locally or as one Dask task per chunk; chunking bounds memory (only one chunk's case dicts exist
at a time), and the result does not depend on it.

The result is one ``xarray.Dataset``: ``<dof>_<stat>`` for each degree of freedom (surge, sway,
heave, roll, pitch, yaw; m or rad from the still-water equilibrium) and statistic (``max``,
``min``, ``mean``, ``amplitude`` over the output window; ``record_max``, ``record_min``,
``record_peak`` over the record), ``tension_max`` and ``tension_min`` (N, with a ``line``
dimension), ``mean_iterations``, ``status``, ``error_kind`` and ``message`` (strings), and, with
``histories=True``, ``displacement`` (..., ``time``, ``dof``), with CF-1.10 metadata (units on
the swept coordinates, docs/outputs.md). :func:`write_netcdf` writes it as netCDF4 (h5netcdf)
and it reads back equal (``xr.open_dataset``; ``spardyn.open_dataset`` adds plain names for
``ds.sel(waves_height=...)``).

A sweep spec is a TOML file (:func:`load_sweep_spec`)::

    base = "paper-A"            # a shipped case name, or a path relative to this file

    [grid]                      # or [random] / [[members]], exactly one of the three
                            # (or a [fatigue] scatter diagram: docs/design.md)
    "waves.height" = [3.0, 5.0, 7.0]
    "waves.period" = [10.0, 12.5]

    [options]                   # all optional
    threads = 2                 # rayon threads, 1 to 1024 (default: all cores)
    histories = false           # keep the displacement time histories
    chunk_size = 256            # members per ensemble call / Dask task, 1 to 1e6
    connect_timeout = 5.0       # with a scheduler address: seconds to reach it
    worker_timeout = 60.0       # on Dask: seconds without any worker before the sweep gives up

A sweep has at most 1e6 members (a larger study is several sweeps).

With ``journal=DIR`` (``spardyn sweep --out FILE`` uses ``FILE.journal``) each finished chunk is
kept on disk as it comes back, and ``resume=True`` computes only the members the journal lacks
(:mod:`spardyn.sweeps.journal`).

with ``[random]`` as ``count = 1000``, ``seed = 7``, optionally ``method = "lhs"`` and
``[random.parameters]`` ``"waves.height" = [3.0, 7.0]`` (low, high) or a distribution table;
or ``[[members]]`` tables of overrides.
"""

from spardyn.dofs import DOFS
from spardyn.sweeps.cli import main
from spardyn.sweeps.dataset import STATS
from spardyn.sweeps.netcdf import write_netcdf
from spardyn.sweeps.run import sweep
from spardyn.sweeps.spec import SweepSpec, load_sweep_spec
from spardyn.sweeps.table import sweep_summary, sweep_table

__all__ = [
    "DOFS",
    "STATS",
    "SweepSpec",
    "load_sweep_spec",
    "main",
    "sweep",
    "sweep_summary",
    "sweep_table",
    "write_netcdf",
]
