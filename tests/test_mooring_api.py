"""``spardyn.mooring`` and ``spardyn mooring --line/--profile``: the case's lines at a pose.

Each number is checked against one found apart from the function under test: the stiffness
against central differences of the force, the force against the lines' tensions summed by
hand, the tensions against the run's first sample, the profile's ends against the fairlead and
anchor, the undisplaced lines against the paper's design.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import spardyn
from spardyn import _native, mooring
from spardyn.cases import load_case
from spardyn.errors import CaseError, InputError

# Central-difference steps: 1 mm in translation, 1e-5 rad in rotation.
STEPS = np.array([1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5])


def differences(case: object, pose: np.ndarray) -> np.ndarray:
    """``-dQ/dx`` by central differences of :func:`spardyn.mooring.force`."""
    columns = []
    for j, step in enumerate(STEPS):
        up, down = pose.copy(), pose.copy()
        up[j] += step
        down[j] -= step
        columns.append(-(mooring.force(case, up) - mooring.force(case, down)) / (2.0 * step))
    return np.column_stack(columns)


@pytest.mark.parametrize("pose", [None, [12.0, -4.0, 0.5, 0.01, -0.02, 0.03]])
def test_stiffness_is_the_derivative_of_the_force_and_symmetric(pose: list[float] | None) -> None:
    # The exact form (paper-A's mooring.model) is conservative: K = -dQ/dx is symmetric. The
    # differences' truncation, (step^2 / 6) Q''', is below 1e-6 of the largest entry here.
    case = load_case("paper-A")
    at = mooring.state(case, pose)
    K = mooring.stiffness(case, pose)
    assert K.shape == (6, 6)
    scale = np.abs(K).max()
    np.testing.assert_allclose(differences(case, at["pose"]), K, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(K, K.T, rtol=0, atol=1e-9 * scale)
    assert np.all(np.linalg.eigvalsh(0.5 * (K[:2, :2] + K[:2, :2].T)) > 0.0)  # surge and sway restored


def test_the_paper_springs_stiffness_is_the_derivative_of_their_force() -> None:
    # mooring.model = "paper": horizontal springs along the initial headings (not conservative
    # in general); the tangent is still the derivative of the force.
    case = load_case("paper-A", {"mooring.model": "paper"})
    pose = np.array([8.0, 3.0, 0.0, 0.0, 0.01, 0.02])
    K = mooring.stiffness(case, pose)
    np.testing.assert_allclose(differences(case, pose), K, rtol=0, atol=1e-6 * np.abs(K).max())


def test_the_force_is_the_lines_pulls_summed_by_hand() -> None:
    # Q = sum over lines of (F, r x F) with F = H e_h - V e_z from the fairlead toward the
    # anchor and r the fairlead from the CG, all from the per-line results: surge offset only,
    # so the body is not rotated and r is the fairlead's global position less the CG's.
    case = load_case("paper-A")
    pose = np.array([15.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    at = mooring.state(case, pose)
    spar = case.data["spar"]
    cg = np.array([pose[0], pose[1], spar["cg_above_keel"] - spar["draft"] + pose[2]])
    total = np.zeros(6)
    for fairlead, anchor, horizontal, vertical in zip(
        at["fairlead"], at["anchor"], at["horizontal_force"], at["vertical_force"], strict=True
    ):
        way = (anchor - fairlead)[:2]
        pull = np.array([*(horizontal * way / np.linalg.norm(way)), -vertical])
        total += np.concatenate([pull, np.cross(fairlead - cg, pull)])
    np.testing.assert_allclose(at["force"], total, rtol=0, atol=1e-9 * np.abs(total).max())
    assert at["force"][0] < 0.0  # pulled back


def test_the_undisplaced_lines_are_the_paper_design() -> None:
    # At the design position each line leaves its fairlead with H0 at the fairlead angle
    # (paper section 6), its anchor on the seabed at the design's anchor radius.
    case = load_case("paper-A")
    at = mooring.state(case, np.zeros(6))
    initial = case.core(_native.mooring_curve, np.empty(0))["initial"]
    h0 = case.data["mooring"]["initial_horizontal_force"]
    np.testing.assert_allclose(at["horizontal_force"], h0, rtol=1e-9)
    np.testing.assert_allclose(at["vertical_force"], initial["vertical_force_N"], rtol=1e-9)
    np.testing.assert_allclose(at["fairlead_tension"], math.hypot(h0, initial["vertical_force_N"]), rtol=1e-9)
    np.testing.assert_allclose(at["anchor"][:, 2], -case.data["site"]["water_depth"], rtol=1e-12)
    radii = np.hypot(at["anchor"][:, 0], at["anchor"][:, 1])
    np.testing.assert_allclose(radii, initial["anchor_radius_m"], rtol=1e-12)
    # Grounded line: the anchor sees H alone.
    assert np.all(at["grounded_length"] > 0.0)
    np.testing.assert_array_equal(at["anchor_tension"], at["horizontal_force"])


def test_tensions_are_the_runs_first_sample() -> None:
    # A run starts at rest at the equilibrium; its first recorded fairlead tensions are the
    # lines' at that pose (through the run's interpolation table: within its 6e-9 of the tension).
    case = load_case(
        "paper-A", {"simulation.duration": 1.0, "simulation.ramp_duration": 0.0, "simulation.output_window": [0.0, 1.0]}
    )
    first = spardyn.simulate(case).dataset["fairlead_tension"].isel(time=0).to_numpy()
    tensions = mooring.tensions(case)
    assert set(tensions) == {"fairlead", "anchor"}
    np.testing.assert_allclose(tensions["fairlead"], first, rtol=1e-8)
    assert np.all(tensions["anchor"] < tensions["fairlead"])  # the line's weight hangs between


def test_an_offset_loads_the_lines_upwave_and_slackens_the_others() -> None:
    case = load_case("paper-A")
    headings = np.radians(case.data["mooring"]["headings"])
    offset = np.array([20.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    at_rest, moved = mooring.tensions(case, np.zeros(6))["fairlead"], mooring.tensions(case, offset)["fairlead"]
    # A line toward -x (cos heading < 0) is stretched by a +x offset, one toward +x slackened.
    along = np.abs(np.cos(headings)) > 0.5
    np.testing.assert_array_equal(np.sign(moved - at_rest)[along], -np.sign(np.cos(headings))[along])


@pytest.mark.parametrize("pose", [None, [10.0, 5.0, -1.0, 0.02, 0.03, -0.05]])
def test_profile_runs_from_the_anchor_to_the_fairlead(pose: list[float] | None) -> None:
    case = load_case("paper-A")
    at = mooring.state(case, pose)
    for line in range(len(at["fairlead_tension"])):
        points = mooring.profile(case, pose, line)
        assert points.shape[1] == 3 and len(points) > 100
        np.testing.assert_allclose(points[0], at["anchor"][line], rtol=0, atol=1e-9)
        np.testing.assert_allclose(points[-1], at["fairlead"][line], rtol=0, atol=1e-6)
        assert np.all(points[:, 2] >= -case.data["site"]["water_depth"] - 1e-9)
        # In the vertical plane of the line: every point on the anchor-fairlead vertical plane.
        way = at["fairlead"][line][:2] - at["anchor"][line][:2]
        normal = np.array([-way[1], way[0]]) / np.linalg.norm(way)
        np.testing.assert_allclose((points[:, :2] - at["anchor"][line][:2]) @ normal, 0.0, atol=1e-6)


def test_the_fairlead_of_an_exact_line_follows_the_body() -> None:
    # At a pure surge x the exact form's fairleads are the undisplaced ones moved by x.
    case = load_case("paper-A")
    rest, moved = mooring.state(case, np.zeros(6)), mooring.state(case, [7.0, 0, 0, 0, 0, 0])
    shift = [[7.0, 0.0, 0.0]] * len(rest["fairlead"])
    np.testing.assert_allclose(moved["fairlead"] - rest["fairlead"], shift, atol=1e-9)


def test_curve_of_each_line_is_the_shared_curve_of_the_paper() -> None:
    # paper-A's lines are copies of one: every line's curve is mooring_curve's (the paper's
    # design line at its initial span and height), to the rounding of the spans.
    case = load_case("paper-A")
    excursions = np.linspace(-40.0, 40.0, 9)
    shared = case.core(_native.mooring_curve, excursions)
    for line in range(len(case.data["mooring"]["headings"])):
        curve = mooring.curve(case, excursions, line)
        np.testing.assert_allclose(curve["horizontal_force_N"], shared["horizontal_force_N"], rtol=1e-9)
        np.testing.assert_allclose(curve["vertical_force_N"], shared["vertical_force_N"], rtol=1e-9)
        assert curve["regime"] == shared["regime"] and curve["touchdown_segment"] == shared["touchdown_segment"]


def test_bad_input_names_the_argument() -> None:
    lines = len(load_case("paper-A").data["mooring"]["headings"])
    below = rf"line: must be a line of the case, 0 to {lines - 1} \(got {lines}\)"
    with pytest.raises(InputError, match=below):
        mooring.curve("paper-A", [0.0], line=lines)
    with pytest.raises(InputError, match=r"line: must be a line of the case, 0 to"):
        mooring.profile("paper-A", line=lines)
    with pytest.raises(InputError, match=r"pose: must be six finite numbers"):
        mooring.force("paper-A", [0.0, 1.0])
    with pytest.raises(InputError, match=r"pose: must be six finite numbers"):
        mooring.stiffness("paper-A", [0.0, 0.0, math.nan, 0.0, 0.0, 0.0])
    with pytest.raises((InputError, spardyn.CatenaryError), match=r"seabed"):
        mooring.tensions("paper-A", [0.0, 0.0, -1000.0, 0.0, 0.0, 0.0])  # the fairleads under the seabed


def test_a_bad_case_is_a_case_error() -> None:
    with pytest.raises(CaseError):
        mooring.stiffness(load_case("paper-A", {"mooring.fairlead_above_cg": -1.0e4}))


def test_mooring_command_for_another_line_and_the_profile(tmp_path: Path) -> None:
    profile = tmp_path / "lines.png"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "spardyn.cli",
            "mooring",
            "--case",
            "paper-B",
            "--line",
            "2",
            "--excursions",
            "-10:10:10",
            "--json",
            "--profile",
            str(profile),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    out = json.loads(done.stdout)
    assert out["line"] == 2 and out["case"] == "paper-B" and out["excursion_m"] == [-10.0, 0.0, 10.0]
    expected = mooring.curve("paper-B", [-10.0, 0.0, 10.0], line=2)
    np.testing.assert_allclose(out["horizontal_force_N"], expected["horizontal_force_N"], rtol=1e-15)
    assert profile.read_bytes()[:4] == b"\x89PNG"
    assert f"wrote {profile}" in done.stderr
