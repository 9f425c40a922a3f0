"""The one check of a design input that must be a positive number (a curve's constant, a load, a
partial factor), raising spardyn's :class:`~spardyn.errors.InputError` naming it."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from spardyn.errors import InputError


def positive(value: Any, name: str) -> float:
    """``value`` as a float when it is a finite number > 0 (not a bool), else an error naming
    ``name``."""
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float, np.floating))
        or not (math.isfinite(value) and value > 0.0)
    ):
        raise InputError(f"{name}: must be a finite number > 0, got {value!r}")
    return float(value)
