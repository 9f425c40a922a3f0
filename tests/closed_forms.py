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


def steady_pitch_amplitude(case: Any) -> float:
    """Pitch amplitude (rad) of the case's single-section cylinder, surge and pitch solved
    together (pitch moves the hull's added mass, which surge drives).

    About the CG, at z_G = cg_above_keel - d below the still water, with s = z - z_G along the
    draft (-d <= z <= 0): per metre the Morison inertia force Cm rho A a w^2 e^{kz} and the added
    mass (Cm - 1) rho A = m_a, so that

      M = [[m + m_a d, m_a S1], [m_a S1, I + m_a S2]],    S1 = int s dz,  S2 = int s^2 dz,
      F = Cm rho A a w^2 [int e^{kz} dz, int s e^{kz} dz],
      K = diag(0, rho g pi D^4 / 64 + rho g A d z_B - m g z_G),  z_B = -d / 2

    (the waterplane, buoyancy and weight; the lines' stiffness left out, small beside it at the
    wave's frequency) and the amplitudes are (K - w^2 M)^-1 F. I is the hull's as a uniform
    solid of its length L, keel to top (docs/model.md, "Inertias"): m (D^2/16 + L^2/12 +
    (L/2 - cg_above_keel)^2).
    """
    rho, g = case.get("site.water_density"), case.get("site.gravity")
    (section,) = case.get("spar.sections")
    diameter, length = section["diameter"], section["length"]
    omega = 2.0 * math.pi / case.get("waves.period")
    k, a = omega**2 / g, case.get("waves.height") / 2.0
    area = math.pi * diameter**2 / 4.0
    m, d, cm = case.get("spar.weight") / g, case.get("spar.draft"), case.get("hydrodynamics.inertia_coefficient")
    keel_to_cg = case.get("spar.cg_above_keel")
    z_g = keel_to_cg - d
    s1 = -d * d / 2.0 - z_g * d
    s2 = ((-z_g) ** 3 - (-d - z_g) ** 3) / 3.0
    decay = math.exp(-k * d)
    e0 = (1.0 - decay) / k  # int e^{kz} dz
    e1 = -1.0 / k**2 + decay * (d / k + 1.0 / k**2) - z_g * e0  # int (z - z_G) e^{kz} dz
    added = (cm - 1.0) * rho * area
    inertia = m * (diameter**2 / 16.0 + length**2 / 12.0 + (length / 2.0 - keel_to_cg) ** 2)
    k55 = rho * g * math.pi * diameter**4 / 64.0 + rho * g * area * d * (-d / 2.0) - m * g * z_g
    a11, a12 = -(omega**2) * (m + added * d), -(omega**2) * added * s1
    a22 = k55 - omega**2 * (inertia + added * s2)
    f1, f2 = (cm * rho * area * a * omega**2 * e for e in (e0, e1))
    return abs((a11 * f2 - a12 * f1) / (a11 * a22 - a12 * a12))  # Cramer's rule
