"""Figures of the paper, drawn from results (never from solver objects).

Every function builds a matplotlib ``Figure`` on the Agg canvas (no pyplot, so importing this
module changes no global backend), saves it when given a path, and returns it. The figures
share one look for a report: titles ``"CASE: what"``, axes labelled with their unit (SI, rad,
tensions in kN), and each series of a comparison in its own colour and line style, so one
hidden under another still shows.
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

__all__ = [
    "LINE_STYLES",
    "check_image_path",
    "force_excursion",
    "response_spectra",
    "steady_state",
    "tension_histories",
    "time_histories",
    "transfer_functions",
    "wave_elevation",
]

_RESPONSE_DOFS = ("surge", "heave", "pitch")

LINE_STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)))
"""The line style of each series of a comparison, in order (with colours C0, C1, ...)."""


def _style(index: int) -> dict[str, Any]:
    """The colour and line style of the ``index``-th series."""
    return {"color": f"C{index % 10}", "linestyle": LINE_STYLES[index % len(LINE_STYLES)]}


def _figure(rows: int = 1, *, height: float = 4.0, columns: int = 1, width: float = 8.0) -> tuple[Figure, list[Any]]:
    figure = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, columns, sharex="col", squeeze=False)
    return figure, list(axes[:, 0]) if columns == 1 else [list(row) for row in axes]


def _joined(prefix: str, text: str, separator: str = ": ") -> str:
    """``prefix + separator + text``, or ``text`` alone when there is no prefix."""
    return f"{prefix}{separator}{text}" if prefix else text


def check_image_path(path: str | Path, flag: str) -> None:
    """That matplotlib can write an image of ``path``'s kind (its suffix: ``.png``, ``.pdf``,
    ``.svg``, ...); :class:`InputError` naming ``flag`` and the kinds it can, otherwise."""
    kinds = FigureCanvasAgg.get_supported_filetypes()
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in kinds:
        given = f"its suffix .{suffix}" if suffix else "no suffix"
        raise InputError(
            f"{flag} {path}: cannot draw an image with {given}; use one of "
            + ", ".join(f".{kind}" for kind in sorted(kinds))
        )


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
    (one pair, a list of them, or a ``{label: dataset}`` mapping), each in its own colour and
    line style (:data:`LINE_STYLES`). ``label`` names ``dataset`` in the legend (default: its
    ``case`` attribute).
    """
    _check_dofs("time_histories", dataset, dofs)
    series = [(dataset, label or str(dataset.attrs.get("case", "response"))), *_comparisons(compare)]
    figure, axes = _figure(len(dofs), height=2.2 * len(dofs) + 0.8)
    for panel, dof in zip(axes, dofs, strict=True):
        for index, (data, name) in enumerate(series):
            response = data["displacement"].sel(dof=dof)
            if window is not None:
                response = response.sel(time=slice(float(window[0]), float(window[1])))
            # The first series wider: one that coincides with it still shows under the dashes.
            width = 1.8 if index == 0 and len(series) > 1 else 1.0
            panel.plot(response["time"].values, response.values, label=name, linewidth=width, **_style(index))
        panel.set_ylabel(f"{dof} ({_UNITS.get(dof, '')})")
        panel.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    if len(series) > 1:
        axes[0].legend(fontsize="small")
    what = "displacement" if window is None else f"displacement, t = {float(window[0]):g} to {float(window[1]):g} s"
    axes[0].set_title(_joined(str(dataset.attrs.get("case", "")), what))
    _save(figure, path)
    return figure


def steady_state(
    dataset: xr.Dataset,
    window: Sequence[float],
    period: float,
    path: str | Path | None = None,
    dofs: Sequence[str] = _RESPONSE_DOFS,
    periods: float = 4.0,
) -> Figure:
    """Each DOF over the output ``window = (t0, t1)`` s (left) beside its last ``periods`` wave
    periods of ``period`` s (right, the steady state cycle by cycle), one row a DOF."""
    _check_dofs("steady_state", dataset, dofs)
    start, end = float(window[0]), float(window[1])
    zoom = (max(start, end - periods * float(period)), end)
    figure, rows = _figure(len(dofs), height=2.2 * len(dofs) + 0.8, columns=2, width=11.0)
    for row, dof in zip(rows, dofs, strict=True):
        response = dataset["displacement"].sel(dof=dof)
        for panel, (t0, t1) in zip(row, ((start, end), zoom), strict=True):
            part = response.sel(time=slice(t0, t1))
            panel.plot(part["time"].values, part.values, linewidth=0.8 if panel is row[0] else 1.2, **_style(0))
            panel.grid(True, alpha=0.3)
        row[0].set_ylabel(f"{dof} ({_UNITS.get(dof, '')})")
        row[0].axvspan(*zoom, color="0.85", zorder=0)
    for panel in rows[-1]:
        panel.set_xlabel("time (s)")
    case = str(dataset.attrs.get("case", ""))
    rows[0][0].set_title(_joined(case, f"output window, t = {start:g} to {end:g} s"))
    rows[0][1].set_title(f"last {periods:g} periods of {float(period):g} s (shaded left)")
    _save(figure, path)
    return figure


def tension_histories(
    dataset: xr.Dataset, path: str | Path | None = None, window: Sequence[float] | None = None
) -> Figure:
    """Each line's fairlead tension (kN) against time (s), one colour and line style a line,
    over ``window = (t0, t1)`` s when given."""
    tension = dataset["fairlead_tension"]
    if window is not None:
        tension = tension.sel(time=slice(float(window[0]), float(window[1])))
    figure, (axes,) = _figure(height=3.5)
    for index, line in enumerate(tension["line"].values):
        series = tension.sel(line=line)
        axes.plot(series["time"].values, series.values / 1e3, label=f"line {int(line)}", linewidth=1.0, **_style(index))
    axes.set_xlabel("time (s)")
    axes.set_ylabel("fairlead tension (kN)")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize="small", ncol=min(4, max(1, tension.sizes["line"])))
    what = "fairlead tensions" if window is None else f"fairlead tensions, t = {float(window[0]):g} to {float(window[1]):g} s"
    axes.set_title(_joined(str(dataset.attrs.get("case", "")), what))
    _save(figure, path)
    return figure


def wave_elevation(dataset: xr.Dataset, path: str | Path | None = None, window: Sequence[float] | None = None) -> Figure:
    """The wave elevation at the spar (m) against time (s), over ``window = (t0, t1)`` s when
    given."""
    elevation = dataset["wave_elevation"]
    if window is not None:
        elevation = elevation.sel(time=slice(float(window[0]), float(window[1])))
    figure, (axes,) = _figure(height=3.0)
    axes.plot(elevation["time"].values, elevation.values, linewidth=0.8, **_style(0))
    axes.set_xlabel("time (s)")
    axes.set_ylabel("wave elevation (m)")
    axes.set_title(_joined(str(dataset.attrs.get("case", "")), "wave elevation at the spar"))
    axes.grid(True, alpha=0.3)
    _save(figure, path)
    return figure


def _period_axis(axes: Any) -> None:
    """A secondary x axis on top of a frequency axis (Hz): the period 1/f in s."""

    def flip(values: Any) -> Any:
        values = np.asarray(values, dtype=float)
        with np.errstate(divide="ignore"):
            return np.where(values > 0.0, 1.0 / np.where(values > 0.0, values, 1.0), np.inf)

    top = axes.secondary_xaxis("top", functions=(flip, flip))
    top.set_xticks(_PERIOD_TICKS, labels=[f"{period:g}" for period in _PERIOD_TICKS])
    top.set_xlabel("period (s)")


_PERIOD_TICKS = (2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0)
_DECADES = 8.0  # a log axis spans at most this many decades below its largest value


def _clip_decades(axes: Any) -> None:
    """Limit a log axis to :data:`_DECADES` below its largest value, so a predicted spectrum
    falling to 1e-40 beyond its band does not flatten the rest."""
    values = [np.asarray(line.get_ydata(), dtype=float) for line in axes.get_lines()]
    finite = np.concatenate([value[np.isfinite(value) & (value > 0.0)] for value in values] or [np.array([])])
    if finite.size:
        top = float(finite.max())
        axes.set_ylim(max(float(finite.min()), top * 10.0 ** -_DECADES) / 2.0, top * 2.0)


def _positive(data: xr.DataArray, band: slice) -> xr.DataArray:
    """``data`` over ``band`` of frequency, without f = 0 and without values <= 0 (log axes)."""
    part = data.sel(frequency=band)
    part = part.where(part["frequency"] > 0.0, drop=True)
    return part.where(part > 0.0)


def response_spectra(
    spectra: xr.Dataset,
    target: xr.DataArray,
    path: str | Path | None = None,
    predicted: xr.DataArray | None = None,
    dofs: Sequence[str] = _RESPONSE_DOFS,
    title: str = "",
) -> Figure:
    """Spectral densities against frequency (Hz, log; the period in s on top), log scale: the
    simulated elevation's against the target wave spectrum (m^2/Hz) in the first panel, then one
    panel per DOF (m^2/Hz or rad^2/Hz), so the wave band and a slow surge peak show side by side.

    ``spectra``: as made by :func:`spardyn.spectra.response_spectra`. ``target``: S(f) over a
    ``frequency`` coordinate, which also sets the upper frequency (1.2 times its last).
    ``predicted``: optionally the frequency-domain response spectra ``|RAO|^2 S`` (frequency,
    dof) to overlay.
    """
    _check_dofs("response_spectra", spectra, dofs)
    band = slice(0.0, 1.2 * float(target["frequency"].max()))
    figure, axes = _figure(len(dofs) + 1, height=2.0 * len(dofs) + 3.2)
    elevation = _positive(spectra["wave_elevation"], band)
    axes[0].plot(elevation["frequency"].values, elevation.values, label="simulated (Welch)", linewidth=1.0, **_style(0))
    wave = _positive(target, band)
    axes[0].plot(wave["frequency"].values, wave.values, label="target", linewidth=1.0, **_style(1))
    axes[0].set_ylabel("wave (m^2/Hz)")
    axes[0].legend(fontsize="small")
    for panel, dof in zip(axes[1:], dofs, strict=True):
        response = _positive(spectra["displacement"].sel(dof=dof), band)
        panel.plot(response["frequency"].values, response.values, label="simulated (Welch)", linewidth=1.0, **_style(0))
        if predicted is not None:
            line = _positive(predicted.sel(dof=dof), band)
            panel.plot(line["frequency"].values, line.values, label="|RAO|^2 S", linewidth=1.0, **_style(1))
        panel.set_ylabel(f"{dof} ({_UNITS.get(dof, '')}^2/Hz)")
    for panel in axes:
        panel.set_xscale("log")
        panel.set_yscale("log")
        _clip_decades(panel)
        panel.grid(True, which="major", alpha=0.3)
    if predicted is not None:
        axes[1].legend(fontsize="small")
    axes[-1].set_xlabel("frequency (Hz)")
    _period_axis(axes[0])
    axes[0].set_title(_joined(title, "spectral densities"))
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
        panel.plot(
            simulated["frequency"].values, np.abs(simulated.values), ".", markersize=3, label="time domain (H1)", color="C0"
        )
        label = "frequency domain" + (f" (drag: {drag})" if drag else "")
        panel.plot(frequency, np.abs(rao.sel(dof=dof).values), label=label, linewidth=1.0, **_style(1))
        panel.set_ylabel(f"|{dof}| ({_UNITS.get(dof, '')}/m)")
        panel.grid(True, alpha=0.3)
    axes[0].legend(fontsize="small")
    axes[-1].set_xlabel("frequency (Hz)")
    _period_axis(axes[0])
    axes[0].set_title(_joined(title, "RAO per metre of wave amplitude"))
    _save(figure, path)
    return figure
