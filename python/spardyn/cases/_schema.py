"""The case file's schema: tables of fields, in file order, and the validation of a table
against it (types, required and unknown keys). The values' ranges are the core's
(``spardyn._native.check_case``, the ranges listed by ``spardyn._native.case_ranges``): a field
here checks its type alone, but for ``minimum_breaking_load``, a key of the design checks the
core never reads."""

from __future__ import annotations

import copy
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from spardyn.cases._fields import (
    _boolean,
    _choice,
    _FieldError,
    _format_path,
    _integer,
    _Invalid,
    _join,
    _KeyPath,
    _kind,
    _matrix6,
    _number,
    _numbers,
    _string,
    _table_name,
)

_REQUIRED = object()  # no default: the key must be given
_ABSENT = object()  # optional, no default: left out of ``Case.data``


@dataclass(frozen=True)
class _Field:
    check: Callable[[Any], Any]
    default: Any = _REQUIRED


@dataclass(frozen=True)
class _Table:
    fields: Mapping[str, _Field | _Table | _Tables | _StringOrTable | _Tagged]


@dataclass(frozen=True)
class _Tables:
    """An array of tables with at least ``min_length`` entries; ``required=False``: it may be
    left out (and is then absent from ``Case.data``)."""

    table: _Table
    min_length: int = 1
    required: bool = True


@dataclass(frozen=True)
class _StringOrTable:
    """One of a few strings, or a table (``spar.inertia``)."""

    strings: tuple[str, ...]
    table: _Table
    default: Any = _REQUIRED


@dataclass(frozen=True)
class _Tagged:
    """A table whose keys depend on its ``tag`` key (``[waves]`` by ``kind``)."""

    tag: str
    default: str
    variants: Mapping[str, _Table] = field(default_factory=dict)


_finite = _number()
# A whole number the core holds unsigned (64 bits): its range, where it has one of its own, is
# the core's (``spardyn._native.check_case``).
_COUNT = _integer(ge=0, le=2**64 - 1)

_SECTION = _Table(
    {
        "length": _Field(_finite),
        "diameter": _Field(_finite, _ABSENT),
        "bottom_diameter": _Field(_finite, _ABSENT),
        "top_diameter": _Field(_finite, _ABSENT),
        "drag_coefficient": _Field(_finite, _ABSENT),
        "inertia_coefficient": _Field(_finite, _ABSENT),
    }
)

_SEGMENT = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "length": _Field(_finite, _ABSENT),
        "weight_per_length": _Field(_finite),
        "diameter": _Field(_finite),
        "effective_area": _Field(_finite, _ABSENT),
        "axial_stiffness": _Field(_finite, _ABSENT),
        "maximum_tension": _Field(_finite, _ABSENT),
        # The ULS check's strength (spardyn.design.utilisation); not read by the core.
        "minimum_breaking_load": _Field(_number(gt=0.0), _ABSENT),
    }
)

# A lumped mass ([[spar.masses]]): its CG in the body frame from the still-water level on the
# axis at the zero pose, its inertia about its own CG.
_MASS = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "mass": _Field(_finite),
        "position": _Field(_numbers(_finite, length=3, what="an array [x, y, z] of three coordinates (m)")),
        "inertia": _Table(
            {"roll": _Field(_finite, 0.0), "pitch": _Field(_finite, 0.0), "yaw": _Field(_finite, 0.0)}
        ),
    }
)

_POINT = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "after": _Field(_string(nonempty=True)),
        "mass": _Field(_finite, 0.0),
        "volume": _Field(_finite, 0.0),
    }
)

_ANGLE_FROM = _choice("horizontal", "vertical")

# A line's own keys ([[mooring.lines]]): each overrides [mooring]'s (docs/case-format.md).
_LINE = _Table(
    {
        "heading": _Field(_finite, _ABSENT),
        "anchor": _Field(_numbers(_finite, length=2, what="an array [x, y] of two coordinates (m)"), _ABSENT),
        "fairlead": _Field(_numbers(_finite, length=3, what="an array [x, y, z] of three coordinates (m)"), _ABSENT),
        "anchor_radius": _Field(_finite, _ABSENT),
        "fairlead_radius": _Field(_finite, _ABSENT),
        "fairlead_above_cg": _Field(_finite, _ABSENT),
        "fairlead_depth": _Field(_finite, _ABSENT),
        "initial_horizontal_force": _Field(_finite, _ABSENT),
        "fairlead_angle": _Field(_finite, _ABSENT),
        "fairlead_angle_from": _Field(_ANGLE_FROM, _ABSENT),
        "segments": _Tables(_SEGMENT, required=False),
        "points": _Tables(_POINT, required=False),
    }
)

_ZEROS6 = [[0.0] * 6 for _ in range(6)]

# Wave kinds: each is a table of its own keys besides ``kind``. Adding a kind is adding an entry
# here (and teaching the core to read it).
def _irregular(spectrum: Mapping[str, _Field]) -> _Table:
    """The keys of an irregular kind: its spectrum's, then the discretization's."""
    return _Table(
        {
            **spectrum,
            "heading": _Field(_finite, 0.0),
            "seed": _Field(_COUNT, 0),
            "component_count": _Field(_COUNT, 200),
            "discretization": _Field(_choice("equal_frequency", "equal_energy"), "equal_frequency"),
            "frequency_min": _Field(_finite, _ABSENT),
            "frequency_max": _Field(_finite, _ABSENT),
            "spreading_exponent": _Field(_finite, _ABSENT),
            "direction_count": _Field(_COUNT, 1),
        }
    )


_PARAMETRIC = {"significant_height": _Field(_finite), "peak_period": _Field(_finite)}

_WAVE_KINDS = {
    "regular": _Table(
        {
            "height": _Field(_finite),
            "period": _Field(_finite),
            "heading": _Field(_finite, 0.0),
        }
    ),
    "jonswap": _irregular({**_PARAMETRIC, "gamma": _Field(_finite, 3.3)}),
    "pierson_moskowitz": _irregular(_PARAMETRIC),
    "table": _irregular(
        {
            "frequencies": _Field(_numbers(_finite, min_length=2, what="an array of at least two frequencies")),
            "densities": _Field(_numbers(_finite, min_length=2, what="an array of at least two densities")),
        }
    ),
}

_SCHEMA = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "description": _Field(_string(), ""),
        "site": _Table(
            {
                "water_depth": _Field(_finite),
                "water_density": _Field(_finite, 1025.0),
                "gravity": _Field(_finite, 9.81),
            }
        ),
        "spar": _Table(
            {
                "weight": _Field(_finite),
                "draft": _Field(_finite),
                "cg_above_keel": _Field(_finite),
                "inertia": _StringOrTable(
                    ("solid_cylinder",),
                    _Table({"roll": _Field(_finite), "pitch": _Field(_finite), "yaw": _Field(_finite)}),
                    "solid_cylinder",
                ),
                "imbalance": _Field(_choice("sink", "ballast"), "sink"),
                "additional_stiffness": _Field(_matrix6, _ZEROS6),
                "additional_damping": _Field(_matrix6, _ZEROS6),
                "additional_about": _Field(_choice("cg", "reference_point"), "cg"),
                "sections": _Tables(_SECTION),
                "masses": _Tables(_MASS, required=False),
            }
        ),
        "mooring": _Table(
            {
                "initial_horizontal_force": _Field(_finite, _ABSENT),
                "fairlead_angle": _Field(_finite, _ABSENT),
                "fairlead_angle_from": _Field(_ANGLE_FROM, "horizontal"),
                "headings": _Field(_numbers(_finite, min_length=1, what="a non-empty array of numbers"), _ABSENT),
                "fairlead_radius": _Field(_finite, _ABSENT),
                "fairlead_above_cg": _Field(_finite, _ABSENT),
                "fairlead_depth": _Field(_finite, _ABSENT),
                "anchor_radius": _Field(_finite, _ABSENT),
                "youngs_modulus": _Field(_finite, 2.0e11),
                "maximum_strain": _Field(_finite, 0.02),
                "model": _Field(_choice("exact", "paper"), "exact"),
                "stretch": _Field(_choice("exact", "paper"), "exact"),
                "evaluation": _Field(_choice("table", "solve"), "table"),
                "table_spacing": _Field(_finite, 0.5),
                "table_tolerance": _Field(_finite, 1e-6),
                "segments": _Tables(_SEGMENT, required=False),
                "points": _Tables(_POINT, required=False),
                "lines": _Tables(_LINE, required=False),
            }
        ),
        "hydrodynamics": _Table(
            {
                "drag_coefficient": _Field(_finite, 1.0),
                "inertia_coefficient": _Field(_finite, 2.0),
                "stretching": _Field(_choice("wheeler", "none", "extrapolation"), "wheeler"),
                "heave_added_mass": _Field(_choice("keel_disk", "none", "lateral", "ends"), "keel_disk"),
                "strip_count": _Field(_COUNT, 22),
                "axial_added_mass_coefficient": _Field(_finite, _ABSENT),
                "axial_drag_coefficient": _Field(_finite, 0.0),
            }
        ),
        "waves": _Tagged("kind", "regular", _WAVE_KINDS),
        "current": _Table(
            {
                "speed": _Field(_finite, 0.0),
                "heading": _Field(_finite, 0.0),
                "profile": _Field(_choice("uniform", "power_law"), "uniform"),
                "exponent": _Field(_finite, 1.0 / 7.0),
            }
        ),
        "damping": _Table(
            {
                "ratio": _Field(_finite, 0.05),
                "form": _Field(_choice("modal", "rayleigh"), "modal"),
                "rayleigh_periods": _Field(
                    _numbers(_finite, length=2, what="an array [T1, T2] of two periods"), _ABSENT
                ),
            }
        ),
        "stiffness": _Table({"coupled": _Field(_boolean, True)}),
        "simulation": _Table(
            {
                "time_step": _Field(_finite),
                "duration": _Field(_finite),
                "start": _Field(_choice("ramp", "abrupt"), "ramp"),
                "ramp_duration": _Field(_finite, _ABSENT),
                "tolerance": _Field(_finite, 1.0e-4),
                "maximum_iterations": _Field(_COUNT, 30),
                "iteration": _Field(_choice("newton", "paper"), "newton"),
                "tangent_interval": _Field(_COUNT, 20),
                "initial_position": _Field(_choice("equilibrium", "design"), "equilibrium"),
                "initial_displacement": _Field(_numbers(_finite, length=6, what="an array of six numbers"), [0.0] * 6),
                "initial_velocity": _Field(_numbers(_finite, length=6, what="an array of six numbers"), [0.0] * 6),
                "output_window": _Field(_numbers(_finite, length=2, what="an array [t0, t1] of two times"), _ABSENT),
                "record_interval": _Field(_COUNT, 1),
            }
        ),
    }
)


def schema_keys() -> list[str]:
    """Every key a case file may have, as dotted names in file order; keys of an array of
    tables are written ``spar.sections[].length``, of each wave kind ``waves.height``."""

    def walk(node: Any, prefix: str) -> list[str]:
        if isinstance(node, _Tables):
            return walk(node.table, f"{prefix}[]")
        if isinstance(node, _StringOrTable):
            return [prefix, *walk(node.table, prefix)]
        if isinstance(node, _Tagged):
            keys = [f"{prefix}.{node.tag}"]
            for variant in node.variants.values():
                keys += [key for key in walk(variant, prefix) if key not in keys]
            return keys
        if isinstance(node, _Table):
            keys = []
            for key, child in node.fields.items():
                keys += walk(child, f"{prefix}.{key}" if prefix else key)
            return keys
        return [prefix]

    return ["extends", *walk(_SCHEMA, "")]


def _validate_table(spec: _Table, raw: Any, path: _KeyPath) -> dict[str, Any]:
    if not isinstance(raw, Mapping):
        raise _FieldError(path, f"must be a table, got {_kind(raw)}")
    for key in raw:
        if key not in spec.fields:
            valid = ", ".join(spec.fields)
            raise _FieldError(_join(path, key), f"unknown key; valid keys of {_table_name(path)}: {valid}")
    out: dict[str, Any] = {}
    for key, node in spec.fields.items():
        here = _join(path, key)
        if key in raw:
            out[key] = _validate_node(node, raw[key], here)
        elif isinstance(node, (_Table, _Tagged)):
            out[key] = _validate_node(node, {}, here)  # a missing table: its defaults, if it has them
        elif isinstance(node, _Tables):
            if node.required:
                raise _FieldError(here, "required key missing")
        elif node.default is _REQUIRED:
            raise _FieldError(here, "required key missing")
        elif node.default is not _ABSENT:
            out[key] = copy.deepcopy(node.default)
    return out


def _validate_node(node: Any, value: Any, path: _KeyPath) -> Any:
    if isinstance(node, _Table):
        return _validate_table(node, value, path)
    if isinstance(node, _Tables):
        if isinstance(value, Mapping) or not isinstance(value, (list, tuple)):
            raise _FieldError(path, f"must be an array of tables ([[{_format_path(path)}]]), got {_kind(value)}")
        if len(value) < node.min_length:
            raise _FieldError(path, f"needs at least {node.min_length} entry, got {len(value)}")
        return [_validate_table(node.table, item, _join(path, index)) for index, item in enumerate(value)]
    if isinstance(node, _StringOrTable):
        if isinstance(value, Mapping):
            return _validate_table(node.table, value, path)
        if isinstance(value, str) and value in node.strings:
            return value
        options = ", ".join(f'"{option}"' for option in node.strings)
        keys = ", ".join(node.table.fields)
        raise _FieldError(path, f"must be {options} or a table {{{keys}}}, got {_kind(value)}")
    if isinstance(node, _Tagged):
        if not isinstance(value, Mapping):
            raise _FieldError(path, f"must be a table, got {_kind(value)}")
        tag_path = _join(path, node.tag)
        try:
            kind = _choice(*node.variants)(value.get(node.tag, node.default))
        except _Invalid as error:
            raise _FieldError(tag_path, error.reason) from None
        variant = _Table({node.tag: _Field(_choice(*node.variants), node.default), **node.variants[kind].fields})
        return _validate_table(variant, value, path)
    try:
        return node.check(value)
    except _Invalid as error:
        raise _FieldError((*path, *error.at), error.reason) from None
