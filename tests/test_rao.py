"""The frequency-domain RAO with the drag linearized (issue 6): against the drag-free RAO, the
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


def test_an_unknown_drag_model_is_an_input_error() -> None:
    with pytest.raises(InputError, match="drag"):
        spardyn.rao("paper-A", [0.08], drag="quadratic")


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


def _errors(case: spardyn.Case, period: float, measured: dict, dof: str) -> tuple[float, float]:
    """Relative complex errors of the linearized and the drag-free RAO against ``measured``."""
    return tuple(
        abs(measured[dof] - complex(spardyn.rao(case, [1.0 / period], drag=drag).sel(dof=dof)[0]))
        / abs(measured[dof])
        for drag in ("linearized", "none")
    )


def test_linearized_rao_matches_the_time_domain_surge_at_the_wave_period() -> None:
    # The paper's 12.5 s period, a 2 m wave, Cd = 1. At the wave frequency the surge is
    # inertia-controlled: the linearized drag damping is 0.3 % of omega^2 M and its excitation
    # is in quadrature with the inertia load, so it moves |RAO| by 1e-4 only.
    period = 12.5
    case, measured = _regular(2.0, period, {}, duration=2000.0)
    error, free_error = _errors(case, period, measured, "surge")
    # Measured: 0.04 % (drag-free 0.05 %): Newmark's phase error, the wetted length's change at
    # the waterline and the drag's third harmonic. 0.5 % leaves room for the integrator.
    print(f"surge at 12.5 s: complex error linearized {error:.2e}, drag-free {free_error:.2e}")
    assert error < 5e-3


@pytest.mark.parametrize(("height", "tolerance"), [(1.0, 0.005), (3.0, 0.02)])
def test_linearized_rao_matches_the_time_domain_at_the_pitch_resonance(height: float, tolerance: float) -> None:
    # Where the drag matters: a wave at the pitch period (65 s) with 1 % structural damping, so
    # that the drag is most of the damping. Measured complex errors (linearized / drag-free):
    # H = 1 m, pitch 0.08 % / 79 %, surge 0.01 % / 14 %; H = 3 m, pitch 0.6 % / 162 %,
    # surge 1.2 % / 19 %. The Lorentz equivalent is exact for a harmonic relative velocity; what
    # is left grows with the wave as the drag's third harmonic and the waterline's motion do.
    period = spardyn.periods("paper-A")["eigen"]["pitch"]
    case, measured = _regular(height, period, {"damping.ratio": 0.01})
    for dof in ("surge", "pitch"):
        error, free_error = _errors(case, period, measured, dof)
        print(f"H = {height} m, {dof}: complex error linearized {error:.2e}, drag-free {free_error:.2e}")
        assert error < tolerance, (dof, error)
        assert free_error > 0.1, (dof, free_error)  # the drag-free RAO misses by more than 10 %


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
    for name in ("time_histories", "time_histories_window", "wave_elevation", "response_spectra", "rao"):
        path = out / f"{name}.png"
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
        height, width, _ = image.imread(path).shape  # decodes: a valid PNG
        assert height > 300 and width > 600, (name, height, width)


def test_run_of_a_regular_case_writes_no_sea_state_figures(tmp_path) -> None:
    from spardyn import cli

    out = tmp_path / "run"
    argv = ["run", "--out", str(out), "--json", "--rao-drag", "none"]
    assert cli.main(argv) == 0
    assert (out / "time_histories.png").exists()
    assert not (out / "rao.png").exists()
