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
    "ConvergenceError",
    "InputError",
    "SpardynError",
]


class SpardynError(Exception):
    """Base class of every error spardyn raises on purpose."""


class InputError(SpardynError, ValueError):
    """Bad input reaching the core: a non-positive length, a NaN, an inconsistent shape."""


class CaseError(InputError):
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

    def __init__(self, file: str, field: str, reason: str) -> None:
        self.file = str(file)
        self.field = field
        self.reason = reason
        where = f"{self.file}: {field}" if field else self.file
        super().__init__(f"{where}: {reason}")

    def __reduce__(self) -> tuple[type[CaseError], tuple[str, str, str]]:
        # Exceptions pickle through ``args`` (the message alone) by default; a dask worker
        # sending this error back needs the three parts.
        return (type(self), (self.file, self.field, self.reason))


class CatenaryError(SpardynError):
    """A mooring line that cannot be solved: overstretched, taut, or no initial configuration."""


class ConvergenceError(SpardynError):
    """A solver that did not converge; the message gives the iterations and the residual."""


class CaseWarning(UserWarning):
    """A case that validates and runs but whose input is physically doubtful: a regular wave
    above its breaking height, a sea steeper than DNV-RP-C205 allows, a time step that
    lengthens the shortest wave period by more than 1 %, an output window inside the start-up
    ramp (``spardyn_sim::plausibility`` in the core). Attributes as :class:`CaseError`'s."""

    def __init__(self, file: str, field: str, reason: str) -> None:
        self.file = str(file)
        self.field = field
        self.reason = reason
        super().__init__(f"{self.file}: {field}: {reason}")

    def __reduce__(self) -> tuple[type[CaseWarning], tuple[str, str, str]]:
        return (type(self), (self.file, self.field, self.reason))
