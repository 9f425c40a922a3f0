"""Irregular seas: the target spectrum, the discretized components, and response statistics.

- :func:`target_spectrum` and :func:`wave_components` ask the core for the case's spectrum
  density S(f) (m2/Hz, f in Hz) and the components it discretizes (``spardyn_hydro::spectrum``).
- :func:`response_statistics`: per DOF over a time window, the standard deviation sigma, the
  significant response ``4 sigma`` (the spectral Hs definition applied to the response) and the
  maximum ``max |x - mean|``.
- :func:`response_spectra`: one-sided Welch estimates (scipy, Hann window, 50 % overlap) of the
  elevation and of each DOF.
- :func:`transfer_function`: the H1 estimate ``H(f) = S_eta,x(f) / S_eta,eta(f)`` (cross
  spectrum over the elevation's spectrum) from a simulated run; with the elevation at the spar's
  axis it estimates the RAO per metre of wave amplitude (m/m, rad/m).
- :func:`rao`: the core's linearized frequency-domain solution of the same 6x6 system about
  the still-water equilibrium, ``(-w^2 M + i w (C + B) + K) X = F(w) + F_d(w)`` (``F`` the
  inertia, dynamic-pressure and keel-disc load of the model's Morison strips; ``B``, ``F_d`` the
  drag linearized for the case's sea state, or zero with ``drag="none"``), to compare with
  :func:`transfer_function`.
- :func:`sea_state_spectra`: all of these for one irregular run over a window, as the figures of
  ``spardyn run --out`` show them (:func:`spardyn.results.sea_state_figures` draws them).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from spardyn import _native
from spardyn.cases import Case, load_case
from spardyn.dofs import DOFS
from spardyn.errors import InputError
from spardyn.units import dof_units

if TYPE_CHECKING:
    import xarray as xr

__all__ = [
    "DRAG_MODELS",
    "SeaStateSpectra",
    "rao",
    "response_spectra",
    "response_statistics",
    "sea_state_spectra",
    "target_spectrum",
    "transfer_function",
    "wave_components",
]


def _case(case: Case | str) -> Case:
    return case if isinstance(case, Case) else load_case(case)


def _frequencies(frequencies: Sequence[float] | np.ndarray | float, *, positive: bool = False) -> np.ndarray:
    """``frequencies`` (Hz) as the core takes them: a contiguous 1-D array of finite floats (a
    scalar is one), each above zero if ``positive``; else an InputError naming the first bad one
    in Hz (the core, given angular frequencies, would name it in rad/s)."""
    try:
        values = np.ascontiguousarray(np.atleast_1d(np.asarray(frequencies, dtype=float)))
    except (TypeError, ValueError, OverflowError):  # "x", None, 10**400: not frequencies
        raise InputError(f"frequencies: must be numbers (Hz), got {frequencies!r:.60}") from None
    if values.ndim != 1:
        raise InputError(f"frequencies: must be a 1-D array, got shape {values.shape}")
    bad = ~np.isfinite(values) | ((values <= 0.0) if positive else False)
    if bad.any():
        index = int(np.flatnonzero(bad)[0])
        kind = "positive and finite" if positive else "finite"
        raise InputError(f"frequencies[{index}]: must be {kind} (Hz), got {float(values[index])!r}")
    return values


def target_spectrum(case: Case | str, frequencies: Sequence[float] | np.ndarray) -> np.ndarray:
    """The case's spectral density S(f) (m2/Hz) at ``frequencies`` (Hz)."""
    return np.asarray(_case(case).core(_native.wave_spectrum, _frequencies(frequencies)))


def wave_components(case: Case | str) -> dict[str, np.ndarray]:
    """The components of the case's sea: ``frequency`` (Hz), ``amplitude`` (m), ``heading`` and
    ``phase`` (rad); the variance of the sea is ``sum(amplitude**2) / 2``."""
    return dict(_case(case).core(_native.wave_components))


def _window(dataset: xr.Dataset, window: Sequence[float] | None) -> xr.Dataset:
    if window is None:
        return dataset
    start, end = window
    data = dataset.sel(time=slice(start, end))
    if data.sizes["time"] < 2:
        time = dataset["time"].values
        raise ValueError(
            f"window ({start}, {end}) s holds {data.sizes['time']} samples of the record "
            f"[{time[0]}, {time[-1]}] s: at least 2 are needed"
        )
    return data


def response_statistics(dataset: xr.Dataset, window: Sequence[float] | None = None) -> dict[str, dict[str, float]]:
    """Per DOF: ``mean``, ``std``, ``significant`` (4 std) and ``maximum`` (max |x - mean|), over
    ``window = (t0, t1)`` s (the whole record when ``None``); m or rad."""
    data = _window(dataset, window)
    out = {}
    for dof in DOFS:
        x = data["displacement"].sel(dof=dof).values
        mean, std = float(np.mean(x)), float(np.std(x))
        out[dof] = {"mean": mean, "std": std, "significant": 4.0 * std, "maximum": float(np.max(np.abs(x - mean)))}
    return out


def _samples_per_segment(segment: float, fs: float, samples: int) -> int:
    """Welch's ``nperseg`` for segments of ``segment`` s, at most the record."""
    if not (math.isfinite(segment) and segment * fs >= 2.0):
        raise ValueError(f"segment = {segment} s: must span at least 2 samples ({2.0 / fs} s)")
    return min(round(segment * fs), samples)


def _sampling(data: xr.Dataset) -> float:
    time = data["time"].values
    step = np.diff(time)
    if len(time) < 2 or not np.allclose(step, step[0], rtol=1e-9):
        raise ValueError("the record must be evenly sampled")
    return 1.0 / float(step[0])


def response_spectra(
    dataset: xr.Dataset, window: Sequence[float] | None = None, segment: float = 1200.0
) -> xr.Dataset:
    """One-sided Welch spectra of ``wave_elevation`` (m2/Hz) and of each DOF (``displacement``,
    m2/Hz or rad2/Hz) with segments of ``segment`` s (resolution 1/segment Hz)."""
    # Imported here: scipy.signal takes most of `import spardyn`'s time (1.6 s of 2.4 s
    # measured), and only the spectra need it.
    from scipy import signal

    data = _window(dataset, window)
    fs = _sampling(data)
    nperseg = _samples_per_segment(segment, fs, data.sizes["time"])
    frequency, eta = signal.welch(data["wave_elevation"].values, fs=fs, nperseg=nperseg)
    _, x = signal.welch(data["displacement"].values, fs=fs, nperseg=nperseg, axis=0)
    import xarray as xr  # here, not at the top: the CLI starts without xarray

    return xr.Dataset(
        {
            "wave_elevation": (
                ("frequency",),
                eta,
                {
                    "long_name": "variance spectral density of the wave elevation at the spar (Welch)",
                    "standard_name": "sea_surface_wave_variance_spectral_density",
                    "units": "m^2/Hz",
                },
            ),
            "displacement": (
                ("frequency", "dof"),
                x,
                {
                    "long_name": "variance spectral density of the displacement (Welch)",
                    "comment": "units by DOF in the coordinate dof_unit: m^2/Hz (translations), rad^2/Hz (rotations)",
                },
            ),
        },
        coords={
            "frequency": ("frequency", frequency, {"long_name": "frequency", "units": "Hz"}),
            "dof": list(DOFS),
            "dof_unit": ("dof", dof_units("Hz", 2), {"long_name": "UDUNITS unit of the spectral density of each DOF"}),
        },
        attrs={"Conventions": "CF-1.10"},
    )


def transfer_function(
    dataset: xr.Dataset,
    window: Sequence[float] | None = None,
    segment: float = 1200.0,
    spectra: xr.Dataset | None = None,
) -> xr.DataArray:
    """The H1 transfer function from the elevation to each DOF, complex (m/m, rad/m), with the
    coherence as ``.attrs``-free companion coordinate ``coherence`` (frequency, dof).

    ``spectra``: the :func:`response_spectra` of the same ``dataset``, ``window`` and
    ``segment``, if the caller has them (they are computed otherwise)."""
    from scipy import signal  # as in response_spectra

    if spectra is None:
        spectra = response_spectra(dataset, window, segment)
    data = _window(dataset, window)
    fs = _sampling(data)
    nperseg = _samples_per_segment(segment, fs, data.sizes["time"])
    eta = data["wave_elevation"].values
    x = data["displacement"].values
    frequency = spectra["frequency"].values
    p_ee, p_xx = spectra["wave_elevation"].values, spectra["displacement"].values
    _, p_ex = signal.csd(eta[:, None], x, fs=fs, nperseg=nperseg, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = p_ex / p_ee[:, None]
        coherence = np.abs(p_ex) ** 2 / (p_ee[:, None] * p_xx)
    import xarray as xr  # here, not at the top: the CLI starts without xarray

    return xr.DataArray(
        h,
        dims=("frequency", "dof"),
        coords={"frequency": frequency, "dof": list(DOFS), "coherence": (("frequency", "dof"), coherence)},
        name="transfer_function",
    )


DRAG_MODELS = ("linearized", "none")
"""The ``drag`` options of :func:`rao`."""


def rao(
    case: Case | str, frequencies: Sequence[float] | np.ndarray, drag: str = "linearized"
) -> xr.DataArray:
    """The complex RAO of ``case`` at ``frequencies`` (Hz), dims (frequency, dof): per metre of
    wave amplitude (m/m for surge, sway, heave; rad/m for roll, pitch, yaw), about the
    still-water equilibrium, relative to the elevation ``cos(2 pi f t)`` at the origin, for waves
    along ``waves.heading``.

    ``drag``: ``"linearized"`` (default) replaces each strip's drag ``c |r| r``
    (``c = rho Cd D ds / 2``, ``r`` the relative normal velocity) by ``b r`` with
    ``b = sqrt(8/pi) sigma_r c`` for an irregular sea (Borgman) or ``8/(3 pi) A_r c`` for a
    regular wave (Lorentz), ``sigma_r`` and ``A_r`` the standard deviation and amplitude of
    ``r`` in the case's sea state, iterated to a fixed point; ``"none"`` leaves the drag out
    (the RAO of ``Cd = 0``); any other value raises :class:`spardyn.errors.InputError` (the
    core's check, naming ``drag``). See docs/case-format.md.

    netCDF has no complex numbers: :func:`spardyn.rao_files.save_rao` writes it (real and
    imaginary parts, amplitude and phase, CF-1.10) and :func:`spardyn.rao_files.load_rao` reads
    it back (docs/outputs.md).
    """
    frequency = _frequencies(frequencies, positive=True)
    values = _case(case).core(_native.rao, 2.0 * np.pi * frequency, drag)
    import xarray as xr  # here, not at the top: the CLI starts without xarray

    return xr.DataArray(
        values,
        dims=("frequency", "dof"),
        coords={
            "frequency": ("frequency", frequency, {"long_name": "wave frequency", "units": "Hz"}),
            "dof": list(DOFS),
            "dof_unit": ("dof", dof_units("m"), {"long_name": "UDUNITS unit of the RAO of each DOF"}),
        },
        name="rao",
        attrs={"drag": drag, "long_name": "response amplitude operator per metre of wave amplitude"},
    )


@dataclass(frozen=True)
class SeaStateSpectra:
    """The spectra of one irregular run over a window (:func:`sea_state_spectra`).

    Attributes
    ----------
    welch : the run's Welch spectra (:func:`response_spectra`): ``wave_elevation`` (m2/Hz) and
        ``displacement`` (m2/Hz or rad2/Hz) over all of Welch's frequencies (Hz).
    transfer_function : the run's H1 transfer function (:func:`transfer_function`), m/m or rad/m.
    target : the case's S(f) (m2/Hz) over ``band``, Welch's frequencies within those the sea's
        components span.
    rao : the frequency-domain RAO (:func:`rao`) over the same band.
    predicted : the frequency-domain response spectra ``|RAO|^2 S`` (frequency, dof) over the band.
    """

    welch: xr.Dataset
    transfer_function: xr.DataArray
    target: xr.DataArray
    rao: xr.DataArray
    predicted: xr.DataArray


def sea_state_spectra(
    dataset: xr.Dataset, case: Case | str, window: Sequence[float], rao_drag: str = "linearized"
) -> SeaStateSpectra:
    """The spectra of an irregular run of ``case`` over ``window = (t0, t1)`` s: Welch spectra and
    the H1 transfer function with segments a quarter of the window, at most 1200 s (at least four
    averages), against the target S(f) and the frequency-domain RAO with the drag ``rao_drag``
    over the frequencies the sea's components span."""
    case = _case(case)
    start, end = float(window[0]), float(window[1])
    segment = min(1200.0, (end - start) / 4.0)
    welch = response_spectra(dataset, window=(start, end), segment=segment)
    measured = transfer_function(dataset, window=(start, end), segment=segment, spectra=welch)
    components = wave_components(case)["frequency"]
    frequency = welch["frequency"].values
    band = frequency[(frequency >= components.min()) & (frequency <= components.max())]
    import xarray as xr  # here, not at the top: the CLI starts without xarray

    target = xr.DataArray(target_spectrum(case, band), coords={"frequency": band}, dims="frequency")
    response = rao(case, band, drag=rao_drag)
    predicted = (np.abs(response) ** 2 * target).drop_vars("dof_unit")  # m^2/Hz or rad^2/Hz
    return SeaStateSpectra(welch, measured, target, response, predicted)
