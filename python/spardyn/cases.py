"""Case files: TOML, validated on load.

A case is one TOML file (``docs/case-format.md`` lists every key). The shipped cases live in
``spardyn/cases/NAME.toml``; ``load_case("paper-B")`` reads one, ``load_case("my.toml")`` reads a
file. A file may start from another with ``extends = "paper-A"`` and give only what differs:
tables merge key by key, everything else (numbers, arrays, arrays of tables such as
``spar.sections``) replaces what the parent had. ``name`` and ``description`` are never inherited.

Overrides (``--set`` on the command line, sweeps) are ``"dotted.path=VALUE"`` strings, VALUE read
as a TOML value or else as a bare string, or a mapping ``{dotted.path: value}``; they are applied
after loading and validated exactly like the file.

Every error is a :class:`~spardyn.errors.CaseError` naming the file, the dotted field
(``mooring.segments[1].weight_per_length``) and what is wrong with the value given.

``Case.data`` holds the validated table with every constant default filled in and nothing
derived; ``Case.native()`` is the plain dict the Rust core reads, with the derived values made
explicit (section diameters and coefficients, segment axial stiffness, the output window).
"""

from __future__ import annotations

import copy
import math
import numbers
import os
import re
import tomllib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any, TypeVar

from spardyn._format import toml_dumps
from spardyn.errors import CaseError, CaseWarning, InputError

__all__ = ["DOFS", "Case", "load_case", "parse_override", "schema_keys", "shipped_cases"]

_T = TypeVar("_T")

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")

# ---------------------------------------------------------------------------------------------
# Field checks. Each takes the value given and returns it normalised (ints where floats are
# expected become floats, arrays become lists) or raises _Invalid with the reason.

_KeyPath = tuple[str | int, ...]


class _Invalid(Exception):
    """A value that fails its check; ``at`` is the offending part below the checked field."""

    def __init__(self, reason: str, at: _KeyPath = ()) -> None:
        super().__init__(reason)
        self.reason = reason
        self.at = at


class _FieldError(Exception):
    """A failed check with the full path of the field, before the file is attached.

    ``involves``: the other fields a check across fields compared it with (the error is then
    blamed on whichever file or override set the last of them, :func:`_case_error`).
    """

    def __init__(self, path: _KeyPath, reason: str, involves: Sequence[_KeyPath] = ()) -> None:
        super().__init__(reason)
        self.path = path
        self.reason = reason
        self.involves = tuple(involves)


def _show(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, Mapping):
        return "a table"
    if isinstance(value, (list, tuple)):
        return "an array"
    return repr(value)


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return f"the boolean {_show(value)}"
    if isinstance(value, str):
        return f"the string {_show(value)}"
    if value is None:
        return "nothing"
    if isinstance(value, (Mapping, list, tuple)):
        return _show(value)
    return f"{_show(value)} ({type(value).__name__})"


def _as_float(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _Invalid(f"must be a number, got {_kind(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise _Invalid(f"must be a finite number, got {_show(number)}")
    return number


def _number(
    *, gt: float | None = None, ge: float | None = None, lt: float | None = None, le: float | None = None
) -> Callable[[Any], float]:
    def check(value: Any) -> float:
        number = _as_float(value)
        for bound, ok, symbol in (
            (gt, lambda b: number > b, ">"),
            (ge, lambda b: number >= b, ">="),
            (lt, lambda b: number < b, "<"),
            (le, lambda b: number <= b, "<="),
        ):
            if bound is not None and not ok(bound):
                raise _Invalid(f"must be {symbol} {bound:g}, got {number!r}")
        return number

    return check


def _integer(*, ge: int | None = None, le: int | None = None) -> Callable[[Any], int]:
    def check(value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise _Invalid(f"must be an integer, got {_kind(value)}")
        number = int(value)
        if ge is not None and number < ge:
            raise _Invalid(f"must be >= {ge}, got {number}")
        if le is not None and number > le:
            raise _Invalid(f"must be <= {le}, got {number}")
        return number

    return check


def _boolean(value: Any) -> bool:
    # numpy booleans are not bool subclasses; accept them, reject 0/1.
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return bool(value)
    raise _Invalid(f"must be true or false, got {_kind(value)}")


def _string(*, nonempty: bool = False) -> Callable[[Any], str]:
    def check(value: Any) -> str:
        if not isinstance(value, str):
            raise _Invalid(f"must be a string, got {_kind(value)}")
        if nonempty and not value.strip():
            raise _Invalid("must not be empty")
        return value

    return check


def _choice(*options: str) -> Callable[[Any], str]:
    listed = ", ".join(f'"{option}"' for option in options)

    def check(value: Any) -> str:
        if not isinstance(value, str) or value not in options:
            raise _Invalid(f"must be one of {listed}, got {_kind(value)}")
        return value

    return check


def _as_list(value: Any, what: str) -> list[Any]:
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):  # numpy arrays
        value = value.tolist()
    if not isinstance(value, (list, tuple)):
        raise _Invalid(f"must be {what}, got {_kind(value)}")
    return list(value)


def _numbers(
    element: Callable[[Any], float],
    *,
    length: int | None = None,
    min_length: int = 0,
    what: str = "an array of numbers",
) -> Callable[[Any], list[float]]:
    def check(value: Any) -> list[float]:
        items = _as_list(value, what)
        if length is not None and len(items) != length:
            raise _Invalid(f"must be {what}, got {len(items)} numbers")
        if len(items) < min_length:
            raise _Invalid(f"must be {what}, got an empty array")
        out = []
        for index, item in enumerate(items):
            try:
                out.append(element(item))
            except _Invalid as error:
                raise _Invalid(error.reason, (index,)) from None
        return out

    return check


def _matrix6(value: Any) -> list[list[float]]:
    rows = _as_list(value, "a 6x6 array of numbers")
    if len(rows) != 6:
        raise _Invalid(f"must be a 6x6 array of numbers, got {len(rows)} row{'s' if len(rows) != 1 else ''}")
    row_check = _numbers(_number(), length=6, what="a row of 6 numbers")
    out = []
    for index, row in enumerate(rows):
        try:
            out.append(row_check(row))
        except _Invalid as error:
            raise _Invalid(error.reason, (index, *error.at)) from None
    return out


# ---------------------------------------------------------------------------------------------
# The schema: tables of fields, in file order.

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
    """An array of tables with at least ``min_length`` entries."""

    table: _Table
    min_length: int = 1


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


_positive = _number(gt=0.0)
_nonnegative = _number(ge=0.0)
_finite = _number()

_SECTION = _Table(
    {
        "length": _Field(_positive),
        "diameter": _Field(_positive, _ABSENT),
        "bottom_diameter": _Field(_positive, _ABSENT),
        "top_diameter": _Field(_positive, _ABSENT),
        "drag_coefficient": _Field(_nonnegative, _ABSENT),
        "inertia_coefficient": _Field(_number(ge=1.0), _ABSENT),
    }
)

_SEGMENT = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "length": _Field(_positive, _ABSENT),
        "weight_per_length": _Field(_positive),
        "diameter": _Field(_positive),
        "effective_area": _Field(_positive, _ABSENT),
        "axial_stiffness": _Field(_positive, _ABSENT),
        "maximum_tension": _Field(_positive, _ABSENT),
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
            "seed": _Field(_integer(ge=0, le=2**64 - 1), 0),
            "component_count": _Field(_integer(ge=1, le=100000), 200),
            "discretization": _Field(_choice("equal_frequency", "equal_energy"), "equal_frequency"),
            "frequency_min": _Field(_nonnegative, _ABSENT),
            "frequency_max": _Field(_positive, _ABSENT),
            "spreading_exponent": _Field(_positive, _ABSENT),
            "direction_count": _Field(_integer(ge=1, le=360), 1),
        }
    )


_PARAMETRIC = {"significant_height": _Field(_positive), "peak_period": _Field(_positive)}

_WAVE_KINDS = {
    "regular": _Table(
        {
            "height": _Field(_nonnegative),
            "period": _Field(_positive),
            "heading": _Field(_finite, 0.0),
        }
    ),
    "jonswap": _irregular({**_PARAMETRIC, "gamma": _Field(_number(ge=1.0, le=100.0), 3.3)}),
    "pierson_moskowitz": _irregular(_PARAMETRIC),
    "table": _irregular(
        {
            "frequencies": _Field(_numbers(_nonnegative, min_length=2, what="an array of at least two frequencies")),
            "densities": _Field(_numbers(_nonnegative, min_length=2, what="an array of at least two densities")),
        }
    ),
}

_SCHEMA = _Table(
    {
        "name": _Field(_string(nonempty=True)),
        "description": _Field(_string(), ""),
        "site": _Table(
            {
                "water_depth": _Field(_positive),
                "water_density": _Field(_positive, 1025.0),
                "gravity": _Field(_positive, 9.81),
            }
        ),
        "spar": _Table(
            {
                "weight": _Field(_positive),
                "draft": _Field(_positive),
                "cg_above_keel": _Field(_positive),
                "inertia": _StringOrTable(
                    ("solid_cylinder",),
                    _Table({"roll": _Field(_positive), "pitch": _Field(_positive), "yaw": _Field(_positive)}),
                    "solid_cylinder",
                ),
                "imbalance": _Field(_choice("sink", "ballast"), "sink"),
                "additional_stiffness": _Field(_matrix6, _ZEROS6),
                "additional_damping": _Field(_matrix6, _ZEROS6),
                "sections": _Tables(_SECTION),
            }
        ),
        "mooring": _Table(
            {
                "initial_horizontal_force": _Field(_positive),
                "fairlead_angle": _Field(_number(gt=0.0, lt=90.0)),
                "fairlead_angle_from": _Field(_choice("horizontal", "vertical"), "horizontal"),
                "headings": _Field(_numbers(_finite, min_length=1, what="a non-empty array of numbers")),
                "fairlead_radius": _Field(_nonnegative),
                "fairlead_above_cg": _Field(_finite),
                "youngs_modulus": _Field(_positive, 2.0e11),
                "maximum_strain": _Field(_number(gt=0.0, le=0.2), 0.02),
                "model": _Field(_choice("exact", "paper"), "exact"),
                "stretch": _Field(_choice("exact", "paper"), "exact"),
                "evaluation": _Field(_choice("table", "solve"), "table"),
                "table_spacing": _Field(_number(gt=0.0, le=100.0), 0.5),
                "table_tolerance": _Field(_number(gt=0.0, le=1.0), 1e-6),
                "segments": _Tables(_SEGMENT),
            }
        ),
        "hydrodynamics": _Table(
            {
                "drag_coefficient": _Field(_nonnegative, 1.0),
                "inertia_coefficient": _Field(_number(ge=1.0), 2.0),
                "stretching": _Field(_choice("wheeler", "none", "extrapolation"), "wheeler"),
                "heave_added_mass": _Field(_choice("keel_disk", "none", "lateral"), "keel_disk"),
                "strip_count": _Field(_integer(ge=1, le=10000), 22),
            }
        ),
        "waves": _Tagged("kind", "regular", _WAVE_KINDS),
        "current": _Table(
            {
                "speed": _Field(_nonnegative, 0.0),
                "heading": _Field(_finite, 0.0),
                "profile": _Field(_choice("uniform", "power_law"), "uniform"),
                "exponent": _Field(_positive, 1.0 / 7.0),
            }
        ),
        "damping": _Table(
            {
                "ratio": _Field(_number(ge=0.0, lt=1.0), 0.05),
                "form": _Field(_choice("modal", "rayleigh"), "modal"),
                "rayleigh_periods": _Field(
                    _numbers(_positive, length=2, what="an array [T1, T2] of two periods"), _ABSENT
                ),
            }
        ),
        "stiffness": _Table({"coupled": _Field(_boolean, True)}),
        "simulation": _Table(
            {
                "time_step": _Field(_positive),
                "duration": _Field(_positive),
                "start": _Field(_choice("ramp", "abrupt"), "ramp"),
                "ramp_duration": _Field(_nonnegative, 400.0),
                "tolerance": _Field(_number(gt=0.0, le=0.1), 1.0e-4),
                "maximum_iterations": _Field(_integer(ge=1, le=10_000), 30),
                "iteration": _Field(_choice("newton", "paper"), "newton"),
                "tangent_interval": _Field(_integer(ge=1, le=10_000_000), 20),
                "initial_position": _Field(_choice("equilibrium", "design"), "equilibrium"),
                "initial_displacement": _Field(_numbers(_finite, length=6, what="an array of six numbers"), [0.0] * 6),
                "initial_velocity": _Field(_numbers(_finite, length=6, what="an array of six numbers"), [0.0] * 6),
                "output_window": _Field(
                    _numbers(_nonnegative, length=2, what="an array [t0, t1] of two times"), _ABSENT
                ),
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


def _join(path: _KeyPath, key: str | int) -> _KeyPath:
    return (*path, key)


def _format_path(path: Sequence[str | int]) -> str:
    """``("mooring", "segments", 1, "length")`` -> ``"mooring.segments[1].length"``."""
    text = ""
    for key in path:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else key)
    return text


def _table_name(path: _KeyPath) -> str:
    return f"[{_format_path(path)}]" if path else "the top level"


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
        elif isinstance(node, _Tables) or node.default is _REQUIRED:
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


# ---------------------------------------------------------------------------------------------
# Checks across fields, on the validated table.


def _fairlead_depth(data: Mapping[str, Any]) -> float:
    """Depth of the fairleads below the still water level, m (positive down)."""
    spar = data["spar"]
    return spar["draft"] - spar["cg_above_keel"] - data["mooring"]["fairlead_above_cg"]


def _cross_check(data: Mapping[str, Any]) -> None:
    for check in (_check_spar, _check_mooring, _check_waves, _check_damping, _check_simulation):
        check(data)


def _check_spar(data: Mapping[str, Any]) -> None:
    spar = data["spar"]
    for index, section in enumerate(spar["sections"]):
        here: _KeyPath = ("spar", "sections", index)
        given = {key for key in ("diameter", "bottom_diameter", "top_diameter") if key in section}
        if "diameter" in given and len(given) > 1:
            raise _FieldError(
                (*here, "diameter"), "give either diameter or both bottom_diameter and top_diameter, not both forms"
            )
        if not given:
            raise _FieldError((*here, "diameter"), "required key missing (or give bottom_diameter and top_diameter)")
        if "diameter" not in given and len(given) == 1:
            (missing,) = {"bottom_diameter", "top_diameter"} - given
            raise _FieldError((*here, missing), f"required key missing (it goes with {given.pop()})")

    strips, sections = data["hydrodynamics"]["strip_count"], len(spar["sections"])
    if strips < sections:
        raise _FieldError(
            ("hydrodynamics", "strip_count"),
            f"must be at least the number of hull sections ({sections}: one interval each), got {strips}",
            involves=[("spar", "sections")],
        )
    total = sum(section["length"] for section in spar["sections"])
    if not spar["draft"] < total:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than the spar's length {total:.6g} m (the sum of the section lengths), "
            f"got {spar['draft']!r}",
            involves=[("spar", "sections")],
        )
    depth = data["site"]["water_depth"]
    if not spar["draft"] < depth:
        raise _FieldError(
            ("spar", "draft"),
            f"must be less than site.water_depth = {depth!r} m (keel above the seabed), got {spar['draft']!r}",
            involves=[("site", "water_depth")],
        )
    if not spar["cg_above_keel"] < total:
        raise _FieldError(
            ("spar", "cg_above_keel"),
            f"must be less than the spar's length {total:.6g} m, got {spar['cg_above_keel']!r}",
            involves=[("spar", "sections")],
        )


def _check_mooring(data: Mapping[str, Any]) -> None:
    spar, mooring, depth = data["spar"], data["mooring"], data["site"]["water_depth"]
    if len(mooring["segments"]) < 2:
        raise _FieldError(
            ("mooring", "segments"),
            f"needs at least 2 segments, got {len(mooring['segments'])} (the initial configuration "
            "touches down in a segment after the first)",
        )
    seen: dict[str, int] = {}
    for index, segment in enumerate(mooring["segments"]):
        here = ("mooring", "segments", index)
        name = segment["name"]
        if name in seen:
            raise _FieldError((*here, "name"), f'duplicate name "{name}": mooring.segments[{seen[name]}] has it too')
        seen[name] = index
        if index > 0 and "length" not in segment:
            raise _FieldError(
                (*here, "length"),
                "required key missing (only the first segment's length is left out: "
                "it is derived from the initial configuration)",
            )
        if index == 0 and "length" in segment:
            raise _FieldError(
                (*here, "length"),
                f"is derived from the initial configuration (mooring.initial_horizontal_force and "
                f"mooring.fairlead_angle, paper section 6), not given: leave it out, got {segment['length']!r}",
            )
        if "effective_area" not in segment and "axial_stiffness" not in segment:
            raise _FieldError((*here, "effective_area"), "required key missing (or give axial_stiffness)")

    fairlead = _fairlead_depth(data)
    if not 0.0 < fairlead < depth:
        where = "above the water" if fairlead <= 0.0 else "below the seabed"
        raise _FieldError(
            ("mooring", "fairlead_above_cg"),
            f"puts the fairleads {where}: their depth, spar.draft - spar.cg_above_keel - mooring.fairlead_above_cg "
            f"= {spar['draft']!r} - {spar['cg_above_keel']!r} - {mooring['fairlead_above_cg']!r} = {fairlead:.6g} m, "
            f"must be between 0 and site.water_depth = {depth!r} m",
            involves=[("spar", "draft"), ("spar", "cg_above_keel"), ("site", "water_depth")],
        )


def _check_waves(data: Mapping[str, Any]) -> None:
    waves = data["waves"]
    if waves["kind"] == "regular":
        return
    if waves["kind"] == "table":
        frequencies, densities = waves["frequencies"], waves["densities"]
        if len(densities) != len(frequencies):
            raise _FieldError(
                ("waves", "densities"),
                f"must have as many entries as waves.frequencies ({len(frequencies)}), got {len(densities)}",
                involves=[("waves", "frequencies")],
            )
        for index in range(1, len(frequencies)):
            if not frequencies[index] > frequencies[index - 1]:
                raise _FieldError(
                    ("waves", "frequencies", index),
                    f"frequencies must be strictly increasing, got {frequencies[index]!r} after "
                    f"{frequencies[index - 1]!r}",
                )
        if not any(density > 0.0 for density in densities):
            raise _FieldError(("waves", "densities"), "the spectrum has no energy (all densities are zero)")
    if "frequency_min" in waves and "frequency_max" in waves and not waves["frequency_min"] < waves["frequency_max"]:
        raise _FieldError(
            ("waves", "frequency_max"),
            f"must be above waves.frequency_min = {waves['frequency_min']!r} Hz, got {waves['frequency_max']!r}",
            involves=[("waves", "frequency_min")],
        )
    if "spreading_exponent" in waves and waves["direction_count"] < 2:
        raise _FieldError(
            ("waves", "direction_count"),
            f"must be at least 2 with waves.spreading_exponent, got {waves['direction_count']}",
            involves=[("waves", "spreading_exponent")],
        )


def _check_damping(data: Mapping[str, Any]) -> None:
    damping = data["damping"]
    if "rayleigh_periods" in damping:
        first, second = damping["rayleigh_periods"]
        if not first < second:
            raise _FieldError(
                ("damping", "rayleigh_periods"), f"must be [T1, T2] with T1 < T2, got [{first!r}, {second!r}]"
            )


def _check_simulation(data: Mapping[str, Any]) -> None:
    simulation = data["simulation"]
    step, duration = simulation["time_step"], simulation["duration"]
    if not step < duration:
        raise _FieldError(
            ("simulation", "time_step"),
            f"must be less than simulation.duration = {duration!r} s, got {step!r}",
            involves=[("simulation", "duration")],
        )
    if not simulation["ramp_duration"] <= duration:
        raise _FieldError(
            ("simulation", "ramp_duration"),
            f"must be at most simulation.duration = {duration!r} s, got {simulation['ramp_duration']!r}",
            involves=[("simulation", "duration")],
        )
    if "output_window" in simulation:
        start, end = simulation["output_window"]
        if not start < end:
            raise _FieldError(
                ("simulation", "output_window"), f"must be [t0, t1] with t0 < t1, got [{start!r}, {end!r}]"
            )
        if not end <= duration:
            raise _FieldError(
                ("simulation", "output_window"),
                f"must end by simulation.duration = {duration!r} s, got [{start!r}, {end!r}]",
                involves=[("simulation", "duration")],
            )
        if end - start < step:
            raise _FieldError(
                ("simulation", "output_window"),
                f"must span at least one time step (simulation.time_step = {step!r} s), got [{start!r}, {end!r}]",
                involves=[("simulation", "time_step")],
            )


# ---------------------------------------------------------------------------------------------
# Reading files, extends, overrides.

_KEY = r"[A-Za-z0-9_-]+"
_PATH = re.compile(rf"{_KEY}(?:\[\d+\])*(?:\.{_KEY}(?:\[\d+\])*)*")
_OVERRIDE = "override"  # provenance of a value set by an override
_UNSET = "unset"  # provenance of a key an override removed (``None``: back to its default)


def _parse_path(text: str) -> _KeyPath | None:
    if not _PATH.fullmatch(text):
        return None
    path: list[str | int] = []
    for part in text.split("."):
        key, *indices = part.split("[")
        path.append(key)
        path.extend(int(index.rstrip("]")) for index in indices)
    return tuple(path)


def _parse_value(text: str) -> Any:
    """A TOML value (``5``, ``false``, ``[0, 120]``, ``"x"``), or else the text itself."""
    try:
        return tomllib.loads(f"value = {text}")["value"]
    except tomllib.TOMLDecodeError:
        return text


def parse_override(text: str) -> tuple[str, Any]:
    """Split ``"dotted.path=VALUE"`` into the path and the value read as TOML (else a string).

    Raises :class:`CaseError` (file ``"override"``) when the text is not of that form.
    """
    if not isinstance(text, str) or "=" not in text:
        raise CaseError(_OVERRIDE, str(text), "an override is DOTTED.PATH=VALUE, e.g. waves.height=5")
    path, _, value = text.partition("=")
    path = path.strip()
    if _parse_path(path) is None:
        raise CaseError(_OVERRIDE, path, "is not a dotted path like waves.height or mooring.segments[1].length")
    return path, _parse_value(value.strip())


def _overrides(overrides: Sequence[str] | Mapping[str, Any] | str) -> list[tuple[_KeyPath, Any]]:
    if isinstance(overrides, str):
        overrides = [overrides]
    items = list(overrides.items()) if isinstance(overrides, Mapping) else [parse_override(text) for text in overrides]
    out = []
    for dotted, value in items:
        path = _parse_path(dotted) if isinstance(dotted, str) else None
        if path is None:
            raise CaseError(
                _OVERRIDE, str(dotted), "is not a dotted path like waves.height or mooring.segments[1].length"
            )
        if path[0] == "extends":
            raise CaseError(_OVERRIDE, dotted, "cannot be overridden: load the other case instead")
        out.append((path, value))
    return out


def _apply(table: dict[str, Any], path: _KeyPath, value: Any, source: str) -> None:
    node: Any = table
    for depth, key in enumerate(path):
        last = depth == len(path) - 1
        if isinstance(key, int):
            if not isinstance(node, list):
                raise CaseError(source, _format_path(path), f"{_format_path(path[:depth])} is not an array")
            if key >= len(node):
                raise CaseError(
                    source, _format_path(path), f"{_format_path(path[:depth])} has {len(node)} entries, no index {key}"
                )
        elif not isinstance(node, dict):
            raise CaseError(source, _format_path(path), f"{_format_path(path[:depth])} is {_kind(node)}, not a table")
        elif not last and key not in node:
            node[key] = [] if isinstance(path[depth + 1], int) else {}
        if last:
            if value is None:  # back to the default
                if isinstance(node, dict):
                    node.pop(key, None)
                else:
                    raise CaseError(source, _format_path(path), "an array entry cannot be removed")
            else:
                node[key] = copy.deepcopy(value)
        else:
            node = node[key]


def _is_shipped_name(name: str | Path) -> bool:
    return isinstance(name, str) and not name.endswith(".toml") and "/" not in name and os.sep not in name


def _shipped_dir() -> Traversable:
    return resources.files("spardyn").joinpath("cases")


def shipped_cases() -> list[str]:
    """Names of the cases shipped with spardyn, sorted (``load_case(name)`` reads one)."""
    return sorted(
        entry.name.removesuffix(".toml")
        for entry in _shipped_dir().iterdir()
        if entry.is_file() and entry.name.endswith(".toml")
    )


@dataclass
class _File:
    text: str
    source: str  # a path, or "shipped:NAME"
    base: Traversable | Path  # what a relative ``extends`` is relative to
    stem: str


def _read(name_or_path: str | Path, base: Traversable | Path | None, referrer: tuple[str, str] | None) -> _File:
    """Read a shipped case or a file, a relative path being relative to ``base`` (as given when
    ``None``); ``referrer`` = (file, field) that named it, for errors."""
    if _is_shipped_name(name_or_path):
        name = str(name_or_path)
        entry = _shipped_dir().joinpath(f"{name}.toml")
        if not entry.is_file():
            reason = f'no shipped case named "{name}"; shipped cases: {", ".join(shipped_cases())}'
            raise CaseError(*(referrer or (f"shipped:{name}", "")), reason)
        return _File(entry.read_text(encoding="utf-8"), f"shipped:{name}", _shipped_dir(), name)
    path = Path(name_or_path)
    if base is not None and not path.is_absolute():
        path = Path(os.path.normpath(Path(str(base.joinpath(str(path))))))
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        if referrer:
            raise CaseError(*referrer, f"no such file: {path}") from None
        raise CaseError(str(path), "", "no such file") from None
    except UnicodeDecodeError:
        raise CaseError(str(path), "", "not UTF-8 text") from None
    except OSError as error:
        raise CaseError(str(path), "", f"cannot read: {error.strerror or error}") from None
    return _File(text, str(path), path.parent, path.stem)


def _parse_toml(file: _File) -> dict[str, Any]:
    try:
        return tomllib.loads(file.text)
    except tomllib.TOMLDecodeError as error:
        raise CaseError(file.source, "", f"not valid TOML: {error}") from None


def _leaves(table: Mapping[str, Any], path: _KeyPath = ()) -> list[_KeyPath]:
    """Paths of the values a file sets; arrays (of tables too) count as one value."""
    out: list[_KeyPath] = []
    for key, value in table.items():
        if isinstance(value, Mapping):
            out += _leaves(value, (*path, key)) or [(*path, key)]
        else:
            out.append((*path, key))
    return out


def _record(provenance: dict[_KeyPath, str], path: _KeyPath, source: str) -> None:
    """Note that ``source`` set ``path``, forgetting the records of whatever it replaced. The
    record of an array it sets one entry of stays: the other entries are still that source's."""
    for known in list(provenance):
        if known[: len(path)] == path:
            del provenance[known]
    provenance[path] = source


def _merge(parent: dict[str, Any], child: Mapping[str, Any]) -> dict[str, Any]:
    """Tables merge key by key; any other value of the child replaces the parent's. A table that
    changes its ``kind`` (``[waves]``) replaces the parent's: the kinds have different keys."""
    out = dict(parent)
    for key, value in child.items():
        parent_value = out.get(key)
        if isinstance(value, Mapping) and isinstance(parent_value, Mapping):
            if "kind" in value and value["kind"] != parent_value.get("kind"):
                out[key] = value
            else:
                out[key] = _merge(parent_value, value)
        else:
            out[key] = value
    return out


def _resolve(
    table: dict[str, Any], source: str, base: Traversable | Path, chain: tuple[str, ...]
) -> tuple[dict[str, Any], dict[_KeyPath, str]]:
    """Apply ``extends`` (recursively): the merged table and which file set each value."""
    own = {key: value for key, value in table.items() if key != "extends"}
    provenance: dict[_KeyPath, str] = {}
    merged: dict[str, Any] = {}
    if "extends" in table:
        parent_name = table["extends"]
        if not isinstance(parent_name, str) or not parent_name.strip():
            raise CaseError(
                source, "extends", f"must be a shipped case name or a path to a .toml file, got {_kind(parent_name)}"
            )
        parent = _read(parent_name, base, (source, "extends"))
        if parent.source in chain:
            cycle = " -> ".join((*chain, parent.source))
            raise CaseError(source, "extends", f"extends itself: {cycle}")
        merged, provenance = _resolve(_parse_toml(parent), parent.source, parent.base, (*chain, parent.source))
        for key in ("name", "description"):  # never inherited
            merged.pop(key, None)
            provenance.pop((key,), None)
    for path in _leaves(own):
        _record(provenance, path, source)
    return _merge(merged, own), provenance


# ---------------------------------------------------------------------------------------------
# The case.


class Case:
    """A validated case.

    Attributes
    ----------
    data:
        The validated table: a plain nested dict with every constant default filled in and
        nothing derived (treat it as read-only; :meth:`with_overrides` makes a changed copy).
    source:
        Where it came from: a file path, ``"shipped:NAME"``, or ``"<dict>"``.
    name:
        ``data["name"]``.

    ``Case(table, source)`` validates a table (a dict as read from TOML; a relative ``extends``
    is relative to the working directory); :func:`load_case` reads a file.
    """

    __slots__ = ("_provenance", "_raw", "data", "source")
    __hash__ = None  # type: ignore[assignment]  # mutable data: compared by value, not hashable

    data: dict[str, Any]
    source: str

    def __init__(
        self, table: Mapping[str, Any], source: str = "<dict>", overrides: Sequence[str] | Mapping[str, Any] = ()
    ) -> None:
        raw, provenance = _resolve(copy.deepcopy(dict(table)), source, Path.cwd(), (source,))
        self._set(raw, provenance, source, overrides, default_name=None)

    @classmethod
    def from_toml(cls, text: str, source: str = "<string>", overrides: Sequence[str] | Mapping[str, Any] = ()) -> Case:
        """The case a TOML text describes (a relative ``extends`` is relative to the working
        directory)."""
        file = _File(text, source, Path.cwd(), source)
        return cls._build(file, overrides, default_name=None)

    @classmethod
    def _build(cls, file: _File, overrides: Sequence[str] | Mapping[str, Any], default_name: str | None) -> Case:
        raw, provenance = _resolve(_parse_toml(file), file.source, file.base, (file.source,))
        case = cls.__new__(cls)
        case._set(raw, provenance, file.source, overrides, default_name)
        return case

    def _set(
        self,
        raw: dict[str, Any],
        provenance: dict[_KeyPath, str],
        source: str,
        overrides: Sequence[str] | Mapping[str, Any],
        default_name: str | None,
    ) -> None:
        raw = copy.deepcopy(raw)
        provenance = dict(provenance)
        if default_name is not None and "name" not in raw:
            raw["name"] = default_name
        try:
            changes = _overrides(overrides)
        except CaseError as error:
            raise CaseError(source, error.field, error.reason) from None
        for path, value in changes:
            try:
                _apply(raw, path, value, source)
            except CaseError as error:
                raise CaseError(source, error.field, f"cannot override: {error.reason}") from None
            _record(provenance, path, _UNSET if value is None else _OVERRIDE)
        try:
            data = _validate_node(_SCHEMA, raw, ())
            _cross_check(data)
        except _FieldError as error:
            raise _case_error(error, provenance, source) from None
        self.data = data
        self.source = source
        self._raw = raw
        self._provenance = provenance

    @property
    def name(self) -> str:
        return str(self.data["name"])

    def get(self, dotted: str) -> Any:
        """The value at ``dotted`` (``"waves.height"``, ``"mooring.segments[1].length"``).

        Looks in :attr:`data`, then in :meth:`native` for derived values (the output window,
        section coefficients, axial stiffness). Raises ``KeyError`` for a path in neither.
        """
        path = _parse_path(dotted)
        if path is None:
            raise KeyError(dotted)
        for table in (self.data, self.native()):
            node: Any = table
            try:
                for key in path:
                    node = node[key]
            except (KeyError, IndexError, TypeError):
                continue
            return copy.deepcopy(node)
        raise KeyError(dotted)

    def with_overrides(self, overrides: Sequence[str] | Mapping[str, Any]) -> Case:
        """A new validated case: this one with ``overrides`` applied. Derived defaults (the
        output window, section coefficients) follow the new values."""
        case = Case.__new__(Case)
        case._set(self._raw, self._provenance, self.source, overrides, default_name=None)
        return case

    def to_toml(self) -> str:
        """The case as a self-contained TOML text (no ``extends``, every default written out)."""
        return toml_dumps(self.data, header=f"spardyn case {self.name}, saved from {self.source}")

    def save(self, path: str | Path) -> Path:
        """Write :meth:`to_toml` to ``path``; returns the path."""
        path = Path(path)
        path.write_text(self.to_toml(), encoding="utf-8")
        return path

    def native(self) -> dict[str, Any]:
        """The plain dict the Rust core reads (keys are the TOML keys).

        The validated data with, besides every default: each section's ``bottom_diameter``,
        ``top_diameter``, ``drag_coefficient`` and ``inertia_coefficient`` explicit (the
        ``diameter`` shorthand expanded, the coefficients defaulting to ``[hydrodynamics]``);
        each segment's ``axial_stiffness`` explicit (``youngs_modulus * effective_area`` when not
        given) and its optional keys present as ``None`` when absent (the first segment's
        ``length`` is ``None`` when it is derived from the initial configuration);
        ``damping.rayleigh_periods`` ``None`` when absent; ``simulation.output_window`` a
        2-list (the last third of the duration when absent). Angles stay in degrees.
        """
        data = copy.deepcopy(self.data)
        hydrodynamics = data["hydrodynamics"]
        sections = []
        for section in data["spar"]["sections"]:
            diameter = section.get("diameter")
            sections.append(
                {
                    "length": section["length"],
                    "bottom_diameter": section.get("bottom_diameter", diameter),
                    "top_diameter": section.get("top_diameter", diameter),
                    "drag_coefficient": section.get("drag_coefficient", hydrodynamics["drag_coefficient"]),
                    "inertia_coefficient": section.get("inertia_coefficient", hydrodynamics["inertia_coefficient"]),
                }
            )
        data["spar"]["sections"] = sections
        modulus = data["mooring"]["youngs_modulus"]
        for segment in data["mooring"]["segments"]:
            for key in ("length", "effective_area", "maximum_tension"):
                segment.setdefault(key, None)
            if segment.get("axial_stiffness") is None:
                segment["axial_stiffness"] = modulus * segment["effective_area"]
        if data["waves"]["kind"] != "regular":
            for key in ("frequency_min", "frequency_max", "spreading_exponent"):
                data["waves"].setdefault(key, None)
        data["damping"].setdefault("rayleigh_periods", None)
        simulation = data["simulation"]
        duration = simulation["duration"]
        simulation.setdefault("output_window", [duration * 2.0 / 3.0, duration])
        return data

    def core(self, function: Callable[..., _T], *args: Any, **kwargs: Any) -> _T:
        """``function(self.native(), *args, **kwargs)``, a function of ``spardyn._native``,
        with an :class:`~spardyn.errors.InputError` it raises about one of this case's keys (its
        ``field``, judged with its ``involves``: a spar heavier than its hull afloat, an inertia
        too small for the mass matrix, one frequency limit against the other's default) raised
        again as a :class:`~spardyn.errors.CaseError` against the file or override that set the
        last of those keys. Errors about the call's other arguments stay as they are."""
        try:
            return function(self.native(), *args, **kwargs)
        except CaseError:
            raise
        except InputError as error:
            blamed = self.blamed(error.field, error.reason, error.involves)
            if blamed is None:
                raise
            raise blamed from error

    def blamed(self, field: str | None, reason: str | None, involves: Sequence[str] = ()) -> CaseError | None:
        """The core's complaint ``reason`` about this case's key ``field`` (dotted), judged with
        the keys ``involves``, as a :class:`~spardyn.errors.CaseError` against the file or
        override that set the last of them (its notes say where each came from); ``None`` when
        ``field`` is not a key of the case (an argument of the call, say)."""
        path = _parse_path(field) if field is not None else None
        if path is None or reason is None or not self._has(path):
            return None
        keys = [_key_path(key) for key in involves]
        judged = _FieldError(path, reason, [key for key in keys if self._has(key)])
        return _case_error(judged, self._provenance, self.source)

    def _has(self, path: _KeyPath) -> bool:
        """Whether ``path`` is a key of the case, given or derived (:meth:`get`)."""
        try:
            self.get(_format_path(path))
        except KeyError:
            return False
        return True

    @property
    def warnings(self) -> list[CaseWarning]:
        """The case's physically doubtful inputs (:class:`~spardyn.errors.CaseWarning`), each
        against the file or override that set its field; empty for a plausible case.
        :func:`spardyn.simulate` issues them with :func:`warnings.warn`."""
        from spardyn import _native

        found = []
        for name, reason, involves in self.core(_native.case_warnings):
            blamed = self.blamed(name, reason, involves)
            if blamed is None:  # no key of the case: the case's own file
                found.append(CaseWarning(self.source, name, reason))
            else:
                found.append(CaseWarning(blamed.file, blamed.field, blamed.reason))
        return found

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Case):
            return NotImplemented
        return self.data == other.data

    def __repr__(self) -> str:
        return f"Case({self.name!r}, source={self.source!r})"


def _key_path(dotted: str) -> _KeyPath:
    """The path of a dotted key the core names (a key of its own, e.g. ``drag``, is one part)."""
    return _parse_path(dotted) or (dotted,)


def _origin(provenance: Mapping[_KeyPath, str], path: _KeyPath) -> tuple[int, str] | None:
    """Which file (or override) set ``path`` last: the record of ``path`` or of the table or
    array holding it, or of a part of it (one entry of an array), whichever is latest, with its
    position in ``provenance``. Records are made in the order the values were applied (the
    furthest parent first, the overrides last, :func:`_record`), so a later position is a more
    derived source."""
    found = None
    for position, (known, source) in enumerate(provenance.items()):
        if known == path[: len(known)] or known[: len(path)] == path:
            found = (position, source)
    return found


# Defaults derived from another key (Case.native): such a value comes from where that key does.
_DERIVED: dict[_KeyPath, _KeyPath] = {("simulation", "output_window"): ("simulation", "duration")}


def _case_error(error: _FieldError, provenance: Mapping[_KeyPath, str], source: str) -> CaseError:
    """The CaseError for a failed check, blamed on the file that set the value; for a check
    across fields, on the one that set the last of them (a child case, an override), with where
    each came from when that was not one place (or a value was derived from another key)."""
    origins: dict[_KeyPath, tuple[int, str] | None] = {}
    notes: dict[_KeyPath, str] = {}
    for path in (error.path, *error.involves):
        origin = _origin(provenance, path)
        if origin is None and path in _DERIVED:
            origin = _origin(provenance, _DERIVED[path])
            notes[path] = f"{_format_path(path)} derived from {_format_path(_DERIVED[path])} {_set_by(origin)}"
        origins[path] = origin
    latest = max((origin for origin in origins.values() if origin is not None), default=None)
    by_override = latest is not None and latest[1] in (_OVERRIDE, _UNSET)
    reason = error.reason
    if notes or len({origin[1] if origin else None for origin in origins.values()}) > 1:
        described = [
            notes.get(path, f"{_format_path(path)} {_set_by(origin)}") for path, origin in origins.items()
        ]
        reason = f"{reason} ({'; '.join(described)})"
    elif by_override:
        reason = f"{reason} ({_set_by(latest)})"
    blamed = source if latest is None or by_override else latest[1]
    return CaseError(blamed, _format_path(error.path), reason)


def _set_by(origin: tuple[int, str] | None) -> str:
    if origin is None:
        return "is the default"
    return {_OVERRIDE: "set by an override", _UNSET: "unset by an override"}.get(origin[1], f"set in {origin[1]}")


def load_case(name_or_path: str | Path, overrides: Sequence[str] | Mapping[str, Any] = ()) -> Case:
    """Read and validate a case.

    ``name_or_path``: a shipped case name (no ``.toml`` suffix, no path separator, e.g.
    ``"paper-B"``; see :func:`shipped_cases`) or the path of a TOML file. ``overrides``:
    ``"dotted.path=VALUE"`` strings or a ``{dotted.path: value}`` mapping, applied after loading
    and validated like the file. ``name`` defaults to the file's stem.

    Raises :class:`~spardyn.errors.CaseError` naming the file, the field and the reason.
    """
    file = _read(name_or_path, None, None)
    return Case._build(file, overrides, default_name=file.stem)
