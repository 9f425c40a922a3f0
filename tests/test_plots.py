"""Every plot function draws every shipped case (short runs), with the look the figures share:
titles ``CASE: what``, axes with units, a colour and line style of its own for each series."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import spardyn
from spardyn import mooring, plots, spectra
from spardyn.results import wave_period

# 300 s at dt = 0.1 s, statistics over the last 200 s: enough samples for Welch segments of 50 s.
SHORT = {
    "simulation.duration": 300.0,
    "simulation.ramp_duration": 50.0,
    "simulation.output_window": [100.0, 300.0],
    "simulation.time_step": 0.1,
}
WINDOW = (100.0, 300.0)
SEGMENT = 50.0


@pytest.fixture(scope="module", params=spardyn.shipped_cases())
def run(request: pytest.FixtureRequest) -> spardyn.Result:
    overrides = dict(SHORT)
    case = spardyn.load_case(request.param)
    if case.get("waves.kind") != "regular":
        overrides["waves.component_count"] = 50
    return spardyn.simulate(spardyn.load_case(request.param, overrides))


def _titled(figure: object, case: str) -> None:
    titles = [axes.get_title() for axes in figure.axes if axes.get_title()]  # type: ignore[attr-defined]
    assert titles and titles[0].startswith(f"{case}: "), titles


def test_time_histories_and_steady_state(run: spardyn.Result, tmp_path: Path) -> None:
    name = run.case.name
    figure = plots.time_histories(run.dataset, tmp_path / "th.png")
    _titled(figure, name)
    assert [axes.get_ylabel() for axes in figure.axes] == ["surge (m)", "heave (m)", "pitch (rad)"]
    figure = plots.steady_state(run.dataset, WINDOW, wave_period(run.case), tmp_path / "ss.png")
    _titled(figure, name)
    assert len(figure.axes) == 6  # three DOFs, the window beside its last periods
    zoom = figure.axes[1].get_lines()[0].get_xdata()
    # The last four periods of the window: 4 T long, ending at the window's end (one sample).
    assert zoom[-1] == pytest.approx(WINDOW[1]) and zoom[-1] - zoom[0] == pytest.approx(
        min(4 * wave_period(run.case), WINDOW[1] - WINDOW[0]), abs=0.11
    )
    assert (tmp_path / "ss.png").read_bytes()[:4] == b"\x89PNG"


def test_tension_histories(run: spardyn.Result, tmp_path: Path) -> None:
    figure = plots.tension_histories(run.dataset, tmp_path / "t.png", window=WINDOW)
    _titled(figure, run.case.name)
    (axes,) = figure.axes
    lines = axes.get_lines()
    assert len(lines) == run.dataset.sizes["line"] and axes.get_ylabel() == "fairlead tension (kN)"
    assert len({(line.get_color(), str(line.get_linestyle())) for line in lines}) == len(lines)
    np.testing.assert_allclose(lines[0].get_ydata(), run.dataset["fairlead_tension"].sel(line=0, time=slice(*WINDOW)) / 1e3)


def test_wave_elevation_spectra_and_transfer_functions(run: spardyn.Result, tmp_path: Path) -> None:
    name = run.case.name
    _titled(plots.wave_elevation(run.dataset, tmp_path / "e.png", window=WINDOW), name)
    welch = spectra.response_spectra(run.dataset, WINDOW, SEGMENT)
    frequency = welch["frequency"].values
    band = frequency[(frequency > 0.0) & (frequency <= 0.3)]
    if run.case.get("waves.kind") == "regular":
        target = welch["wave_elevation"].sel(frequency=band)  # one line: the wave itself
    else:
        target = xr.DataArray(spectra.target_spectrum(run.case, band), coords={"frequency": band}, dims="frequency")
    rao = spardyn.rao(run.case, band)
    figure = plots.response_spectra(welch, target, tmp_path / "s.png", predicted=np.abs(rao) ** 2 * target, title=name)
    _titled(figure, name)
    assert all(axes.get_yscale() == "log" and axes.get_xscale() == "log" for axes in figure.axes[:4])
    measured = spectra.transfer_function(run.dataset, WINDOW, SEGMENT, spectra=welch)
    _titled(plots.transfer_functions(measured, rao, tmp_path / "r.png", title=name), name)


def test_force_excursion_of_every_case(run: spardyn.Result, tmp_path: Path) -> None:
    curve = mooring.curve(run.case, np.linspace(-20.0, 20.0, 9))
    figure = plots.force_excursion({run.case.name: curve}, tmp_path / "f.png")
    assert figure.axes[0].get_ylabel() == "force (kN)"


def test_compared_series_have_their_own_line_styles() -> None:
    # Table 4's first-period figure drew cases A and B in one style: A was hidden under B.
    short = {**SHORT, "simulation.duration": 60.0, "simulation.ramp_duration": 10.0, "simulation.output_window": [20.0, 60.0]}
    a = spardyn.simulate("paper-A", short).dataset
    b = spardyn.simulate("paper-B", short).dataset
    figure = plots.time_histories(a, compare=(b, "B"), label="A")
    styles = [(line.get_color(), line.get_linestyle()) for line in figure.axes[0].get_lines()]
    assert len(set(styles)) == 2 and styles[1][1] == "--"


def test_the_period_axis_is_the_reciprocal_of_the_frequency() -> None:
    figure, (axes,) = plots._figure()
    axes.set_xscale("log")
    axes.set_xlim(0.002, 0.3)
    plots._period_axis(axes)
    figure.canvas.draw()  # the secondary axis takes its limits when drawn
    (top,) = axes.child_axes
    low, high = sorted(top.get_xlim())
    assert low == pytest.approx(1 / 0.3) and high == pytest.approx(500.0)
