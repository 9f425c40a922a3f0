"""The frequency-domain RAO with the drag linearized: against the drag-free RAO, the
time-domain steady state of a regular wave, and the sea state's severity."""

from __future__ import annotations

import numpy as np
import pytest

import spardyn
from spardyn.errors import InputError


def _no_drag(name: str) -> spardyn.Case:
    return spardyn.load_case(name, {"hydrodynamics.drag_coefficient": 0.0})


@pytest.mark.parametrize("name", ["paper-A", "paper-jonswap"])
def test_without_drag_the_linearized_rao_is_the_drag_free_one_exactly(name: str) -> None:
    case = _no_drag(name)
    f = np.linspace(0.003, 0.3, 60)
    linearized = spardyn.rao(case, f)
    assert linearized.attrs["drag"] == "linearized"
    np.testing.assert_array_equal(linearized.values, spardyn.rao(case, f, drag="none").values)


def test_an_unknown_drag_model_is_an_input_error_naming_the_field() -> None:
    # The core's check (spardyn.rao passes the string on): field, reason and value.
    with pytest.raises(InputError, match=r'^drag: must be "linearized" or "none" \(got quadratic\)$'):
        spardyn.rao("paper-A", [0.08], drag="quadratic")


def test_every_listed_drag_model_is_accepted_by_the_core() -> None:
    # DRAG_MODELS gives the command line its choices; the core decides what is valid.
    for drag in spardyn.spectra.DRAG_MODELS:
        assert spardyn.rao("paper-A", [0.08], drag=drag).attrs["drag"] == drag


def _fourier(x: np.ndarray, time: np.ndarray, omega: float) -> complex:
    """``X`` of ``x(t) = Re(X e^{i omega t})`` over a whole number of periods."""
    return complex(2.0 / x.size * np.sum(x * np.exp(-1j * omega * time)))


def _regular(height: float, period: float, overrides: dict, duration: float = 4000.0) -> tuple:
    """A regular-wave run of paper-A without stretching (the RAO integrates to the still water
    level) and its steady-state complex amplitudes per metre of wave amplitude, by DOF, over the
    whole periods in the last 1500 s."""
    window = (duration - (1500.0 // period) * period, duration)
    case = spardyn.load_case(
        "paper-A",
        {
            "waves.height": height,
            "waves.period": period,
            "hydrodynamics.stretching": "none",
            "simulation.duration": duration,
            "simulation.output_window": list(window),
            **overrides,
        },
    )
    run = spardyn.simulate(case).dataset.sel(time=slice(*window))
    time = run["time"].values[:-1]  # [t0, t1): whole periods
    omega = 2.0 * np.pi / period
    measured = {
        dof: _fourier(run["displacement"].sel(dof=dof).values[:-1], time, omega) / (height / 2.0)
        for dof in ("surge", "pitch")
    }
    return case, measured


def _errors(case: spardyn.Case, period: float, measured: dict, dof: str) -> tuple[float, float, float]:
    """Relative complex errors of the linearized and the drag-free RAO against ``measured``, and
    the relative difference of the two RAOs."""
    linearized, drag_free = (
        complex(spardyn.rao(case, [1.0 / period], drag=drag).sel(dof=dof)[0]) for drag in ("linearized", "none")
    )
    return (
        abs(measured[dof] - linearized) / abs(measured[dof]),
        abs(measured[dof] - drag_free) / abs(measured[dof]),
        abs(linearized - drag_free) / abs(linearized),
    )


def test_linearized_rao_matches_the_time_domain_pitch_below_the_resonance() -> None:
    # Not the paper's 12.5 s: there the surge and pitch are inertia-controlled and the
    # linearized drag moves the RAO by 2e-5 (H = 2 m) to 8e-5 (H = 7 m) only, below the time
    # domain's own residual (4e-4 at 2 m, 6e-3 at 7 m), so no tolerance tells the two drag models
    # apart; the RAO at that period is checked without drag, against the run and a closed-form
    # load, in crates/spardyn-sim/tests/verification/linear_response.rs. At 50 s, below the 65 s
    # pitch period, with 1 % structural damping, the drag moves the pitch RAO by 0.4 %.
    period = 50.0
    case, measured = _regular(2.0, period, {"damping.ratio": 0.01})
    error, free_error, models = _errors(case, period, measured, "pitch")
    print(f"pitch at 50 s: complex error linearized {error:.2e}, drag-free {free_error:.2e}, models {models:.2e}")
    # Measured 3.4e-4 (the drag's third harmonic, the waterline's motion and what is left of the
    # start-up transient: 2.3e-4 over an 8000 s run); 1e-3 is that with a margin of 3.
    tolerance = 1e-3
    assert error < tolerance
    # The RAOs differ by 4.2e-3 (measured), more than twice the tolerance: by the triangle
    # inequality the drag-free RAO then misses the time domain by more than the tolerance, so
    # this test fails with drag="none" (its error is 4.3e-3).
    assert models > 2.0 * tolerance, models


@pytest.mark.parametrize(("height", "tolerance"), [(1.0, 0.005), (3.0, 0.02)])
def test_linearized_rao_matches_the_time_domain_at_the_pitch_resonance(height: float, tolerance: float) -> None:
    # Where the drag matters most: a wave at the pitch period (65 s) with 1 % structural
    # damping, comparable to the drag's (without the drag the pitch RAO misses the run by 79 % at
    # H = 1 m, 162 % at H = 3 m). The Lorentz equivalent is exact for a harmonic relative
    # velocity; what is left grows with the wave as the drag's third harmonic and the
    # waterline's motion do.
    period = spardyn.periods("paper-A")["eigen"]["pitch"]
    case, measured = _regular(height, period, {"damping.ratio": 0.01})
    for dof in ("surge", "pitch"):
        error, free_error, models = _errors(case, period, measured, dof)
        print(
            f"H = {height} m, {dof}: complex error linearized {error:.2e}, drag-free {free_error:.2e}, "
            f"models differ {models:.2e}"
        )
        # The tolerances are the measured errors with a margin: H = 1 m, pitch 8.3e-4 and surge
        # 1.1e-4 against 0.5 % (a margin of 6); H = 3 m, surge 1.2e-2 and pitch 5.7e-3 against
        # 2 % (a margin of 1.6).
        assert error < tolerance, (dof, error)
        # The RAOs differ by more than twice the tolerance (measured: H = 1 m, pitch 0.79,
        # surge 0.135; H = 3 m, pitch 1.6, surge 0.19), so drag="none" fails the check above.
        assert models > 2.0 * tolerance, (dof, models)


def _resonance(case: spardyn.Case, dof: str, drag: str = "linearized") -> float:
    period = spardyn.periods(case)["eigen"][dof]
    return float(np.abs(spardyn.rao(case, [1.0 / period], drag=drag).sel(dof=dof).values[0]))


@pytest.mark.parametrize("dof", ["surge", "pitch"])
def test_a_larger_sea_damps_the_resonance_more(dof: str) -> None:
    small = spardyn.load_case("paper-jonswap", {"waves.significant_height": 2.0})
    large = spardyn.load_case("paper-jonswap", {"waves.significant_height": 7.0})
    drag_free = _resonance(small, dof, drag="none")
    at_small, at_large = _resonance(small, dof), _resonance(large, dof)
    # Measured |RAO| at the eigen period (302 s surge, 65 s pitch): surge 50.3 m/m drag-free,
    # 42.3 at Hs = 2 m, 30.4 at Hs = 7 m; pitch 0.0246, 0.0235, 0.0210 rad/m (5 % structural
    # damping besides the drag). The sea's energy lies far above these frequencies: sigma_r is
    # the wave-frequency relative velocity, which grows with Hs.
    print(f"{dof}: drag-free {drag_free:.4g}, Hs 2 m {at_small:.4g}, Hs 7 m {at_large:.4g}")
    assert at_large < at_small < drag_free


def test_run_writes_the_sea_state_figures_of_an_irregular_case(tmp_path) -> None:
    from matplotlib import image

    from spardyn import cli

    out = tmp_path / "run"
    overrides = [
        "simulation.duration=900",
        "simulation.ramp_duration=100",
        "simulation.output_window=[100, 900]",
        "waves.component_count=50",
    ]
    argv = ["run", "--case", "paper-jonswap", "--out", str(out), "--json"]
    assert cli.main([*argv, *(item for o in overrides for item in ("--set", o))]) == 0
    # Pixel sizes from plots.py, saved at 150 dpi: 8 in wide (1200 px) but the steady-state
    # figure's two columns, 11 in (1650 px); heights 2.2 n + 0.8 in for the n = 3 response DOFs
    # (time histories, steady state, RAO: 7.4 in, 1110 px), 2.0 n + 3.2 in with the elevation's
    # panel and the period axis (response spectra: 9.2 in, 1380 px), 3 in for the elevation
    # alone (450 px), 3.5 in for the tensions (525 px). Measured equal.
    expected = {
        "time_histories": (1110, 1200),
        "time_histories_window": (1110, 1650),
        "tension_histories": (525, 1200),
        "wave_elevation": (450, 1200),
        "response_spectra": (1380, 1200),
        "rao": (1110, 1200),
    }
    for name, size in expected.items():
        path = out / f"{name}.png"
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
        height, width, _ = image.imread(path).shape  # decodes: a valid PNG
        assert (height, width) == size, (name, height, width)


def test_run_of_a_regular_case_writes_no_sea_state_figures(tmp_path) -> None:
    from spardyn import cli

    out = tmp_path / "run"
    argv = ["run", "--out", str(out), "--json", "--rao-drag", "none"]
    assert cli.main(argv) == 0
    assert (out / "time_histories.png").exists()
    assert not (out / "rao.png").exists()


def test_frequencies_take_any_array_like_and_name_a_bad_shape() -> None:
    # A strided slice, a scalar and a list give the same numbers; the core needs contiguous 1-D.
    case = spardyn.load_case("paper-jonswap")
    f = np.linspace(0.05, 0.2, 8)
    dense = spardyn.spectra.target_spectrum(case, f[::2].copy())
    np.testing.assert_array_equal(spardyn.spectra.target_spectrum(case, f[::2]), dense)
    np.testing.assert_array_equal(spardyn.spectra.target_spectrum(case, list(f[::2])), dense)
    assert spardyn.spectra.target_spectrum(case, f[2])[0] == dense[1]
    rao = spardyn.rao(_no_drag("paper-A"), f[::2])
    assert rao.shape == (4, 6)
    assert spardyn.rao(_no_drag("paper-A"), 0.08).shape == (1, 6)
    with pytest.raises(InputError, match=r"frequencies: must be a 1-D array, got shape \(2, 4\)"):
        spardyn.spectra.target_spectrum(case, f.reshape(2, 4))
    # Named in Hz, as given (the core, handed 2 pi f, said "got -0.5026548245743669").
    with pytest.raises(InputError, match=r"^frequencies\[1\]: must be positive and finite \(Hz\), got -0.08$"):
        spardyn.rao("paper-A", [0.05, -0.08])
    with pytest.raises(InputError, match=r"^frequencies\[0\]: must be finite \(Hz\), got nan$"):
        spardyn.spectra.target_spectrum(case, [np.nan])


def test_sea_state_spectra_resolve_a_quarter_window_over_the_seas_band() -> None:
    from spardyn.spectra import sea_state_spectra, transfer_function, wave_components

    case = spardyn.load_case(
        "paper-jonswap",
        [
            "simulation.duration=900",
            "simulation.ramp_duration=100",
            "simulation.output_window=[100, 900]",
            "waves.component_count=50",
        ],
    )
    result = spardyn.simulate(case)
    computed = sea_state_spectra(result.dataset, case, (100.0, 900.0), "none")
    # Segments of a quarter of the 800 s window: Welch's resolution 1 / 200 s.
    frequency = computed.welch["frequency"].values
    assert frequency[1] - frequency[0] == pytest.approx(1.0 / 200.0, rel=1e-12)
    # The band: every Welch frequency within the components' span, and no other.
    span = wave_components(case)["frequency"]
    band = computed.rao["frequency"].values
    assert band.min() >= span.min() and band.max() <= span.max()
    assert np.count_nonzero((frequency >= span.min()) & (frequency <= span.max())) == band.size
    # The transfer function is the one computed alone with that segment.
    alone = transfer_function(result.dataset, window=(100.0, 900.0), segment=200.0)
    np.testing.assert_array_equal(computed.transfer_function.values, alone.values)
    assert computed.rao.attrs["drag"] == "none"
