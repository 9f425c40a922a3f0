"""``spardyn reproduce``: the short (quick) reproduction runs every study, writes every output, takes
the paper's numbers from the data file, and shows the paper's trends where our model reproduces them.

The quick mode (0.1 s steps over 600 s) is a smoke test, but the quantities checked here are settled
within it: the abrupt-start maxima peak within the first 100 s, and the periods and the mooring curves
do not depend on the record at all.
"""

from __future__ import annotations

import copy
import csv
import importlib
import itertools
import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from spardyn import _native, cli, reproduce
from spardyn._format import jsonable
from spardyn.cases import load_case
from spardyn.dofs import DOFS
from spardyn.errors import InputError
from spardyn.reproduce import reproduction
from spardyn.simulation import periods

RESPONSE = ("surge", "heave", "pitch")


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], Path]:
    out = tmp_path_factory.mktemp("reproduce")
    return reproduce.reproduce(out, quick=True), out


@pytest.fixture(scope="module")
def report(written: tuple[dict[str, Any], Path]) -> dict[str, Any]:
    return written[0]


def _row(report: dict[str, Any], table: str, quantity: str, variant: int = 0) -> dict[str, Any]:
    return [row for row in report[table] if row["quantity"] == quantity][variant]


def _ours(report: dict[str, Any], table: str, quantity: str, variant: int = 0) -> float:
    return float(_row(report, table, quantity, variant)["ours"])


# --- the shape of the output ---------------------------------------------------------------


def test_every_study_and_key_is_present(report: dict[str, Any]) -> None:
    for key in (*reproduce.TABLES, "fig7", "demonstrations", "choices", "settings"):
        assert key in report
    for key in (*reproduce.TABLES, "fig7"):
        assert report[key], key
        for row in report[key]:
            assert tuple(row) == reproduce.ROW_KEYS
            assert isinstance(row["variant"], str) and isinstance(row["quantity"], str)
            assert isinstance(row["note"], str) and isinstance(row["demonstrations"], list)
    # One JSON object, no NaN (JSON has none).
    text = json.dumps(jsonable(report), allow_nan=False)
    assert set(json.loads(text)) >= set(reproduce.TABLES)


def test_rows_of_each_table(report: dict[str, Any]) -> None:
    # Table 3: 2 instants x 2 cases x 6 DOFs.
    assert len(report["table3"]) == 24
    for table in reproduce.TABLES[1:]:
        quantities = [row["quantity"] for row in report[table]]
        # Per variant: 3 maxima (the paper's way) + 3 x (steady amplitude, steady mean); then the
        # paper's percentage changes and ours, and the change of the steady amplitudes.
        assert len(quantities) == 2 * 9 + 3 + 3
        for dof in RESPONSE:
            assert quantities.count(dof) == 2
            assert quantities.count(f"{dof}_steady_amplitude") == 2
            assert quantities.count(f"{dof}_steady_mean") == 2
            assert quantities.count(f"{dof}_change_percent") == 1
        for row in report[table]:
            if row["quantity"] in (*RESPONSE, *(f"{dof}_change_percent" for dof in RESPONSE)):
                assert row["paper"] is not None, row
            if "_steady_" in row["quantity"]:
                assert row["paper"] is None, row  # the paper gives no steady-state value


def test_every_large_difference_is_explained_by_a_demonstration(report: dict[str, Any]) -> None:
    demonstrations = report["demonstrations"]
    for table in (*reproduce.TABLES, "fig7"):
        for row in report[table]:
            for key in row["demonstrations"]:
                assert key in demonstrations, (table, row)
            difference = row["difference_percent"]
            if difference is not None and abs(difference) > reproduce.TOLERANCE_PERCENT:
                assert row["note"] and row["demonstrations"], (table, row)
    for key, demo in demonstrations.items():
        assert demo["finding"] and demo["rows"], key


def test_every_run_was_planned_and_ran(report: dict[str, Any]) -> None:
    # An unplanned run is run serially, outside the parallel batch: it would slow the command.
    assert report["settings"]["unplanned_runs"] == 0
    assert report["settings"]["quick"] is True
    # The build the runs took: the default, as every run's result records it.
    assert report["settings"]["instruction_set"] == _native.instruction_set


def test_files_are_written(written: tuple[dict[str, Any], Path]) -> None:
    report, out = written
    markdown = (out / "report.md").read_text(encoding="utf-8")
    figures = sorted(path.name for path in (out / "figures").glob("*.png"))
    # Fig. 7, two per table (first wave period, whole record), the start-up comparison.
    assert len(figures) == 2 + 2 * 5
    for name in figures:
        assert f"figures/{name}" in markdown
        assert (out / "figures" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with (out / "reproduction.csv").open(encoding="utf-8") as file:
        rows = list(csv.DictReader(file))
    assert len(rows) == sum(len(report[key]) for key in (*reproduce.TABLES, "fig7"))
    assert set(rows[0]) == {"table", *reproduce.ROW_KEYS}
    validation = (out / "validation.md").read_text(encoding="utf-8")
    assert "quick mode" in validation
    for entry in report["choices"]:
        assert entry["title"] in validation


DOCS = Path(__file__).resolve().parents[1] / "docs" / "validation.md"


def test_committed_validation_notes_are_regenerated_byte_for_byte(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The full reproduction, as scripts/regenerate-validation runs it (`reproduce --out DIR`):
    # its validation.md is the committed page, byte for byte, and nothing is written outside DIR.
    # The figures are left out (test_files_are_written checks them): they would double the time.
    monkeypatch.setattr(reproduction, "draw_figures", lambda *args, **kwargs: {})
    committed, written = DOCS.read_bytes(), DOCS.stat().st_mtime_ns
    out = tmp_path / "out"
    report = reproduce.reproduce(out)
    assert not report["settings"]["quick"] and report["settings"]["unplanned_runs"] == 0
    assert (out / "validation.md").read_bytes() == committed, (
        "docs/validation.md is stale: run scripts/regenerate-validation"
    )
    assert DOCS.stat().st_mtime_ns == written
    assert sorted(path.name for path in tmp_path.iterdir()) == ["out"]
    assert sorted(path.name for path in out.iterdir()) == ["report.md", "reproduction.csv", "validation.md"]


def test_the_library_does_not_load_the_command_line() -> None:
    # The library takes callbacks; the command line (spardyn.cli) and its progress bar (tqdm) are
    # loaded by the command only: importing the reproduction must not import them (the cycle
    # cli -> reproduce -> cli is gone).
    code = (
        "import sys, spardyn.reproduce; print(sorted(name for name in sys.modules if name in ('spardyn.cli', 'tqdm')))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


# --- the paper's numbers are data, and ours does not depend on them ----------------------------


def _perturbed(data: dict[str, Any]) -> dict[str, Any]:
    """The paper's numbers, each multiplied by a factor of its own (1.11, 1.13, 1.15, ...): a
    result copied from the paper, or computed from its numbers, would move with them. What
    identifies a case (its H0, the variants' names and cases) is left as it is."""
    data = copy.deepcopy(data)
    factors = (1.11 + 0.02 * k for k in itertools.count())

    def scale(mapping: dict[str, Any], keys: tuple[str, ...]) -> None:
        for key in keys:
            mapping[key] *= next(factors)

    for instant in data["table3"].values():
        for case in instant.values():
            scale(case, DOFS)
    for table in data["tables"]:
        for variant in table["variants"]:
            scale(variant, RESPONSE)
        scale(table["percent"], RESPONSE)
    scale(data["fig7"], ("crossover_excursion",))
    return data


def _paper_column(paper: dict[str, Any], table: str) -> list[float | None]:
    """The paper's number each row of ``table`` should carry, in the rows' order."""
    if table == "table3":
        return [
            paper["table3"][instant][label][dof] for label in ("A", "B") for instant in ("t0", "steady") for dof in DOFS
        ]
    if table == "fig7":
        return [None] * 16 + [paper["fig7"]["crossover_excursion"]]
    (entry,) = [entry for entry in paper["tables"] if entry["id"] == table]
    column: list[float | None] = []
    for variant in entry["variants"]:
        column += [variant[dof] for dof in RESPONSE] + [None] * 6
    return column + [entry["percent"][dof] for dof in RESPONSE] + [None] * 3


def test_ours_is_unchanged_and_every_difference_moves_with_perturbed_paper_numbers(report: dict[str, Any]) -> None:
    original = reproduce.paper_results()
    perturbed = _perturbed(original)
    changed = reproduce.reproduce(quick=True, paper=perturbed)
    moved = 0
    for table in (*reproduce.TABLES, "fig7"):
        assert [row["paper"] for row in report[table]] == _paper_column(original, table), table
        assert [row["paper"] for row in changed[table]] == _paper_column(perturbed, table), table
        for before, after in zip(report[table], changed[table], strict=True):
            assert (before["variant"], before["quantity"]) == (after["variant"], after["quantity"])
            assert after["ours"] == before["ours"], (table, before["quantity"])  # bit for bit
            if before["difference_percent"] is None:
                assert after["difference_percent"] is None
            else:
                assert after["difference_percent"] != before["difference_percent"], (table, before["quantity"])
                moved += 1
    # Every row with a paper's value has a difference except the percentage changes (a change
    # of a change is no measure): Table 3's 24, the 6 maxima of each of Tables 4-8, Fig. 7's
    # crossover.
    assert moved == 24 + 5 * 6 + 1


# --- the paper's trends, where our model reproduces them ----------------------------------------


def test_table3_initial_periods(report: dict[str, Any]) -> None:
    for row in report["table3"]:
        if row["variant"].startswith("t = 0"):
            # Within 5 %: the largest gap is roll/pitch (3.7 %), whose inertias the paper does not
            # give (our solid-cylinder estimate); surge, heave and yaw are within 3 %.
            assert abs(row["difference_percent"]) < 5.0, row
    # The lower H0 softens the mooring: longer surge and yaw periods at t = 0 (paper: 254.60 s
    # against 215.43 s). Heave does not depend on the mooring (paper: equal; ours 0.2 % apart
    # through the lines' vertical pull, hence 1 %).
    assert _ours(report, "table3", "surge_period", 2) > 1.1 * _ours(report, "table3", "surge_period", 0)
    assert _ours(report, "table3", "yaw_period", 2) > _ours(report, "table3", "yaw_period", 0)
    assert _ours(report, "table3", "heave_period", 2) == pytest.approx(
        _ours(report, "table3", "heave_period", 0), rel=0.01
    )


def test_table3_steady_state_periods(report: dict[str, Any]) -> None:
    # About the start-up swing the surge period grows (paper: 392.23 s from 215.43 s) and case B's
    # is shorter than case A's (paper: 360.41 s against 392.23 s): B stiffens past the crossover.
    # Ours are 1.4 % apart, so the test asks for the order only.
    a, b = _ours(report, "table3", "surge_period", 1), _ours(report, "table3", "surge_period", 3)
    assert a > 1.5 * _ours(report, "table3", "surge_period", 0)
    assert b < a
    for index in (1, 3):
        assert abs(_row(report, "table3", "surge_period", index)["difference_percent"]) < 10.0
    # The paper's steady-state heave period is the lateral added mass's: within 1 % (ours 0.3 %).
    demo = report["demonstrations"]["steady_periods"]
    lateral = [row["with_added_mass_s"] for row in demo["heave_rows"] if row["heave_added_mass"] == "lateral"]
    papers = [
        row["paper"] for row in report["table3"] if row["quantity"] == "heave_period" and "steady" in row["variant"]
    ]
    for ours, paper in zip(lateral, papers, strict=True):
        assert ours == pytest.approx(paper, rel=0.01)


def test_surge_maxima_are_the_start_up_swing(report: dict[str, Any]) -> None:
    demo = report["demonstrations"]["surge_startup"]
    abrupt, ramped = demo["rows"]
    # The abrupt start's maximum is many times the steady amplitude (ours about 20 times in the
    # quick record, 23 in the full one); a ramp removes it.
    assert abs(abrupt["record_peak_m"]) > 10.0 * ramped["steady_amplitude_m"]
    assert abs(ramped["record_peak_m"]) < 2.0 * ramped["steady_amplitude_m"]
    # The paper's sign (negative) and, for the variants whose maxima it explains, its size within
    # 10 % (ours 3 % to 7 %; case B and Cd = 0 differ more, see their notes).
    for table, variant in (("table4", 0), ("table5", 1), ("table6", 1), ("table7", 1)):
        row = _row(report, table, "surge", variant)
        assert row["ours"] < 0.0
        assert abs(row["difference_percent"]) < 10.0, row


def test_lower_cm_lowers_every_maximum(report: dict[str, Any]) -> None:
    # Table 7: Cm = 1.8 lowers surge, heave and pitch (paper -15.79, -7.25, -10.39 %; ours about
    # -7, -12, -7 %). At least 3 % each: well clear of the time step's effect (below 0.1 %).
    for dof in RESPONSE:
        assert _ours(report, "table7", f"{dof}_change_percent") < -3.0


def test_less_damping_raises_heave_and_pitch(report: dict[str, Any]) -> None:
    # Table 6: 3 % against 5 % damping raises the heave and pitch maxima (paper +3.71, +0.26 %;
    # ours about +3.5 and +3.2 %). Positive by at least 1 %.
    for dof in ("heave", "pitch"):
        assert _ours(report, "table6", f"{dof}_change_percent") > 1.0


def test_fig7_crossover(report: dict[str, Any]) -> None:
    # The lower H0 overtakes the higher one past a positive excursion (the paper: "beyond 12 m";
    # ours about 10.7 m). Between 5 and 20 m: the crossover exists on the stretched side.
    crossover = _ours(report, "fig7", "crossover_excursion")
    assert 5.0 < crossover < 20.0
    a = _ours(report, "fig7", "horizontal_force_at_+60_m", 0)
    b = _ours(report, "fig7", "horizontal_force_at_+60_m", 1)
    assert b > a


def test_independent_inextensible_catenary_matches_the_core() -> None:
    # Two codes, one geometry: the core with a very stiff line against the module's own catenary.
    case = load_case("paper-A")
    stiff = case.with_overrides({"mooring.youngs_modulus": 2.0e11 * reproduce.INEXTENSIBLE_FACTOR})
    excursions = [-60.0, -30.0, -5.0]
    core = _native.mooring_curve(stiff.native(), np.array(excursions))
    ours = reproduce.inextensible_curve(case, excursions)
    # 1e-4: the core's line is 1e5 times stiffer than steel, not rigid (strain ~1e-8).
    np.testing.assert_allclose(ours["horizontal_force_N"], core["horizontal_force_N"], rtol=1e-4)
    np.testing.assert_allclose(ours["vertical_force_N"], core["vertical_force_N"], rtol=1e-4)
    with pytest.raises(InputError, match="elasticity"):
        reproduce.inextensible_curve(case, [5.0])


# --- the command ------------------------------------------------------------------------------


def test_the_command_prints_one_json_object(
    report: dict[str, Any], monkeypatch: pytest.MonkeyPatch, capsys: Any
) -> None:
    # `spardyn reproduce` (spardyn.cli) calls the library and prints; the library prints nothing.
    calls = []

    def fake(out: Any, quick: bool, progress: Any, overrides: Any, instruction_set: Any) -> dict[str, Any]:
        calls.append((out, quick, overrides, instruction_set))
        return report

    monkeypatch.setattr(reproduce, "reproduce", fake)
    assert cli.main(["reproduce", "--quick", "--json", "--set", "waves.height=6"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert set(printed) >= {*reproduce.TABLES, "fig7", "demonstrations"}
    # --set reaches every run, and so does --instruction-set (None: the default).
    assert calls == [(None, True, ("waves.height=6",), None)]
    assert cli.main(["reproduce", "--quick", "--json", "--instruction-set", "baseline"]) == 0
    assert calls[-1] == (None, True, (), "baseline")
    capsys.readouterr()
    assert cli.main(["reproduce", "--quick"]) == 0
    text = capsys.readouterr().out
    assert "Table 3" in text and "Table 8" in text
    assert f"runs in {report['settings']['elapsed_s']:.1f} s on the {_native.instruction_set} build" in text


def test_the_command_rejects_another_case(capsys: Any) -> None:
    assert cli.main(["reproduce", "--case", "paper-B"]) == 2
    assert "--case does not apply" in capsys.readouterr().err


def test_terminal_tables_number_each_note_once(report: dict[str, Any]) -> None:
    text = reproduce.terminal_tables(report)
    for table in reproduce.TABLES:
        notes = {row["note"] for row in report[table] if row["note"]}
        assert len(notes) > 1
    assert not any(math.isnan(row["ours"]) for row in report["table3"])
    assert "[1]" in text


def test_solid_cylinder_inertia_written_out_repeats_the_core() -> None:
    # The core's default inertias (solid cylinder about the CG) against the formula written out here.
    case = load_case("paper-A")
    explicit = case.with_overrides({"spar.inertia": reproduce.cylinder_inertia(case, "solid")})
    for kind in ("diagonal", "eigen"):
        shipped, written = periods(case)[kind], periods(explicit)[kind]
        for dof in ("roll", "pitch", "yaw"):
            assert written[dof] == pytest.approx(shipped[dof], rel=1e-9)
    # A thin-walled cylinder carries its mass farther out: longer pitch and yaw periods.
    shell = case.with_overrides({"spar.inertia": reproduce.cylinder_inertia(case, "shell")})
    assert periods(shell)["diagonal"]["pitch"] > periods(case)["diagonal"]["pitch"]
    assert periods(shell)["diagonal"]["yaw"] > periods(case)["diagonal"]["yaw"]


def test_a_set_key_wins_over_the_quick_settings() -> None:
    # --quick shortens the record (time step 0.1 s, 600 s); a key the user sets keeps the user's
    # value, the other quick settings still apply.
    runs = reproduction.Runs(quick=True, user_overrides=("simulation.time_step=0.02", "waves.height=6"))
    case = runs.case("paper-A")
    assert float(case.get("simulation.time_step")) == 0.02
    assert float(case.get("simulation.duration")) == 600.0
    assert float(case.get("waves.height")) == 6.0
    # A study's own override still comes last.
    assert float(runs.case("paper-A", {"simulation.time_step": 0.1}).get("simulation.time_step")) == 0.1
    # Without --quick nothing is shortened.
    full = reproduction.Runs(user_overrides=("simulation.time_step=0.02",)).case("paper-A")
    assert float(full.get("simulation.duration")) == 3600.0


# --- verdicts are chosen from the numbers ------------------------------------------------------


def test_the_verdict_tests_and_their_thresholds() -> None:
    from spardyn.reproduce import verdicts

    assert verdicts.agrees(10.9, 10.0) and not verdicts.agrees(11.1, 10.0)  # 10 %
    assert verdicts.agrees(-10.9, -10.0) and not verdicts.agrees(float("nan"), 1.0)
    assert verdicts.agrees(100.9, 100.0, verdicts.SAME_PERCENT) and not verdicts.agrees(101.1, 100.0, 1.0)
    assert verdicts.closer(12.0, 10.74, 10.87) and not verdicts.closer(12.0, 10.87, 10.74)
    assert verdicts.same_sign(-1.0, -3.0) and not verdicts.same_sign(-1.0, 6.13)
    assert verdicts.between(0.0385, 0.0126, 0.06) and not verdicts.between(0.07, 0.0126, 0.06)
    text = verdicts.thresholds_markdown()
    assert "10 %" in text and "1 %" in text and "50 %" in text


def test_findings_follow_the_numbers_they_quote() -> None:
    # The modules (the package's names fig7 and table3 are the studies' functions).
    demonstrations, fig7, table3 = (
        importlib.import_module(f"spardyn.reproduce.{name}") for name in ("demonstrations", "fig7", "table3")
    )

    damping = {"steady_change": 1.8, "abrupt_change": 18.6, "window_change": 147.0}
    assert "is the main damping" in demonstrations._drag_finding(damping, -24.47)
    weaker = demonstrations._drag_finding({**damping, "window_change": 40.0}, -24.47)
    assert "not mainly" in weaker and "is the main damping" not in weaker
    assert "ours does too" in demonstrations._drag_finding({**damping, "abrupt_change": -5.0}, -24.47)
    assert "which the paper does not report" in demonstrations._drag_finding(damping, 3.0)
    # The paper's stretch moves the crossover toward 12 m (10.74 -> 10.87 m), or away from it.
    assert "toward its value" in fig7._crossover_verdict(10.74, 10.87, 12.0)
    assert "away from its value" in fig7._crossover_verdict(10.87, 10.74, 12.0)
    assert "beyond what" in fig7._crossover_verdict(10.74, 8.0, 12.0)
    case = {"at_mean": 214.08, "t0": 214.16, "at_paper": 374.85, "paper_surge": 392.23, "lateral": 39.90}
    assert table3._verdicts({**case, "paper_heave": 39.79}) == {
        "is_t0": "is",
        "mean": "no change from t = 0",
        "is_paper": "is",
        "are_paper": "are",
        "is_lateral": "is",
    }
    moved = table3._verdicts({**case, "at_mean": 230.0, "at_paper": 300.0, "paper_heave": 30.0})
    assert moved["is_t0"] == moved["is_paper"] == moved["is_lateral"] == "is not"
    assert moved["mean"] == "+7.4 % from t = 0"


def test_the_choices_prose_is_filled_from_the_run() -> None:
    choices = importlib.import_module("spardyn.reproduce.choices")  # the module, not the function

    (strips,) = [choice for choice in reproduce.CHOICES if choice.id == "strip_count"]
    figures = {"effect_1": "EFFECT", "converged_1": "CONVERGED"}
    shipped = choices.fill(strips.reason, figures, load_case("paper-A"), "strip_count")
    assert "on 22 intervals; 80 EFFECT: the integration is CONVERGED." in shipped
    changed = choices.fill(strips.reason, figures, load_case("paper-A", ["hydrodynamics.strip_count=30"]), "x")
    assert "on 30 intervals" in changed
    with pytest.raises(InputError, match=r"strip_count: \{effect_1\} is not a figure"):
        choices.fill(strips.reason, {}, load_case("paper-A"), "strip_count")
    with pytest.raises(InputError, match=r"\{spar.nothing\} is not a case key"):
        choices.fill("{spar.nothing}", {}, load_case("paper-A"), "x")
    assert choices.number_text(2.0e11, ".1e") == "2.0e11" and choices.number_text(3.8e-7, ".1e") == "3.8e-7"
    # Computed readings: f times the value (after --set), and the fairleads at a given height.
    runs = reproduction.Runs(user_overrides=("simulation.time_step=0.04",))
    assert choices._choice_overrides({"simulation.time_step": {"times": 0.5}}, runs) == {"simulation.time_step": 0.02}
    moved = choices._choice_overrides({"mooring.fairlead_above_cg": {"fairlead_height": 808.8}}, runs)
    # Table 2's geometry: 914.4 - (198.14 - 92.4 - 0.2) = 808.86 m; 6 cm lower is 0.14 m above the CG.
    assert moved["mooring.fairlead_above_cg"] == pytest.approx(0.14, abs=1e-9)
    with pytest.raises(InputError, match="not a computed override"):
        choices._choice_overrides({"waves.height": {"plus": 1.0}}, runs)


def test_the_report_states_no_figure_the_run_did_not_compute(report: dict[str, Any]) -> None:
    # The choices' reasons are filled: no placeholder is left, and the readings computed from the
    # case (half the modulus, half the time step) are halves of the run's values.
    for entry in report["choices"]:
        assert "{" not in entry["reason"] and "}" not in entry["reason"], entry["id"]
    (modulus,) = [entry for entry in report["choices"] if entry["id"] == "youngs_modulus"]
    assert modulus["rows"][1]["reading"] == "half: 1.0e11 Pa"
    (tangent,) = [entry for entry in report["choices"] if entry["id"] == "tangent_interval"]
    # Quick mode: dt = 0.1 s, a0 = 4 / dt^2 = 400.
    assert "a0 M (400 times the mass at dt = 0.1 s" in tangent["reason"]


def test_independent_waterplane_stiffness_beside_the_core() -> None:
    from spardyn.reproduce.independent import waterplane_stiffness

    case = load_case("paper-A")
    # By hand: 1025 kg/m3 x 9.81 m/s2 x pi x 40.52^2 / 4 m2 = 10055.25 x 1289.53 = 12.9665e6 N/m.
    assert waterplane_stiffness(case) == pytest.approx(12.9665e6, rel=1e-5)
    # The core's heave stiffness from its dry heave period, K33 = m (2 pi / T3)^2, adds the lines'
    # vertical tangent: above the waterplane's, by under 1 % (measured 0.8 %).
    mass = case.get("spar.weight") / case.get("site.gravity")
    core = mass * (2.0 * math.pi / periods(case)["diagonal"]["heave"]) ** 2
    assert 1.0 < core / waterplane_stiffness(case) < 1.01
    # A tapered hull: the diameter where the still water level cuts the section, interpolated.
    tapered = case.with_overrides(
        {"spar.sections": [{"length": 216.4, "bottom_diameter": 40.52, "top_diameter": 20.26}]}
    )
    # At the 198.14 m draft the diameter is 40.52 - 20.26 x 198.14 / 216.4 = 21.97 m.
    assert waterplane_stiffness(tapered) == pytest.approx(1025 * 9.81 * math.pi / 4 * 21.9697**2, rel=1e-4)
