"""Irregular seas and current: spectra, components, the simulated elevation, the
current's static offset, and the case validation of the new keys."""

from __future__ import annotations

import numpy as np
import pytest

import spardyn
from spardyn import _native
from spardyn.errors import CaseError
from spardyn.spectra import (
    response_spectra,
    response_statistics,
    target_spectrum,
    transfer_function,
    wave_components,
)


def _variance(case: spardyn.Case) -> float:
    return float(np.sum(wave_components(case)["amplitude"] ** 2) / 2.0)


@pytest.mark.parametrize(
    "overrides",
    [
        {},
        {"waves.discretization": "equal_energy"},
        {"waves.kind": "pierson_moskowitz"},
        {"waves.seed": 99, "waves.component_count": 50},
    ],
)
def test_discretized_variance_is_m0_within_one_percent(overrides: dict) -> None:
    base = spardyn.load_case("paper-jonswap")
    if overrides.get("waves.kind") == "pierson_moskowitz":
        data = base.to_toml().replace('kind = "jonswap"', 'kind = "pierson_moskowitz"').replace("gamma = 3.3\n", "")
        case = spardyn.Case.from_toml(data)
    else:
        case = base.with_overrides(overrides)
    tp = case.get("waves.peak_period")
    f = np.linspace(0.5 / tp, 4.0 / tp, 200_001)
    m0 = np.trapezoid(target_spectrum(case, f), f)  # target over the discretized range
    # Within 1 % of the target variance. The bins carry their own energy, so it holds for
    # every seed.
    assert _variance(case) == pytest.approx(m0, rel=1e-2)
    # The default range [0.5, 4] fp keeps 99.5 % of Hs^2/16 = m0 over all frequencies.
    assert _variance(case) == pytest.approx(7.0**2 / 16.0, rel=6e-3)


def test_table_spectrum_variance_and_density() -> None:
    case = spardyn.load_case(
        "paper-A",
        {
            "waves": {"kind": "table", "frequencies": [0.05, 0.08, 0.1, 0.2], "densities": [0.0, 10.0, 4.0, 0.5]},
        },
    )
    exact = 0.5 * 10.0 * 0.03 + 0.5 * 14.0 * 0.02 + 0.5 * 4.5 * 0.1
    assert _variance(case) == pytest.approx(exact, rel=1e-6)
    assert target_spectrum(case, [0.065, 0.3]) == pytest.approx([5.0, 0.0])


def _short(seed: int, duration: float = 600.0) -> spardyn.Case:
    return spardyn.load_case(
        "paper-jonswap",
        {"waves.seed": seed, "simulation.duration": duration, "simulation.ramp_duration": 100.0,
         "simulation.output_window": [100.0, duration]},
    )


def test_same_seed_same_elevation_different_seed_different() -> None:
    a = spardyn.simulate(_short(3)).dataset["wave_elevation"].values
    b = spardyn.simulate(_short(3)).dataset["wave_elevation"].values
    c = spardyn.simulate(_short(4)).dataset["wave_elevation"].values
    np.testing.assert_array_equal(a, b)
    assert np.sqrt(np.mean((a - c)[1000:] ** 2)) > 0.5  # m: independent seas of Hs = 7 m differ by ~2.5 m rms


def test_simulated_elevation_spectrum_matches_the_target() -> None:
    duration = 3700.0
    result = spardyn.simulate(_short(7, duration))
    spectra = response_spectra(result.dataset, window=(100.0, duration), segment=600.0)
    f = spectra["frequency"].values
    measured = spectra["wave_elevation"].values
    target = target_spectrum(result.case, f)
    # Band energies over 0.03 Hz bands across 0.05-0.20 Hz: each band holds about 21 components
    # and 18 Welch frequencies of 11 half-overlapping 600 s segments; the band energy of such an
    # estimate scatters by a few percent (window leakage on the steep forward face adds ~2 %).
    # 10 % is about 2.5 of those standard deviations; seed 7 deviates by at most 4.3 %.
    for lo in np.arange(0.05, 0.2, 0.03):
        band = (f >= lo) & (f < lo + 0.03)
        assert np.trapezoid(measured[band], f[band]) == pytest.approx(
            np.trapezoid(target[band], f[band]), rel=0.10
        ), lo
    stats = response_statistics(result.dataset, window=(100.0, duration))
    # The documented definitions on the same 36,001 samples (100 s to the end, both included):
    # the mean, the population sigma, significant = 4 sigma, maximum = max |x - mean| (m, rad).
    # Summation order alone: equal to round-off (measured equal).
    time = result.dataset["time"].values
    in_window = (time >= 100.0 - 1e-9) & (time <= duration + 1e-9)
    assert in_window.sum() == 36_001
    for dof in ("surge", "heave", "pitch"):
        x = result.dataset["displacement"].sel(dof=dof).values[in_window]
        mean = x.sum() / x.size
        sigma = np.sqrt(((x - mean) ** 2).sum() / x.size)
        assert stats[dof]["mean"] == pytest.approx(mean, rel=1e-12), dof
        assert stats[dof]["std"] == pytest.approx(sigma, rel=1e-12), dof
        assert stats[dof]["significant"] == pytest.approx(4.0 * sigma, rel=1e-12), dof
        assert stats[dof]["maximum"] == pytest.approx(np.abs(x - mean).max(), rel=1e-12), dof
    assert stats["surge"]["significant"] > 0.0
    assert stats["sway"]["significant"] < 1e-6 * stats["surge"]["significant"]  # long-crested along +X


def test_steady_current_alone_gives_the_static_offset_of_drag_and_mooring() -> None:
    speed = 1.0
    # Ballasted to the design draft, so that the fairleads sit at the height of the lines'
    # initial configuration, which the force-excursion curve below assumes (sunk by the
    # paper's 2.8 m imbalance they would be 2.8 m lower, where the lines pull 1.3 % less at
    # this offset: the gap an earlier version of this test left open).
    case = spardyn.load_case(
        "paper-A",
        {
            "spar.imbalance": "ballast",
            "waves.height": 0.0,
            "current.speed": speed,
            "simulation.time_step": 0.5,
            "simulation.duration": 20000.0,
            "simulation.output_window": [10000.0, 20000.0],
        },
    )
    result = spardyn.simulate(case)
    offset = result.summary["surge"]["mean"]
    assert np.allclose(result.equilibrium, 0.0)
    # Drag on the wetted draft at rest: 0.5 rho Cd D U^2 times the draft at the mean pose (the
    # mean heave the offset lines pull down).
    wetted = case.get("spar.draft") - result.summary["heave"]["mean"]
    drag = 0.5 * 1025.0 * 1.0 * 40.52 * speed**2 * wetted
    # Mooring: the downstream line (anchor at 180 deg) pulled away by the offset, the upstream one
    # slackened, the two side lines turned by the offset over their span.
    curve = _native.mooring_curve(case.native(), np.array([offset, -offset]))
    span = curve["initial"]["span_m"]
    side = _native.mooring_curve(case.native(), np.array([np.hypot(span, offset) - span]))
    force = curve["horizontal_force_N"][0] - curve["horizontal_force_N"][1]
    force += 2.0 * side["horizontal_force_N"][0] * offset / np.hypot(span, offset)
    # Measured 1.4e-5 (offset 45.4 m, 4.11 MN). Left out above: the mean heave (4 mm) and pitch
    # (2.6e-4 rad) move the fairleads off the curve's height by millimetres, and the pitch tilts
    # the strips by cos^2(pitch) = 1 - 7e-8. 1e-4 bounds them.
    assert offset > 0.0
    assert force == pytest.approx(drag, rel=1e-4)


@pytest.mark.parametrize(
    ("overrides", "field"),
    [
        ({"waves.gamma": 0.5}, "waves.gamma"),
        ({"waves.significant_height": -1.0}, "waves.significant_height"),
        ({"waves.component_count": 0}, "waves.component_count"),
        ({"waves.seed": -1}, "waves.seed"),
        ({"waves.frequency_min": 0.2, "waves.frequency_max": 0.1}, "waves.frequency_max"),
        ({"waves.spreading_exponent": 5.0}, "waves.direction_count"),
        ({"waves.discretization": "random"}, "waves.discretization"),
        ({"waves.height": 7.0}, "waves.height"),
        ({"current.speed": -1.0}, "current.speed"),
        ({"current.profile": "log"}, "current.profile"),
    ],
)
def test_bad_sea_inputs_are_case_errors(overrides: dict, field: str) -> None:
    with pytest.raises(CaseError) as error:
        spardyn.load_case("paper-jonswap", overrides)
    assert error.value.field == field


@pytest.mark.parametrize(
    ("waves", "field"),
    [
        ({"frequencies": [0.1, 0.05], "densities": [1.0, 1.0]}, "waves.frequencies[1]"),
        ({"frequencies": [0.1, 0.2], "densities": [1.0]}, "waves.densities"),
        ({"frequencies": [0.1, 0.2], "densities": [0.0, 0.0]}, "waves.densities"),
        ({"frequencies": [0.1, 0.2], "densities": [1.0, -1.0]}, "waves.densities[1]"),
    ],
)
def test_bad_tables_are_case_errors(waves: dict, field: str) -> None:
    with pytest.raises(CaseError) as error:
        spardyn.load_case("paper-A", {"waves": {"kind": "table", **waves}})
    assert error.value.field == field


def test_existing_cases_are_unchanged_by_the_current_table() -> None:
    case = spardyn.load_case("paper-A")
    assert case.get("current.speed") == 0.0
    assert "current" in case.native()


def test_time_domain_transfer_function_matches_the_frequency_domain_rao() -> None:
    # A small sea, Cd = 0, no stretching: the linear regime, where the simulated H1
    # transfer function must be the core's frequency-domain RAO (spardyn.rao) within 2 %.
    duration = 10_000.0
    case = spardyn.load_case(
        "paper-jonswap",
        {
            "waves.significant_height": 0.5,
            "hydrodynamics.drag_coefficient": 0.0,
            "hydrodynamics.stretching": "none",
            "simulation.time_step": 0.2,
            "simulation.duration": duration,
            "simulation.ramp_duration": 200.0,
            "simulation.output_window": [600.0, duration],
        },
    )
    result = spardyn.simulate(case)
    h = transfer_function(result.dataset, window=(600.0, duration), segment=400.0)
    # The caller's own Welch spectra (as sea_state_figures passes them) give the same function.
    welch = response_spectra(result.dataset, window=(600.0, duration), segment=400.0)
    reused = transfer_function(result.dataset, window=(600.0, duration), segment=400.0, spectra=welch)
    np.testing.assert_array_equal(reused.values, h.values)
    np.testing.assert_array_equal(reused["coherence"].values, h["coherence"].values)
    f = h["frequency"].values
    # The band 0.065-0.12 Hz (0.8-1.5 fp) holds 80 % of the sea's variance.
    band = (f >= 0.065) & (f <= 0.12)
    S = target_spectrum(case, f)
    assert np.trapezoid(S[band], f[band]) > 0.75 * np.trapezoid(S, f)
    rao = spardyn.rao(case, f[band])
    for dof in ("surge", "pitch"):
        ratio = np.abs(h.sel(dof=dof).values[band]) / np.abs(rao.sel(dof=dof).values)
        # 2 %: each H1 value is a Hann-window-weighted average of the RAO over the
        # components near its bin (0.0025 Hz wide, where surge's |RAO| ~ f^-2 changes by ~5 %),
        # scattered by the weak second-order response (coherence > 0.998); 23 half-overlapping
        # 400 s segments. Measured: surge 1.3 %, pitch 0.64 % at worst.
        assert np.max(np.abs(ratio - 1.0)) < 0.02, (dof, ratio)
    # Heave is left out: its RAO passes through zero at 0.1 Hz (the keel's pressure cancels the
    # keel disc's inertia), where the second-order heave dominates and the coherence falls.
    assert np.abs(rao.sel(dof="heave").values).min() < 1e-2 * np.abs(rao.sel(dof="heave").values).max()


def test_an_empty_window_or_segment_is_named() -> None:
    # numpy's "zero-size array" and scipy's nperseg errors said neither what nor why.
    result = spardyn.simulate(
        "paper-A",
        {
            "simulation.duration": 60.0,
            "simulation.time_step": 0.1,
            "simulation.ramp_duration": 20.0,
            "simulation.output_window": [20.0, 60.0],
        },
    )
    with pytest.raises(ValueError, match=r"window \(5000.0, 6000.0\) s holds 0 samples of the record \[0.0, 60.0\] s"):
        response_statistics(result.dataset, (5000.0, 6000.0))
    with pytest.raises(ValueError, match="holds 0 samples"):
        response_spectra(result.dataset, window=(5000.0, 6000.0))
    with pytest.raises(ValueError, match=r"segment = 0.0 s: must span at least 2 samples \(0.2 s\)"):
        response_spectra(result.dataset, segment=0.0)
