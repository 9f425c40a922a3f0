"""RAFT YAML designs as spardyn cases: the members' mass against closed forms, an OC3-Hywind design
(written here, as RAFT's designs/OC3spar.yaml gives it) against the shipped oc3-hywind case,
and what is not carried over."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

import spardyn
from spardyn import cli
from spardyn.raft import GRAVITY, member_mass, parse_raft, read_raft

OC3 = """\
type: input file for RAFT
name: 5MW with OC3-Hywind spar
settings: {min_freq: 0.005, max_freq: 0.40}
site: {water_depth: 320, rho_water: 1025.0, rho_air: 1.225}
cases:
    keys : [wind_speed, wind_heading, turbulence, turbine_status, yaw_misalign, wave_spectrum, wave_period, wave_height, wave_heading]
    data :
        - [10, 0, 0.1, operating, 0, JONSWAP,  8, 2, 0]
        - [14, 0, 0.1, operating, 0, JONSWAP, 10, 6, 30]
turbine:
    mRNA: 350000
    IxRNA: 35444067
    IrRNA: 26159984.0
    xCG_RNA: 0
    hHub: 90.0
    Fthrust: 800.0E3
    tower:
        name: tower
        rA: [0, 0, 10]
        rB: [0, 0, 87.6]
        shape: circ
        stations: [10, 17.76, 25.52, 33.28, 41.04, 48.8, 56.56, 64.32, 72.08, 79.84, 87.6]
        d: [6.5, 6.237, 5.974, 5.711, 5.448, 5.185, 4.922, 4.659, 4.396, 4.133, 3.870]
        t: [0.027, 0.0262, 0.0254, 0.0246, 0.0238, 0.023, 0.0222, 0.0214, 0.0206, 0.0198, 0.0190]
        rho_shell: 8500
platform:
    potModMaster: 1
    yaw_stiffness: 98340000.0
    members:
      - name: center_spar
        type: 2
        rA: [0, 0, -120]
        rB: [0, 0, 10]
        shape: circ
        stations: [-120, -12, -4, 10]
        d: [9.4, 9.4, 6.5, 6.5]
        t: 0.027
        Cd: 0.8
        Ca: 1.0
        CdEnd: 0.6
        CaEnd: 0.6
        rho_shell: 8500
        l_fill: [52.9, 0.0, 0.0]
        rho_fill: [1800.0, 0.0, 0.0]
        cap_stations: [-120]
        cap_t: [0.2]
        cap_d_in: [0]
mooring:
    water_depth: 320
    points:
        - {name: a1, type: fixed, location: [853.87, 0.0, -320.0], anchor_type: drag}
        - {name: a2, type: fixed, location: [-426.935, 739.47311, -320.0], anchor_type: drag}
        - {name: a3, type: fixed, location: [-426.935, -739.47311, -320.0], anchor_type: drag}
        - {name: f1, type: vessel, location: [5.2, 0.0, -70.0]}
        - {name: f2, type: vessel, location: [-2.6, 4.5033, -70.0]}
        - {name: f3, type: vessel, location: [-2.6, -4.5033, -70.0]}
    lines:
        - {name: line1, endA: a1, endB: f1, type: main, length: 902.2}
        - {name: line2, endA: a2, endB: f2, type: main, length: 902.2}
        - {name: line3, endA: a3, endB: f3, type: main, length: 902.2}
    line_types:
        - {name: main, diameter: 0.09, mass_density: 77.7066, stiffness: 384.243e6, breaking_load: 1e8, transverse_drag: 1.6}
    anchor_types:
        - {name: drag, mass: 1e3}
"""


@pytest.fixture(scope="module")
def design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("raft") / "OC3spar.yaml"
    path.write_text(OC3)
    return path


def test_a_ballasted_capped_cylinder_against_its_closed_forms() -> None:
    # A cylinder of outer radius 5 m, wall 0.05 m, 110 m long (z -100 to 10), 30 m of ballast
    # from its bottom, a 0.5 m solid cap on its keel.
    ro, ri, length = 5.0, 4.95, 110.0
    member = {
        "rA": [0, 0, -100], "rB": [0, 0, 10], "stations": [0, 1], "d": 2 * ro, "t": ro - ri,
        "rho_shell": 7850.0, "l_fill": 30.0, "rho_fill": 2000.0, "cap_stations": [0], "cap_t": [0.5], "cap_d_in": [0],
    }
    parts = [
        # (mass, CG, transverse inertia about its own CG, axial): thin-walled tube, solid cylinders
        (7850 * math.pi * (ro**2 - ri**2) * length, -45.0, (ro**2 + ri**2) / 4 + length**2 / 12, (ro**2 + ri**2) / 2),
        (2000 * math.pi * ri**2 * 30.0, -85.0, ri**2 / 4 + 30.0**2 / 12, ri**2 / 2),
        (7850 * math.pi * ri**2 * 0.5, -99.75, ri**2 / 4 + 0.5**2 / 12, ri**2 / 2),
    ]
    mass = sum(m for m, *_ in parts)
    cg = sum(m * z for m, z, *_ in parts) / mass
    transverse = sum(m * (k + (z - cg) ** 2) for m, z, k, _ in parts)
    axial = sum(m * k for m, _, _, k in parts)
    computed = member_mass(member)
    # Gauss-Legendre on linear diameters is exact: agreement to rounding.
    assert computed.mass == pytest.approx(mass, rel=1e-12)
    assert computed.cg == pytest.approx(cg, rel=1e-12)
    assert computed.transverse == pytest.approx(transverse, rel=1e-12)
    assert computed.axial == pytest.approx(axial, rel=1e-12)


def test_the_oc3_design_becomes_a_case_that_loads(design: Path) -> None:
    imported = read_raft(design)
    spar = imported.case["spar"]
    assert spar["draft"] == 120.0
    assert [section.get("diameter") for section in spar["sections"]] == [9.4, None, 6.5]
    assert [section["length"] for section in spar["sections"]] == [108.0, 8.0, 14.0]
    assert spar["sections"][1]["bottom_diameter"] == 9.4 and spar["sections"][1]["top_diameter"] == 6.5
    assert spar["sections"][0]["inertia_coefficient"] == 2.0 and spar["sections"][0]["drag_coefficient"] == 0.8
    assert spar["additional_stiffness"][5][5] == 98340000.0
    # The tower's shell: 249,646 kg with its CG 43.35 m above the still-water level, as the
    # shipped oc3-hywind case's notes give it for this geometry and density.
    tower, rna = spar["masses"]
    assert tower["mass"] == pytest.approx(249646.0, rel=2e-6) and tower["position"][2] == pytest.approx(43.35, abs=0.005)
    assert rna == {"name": "rna", "mass": 350000.0, "position": [0.0, 0.0, 90.0],
                   "inertia": {"roll": 35444067.0, "pitch": 26159984.0, "yaw": 26159984.0}}
    # The platform: NREL/TP-500-47535 gives 7,466,330 kg; RAFT's shell, ballast and cap 0.3 % more.
    assert spar["weight"] / GRAVITY == pytest.approx(7466330.0, rel=0.005)
    (first, *_) = imported.case["mooring"]["lines"]
    assert first["anchor"] == [853.87, 0.0] and first["fairlead"] == [5.2, 0.0, -70.0]
    (chain,) = first["segments"]
    # In water: (77.7066 - 1025 pi 0.09^2 / 4) kg/m x 9.81 m/s^2.
    assert chain["weight_per_length"] == pytest.approx((77.7066 - 1025 * math.pi * 0.0081 / 4) * 9.81, rel=1e-14)
    assert chain["axial_stiffness"] == 384.243e6 and chain["minimum_breaking_load"] == 1e8
    assert imported.case["waves"] == {"kind": "jonswap", "significant_height": 2.0, "peak_period": 8.0, "heading": 0.0}
    assert imported.case["hydrodynamics"]["heave_added_mass"] == "ends"
    path = design.with_suffix(".toml")
    path.write_text(imported.to_toml())
    case = spardyn.load_case(path)
    assert case.get("spar.draft") == 120.0


def test_the_imported_oc3_has_the_shipped_cases_periods(design: Path) -> None:
    path = design.with_name("imported.toml")
    path.write_text(read_raft(design).to_toml())
    imported, shipped = spardyn.periods(path)["eigen"], spardyn.periods("oc3-hywind")["eigen"]
    # Both describe OC3-Hywind: surge, heave and pitch within 2 %. Yaw differs: the definition's
    # platform yaw inertia (1.64e8 kg m^2) is not that of RAFT's shell and ballast (9.0e7).
    for dof in ("surge", "heave", "pitch"):
        assert imported[dof] == pytest.approx(shipped[dof], rel=0.02), dof


def test_what_is_not_carried_over_is_listed(design: Path) -> None:
    import yaml

    raw = yaml.safe_load(OC3)
    raw["platform"]["members"].append(
        {"name": "pontoon", "rA": [10, 0, -20], "rB": [30, 0, -20], "stations": [0, 1], "d": 2.0, "shape": "circ"}
    )
    imported = parse_raft(raw, "design.yaml", case_index=1)
    listed = "\n".join(imported.not_carried)
    for words in ("pontoon: off the axis", "aerodynamics", "drag and added-mass", "environmental cases 0", "case 1's wind"):
        assert words in listed, words
    assert imported.case["waves"]["heading"] == 30.0 and imported.case["waves"]["significant_height"] == 6.0
    assert "# Not carried over:" in imported.to_toml() and "# - platform member pontoon" in imported.to_toml()


def test_the_command(design: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "case.toml"
    assert cli.main(["import", "raft", str(design), "--out", str(out), "--case-index", "1"]) == 0
    err = capsys.readouterr().err
    assert "spardyn: warning: not carried over: the turbine's aerodynamics" in err and f"wrote {out}" in err
    assert spardyn.load_case(out).get("waves.peak_period") == 10.0
    assert cli.main(["import", "raft", str(design), "--case-index", "5"]) == 2
    assert "--case-index 5: the design has cases 0 to 1" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("site: {water_depth: 100}\nplatform: {members: []}\n", "no circular member on the vertical axis"),
        ("just text", "not a RAFT design"),
        ("site: [1, 2\n", "not YAML"),
        ("platform: {members: []}\n", "site.water_depth: must be given"),
    ],
)
def test_bad_designs_are_errors_naming_the_file(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(spardyn.InputError, match=message):
        read_raft(path)
