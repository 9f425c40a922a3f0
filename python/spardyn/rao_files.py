"""The RAO on disk: netCDF (CF-1.10), CSV, and the WAMIT ``.4`` table OpenFAST tooling reads.

:func:`spardyn.rao` returns a complex ``DataArray`` (frequency, dof), per metre of wave
amplitude: the response to the elevation ``a cos(omega t)`` at the origin is
``x(t) = Re(a X e^{i omega t})`` (m for surge, sway, heave; rad for roll, pitch, yaw). netCDF
has no complex numbers, so :func:`rao_dataset` stores it as

- ``rao_real``, ``rao_imag``: ``Re X`` and ``Im X``;
- ``rao_amplitude``: ``|X|``; ``rao_phase``: ``arg X`` in rad, in (-pi, pi], the response's
  phase lead over the wave crest at the origin;

each over (frequency, dof), with ``dof_unit`` (``m/m``, ``rad/m``) along ``dof`` and
``period = 1 / frequency`` (s) beside ``frequency`` (Hz). :func:`load_rao` gives the complex
``DataArray`` back, bit for bit.

The WAMIT ``.4`` table (:func:`write_wamit4`; the ``.4`` file of WAMIT's manual, section 4.4,
dimensional with ``ULEN = 1 m``) has one row a period, heading and mode::

    PER  BETA  I  MOD  PHA  RE  IM

``PER`` the wave period (s), ``BETA`` the direction the waves travel (deg, from +x towards +y:
``waves.heading``), ``I`` the mode 1-6 (surge, sway, heave, roll, pitch, yaw), ``MOD = |X|``,
``PHA = arg X`` in degrees, ``RE``, ``IM``; translations in m/m, rotations in rad/m. Rows go
by decreasing period, as WAMIT writes them.
"""

from __future__ import annotations

import csv
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from spardyn.dofs import DOFS, TRANSLATIONS
from spardyn.units import dof_units

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["load_rao", "rao_dataset", "rao_table", "save_rao", "write_rao_csv", "write_wamit4"]

_PARTS = ("rao_real", "rao_imag", "rao_amplitude", "rao_phase")


def rao_dataset(rao: xr.DataArray, case: Any = None) -> xr.Dataset:
    """The complex ``rao`` (:func:`spardyn.rao`) as a CF-1.10 dataset (module docstring);
    ``case`` (a :class:`spardyn.cases.Case`) adds its name, TOML and wave heading."""
    import xarray as xr

    from spardyn.netcdf import provenance

    values = np.asarray(rao.values)
    frequency = np.asarray(rao["frequency"].values, dtype=float)
    comment = "units by DOF in the coordinate dof_unit: m/m (surge, sway, heave), rad/m (roll, pitch, yaw)"
    per_dof = {"comment": comment}
    name = getattr(case, "name", None) or str(rao.attrs.get("case", "a case"))
    attrs: dict[str, Any] = {
        "title": f"spardyn RAO of {name}",
        **provenance(f"rao({name}, drag={rao.attrs.get('drag', 'linearized')})"),
        "drag": str(rao.attrs.get("drag", "linearized")),
        "phase_convention": "x(t) = Re(a X exp(i omega t)) for the elevation a cos(omega t) at the origin",
    }
    if case is not None and hasattr(case, "to_toml"):
        attrs.update(
            case=case.name,
            case_source=str(case.source),
            case_toml=case.to_toml(),
            wave_heading=float(case.get("waves.heading")),
        )
    dims = ("frequency", "dof")
    return xr.Dataset(
        {
            "rao_real": (dims, values.real.copy(), {"long_name": "real part of the RAO", **per_dof}),
            "rao_imag": (dims, values.imag.copy(), {"long_name": "imaginary part of the RAO", **per_dof}),
            "rao_amplitude": (dims, np.abs(values), {"long_name": "amplitude of the RAO", **per_dof}),
            "rao_phase": (
                dims,
                np.angle(values),
                {"long_name": "phase of the response ahead of the wave crest at the origin", "units": "rad"},
            ),
        },
        coords={
            "frequency": ("frequency", frequency, {"long_name": "wave frequency", "units": "Hz"}),
            "period": ("frequency", 1.0 / frequency, {"long_name": "wave period", "units": "s"}),
            "dof": ("dof", list(DOFS), {"long_name": "degree of freedom at the centre of gravity"}),
            "dof_unit": ("dof", dof_units("m"), {"long_name": "UDUNITS unit of the RAO of each DOF"}),
        },
        attrs=attrs,
    )


def save_rao(
    rao: xr.DataArray,
    path: str | os.PathLike[str],
    case: Any = None,
    *,
    format: str = "NETCDF4",
    history: str | None = None,
) -> Path:
    """Write ``rao`` as netCDF (:func:`rao_dataset`, :func:`spardyn.netcdf.write`)."""
    from spardyn import netcdf

    return netcdf.write(rao_dataset(rao, case), path, format=format, history=history)


def load_rao(path: str | os.PathLike[str]) -> xr.DataArray:
    """The complex RAO of a file :func:`save_rao` wrote, as :func:`spardyn.rao` returns it
    (``attrs``: the file's ``drag``)."""
    import xarray as xr

    from spardyn import netcdf
    from spardyn.errors import InputError

    dataset = netcdf.open_dataset(path)
    missing = [name for name in ("rao_real", "rao_imag") if name not in dataset]
    if missing:
        raise InputError(f"{path}: not an RAO file: no variable {', '.join(missing)}")
    values = dataset["rao_real"].values + 1j * dataset["rao_imag"].values
    return xr.DataArray(
        values,
        dims=("frequency", "dof"),
        coords={"frequency": ("frequency", dataset["frequency"].values, {"units": "Hz"}), "dof": list(DOFS)},
        name="rao",
        attrs={"drag": str(dataset.attrs.get("drag", ""))},
    )


def _rotation_scale(dof: str, degrees: bool) -> float:
    return 1.0 if dof in TRANSLATIONS or not degrees else 180.0 / math.pi


def _columns(rao: xr.DataArray, degrees: bool) -> tuple[list[str], list[np.ndarray]]:
    """The CSV's columns: period, frequency, then each DOF's amplitude and phase."""
    frequency = np.asarray(rao["frequency"].values, dtype=float)
    names, columns = ["period_s", "frequency_Hz"], [1.0 / frequency, frequency]
    angle = "deg" if degrees else "rad"
    for dof in DOFS:
        values = np.asarray(rao.sel(dof=dof).values)
        unit = "m_per_m" if dof in TRANSLATIONS else f"{angle}_per_m"
        names += [f"{dof}_amplitude_{unit}", f"{dof}_phase_{angle}"]
        phase = np.angle(values)
        columns += [np.abs(values) * _rotation_scale(dof, degrees), np.degrees(phase) if degrees else phase]
    return names, columns


def write_rao_csv(rao: xr.DataArray, path: str | os.PathLike[str], *, degrees: bool = False) -> Path:
    """Write ``rao`` as CSV, one row a frequency: ``period_s``, ``frequency_Hz``, then for each
    DOF ``{dof}_amplitude_{unit}`` (m/m; rad/m or, with ``degrees``, deg/m) and
    ``{dof}_phase_{rad|deg}``; atomically."""
    from spardyn.outputs import replacing

    names, columns = _columns(rao, degrees)
    path = Path(path)
    with replacing(path) as partial, partial.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(names)
        for row in zip(*columns, strict=True):
            writer.writerow([repr(float(value)) for value in row])
    return path


def write_wamit4(rao: xr.DataArray, path: str | os.PathLike[str], heading: float = 0.0) -> Path:
    """Write ``rao`` as a WAMIT ``.4`` table (module docstring) for waves travelling along
    ``heading`` (deg); atomically."""
    from spardyn.outputs import replacing

    frequency = np.asarray(rao["frequency"].values, dtype=float)
    lines = []
    for index in np.argsort(frequency, kind="stable"):
        period = 1.0 / frequency[index]
        for mode, dof in enumerate(DOFS, start=1):
            value = complex(rao.sel(dof=dof).values[index])
            lines.append(
                f"{period:14.6E} {heading:14.6E} {mode:5d} {abs(value):14.6E} "
                f"{math.degrees(math.atan2(value.imag, value.real)):14.6E} {value.real:14.6E} {value.imag:14.6E}"
            )
    path = Path(path)
    with replacing(path) as partial:
        partial.write_text("\n".join(lines) + "\n", encoding="ascii")
    return path


def rao_table(rao: xr.DataArray, *, degrees: bool = False) -> str:
    """The text ``spardyn rao`` prints: one row a period (decreasing), each DOF's amplitude
    (m/m; rad/m or deg/m) and phase (rad or deg)."""
    _, columns = _columns(rao, degrees)
    angle = "deg" if degrees else "rad"
    header = ["period (s)", "freq (Hz)"]
    for dof in DOFS:
        unit = "m/m" if dof in TRANSLATIONS else f"{angle}/m"
        header += [f"{dof} ({unit})", f"phase ({angle})"]
    order = np.argsort(columns[1], kind="stable")
    rows = [[f"{column[index]:.5g}" for column in columns] for index in order]
    widths = [max(len(row[column]) for row in [header, *rows]) for column in range(len(header))]
    return "\n".join("  ".join(cell.rjust(width) for cell, width in zip(row, widths, strict=True)) for row in [header, *rows])
