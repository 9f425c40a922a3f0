"""Case files: the shipped cases, validation errors, extends, overrides, round trips, native()."""

from __future__ import annotations

import copy
import json
import math
import pickle
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from spardyn._format import toml_dumps
from spardyn.cases import Case, load_case, parse_override, schema_keys, shipped_cases
from spardyn.errors import CaseError, InputError, SpardynError

PAPER_A = load_case("paper-A")
DOCS = Path(__file__).resolve().parent.parent / "docs" / "case-format.md"

VARIANTS = {
    "paper-B": ("mooring.initial_horizontal_force", 2.0e6),
    "paper-uncoupled": ("stiffness.coupled", False),
    "paper-damping-3": ("damping.ratio", 0.03),
    "paper-cm-1.8": ("hydrodynamics.inertia_coefficient", 1.8),
    "paper-cd-0": ("hydrodynamics.drag_coefficient", 0.0),
}


def case_error(action: Callable[[], Any]) -> CaseError:
    with pytest.raises(CaseError) as info:
        action()
    error = info.value
    assert (
        str(error) == f"{error.file}: {error.field}: {error.reason}" if error.field else f"{error.file}: {error.reason}"
    )
    return error


# --- the shipped cases ---------------------------------------------------------------------


def test_the_paper_cases_are_shipped() -> None:
    assert {"paper-A", *VARIANTS} <= set(shipped_cases())


@pytest.mark.parametrize("name", shipped_cases())
def test_every_shipped_case_loads_and_round_trips(name: str) -> None:
    case = load_case(name)
    assert case.source == f"shipped:{name}"
    assert case.name == name
    assert case.data["description"]
    assert Case.from_toml(case.to_toml()) == case


def test_paper_a_holds_the_papers_data() -> None:
    # Tables 1 and 2 of the paper (docs/model.md section 14).
    data = PAPER_A.data
    assert data["site"]["water_depth"] == 914.4
    assert data["spar"]["weight"] == 2.6e9
    assert data["spar"]["cg_above_keel"] == 92.4
    assert data["spar"]["sections"] == [{"length": 216.4, "diameter": 40.52}]
    assert data["mooring"]["fairlead_angle"] == 30.0
    assert [segment["name"] for segment in data["mooring"]["segments"]] == ["mooring_line", "clump", "anchor_line"]
    # The draft is a choice; with it the fairleads sit 808.8 m above the seabed (Table 1).
    fairlead_depth = data["spar"]["draft"] - data["spar"]["cg_above_keel"] - data["mooring"]["fairlead_above_cg"]
    assert data["site"]["water_depth"] - fairlead_depth == pytest.approx(808.8, abs=0.1)
    # ... and its centre of buoyancy (half the draft up) is 6.67 m above the CG (Table 2).
    assert data["spar"]["draft"] / 2 - data["spar"]["cg_above_keel"] == pytest.approx(6.67, abs=1e-9)


@pytest.mark.parametrize(("name", "change"), VARIANTS.items())
def test_each_variant_is_paper_a_with_one_change(name: str, change: tuple[str, Any]) -> None:
    dotted, value = change
    variant = load_case(name)
    expected = PAPER_A.with_overrides({dotted: value, "name": name, "description": variant.data["description"]})
    assert variant == expected
    assert variant.get(dotted) == value
    assert variant != PAPER_A


# --- native() --------------------------------------------------------------------------------


def test_native_makes_the_derived_values_explicit() -> None:
    native = PAPER_A.native()
    (section,) = native["spar"]["sections"]
    assert section == {
        "length": 216.4,
        "bottom_diameter": 40.52,
        "top_diameter": 40.52,
        "drag_coefficient": 1.0,
        "inertia_coefficient": 2.0,
    }
    line, clump, anchor = native["mooring"]["segments"]
    # EA = E A_eff by hand: 2.0e11 Pa x 0.0032 m^2 = 6.4e8 N; 2.0e11 Pa x 0.8742 m^2 = 1.7484e11 N.
    assert line["axial_stiffness"] == pytest.approx(6.4e8, rel=1e-15)
    assert clump["axial_stiffness"] == pytest.approx(1.7484e11, rel=1e-15)
    assert line["length"] is None
    assert (clump["length"], anchor["length"]) == (40.0, 800.0)
    assert line["maximum_tension"] is None
    assert native["damping"]["rayleigh_periods"] is None
    assert native["simulation"]["output_window"] == [2400.0, 3600.0]
    assert native["spar"]["inertia"] == "solid_cylinder"
    assert native["spar"]["additional_stiffness"] == [[0.0] * 6] * 6
    assert native["mooring"]["fairlead_angle"] == 30.0  # degrees, not converted
    assert "extends" not in native
    # Plain Python values only: the Rust side deserializes by name.
    assert json.loads(json.dumps(native)) == native
    # native() hands out a copy.
    native["waves"]["height"] = -1.0
    assert PAPER_A.native()["waves"]["height"] == 7.0


def test_native_section_coefficients_follow_hydrodynamics_unless_given() -> None:
    assert load_case("paper-cd-0").native()["spar"]["sections"][0]["drag_coefficient"] == 0.0
    assert load_case("paper-cm-1.8").native()["spar"]["sections"][0]["inertia_coefficient"] == 1.8
    case = PAPER_A.with_overrides(["spar.sections[0].drag_coefficient=0.7", "hydrodynamics.drag_coefficient=0.2"])
    assert case.native()["spar"]["sections"][0]["drag_coefficient"] == 0.7


def test_native_tapered_section_and_given_axial_stiffness() -> None:
    case = PAPER_A.with_overrides(
        {
            "spar.sections": [
                {"length": 200.0, "diameter": 40.0},
                {"length": 16.4, "bottom_diameter": 40.0, "top_diameter": 20.0},
            ],
            "mooring.segments[0].axial_stiffness": 1.0e9,
        }
    )
    native = case.native()
    assert [(s["bottom_diameter"], s["top_diameter"]) for s in native["spar"]["sections"]] == [
        (40.0, 40.0),
        (40.0, 20.0),
    ]
    assert native["mooring"]["segments"][0]["axial_stiffness"] == 1.0e9


def test_derived_output_window_follows_the_duration() -> None:
    case = PAPER_A.with_overrides(
        {"simulation.output_window": None, "simulation.duration": 900.0, "simulation.ramp_duration": 100}
    )
    assert "output_window" not in case.data["simulation"]
    assert case.native()["simulation"]["output_window"] == [600.0, 900.0]
    assert case.get("simulation.output_window") == [600.0, 900.0]
    assert case.with_overrides({"simulation.duration": 1800.0}).get("simulation.output_window") == [1200.0, 1800.0]


# --- round trips -----------------------------------------------------------------------------

NUMERIC = {
    "site.water_density": st.floats(900.0, 1100.0),
    "site.gravity": st.floats(9.0, 10.0),
    "spar.weight": st.floats(1e6, 1e10),
    "spar.draft": st.floats(150.0, 200.0),
    "mooring.initial_horizontal_force": st.floats(1e3, 1e8),
    "mooring.fairlead_angle": st.floats(0.1, 89.9),
    "mooring.fairlead_radius": st.floats(0.0, 40.0),
    "mooring.youngs_modulus": st.floats(1e9, 3e11),
    "mooring.headings": st.lists(st.floats(-360.0, 360.0), min_size=1, max_size=8),
    "mooring.segments[1].length": st.floats(1.0, 100.0),
    "mooring.segments[2].maximum_tension": st.floats(1e5, 1e8),
    "hydrodynamics.drag_coefficient": st.floats(0.0, 3.0),
    "hydrodynamics.inertia_coefficient": st.floats(1.0, 3.0),
    "hydrodynamics.strip_count": st.integers(1, 10000),
    "waves.height": st.floats(0.0, 30.0) | st.integers(0, 30),
    "waves.period": st.floats(1.0, 30.0),
    "waves.heading": st.floats(-180.0, 180.0),
    "damping.ratio": st.floats(0.0, 0.99),
    "stiffness.coupled": st.booleans(),
    "simulation.time_step": st.floats(0.001, 1.0),
    "simulation.tolerance": st.floats(1e-12, 0.1),
    "simulation.maximum_iterations": st.integers(1, 1000),
    "simulation.tangent_interval": st.integers(1, 10_000_000),
    "spar.inertia": st.fixed_dictionaries({key: st.floats(1e6, 1e14) for key in ("roll", "pitch", "yaw")}),
    "description": st.text(),
}


@given(
    st.dictionaries(st.sampled_from(sorted(NUMERIC)), st.none(), min_size=1).flatmap(
        lambda keys: st.fixed_dictionaries({key: NUMERIC[key] for key in keys})
    )
)
def test_round_trip_of_random_valid_overrides(overrides: dict[str, Any]) -> None:
    case = PAPER_A.with_overrides(overrides)
    for dotted, value in overrides.items():
        assert case.get(dotted) == value
    assert isinstance(case.get("waves.height"), float)  # an int given for a float is stored as one
    again = Case.from_toml(case.to_toml())
    assert again == case
    assert again.native() == case.native()


def test_save_and_load_from_a_file(tmp_path: Path) -> None:
    case = load_case("paper-B", ["waves.height=5", "spar.inertia={roll=1e12, pitch=1e12, yaw=3e11}"])
    path = case.save(tmp_path / "saved.toml")
    again = load_case(path)
    assert again == case
    assert again.source == str(path)
    assert "extends" not in tomllib.loads(path.read_text())


def test_toml_writer_escapes_strings() -> None:
    text = 'quote " backslash \\ newline \n tab \t bell \x07 del \x7f é 😀'
    table = {"a": text, "weird key": 1, "m": [[1.0, 2.0], [3.0, 4.0]], "t": {"x": [True, False]}}
    assert tomllib.loads(toml_dumps(table)) == table
    # The header is comments, which TOML allows no control character in (but tab).
    assert tomllib.loads(toml_dumps(table, header=f"case {text}\nsecond line")) == table


def test_a_name_with_control_characters_saves_and_loads(tmp_path: Path) -> None:
    # The saved file's header comment held the raw NUL, and the file did not load again.
    case = load_case("paper-A", {"name": "\x00nul\x1b"})
    assert load_case(case.save(tmp_path / "odd.toml")).name == "\x00nul\x1b"


# --- overrides -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "path", "value"),
    [
        ("waves.height=5", "waves.height", 5),
        ("waves.height = 5.5", "waves.height", 5.5),
        ("stiffness.coupled=false", "stiffness.coupled", False),
        ("mooring.headings=[0,120,240]", "mooring.headings", [0, 120, 240]),
        ("hydrodynamics.stretching=none", "hydrodynamics.stretching", "none"),
        ('name="my case"', "name", "my case"),
        ("name=my case", "name", "my case"),
        ("mooring.segments[1].length=50", "mooring.segments[1].length", 50),
        ("spar.inertia={roll=1.0, pitch=2.0, yaw=3.0}", "spar.inertia", {"roll": 1.0, "pitch": 2.0, "yaw": 3.0}),
        ("description=", "description", ""),
    ],
)
def test_parse_override(text: str, path: str, value: Any) -> None:
    assert parse_override(text) == (path, value)


def test_string_overrides_are_validated_like_the_file() -> None:
    case = load_case("paper-A", ["waves.height=5", "stiffness.coupled=false", "mooring.headings=[0,120,240]"])
    assert case.get("waves.height") == 5.0 and isinstance(case.get("waves.height"), float)
    assert case.get("stiffness.coupled") is False
    assert case.get("mooring.headings") == [0.0, 120.0, 240.0]
    assert PAPER_A.get("waves.height") == 7.0  # the original is untouched


SWEEPABLE = {
    "mooring.initial_horizontal_force": 2.0e6,
    "damping.ratio": 0.03,
    "hydrodynamics.inertia_coefficient": 1.8,
    "hydrodynamics.drag_coefficient": 0.0,
    "stiffness.coupled": False,
    "waves.height": 3.5,
    "waves.period": 15.0,
    "simulation.time_step": 0.1,
    "simulation.duration": 7200.0,
}


@pytest.mark.parametrize(("dotted", "value"), SWEEPABLE.items())
def test_sweepable_names(dotted: str, value: Any) -> None:
    assert PAPER_A.with_overrides({dotted: value}).get(dotted) == value
    assert load_case("paper-A", [f"{dotted}={json.dumps(value)}"]).get(dotted) == value


def test_a_none_override_restores_the_default() -> None:
    case = load_case("paper-A", ["damping.form=rayleigh", "damping.rayleigh_periods=[20, 200]"])
    assert case.native()["damping"]["rayleigh_periods"] == [20.0, 200.0]
    back = case.with_overrides({"damping.form": None, "damping.rayleigh_periods": None})
    assert back.data["damping"] == {"ratio": 0.05, "form": "modal"}


def test_get_rejects_unknown_paths() -> None:
    with pytest.raises(KeyError):
        PAPER_A.get("waves.colour")
    with pytest.raises(KeyError):
        PAPER_A.get("not a path")


# --- errors ----------------------------------------------------------------------------------


def test_case_error_is_an_input_error_and_pickles() -> None:
    error = CaseError("a.toml", "waves.height", "must be >= 0, got -1.0")
    assert isinstance(error, InputError) and isinstance(error, ValueError) and isinstance(error, SpardynError)
    assert str(error) == "a.toml: waves.height: must be >= 0, got -1.0"
    again = pickle.loads(pickle.dumps(error))
    assert (again.file, again.field, again.reason, str(again)) == (error.file, error.field, error.reason, str(error))


def _set(path: str, value: Any) -> Callable[[dict[str, Any]], None]:
    def change(table: dict[str, Any]) -> None:
        node: Any = table
        keys = path.replace("]", "").replace("[", ".").split(".")
        for key in keys[:-1]:
            node = node[int(key)] if key.isdigit() else node[key]
        node[keys[-1]] = value

    return change


def _delete(path: str) -> Callable[[dict[str, Any]], None]:
    def change(table: dict[str, Any]) -> None:
        node: Any = table
        keys = path.replace("]", "").replace("[", ".").split(".")
        for key in keys[:-1]:
            node = node[int(key)] if key.isdigit() else node[key]
        del node[keys[-1]]

    return change


BAD_FILES = {
    # unknown keys
    "unknown top-level key": (_set("colour", "red"), "colour", "valid keys of the top level: name, description"),
    "unknown key in a table": (
        _set("waves.hieght", 7.0),
        "waves.hieght",
        "valid keys of [waves]: kind, height, period, heading",
    ),
    "unknown key in a section": (
        _set("spar.sections[0].colour", 1),
        "spar.sections[0].colour",
        "valid keys of [spar.sections[0]]",
    ),
    # types
    "string for a number": (_set("waves.height", "7"), "waves.height", 'must be a number, got the string "7"'),
    "bool for a float": (_set("waves.height", True), "waves.height", "must be a number, got the boolean true"),
    "int for a bool": (_set("stiffness.coupled", 1), "stiffness.coupled", "must be true or false"),
    "float for an int": (_set("hydrodynamics.strip_count", 40.5), "hydrodynamics.strip_count", "must be an integer"),
    "number for an array": (_set("mooring.headings", 0.0), "mooring.headings", "must be a non-empty array"),
    "table for a number": (_set("waves.period", {"a": 1}), "waves.period", "must be a number, got a table"),
    "section not an array": (_set("spar.sections", {"length": 1.0}), "spar.sections", "must be an array of tables"),
    "waves not a table": (_set("waves", 3), "waves", "must be a table"),
    # ranges
    "damping ratio 1": (_set("damping.ratio", 1.0), "damping.ratio", "must be in [0, 1) (got 1)"),
    "fairlead angle 90": (_set("mooring.fairlead_angle", 90), "mooring.fairlead_angle", "must be in (0, 90) (got 90)"),
    "tolerance too big": (_set("simulation.tolerance", 0.2), "simulation.tolerance", "must be in (0, 0.1] (got 0.2)"),
    "no strips": (_set("hydrodynamics.strip_count", 0), "hydrodynamics.strip_count", "must be in [1, 10000] (got 0)"),
    "cm below 1": (_set("hydrodynamics.inertia_coefficient", 0.5), "hydrodynamics.inertia_coefficient", "must be >= 1 (got 0.5)"),
    "negative depth": (_set("site.water_depth", -1.0), "site.water_depth", "must be > 0 (got -1)"),
    "weightless segment": (
        _set("mooring.segments[1].weight_per_length", 0.0),
        "mooring.segments[1].weight_per_length",
        "must be > 0 (got 0)",
    ),
    "negative section drag": (
        _set("spar.sections[0].drag_coefficient", -0.1),
        "spar.sections[0].drag_coefficient",
        ">= 0",
    ),
    "zero iterations": (_set("simulation.maximum_iterations", 0), "simulation.maximum_iterations", "must be in [1, 10000] (got 0)"),
    # Past 64 bits it was the native conversion's "OverflowError: int too big to convert".
    "huge iterations": (
        _set("simulation.maximum_iterations", 10**20),
        "simulation.maximum_iterations",
        "must be <= 18446744073709551615",
    ),
    "zero tangent interval": (
        _set("simulation.tangent_interval", 0),
        "simulation.tangent_interval",
        "must be in [1, 1e7] (got 0)",
    ),
    "fractional tangent interval": (
        _set("simulation.tangent_interval", 2.5),
        "simulation.tangent_interval",
        "integer",
    ),
    # NaN and infinities
    "nan period": (_set("waves.period", math.nan), "waves.period", "must be a finite number, got nan"),
    "infinite heading": (
        _set("mooring.headings", [0.0, math.inf]),
        "mooring.headings[1]",
        "must be a finite number, got inf",
    ),
    "nan in a matrix": (
        _set(
            "spar.additional_stiffness", [[0.0] * 6, [0.0] * 6, [0.0, 0.0, 0.0, math.nan, 0.0, 0.0]] + [[0.0] * 6] * 3
        ),
        "spar.additional_stiffness[2][3]",
        "finite",
    ),
    "short matrix row": (
        _set("spar.additional_damping", [[0.0] * 6] * 5 + [[0.0] * 5]),
        "spar.additional_damping[5]",
        "row of 6",
    ),
    # choices
    "misspelt choice": (
        _set("hydrodynamics.stretching", "wheelr"),
        "hydrodynamics.stretching",
        '"wheeler", "none", "extrapolation"',
    ),
    "unknown wave kind": (_set("waves.kind", "irregular"), "waves.kind", 'must be one of "regular"'),
    "unknown inertia": (_set("spar.inertia", "box"), "spar.inertia", '"solid_cylinder" or a table {roll, pitch, yaw}'),
    "inertia missing yaw": (
        _set("spar.inertia", {"roll": 1.0, "pitch": 1.0}),
        "spar.inertia.yaw",
        "required key missing",
    ),
    "negative inertia": (_set("spar.inertia", {"roll": -1.0, "pitch": 1.0, "yaw": 1.0}), "spar.inertia.roll", "> 0"),
    # missing
    "missing depth": (_delete("site.water_depth"), "site.water_depth", "required key missing"),
    "missing waves": (_delete("waves"), "waves.height", "required key missing"),
    "missing second length": (_delete("mooring.segments[1].length"), "mooring.segments[1].length", "only the first"),
    "missing diameter": (_delete("spar.sections[0].diameter"), "spar.sections[0].diameter", "required key missing"),
    "missing area": (
        _delete("mooring.segments[0].effective_area"),
        "mooring.segments[0].effective_area",
        "axial_stiffness",
    ),
    "missing name": (_delete("name"), None, None),  # defaults to the file's stem: valid
    "empty name": (_set("name", " "), "name", "must not be empty"),
    "no segments": (_set("mooring.segments", []), "mooring.segments", "at least 1"),
    "one segment": (
        lambda t: t["mooring"].update(segments=t["mooring"]["segments"][:1]),
        "mooring.segments",
        "needs at least 2 segments, got 1",
    ),
    "fewer strips than sections": (
        lambda t: (
            _set("spar.sections", [{"length": 200.0, "diameter": 40.52}, {"length": 16.4, "diameter": 40.52}])(t),
            _set("hydrodynamics.strip_count", 1)(t),
        ),
        "hydrodynamics.strip_count",
        "must be at least the number of hull sections (2: one interval each) (got 1)",
    ),
    "first length given": (
        _set("mooring.segments[0].length", 1500.0),
        "mooring.segments[0].length",
        "is derived from the initial configuration",
    ),
    # cross-field
    "duplicate segment names": (
        _set("mooring.segments[2].name", "clump"),
        "mooring.segments[2].name",
        'duplicate name "clump"',
    ),
    "fairlead above the water": (_set("spar.cg_above_keel", 198.0), "mooring.fairlead_above_cg", "above the water"),
    "fairlead below the seabed": (
        lambda t: (_set("site.water_depth", 200.0)(t), _set("mooring.fairlead_above_cg", -150.0)(t)),
        "mooring.fairlead_above_cg",
        "below the seabed",
    ),
    "draft beyond the hull": (_set("spar.draft", 216.4), "spar.draft", "less than the spar's length 216.4"),
    "keel in the seabed": (
        lambda t: _set("site.water_depth", 150.0)(t),
        "spar.draft",
        "less than site.water_depth",
    ),
    "cg above the hull": (_set("spar.cg_above_keel", 300.0), "spar.cg_above_keel", "less than the spar's length"),
    "two diameter forms": (_set("spar.sections[0].top_diameter", 30.0), "spar.sections[0].diameter", "not both"),
    "half a taper": (
        lambda t: (_delete("spar.sections[0].diameter")(t), _set("spar.sections[0].top_diameter", 30.0)(t)),
        "spar.sections[0].bottom_diameter",
        "goes with top_diameter",
    ),
    "window past the end": (
        _set("simulation.output_window", [2400.0, 3700.0]),
        "simulation.output_window",
        "must end by",
    ),
    "window reversed": (_set("simulation.output_window", [3000.0, 2400.0]), "simulation.output_window", "t0 < t1"),
    "window negative": (_set("simulation.output_window", [-1.0, 2400.0]), "simulation.output_window[0]", ">= 0"),
    "window of three": (_set("simulation.output_window", [0.0, 1.0, 2.0]), "simulation.output_window", "two times"),
    "window shorter than a step": (
        _set("simulation.output_window", [3599.99, 3600.0]),
        "simulation.output_window",
        "one time step",
    ),
    "step longer than the run": (
        _set("simulation.time_step", 3600.0),
        "simulation.time_step",
        "less than simulation.duration",
    ),
    "ramp longer than the run": (_set("simulation.ramp_duration", 4000.0), "simulation.ramp_duration", "at most"),
    "rayleigh periods reversed": (
        _set("damping.rayleigh_periods", [100.0, 10.0]),
        "damping.rayleigh_periods",
        "T1 < T2",
    ),
}


@pytest.mark.parametrize("label", BAD_FILES)
def test_bad_files_name_the_file_and_the_field(label: str, tmp_path: Path) -> None:
    change, field, reason = BAD_FILES[label]
    table = copy.deepcopy(PAPER_A.data)
    change(table)
    path = tmp_path / "bad.toml"
    path.write_text(toml_dumps(table))
    if field is None:
        assert load_case(path).name == "bad"
        return
    error = case_error(lambda: load_case(path))
    assert error.file == str(path)
    assert error.field == field
    assert reason in error.reason
    assert str(path) in str(error) and field in str(error)


def test_a_case_without_name_needs_one_from_a_dict() -> None:
    table = copy.deepcopy(PAPER_A.data)
    del table["name"]
    error = case_error(lambda: Case(table))
    assert (error.file, error.field, error.reason) == ("<dict>", "name", "required key missing")


@pytest.mark.parametrize(
    ("overrides", "field", "reason"),
    [
        (["waves.height"], "waves.height", "DOTTED.PATH=VALUE"),
        (["=5"], "", "not a dotted path"),
        (["waves..height=5"], "waves..height", "not a dotted path"),
        (["waves.height[x]=5"], "waves.height[x]", "not a dotted path"),
        ({"waves height": 5}, "waves height", "not a dotted path"),
        (["waves.hieght=3"], "waves.hieght", "unknown key; valid keys of [waves]"),
        (["simulation.colour=3"], "simulation.colour", "unknown key; valid keys of [simulation]: time_step"),
        (["waves.height.x=1"], "waves.height.x", "waves.height is 7.0 (float), not a table"),
        (["mooring.segments[3].length=1"], "mooring.segments[3].length", "has 3 entries, no index 3"),
        (["mooring[0]=1"], "mooring[0]", "mooring is not an array"),
        (["waves.height=-1"], "waves.height", "must be >= 0 (got -1) (set by an override)"),
        (["waves.height=abc"], "waves.height", 'got the string "abc" (set by an override)'),
        (["waves.height=nan"], "waves.height", "must be a finite number, got nan"),
        (["waves.height=inf"], "waves.height", "must be a finite number, got inf"),
        (["waves.height=true"], "waves.height", "got the boolean true"),
        (["extends=paper-B"], "extends", "cannot be overridden"),
        (
                ["simulation.output_window=[2400.0, 3600.0]", "simulation.duration=1800"],
                "simulation.output_window",
                "must end by simulation.duration = 1800 s",
            ),
    ],
)
def test_bad_overrides_name_the_field(overrides: Any, field: str, reason: str) -> None:
    error = case_error(lambda: load_case("paper-A", overrides))
    assert error.file == "shipped:paper-A"
    assert error.field == field
    assert reason in error.reason


def test_unknown_shipped_case_lists_the_shipped_ones() -> None:
    error = case_error(lambda: load_case("paper-Z"))
    assert error.file == "shipped:paper-Z"
    assert "paper-A, paper-B" in error.reason


def test_missing_file_and_bad_toml(tmp_path: Path) -> None:
    error = case_error(lambda: load_case(tmp_path / "none.toml"))
    assert (error.file, error.field, error.reason) == (str(tmp_path / "none.toml"), "", "no such file")
    path = tmp_path / "broken.toml"
    path.write_text("name = 'x'\n[site\n")
    error = case_error(lambda: load_case(path))
    assert error.file == str(path) and error.reason.startswith("not valid TOML")


# --- extends ---------------------------------------------------------------------------------


def test_extends_merges_tables_and_replaces_arrays_of_tables(tmp_path: Path) -> None:
    path = tmp_path / "two-sections.toml"
    path.write_text(
        'extends = "paper-A"\n'
        "[waves]\nheight = 3.0\n"
        "[[spar.sections]]\nlength = 100.0\ndiameter = 40.0\n"
        "[[spar.sections]]\nlength = 120.0\nbottom_diameter = 40.0\ntop_diameter = 30.0\n"
    )
    case = load_case(path)
    assert case.name == "two-sections"  # name and description are not inherited
    assert case.data["description"] == ""
    assert case.data["waves"] == {**PAPER_A.data["waves"], "height": 3.0}
    assert [s["length"] for s in case.data["spar"]["sections"]] == [100.0, 120.0]
    assert case.data["mooring"] == PAPER_A.data["mooring"]


def test_extends_a_chain_and_relative_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "cases").mkdir()
    (tmp_path / "cases" / "base.toml").write_text('extends = "paper-B"\n[damping]\nratio = 0.02\n')
    (tmp_path / "cases" / "child.toml").write_text('extends = "base.toml"\nname = "child"\n[waves]\nperiod = 10.0\n')
    monkeypatch.chdir(tmp_path)  # relative to the file, not to the working directory
    case = load_case("cases/child.toml")
    assert case.source == "cases/child.toml"
    assert case.get("mooring.initial_horizontal_force") == 2.0e6
    assert case.get("damping.ratio") == 0.02
    assert case.get("waves.period") == 10.0
    assert case.name == "child"


def test_extends_errors_blame_the_right_file(tmp_path: Path) -> None:
    (tmp_path / "base.toml").write_text('extends = "paper-A"\n[waves]\nheight = -7.0\n')
    (tmp_path / "child.toml").write_text('extends = "base.toml"\n[waves]\nperiod = -1.0\n')
    (tmp_path / "good-child.toml").write_text('extends = "base.toml"\n[waves]\nheight = 1.0\n')
    error = case_error(lambda: load_case(tmp_path / "child.toml"))
    assert (error.file, error.field) == (str(tmp_path / "base.toml"), "waves.height")
    assert load_case(tmp_path / "good-child.toml").get("waves.height") == 1.0
    (tmp_path / "other.toml").write_text('extends = "base.toml"\n[spar]\nweight = "heavy"\n')
    error = case_error(lambda: load_case(tmp_path / "other.toml"))
    assert (error.file, error.field) == (str(tmp_path / "other.toml"), "spar.weight")


def test_checks_across_fields_blame_the_last_setter_and_say_where_each_came_from(tmp_path: Path) -> None:
    # The window comes from paper-A, the duration that breaks it from the child: the child is
    # blamed (a grandchild that touches neither leaves the blame with the child).
    (tmp_path / "windowed.toml").write_text('extends = "paper-A"\n[simulation]\noutput_window = [2400.0, 3600.0]\n')
    (tmp_path / "child.toml").write_text('extends = "windowed.toml"\n[simulation]\nduration = 100.0\n')
    (tmp_path / "grandchild.toml").write_text('extends = "child.toml"\n[waves]\nheight = 3.0\n')
    child = str(tmp_path / "child.toml")
    for name in ("child.toml", "grandchild.toml"):
        error = case_error(lambda name=name: load_case(tmp_path / name))
        assert (error.file, error.field) == (child, "simulation.output_window")
        assert error.reason.endswith(
            f"(simulation.output_window set in {tmp_path / 'windowed.toml'}; simulation.duration set in {child})"
        )
    # An override against the file: the loaded file is named, and which value the override set.
    error = case_error(lambda: load_case("paper-A", ["simulation.time_step=4000"]))
    assert (error.file, error.field) == ("shipped:paper-A", "simulation.time_step")
    assert error.reason.endswith("(simulation.time_step set by an override; simulation.duration set in shipped:paper-A)")
    # One entry of an array set by an override: the array's other entries keep their file,
    # and the override is named among the values the check compared.
    error = case_error(lambda: load_case("paper-A", ["spar.sections[0].length=150"]))
    assert (error.file, error.field) == ("shipped:paper-A", "spar.draft")
    assert error.reason.endswith("(spar.draft set in shipped:paper-A; spar.sections set by an override)")
    # A key an override unset (None, back to its default) is said to be so, not "set".
    error = case_error(
        lambda: load_case("paper-jonswap", {"waves.spreading_exponent": 2.0, "waves.direction_count": None})
    )
    assert error.field == "waves.direction_count"
    assert error.reason.endswith(
        "(waves.direction_count unset by an override; waves.spreading_exponent set by an override)"
    )
    # A required key of an array entry unset by an override: the override, not the file.
    (tmp_path / "plain.toml").write_text('extends = "paper-A"\n')
    error = case_error(lambda: load_case(tmp_path / "plain.toml", {"mooring.segments[1].length": None}))
    assert (error.file, error.field) == (str(tmp_path / "plain.toml"), "mooring.segments[1].length")
    assert error.reason.endswith("(unset by an override)")
    # A default against a value given, and both given in one file (no notes).
    spread = load_case("paper-jonswap").to_toml().replace("direction_count = 1\n", "spreading_exponent = 2.0\n")
    (tmp_path / "own.toml").write_text(spread)
    text = PAPER_A.to_toml().replace("duration = 3600.0", "duration = 100.0\nramp_duration = 400.0")
    (tmp_path / "both.toml").write_text(text)
    own = str(tmp_path / "own.toml")
    error = case_error(lambda: load_case(own))
    assert (error.file, error.field) == (own, "waves.direction_count")
    assert error.reason.endswith(f"(waves.direction_count is the default; waves.spreading_exponent set in {own})")
    error = case_error(lambda: load_case(tmp_path / "both.toml"))
    assert (error.file, error.field) == (str(tmp_path / "both.toml"), "simulation.ramp_duration")
    assert error.reason == "must be at most simulation.duration = 100 s (got 400)"


def test_an_array_entry_override_leaves_the_other_entries_blamed_on_their_file(tmp_path: Path) -> None:
    (tmp_path / "parent.toml").write_text(
        PAPER_A.to_toml().replace("weight_per_length = 25000.0", "weight_per_length = -25000.0")
    )
    (tmp_path / "child.toml").write_text('extends = "parent.toml"\n[damping]\nratio = 0.02\n')
    for overrides in ([], ["mooring.segments[2].length=700"]):
        error = case_error(lambda overrides=overrides: load_case(tmp_path / "child.toml", overrides))
        assert (error.file, error.field) == (str(tmp_path / "parent.toml"), "mooring.segments[1].weight_per_length")


def test_extends_errors(tmp_path: Path) -> None:
    (tmp_path / "a.toml").write_text('extends = "b.toml"\n')
    (tmp_path / "b.toml").write_text('extends = "a.toml"\n')
    error = case_error(lambda: load_case(tmp_path / "a.toml"))
    assert error.field == "extends" and "extends itself" in error.reason
    (tmp_path / "c.toml").write_text('extends = "paper-Q"\n')
    error = case_error(lambda: load_case(tmp_path / "c.toml"))
    assert (error.file, error.field) == (str(tmp_path / "c.toml"), "extends")
    assert 'no shipped case named "paper-Q"' in error.reason
    (tmp_path / "d.toml").write_text('extends = "missing.toml"\n')
    error = case_error(lambda: load_case(tmp_path / "d.toml"))
    assert (error.field, error.reason) == ("extends", f"no such file: {tmp_path / 'missing.toml'}")
    (tmp_path / "e.toml").write_text("extends = 3\n")
    assert case_error(lambda: load_case(tmp_path / "e.toml")).field == "extends"


# --- docs ------------------------------------------------------------------------------------


def test_case_format_doc_lists_every_key_in_its_table() -> None:
    sections: dict[str, str] = {}
    heading = ""
    for line in DOCS.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
        else:
            sections[heading] = sections.get(heading, "") + line + "\n"
    missing = []
    for key in schema_keys():
        # A line's own segments and points are [mooring]'s, documented once.
        key = key.replace("mooring.lines[].segments[]", "mooring.segments[]")
        key = key.replace("mooring.lines[].points[]", "mooring.points[]")
        if "[]." in key:
            table, token = key.split("[].")
            heading = f"[[{table}]]"
        elif "." in key:
            table, _, token = key.partition(".")
            heading = f"[{table}]"
        else:
            heading, token = "Top level", key
        row = f"`{token}`" if "." in token else f"| `{token}` |"  # inertia.roll: inside the inertia row
        if row not in sections.get(heading, ""):
            missing.append(key)
    assert not missing


def test_the_rust_reference_case_file_is_what_paper_a_resolves_to() -> None:
    # crates/spardyn-sim/tests/reference_case.rs compares the Rust reference case (the tests' and
    # benches' paper-A, built in code) with this file; here the file is checked against the
    # shipped TOML, so neither copy can drift. Regenerate: json.dumps(load_case("paper-A").native(),
    # indent=2, sort_keys=True) + "\n" into tests/data/paper-A.native.json.
    path = Path(__file__).parent / "data" / "paper-A.native.json"
    expected = json.dumps(load_case("paper-A").native(), indent=2, sort_keys=True) + "\n"
    assert path.read_text(encoding="utf-8") == expected, f"{path} is stale"
