"""``spardyn import moordyn``: MoorDyn input files as a case's ``[mooring]`` table.

The OC3-Hywind deck under tests/data was written for these tests from the public definition
(Jonkman 2010): three 902.2 m chains of 0.09 m, 77.7066 kg/m and EA 384.243e6 N, anchors on the
320 m seabed at 853.87 m, fairleads 5.2 m off the axis and 70 m deep; weight in water 698.094 N/m.
"""

from __future__ import annotations

import copy
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from spardyn.moordyn import DEFAULT_GRAVITY, MoorDynError, parse_moordyn, read_moordyn

OC3 = Path(__file__).parent / "data" / "oc3-hywind-moordyn.dat"


def _deck(line_types: str, points: str, lines: str, options: str = "300 WtrDpth\n") -> str:
    """A v2 file from the rows of its sections."""
    return (
        "--------------------- MoorDyn Input File -----------------------\n"
        "a test deck\n"
        "---------------------- LINE TYPES ------------------------------\n"
        "TypeName Diam MassDen EA BA/-zeta EI Cd Ca CdAx CaAx\n"
        "(name) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)\n"
        f"{line_types}"
        "---------------------- POINTS ----------------------------------\n"
        "ID Attachment X Y Z Mass Volume CdA Ca\n"
        "(#) (word) (m) (m) (m) (kg) (m^3) (m^2) (-)\n"
        f"{points}"
        "---------------------- LINES -----------------------------------\n"
        "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n"
        "(#) (name) (#) (#) (m) (-) (-)\n"
        f"{lines}"
        "---------------------- OPTIONS ---------------------------------\n"
        f"{options}"
        "------------------------- need this line -----------------------\n"
    )


# Zero hydrodynamics, so that only what the test adds is "not carried over".
_WIRE = "wire 0.1 40.0 5e8 0 0 0 0 0 0\n"
_CHAIN = "chain 0.09 77.7066 384.243e6 0 0 0 0 0 0\n"


# --- OC3-Hywind ----------------------------------------------------------------------------


def test_oc3_lines_carry_the_published_numbers() -> None:
    mooring = read_moordyn(OC3).mooring
    (segment,) = mooring["segments"]
    assert segment["length"] == 902.2
    assert segment["diameter"] == 0.09
    assert segment["axial_stiffness"] == 384.243e6
    assert segment["weight_per_length"] == pytest.approx(698.094, rel=1e-3)  # the report's weight in water
    assert "points" not in mooring
    lines = mooring["lines"]
    assert len(lines) == 3
    for line, heading in zip(lines, (0.0, 120.0, 240.0), strict=True):
        x, y = line["anchor"]
        assert math.hypot(x, y) == pytest.approx(853.87, rel=1e-9)
        assert math.degrees(math.atan2(y, x)) % 360.0 == pytest.approx(heading, abs=1e-6)
        fx, fy, fz = line["fairlead"]
        assert math.hypot(fx, fy) == pytest.approx(5.2, rel=1e-7)
        assert math.degrees(math.atan2(fy, fx)) % 360.0 == pytest.approx(heading, abs=1e-5)
        assert fz == -70.0
        assert set(line) == {"fairlead", "anchor"}  # the segments are the common ones


def test_oc3_toml_reads_back_and_states_its_sources() -> None:
    imported = read_moordyn(OC3)
    text = imported.to_toml()
    assert tomllib.loads(text) == {"mooring": imported.mooring}
    comments = text[: text.index("\n[mooring]\n")]
    assert all(line.startswith("#") or not line for line in comments.splitlines())
    assert "Water density 1025 kg/m^3 (OPTIONS rho" in comments
    assert "gravity 9.80665 m/s^2 (OPTIONS g" in comments
    assert "water depth 320 m (OPTIONS WtrDpth" in comments
    assert "mooring.lines[1]: MoorDyn line 2, fairlead point 5 to anchor point 2" in comments


def test_oc3_lists_what_is_not_carried_over() -> None:
    imported = read_moordyn(OC3)
    listed = "\n".join(imported.not_carried)
    for item in ("BA/-zeta = -0.8", "Cd = 1.6", "Ca = 1.0", "CdAx = 0.1", "NumSegs", "dtM = 0.001", "kbot = 3.0e6"):
        assert item in listed
    assert "CaAx" not in listed and "EI" not in listed  # zeros: nothing lost
    assert "OUTPUTS: FairTen1, FairTen2, FairTen3" in listed
    comments = imported.to_toml().split("\n[mooring]\n")[0]
    for item in imported.not_carried:
        assert f"# - {item}" in comments


def test_weight_in_water_halves_for_a_line_twice_as_dense_as_water() -> None:
    # Mass per length twice the displaced water's: the weight in water is half the weight in air.
    density, diameter = 1000.0, 0.2
    mass = 2.0 * density * math.pi * diameter**2 / 4.0
    text = _deck(
        f"rope {diameter} {mass!r} 1e7 0 0 0 0 0 0\n",
        "1 Fixed 500 0 -300 0 0 0 0\n2 Vessel 5 0 -10 0 0 0 0\n",
        "1 rope 1 2 550 10 -\n",
    )
    segment = parse_moordyn(text, water_density=density).mooring["segments"][0]
    assert segment["weight_per_length"] == pytest.approx(mass * DEFAULT_GRAVITY / 2.0, rel=1e-12)


def test_flags_take_the_place_of_the_options() -> None:
    imported = read_moordyn(OC3, water_density=1000.0, gravity=9.81)
    weight = imported.mooring["segments"][0]["weight_per_length"]
    lighter = read_moordyn(OC3).mooring["segments"][0]["weight_per_length"]
    # 25 kg/m^3 less water displaced by 6.36e-3 m^3/m, and 9.81 / 9.80665 of the weight.
    assert weight == pytest.approx((lighter / DEFAULT_GRAVITY + 25.0 * math.pi * 0.09**2 / 4.0) * 9.81, rel=1e-12)
    assert "water density 1000 kg/m^3 (--water-density; the file's rho = 1025.0 not used)" in imported.notes[1].lower()


@pytest.mark.parametrize("key", ["rho", "rhoW", "WtrDnsty"])
def test_the_water_density_under_each_of_its_option_names(key: str) -> None:
    imported = parse_moordyn(_CLUMPED.replace("300 WtrDpth\n", f"300 WtrDpth\n1000.0 {key}\n"))
    assert f"Water density 1000 kg/m^3 (OPTIONS {key}, line " in imported.notes[1]
    heavier = parse_moordyn(_CLUMPED).mooring["segments"][1]["weight_per_length"]
    # The chain displaces pi 0.09^2 / 4 m^3/m, of 25 kg/m^3 less dense water.
    expected = heavier + 25.0 * math.pi * 0.09**2 / 4.0 * DEFAULT_GRAVITY
    assert imported.mooring["segments"][1]["weight_per_length"] == pytest.approx(expected, rel=1e-12)


# --- chains of lines -----------------------------------------------------------------------


_CLUMPED = _deck(
    _WIRE + _CHAIN,
    "1 Fixed 800 0 -300 0 0 0 0\n2 Vessel 6 0 -20 0 0 0 0\n3 Free 300 0 -200 10000 1.0 0 0\n",
    # Line 1 from the anchor up to the clump, line 2 from the clump up to the fairlead.
    "1 chain 1 3 600 30 -\n2 wire 3 2 400 20 -\n",
    "300 WtrDpth\n",
)


def test_a_two_segment_line_with_a_clump_runs_from_the_fairlead_down() -> None:
    imported = parse_moordyn(_CLUMPED)
    mooring = imported.mooring
    assert [segment["name"] for segment in mooring["segments"]] == ["wire", "chain"]
    assert [segment["length"] for segment in mooring["segments"]] == [400.0, 600.0]
    assert mooring["points"] == [{"name": "clump", "after": "wire", "mass": 10000.0, "volume": 1.0}]
    assert mooring["lines"] == [{"fairlead": [6.0, 0.0, -20.0], "anchor": [800.0, 0.0]}]
    assert "mooring.lines[0]: MoorDyn lines 2, 1, fairlead point 2 to anchor point 1 via points 3" in imported.notes
    assert tomllib.loads(imported.to_toml()) == {"mooring": mooring}


def test_a_buoy_a_plain_joint_and_a_reused_type() -> None:
    text = _deck(
        _CHAIN + _WIRE,
        "1 Fixed 900 0 -300 0 0 0 0\n"
        "2 Vessel 6 0 -20 0 0 0 0\n"
        "3 Free 100 0 -100 500 8.0 0 0\n"  # 500 kg displacing 8 m^3: a buoy
        "4 Free 500 0 -280 0 0 0 0\n",  # a plain change of line type
        "1 chain 2 3 100 5 -\n2 wire 3 4 300 5 -\n3 chain 4 1 500 5 -\n",
    )
    mooring = parse_moordyn(text).mooring
    assert [segment["name"] for segment in mooring["segments"]] == ["chain", "wire", "chain_2"]
    assert mooring["points"] == [{"name": "buoy", "after": "chain", "mass": 500.0, "volume": 8.0}]


def test_lines_that_differ_keep_their_own_segments() -> None:
    text = _deck(
        _WIRE + _CHAIN,
        "1 Fixed 800 0 -300 0 0 0 0\n2 Fixed -800 0 -300 0 0 0 0\n"
        "3 Vessel 6 0 -20 0 0 0 0\n4 Vessel -6 0 -20 0 0 0 0\n"
        "5 Free 300 0 -200 2000 0 0 0\n",
        "1 chain 1 5 600 10 -\n2 wire 5 3 400 10 -\n3 chain 2 4 1000 10 -\n",
    )
    mooring = parse_moordyn(text).mooring
    assert set(mooring) == {"lines"}
    first, second = mooring["lines"]
    assert [segment["name"] for segment in first["segments"]] == ["wire", "chain"]
    assert first["points"][0]["after"] == "wire"
    assert [segment["length"] for segment in second["segments"]] == [1000.0]
    assert "points" not in second and second["anchor"] == [-800.0, 0.0]


def test_branches_and_odd_points_are_listed_and_the_rest_imported() -> None:
    text = _deck(
        _CHAIN,
        "1 Fixed 800 0 -300 0 0 0 0\n"
        "2 Vessel 6 1 -20 0 0 0 0\n3 Vessel 6 -1 -20 0 0 0 0\n"
        "4 Free 100 0 -60 0 0 0 0\n"  # a bridle: lines 2 and 3 meet line 1 here
        "5 Fixed -800 0 -300 0 0 0 0\n6 Fairlead -6 0 -20 0 0 0 0\n"  # a plain line
        "7 Fixed 0 800 -150 0 0 0 0\n8 Vessel 0 6 -20 0 0 0 0\n",  # an anchor off the seabed
        "1 chain 1 4 700 10 -\n2 chain 4 2 100 5 -\n3 chain 4 3 100 5 -\n4 chain 5 6 850 10 -\n5 chain 7 8 800 10 -\n",
        "300 WtrDpth\n",
    )
    imported = parse_moordyn(text)
    assert [line["anchor"] for line in imported.mooring["lines"]] == [[-800.0, 0.0]]
    listed = "\n".join(imported.not_carried)
    assert "line 2 from fairlead point 2: free point 4 joins 3 lines (1, 2, 3): a branch" in listed
    assert "line 3 from fairlead point 3: free point 4 joins 3 lines (1, 2, 3): a branch" in listed
    assert "line 1 (points 1 to 4): not on a chain from a fairlead" in listed
    assert "point 7 (Fixed) at z = -150 m is fixed but not on the seabed (z = -300 m)" in listed
    assert "line 5 from fairlead point 8: point 7 (Fixed)" in listed


def test_rods_bodies_and_unknown_sections_are_listed() -> None:
    text = _deck(
        _CHAIN,
        "1 Fixed 800 0 -300 0 0 0 0\n2 Body1 6 0 -10 0 0 0 0\n3 Vessel -6 0 -20 0 0 0 0\n",
        "1 chain 1 P2 850 10 pt\n2 chain Rod1a 3 50 5 -\n",
    ).replace(
        "---------------------- POINTS",
        "---------------------- BODIES ---\nID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca\n"
        "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n"
        "1 coupled 0 0 -10 0 0 0 1000 0 0 0 0 0\n"
        "---------------------- RODS ---\nID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs\n(#) ...\n"
        "1 buoy Free 0 0 -50 0 0 -40 4 -\n"
        "---------------------- MY NOTES ---\nsomething\n"
        "---------------------- POINTS",
    )
    imported = parse_moordyn(text)
    (line,) = imported.mooring["lines"]
    assert line["fairlead"] == [6.0, 0.0, -20.0]  # on the coupled body at z = -10
    listed = "\n".join(imported.not_carried)
    assert "line 2 from fairlead point 3: line 2 ends at the rod end R1A" in listed
    assert "BODIES (1 row, line " in listed and "RODS (1 row, line " in listed
    assert "LineOutputs (per-line output files): line 1: pt" in listed
    assert "1 line after 'MY NOTES' at line " in listed


def test_point_and_type_details_are_listed() -> None:
    text = _deck(
        "poly 0.2 80.0 1e8|3e8 0 0 0 0 0 0\n",
        "1 Fixed 800 0 -300 0 0 0 0\n"
        "2 Vessel 6 0 -20 150 0 0 0\n"  # a mass on the fairlead
        "3 Free 400 0 -250 0 0 2.5 0.8\n"  # a plain joint with drag and added mass
        "4 Free 0 0 -50 0 0 0 0\n",  # no line attached
        "1 poly 1 3 450 10 -\n2 poly 3 2 400 10 -\n",
    )
    imported = parse_moordyn(text)
    assert [segment["axial_stiffness"] for segment in imported.mooring["segments"]] == [1e8, 1e8]
    listed = "\n".join(imported.not_carried)
    assert "EA = 1e8|3e8 (the static EA 1e8 is taken; the dynamic part is dropped)" in listed
    assert "point 2 (Vessel): Mass = 150 (a fairlead or an anchor takes no load of its own)" in listed
    assert "point 3 (Free): CdA = 2.5, Ca = 0.8" in listed
    assert "point 4 (Free): no line is attached to it" in listed


def test_rows_after_the_last_line_are_listed() -> None:
    text = _CLUMPED.replace("300 WtrDpth\n", "---------------\n300 WtrDpth\n")
    imported = parse_moordyn(text)
    number = _line_of(text, "300 WtrDpth")
    assert f"1 line after the end of the file's sections at line {number - 1}: skipped" in imported.not_carried
    assert "the deepest fixed point" in imported.notes[1]  # the skipped WtrDpth is not read


def test_moordyn_v1_names_and_columns_give_the_same_table() -> None:
    v1 = (
        "MoorDyn v1 input file\n"
        "---------------------- LINE DICTIONARY ------------------------\n"
        "LineType Diam MassDenInAir EA BA/-zeta Can Cat Cdn Cdt\n"
        "(-) (m) (kg/m) (N) (Pa-s/-) (-) (-) (-) (-)\n"
        "main 0.09 77.7066 384.243E6 -0.8 1.0 0.0 1.6 0.1\n"
        "---------------------- NODE PROPERTIES ------------------------\n"
        "Node Type X Y Z M V FX FY FZ CdA CA\n"
        "(-) (-) (m) (m) (m) (kg) (m^3) (kN) (kN) (kN) (m^2) (-)\n"
        "1 Fix 853.87 0 -320 0 0 0 0 0 0 0\n"
        "2 Vessel 5.2 0 -70 0 0 0 0 0 0 0\n"
        "---------------------- LINE PROPERTIES ------------------------\n"
        "Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags/Outputs\n"
        "(-) (-) (m) (-) (-) (-) (-)\n"
        "1 main 902.2 20 1 2 -\n"
        "---------------------- SOLVER OPTIONS -------------------------\n"
        "0.001 dtM - time step\n"
        "1025 rhoW - water density\n"
        "320 WtrDpth - water depth\n"
        "---------------------- OUTPUTS --------------------------------\n"
        "FairTen1\n"
        "END\n"
        "---------------------- need this line -------------------------\n"
    )
    imported = parse_moordyn(v1)
    expected = copy.deepcopy(read_moordyn(OC3).mooring)
    expected["segments"][0]["name"] = "main"
    expected["lines"] = expected["lines"][:1]
    assert imported.mooring == expected
    assert "Can = 1.0, Cdn = 1.6, Cdt = 0.1" in "\n".join(imported.not_carried)


def test_water_depth_from_the_deepest_fixed_point_when_not_given() -> None:
    imported = parse_moordyn(_CLUMPED.replace("300 WtrDpth\n", "0.001 dtM\n"))
    assert "water depth 300 m (point 1's, the deepest fixed point; the file gives no WtrDpth)" in imported.notes[1]
    assert len(imported.mooring["lines"]) == 1


# --- malformed files -----------------------------------------------------------------------


_OC3_TEXT = OC3.read_text(encoding="utf-8")


def _line_of(text: str, needle: str) -> int:
    return next(number for number, line in enumerate(text.splitlines(), start=1) if needle in line)


@pytest.mark.parametrize(
    ("old", "new", "needle", "reason"),
    [
        (
            "0.09   77.7066",
            "0.09x  77.7066",
            "chain     0.09x",
            "LINE TYPES chain: Diam (m) must be a number, got '0.09x'",
        ),
        ("0.09   77.7066", "0.0    77.7066", "chain     0.0 ", "LINE TYPES chain: Diam (m) must be > 0, got 0.0"),
        (
            "384.243E6",
            "nonlinear.txt",
            "nonlinear.txt",
            "LINE TYPES chain: EA (N; a nonlinear stiffness table is not supported) must be a number",
        ),
        (
            "1   chain     1        4 ",
            "1   chian     1        4 ",
            "chian",
            "LINES 1: LineType 'chian' is not in LINE TYPES (chain)",
        ),
        (
            "3   chain     3        6 ",
            "3   chain     3        9 ",
            "3   chain     3        9",
            "LINES 3: AttachB = 9: no such point",
        ),
        (
            "1   chain     1        4 ",
            "1   chain     X1       4 ",
            "X1",
            "LINES 1: AttachA must be a point ID or a rod end R#A/R#B, got 'X1'",
        ),
        (
            "902.2     20       -\n3",
            "-902.2    20       -\n3",
            "-902.2",
            "LINES 2: UnstrLen (m) must be > 0, got -902.2",
        ),
        (
            "2   chain     2        5        902.2     20       -",
            "2   chain     2        5        902.2",
            "2   chain     2        5",
            "LINES: expected ID LineType AttachA AttachB UnstrLen NumSegs",
        ),
        ("6   Vessel", "5   Vessel", "5   Vessel      -2.6          -4.5", "POINTS: duplicate ID 5 (first at line"),
        ("6   Vessel", "6   Floating", "6   Floating", "POINTS 6: unknown attachment 'Floating'"),
        (
            "6   Vessel      -2.6          -4.5033321    -70.0   0     0",
            "6   Vessel      -2.6          -4.5033321    -70.0   0",
            "6   Vessel",
            "POINTS: expected ID Attachment X Y Z Mass Volume CdA Ca (v2)",
        ),
        (
            "0.09   77.7066",
            "0.09   5.0    ",
            "chain     0.09   5.0",
            "LINE TYPES chain: weight in water (MassDen - rho pi Diam^2/4) g = -14.9",
        ),
        (
            "320.0     WtrDpth",
            "bathy.txt WtrDpth",
            "bathy.txt",
            "OPTIONS WtrDpth (a bathymetry file is not supported: give --water-depth) must be a number",
        ),
        (
            "---------------------- OPTIONS",
            "---------------------- LINES",
            "---------------------- LINES ----------------------------------------------\n",
            "a second LINES section (the first is at line",
        ),
    ],
)
def test_malformed_files_name_the_file_line_and_reason(
    tmp_path: Path, old: str, new: str, needle: str, reason: str
) -> None:
    assert old in _OC3_TEXT
    text = _OC3_TEXT.replace(old, new, 1)
    path = tmp_path / "bad.dat"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(MoorDynError) as error:
        read_moordyn(path)
    number = max(number for number, line in enumerate(text.splitlines(), start=1) if needle.rstrip("\n") in line)
    assert str(error.value).startswith(f"{path}:{number}: {reason}")
    assert (error.value.file, error.value.line) == (str(path), number)


def test_a_file_without_lines_or_without_a_chain(tmp_path: Path) -> None:
    path = tmp_path / "short.dat"
    path.write_text(_OC3_TEXT.split("---------------------- LINES")[0], encoding="utf-8")
    with pytest.raises(MoorDynError, match=rf"^{path}: no LINES section \(a header line like '---- LINES ----'\)$"):
        read_moordyn(path)
    text = _deck(
        _CHAIN, "1 Fixed 800 0 -300 0 0 0 0\n2 Free 6 0 -20 0 0 0 0\n", "1 chain 1 2 850 10 -\n", "300 WtrDpth\n"
    )
    with pytest.raises(MoorDynError, match=r"^<text>: gravity \(--gravity\) must be a finite number > 0, got nan$"):
        parse_moordyn(_CLUMPED, gravity=math.nan)
    with pytest.raises(MoorDynError, match=r"^x.dat: no line runs from a fairlead to an anchor on the seabed: line 1"):
        parse_moordyn(text, "x.dat")


# --- the command ---------------------------------------------------------------------------


def _spardyn(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "spardyn.cli", *args], check=False, capture_output=True, text=True, timeout=120
    )


def test_command_prints_the_table_and_warns_on_stderr() -> None:
    done = _spardyn("import", "moordyn", str(OC3))
    assert done.returncode == 0, done.stderr
    assert tomllib.loads(done.stdout) == {"mooring": read_moordyn(OC3).mooring}
    assert done.stdout.startswith("# [mooring] imported from the MoorDyn file")
    warnings = done.stderr.splitlines()
    assert len(warnings) == len(read_moordyn(OC3).not_carried)
    assert all(line.startswith("spardyn: warning: not carried over: ") for line in warnings)
    assert any("BA/-zeta = -0.8" in line for line in warnings)


def test_command_writes_out_and_fails_with_status_2(tmp_path: Path) -> None:
    out = tmp_path / "oc3.toml"
    done = _spardyn("import", "moordyn", str(OC3), "--out", str(out), "--water-density", "1025")
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""
    assert done.stderr.splitlines()[-1] == f"wrote {out}"
    assert tomllib.loads(out.read_text(encoding="utf-8"))["mooring"] == read_moordyn(OC3).mooring
    bad = tmp_path / "bad.dat"
    bad.write_text(_OC3_TEXT.replace("902.2     20       -\n3", "902.2     2.5      -\n3"), encoding="utf-8")
    done = _spardyn("import", "moordyn", str(bad))
    assert done.returncode == 2
    number = _line_of(bad.read_text(encoding="utf-8"), "2.5      -")
    assert done.stderr == f"spardyn: error: {bad}:{number}: LINES 2: NumSegs must be a whole number, got '2.5'\n"
    done = _spardyn("import", "moordyn", str(OC3), "--gravity", "-1")
    assert done.returncode == 2 and "--gravity: must be a finite number > 0, got -1" in done.stderr


# --- as a case -----------------------------------------------------------------------------


def _general_lines_missing() -> str | None:
    from spardyn.cases import schema_keys

    keys = set(schema_keys())
    missing = [
        key
        for key in ("mooring.anchor_radius", "mooring.lines[].anchor", "mooring.lines[].fairlead")
        if key not in keys
    ]
    return (
        f"the case schema lacks {', '.join(missing)} (the general mooring lines, branch 'mooring')" if missing else None
    )


def test_the_imported_table_loads_as_a_case(tmp_path: Path) -> None:
    if reason := _general_lines_missing():
        pytest.skip(reason)
    from spardyn._format import toml_dumps
    from spardyn.cases import load_case

    imported = read_moordyn(OC3)
    base = copy.deepcopy(load_case("paper-A").data)
    # An OC3-like hull (Jonkman 2010): 120 m draft, 10 m above the water, 9.4 m wide, 8.066e6 kg
    # with its CG 78 m below the water.
    base.update(name="oc3-moordyn", description="OC3's MoorDyn deck imported")
    base["site"].update(water_depth=320.0, water_density=1025.0, gravity=9.80665)
    base["spar"].update(
        weight=8.066048e6 * 9.80665, draft=120.0, cg_above_keel=42.0, sections=[{"length": 130.0, "diameter": 9.4}]
    )
    base["mooring"] = {
        key: value
        for key, value in base["mooring"].items()
        if key
        in ("youngs_modulus", "maximum_strain", "model", "stretch", "evaluation", "table_spacing", "table_tolerance")
    }
    base["mooring"].update(imported.mooring)
    path = tmp_path / "oc3-moordyn.toml"
    path.write_text(toml_dumps(base), encoding="utf-8")
    case = load_case(path)
    assert case.get("mooring.lines[0].anchor") == [853.87, 0.0]
    assert case.get("mooring.segments[0].weight_per_length") == pytest.approx(698.094, rel=1e-3)
