"""The window statistics of every response (``Result.summary``, ``Result.statistics``, ``run
--json``), checked against numpy and scipy on the run's own time histories: the core
accumulates them sample by sample without keeping the record, these recompute them from it."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.signal import welch

import spardyn
from spardyn.dofs import DOFS
from spardyn.simulation import WINDOW_STATISTICS

# paper-jonswap's sea (Hs 7 m, Tp 12.5 s) for 1,600 s at dt = 0.2 s; statistics over 1,200 s.
IRREGULAR = {
    "waves.seed": 7,
    "simulation.time_step": 0.2,
    "simulation.duration": 1600.0,
    "simulation.ramp_duration": 200.0,
    "simulation.output_window": [400.0, 1600.0],
}


@pytest.fixture(scope="module")
def irregular() -> spardyn.Result:
    return spardyn.simulate("paper-jonswap", IRREGULAR)


def _window(result: spardyn.Result) -> Any:
    start, end = IRREGULAR["simulation.output_window"]
    return result.dataset.sel(time=slice(start - 1e-6, end + 1e-6))


def _expected(x: np.ndarray, duration: float) -> dict[str, float]:
    """The statistics by their definitions (docs/model.md), written with numpy."""
    mean = float(np.mean(x))
    std = float(np.std(x))
    crossings = int(np.count_nonzero((x[:-1] < mean) & (x[1:] >= mean)))
    return {
        "mean": mean,
        "std": std,
        "max": float(np.max(x)),
        "min": float(np.min(x)),
        "significant": 4.0 * std,
        "upcrossings": crossings,
        "tz": duration / crossings,
        "mpm": mean + std * math.sqrt(2.0 * math.log(crossings)),
    }


def _assert_statistics(got: dict[str, Any], x: np.ndarray, duration: float, what: str) -> None:
    expected = _expected(x, duration)
    assert got["upcrossings"] == expected["upcrossings"], what
    for key in WINDOW_STATISTICS:
        # Accumulated sums against numpy's pairwise ones: round-off only.
        scale = max(abs(expected[key]), float(np.std(x)), 1e-300)
        assert abs(got[key] - expected[key]) <= 1e-9 * scale, (what, key, got[key], expected[key])


def test_dof_statistics_are_those_of_the_recorded_history(irregular: spardyn.Result) -> None:
    window = _window(irregular)
    duration = float(window["time"][-1] - window["time"][0])
    for dof in DOFS:
        x = window["displacement"].sel(dof=dof).values
        if np.ptp(x) == 0.0:  # sway, roll and yaw of a head sea stay at rest
            continue
        _assert_statistics(irregular.summary[dof], x, duration, dof)
    assert irregular.summary["surge"]["upcrossings"] >= 1


def test_tension_statistics_at_both_ends_are_those_of_the_lines(irregular: spardyn.Result) -> None:
    window = _window(irregular)
    duration = float(window["time"][-1] - window["time"][0])
    tensions = irregular.statistics["tensions"]
    assert list(tensions) == [str(line) for line in window["line"].values]
    for line, statistics in tensions.items():
        history = irregular.dataset["fairlead_tension"].sel(line=int(line)).values
        _assert_statistics(statistics, window["fairlead_tension"].sel(line=int(line)).values, duration, line)
        assert statistics["record_max"] == history.max() and statistics["record_min"] == history.min()
        anchor = statistics["anchor"]
        # The anchor carries the fairlead's tension less the suspended part's weight, instant by
        # instant: lower in every statistic of level.
        for key in ("mean", "max", "min"):
            assert 0.0 < anchor[key] < statistics[key], (line, key)
        assert set(anchor) == set(WINDOW_STATISTICS)


def test_the_elevation_gives_the_sea_state(irregular: spardyn.Result) -> None:
    window = _window(irregular)
    elevation = window["wave_elevation"].values
    duration = float(window["time"][-1] - window["time"][0])
    statistics = irregular.statistics["wave_elevation"]
    _assert_statistics({k: statistics[k] for k in WINDOW_STATISTICS}, elevation, duration, "elevation")
    assert statistics["hs"] == statistics["significant"]
    # Tp where scipy's Welch estimate (Hann, half overlap, 1200 s segments or the window) peaks.
    dt = IRREGULAR["simulation.time_step"]
    frequency, density = welch(elevation, fs=1.0 / dt, nperseg=min(round(1200.0 / dt), elevation.size))
    assert statistics["tp"] == pytest.approx(1.0 / frequency[1:][np.argmax(density[1:])], rel=1e-12)
    # The sea the case asked for, within a short record's sampling variability.
    assert statistics["hs"] == pytest.approx(7.0, rel=0.15)
    assert statistics["tp"] == pytest.approx(12.5, rel=0.2)


def test_a_regular_wave_has_its_closed_form_statistics() -> None:
    # Elevation a cos(wt) at the spar over 40 whole periods: sigma = a / sqrt 2, one up-crossing
    # a period, Tz = T.
    amplitude, period = 3.5, 12.5
    result = spardyn.simulate(
        "paper-A",
        {
            "waves.height": 2.0 * amplitude,
            "waves.period": period,
            "simulation.time_step": 0.05,
            "simulation.duration": 1000.0,
            "simulation.output_window": [500.0, 1000.0],
        },
    )
    elevation = result.statistics["wave_elevation"]
    # The displaced axis meets a slowly drifting point of the wave: 1 % of the amplitude.
    assert elevation["std"] == pytest.approx(amplitude / math.sqrt(2.0), rel=0.01)
    assert elevation["upcrossings"] == 40
    assert elevation["tz"] == pytest.approx(period, rel=0.03)
    # Tp: the Welch bin nearest the period, the window (10,001 samples) one segment.
    assert elevation["tp"] == pytest.approx(10_001 * 0.05 / 40, rel=1e-12)


def test_run_json_and_summary_json_carry_every_statistic(tmp_path: Path) -> None:
    overrides = ["simulation.duration=200", "simulation.time_step=0.2"]
    command = [sys.executable, "-m", "spardyn.cli", "run", "--json", "--out", str(tmp_path)]
    for override in overrides:
        command += ["--set", override]
    completed = subprocess.run(command, capture_output=True, text=True, check=True, timeout=300)
    printed = json.loads(completed.stdout)
    for dof in DOFS:
        assert {"std", "significant", "tz", "upcrossings", "mpm", "max", "min", "mean"} <= set(printed[dof])
    assert list(printed["tensions"]) == ["0", "1", "2", "3"]
    for line in printed["tensions"].values():
        assert {"std", "significant", "tz", "upcrossings", "mpm", "max", "min", "anchor"} <= set(line)
    assert {"hs", "tp"} <= set(printed["wave_elevation"])
    written = json.loads((tmp_path / "summary.json").read_text(encoding="utf-8"))
    assert written == printed


def test_a_sweep_dataset_holds_the_statistics() -> None:
    base = spardyn.load_case("paper-A", {"simulation.duration": 300.0, "simulation.time_step": 0.2})
    dataset = spardyn.sweep(base, grid={"waves.height": [5.0, 7.0]})
    member = dataset.sel({"waves.height": 7.0})
    single = spardyn.simulate(base, {"waves.height": 7.0})
    for key in ("std", "significant", "tz", "upcrossings", "mpm"):
        assert float(member[f"surge_{key}"]) == single.summary["surge"][key]
        assert float(member[f"fairlead_tension_{key}"].sel(line=0)) == single.statistics["tensions"]["0"][key]
        assert float(member[f"anchor_tension_{key}"].sel(line=0)) == single.statistics["tensions"]["0"]["anchor"][key]
    for key in ("hs", "tp", "std", "tz"):
        assert float(member[f"wave_elevation_{key}"]) == single.statistics["wave_elevation"][key]
