"""Shared fixtures: stand-ins for the native core and the simulation layer, so the command line
and the case layer can be tested on their own."""

from __future__ import annotations

import contextlib
import math
import sys
import types
import warnings
from typing import Any

import numpy as np
import pytest
from hypothesis import settings

# Case loading takes milliseconds, but CI machines are small and shared: no per-example deadline.
settings.register_profile("spardyn", deadline=None)
settings.load_profile("spardyn")

# Hypothesis imports libcst to suggest a patch when a property test fails; an old libcst warns on
# import, which ``filterwarnings = error`` turns into an INTERNALERROR hiding the failure. Import
# it once here, quietly.
with warnings.catch_warnings(), contextlib.suppress(ImportError):
    warnings.simplefilter("ignore", DeprecationWarning)
    import libcst  # noqa: F401

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


def fake_curve(case: dict[str, Any], excursions: np.ndarray) -> dict[str, Any]:
    """A force-excursion curve shaped like ``spardyn._native.mooring_curve``'s (not physics)."""
    force = case["mooring"]["initial_horizontal_force"]
    horizontal = force * np.exp(excursions / 40.0)
    return {
        "excursion_m": excursions.copy(),
        "horizontal_force_N": horizontal,
        "vertical_force_N": horizontal * 0.577,
        "horizontal_stiffness_N_per_m": horizontal / 40.0,
        "vertical_stiffness_N_per_m": horizontal * 0.577 / 40.0,
        "regime": ["clump_grounded" if x < 20 else "clump_lifted" for x in excursions],
        "touchdown_segment": ["clump" if x < 20 else None for x in excursions],
        "initial": {
            "horizontal_force_N": force,
            "vertical_force_N": force * 0.577,
            "hanging_length_m": {"mooring_line": 1200.0, "clump": 12.5, "anchor_line": 0.0},
            "grounded_length_m": 827.5,
            "anchor_radius_m": 2900.0,
            "span_m": 1100.0,
            "fairlead_height_m": 808.86,
            "mooring_line_length_m": 1200.0,
        },
    }


def fake_periods(case: dict[str, Any], about: Any = None) -> dict[str, Any]:
    """Periods shaped like ``spardyn._native.periods``'s, made-up numbers (the command's layout is
    tested with them; tests/test_simulation.py runs the real ``spardyn periods``)."""
    return {
        "diagonal": [111.11, 111.12, 22.22, 33.33, 33.34, 44.44],
        "eigen": [1.5, 2.5, 3.5, 4.5, 5.5, 6.5],
        "modes": np.eye(6).tolist(),
    }


class FakeResult:
    """What ``spardyn.simulation.simulate`` returns: ``summary``, ``dataset``, ``case``."""

    def __init__(self, case: Any) -> None:
        from spardyn.results import dataset_from_arrays

        time = np.arange(0.0, 60.0, 0.5)
        displacement = np.zeros((time.size, 6))
        displacement[:, 0] = -12.0 + np.sin(2 * np.pi * time / 12.5)
        displacement[:, 2] = -1.5 + 0.2 * np.cos(2 * np.pi * time / 12.5)
        displacement[:, 4] = -0.03 + 0.005 * np.sin(2 * np.pi * time / 12.5)
        self.case = case
        self.dataset = dataset_from_arrays(
            time,
            displacement,
            np.gradient(displacement, time, axis=0),
            np.cos(2 * np.pi * time / 12.5),
            np.full((time.size, 4), 2.9e6),
            np.full(time.size, 3),
            {"case": case},
        )
        self.summary = {
            dof: {"max": -1.0, "min": -2.0, "mean": -1.5, "amplitude": 0.5, "record_max": 0.0, "record_min": -2.5}
            for dof in DOFS
        }
        line = {"mean": 2.9e6, "std": 0.0, "max": 2.9e6, "min": 2.9e6, "mpm": math.nan, "tz": math.nan}
        self.statistics = {
            "tensions": {str(k): {**line, "upcrossings": 0, "anchor": dict(line)} for k in range(4)},
            "wave_elevation": {"mean": 0.0, "std": 0.7, "max": 1.0, "min": -1.0, "hs": 2.83, "tp": 12.5, "tz": 12.5},
        }


@pytest.fixture
def fake_core(monkeypatch: pytest.MonkeyPatch) -> types.SimpleNamespace:
    """Install stand-ins for ``_native.mooring_curve``/``periods`` and the ``spardyn.simulation``
    module; returns a namespace recording the calls."""
    import spardyn._native

    calls = types.SimpleNamespace(mooring=[], simulate=[], progress=[], steady=[], instruction_set=[])

    def mooring_curve(case: dict[str, Any], excursions: np.ndarray, line: int = 0) -> dict[str, Any]:
        assert isinstance(excursions, np.ndarray) and excursions.dtype == np.float64 and isinstance(line, int)
        calls.mooring.append((case, excursions, line))
        return fake_curve(case, excursions)

    def simulate(case: Any, progress: Any = None, instruction_set: str | None = None) -> FakeResult:
        calls.simulate.append(case)
        calls.progress.append(progress)
        calls.instruction_set.append(instruction_set)
        return FakeResult(case)

    simulation = types.ModuleType("spardyn.simulation")
    simulation.simulate = simulate  # type: ignore[attr-defined]

    def steady_periods(case: Any, result: Any = None) -> dict[str, dict[str, float]]:
        # The simulation layer labels the periods by degree of freedom.
        calls.steady.append(result)
        periods = fake_periods(case.native())
        return {kind: dict(zip(DOFS, periods[kind], strict=True)) for kind in ("diagonal", "eigen")}

    simulation.steady_periods = steady_periods  # type: ignore[attr-defined]
    monkeypatch.setattr(spardyn._native, "mooring_curve", mooring_curve, raising=False)
    monkeypatch.setattr(spardyn._native, "periods", fake_periods, raising=False)
    monkeypatch.setitem(sys.modules, "spardyn.simulation", simulation)
    return calls
