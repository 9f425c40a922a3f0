"""Figures of the paper, drawn from results (never from solver objects).

Every function builds a matplotlib ``Figure`` on the Agg canvas (no pyplot, so importing this
module changes no global backend), saves it when given a path, and returns it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from spardyn.errors import InputError

__all__ = ["force_excursion", "time_histories"]

_UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}


def _figure(rows: int = 1, *, height: float = 4.0) -> tuple[Figure, list[Any]]:
    figure = Figure(figsize=(8.0, height), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def _save(figure: Figure, path: str | Path | None) -> None:
    if path is not None:
        figure.savefig(path, dpi=150)


def force_excursion(curves: Mapping[str, Mapping[str, Any]], path: str | Path | None = None) -> Figure:
    """The paper's Fig. 7: horizontal (solid) and vertical (dashed) line force in kN against the
    fairlead's excursion in m, one colour per curve.

    ``curves`` maps a label (e.g. ``"H0 = 2500 kN"``) to a dict as returned by
    ``spardyn._native.mooring_curve`` (keys ``excursion_m``, ``horizontal_force_N``,
    ``vertical_force_N``).
    """
    if not curves:
        raise InputError("force_excursion needs at least one curve")
    figure, (axes,) = _figure()
    for index, (label, curve) in enumerate(curves.items()):
        colour = f"C{index}"
        excursion = np.asarray(curve["excursion_m"], dtype=float)
        axes.plot(
            excursion,
            np.asarray(curve["horizontal_force_N"], dtype=float) / 1e3,
            color=colour,
            label=f"horizontal force, {label}",
        )
        axes.plot(
            excursion,
            np.asarray(curve["vertical_force_N"], dtype=float) / 1e3,
            color=colour,
            linestyle="--",
            label=f"vertical force, {label}",
        )
    axes.set_xlabel("excursion (m)")
    axes.set_ylabel("force (kN)")
    axes.set_title("Force-excursion relationship of a single mooring line")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize="small")
    _save(figure, path)
    return figure


def _comparisons(compare: Any) -> list[tuple[xr.Dataset, str]]:
    if compare is None:
        return []
    if isinstance(compare, Mapping):
        return [(dataset, str(label)) for label, dataset in compare.items()]
    if isinstance(compare, tuple) and len(compare) == 2 and isinstance(compare[0], xr.Dataset):
        compare = [compare]
    pairs = []
    for item in compare:
        first, second = item
        pairs.append((first, str(second)) if isinstance(first, xr.Dataset) else (second, str(first)))
    return pairs


def time_histories(
    dataset: xr.Dataset,
    path: str | Path | None = None,
    dofs: Sequence[str] = ("surge", "heave", "pitch"),
    window: Sequence[float] | None = None,
    compare: Any = None,
    label: str | None = None,
) -> Figure:
    """Displacement time histories, one panel per degree of freedom (the paper's Figs. 8-18).

    ``dataset``: as made by :func:`spardyn.results.dataset_from_arrays`. ``window``: ``(t0, t1)``
    in s to show only that part. ``compare``: variants to overlay, as ``(dataset, label)`` pairs
    (one pair, a list of them, or a ``{label: dataset}`` mapping). ``label`` names ``dataset`` in
    the legend (default: its ``case`` attribute).
    """
    known = [str(dof) for dof in dataset["dof"].values]
    unknown = [dof for dof in dofs if dof not in known]
    if unknown or not dofs:
        raise InputError(f"time_histories: unknown degrees of freedom {unknown}; known: {', '.join(known)}")
    series = [(dataset, label or str(dataset.attrs.get("case", "response"))), *_comparisons(compare)]
    figure, axes = _figure(len(dofs), height=2.2 * len(dofs) + 0.8)
    for panel, dof in zip(axes, dofs, strict=True):
        for data, name in series:
            response = data["displacement"].sel(dof=dof)
            if window is not None:
                response = response.sel(time=slice(float(window[0]), float(window[1])))
            panel.plot(response["time"].values, response.values, label=name, linewidth=1.0)
        panel.set_ylabel(f"{dof} ({_UNITS.get(dof, '')})")
        panel.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    if len(series) > 1:
        axes[0].legend(fontsize="small")
    title = str(dataset.attrs.get("case", ""))
    if window is not None:
        title = f"{title}, t = {float(window[0]):g} to {float(window[1]):g} s".lstrip(", ")
    axes[0].set_title(title)
    _save(figure, path)
    return figure
