"""The structure of a case: ``[[spar.masses]]`` assembled with the platform, the additional
matrices about the reference point, the axial (end) coefficients, and ``spardyn info``.
Every figure is checked against a hand computation (parallel-axis theorem, the map from the
reference point to the CG, the keel disc's closed form)."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest

import spardyn
from spardyn import cli
from spardyn.cases import Case, load_case
from spardyn.errors import CaseError

G = 9.81  # paper-A's gravity


def _paper_a(text: str) -> Case:
    return Case.from_toml('extends = "paper-A"\nname = "structure-test"\n' + text)


def _platform() -> tuple[float, float, float]:
    """paper-A's platform mass (kg), CG height from the still-water level (m) and pitch inertia."""
    data = load_case("paper-A").data["spar"]
    mass = data["weight"] / G
    info = spardyn.mass_properties("paper-A")
    return mass, data["cg_above_keel"] - data["draft"], float(info["inertia"][1, 1])


def test_paper_a_is_its_platform() -> None:
    mass, z_g, _ = _platform()
    props = spardyn.mass_properties("paper-A")
    assert props["mass"] == pytest.approx(mass, rel=1e-15)
    np.testing.assert_allclose(props["cg"], [0.0, 0.0, z_g], atol=1e-12)
    inertia = props["inertia"]
    assert inertia[0, 0] == inertia[1, 1] > inertia[2, 2] > 0.0
    assert not np.any(inertia - np.diag(np.diag(inertia)))


def test_a_lumped_mass_moves_the_cg_by_the_parallel_axis_theorem() -> None:
    # A 2e7 kg mass 50 m above the still-water level with its own pitch inertia 1e9: the CG at
    # (M z_p + m z) / (M + m), the pitch inertia I_p + I + M d_p^2 + m d^2 about it.
    mass, z_g, pitch = _platform()
    lumped, height, own = 2.0e7, 50.0, 1.0e9
    case = _paper_a(
        f"[[spar.masses]]\nname = \"deck\"\nmass = {lumped}\nposition = [0.0, 0.0, {height}]\n"
        f"inertia = {{roll = {own}, pitch = {own}, yaw = 3.0e8}}\n"
    )
    props = spardyn.mass_properties(case)
    total = mass + lumped
    centre = (mass * z_g + lumped * height) / total
    assert props["mass"] == pytest.approx(total, rel=1e-14)
    np.testing.assert_allclose(props["cg"], [0.0, 0.0, centre], rtol=1e-13, atol=1e-12)
    want = pitch + own + mass * (z_g - centre) ** 2 + lumped * (height - centre) ** 2
    assert props["inertia"][1, 1] == pytest.approx(want, rel=1e-13)
    assert props["inertia"][0, 0] == pytest.approx(want, rel=1e-13)
    # The model carries that system: its weight, the mass matrix and the CG the hull hangs from.
    state = spardyn.info(case)
    assert state["weight"] == pytest.approx(total * G, rel=1e-14)
    assert state["structural_mass"][4, 4] == pytest.approx(want, rel=1e-13)
    assert state["cg"][2] == pytest.approx(centre, rel=1e-13)


def test_balanced_off_axis_masses_give_products_of_inertia() -> None:
    # Two 1e6 kg masses at (a, 0, c) and (-a, 0, c): the CG stays on the axis, Ixz = 0 by
    # symmetry, yaw gains 2 m a^2; one at (a, 0, c) and one at (-a, 0, -c) relative to a point
    # on the axis give Ixz = -2 m a c about it.
    a, c, m = 10.0, 20.0, 1.0e6
    base = spardyn.mass_properties("paper-A")
    mass, z_g, _ = _platform()
    total = mass + 2 * m
    # Heights chosen so the pair's own centre is the platform's CG: the system CG stays there.
    case = _paper_a(
        f"[[spar.masses]]\nname = \"a\"\nmass = {m}\nposition = [{a}, 0.0, {z_g + c}]\n"
        f"[[spar.masses]]\nname = \"b\"\nmass = {m}\nposition = [{-a}, 0.0, {z_g - c}]\n"
    )
    props = spardyn.mass_properties(case)
    assert props["mass"] == pytest.approx(total, rel=1e-14)
    np.testing.assert_allclose(props["cg"], [0.0, 0.0, z_g], atol=1e-9)
    assert props["inertia"][0, 2] == pytest.approx(-2 * m * a * c, rel=1e-9)
    assert props["inertia"][2, 2] - base["inertia"][2, 2] == pytest.approx(2 * m * a * a, rel=1e-9)
    # The model takes the products of inertia into its mass matrix.
    assert spardyn.info(case)["structural_mass"][3, 5] == pytest.approx(-2 * m * a * c, rel=1e-9)


def test_an_off_axis_cg_is_reported_and_refused_by_the_model() -> None:
    text = '[[spar.masses]]\nname = "crane"\nmass = 1.0e6\nposition = [30.0, 0.0, 10.0]\n'
    mass, _, _ = _platform()
    with pytest.raises(CaseError) as error:
        _paper_a(text)
    assert error.value.field == "spar.masses"
    assert "off the hull's axis" in error.value.reason
    # The assembly alone reports it (the native call skips the case checks).
    raw = load_case("paper-A").native()
    raw["spar"]["masses"] = [{"name": "crane", "mass": 1.0e6, "position": [30.0, 0.0, 10.0], "inertia": {}}]
    from spardyn import _native

    props = _native.mass_properties(raw)
    assert props["cg"][0] == pytest.approx(30.0 * 1.0e6 / (mass + 1.0e6), rel=1e-14)
    with pytest.raises(spardyn.InputError) as core:
        _native.still_water(raw)
    assert core.value.field == "spar.masses"


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [
        ('[[spar.masses]]\nname = "x"\nmass = -1.0\nposition = [0.0, 0.0, 0.0]\n', "spar.masses[0].mass", "> 0"),
        ('[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0]\n', "spar.masses[0].position", "three"),
        ('[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0, 0.0]\nspin = 1\n', "spar.masses[0].spin", "unknown key"),
        (
            '[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0, 0.0]\ninertia = {pitch = -1.0}\n',
            "spar.masses[0].inertia.pitch",
            ">= 0",
        ),
        (
            ('[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0, 0.0]\n'
            '[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0, 0.0]\n'),
            "spar.masses[1].name",
            "duplicate",
        ),
        (
            '[spar]\nimbalance = "ballast"\n[[spar.masses]]\nname = "x"\nmass = 1.0\nposition = [0.0, 0.0, 0.0]\n',
            "spar.imbalance",
            "spar.masses",
        ),
        (
            '[[spar.masses]]\nname = "x"\nmass = 1.0e9\nposition = [0.0, 0.0, 500.0]\n',
            "spar.masses",
            "outside the hull's height",
        ),
        ('[spar]\nadditional_about = "keel"\n', "spar.additional_about", "reference_point"),
        ('[hydrodynamics]\nheave_added_mass = "ends"\n', "hydrodynamics.axial_added_mass_coefficient", "required"),
        ("[hydrodynamics]\naxial_added_mass_coefficient = 0.6\n", "hydrodynamics.axial_added_mass_coefficient", '"ends"'),
        (
            '[hydrodynamics]\nheave_added_mass = "ends"\naxial_added_mass_coefficient = -0.1\n',
            "hydrodynamics.axial_added_mass_coefficient",
            ">= 0",
        ),
        ("[hydrodynamics]\naxial_drag_coefficient = -1.0\n", "hydrodynamics.axial_drag_coefficient", ">= 0"),
    ],
)
def test_bad_structure_keys_are_named(text: str, field: str, words: str) -> None:
    with pytest.raises(CaseError) as error:
        _paper_a(text)
    assert error.value.field == field
    assert words in error.value.reason


def _matrix(entries: dict[tuple[int, int], float]) -> list[list[float]]:
    matrix = [[0.0] * 6 for _ in range(6)]
    for (i, j), value in entries.items():
        matrix[i][j] = value
    return matrix


def _toml_matrix(matrix: list[list[float]]) -> str:
    return "[" + ", ".join("[" + ", ".join(repr(v) for v in row) + "]" for row in matrix) + "]"


def test_a_spring_at_the_reference_point_couples_surge_and_pitch_at_the_cg() -> None:
    # k on the surge of the still-water point, h = -z_G above the CG: K11 = k, K15 = k h,
    # K55 = k h^2 at the CG (and sway-roll with the opposite sign); yaw is unchanged.
    k, yaw = 1.0e5, 9.834e7
    _, z_g, _ = _platform()
    h = -z_g
    given = _toml_matrix(_matrix({(0, 0): k, (1, 1): k, (5, 5): yaw}))
    about_cg = spardyn.info(_paper_a(f"[spar]\nadditional_stiffness = {given}\n"))["additional_stiffness"]
    about_o = spardyn.info(
        _paper_a(f'[spar]\nadditional_stiffness = {given}\nadditional_about = "reference_point"\n')
    )["additional_stiffness"]
    np.testing.assert_allclose(about_cg, _matrix({(0, 0): k, (1, 1): k, (5, 5): yaw}), atol=1e-6)
    want = _matrix(
        {(0, 0): k, (1, 1): k, (5, 5): yaw, (0, 4): k * h, (4, 0): k * h, (4, 4): k * h * h}
        | {(1, 3): -k * h, (3, 1): -k * h, (3, 3): k * h * h}
    )
    np.testing.assert_allclose(about_o, want, rtol=1e-12, atol=1e-3)


def test_the_ends_with_two_over_pi_are_the_keel_disc_of_a_plain_cylinder() -> None:
    # paper-A is one cylinder: its only end is the keel, whose Ca_ax rho (2/3) pi r^3 with
    # Ca_ax = 2/pi is rho D^3 / 6, the keel disc's added mass.
    keel = spardyn.info("paper-A")
    ends = spardyn.info(
        _paper_a(f'[hydrodynamics]\nheave_added_mass = "ends"\naxial_added_mass_coefficient = {2.0 / math.pi!r}\n')
    )
    diameter = load_case("paper-A").data["spar"]["sections"][0]["diameter"]
    disc = 1025.0 * diameter**3 / 6.0
    assert keel["added_mass"][2, 2] == pytest.approx(disc, rel=1e-14)
    assert ends["added_mass"][2, 2] == pytest.approx(disc, rel=1e-14)
    assert ends["periods"]["heave"] == pytest.approx(keel["periods"]["heave"], rel=1e-12)


def test_info_reports_the_still_water_state() -> None:
    state = spardyn.info("paper-A")
    periods = spardyn.periods("paper-A")["eigen"]
    assert state["periods"] == pytest.approx(periods, rel=1e-15)
    assert state["buoyancy"] == pytest.approx(1025.0 * G * state["displaced_volume"], rel=1e-14)
    for key in ("undisplaced", "equilibrium"):
        lines = state[key]
        assert lines["fairlead_tensions"].shape == (4,)
        assert np.all(lines["fairlead_tensions"] > lines["horizontal_forces"])
        stiffness = lines["mooring_stiffness"]
        assert stiffness[0, 0] > 0.0 and stiffness[0, 0] == pytest.approx(stiffness[1, 1], rel=1e-9)
    np.testing.assert_allclose(state["undisplaced"]["pose"], 0.0)


def test_the_info_command_prints_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["info", "--json"]) == 0
    out: dict[str, Any] = json.loads(capsys.readouterr().out)
    assert out["case"] == "paper-A"
    assert set(out) >= {"mass", "cg", "inertia", "undisplaced", "equilibrium", "periods"}
    assert cli.main(["info"]) == 0
    text = capsys.readouterr().out
    assert "fairlead tensions (kN)" in text and "CG [" in text


def test_the_fairleads_hang_from_the_systems_cg() -> None:
    # mooring.fairlead_above_cg is measured from the system's CG: a heavy deck mass raises it,
    # and the fairleads with it; past the still water the error says so with the system's CG.
    mass, z_g, _ = _platform()
    lumped, height = 2.0e9, 17.0
    centre = (mass * z_g + lumped * height) / (mass + lumped)
    deck = f'[[spar.masses]]\nname = "deck"\nmass = {lumped}\nposition = [0.0, 0.0, {height}]\n'
    with pytest.raises(CaseError) as error:
        _paper_a(deck)
    assert error.value.field == "mooring.fairlead_above_cg"
    assert f"the depth of the system's CG (the platform's and spar.masses') - mooring.fairlead_above_cg = {-centre:.6g}" in (
        error.value.reason
    )
    assert "at or above the water" in error.value.reason
