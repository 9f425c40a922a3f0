"""Simulation results as labelled data, their summary table, and the files a run writes.

A run's time series is one ``xarray.Dataset`` with dimensions ``(time, dof)`` and
``(time, line)``, with CF-1.10 metadata (docs/outputs.md); :func:`write_outputs` saves it as
netCDF4 (:func:`spardyn.netcdf.write`) next to ``summary.json`` and PNG figures.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn._format import jsonable
from spardyn.dofs import DOFS, UNITS
from spardyn.errors import InputError
from spardyn.units import dof_units

if TYPE_CHECKING:
    import xarray as xr

__all__ = [
    "DOFS",
    "OUTPUT_FILES",
    "dataset_from_arrays",
    "output_files",
    "run_summary",
    "sea_state_figures",
    "summary_table",
    "tension_table",
    "write_outputs",
]

_SUMMARY_COLUMNS = (
    ("max", "max"),
    ("min", "min"),
    ("mean", "mean"),
    ("amplitude", "amplitude"),
    ("record_max", "record max"),
    ("record_min", "record min"),
)


def _array(name: str, value: Any, shape: tuple[int | None, ...]) -> np.ndarray:
    array = np.asarray(value, dtype=float)
    if array.ndim != len(shape) or any(
        want is not None and got != want for got, want in zip(array.shape, shape, strict=True)
    ):
        expected = "(" + ", ".join("any" if want is None else str(want) for want in shape) + ")"
        raise InputError(f"dataset_from_arrays: {name} must have shape {expected}, got {array.shape}")
    return array


def dataset_from_arrays(
    time: Any,
    displacement: Any,
    velocity: Any,
    wave_elevation: Any,
    fairlead_tension: Any,
    iterations: Any,
    attrs: Mapping[str, Any] | None = None,
) -> xr.Dataset:
    """The dataset of one run.

    Parameters
    ----------
    time: (n,) s.
    displacement: (n, 6) surge, sway, heave in m; roll, pitch, yaw in rad.
    velocity: (n, 6) in m/s and rad/s.
    wave_elevation: (n,) m, where the spar's displaced axis meets the surface, ramp included.
    fairlead_tension: (n, lines) N, one column a mooring line.
    iterations: (n,) iterations each time step took.
    attrs: global attributes. ``case`` may be a :class:`spardyn.cases.Case`: it becomes the
        attributes ``case`` (its name), ``case_source`` and ``case_toml`` (its full text).
        Booleans become ``"true"``/``"false"``, tables JSON text (netCDF 3 stores neither).
        The CF-1.10 attributes of :func:`spardyn.netcdf.provenance` (``Conventions``,
        ``source`` with the spardyn version, ``history``, ``references``, ``instruction_set``)
        are added, unless ``attrs`` gives them.

    CF-1.10 metadata (docs/outputs.md): every variable has a ``long_name`` and UDUNITS
    ``units``; ``displacement`` and ``velocity`` have a unit a DOF instead, in the coordinates
    ``dof_unit`` (m, rad) and ``dof_velocity_unit`` (m/s, rad/s) along ``dof``
    (:func:`spardyn.netcdf.by_dof` gives one variable a DOF, each with its unit).

    The core reads the elevation (with stretching) and a coupled run's tensions off each step's
    last load evaluation, at the pose before the step's last correction: within the iteration
    tolerance of the recorded pose (paper-A: the tensions within a relative 3.5e-9, the elevation
    within 1.8e-8 m; 5.2e-6 m in a JONSWAP sea). An uncoupled run solves its lines again at the
    recorded pose.
    """
    time = _array("time", time, (None,))
    n = time.shape[0]
    displacement = _array("displacement", displacement, (n, 6))
    velocity = _array("velocity", velocity, (n, 6))
    wave_elevation = _array("wave_elevation", wave_elevation, (n,))
    fairlead_tension = _array("fairlead_tension", fairlead_tension, (n, None))
    iterations = np.asarray(iterations)
    if iterations.shape != (n,):
        raise InputError(f"dataset_from_arrays: iterations must have shape ({n},), got {iterations.shape}")

    from spardyn.netcdf import attributes_of, provenance

    given: dict[str, Any] = {}
    for key, value in (attrs or {}).items():
        if key == "case" and hasattr(value, "to_toml"):
            given.update(case=value.name, case_source=value.source, case_toml=value.to_toml())
        else:
            given[key] = value
    case_name = str(given.get("case", "a run"))
    attributes = {
        "title": f"spardyn time histories of {case_name}",
        **provenance(f"simulate({case_name})"),
        **attributes_of(given),
    }

    import xarray as xr  # here, not at the top: the CLI starts without xarray

    return xr.Dataset(
        data_vars={
            "displacement": (
                ("time", "dof"),
                displacement,
                {
                    "long_name": "displacement of the centre of gravity",
                    "comment": "units by DOF in the coordinate dof_unit: m (surge, sway, heave), rad (roll, pitch, yaw)",
                },
            ),
            "velocity": (
                ("time", "dof"),
                velocity,
                {
                    "long_name": "velocity of the centre of gravity",
                    "comment": "units by DOF in the coordinate dof_velocity_unit: m/s (surge, sway, heave), "
                    "rad/s (roll, pitch, yaw)",
                },
            ),
            "wave_elevation": (("time",), wave_elevation, {"long_name": "wave elevation", "units": "m"}),
            "fairlead_tension": (
                ("time", "line"),
                fairlead_tension,
                {"long_name": "line tension at the fairlead", "units": "N"},
            ),
            # int32: netCDF 3 has no 64-bit integers.
            "iterations": (
                ("time",),
                iterations.astype(np.int32),
                {"long_name": "iterations of the time step", "units": "1"},
            ),
        },
        coords={
            "time": ("time", time, {"standard_name": "time", "long_name": "time from the start", "units": "s", "axis": "T"}),
            "dof": ("dof", list(DOFS), {"long_name": "degree of freedom at the centre of gravity"}),
            "dof_unit": ("dof", dof_units(), {"long_name": "UDUNITS unit of the displacement of each DOF"}),
            "dof_velocity_unit": ("dof", dof_units("s"), {"long_name": "UDUNITS unit of the velocity of each DOF"}),
            "line": ("line", np.arange(fairlead_tension.shape[1], dtype=np.int32), {"long_name": "mooring line index"}),
        },
        attrs=attributes,
    )


def _number(value: Any) -> str:
    if value is None:
        return "-"
    number = float(value)
    return "-" if math.isnan(number) else f"{number:.6g}"  # six significant digits, as every message


_ANGLE_FREE = ("tz", "upcrossings")  # statistics that are not in the response's unit


def summary_table(summary: Mapping[str, Mapping[str, Any]], *, degrees: bool = False) -> str:
    """A text table of a run's summary: one row a degree of freedom (m or rad; the rotations in
    degrees with ``degrees``), columns max, min, mean, amplitude over the output window, max,
    min over the whole record, then any other statistic the summary has (``tz`` in s,
    ``upcrossings`` a count)."""
    columns = list(_SUMMARY_COLUMNS)
    for statistics in summary.values():  # any further statistics, after the usual ones
        columns += [(key, key.replace("_", " ")) for key in statistics if key not in dict(columns)]
    header = ["dof", "unit", *(title for _, title in columns)]
    order = [dof for dof in DOFS if dof in summary] + [dof for dof in summary if dof not in DOFS]
    rows = []
    for dof in order:
        unit = UNITS.get(dof, "")
        scale = 1.0
        if degrees and unit == "rad":
            unit, scale = "deg", 180.0 / math.pi
        cells = []
        for key, _ in columns:
            value = summary[dof].get(key)
            factor = 1.0 if key in _ANGLE_FREE or value is None else scale
            cells.append(_number(None if value is None else float(value) * factor))
        rows.append([dof, unit, *cells])
    widths = [max(len(row[column]) for row in [header, *rows]) for column in range(len(header))]
    lines = []
    for row in [header, *rows]:
        cells = [row[0].ljust(widths[0]), row[1].ljust(widths[1])]
        cells += [cell.rjust(width) for cell, width in zip(row[2:], widths[2:], strict=True)]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines)


def run_summary(result: Any) -> dict[str, Any]:
    """What ``run --json`` prints and ``summary.json`` holds: each DOF's statistics
    (``result.summary``) beside ``tensions`` and ``wave_elevation`` (``result.statistics``) and
    ``instruction_set``, the hot loops' build that ran (the dataset's attribute)."""
    summary = {**result.summary, **getattr(result, "statistics", {})}
    dataset = getattr(result, "dataset", None)
    if dataset is not None and "instruction_set" in dataset.attrs:
        summary["instruction_set"] = str(dataset.attrs["instruction_set"])
    return summary


_TENSION_COLUMNS = ("mean", "std", "max", "min", "mpm", "tz", "upcrossings")


def tension_table(tensions: Mapping[str, Mapping[str, Any]]) -> str:
    """A text table of each line's fairlead and anchor tension over the output window (kN; ``tz``
    in s, ``upcrossings`` a count)."""
    header = ["line", "end", *_TENSION_COLUMNS]
    rows = []
    for line, statistics in tensions.items():
        for end, values in (("fairlead", statistics), ("anchor", statistics.get("anchor", {}))):
            cells = []
            for key in _TENSION_COLUMNS:
                value = values.get(key)
                scale = 1e-3 if key not in ("tz", "upcrossings") and value is not None else 1.0
                cells.append(_number(None if value is None else float(value) * scale))
            rows.append([line, end, *cells])
    widths = [max(len(row[column]) for row in [header, *rows]) for column in range(len(header))]
    return "\n".join(
        "  ".join([row[0].ljust(widths[0]), row[1].ljust(widths[1])] + [c.rjust(w) for c, w in zip(row[2:], widths[2:], strict=True)]).rstrip()
        for row in [header, *rows]
    )


OUTPUT_FILES = (
    "timeseries.nc",
    "summary.json",
    "case.toml",
    "time_histories.png",
    "time_histories_window.png",
    "tension_histories.png",
    "wave_elevation.png",
    "response_spectra.png",
    "rao.png",
)
"""Every file :func:`write_outputs` may write."""


def output_files(case: Any) -> list[str]:
    """The files :func:`write_outputs` writes for a run of ``case`` (a :class:`Case`, or
    ``None`` for a result without one), known before the run."""
    if case is None or not hasattr(case, "native"):
        return ["timeseries.nc", "summary.json", "time_histories.png", "tension_histories.png"]
    names = list(OUTPUT_FILES[:6])
    if case.get("waves.kind") != "regular":
        names += OUTPUT_FILES[6:]
    return names


def wave_period(case: Any) -> float:
    """The sea's period (s): a regular wave's ``waves.period``, an irregular sea's
    ``waves.peak_period``, a table's period at its largest density."""
    kind = case.get("waves.kind")
    if kind == "regular":
        return float(case.get("waves.period"))
    if kind == "table":
        frequencies, densities = np.asarray(case.get("waves.frequencies")), np.asarray(case.get("waves.densities"))
        return float(1.0 / frequencies[int(np.argmax(densities))])
    return float(case.get("waves.peak_period"))


def write_outputs(
    result: Any,
    out_dir: str | Path,
    rao_drag: str = "linearized",
    *,
    netcdf_format: str = "NETCDF4",
    history: str | None = None,
) -> dict[str, Path]:
    """Write a run's files into ``out_dir`` (created if needed) and return them by kind.

    - ``timeseries.nc``: ``result.dataset`` as ``netcdf_format`` (:func:`spardyn.netcdf.write`:
      netCDF4 compressed, or ``"NETCDF3_64BIT"``), ``history`` (the command line) added to its
      ``history`` attribute;
    - ``summary.json``: :func:`run_summary` (what ``run --json`` prints);
    - ``case.toml``: the case, when ``result.case`` is one;
    - ``time_histories.png``: surge, heave and pitch over the whole record;
      ``tension_histories.png``: each line's fairlead tension over the whole record;
    - ``time_histories_window.png`` (when the case gives the output window): surge, heave and
      pitch over the output window beside its last four wave periods
      (:func:`spardyn.plots.steady_state`);
    - for an irregular sea, over the output window (:func:`sea_state_figures`):
      ``wave_elevation.png``, ``response_spectra.png`` and ``rao.png``, the frequency-domain RAO
      with the drag ``rao_drag`` (``"linearized"`` or ``"none"``).

    Each file is written under a temporary name and renamed (:func:`spardyn.outputs.replacing`):
    it is complete, or the earlier one is left. :func:`output_files` names them beforehand.
    """
    from spardyn.outputs import replacing

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = {"timeseries": out / "timeseries.nc", "summary": out / "summary.json"}
    from spardyn import netcdf

    netcdf.write(result.dataset, written["timeseries"], format=netcdf_format, history=history)
    with replacing(written["summary"]) as partial:
        partial.write_text(json.dumps(jsonable(run_summary(result)), indent=2) + "\n", encoding="utf-8")

    from spardyn import plots  # matplotlib only when figures are wanted

    case = getattr(result, "case", None)
    window = None
    if case is not None and hasattr(case, "native"):
        written["case"] = out / "case.toml"
        with replacing(written["case"]) as partial:
            case.save(partial)
        window = case.native()["simulation"]["output_window"]
    written["time_histories"] = out / "time_histories.png"
    with replacing(written["time_histories"]) as partial:
        plots.time_histories(result.dataset, partial)
    written["tension_histories"] = out / "tension_histories.png"
    with replacing(written["tension_histories"]) as partial:
        plots.tension_histories(result.dataset, partial)
    if window is not None:
        written["time_histories_window"] = out / "time_histories_window.png"
        with replacing(written["time_histories_window"]) as partial:
            plots.steady_state(result.dataset, window, wave_period(case), partial)
        if case is not None and case.get("waves.kind") != "regular":
            written.update(sea_state_figures(result, out, window, rao_drag))
    return written


def sea_state_figures(result: Any, out_dir: Path, window: Any, rao_drag: str = "linearized") -> dict[str, Path]:
    """The figures of an irregular run over ``window = (t0, t1)`` s, written into ``out_dir``:

    - ``wave_elevation.png``: the elevation at the spar;
    - ``response_spectra.png``: Welch spectra of the elevation against the target S(f), and of
      surge, heave and pitch against the frequency-domain ``|RAO|^2 S``;
    - ``rao.png``: the run's H1 transfer function against the frequency-domain RAO with the drag
      ``rao_drag``.

    The spectra are computed by :func:`spardyn.spectra.sea_state_spectra` (Welch segments a
    quarter of the window, at most 1200 s; the frequencies those the sea's components span) and
    drawn by :mod:`spardyn.plots`.
    """
    from spardyn import plots, spectra

    case = result.case
    start, end = float(window[0]), float(window[1])
    computed = spectra.sea_state_spectra(result.dataset, case, (start, end), rao_drag)
    from spardyn.outputs import replacing

    written = {name: out_dir / f"{name}.png" for name in ("wave_elevation", "response_spectra", "rao")}
    with replacing(written["wave_elevation"]) as partial:
        plots.wave_elevation(result.dataset, partial, window=(start, end))
    with replacing(written["response_spectra"]) as partial:
        plots.response_spectra(
            computed.welch, computed.target, partial, predicted=computed.predicted, title=case.name
        )
    with replacing(written["rao"]) as partial:
        plots.transfer_functions(computed.transfer_function, computed.rao, partial, title=case.name)
    return written
