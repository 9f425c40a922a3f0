"""Type stubs of the Rust extension module (crates/spardyn-py)."""

from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = [
    "__version__",
    "case_ranges",
    "case_warnings",
    "check_case",
    "ensemble",
    "instruction_set",
    "instruction_sets",
    "line_profile",
    "mass_properties",
    "mooring_at",
    "mooring_curve",
    "mooring_line_profile",
    "periods",
    "rao",
    "simulate",
    "still_water",
    "wave_components",
    "wave_spectrum",
]

__version__: str
instruction_set: str
"""The default build of the hot loops, ``"baseline"``, ``"avx2"`` or ``"avx512"``: the one the
environment variable ``SPARDYN_ISA`` names (read when the module is loaded), else the best the
processor has. ``simulate`` and ``ensemble`` take another as their ``instruction_set``."""

instruction_sets: tuple[str, ...]
"""Every build of the hot loops the extension has, from the least to the best (``"baseline"``,
``"avx2"``, ``"avx512"``): the names ``instruction_set`` arguments take."""

def mooring_curve(case: dict[str, Any], excursions: npt.NDArray[np.float64], line: int = 0) -> dict[str, Any]:
    """Force-excursion curve of line ``line`` of ``case`` (paper section 7, Fig. 7)."""

def line_profile(
    case: dict[str, Any], excursion: float = 0.0, points_per_segment: int = 50, line: int = 0
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Points along one line: horizontal distance from the anchor and height above the seabed (m)."""

def mooring_at(case: dict[str, Any], pose: list[float] | None = None) -> dict[str, Any]:
    """The case's lines at ``pose`` (m, rad from the design position; the still-water
    equilibrium for ``None``): ``pose``, ``equilibrium``, ``force``, ``stiffness`` (6 rows), and
    per line ``fairlead``, ``anchor`` ([x, y, z] m), ``fairlead_tension``, ``anchor_tension``,
    ``horizontal_force``, ``vertical_force`` (N), ``span``, ``height``, ``grounded_length`` (m),
    ``regime``."""

def mooring_line_profile(
    case: dict[str, Any], pose: list[float] | None = None, line: int = 0, points_per_segment: int = 50
) -> list[list[float]]:
    """Points [x, y, z] (m) along line ``line`` at ``pose``, from its anchor to its fairlead."""

def simulate(
    case: dict[str, Any], progress: Callable[[float], object] | None = None, instruction_set: str | None = None
) -> dict[str, Any]:
    """Runs ``case`` in the time domain with the GIL released: the histories, ``summary`` (per
    DOF), ``statistics`` (per line at both ends, the elevation), the tensions' extremes and
    ``instruction_set``, the build of the hot loops that ran (the argument, else the default:
    an unknown name, or one the processor lacks, raises ``InputError``)."""

def periods(case: dict[str, Any], about: npt.NDArray[np.float64] | None = None) -> dict[str, Any]:
    """Natural periods (s) about the still-water equilibrium or the pose ``about``: ``diagonal``,
    ``diagonal_added_mass``, ``eigen``, ``equilibrium`` (six numbers each) and ``modes`` (six
    mode shapes of six components)."""

def mass_properties(case: dict[str, Any]) -> dict[str, Any]:
    """The system's mass (kg), CG ([x, y, z] m) and inertia (3x3 kg m2 about the CG)."""

def still_water(case: dict[str, Any]) -> dict[str, Any]:
    """The model in still water: mass, hydrostatics, the lines undisplaced and at equilibrium."""

def ensemble(
    cases: list[dict[str, Any]],
    threads: int | None = None,
    histories: bool = False,
    progress: Callable[[int], object] | None = None,
    instruction_set: str | None = None,
) -> dict[str, Any]:
    """Runs every case in parallel; results in input order, identical on 1 or N threads.

    Per member: ``status``, ``error_kind``, ``message``; for a failure about one case key,
    ``field``, ``reason`` and ``involves`` (the other keys it was judged with), else ``None``,
    ``None`` and ``[]``; the summary statistics, ``mean_iterations``, the tensions' extremes,
    the window statistics of the lines (``fairlead_tension_statistics`` and
    ``anchor_tension_statistics``, ``{stat: (members, lines)}``) and of the elevation
    (``wave_elevation_statistics``, with ``hs`` and ``tp``) and, with ``histories``, the time and
    displacement histories. Every member runs the hot loops' build ``instruction_set`` (as
    ``simulate``'s) on whichever worker thread takes it; the result's ``instruction_set`` names
    it."""

def wave_components(case: dict[str, Any]) -> dict[str, npt.NDArray[np.float64]]:
    """The components of the case's irregular sea, in frequency order: ``frequency`` (Hz),
    ``amplitude`` (m), ``heading`` (rad), ``phase`` (rad), each (n,)."""

def wave_spectrum(case: dict[str, Any], frequencies: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """The case's target spectral density S(f) (m^2/Hz) at ``frequencies`` (Hz)."""

def rao(
    case: dict[str, Any], omegas: npt.NDArray[np.float64], drag: str = "linearized"
) -> npt.NDArray[np.complex128]:
    """The complex RAO (len(omegas), 6) at the angular frequencies ``omegas`` (rad/s), per unit
    wave amplitude (m/m, rad/m), about the still-water equilibrium; ``drag`` is
    ``"linearized"`` (for the case's sea state) or ``"none"``."""

def case_ranges() -> list[tuple[str, list[tuple[str, float]]]]:
    """The range of every ranged case key, in file order: ``(key, bounds)``, the bounds in JSON
    Schema's words (``minimum``, ``exclusiveMinimum``, ``maximum``, ``exclusiveMaximum``);
    ``[]`` in a key stands for an entry of an array of tables."""

def case_warnings(case: dict[str, Any]) -> list[tuple[str, str, list[str]]]:
    """The physically doubtful inputs of ``case``: ``(field, reason, involves)`` triples,
    ``involves`` the other keys each was judged with."""

def check_case(case: dict[str, Any]) -> None:
    """Checks ``case`` against the core's rules of single values and across fields; raises the
    first broken one as an :class:`~spardyn.errors.InputError` with ``field``, ``reason`` and
    ``involves``."""
