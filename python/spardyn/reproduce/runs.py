"""The runs of one reproduction: every simulation the studies need, declared first and run in
parallel (the core releases the GIL), then looked up by (case, overrides); and the small
measurements the studies take on them.

A run's case is built the same way for every study: the user's ``--set`` overrides first, then
the quick settings (``--quick``) of the keys ``--set`` leaves alone (the user's value wins), then
the study's own overrides.
"""

from __future__ import annotations

import concurrent.futures
import json
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from spardyn.cases import Case, load_case, parse_override
from spardyn.errors import SpardynError
from spardyn.simulation import Result, simulate

__all__ = ["ABRUPT", "DESIGN_START", "QUICK", "Runs"]

NO_OVERRIDES: Mapping[str, Any] = MappingProxyType({})
ABRUPT = {"simulation.start": "abrupt"}
DESIGN_START = {"simulation.start": "abrupt", "simulation.initial_position": "design"}
QUICK = {
    "simulation.time_step": 0.1,
    "simulation.duration": 600.0,
    "simulation.ramp_duration": 200.0,
    "simulation.output_window": [400.0, 600.0],
}


def run_key(name: str, overrides: Mapping[str, Any]) -> str:
    """The key of a run in :attr:`Runs.results`: its case name and sorted overrides as JSON."""
    return json.dumps([name, sorted(overrides.items())], default=str)


@dataclass
class Runs:
    """The runs of one reproduction. ``case(name, overrides)`` builds a case the way every study
    does (``--set`` first, then the quick settings it leaves, then the study's overrides);
    every run on the hot loops' build ``instruction_set`` (``None``: the default)."""

    quick: bool = False
    user_overrides: tuple[str, ...] = ()
    instruction_set: str | None = None
    results: dict[str, Result | SpardynError] = field(default_factory=dict)
    planned: list[tuple[str, dict[str, Any]]] = field(default_factory=list)
    unplanned: int = 0

    def case(self, name: str, overrides: Mapping[str, Any] = NO_OVERRIDES) -> Case:
        base = load_case(name, list(self.user_overrides))
        return base.with_overrides({**self.quick_settings(), **dict(overrides)})

    def quick_settings(self) -> dict[str, Any]:
        """The settings of ``--quick`` (none without it), less the keys the user's ``--set`` gives."""
        if not self.quick:
            return {}
        given = {parse_override(text)[0] for text in self.user_overrides}
        return {key: value for key, value in QUICK.items() if key not in given}

    def want(self, name: str, overrides: Mapping[str, Any] = NO_OVERRIDES) -> None:
        overrides = dict(overrides)
        if all(run_key(name, overrides) != run_key(*known) for known in self.planned):
            self.planned.append((name, overrides))

    def execute(self, progress: Callable[[int], None] | None = None) -> None:
        """Run every planned case not run yet, on all cores; ``progress(done)`` after each."""
        todo = [(name, overrides) for name, overrides in self.planned if run_key(name, overrides) not in self.results]
        cases = {run_key(name, overrides): self.case(name, overrides) for name, overrides in todo}
        workers = max(1, min(len(cases), os.cpu_count() or 1))
        with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {
                pool.submit(simulate, case, instruction_set=self.instruction_set): key for key, case in cases.items()
            }
            try:
                for done, future in enumerate(concurrent.futures.as_completed(futures), start=1):
                    try:
                        self.results[futures[future]] = future.result()
                    except SpardynError as error:
                        self.results[futures[future]] = error
                    if progress is not None:
                        progress(done)
            except BaseException:
                # Ctrl-C or a bug: do not start the queued runs on the way out.
                for future in futures:
                    future.cancel()
                raise

    def attempt(self, name: str, overrides: Mapping[str, Any] = NO_OVERRIDES) -> Result | SpardynError:
        """The run's result, or the error it failed with (run now if it was not planned)."""
        key = run_key(name, dict(overrides))
        if key not in self.results:
            self.unplanned += 1
            try:
                self.results[key] = simulate(self.case(name, overrides), instruction_set=self.instruction_set)
            except SpardynError as error:
                self.results[key] = error
        return self.results[key]

    def get(self, name: str, overrides: Mapping[str, Any] = NO_OVERRIDES) -> Result:
        """The run's result; re-raises the error it failed with."""
        result = self.attempt(name, overrides)
        if isinstance(result, SpardynError):
            raise result
        return result


# ---------------------------------------------------------------------------------------------
# Small measurements on runs (m or rad, from the still-water equilibrium; times in s).


def response_series(result: Result, dof: str) -> tuple[np.ndarray, np.ndarray]:
    """(time, displacement) of one DOF over the whole record."""
    response = result.dataset["displacement"].sel(dof=dof)
    return response["time"].values, response.values


def largest_excursion(result: Result, dof: str, window: Sequence[float] | None = None) -> tuple[float, float]:
    """(value, time) of the largest excursion from the equilibrium, signed, within ``window``."""
    t, x = response_series(result, dof)
    if window is not None:
        inside = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
        t, x = t[inside], x[inside]
    index = int(np.argmax(np.abs(x)))
    return float(x[index]), float(t[index])


def window_stats(result: Result, dof: str, window: Sequence[float]) -> dict[str, float]:
    """``mean`` and ``amplitude`` (half the peak-to-peak) of one DOF within ``window``."""
    t, x = response_series(result, dof)
    x = x[(t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)]
    return {"mean": float(x.mean()), "amplitude": float(0.5 * (x.max() - x.min()))}


def pose_at_peak(result: Result, dof: str = "surge") -> tuple[np.ndarray, float]:
    """The pose (from the design position) at the record's largest ``dof`` excursion, and when."""
    t, x = response_series(result, dof)
    index = int(np.argmax(np.abs(x)))
    pose = result.equilibrium + result.dataset["displacement"].values[index]
    return pose, float(t[index])


def wave_period(case: Case) -> float:
    """The regular wave's period (s)."""
    return float(case.get("waves.period"))
