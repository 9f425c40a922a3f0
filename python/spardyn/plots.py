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

from spardyn.dofs import UNITS as _UNITS
from spardyn.errors import InputError

__all__ = ["force_excursion", "response_spectra", "time_histories", "transfer_functions", "wave_elevation"]

_RESPONSE_DOFS = ("surge", "heave", "pitch")


def _figure(rows: int = 1, *, height: float = 4.0) -> tuple[Figure, list[Any]]:
    figure = Figure(figsize=(8.0, height), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def _joined(prefix: str, text: str, separator: str = ": ") -> str:
    """``prefix + separator + text``, or ``text`` alone when there is no prefix."""
    return f"{prefix}{separator}{text}" if prefix else text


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


def _check_dofs(function: str, data: xr.Dataset | xr.DataArray, dofs: Sequence[str]) -> None:
    known = [str(dof) for dof in data["dof"].values]
    unknown = [dof for dof in dofs if dof not in known]
    if unknown or not dofs:
        raise InputError(f"{function}: unknown degrees of freedom {unknown}; known: {', '.join(known)}")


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
    dofs: Sequence[str] = _RESPONSE_DOFS,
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
    _check_dofs("time_histories", dataset, dofs)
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
        title = _joined(title, f"t = {float(window[0]):g} to {float(window[1]):g} s", ", ")
    axes[0].set_title(title)
    _save(figure, path)
    return figure


def wave_elevation(dataset: xr.Dataset, path: str | Path | None = None, window: Sequence[float] | None = None) -> Figure:
    """The wave elevation at the spar (m) against time (s), over ``window = (t0, t1)`` s when
    given."""
    elevation = dataset["wave_elevation"]
    if window is not None:
        elevation = elevation.sel(time=slice(float(window[0]), float(window[1])))
    figure, (axes,) = _figure(height=3.0)
    axes.plot(elevation["time"].values, elevation.values, linewidth=0.8)
    axes.set_xlabel("time (s)")
    axes.set_ylabel("wave elevation (m)")
    axes.set_title(_joined(str(dataset.attrs.get("case", "")), "wave elevation at the spar"))
    axes.grid(True, alpha=0.3)
    _save(figure, path)
    return figure


def response_spectra(
    spectra: xr.Dataset,
    target: xr.DataArray,
    path: str | Path | None = None,
    predicted: xr.DataArray | None = None,
    dofs: Sequence[str] = _RESPONSE_DOFS,
    title: str = "",
) -> Figure:
    """Spectral densities against frequency (Hz): the simulated elevation's against the target
    wave spectrum (m2/Hz) in the first panel, then one panel per DOF (m2/Hz or rad2/Hz).

    ``spectra``: as made by :func:`spardyn.spectra.response_spectra`. ``target``: S(f) over a
    ``frequency`` coordinate, which also sets the frequency axis. ``predicted``: optionally the
    frequency-domain response spectra ``|RAO|^2 S`` (frequency, dof) to overlay.
    """
    _check_dofs("response_spectra", spectra, dofs)
    band = slice(0.0, 1.2 * float(target["frequency"].max()))
    figure, axes = _figure(len(dofs) + 1, height=2.0 * len(dofs) + 2.8)
    elevation = spectra["wave_elevation"].sel(frequency=band)
    axes[0].plot(elevation["frequency"].values, elevation.values, label="simulated (Welch)", linewidth=1.0)
    axes[0].plot(target["frequency"].values, target.values, label="target", linestyle="--", linewidth=1.0)
    axes[0].set_ylabel("wave (m2/Hz)")
    axes[0].legend(fontsize="small")
    for panel, dof in zip(axes[1:], dofs, strict=True):
        response = spectra["displacement"].sel(dof=dof, frequency=band)
        panel.plot(response["frequency"].values, response.values, label="simulated (Welch)", linewidth=1.0)
        if predicted is not None:
            line = predicted.sel(dof=dof)
            panel.plot(line["frequency"].values, line.values, label="|RAO|^2 S", linestyle="--", linewidth=1.0)
        unit = _UNITS.get(dof, "")
        panel.set_ylabel(f"{dof} ({unit}2/Hz)")
    for panel in axes:
        panel.grid(True, alpha=0.3)
    if predicted is not None:
        axes[1].legend(fontsize="small")
    axes[-1].set_xlabel("frequency (Hz)")
    axes[0].set_title(_joined(title, "spectra"))
    _save(figure, path)
    return figure


def transfer_functions(
    measured: xr.DataArray,
    rao: xr.DataArray,
    path: str | Path | None = None,
    dofs: Sequence[str] = _RESPONSE_DOFS,
    title: str = "",
) -> Figure:
    """``|H(f)|`` per DOF (m/m or rad/m) against frequency (Hz): the transfer function of a
    simulated run (:func:`spardyn.spectra.transfer_function`) as points against the
    frequency-domain RAO (:func:`spardyn.spectra.rao`) as a line, over the RAO's frequencies."""
    _check_dofs("transfer_functions", rao, dofs)
    frequency = rao["frequency"].values
    band = slice(float(frequency.min()), float(frequency.max()))
    figure, axes = _figure(len(dofs), height=2.2 * len(dofs) + 0.8)
    drag = rao.attrs.get("drag")
    for panel, dof in zip(axes, dofs, strict=True):
        simulated = measured.sel(dof=dof, frequency=band)
        panel.plot(simulated["frequency"].values, np.abs(simulated.values), ".", markersize=3, label="time domain (H1)")
        label = "frequency domain" + (f" (drag: {drag})" if drag else "")
        panel.plot(frequency, np.abs(rao.sel(dof=dof).values), label=label, linewidth=1.0)
        panel.set_ylabel(f"|{dof}| ({_UNITS.get(dof, '')}/m)")
        panel.grid(True, alpha=0.3)
    axes[0].legend(fontsize="small")
    axes[-1].set_xlabel("frequency (Hz)")
    axes[0].set_title(_joined(title, "RAO"))
    _save(figure, path)
    return figure
