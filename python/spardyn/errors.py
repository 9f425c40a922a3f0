"""The spardyn exception hierarchy.

Every error spardyn raises on purpose is a :class:`SpardynError`::

    SpardynError
    ├── InputError (also a ValueError)   bad numbers reaching the core
    │   └── CaseError                    a case file or override that does not validate
    ├── CatenaryError                    a mooring line that cannot be solved
    └── ConvergenceError                 a solver that did not converge

and :class:`CaseWarning` (a ``UserWarning``) is what a case that runs but whose input is
physically doubtful (a breaking wave, a time step too long for the wave) is warned with.

The native module raises these same classes (it imports them from here), so this module must
not import ``spardyn._native``.
"""

from __future__ import annotations

__all__ = [
    "CaseError",
    "CaseWarning",
    "CatenaryError",
    "ClusterError",
    "ConvergenceError",
    "InputError",
    "SpardynError",
]


class SpardynError(Exception):
    """Base class of every error spardyn raises on purpose."""


class InputError(SpardynError, ValueError):
    """Bad input reaching the core: a non-positive length, a NaN, an inconsistent shape.

    Attributes
    ----------
    field:
        The dotted input key the core named (``"spar.weight"``), or ``None``.
    reason:
        What is wrong with its value, or ``None``.
    involves:
        The other keys it was judged with (the hull and the water for a spar too heavy to
        float). :meth:`spardyn.Case.core` turns such an error about a case's key into a
        :class:`CaseError` against the file that set it.
    """

    field: str | None = None
    reason: str | None = None
    involves: tuple[str, ...] | list[str] = ()


class _Named:
    """The ``FILE: FIELD: REASON`` of :class:`CaseError` and :class:`CaseWarning`. Exceptions
    pickle through ``args`` (the message alone) by default; a dask worker sending one back
    needs the three parts."""

    file: str
    field: str
    reason: str

    def _message(self, file: str, field: str, reason: str) -> str:
        self.file, self.field, self.reason = str(file), field, reason
        return f"{self.file}: {field}: {reason}" if field else f"{self.file}: {reason}"

    def __reduce__(self) -> tuple[type, tuple[str, str, str]]:
        return (type(self), (self.file, self.field, self.reason))


class CaseError(_Named, InputError):
    """A case file, or an override of one, that does not validate.

    Attributes
    ----------
    file:
        Where the case came from: a path, ``"shipped:NAME"`` or ``"<dict>"``.
    field:
        The dotted path of the offending key, e.g. ``"mooring.segments[1].weight_per_length"``;
        empty when the error concerns the file as a whole (not found, not TOML).
    reason:
        What is wrong with the value given.
    """

    field: str
    reason: str

    def __init__(self, file: str, field: str, reason: str) -> None:
        super().__init__(self._message(file, field, reason))


class ClusterError(InputError):
    """A Dask cluster that cannot run a sweep: no scheduler at the address, no workers, or
    every worker lost for longer than the sweep waits."""


class CatenaryError(SpardynError):
    """A mooring line that cannot be solved: overstretched, taut, or no initial configuration."""


class ConvergenceError(SpardynError):
    """A solver that did not converge; the message gives the iterations and the residual."""


class CaseWarning(_Named, UserWarning):
    """A case that validates and runs but whose input is physically doubtful: a regular wave
    above its breaking height, a sea steeper than DNV-RP-C205 allows, a time step that
    lengthens the wave (or peak) period by more than 1 %, an output window inside the start-up
    ramp (``spardyn_sim::plausibility`` in the core). Attributes as :class:`CaseError`'s."""

    def __init__(self, file: str, field: str, reason: str) -> None:
        super().__init__(self._message(file, field, reason))
