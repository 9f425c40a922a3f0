"""One unit convention across the commands: SI with angles in rad in every table, JSON and file;
``--degrees`` shows the rotations of the printed tables in degrees. And the units of the case
keys, against the schema."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import spardyn
from spardyn import cli
from spardyn.cases import schema_keys
from spardyn.results import summary_table
from spardyn.sweeps.table import sweep_table
from spardyn.units import CASE_KEY_UNITS, case_key_unit, dof_units

SHORT = {
    "simulation.duration": 60.0,
    "simulation.ramp_duration": 10.0,
    "simulation.output_window": [20.0, 60.0],
    "simulation.time_step": 0.1,
}


def test_run_prints_rad_and_degrees_on_request(fake_core, capsys: pytest.CaptureFixture[str]) -> None:
    summary = {"pitch": {"max": 0.01, "min": -0.02, "tz": 12.5, "upcrossings": 7}, "surge": {"max": 2.0}}
    rad = summary_table(summary).splitlines()
    deg = summary_table(summary, degrees=True).splitlines()
    assert rad[0].split()[:4] == ["dof", "unit", "max", "min"]
    assert rad[1].split()[:3] == ["surge", "m", "2"] and deg[1].split()[:3] == ["surge", "m", "2"]
    assert rad[2].split()[:4] == ["pitch", "rad", "0.01", "-0.02"]
    # 0.01 rad = 0.572958 deg (180/pi); tz (s) and the count do not change.
    assert deg[2].split()[:4] == ["pitch", "deg", f"{math.degrees(0.01):.6g}", f"{math.degrees(-0.02):.6g}"]
    assert deg[2].split()[-2:] == rad[2].split()[-2:] == ["12.5", "7"]
    assert cli.main(["run", "--degrees"]) == 0
    rows = {line.split()[0]: line.split()[1] for line in capsys.readouterr().out.splitlines()[2:8]}
    assert rows == {"surge": "m", "sway": "m", "heave": "m", "roll": "deg", "pitch": "deg", "yaw": "deg"}


def test_sweep_table_is_in_rad_like_run_and_in_degrees_on_request() -> None:
    dataset = spardyn.sweep(spardyn.load_case("paper-A", SHORT), grid={"waves.height": [3.0, 5.0]}, threads=1)
    rad, deg = sweep_table(dataset).splitlines(), sweep_table(dataset, degrees=True).splitlines()
    assert "pitch amp (rad)" in rad[1] and "pitch amp (deg)" in deg[1]
    pitch = dataset["pitch_amplitude"].values
    assert f"{pitch[0]:.6g}" in rad[2] and f"{math.degrees(pitch[0]):.6g}" in deg[2]


def test_the_sweep_command_takes_degrees(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "spec.toml"
    spec.write_text('base = "paper-A"\n[grid]\n"waves.height" = [3.0]\n')
    sets = [item for key, value in SHORT.items() for item in ("--set", f"{key}={value}")]
    assert cli.main(["sweep", str(spec), "--degrees", "--threads", "1", *sets]) == 0
    assert "pitch amp (deg)" in capsys.readouterr().out


def test_every_numeric_case_key_has_a_unit_or_mixes_them() -> None:
    keys = set(schema_keys())
    assert set(CASE_KEY_UNITS) <= keys  # no unit for a key the schema does not have
    mixed = {"spar.additional_stiffness", "spar.additional_damping", "simulation.initial_displacement", "simulation.initial_velocity"}
    from spardyn.cases.json_schema import case_json_schema

    def numeric(schema: dict, prefix: str = "") -> set[str]:
        found: set[str] = set()
        for variant in schema.get("oneOf", []):
            found |= numeric(variant, prefix)
        if "anyOf" in schema:
            found |= numeric(schema["anyOf"][1], prefix)
        for key, child in schema.get("properties", {}).items():
            path = f"{prefix}.{key}" if prefix else key
            items = child.get("items", {})
            if child.get("type") in ("number", "integer") or items.get("type") in ("number", "integer"):
                found.add(path)
            if child.get("type") == "array" and "properties" in items:
                found |= numeric(items, f"{path}[]")
            found |= numeric(child, path) if "properties" in child or "oneOf" in child or "anyOf" in child else set()
        return found

    numbers = numeric(case_json_schema()["else"])
    assert numbers - mixed == set(CASE_KEY_UNITS)


@pytest.mark.parametrize(
    ("path", "unit"),
    [
        ("waves.height", "m"),
        ("mooring.segments[1].weight_per_length", "N/m"),
        ("mooring.lines[0].segments[2].axial_stiffness", "N"),
        ("current.heading", "degree"),
        ("spar.additional_stiffness", None),
        ("waves.kind", None),
    ],
)
def test_case_key_unit(path: str, unit: str | None) -> None:
    assert case_key_unit(path) == unit


def test_dof_units() -> None:
    assert dof_units() == ["m", "m", "m", "rad", "rad", "rad"]
    assert dof_units("Hz", 2) == ["m^2/Hz"] * 3 + ["rad^2/Hz"] * 3
    assert dof_units("m") == ["m/m"] * 3 + ["rad/m"] * 3
