"""Closed forms of the rigid uniform cylinder in a regular head sea, deep water, written from
linear wave theory alone (no spardyn code): the independent numbers some tests bound the
simulated steady response by."""

from __future__ import annotations

import math
from typing import Any


def steady_amplitudes(case: Any) -> dict[str, float]:
    """Surge (m) and heave (m) amplitudes of the case's single-section cylinder.

    k = w^2 / g, a = H / 2, A = pi D^2 / 4, draft d, dry mass m = W / g:

    - surge, mass dominated (its natural period, minutes, is far above the wave's): the
      inertia force Cm rho A a w^2 (1 - e^{-kd}) / k over (m + (Cm - 1) rho A d) w^2;
    - heave, above its resonance: the Froude-Krylov pressure on the keel, rho g a e^{-kd} A, over
      |rho g A - (m + rho D^3 / 6) w^2| (the keel disk's added mass).

    The model adds the pitch coupling, drag and the keel's Morison terms, which these leave out.
    """
    rho, g = case.get("site.water_density"), case.get("site.gravity")
    (section,) = case.get("spar.sections")
    diameter = section["diameter"]
    omega = 2.0 * math.pi / case.get("waves.period")
    k, a = omega**2 / g, case.get("waves.height") / 2.0
    area = math.pi * diameter**2 / 4.0
    m, d, cm = case.get("spar.weight") / g, case.get("spar.draft"), case.get("hydrodynamics.inertia_coefficient")
    surge = cm * rho * area * a * (1.0 - math.exp(-k * d)) / k / (m + (cm - 1.0) * rho * area * d)
    keel = rho * diameter**3 / 6.0
    heave = rho * g * a * math.exp(-k * d) * area / abs(rho * g * area - (m + keel) * omega**2)
    return {"surge": surge, "heave": heave}
