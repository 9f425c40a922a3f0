"""Simulation results as labelled data, their summary table, and the files a run writes.

A run's time series is one ``xarray.Dataset`` with dimensions ``(time, dof)`` and
``(time, line)``; :func:`write_outputs` saves it as netCDF (the scipy engine, netCDF 3) next to
``summary.json`` and PNG figures.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from spardyn._format import jsonable
from spardyn.dofs import DOFS, UNITS
from spardyn.errors import InputError

__all__ = ["DOFS", "dataset_from_arrays", "sea_state_figures", "summary_table", "write_outputs"]

_UNITS = tuple(UNITS[dof] for dof in DOFS)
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


def _attribute(value: Any) -> Any:
    """An attribute netCDF 3 can store: strings, numbers, 1-D numeric arrays."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (str, int, float, np.number)):
        return value
    if isinstance(value, (list, tuple, np.ndarray)) and all(
        isinstance(item, (int, float, np.number)) and not isinstance(item, bool) for item in value
    ):
        return np.asarray(value)
    return json.dumps(jsonable(value))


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

    attributes: dict[str, Any] = {}
    for key, value in (attrs or {}).items():
        if key == "case" and hasattr(value, "to_toml"):
            attributes.update(case=value.name, case_source=value.source, case_toml=value.to_toml())
        elif value is not None:
            attributes[key] = _attribute(value)

    translation = "m (surge, sway, heave), rad (roll, pitch, yaw)"
    return xr.Dataset(
        data_vars={
            "displacement": (
                ("time", "dof"),
                displacement,
                {"long_name": "displacement of the centre of gravity", "units": translation},
            ),
            "velocity": (
                ("time", "dof"),
                velocity,
                {
                    "long_name": "velocity of the centre of gravity",
                    "units": "m/s (surge, sway, heave), rad/s (roll, pitch, yaw)",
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
            "time": ("time", time, {"long_name": "time", "units": "s"}),
            "dof": ("dof", list(DOFS), {"long_name": "degree of freedom"}),
            "dof_unit": ("dof", list(_UNITS), {"long_name": "unit of the displacement"}),
            "line": ("line", np.arange(fairlead_tension.shape[1], dtype=np.int32), {"long_name": "mooring line index"}),
        },
        attrs=attributes,
    )


def _number(value: Any) -> str:
    if value is None:
        return "-"
    number = float(value)
    return "-" if math.isnan(number) else f"{number:.5g}"


def summary_table(summary: Mapping[str, Mapping[str, Any]]) -> str:
    """A text table of a run's summary: one row a degree of freedom (m or rad), columns max, min,
    mean, amplitude over the output window, max, min over the whole record, then any other
    statistic the summary has."""
    columns = list(_SUMMARY_COLUMNS)
    for statistics in summary.values():  # any further statistics, after the usual ones
        columns += [(key, key.replace("_", " ")) for key in statistics if key not in dict(columns)]
    header = ["dof", "unit", *(title for _, title in columns)]
    order = [dof for dof in DOFS if dof in summary] + [dof for dof in summary if dof not in DOFS]
    rows = [[dof, UNITS.get(dof, ""), *(_number(summary[dof].get(key)) for key, _ in columns)] for dof in order]
    widths = [max(len(row[column]) for row in [header, *rows]) for column in range(len(header))]
    lines = []
    for row in [header, *rows]:
        cells = [row[0].ljust(widths[0]), row[1].ljust(widths[1])]
        cells += [cell.rjust(width) for cell, width in zip(row[2:], widths[2:], strict=True)]
        lines.append("  ".join(cells).rstrip())
    return "\n".join(lines)


def write_outputs(result: Any, out_dir: str | Path, rao_drag: str = "linearized") -> dict[str, Path]:
    """Write a run's files into ``out_dir`` (created if needed) and return them by kind.

    - ``timeseries.nc``: ``result.dataset`` as netCDF 3 (scipy engine);
    - ``summary.json``: ``result.summary``;
    - ``case.toml``: the case, when ``result.case`` is one;
    - ``time_histories.png``: surge, heave and pitch over the whole record, and
      ``time_histories_window.png`` over the output window (when the case gives it);
    - for an irregular sea, over the output window (:func:`sea_state_figures`):
      ``wave_elevation.png``, ``response_spectra.png`` and ``rao.png``, the frequency-domain RAO
      with the drag ``rao_drag`` (``"linearized"`` or ``"none"``).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = {"timeseries": out / "timeseries.nc", "summary": out / "summary.json"}
    result.dataset.to_netcdf(written["timeseries"], engine="scipy")
    written["summary"].write_text(json.dumps(jsonable(result.summary), indent=2) + "\n", encoding="utf-8")

    from spardyn import plots  # matplotlib only when figures are wanted

    case = getattr(result, "case", None)
    window = None
    if case is not None and hasattr(case, "native"):
        written["case"] = case.save(out / "case.toml")
        window = case.native()["simulation"]["output_window"]
    written["time_histories"] = out / "time_histories.png"
    plots.time_histories(result.dataset, written["time_histories"])
    if window is not None:
        written["time_histories_window"] = out / "time_histories_window.png"
        plots.time_histories(result.dataset, written["time_histories_window"], window=window)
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
    written = {name: out_dir / f"{name}.png" for name in ("wave_elevation", "response_spectra", "rao")}
    plots.wave_elevation(result.dataset, written["wave_elevation"], window=(start, end))
    plots.response_spectra(
        computed.welch, computed.target, written["response_spectra"], predicted=computed.predicted, title=case.name
    )
    plots.transfer_functions(computed.transfer_function, computed.rao, written["rao"], title=case.name)
    return written
