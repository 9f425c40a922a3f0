"""Free decay (``spardyn.decay``, ``spardyn decay``) and the mode shapes of ``spardyn periods``.

Each number is checked against one found independently: an exact damped sinusoid, the closed
form of a single-DOF oscillator whose mass and stiffness are written down by hand, the
generalized eigenproblem's own equation, and the damped period of the modal damping's ratio.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import spardyn
from spardyn.cases import load_case
from spardyn.decay import NOISE_FLOOR, log_decrement
from spardyn.errors import CaseError, InputError

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


def damped_cosine(zeta: float, period: float, amplitude: float, step: float, cycles: int) -> tuple:
    """``A exp(-zeta omega t) cos(omega_d t)`` sampled every ``step`` over ``cycles`` periods."""
    omega = 2.0 * math.pi / period
    damped = omega * math.sqrt(1.0 - zeta**2)
    time = np.arange(0.0, cycles * period, step)
    return time, amplitude * np.exp(-zeta * omega * time) * np.cos(damped * time), 2.0 * math.pi / damped


# --- the logarithmic decrement -------------------------------------------------------------


@given(
    zeta=st.floats(0.005, 0.3),
    period=st.floats(2.0, 400.0),
    amplitude=st.floats(1e-2, 1e2),
)
def test_log_decrement_of_an_exact_damped_sinusoid(zeta: float, period: float, amplitude: float) -> None:
    # Successive maxima of a damped cosine are exactly T_d apart with the ratio
    # exp(zeta omega T_d), so delta = 2 pi zeta / sqrt(1 - zeta^2) and the routine's zeta is
    # exact but for the parabola through three samples h apart. Its vertex is off the maximum
    # by the cubic term, x''' h^2 / (6 x'') = (zeta omega / 3) h^2 at most (x''' = 2 zeta
    # omega^3 x at a maximum), so a period (two vertices) is within zeta (omega h)^2 / (3 pi)
    # of T_d, plus 1e-6 for the quartic term; at 100 samples a period, measured at most 0.36
    # of that over zeta in [0.005, 0.3] and 12 sampling phases, and each ratio within 9.9e-6
    # of zeta (tolerance 3e-5).
    time, record, damped_period = damped_cosine(zeta, period, amplitude, period / 100.0, 12)
    periods, ratios, peak_times, peaks = log_decrement(time, record, period, amplitude)
    assert len(periods) >= 1 and len(ratios) == len(periods) == len(peaks) - 1
    vertex = zeta * (2.0 * math.pi / 100.0) ** 2 / (3.0 * math.pi)
    np.testing.assert_allclose(periods, damped_period, rtol=1e-6 + vertex)
    np.testing.assert_allclose(ratios, zeta, rtol=3e-5)
    assert np.all(peaks > NOISE_FLOOR * amplitude)
    np.testing.assert_allclose(np.diff(peak_times), periods)


def test_log_decrement_ignores_a_faster_coupled_wiggle() -> None:
    # A surge decay carries the faster pitch mode: peaks closer than half a period are not cycles.
    time, record, damped_period = damped_cosine(0.05, 100.0, 5.0, 0.5, 12)
    wiggle = 0.05 * np.exp(-0.02 * time) * np.cos(2.0 * math.pi * time / 11.0)
    periods, ratios, _, _ = log_decrement(time, record + wiggle, 100.0, 5.0)
    assert len(periods) >= 8
    np.testing.assert_allclose(np.mean(periods), damped_period, rtol=2e-3)
    np.testing.assert_allclose(np.mean(ratios), 0.05, rtol=5e-2)


def test_a_record_without_a_cycle_is_an_error_not_nan() -> None:
    time = np.arange(0.0, 100.0, 0.1)
    with pytest.raises(InputError, match=r"no cycle to measure"):
        log_decrement(time, 2.0 * np.exp(-time / 5.0), 20.0, 2.0)  # overdamped: no peak at all
    time, record, _ = damped_cosine(0.05, 60.0, 1.0, 0.1, 2)
    shorter = time < 90.0  # one and a half periods: one maximum (near 59.6 s)
    with pytest.raises(InputError, match=r"1 peak\(s\)"):
        log_decrement(time[shorter], record[shorter], 60.0, 1.0)


# --- decays of the model -------------------------------------------------------------------


def _diagonal(index: int, value: float) -> list[list[float]]:
    matrix = [[0.0] * 6 for _ in range(6)]
    matrix[index][index] = value
    return matrix


def test_heave_decay_of_a_single_dof_oscillator_matches_its_closed_form() -> None:
    # paper-A's heave made a linear oscillator written down by hand: no added mass in heave
    # (m = W / g), no structural damping or drag, an additional stiffness 77 times the
    # hydrostatic rho g pi D^2 / 4 and an additional damping of 10 % of critical. Expected
    # T_d = 2 pi / (omega_n sqrt(1 - zeta^2)), omega_n = sqrt(k / m). The tolerance (1e-3) is
    # the average-acceleration scheme's period lengthening, (omega dt / 2)^2 / 3 = 3.3e-4 at the
    # decay's 100 steps a period (measured 2.6e-4 with the damping), and the mooring's heave
    # stiffness, left out of k (5e-5 of it: the eigenproblem's period against the closed form's).
    weight, gravity, density, diameter = 2.6e9, 9.81, 1025.0, 40.52
    mass = weight / gravity
    additional = 1e9
    stiffness = additional + density * gravity * math.pi * diameter**2 / 4.0
    zeta = 0.1
    case = load_case(
        "paper-A",
        {
            "spar.additional_stiffness": _diagonal(2, additional),
            "spar.additional_damping": _diagonal(2, 2.0 * zeta * math.sqrt(stiffness * mass)),
            "damping.ratio": 0.0,
            "hydrodynamics.heave_added_mass": "none",
            "hydrodynamics.drag_coefficient": 0.0,
        },
    )
    result = spardyn.decay(case, "heave", 0.5)
    omega = math.sqrt(stiffness / mass)
    assert len(result.periods) >= 8
    np.testing.assert_allclose(result.natural_period, 2.0 * math.pi / omega, rtol=1e-4)
    np.testing.assert_allclose(result.periods, 2.0 * math.pi / (omega * math.sqrt(1.0 - zeta**2)), rtol=1e-3)
    np.testing.assert_allclose(result.damping_ratios, zeta, rtol=2e-3)
    assert result.peaks[0] < 0.5  # the first peak after t = 0, one cycle down


def test_paper_a_heave_decay_period_is_the_eigen_period_damped() -> None:
    # paper-A's heave is a mode of its own (symmetric lines, no coupling to the others) with
    # the modal damping's ratio 0.05 and no drag (heave moves no water across the hull), so its
    # decay has the period T_n / sqrt(1 - 0.05^2), T_n from `spardyn periods` (the generalized
    # eigenproblem, added mass included). Measured: 28.9360 s against 28.9360 s (T_n 28.8998 s).
    # Tolerance 1e-4: the scheme's lengthening at dt = 0.05 s is 1e-5, the lines' nonlinearity
    # over 1 m of heave about as small.
    eigen = spardyn.periods("paper-A")["eigen"]["heave"]
    result = spardyn.decay("paper-A", "heave")
    assert result.amplitude == 1.0  # the documented default
    np.testing.assert_allclose(result.period, eigen / math.sqrt(1.0 - 0.05**2), rtol=1e-4)
    np.testing.assert_allclose(result.damping_ratio, 0.05, rtol=2e-3)
    summary = result.summary()
    assert summary["period"] == result.period and summary["damping_ratio"] == result.damping_ratio
    assert summary["periods"] == result.periods.tolist()


def test_a_surge_decay_feels_the_drag() -> None:
    # Drag adds to the 5 % modal damping, more at the larger early cycles (quadratic in the
    # velocity): every cycle's ratio is above 0.05 and they fall cycle by cycle.
    result = spardyn.decay("paper-A", "surge", 10.0)
    assert len(result.damping_ratios) >= 8
    assert np.all(result.damping_ratios > 0.05)
    assert np.all(np.diff(result.damping_ratios) < 0.0)


# --- bad input -----------------------------------------------------------------------------


def test_an_unknown_dof_is_an_error() -> None:
    with pytest.raises(InputError, match=r"dof: must be one of surge, sway, heave, roll, pitch, yaw, got 'twist'"):
        spardyn.decay("paper-A", "twist")


@pytest.mark.parametrize("amplitude", [0.0, -1.0, math.nan, math.inf])
def test_a_non_positive_amplitude_is_an_error(amplitude: float) -> None:
    with pytest.raises(InputError, match=r"amplitude: must be a positive finite number \(m\)"):
        spardyn.decay("paper-A", "surge", amplitude)


def test_an_overdamped_mode_has_no_cycle_to_measure() -> None:
    # Three times the critical damping in heave: the record creeps back without a peak.
    heave = spardyn.periods("paper-A")["eigen"]["heave"]
    case = load_case("paper-A", {"spar.additional_damping": _diagonal(2, 3.0 * 2.0 * 3.0e8 * 2.0 * math.pi / heave)})
    with pytest.raises(InputError, match=r"no cycle to measure"):
        spardyn.decay(case, "heave")


def test_a_dof_without_restoring_is_an_error() -> None:
    # Every fairlead on the axis: nothing restores yaw.
    case = load_case("paper-A", {"mooring.fairlead_radius": 0.0})
    with pytest.raises(InputError, match=r"the yaw of case paper-A has no restoring"):
        spardyn.decay(case, "yaw")


def test_an_initial_pitch_past_90_degrees_names_the_key() -> None:
    # The core's rule, checked on load (spardyn._native.check_case), before any run.
    with pytest.raises(CaseError, match=r"simulation\.initial_displacement\[4\]: the pitch \(deg\) must be within"):
        load_case("paper-A", {"simulation.initial_displacement": [0.0, 0.0, 0.0, 0.0, 95.0, 0.0]})


def test_an_initial_state_needs_six_numbers() -> None:
    with pytest.raises(CaseError, match=r"simulation\.initial_velocity"):
        load_case("paper-A", {"simulation.initial_velocity": [0.0, 1.0]})


# --- the initial state ---------------------------------------------------------------------


def test_zero_initial_state_keeps_a_run_bit_for_bit() -> None:
    short = {"simulation.duration": 60.0, "simulation.output_window": [30.0, 60.0]}
    plain = spardyn.simulate("paper-A", short)
    zeros = spardyn.simulate(
        "paper-A", {**short, "simulation.initial_displacement": [0.0] * 6, "simulation.initial_velocity": [0.0] * 6}
    )
    assert plain.dataset["displacement"].to_numpy().tobytes() == zeros.dataset["displacement"].to_numpy().tobytes()


def test_the_run_starts_displaced_and_moving_in_the_case_units() -> None:
    case = load_case(
        "paper-A",
        {
            "simulation.duration": 1.0,
            "simulation.ramp_duration": 0.0,
            "simulation.output_window": [0.0, 1.0],
            "simulation.initial_displacement": [3.0, 0.0, 0.0, 0.0, 2.0, 0.0],
            "simulation.initial_velocity": [0.0, 0.5, 0.0, 0.0, 0.0, 1.0],
        },
    )
    first = spardyn.simulate(case).dataset.isel(time=0)
    np.testing.assert_allclose(first["displacement"].to_numpy(), [3.0, 0, 0, 0, math.radians(2.0), 0], atol=1e-12)
    np.testing.assert_allclose(first["velocity"].to_numpy(), [0, 0.5, 0, 0, 0, math.radians(1.0)], atol=0)


# --- mode shapes ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["paper-A", "paper-B"])
def test_modes_follow_the_platforms_symmetry(name: str) -> None:
    # The paper's spar is axisymmetric with four lines 90 deg apart, so heave and yaw are
    # modes of their own, surge couples only with pitch, and the sway mode is the surge mode
    # turned by 90 deg about z (surge -> sway, pitch -> -roll). That the shapes solve
    # K phi = omega^2 M phi is checked in the core against K by finite differences
    # (modal.rs). Each mode is unit in its own DOF.
    modes = spardyn.periods(name)["modes"]
    assert list(modes) == list(DOFS) and all(list(modes[mode]) == list(DOFS) for mode in DOFS)
    for mode in DOFS:
        assert modes[mode][mode] == 1.0
    for mode in ("heave", "yaw"):
        np.testing.assert_allclose([modes[mode][dof] for dof in DOFS if dof != mode], 0.0, atol=1e-9)
    surge, sway = modes["surge"], modes["sway"]
    np.testing.assert_allclose([surge[dof] for dof in ("sway", "heave", "roll", "yaw")], 0.0, atol=1e-9)
    assert surge["pitch"] != 0.0
    np.testing.assert_allclose(sway["roll"], -surge["pitch"], rtol=1e-6)
    np.testing.assert_allclose(modes["roll"]["sway"], -modes["pitch"]["surge"], rtol=1e-6)


def test_periods_json_gains_modes(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "periods", "--json", "--set", "simulation.duration=600"],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    periods = json.loads(done.stdout)
    assert {"t0", "steady", "modes"} <= set(periods)
    assert list(periods["modes"]) == list(DOFS)
    assert all(periods["modes"][dof][dof] == 1.0 for dof in DOFS)
    # The surge mode carries a little pitch of the opposite sign (the hull's drag and
    # added mass centre below the CG).
    assert abs(periods["modes"]["surge"]["pitch"]) < 1e-2


# --- the command ---------------------------------------------------------------------------


def test_decay_json_end_to_end(tmp_path: Path) -> None:
    plot = tmp_path / "decay.png"
    done = subprocess.run(
        [sys.executable, "-m", "spardyn.cli", "decay", "--case", "paper-A", "--dof", "heave", "--json"]
        + ["--plot", str(plot)],
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    out = json.loads(done.stdout)
    assert set(out) == {"dof", "periods", "damping_ratios", "period", "damping_ratio"}
    assert out["dof"] == "heave" and len(out["periods"]) == len(out["damping_ratios"]) >= 8
    assert out["period"] == pytest.approx(np.mean(out["periods"]), rel=1e-12)
    assert out["damping_ratio"] == pytest.approx(0.05, rel=2e-3)
    assert plot.read_bytes()[:4] == b"\x89PNG"


def test_decay_table_and_bad_input_from_the_command(capsys: pytest.CaptureFixture[str]) -> None:
    from spardyn import cli

    assert cli.main(["decay", "--dof", "yaw", "--amplitude", "3"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("case paper-A: yaw decay from 3 deg")
    assert lines[-1].startswith("mean: period 105.")
    assert cli.main(["decay", "--dof", "surge", "--amplitude", "-2"]) == 2
    assert "amplitude: must be a positive finite number (m), got -2.0" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli.main(["decay", "--dof", "twist"])
    assert "invalid choice: 'twist'" in capsys.readouterr().err
