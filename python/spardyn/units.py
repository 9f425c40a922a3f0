"""Units of the case keys and of the outputs, in one place, in the UDUNITS form CF-1.10 asks for
(``m``, ``rad``, ``m/s``, ``m^2/Hz``, ``kg m^2``, ``1`` for a pure number): each string parses
in UDUNITS-2, in pint's default registry (pint-xarray) and in cf_xarray's registry alike, so
``ds.pint.quantify()`` reads every variable that has one.

Everything spardyn computes and writes is SI with angles in radians; only the case file gives
angles in degrees (its ``heading``, ``fairlead_angle``, ``headings`` keys), as
docs/case-format.md says. The six DOFs do not share a unit, so a variable over the ``dof``
dimension (``displacement(time, dof)``) carries none itself: its units are those of the ``dof``
coordinate's companion ``dof_unit`` (:func:`dof_units`), and :func:`spardyn.netcdf.by_dof`
splits it into one variable a DOF, each with its own unit.
"""

from __future__ import annotations

import re

from spardyn.dofs import DOFS, UNITS

__all__ = [
    "CASE_KEY_UNITS",
    "CASE_STANDARD_NAMES",
    "case_key_unit",
    "dof_units",
]


def dof_units(per: str = "", power: int = 1) -> list[str]:
    """Each DOF's unit (``m`` or ``rad``) raised to ``power`` and divided by ``per``:
    ``dof_units("s")`` -> velocities, ``dof_units("Hz", 2)`` -> spectral densities,
    ``dof_units("m")`` -> RAOs per metre of wave amplitude."""
    units = [UNITS[dof] + (f"^{power}" if power != 1 else "") for dof in DOFS]
    return [f"{unit}/{per}" if per else unit for unit in units]


_SEGMENT = {
    "length": "m",
    "weight_per_length": "N/m",
    "diameter": "m",
    "effective_area": "m^2",
    "axial_stiffness": "N",
    "maximum_tension": "N",
    "minimum_breaking_load": "N",
}
_POINT = {"mass": "kg", "volume": "m^3"}
_LINE = {
    "heading": "degree",
    "anchor": "m",
    "fairlead": "m",
    "anchor_radius": "m",
    "fairlead_radius": "m",
    "fairlead_above_cg": "m",
    "fairlead_depth": "m",
    "initial_horizontal_force": "N",
    "fairlead_angle": "degree",
}


def _prefixed(prefix: str, units: dict[str, str]) -> dict[str, str]:
    return {f"{prefix}.{key}": unit for key, unit in units.items()}


CASE_KEY_UNITS: dict[str, str] = {
    "site.water_depth": "m",
    "site.water_density": "kg/m^3",
    "site.gravity": "m/s^2",
    "spar.weight": "N",
    "spar.draft": "m",
    "spar.cg_above_keel": "m",
    **_prefixed("spar.inertia", {"roll": "kg m^2", "pitch": "kg m^2", "yaw": "kg m^2"}),
    **_prefixed(
        "spar.sections[]",
        {
            "length": "m",
            "diameter": "m",
            "bottom_diameter": "m",
            "top_diameter": "m",
            "drag_coefficient": "1",
            "inertia_coefficient": "1",
        },
    ),
    "spar.masses[].mass": "kg",
    "spar.masses[].position": "m",
    **_prefixed("spar.masses[].inertia", {"roll": "kg m^2", "pitch": "kg m^2", "yaw": "kg m^2"}),
    **_prefixed("mooring", {key: unit for key, unit in _LINE.items() if key not in ("heading", "anchor", "fairlead")}),
    "mooring.headings": "degree",
    "mooring.youngs_modulus": "Pa",
    "mooring.maximum_strain": "1",
    "mooring.table_spacing": "m",
    "mooring.table_tolerance": "m",
    **_prefixed("mooring.segments[]", _SEGMENT),
    **_prefixed("mooring.points[]", _POINT),
    **_prefixed("mooring.lines[]", _LINE),
    **_prefixed("mooring.lines[].segments[]", _SEGMENT),
    **_prefixed("mooring.lines[].points[]", _POINT),
    "hydrodynamics.drag_coefficient": "1",
    "hydrodynamics.inertia_coefficient": "1",
    "hydrodynamics.strip_count": "1",
    "hydrodynamics.axial_added_mass_coefficient": "1",
    "hydrodynamics.axial_drag_coefficient": "1",
    **_prefixed(
        "waves",
        {
            "height": "m",
            "period": "s",
            "heading": "degree",
            "significant_height": "m",
            "peak_period": "s",
            "gamma": "1",
            "seed": "1",
            "component_count": "1",
            "frequency_min": "Hz",
            "frequency_max": "Hz",
            "spreading_exponent": "1",
            "direction_count": "1",
            "frequencies": "Hz",
            "densities": "m^2/Hz",
        },
    ),
    **_prefixed("current", {"speed": "m/s", "heading": "degree", "exponent": "1"}),
    "damping.ratio": "1",
    "damping.rayleigh_periods": "s",
    **_prefixed(
        "simulation",
        {
            "time_step": "s",
            "duration": "s",
            "ramp_duration": "s",
            "tolerance": "1",
            "maximum_iterations": "1",
            "tangent_interval": "1",
            "output_window": "s",
            "record_interval": "1",
        },
    ),
}
"""The UDUNITS unit of every numeric case key with one unit, by its :func:`schema_keys` name
(``spar.sections[].length``); angles in degrees, as the case file gives them. Keys whose entries
mix units (``spar.additional_stiffness``, ``simulation.initial_displacement``: m and degree) and
keys that are not numbers (strings, booleans) have none."""

CASE_STANDARD_NAMES: dict[str, str] = {
    "site.water_depth": "sea_floor_depth_below_sea_surface",
    "site.water_density": "sea_water_density",
    "waves.significant_height": "sea_surface_wave_significant_height",
    "waves.peak_period": "sea_surface_wave_period_at_variance_spectral_density_maximum",
    "current.speed": "sea_water_speed",
}
"""The CF standard name of the case keys that have one (CF standard name table v79, the one of
CF-1.10)."""

_INDEX = re.compile(r"\[\d+\]")


def case_key_unit(path: str) -> str | None:
    """The unit of a dotted case key as an override or a sweep names it
    (``mooring.segments[1].length`` -> ``m``), ``None`` when it has no single unit."""
    return CASE_KEY_UNITS.get(_INDEX.sub("[]", path))
