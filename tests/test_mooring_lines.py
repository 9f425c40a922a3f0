"""Mooring lines as MoorDyn and MoorPy users write them: every length given, the anchor by
radius or coordinates, the fairlead by radius and depth or by body coordinates, clumps and buoys,
lines of their own; and bad input refused naming the file, the key and the numbers."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from spardyn import _native
from spardyn._format import toml_dumps
from spardyn.cases import line_count, load_case, schema_keys
from spardyn.errors import CaseError, InputError

# OC3-Hywind (Jonkman 2010): three 902.2 m chains from 70 m deep, 5.2 m off the axis, to anchors
# at 853.87 m in 320 m of water; 698.094 N/m in water, EA 384.243 MN.
CHAIN = {"name": "chain", "length": 902.2, "weight_per_length": 698.094, "diameter": 0.09, "axial_stiffness": 384.243e6}
# Its horizontal pretension (issue 20's H0 for the same line).
OC3_HORIZONTAL_FORCE = 736.94e3


def _oc3(mooring: dict[str, Any] | None = None) -> dict[str, Any]:
    """paper-A's table with an OC3-like hull (120 m draft, CG 78 m under water) and mooring."""
    data = copy.deepcopy(load_case("paper-A").data)
    data.update(name="oc3-like", description="OC3-Hywind's mooring, all lengths given")
    data["site"].update(water_depth=320.0, gravity=9.80665)
    data["spar"].update(
        weight=8.066048e6 * 9.80665, draft=120.0, cg_above_keel=42.0, sections=[{"length": 130.0, "diameter": 9.4}]
    )
    kept = ("youngs_modulus", "maximum_strain", "model", "stretch", "evaluation", "table_spacing", "table_tolerance")
    data["mooring"] = {key: value for key, value in data["mooring"].items() if key in kept}
    data["mooring"].update(
        mooring
        if mooring is not None
        else {
            "headings": [180.0, 60.0, 300.0],
            "fairlead_radius": 5.2,
            "fairlead_depth": 70.0,
            "anchor_radius": 853.87,
            "segments": [dict(CHAIN)],
        }
    )
    return data


def _load(data: dict[str, Any], tmp_path: Path, name: str = "oc3-like.toml"):
    path = tmp_path / name
    path.write_text(toml_dumps(data), encoding="utf-8")
    return load_case(path)


def _initial(case) -> dict[str, Any]:
    return _native.mooring_curve(case.native(), np.array([0.0]))["initial"]


def test_the_schema_has_the_general_line_keys() -> None:
    keys = set(schema_keys())
    for key in (
        "mooring.anchor_radius",
        "mooring.fairlead_depth",
        "mooring.points[].after",
        "mooring.lines[].anchor",
        "mooring.lines[].fairlead",
        "mooring.lines[].segments[].length",
    ):
        assert key in keys, key


def test_an_oc3_like_case_with_every_length_given_loads_and_solves(tmp_path: Path) -> None:
    case = _load(_oc3(), tmp_path)
    assert line_count(case.data) == 3
    assert "initial_horizontal_force" not in case.data["mooring"]
    initial = _initial(case)
    assert initial["horizontal_force_N"] == pytest.approx(OC3_HORIZONTAL_FORCE, rel=2e-3)
    assert initial["anchor_radius_m"] == pytest.approx(853.87, rel=1e-12)
    assert initial["fairlead_height_m"] == pytest.approx(250.0, rel=1e-12)
    assert initial["touchdown_segment"] == "chain"
    # The still-water periods build on it: the whole model accepts the case.
    periods = _native.periods(case.native())
    assert all(math.isfinite(p) and p > 0.0 for p in periods["eigen"][:3])


def test_lines_of_their_own_override_the_common_keys(tmp_path: Path) -> None:
    # Line 2 given by coordinates (anchor on the seabed, fairlead on the body) and a shorter
    # chain: it pulls harder than the other two, which are OC3's.
    c, s = math.cos(math.radians(300.0)), math.sin(math.radians(300.0))
    mooring = {
        "fairlead_radius": 5.2,
        "fairlead_depth": 70.0,
        "anchor_radius": 853.87,
        "segments": [dict(CHAIN)],
        "lines": [
            {"heading": 180.0},
            {"heading": 60.0},
            {
                "anchor": [853.87 * c, 853.87 * s],
                "fairlead": [5.2 * c, 5.2 * s, -70.0],
                "segments": [dict(CHAIN, length=880.0)],
            },
        ],
    }
    case = _load(_oc3(mooring), tmp_path)
    assert line_count(case.data) == 3
    native = case.native()
    assert native["mooring"]["lines"][2]["segments"][0]["axial_stiffness"] == CHAIN["axial_stiffness"]
    first = _native.mooring_curve(native, np.array([0.0]), line=0)["initial"]
    damaged = _native.mooring_curve(native, np.array([0.0]), line=2)["initial"]
    assert first["horizontal_force_N"] == pytest.approx(OC3_HORIZONTAL_FORCE, rel=2e-3)
    assert damaged["horizontal_force_N"] > 1.2 * first["horizontal_force_N"]
    assert damaged["span_m"] == pytest.approx(first["span_m"], rel=1e-12)


def test_a_clump_at_a_connection_pulls_the_line_down(tmp_path: Path) -> None:
    # The OC3 chain in two halves with 20 t of clump between them: the hanging part is heavier,
    # the horizontal force at the same anchor higher.
    halves = [dict(CHAIN, name="upper", length=451.1), dict(CHAIN, name="lower", length=451.1)]
    data = _oc3()
    data["mooring"]["segments"] = halves
    plain = _initial(_load(data, tmp_path, "halves.toml"))
    data["mooring"]["points"] = [{"name": "clump", "after": "upper", "mass": 20e3}]
    clumped = _initial(_load(data, tmp_path, "clump.toml"))
    assert plain["horizontal_force_N"] == pytest.approx(OC3_HORIZONTAL_FORCE, rel=2e-3)
    assert clumped["horizontal_force_N"] > plain["horizontal_force_N"]


def _refused(data: dict[str, Any], tmp_path: Path) -> CaseError:
    with pytest.raises(CaseError) as caught:
        _load(data, tmp_path, "bad.toml")
    assert caught.value.file.endswith("bad.toml")
    return caught.value


def _with(**changes: Any):
    def change(data: dict[str, Any]) -> None:
        for dotted, value in changes.items():
            node: Any = data["mooring"]
            *parents, last = dotted.split("__")
            for key in parents:
                node = node[int(key)] if key.isdigit() else node[key]
            if value is None:
                del node[last]
            else:
                node[int(last) if last.isdigit() else last] = value

    return change


BAD = {
    "too short": (
        _with(segments=[dict(CHAIN, length=800.0)]),
        "mooring.segments",
        "the line's length 800 m is too short to reach its anchor (mooring.anchor_radius), 884.726 m away",
    ),
    "piles up": (
        _with(segments=[dict(CHAIN, length=1200.0)]),
        "mooring.segments",
        "the line's length 1200 m is at least the span 848.67 m plus the fairlead height 250 m",
    ),
    "anchor inside the fairlead radius": (
        _with(anchor_radius=4.0),
        "mooring.anchor_radius",
        "puts the anchor 4 m from the axis, inside the fairlead's radius 5.2 m",
    ),
    "fairlead above the water": (
        _with(fairlead_depth=-3.0),
        "mooring.fairlead_depth",
        "puts the fairlead at or above the water: its depth below the still water at the zero pose, -3 m, must be",
    ),
    "fairlead below the seabed": (
        _with(fairlead_depth=321.0),
        "mooring.fairlead_depth",
        "at or below the seabed: its depth below the still water at the zero pose, 321 m, must be",
    ),
    "zero length": (_with(segments=[dict(CHAIN, length=0.0)]), "mooring.segments[0].length", "must be > 0 (got 0)"),
    "negative weight": (
        _with(segments=[dict(CHAIN, weight_per_length=-1.0)]),
        "mooring.segments[0].weight_per_length",
        "must be > 0 (got -1)",
    ),
    "zero EA": (
        _with(segments=[dict(CHAIN, axial_stiffness=0.0)]),
        "mooring.segments[0].axial_stiffness",
        "must be > 0 (got 0)",
    ),
    "a length missing": (
        _with(segments=[{k: v for k, v in CHAIN.items() if k != "length"}]),
        "mooring.segments[0].length",
        "required key missing (every segment's length is given where the line's anchor is)",
    ),
    "both ways": (
        _with(initial_horizontal_force=7e5, fairlead_angle=45.0),
        "mooring.initial_horizontal_force",
        "the anchor is given too (mooring.anchor_radius)",
    ),
    "both depths": (
        _with(fairlead_above_cg=8.0),
        "mooring.fairlead_depth",
        "give either mooring.fairlead_above_cg or mooring.fairlead_depth, not both",
    ),
    "no anchor nor H0": (
        _with(anchor_radius=None),
        "mooring.anchor_radius",
        "required key missing: give the anchor",
    ),
    "headings and lines": (
        _with(lines=[{"heading": 0.0}]),
        "mooring.headings",
        "give either mooring.headings",
    ),
    "buoys float the line": (
        _with(
            segments=[dict(CHAIN, name="upper", length=451.1), dict(CHAIN, name="lower", length=451.1)],
            points=[{"name": "float", "after": "upper", "volume": 700.0}],
        ),
        "mooring.points",
        "the buoys outweigh the line: its net weight in water, segments and points, is -6.40645e6 N",
    ),
    "a point after an unknown segment": (
        _with(points=[{"name": "clump", "after": "wire", "mass": 1e3}]),
        "mooring.points[0].after",
        '"wire" is not one of the line\'s segments (mooring.segments: chain)',
    ),
    "a point after the last segment": (
        _with(points=[{"name": "clump", "after": "chain", "mass": 1e3}]),
        "mooring.points[0].after",
        "is the line's last segment",
    ),
    "a point of no net weight": (
        _with(
            segments=[dict(CHAIN, name="upper", length=451.1), dict(CHAIN, name="lower", length=451.1)],
            points=[{"name": "nothing", "after": "upper", "mass": 1025.0, "volume": 1.0}],
        ),
        "mooring.points[0].mass",
        "equals site.water_density x volume (1 m3)",
    ),
}


@pytest.mark.parametrize("label", BAD)
def test_bad_lines_name_the_key_and_the_numbers(label: str, tmp_path: Path) -> None:
    change, field, words = BAD[label]
    data = _oc3()
    change(data)
    error = _refused(data, tmp_path)
    assert error.field == field, error
    assert words in error.reason, error


@pytest.mark.parametrize("label", BAD)
def test_a_hand_made_case_meets_the_same_rules_in_the_core(label: str, tmp_path: Path) -> None:
    # A case dict straight to the core (as ensembles of hand-made dicts are): the ranges and the
    # rules across fields are the core's alone, so it is refused for the same key and in the
    # same words.
    change, field, words = BAD[label]
    native = _load(_oc3(), tmp_path).native()
    change(native)
    for point in native["mooring"].get("points", ()):
        point.setdefault("mass", 0.0)
        point.setdefault("volume", 0.0)
    with pytest.raises(InputError) as caught:
        _native.check_case(native)
    assert caught.value.field == field, caught.value
    assert words in caught.value.reason, caught.value


def test_a_line_of_its_own_is_named_in_its_errors(tmp_path: Path) -> None:
    data = _oc3({
        "fairlead_radius": 5.2,
        "fairlead_depth": 70.0,
        "anchor_radius": 853.87,
        "segments": [dict(CHAIN)],
        "lines": [{"heading": 180.0}, {"heading": 60.0, "anchor_radius": 3.0}, {"heading": 300.0}],
    })
    error = _refused(data, tmp_path)
    assert error.field == "mooring.lines[1].anchor_radius"
    data["mooring"]["lines"][1] = {"anchor": [800.0, 0.0], "heading": 0.0}
    assert _refused(data, tmp_path).field == "mooring.lines[1].heading"
    data["mooring"]["lines"][1] = {"heading": 60.0, "fairlead": [0.0, 5.2, -70.0], "fairlead_depth": 70.0}
    assert _refused(data, tmp_path).field == "mooring.lines[1].fairlead_depth"


def test_the_paper_cases_keep_their_table() -> None:
    # The paper's way is untouched: no new key appears in its validated data.
    mooring = load_case("paper-A").data["mooring"]
    for key in ("anchor_radius", "fairlead_depth", "points", "lines"):
        assert key not in mooring
    assert mooring["initial_horizontal_force"] == 2.5e6
