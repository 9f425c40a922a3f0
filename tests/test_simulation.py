"""The Python API of one simulation: ``spardyn.simulate``, ``spardyn.periods`` and
``spardyn._native.simulate`` on the real core (no stand-ins)."""

from __future__ import annotations

import copy
import importlib.util
import json
import math
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import spardyn
from closed_forms import steady_amplitudes, steady_pitch_amplitude
from spardyn import _native
from spardyn.errors import CaseError, ConvergenceError, InputError
from spardyn.spectra import target_spectrum, wave_components

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
STATISTICS = {
    *("max", "min", "mean", "std", "significant", "tz", "upcrossings", "mpm"),  # over the window
    *("amplitude", "record_max", "record_min", "record_peak"),
}

# 60 s at dt = 0.1 s with a 20 s ramp: 601 instants, the statistics over the last 30 s.
SHORT = {
    "simulation.time_step": 0.1,
    "simulation.duration": 60.0,
    "simulation.ramp_duration": 20.0,
    "simulation.output_window": [30.0, 60.0],
}


@pytest.fixture(scope="module")
def short() -> spardyn.Result:
    return spardyn.simulate("paper-A", SHORT)


def test_dataset_dimensions_coordinates_and_units(short: spardyn.Result) -> None:
    ds = short.dataset
    assert dict(ds.sizes) == {"time": 601, "dof": 6, "line": 4}
    np.testing.assert_allclose(ds["time"].values, np.arange(601) * 0.1, rtol=0, atol=1e-12)
    assert tuple(ds["dof"].values) == DOFS
    assert tuple(ds["dof_unit"].values) == ("m", "m", "m", "rad", "rad", "rad")
    assert list(ds["line"].values) == [0, 1, 2, 3]
    assert ds["displacement"].dims == ("time", "dof")
    assert ds["velocity"].dims == ("time", "dof")
    assert ds["wave_elevation"].dims == ("time",)
    assert ds["fairlead_tension"].dims == ("time", "line")
    assert ds["iterations"].dims == ("time",) and ds["iterations"].dtype == np.int32
    assert ds.attrs["case"] == "paper-A"
    assert ds.attrs["instruction_set"] == spardyn.instruction_set
    for name in ("displacement", "velocity", "wave_elevation", "fairlead_tension"):
        assert np.isfinite(ds[name].values).all(), name
    # At rest at the equilibrium at t = 0, the wave ramped in from zero.
    assert np.all(ds["displacement"].values[0] == 0.0) and np.all(ds["velocity"].values[0] == 0.0)
    # (the elevation is read off the axis point where it meets the surface: round-off of 1e2 m)
    assert abs(ds["wave_elevation"].values[0]) < 1e-12 and ds["iterations"].values[0] == 0
    assert (ds["iterations"].values[1:] >= 1).all()
    # A head sea: the wave elevation grows to the 3.5 m amplitude once ramped in (to the
    # secant's 1e-6 m where the displaced axis meets the surface).
    assert np.abs(ds["wave_elevation"].values).max() == pytest.approx(3.5, abs=1e-3)
    # The recorded elevation is the waterline of the step's last load evaluation, at the pose
    # before the last correction (as a coupled run's tensions are): measured within 2.9e-7 m of the closed
    # form at the recorded pose (at that pose itself it was within 4.5e-13 m). A sample a step
    # late would be up to 0.18 m off (a omega dt).
    np.testing.assert_allclose(
        ds["wave_elevation"].values, _closed_form_elevation(short), rtol=0, atol=1e-6
    )
    # At rest the four lines pull alike, 2.72 MN (H0 = 2500 kN at 30 deg is 2887 kN at the design
    # height; the spar has sunk 2.8 m); in the head sea the side lines (90 and 270 deg) mirror
    # each other at every instant (measured within 4e-14 of the tension, round-off), and the
    # lines along the wave pull against each other: the one at 0 deg, its anchor downwave (+x),
    # slackens as the spar surges toward it and the one at 180 deg tightens (their difference
    # follows the surge, correlation -0.994 measured; -0.9 bounds it).
    tension = ds["fairlead_tension"].values
    np.testing.assert_allclose(tension[0], tension[0, 0], rtol=1e-12, atol=0)
    case = short.case
    h0, angle = case.get("mooring.initial_horizontal_force"), case.get("mooring.fairlead_angle")
    assert tension[0, 0] < h0 / math.cos(math.radians(angle))
    np.testing.assert_allclose(tension[:, 1], tension[:, 3], rtol=1e-12, atol=0)
    surge = ds["displacement"].sel(dof="surge").values
    assert np.corrcoef(tension[:, 0] - tension[:, 2], surge)[0, 1] < -0.9


def _closed_form_elevation(result: spardyn.Result) -> np.ndarray:
    """The regular head sea's elevation where the displaced axis of each recorded pose meets it.

    eta = r(t) H/2 cos(k x - omega t), r = (1 - cos(pi t / T_r)) / 2 up to T_r, then 1; deep
    water (tanh(k h) = 1 - 7e-21) k = omega^2 / g. x is where the displaced axis meets the
    surface: z_G + heave + l cos(pitch) = eta at x = surge + l sin(pitch), z_G = -(draft - CG
    above keel).
    """
    case, ds = result.case, result.dataset
    t = ds["time"].values
    pose = ds["displacement"].values + result.equilibrium
    omega = 2.0 * math.pi / case.get("waves.period")
    ramp_duration = case.get("simulation.ramp_duration")
    ramp = np.where(t < ramp_duration, 0.5 * (1.0 - np.cos(math.pi * t / ramp_duration)), 1.0)
    cg_depth = case.get("spar.draft") - case.get("spar.cg_above_keel")
    k = omega**2 / case.get("site.gravity")
    amplitude = case.get("waves.height") / 2.0
    eta = np.zeros_like(t)
    for _ in range(10):  # fixed point in l, contracting by k H/2 tan(pitch) < 2e-3 per pass
        lever = (eta + cg_depth - pose[:, 2]) / np.cos(pose[:, 4])
        eta = ramp * amplitude * np.cos(k * (pose[:, 0] + lever * np.sin(pose[:, 4])) - omega * t)
    return eta


def test_without_stretching_the_elevation_is_found_at_the_recorded_pose() -> None:
    # The load stops at z = 0 there, so the elevation is the secant's at the recorded pose
    # itself: measured within 4.5e-13 m of the closed form.
    result = spardyn.simulate("paper-A", {**SHORT, "hydrodynamics.stretching": "none"})
    np.testing.assert_allclose(
        result.dataset["wave_elevation"].values,
        _closed_form_elevation(result),
        rtol=0,
        atol=1e-9,
    )


def test_equilibrium_is_the_solved_still_water_pose(short: spardyn.Result) -> None:
    eq = short.equilibrium
    assert eq.shape == (6,)
    # The paper's weight + mooring pull exceed the buoyancy at the design draft, so the spar sinks
    # (the Rust tests check the force balance to 1e-9). By hand: W + 4 H0 tan 30 deg - rho g A d
    # = 2600 + 5.774 - 2569.18 = 36.60 MN over rho g A = 12.966 MN/m (A = pi 40.52^2 / 4 m^2) is
    # 2.8225 m; the lines pull less as the spar sinks, so it sinks less: measured 0.78 %, 2 %
    # bounds it.
    assert -eq[2] < 2.8225 and -eq[2] == pytest.approx(2.8225, rel=0.02)
    assert np.abs(eq[[0, 1, 3, 4, 5]]).max() < 1e-12
    np.testing.assert_array_equal(short.dataset.attrs["equilibrium"], eq)
    # The mean offset is the mean pose from the design position over the output window (30 to
    # 60 s), averaged here from the recorded histories, not from the summary.
    t = short.dataset["time"].values
    inside = (t >= 30.0 - 1e-9) & (t <= 60.0 + 1e-9)
    pose = short.dataset["displacement"].values[inside] + short.dataset.attrs["equilibrium"]
    np.testing.assert_allclose(short.mean_offset, pose.mean(axis=0), rtol=0, atol=1e-12)


def test_steady_periods_and_the_periods_command_run_end_to_end(short: spardyn.Result) -> None:
    # spardyn.steady_periods: the periods about the run's mean pose over its output window,
    # that pose averaged here from the recorded histories.
    t = short.dataset["time"].values
    inside = (t >= 30.0 - 1e-9) & (t <= 60.0 + 1e-9)
    pose = (short.dataset["displacement"].values[inside] + short.equilibrium).mean(axis=0)
    steady = spardyn.steady_periods(short.case, result=short)
    about = spardyn.periods(short.case, about=pose)
    for kind in ("diagonal", "eigen"):
        assert steady[kind] == pytest.approx(about[kind], rel=1e-9), kind
    # The mean surge offset of this short run (0.53 m) is small: the symmetric lines' tangent
    # changes with the square of the offset (the surge period 52 % longer about 10 m), so about
    # it the period changes by (0.53 / 10)^2 x 52 % = 0.15 % (measured 0.03 %): 1 % bounds it.
    at_rest = spardyn.periods(short.case)
    assert abs(pose[0] - at_rest["equilibrium"]["surge"]) < 1.0
    assert steady["diagonal"]["surge"] == pytest.approx(at_rest["diagonal"]["surge"], rel=0.01)
    # `spardyn periods` on the real core: its JSON is those numbers (the run is deterministic), its
    # table the same to its two decimals.
    sets = [f"--set={key}={json.dumps(value)}" for key, value in SHORT.items()]
    command = [sys.executable, "-m", "spardyn.cli", "periods", "--case", "paper-A", *sets]
    printed = json.loads(subprocess.run([*command, "--json"], capture_output=True, text=True, check=True).stdout)
    assert printed["t0"]["diagonal"] == at_rest["diagonal"]
    assert printed["steady"]["eigen"] == steady["eigen"]
    table = subprocess.run(command, capture_output=True, text=True, check=True).stdout.splitlines()
    assert table[2].split()[4:] == [f"{at_rest['diagonal'][dof]:.2f}" for dof in DOFS]


def test_summary_matches_the_time_histories(short: spardyn.Result) -> None:
    assert set(short.summary) == set(DOFS)
    ds = short.dataset
    in_window = (ds["time"].values >= 30.0 - 1e-9) & (ds["time"].values <= 60.0 + 1e-9)
    for dof in DOFS:
        stats = short.summary[dof]
        assert set(stats) == STATISTICS, dof
        x = ds["displacement"].sel(dof=dof).values
        window = x[in_window]
        # Computed independently from the returned histories: equal to round-off.
        assert stats["max"] == window.max() and stats["min"] == window.min(), dof
        assert stats["mean"] == pytest.approx(window.mean(), rel=1e-12, abs=1e-18), dof
        assert stats["amplitude"] == pytest.approx((window.max() - window.min()) / 2, rel=1e-12, abs=1e-18), dof
        assert stats["record_max"] == x.max() and stats["record_min"] == x.min(), dof
        assert stats["record_peak"] == x[np.argmax(np.abs(x))], dof
        # docs/model.md 10.5: the population std, 4 std, the up-crossings of the mean, T / N and
        # the Rayleigh MPM mean + std sqrt(2 ln N).
        std = window.std()
        assert stats["std"] == pytest.approx(std, rel=1e-9, abs=1e-15), dof
        assert stats["significant"] == pytest.approx(4.0 * std, rel=1e-9, abs=1e-15), dof
        crossings = int(np.count_nonzero((window[:-1] < window.mean()) & (window[1:] >= window.mean())))
        if dof in ("surge", "heave", "pitch"):  # the others rest at round-off: their counts are noise
            assert stats["upcrossings"] == crossings, dof
            assert stats["tz"] == pytest.approx(30.0 / crossings, rel=1e-9), dof
            expected_mpm = window.mean() + std * math.sqrt(2.0 * math.log(crossings))
            assert stats["mpm"] == pytest.approx(expected_mpm, rel=1e-9), dof
    # A head sea moves surge, heave and pitch only. Surge against the rigid cylinder's closed form
    # (tests/closed_forms.py, 0.68 m): measured 2 % above it over this short window, 25 % bounds
    # it. Heave: the closed form's forced 4.8e-3 m is a floor (the start's free heave, a 28 s
    # mode, adds to it in a 60 s record: measured 0.030 m). Pitch against the surge-pitch closed
    # form (0.01215 rad): measured 10 % above it here (the free pitch mode, excited by the start,
    # adds), 3.5 % in the steady state of a 1200 s run; 25 % bounds it.
    closed = steady_amplitudes(short.case)
    assert abs(short.summary["surge"]["amplitude"] / closed["surge"] - 1.0) < 0.25
    assert short.summary["heave"]["amplitude"] > closed["heave"]
    assert abs(short.summary["pitch"]["amplitude"] / steady_pitch_amplitude(short.case) - 1.0) < 0.25
    for dof in ("sway", "roll", "yaw"):
        assert abs(short.summary[dof]["record_peak"]) < 1e-9, dof


def test_same_case_gives_the_same_numbers_twice() -> None:
    first = spardyn.simulate("paper-A", SHORT)
    second = spardyn.simulate("paper-A", SHORT)
    assert first.summary == second.summary
    for name in first.dataset.data_vars:
        np.testing.assert_array_equal(first.dataset[name].values, second.dataset[name].values, err_msg=name)
    np.testing.assert_array_equal(first.equilibrium, second.equilibrium)


def test_native_simulate_returns_what_the_dataset_holds(short: spardyn.Result) -> None:
    raw = _native.simulate(spardyn.load_case("paper-A", SHORT).native())
    expected = {
        "time",
        "displacement",
        "velocity",
        "wave_elevation",
        "fairlead_tension",
        "iterations",
        "equilibrium",
        "summary",
        "statistics",
        "tension_max",
        "tension_min",
        "mean_iterations",
        "steps_completed",
        "instruction_set",
    }
    assert set(raw) == expected
    assert raw["instruction_set"] == spardyn.instruction_set == short.dataset.attrs["instruction_set"]
    assert raw["displacement"].shape == (601, 6) and raw["fairlead_tension"].shape == (601, 4)
    assert raw["steps_completed"] == 600
    np.testing.assert_array_equal(raw["displacement"], short.dataset["displacement"].values)
    np.testing.assert_array_equal(raw["tension_max"], raw["fairlead_tension"].max(axis=0))
    np.testing.assert_array_equal(raw["tension_min"], raw["fairlead_tension"].min(axis=0))
    assert raw["mean_iterations"] == pytest.approx(raw["iterations"][1:].mean(), rel=1e-12)
    # The window statistics of each line's fairlead tension (the record's window, 30 to 60 s).
    fairlead = raw["statistics"]["fairlead"]
    inside = (raw["time"] >= 30.0 - 1e-9) & (raw["time"] <= 60.0 + 1e-9)
    assert len(fairlead) == 4 and set(raw["statistics"]) == {"fairlead", "anchor", "wave_elevation"}
    for line, stats in enumerate(fairlead):
        record = raw["fairlead_tension"][inside, line]
        assert stats["max"] == record.max() and stats["min"] == record.min(), line
        assert stats["std"] == pytest.approx(record.std(), rel=1e-9), line


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ({"waves.height": -1.0}, "waves.height"),
        ({"simulation.time_step": 0.0}, "simulation.time_step"),
        ({"simulation.time_step": math.nan}, "simulation.time_step"),
        ({"damping.ratio": 1.5}, "damping.ratio"),
        ({"waves.hieght": 1.0}, "waves.hieght"),
    ],
)
def test_bad_overrides_raise_case_errors(override: dict[str, Any], field: str) -> None:
    with pytest.raises(CaseError) as caught:
        spardyn.simulate("paper-A", override)
    assert caught.value.field == field
    assert isinstance(caught.value, InputError) and isinstance(caught.value, ValueError)


def test_unknown_case_raises_a_case_error() -> None:
    with pytest.raises(CaseError, match="paper-Z"):
        spardyn.simulate("paper-Z")


@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        (("simulation", "time_step"), -0.1, "simulation.time_step"),
        (("spar", "weight"), math.nan, "spar.weight"),
        (("waves", "height"), 5000.0, "height"),
    ],
)
def test_bad_values_reaching_the_core_raise_input_errors(path: tuple[str, str], value: float, message: str) -> None:
    # Past the case validation, straight to the core: an error naming the field, never NaN.
    case = copy.deepcopy(spardyn.load_case("paper-A", SHORT).native())
    case[path[0]][path[1]] = value
    with pytest.raises(InputError, match=message):
        _native.simulate(case)


def test_a_missing_section_reaching_the_core_raises_an_input_error() -> None:
    case = copy.deepcopy(spardyn.load_case("paper-A", SHORT).native())
    del case["waves"]
    with pytest.raises(InputError, match="waves"):
        _native.simulate(case)


def test_a_sea_error_reaching_the_core_is_worded_by_its_key() -> None:
    # It read "hydrodynamics: waves.significant_height = ...", as if [hydrodynamics] held it.
    case = copy.deepcopy(spardyn.load_case("paper-jonswap", SHORT).native())
    case["waves"]["significant_height"] = -1.0
    with pytest.raises(InputError, match=r"^waves.significant_height: must be > 0 \(got -1\)$"):
        _native.simulate(case)


def _case_error(call: Callable[[], object]) -> CaseError:
    with pytest.raises(CaseError) as caught:
        call()
    return caught.value


def test_core_input_errors_about_a_key_name_the_file_that_set_it(tmp_path: Path) -> None:
    # Checks only the built model can make (they need the hull's buoyancy, the added mass, the
    # spectrum's default frequency limits): raised by the core with `field` (and `involves`),
    # named against the file by Case.
    path = tmp_path / "light-yaw.toml"
    path.write_text('extends = "paper-A"\n[spar.inertia]\nroll = 1.0e12\npitch = 1.0e12\nyaw = 1.0e-6\n')
    error = _case_error(lambda: spardyn.periods(spardyn.load_case(path)))
    assert (error.file, error.field) == (str(path), "spar.inertia.yaw")
    assert "nearly singular (got 1e-6)" in error.reason
    assert isinstance(error.__cause__, InputError) and error.__cause__.field == "spar.inertia.yaw"

    error = _case_error(lambda: spardyn.simulate("paper-A", {**SHORT, "spar.weight": 1.0e10}))
    assert (error.file, error.field) == ("shipped:paper-A", "spar.weight")
    assert "cannot float" in error.reason and "(spar.weight set by an override; spar.sections set in" in error.reason

    # Judged with other keys, set elsewhere: each one's origin is said.
    light = tmp_path / "light-water.toml"
    light.write_text('extends = "paper-A"\n[site]\nwater_density = 900.0\n')
    error = _case_error(lambda: spardyn.periods(spardyn.load_case(light)))
    assert (error.file, error.field) == (str(light), "spar.weight")
    assert error.reason.endswith(
        f"(spar.weight set in shipped:paper-A; spar.sections set in shipped:paper-A; "
        f"site.water_density set in {light}; site.gravity set in shipped:paper-A)"
    )

    # One frequency limit against the other's default: the one given is named.
    error = _case_error(lambda: spardyn.periods(spardyn.load_case("paper-jonswap", {"waves.frequency_min": 1.0})))
    assert (error.file, error.field) == ("shipped:paper-jonswap", "waves.frequency_min")
    assert "default 0.32 Hz of the other limit" in error.reason
    assert error.reason.endswith("(waves.frequency_min set by an override; waves.peak_period set in shipped:paper-jonswap)")

    # The spectra of a regular case.
    error = _case_error(lambda: target_spectrum(spardyn.load_case("paper-A"), [0.08]))
    assert (error.field, error.file) == ("waves.kind", "shipped:paper-A")

    # An input error about an argument, not a key of the case, stays an InputError.
    with pytest.raises(InputError) as caught:
        spardyn.rao("paper-A", [0.08], drag="quadratic")
    assert type(caught.value) is InputError


def test_a_finely_discretized_spread_sea_is_accepted() -> None:
    # The paper's sea as 100,000 components in 16 directions: its amplitudes add up to 1.5 km,
    # past the 914.4 m depth, which the core once refused although the sea is the same.
    case = spardyn.load_case(
        "paper-jonswap",
        {"waves.component_count": 100000, "waves.spreading_exponent": 4.0, "waves.direction_count": 16},
    )
    assert wave_components(case)["amplitude"].sum() > case.get("site.water_depth")
    periods = spardyn.periods(case)
    assert all(math.isfinite(value) for value in periods["eigen"].values())


def test_a_step_that_does_not_converge_raises_with_time_and_dof() -> None:
    # One iteration per step cannot confirm 0.01 % once the spar moves (abrupt start).
    case = spardyn.load_case(
        "paper-A",
        {**SHORT, "simulation.start": "abrupt", "simulation.ramp_duration": 0.0, "simulation.maximum_iterations": 1},
    )
    with pytest.raises(ConvergenceError, match=r"t = [0-9.]+ s .* in (surge|sway|heave|roll|pitch|yaw)") as caught:
        spardyn.simulate(case)
    # The keys that set the test, with their values (the tolerance paper-A's, 1e-4).
    message = str(caught.value)
    assert "after 1 iterations (simulation.maximum_iterations)" in message
    tolerance = case.get("simulation.tolerance")
    assert message.endswith(f"above simulation.tolerance = {tolerance:g}"), message


def test_progress_is_called_with_fractions_in_order() -> None:
    fractions: list[float] = []
    spardyn.simulate("paper-A", progress=fractions.append)
    # The full 72,000 steps take a few hundred ms here; the core polls every 100 ms.
    assert fractions, "never called"
    assert all(isinstance(f, float) and 0.0 <= f <= 1.0 for f in fractions), fractions
    assert fractions == sorted(fractions), fractions


def test_a_short_run_returns_as_soon_as_it_is_done() -> None:
    # 20 steps take about 1 ms of CPU; the call must not wait for the next 100 ms progress poll.
    case = spardyn.load_case(
        "paper-A", {"simulation.duration": 1.0, "simulation.ramp_duration": 0.5, "simulation.output_window": [0.0, 1.0]}
    ).native()
    _native.simulate(case)  # warm
    walls = []
    for _ in range(10):
        start = time.perf_counter()
        _native.simulate(case)
        walls.append(time.perf_counter() - start)
    # The median of ten calls under 50 ms: half the polling interval, fifty times the work
    # (generous for a loaded machine, and not fooled by a call that happens to return fast).
    assert sorted(walls)[5] < 0.05, walls


def test_progress_errors_stop_the_run() -> None:
    def fail(_: float) -> None:
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        spardyn.simulate("paper-A", progress=fail)


def test_periods_keys_and_values() -> None:
    periods = spardyn.periods("paper-A")
    assert set(periods) == {"diagonal", "diagonal_added_mass", "eigen", "equilibrium", "modes"}
    assert tuple(periods["modes"]) == DOFS and all(tuple(periods["modes"][mode]) == DOFS for mode in DOFS)
    for kind in ("diagonal", "diagonal_added_mass", "eigen"):
        assert tuple(periods[kind]) == DOFS, kind
        assert all(value > 0 and math.isfinite(value) for value in periods[kind].values()), kind
    eigen, diagonal, added = periods["eigen"], periods["diagonal"], periods["diagonal_added_mass"]
    # Added mass lengthens every period but yaw (a slender body has no yaw added mass).
    for dof in ("surge", "heave", "pitch"):
        assert added[dof] > diagonal[dof], dof
    assert added["yaw"] == diagonal["yaw"]
    # Heave and yaw are uncoupled upright: the eigenproblem gives their diagonal periods.
    for dof in ("heave", "yaw"):
        assert eigen[dof] == pytest.approx(added[dof], rel=1e-12), dof
    # Symmetric mooring: sway = surge, roll = pitch.
    assert eigen["sway"] == pytest.approx(eigen["surge"], rel=1e-12)
    assert eigen["roll"] == pytest.approx(eigen["pitch"], rel=1e-12)
    # The two diagonal kinds share K_ii: (T_added / T_dry)^2 = 1 + A_ii / M_ii. Added mass
    # (Cm - 1) rho pi D^2/4 = a per metre of draft d, z_G the CG above the keel: A11 = a d,
    # A55 = a [(d - z_G)^3 + z_G^3] / 3, the keel disc A33 = rho D^3 / 6 (kg, kg m^2); dry mass
    # m = W/g, the solid cylinder I55 = m (R^2/4 + L^2/12) + m (z_G - L/2)^2.
    case = spardyn.load_case("paper-A")
    rho, g = case.get("site.water_density"), case.get("site.gravity")
    D, L = case.get("spar.sections")[0]["diameter"], case.get("spar.sections")[0]["length"]
    d, z_g = case.get("spar.draft"), case.get("spar.cg_above_keel")
    a = (case.get("hydrodynamics.inertia_coefficient") - 1.0) * rho * math.pi * D**2 / 4.0
    m = case.get("spar.weight") / g
    pitch_inertia = m * (D**2 / 16.0 + L**2 / 12.0) + m * (z_g - L / 2.0) ** 2
    ratios = {
        "surge": a * d / m,
        "sway": a * d / m,
        "heave": rho * D**3 / 6.0 / m,
        "roll": a * ((d - z_g) ** 3 + z_g**3) / 3.0 / pitch_inertia,
        "pitch": a * ((d - z_g) ** 3 + z_g**3) / 3.0 / pitch_inertia,
        "yaw": 0.0,
    }
    # Measured within 7e-16 (the hull's Simpson integrals are exact on a cylinder).
    for dof, ratio in ratios.items():
        assert (added[dof] / diagonal[dof]) ** 2 == pytest.approx(1.0 + ratio, rel=1e-12), dof
    # The paper's way for case A (Table 3: 215.43, 28.04, 50.84, 102.97 s): ours differ by the
    # solid-cylinder inertias and the exact catenary; 5 % bounds the gaps (0.6, 0.9, 3.7, 2.7 %).
    for dof, paper in (("surge", 215.43), ("heave", 28.04), ("pitch", 50.84), ("yaw", 102.97)):
        assert diagonal[dof] == pytest.approx(paper, rel=0.05), dof


def test_periods_about_a_pose() -> None:
    at_rest = spardyn.periods("paper-A")
    equilibrium = [at_rest["equilibrium"][dof] for dof in DOFS]
    assert spardyn.periods("paper-A", about=equilibrium)["eigen"] == pytest.approx(at_rest["eigen"], rel=1e-12)
    # About an offset pose the tangent stiffness changes (the paper's Table 3 "steady state"),
    # the same 10 m upwave as downwave (the lines are symmetric about the YZ plane).
    downwave, upwave = list(equilibrium), list(equilibrium)
    downwave[0] += 10.0
    upwave[0] -= 10.0
    down = spardyn.periods("paper-A", about=downwave)["eigen"]
    up = spardyn.periods("paper-A", about=upwave)["eigen"]
    assert down == pytest.approx(up, rel=1e-9)
    # At the design height (heave 0) each line is the force-excursion curve's (H, k = dH/de at
    # the excursion e). Surge dx: the lines along X move by -dx and +dx; the side lines (span
    # L) turn to s = hypot(L, dx), e = s - L, so K11 = k(-dx) + k(dx) + 2 [k(e) dx^2/s^2 +
    # H(e) L^2/s^3] (N/m), and the dry diagonal period is 2 pi sqrt(m / K11). Lines solved at
    # every evaluation as the curve's are (the default tables shift the period by 5e-8).
    case = spardyn.load_case("paper-A", {"mooring.evaluation": "solve"})
    span = _native.mooring_curve(case.native(), np.array([0.0]))["initial"]["span_m"]
    m = case.get("spar.weight") / case.get("site.gravity")
    for dx in (0.0, 10.0, -10.0, 30.0):
        s = math.hypot(span, dx)
        curve = _native.mooring_curve(case.native(), np.array([-dx, dx, s - span]))
        k, H = curve["horizontal_stiffness_N_per_m"], curve["horizontal_force_N"]
        K11 = k[0] + k[1] + 2.0 * (k[2] * (dx / s) ** 2 + H[2] * span**2 / s**3)
        period = spardyn.periods(case, about=[dx, 0.0, 0.0, 0.0, 0.0, 0.0])["diagonal"]["surge"]
        # Both solve the line to 1e-12 of its length: measured within 4e-13 (30 m), 4e-15 (10 m).
        assert period == pytest.approx(2.0 * math.pi * math.sqrt(m / K11), rel=1e-11), dx
    for bad in ([0.0, 0.0, 0.0], [0.0, 0.0, math.nan, 0.0, 0.0, 0.0]):
        with pytest.raises(InputError, match="about"):
            spardyn.periods("paper-A", about=bad)


def _numpy_reference() -> Any:
    path = Path(__file__).resolve().parents[1] / "benchmarks" / "numpy_reference.py"
    spec = importlib.util.spec_from_file_location("numpy_reference", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_an_independent_numpy_implementation_gives_the_same_response() -> None:
    # benchmarks/numpy_reference.py re-implements the model and the step from the equations
    # (strips, Wheeler, Morison, elastic catenaries, added mass, modal damping, Newmark).
    # 20 s from the abrupt start: surge reaches metres, every term works. The lines are solved
    # at every evaluation, as the reference does, so that the equilibria agree to 1e-9 m (the
    # default tables are within 1e-8 of the tension: 1.5e-9 m of heave; the Rust test
    # verification/line_table.rs compares the two).
    case = spardyn.load_case(
        "paper-A",
        {
            "mooring.evaluation": "solve",
            "simulation.start": "abrupt",
            "simulation.duration": 20.0,
            "simulation.ramp_duration": 0.0,
            "simulation.output_window": [0.0, 20.0],
        },
    ).native()
    ours = _native.simulate(case)
    reference = _numpy_reference().Reference(case)
    np.testing.assert_allclose(reference.equilibrium, ours["equilibrium"], rtol=0, atol=1e-9)
    _, theirs, _ = reference.run(case["simulation"]["time_step"], len(ours["time"]) - 1, 0.0, 1)
    for dof in (0, 2, 4):
        scale = np.abs(ours["displacement"][:, dof]).max()
        # 1e-4: both stop iterating at 0.01 % (4e-6 measured over 50 s).
        np.testing.assert_allclose(theirs[:, dof], ours["displacement"][:, dof], rtol=0, atol=1e-4 * scale)


def test_runaway_records_are_input_errors_not_aborts() -> None:
    # 2e10 samples: the histories were allocated (and the process aborted) before the core
    # counted the steps.
    with pytest.raises(InputError, match=r"simulation\.duration: more than 1e7 time steps .* \(got 1e9\)"):
        spardyn.simulate("paper-A", {"simulation.duration": 1e9})
    # 3.6e19 steps overflowed the sample count (a PanicException); the override is named.
    with pytest.raises(CaseError, match=r"more than 1e7 time steps") as caught:
        spardyn.simulate("paper-A", {"simulation.time_step": 1e-16})
    assert caught.value.reason.endswith(
        "(simulation.duration set in shipped:paper-A; simulation.time_step set by an override)"
    )


def test_the_core_checks_what_the_case_files_check() -> None:
    # Case dicts straight to the core (as ensembles of hand-made dicts do): a window past the
    # record gave NaN statistics with status "ok", a runaway strip count aborted the process.
    short = spardyn.load_case("paper-A", {"simulation.duration": 600.0, "simulation.output_window": [0.0, 600.0]}).native()
    short["simulation"]["output_window"] = [5000.0, 6000.0]
    with pytest.raises(InputError, match=r"simulation\.output_window: must end by simulation\.duration = 600 s \(got \[5000, 6000\]\)"):
        _native.simulate(short)
    short["simulation"]["output_window"] = [0.0, 600.0]
    short["hydrodynamics"]["strip_count"] = 10**9
    with pytest.raises(InputError, match=r"^hydrodynamics.strip_count: must be in \[1, 10000\] \(got 1e9\)$"):
        _native.simulate(short)
    short["hydrodynamics"]["strip_count"] = 22
    short["simulation"]["tangent_interval"] = 0
    with pytest.raises(InputError, match=r"^simulation\.tangent_interval: must be in \[1, 1e7\] \(got 0\)$"):
        _native.simulate(short)


def test_newtons_tangent_kept_between_steps_reaches_the_same_response() -> None:
    # simulation.tangent_interval: the default keeps Newton's tangent for 20 steps, 1 takes one
    # at every iteration. The same solution of every step to far below the 0.01 % test
    # (measured 1.1e-11, 7.2e-10 and 2.0e-12 of surge, heave and pitch), but not the same bits:
    # the key reaches the integrator.
    case = spardyn.load_case("paper-A", SHORT)
    assert case.get("simulation.tangent_interval") == 20
    kept = _native.simulate(case.native())
    every = _native.simulate(case.with_overrides({"simulation.tangent_interval": 1}).native())
    response = np.abs(every["displacement"][:, [0, 2, 4]]).max(axis=0)
    gap = np.abs(kept["displacement"][:, [0, 2, 4]] - every["displacement"][:, [0, 2, 4]]).max(axis=0)
    assert np.all(gap < 1e-9 * response), gap / response
    assert np.any(gap > 0.0)
    np.testing.assert_array_equal(kept["iterations"], every["iterations"])


def test_record_interval_keeps_every_kth_step_and_says_so(tmp_path) -> None:
    # 2,400 steps at dt = 0.05 s, kept every 7th: t = 0, 0.35, ..., 119.7 s (2400 // 7 + 1 rows),
    # each row the full record's; the summary is over every step, so it is unchanged.
    overrides = {"simulation.duration": 120.0}
    full = spardyn.simulate("paper-A", overrides)
    sparse = spardyn.simulate("paper-A", {**overrides, "simulation.record_interval": 7})
    assert sparse.dataset.sizes["time"] == 2400 // 7 + 1
    for name in ("displacement", "velocity", "wave_elevation", "fairlead_tension", "iterations", "time"):
        np.testing.assert_array_equal(sparse.dataset[name].values, full.dataset[name].values[::7], err_msg=name)
    # (as text: a DOF at rest has no up-crossing, and its NaN tz is unequal to itself)
    assert json.dumps(sparse.summary, sort_keys=True) == json.dumps(full.summary, sort_keys=True)
    assert sparse.dataset.attrs["record_interval"] == 7 and full.dataset.attrs["record_interval"] == 1
    assert sparse.dataset.attrs["recorded_time_step"] == pytest.approx(0.35, rel=1e-15)
    path = tmp_path / "sparse.nc"
    sparse.dataset.to_netcdf(path, engine="scipy")
    import xarray as xr

    with xr.open_dataset(path) as back:  # stated in the file
        assert back.attrs["record_interval"] == 7 and back.attrs["time_step"] == 0.05
    # A sweep's histories take it too.
    members = [{}, {"simulation.record_interval": 7}]
    swept = spardyn.sweep(spardyn.load_case("paper-A", overrides), members=members, histories=True)
    np.testing.assert_array_equal(swept["member_time"].values[1, : 2400 // 7 + 1], full.dataset["time"].values[::7])
    for bad in (0, 2.5, 10**8):
        with pytest.raises(CaseError, match="simulation.record_interval"):
            spardyn.load_case("paper-A", {"simulation.record_interval": bad})
