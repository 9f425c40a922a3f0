"""Free decay in still water: the period and damping ratio of one degree of freedom, cycle by
cycle (OC3 Phase IV load case 1.4).

The case is run with no waves (a regular wave of zero height), no current and its own damping
(the structural damping, ``spar.additional_damping`` and the Morison drag of the hull moving in
still water), from its still-water equilibrium displaced by ``amplitude`` in one DOF
(``simulation.initial_displacement``) and at rest. The record of that DOF is read by the
logarithmic decrement: its successive positive peaks ``x_k`` at ``t_k`` give, for each cycle k,

    T_k = t_{k+1} - t_k,    delta_k = ln(x_k / x_{k+1}),    zeta_k = delta_k / sqrt(4 pi^2 + delta_k^2),

exact for a linear single-DOF oscillator, ``x = A exp(-zeta omega t) cos(omega_d t)``, whose
successive maxima are ``T_d = 2 pi / omega_d`` apart with the ratio ``exp(zeta omega T_d)``.

**Record.** With ``T`` the DOF's natural period (the generalized eigenproblem with added mass
about the equilibrium, as ``spardyn periods`` gives it): ``CYCLES`` periods long, at the case's
time step or ``T / STEPS_PER_PERIOD`` if shorter, but never more than ``MAXIMUM_STEPS`` steps.

**Peaks.** Local maxima (:func:`scipy.signal.find_peaks`) at least ``T / 2`` apart, so that the
wiggle of a faster coupled mode (pitch in a surge decay) is not taken for a cycle, each refined
to the vertex of the parabola through it and its two neighbours; the first peak not above
``NOISE_FLOOR`` of the amplitude ends the sequence (what follows is the integrator's rounding).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from spardyn.cases import Case, load_case
from spardyn.dofs import DOFS, TRANSLATIONS
from spardyn.errors import InputError

__all__ = [
    "CYCLES",
    "DEFAULT_AMPLITUDES",
    "Decay",
    "decay",
    "decay_figure",
    "log_decrement",
]

DEFAULT_AMPLITUDES = {"surge": 5.0, "sway": 5.0, "heave": 1.0, "roll": 2.0, "pitch": 2.0, "yaw": 5.0}
"""The initial displacement of each DOF's decay when none is given: m for surge, sway, heave,
deg for roll, pitch, yaw (small enough to stay near the linear range of a spar's mooring and
hydrostatics, large enough to stand well above the integrator's tolerance)."""

UNITS = {dof: "m" if dof in TRANSLATIONS else "deg" for dof in DOFS}
"""The units of a decay's amplitude and peaks (angles in degrees, as a case gives them)."""

CYCLES = 12
"""Natural periods a decay record lasts."""

STEPS_PER_PERIOD = 100
"""The fewest time steps per natural period of a decay record."""

MAXIMUM_STEPS = 200_000
"""The most time steps of a decay record (a longer time step beyond it)."""

NOISE_FLOOR = 1e-3
"""Peaks at or below this fraction of the amplitude end the sequence."""


@dataclass(frozen=True)
class Decay:
    """A free decay of one DOF.

    Attributes
    ----------
    case : the case as run (still water, displaced).
    dof : the DOF displaced and read.
    amplitude : its initial displacement (m or deg, :data:`UNITS`).
    natural_period : the DOF's natural period the record was sized by (s).
    periods : the period of each cycle, ``t_{k+1} - t_k`` (s).
    damping_ratios : the damping ratio of each cycle by the logarithmic decrement.
    peak_times : the positive peaks' times ``t_k`` (s).
    peaks : their values ``x_k`` (m or deg).
    time : the record's times (s).
    record : the DOF's displacement from the equilibrium at each time (m or deg).
    """

    case: Case
    dof: str
    amplitude: float
    natural_period: float
    periods: np.ndarray
    damping_ratios: np.ndarray
    peak_times: np.ndarray
    peaks: np.ndarray
    time: np.ndarray
    record: np.ndarray

    @property
    def period(self) -> float:
        """The mean period over the cycles (s)."""
        return float(np.mean(self.periods))

    @property
    def damping_ratio(self) -> float:
        """The mean damping ratio over the cycles."""
        return float(np.mean(self.damping_ratios))

    def summary(self) -> dict[str, Any]:
        """What ``spardyn decay --json`` prints: ``dof``, ``periods`` and ``damping_ratios``
        (one a cycle), ``period`` and ``damping_ratio`` (their means over the cycles)."""
        return {
            "dof": self.dof,
            "periods": self.periods.tolist(),
            "damping_ratios": self.damping_ratios.tolist(),
            "period": self.period,
            "damping_ratio": self.damping_ratio,
        }


def log_decrement(
    time: Sequence[float] | np.ndarray,
    record: Sequence[float] | np.ndarray,
    period: float,
    amplitude: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The cycles of a decaying oscillation about zero: ``(periods, damping_ratios,
    peak_times, peaks)``, from the positive peaks of ``record`` at ``time`` (evenly spaced) at
    least ``period / 2`` apart and above ``NOISE_FLOOR * amplitude`` (module docstring).

    Raises :class:`~spardyn.errors.InputError` when fewer than two such peaks (one cycle) are
    in the record.
    """
    from scipy.signal import find_peaks  # here: a second's import that the CLI's start need not pay

    time = np.asarray(time, dtype=float)
    record = np.asarray(record, dtype=float)
    step = float(time[1] - time[0])
    indices, _ = find_peaks(record, distance=max(1, int(0.5 * period / step)))
    peak_times, peaks = [], []
    for index in indices:
        before, at, after = record[index - 1 : index + 2]
        curvature = before - 2.0 * at + after
        shift = 0.5 * (before - after) / curvature if curvature < 0.0 else 0.0
        value = at - 0.25 * (before - after) * shift
        if not value > NOISE_FLOOR * abs(amplitude):
            break
        peak_times.append(time[index] + shift * step)
        peaks.append(value)
    if len(peaks) < 2:
        raise InputError(
            f"decay: {len(peaks)} peak(s) above {NOISE_FLOOR:g} of the amplitude in {time[-1] - time[0]:g} s "
            f"(natural period {period:.6g} s): no cycle to measure (an overdamped or unrestored mode)"
        )
    peak_times_array, peaks_array = np.array(peak_times), np.array(peaks)
    delta = np.log(peaks_array[:-1] / peaks_array[1:])
    ratios = delta / np.sqrt(4.0 * math.pi**2 + delta**2)
    return np.diff(peak_times_array), ratios, peak_times_array, peaks_array


def _still_water(case: Case, dof: str, amplitude: float, period: float) -> Case:
    """``case`` in still water, displaced by ``amplitude`` in ``dof``, with a record of
    :data:`CYCLES` natural periods (module docstring)."""
    duration = CYCLES * period
    time_step = min(case.data["simulation"]["time_step"], period / STEPS_PER_PERIOD)
    time_step = max(time_step, duration / MAXIMUM_STEPS)
    displacement = [0.0] * 6
    displacement[DOFS.index(dof)] = amplitude
    return case.with_overrides(
        {
            "waves": {"kind": "regular", "height": 0.0, "period": period},
            "current": {"speed": 0.0},
            "simulation.time_step": time_step,
            "simulation.duration": duration,
            "simulation.ramp_duration": 0.0,
            "simulation.output_window": [0.0, duration],
            "simulation.initial_position": "equilibrium",
            "simulation.initial_displacement": displacement,
            "simulation.initial_velocity": [0.0] * 6,
        }
    )


def decay(
    case: Case | str = "paper-A",
    dof: str = "surge",
    amplitude: float | None = None,
    *,
    instruction_set: str | None = None,
) -> Decay:
    """A free decay of ``case`` in ``dof`` from ``amplitude`` (m or deg; default
    :data:`DEFAULT_AMPLITUDES`), read cycle by cycle (module docstring), run on the hot loops'
    build ``instruction_set`` (``None``: the default), as :func:`spardyn.simulate`'s.

    Raises :class:`~spardyn.errors.InputError` for an unknown DOF, an amplitude that is not a
    positive finite number, a DOF without restoring (an infinite natural period) or a record
    without a whole cycle.
    """
    from spardyn.simulation import periods, simulate

    case = case if isinstance(case, Case) else load_case(case)
    if dof not in DOFS:
        raise InputError(f"dof: must be one of {', '.join(DOFS)}, got {dof!r}")
    amplitude = DEFAULT_AMPLITUDES[dof] if amplitude is None else amplitude
    if not (isinstance(amplitude, (int, float)) and math.isfinite(amplitude) and amplitude > 0.0):
        raise InputError(f"amplitude: must be a positive finite number ({UNITS[dof]}), got {amplitude!r}")
    period = periods(case)["eigen"][dof]
    if not math.isfinite(period):
        raise InputError(f"decay: the {dof} of case {case.name} has no restoring (an infinite natural period)")
    displaced = _still_water(case, dof, float(amplitude), period)
    result = simulate(displaced, instruction_set=instruction_set)
    time = result.dataset["time"].to_numpy()
    record = result.dataset["displacement"].sel(dof=dof).to_numpy()
    if UNITS[dof] == "deg":
        record = np.degrees(record)
    cycles, ratios, peak_times, peaks = log_decrement(time, record, period, amplitude)
    return Decay(displaced, dof, float(amplitude), period, cycles, ratios, peak_times, peaks, time, record)


def decay_figure(result: Decay, path: str | Path | None = None) -> Any:
    """The decay record with its peaks marked (top) and each cycle's damping ratio (bottom); a
    matplotlib ``Figure``, saved to ``path`` when given."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(8.0, 6.0), layout="constrained")
    FigureCanvasAgg(figure)
    record_axes, ratio_axes = figure.subplots(2, 1)
    unit = UNITS[result.dof]
    record_axes.plot(result.time, result.record, color="C0", linewidth=1.0)
    record_axes.plot(result.peak_times, result.peaks, "o", color="C3", markersize=4, label="peaks")
    record_axes.set_xlabel("time (s)")
    record_axes.set_ylabel(f"{result.dof} ({unit})")
    record_axes.set_title(
        f"{result.case.name}: {result.dof} decay from {result.amplitude:g} {unit}, "
        f"T = {result.period:.4g} s, zeta = {result.damping_ratio:.4g}"
    )
    record_axes.legend()
    cycles = np.arange(1, len(result.damping_ratios) + 1)
    ratio_axes.plot(cycles, result.damping_ratios, "o-", color="C1")
    ratio_axes.set_xlabel("cycle")
    ratio_axes.set_ylabel("damping ratio (log decrement)")
    ratio_axes.grid(True, alpha=0.3)
    if path is not None:
        figure.savefig(path, dpi=150)
    return figure
