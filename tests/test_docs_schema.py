"""The documentation reachable from an installed package: ``spardyn docs``, the help text, and the
case file's JSON Schema, generated from the schema the loader checks and shipped with the
package, against which every shipped case validates."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import jsonschema
import pytest

import spardyn
from spardyn import cli
from spardyn.cases.json_schema import case_json_schema, case_json_schema_text
from spardyn.commands import docs

CASES = Path(spardyn.__file__).parent / "cases"
SHIPPED = Path(spardyn.__file__).parent / "data" / "case.schema.json"


@pytest.fixture(scope="module")
def validator() -> jsonschema.Draft202012Validator:
    schema = case_json_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_the_shipped_schema_is_the_generated_one() -> None:
    assert SHIPPED.read_text(encoding="utf-8") == case_json_schema_text(), (
        "python/spardyn/data/case.schema.json is stale: spardyn docs schema --out python/spardyn/data/case.schema.json"
    )


@pytest.mark.parametrize("name", spardyn.shipped_cases())
def test_every_shipped_case_validates(validator: jsonschema.Draft202012Validator, name: str) -> None:
    with (CASES / f"{name}.toml").open("rb") as file:
        case = tomllib.load(file)
    assert [error.message for error in validator.iter_errors(case)] == []
    spardyn.load_case(name)  # and the loader takes it


def _paper_a() -> dict:
    with (CASES / "paper-A.toml").open("rb") as file:
        return tomllib.load(file)


@pytest.mark.parametrize(
    ("table", "key", "value", "message"),
    [
        ("site", "water_depth", -1.0, "less than or equal to the minimum of 0.0"),
        ("site", "depth", 900.0, "Additional properties are not allowed ('depth' was unexpected)"),
        ("damping", "ratio", "4 %", "is not of type 'number'"),
        ("simulation", "start", "sudden", "is not one of ['ramp', 'abrupt']"),
        ("simulation", "record_interval", 2.5, "is not of type 'integer'"),
        ("stiffness", "coupled", 1, "is not of type 'boolean'"),
        ("simulation", "initial_displacement", [0.0] * 5, "is too short"),
    ],
)
def test_the_schema_refuses_what_the_loader_refuses(
    validator: jsonschema.Draft202012Validator, table: str, key: str, value: object, message: str
) -> None:
    case = _paper_a()
    case[table][key] = value
    errors = [error.message for error in validator.iter_errors(case)]
    assert any(message in error for error in errors), errors
    with pytest.raises(spardyn.CaseError, match=f"{table}.{key}"):
        spardyn.load_case("paper-A", {f"{table}.{key}": value})


def test_a_file_without_extends_needs_the_required_keys(validator: jsonschema.Draft202012Validator) -> None:
    case = _paper_a()
    del case["site"]["water_depth"]
    assert any("'water_depth' is a required property" in error.message for error in validator.iter_errors(case))
    assert list(validator.iter_errors({"extends": "paper-A", "damping": {"ratio": 0.03}})) == []


def test_an_irregular_sea_validates_by_its_kind(validator: jsonschema.Draft202012Validator) -> None:
    case = _paper_a()
    case["waves"] = {"kind": "jonswap", "significant_height": 6.0, "peak_period": 12.0}
    assert list(validator.iter_errors(case)) == []
    case["waves"]["height"] = 7.0  # a regular wave's key in a JONSWAP sea
    assert list(validator.iter_errors(case))


def test_units_are_in_the_descriptions() -> None:
    site = case_json_schema()["else"]["properties"]["site"]["properties"]
    assert site["water_depth"]["description"] == "unit: m"
    assert site["water_density"]["default"] == 1025.0


def test_docs_prints_where_the_documentation_is(capsys: pytest.CaptureFixture[str], monkeypatch) -> None:
    # Run from a checkout (an editable install): its docs/ beside python/spardyn.
    checkout = Path(__file__).resolve().parents[1]
    monkeypatch.setattr(docs, "package_directory", lambda: checkout / "python" / "spardyn")
    assert cli.main(["docs"]) == 0
    out = capsys.readouterr().out
    assert f"documentation: {checkout / 'docs'}" in out and "case-format.md" in out and "outputs.md" in out
    assert str(checkout / "python" / "spardyn" / "data" / "case.schema.json") in out
    monkeypatch.undo()
    monkeypatch.setattr(docs, "docs_directory", lambda: None)  # an installed wheel
    assert cli.main(["docs"]) == 0
    out = capsys.readouterr().out
    assert "not installed with the package" in out and "spardyn docs keys" in out


def test_docs_keys_and_schema(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["docs", "keys"]) == 0
    rows = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()}
    assert rows["site.water_depth"].split()[1:] == ["number", "required", ">", "0;", "unit:", "m"]
    assert rows["site.water_density"].split()[1:3] == ["number", "1025.0"]
    assert "one of regular, jonswap, pierson_moskowitz, table" in rows["waves.kind"]
    assert "mooring.segments[].weight_per_length" in rows and "waves.significant_height" in rows
    assert cli.main(["docs", "schema"]) == 0
    assert json.loads(capsys.readouterr().out) == case_json_schema()
    out = tmp_path / "case.schema.json"
    assert cli.main(["docs", "schema", "--out", str(out)]) == 0
    assert out.read_text() == case_json_schema_text()


def test_help_says_irregular_seas_and_points_to_spardyn_docs(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        cli.main(["--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "regular and irregular seas" in text and "spardyn docs" in text
    assert "docs/case-format.md" not in text
