"""The shipped ``oc3-hywind`` case against the published numbers of its definition and of FAST
(J. Jonkman, NREL/TP-500-47535, 2010; FAST's eigen-analysis as WISDEM's verification table gives
it): the system's mass and CG, the lines' stiffness about the undisplaced position (1 %), the
natural periods (2 % surge, heave, yaw; 3 % roll, pitch), the still-water equilibrium and the
fairlead tensions."""

from __future__ import annotations

import json

import numpy as np
import pytest

import spardyn
from spardyn import cli, validation_oc3
from spardyn.cases import load_case, shipped_cases


@pytest.fixture(scope="module")
def result() -> validation_oc3.Check:
    return validation_oc3.check()


def test_oc3_is_shipped_and_loads_by_name() -> None:
    assert "oc3-hywind" in shipped_cases()
    case = load_case("oc3-hywind")
    assert case.name == "oc3-hywind"
    assert case.data["mooring"]["headings"] == [0.0, 120.0, 240.0]


def test_the_system_is_the_definitions() -> None:
    # 7,466,330 kg platform + 249,718 kg tower + 350,000 kg RNA = 8,066,048 kg, its CG "about
    # 78 m below SWL" (NREL/TP-500-47535).
    props = spardyn.mass_properties("oc3-hywind")
    assert props["mass"] == pytest.approx(8_066_048.0, rel=1e-12)
    assert props["cg"][2] == pytest.approx(-78.0, abs=0.05)
    np.testing.assert_array_equal(props["cg"][:2], [0.0, 0.0])


def test_the_buoyancy_is_the_definitions() -> None:
    # 8,029.21 m3 displaced (80.708 MN at rho 1025, g 9.80665).
    state = spardyn.info("oc3-hywind")
    assert state["displaced_volume"] == pytest.approx(8029.21, rel=1e-5)
    assert state["buoyancy"] == pytest.approx(80.708e6, rel=1e-4)


@pytest.mark.parametrize("name", list(validation_oc3.STIFFNESS))
def test_the_lines_stiffness_is_the_definitions(result: validation_oc3.Check, name: str) -> None:
    row = next(row for row in result.rows if row.name == name)
    assert abs(row.error) <= row.tolerance, f"{name}: {row.model:.6g} vs {row.published:.6g} ({row.error:+.3%})"


@pytest.mark.parametrize("dof", list(validation_oc3.PERIODS))
def test_the_natural_periods_are_fasts(result: validation_oc3.Check, dof: str) -> None:
    row = next(row for row in result.rows if row.name == f"T {dof}")
    assert abs(row.error) <= row.tolerance, f"{dof}: {row.model:.4g} s vs {row.published:.4g} s ({row.error:+.2%})"


def test_the_still_water_state_is_reported(result: validation_oc3.Check) -> None:
    # The weight and the buoyancy nearly balance with the chains' pull: the spar settles by
    # centimetres, without surge or tilt (the lines are symmetric), and the three lines carry
    # the same tension, more than their horizontal part.
    pose = result.equilibrium
    assert abs(pose[2]) < 0.5
    np.testing.assert_allclose(pose[[0, 1, 3, 4, 5]], 0.0, atol=1e-6)
    tensions = result.fairlead_tensions
    assert tensions.shape == (3,)
    np.testing.assert_allclose(tensions, tensions[0], rtol=1e-6)
    state = spardyn.info("oc3-hywind")
    assert np.all(tensions > state["equilibrium"]["horizontal_forces"])
    # At the equilibrium the chains' vertical pull is the buoyancy the weight does not carry,
    # the design draft's less the waterplane's K33 z for the heave z.
    pull = -state["equilibrium"]["mooring_force"][2]
    heave = state["hydrostatic_stiffness"][2, 2] * pose[2]
    assert pull == pytest.approx(state["buoyancy"] - state["weight"] - heave, rel=1e-6)


def test_validate_prints_the_comparison(capsys: pytest.CaptureFixture[str], result: validation_oc3.Check) -> None:
    status = cli.main(["validate", "oc3-hywind", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert status == (0 if result.passed else 1)
    assert out["passed"] is result.passed
    assert [row["name"] for row in out["rows"]] == [row.name for row in result.rows]
    cli.main(["validate", "oc3-hywind"])
    text = capsys.readouterr().out
    assert text.startswith("## OC3-Hywind against FAST") and "| T pitch |" in text
