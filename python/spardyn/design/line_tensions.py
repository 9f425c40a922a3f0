"""Each mooring line's fairlead tension over a run's output window, and the statistics of it
the design checks use.

The one place :mod:`spardyn.design` reads line tensions from: the core's window statistics
(:attr:`spardyn.Result.statistics`, ``tensions``) for the levels, and the ``fairlead_tension``
history (N, one column a line) of :func:`spardyn.simulate`'s dataset, cut to the case's output
window, for the cycles of fatigue.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from spardyn.simulation import Result

__all__ = ["MEAN_TENSION", "STATISTICS", "tension_statistics", "window_tension"]

STATISTICS = ("mean", "max", "min")
"""The per-line statistics :func:`tension_statistics` gives, N."""
MEAN_TENSION = "fairlead_tension_mean"
"""The dataset variable of each line's mean fairlead tension over the output window (N, a
``line`` dimension): a :func:`~spardyn.design.seeds.seed_study`'s, or a sweep's."""


def window_tension(result: Result) -> np.ndarray:
    """The fairlead tension of every line over the output window, ``(samples, lines)``, N."""
    start, end = result.case.native()["simulation"]["output_window"]
    tension = result.dataset["fairlead_tension"]
    return np.asarray(tension.sel(time=slice(start, end)).values, dtype=float)


def tension_statistics(result: Result) -> dict[str, np.ndarray]:
    """Each line's ``mean``, ``max`` and ``min`` fairlead tension over the output window (N),
    arrays of one entry a line."""
    lines = result.statistics["tensions"].values()
    return {stat: np.array([line[stat] for line in lines]) for stat in STATISTICS}
