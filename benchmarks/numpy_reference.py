"""A straightforward NumPy implementation of spardyn's time step, for an honest speed ratio.

The same model as the Rust core for a single uniform cylinder (the paper's spar), written the
way a careful engineer would in NumPy, vectorized over the integration nodes and the lines but
without heroics (no numba, no hand-fused loops):

- Airy kinematics in finite depth at the displaced nodes of Simpson's rule along the wetted
  axis, Wheeler stretching to the surface where the displaced axis meets it (a secant
  iteration), Morison inertia ``Cm rho A du/dt`` and
  drag ``rho Cd D |u_n - v_n| (u_n - v_n) / 2`` normal to the axis, the dynamic pressure and the
  keel disc's inertia on the keel, the ramp on the kinematics; generalized forces ``J^T F``;
- four multi-segment elastic catenaries (mooring line, clump, anchor line, frictionless seabed,
  touchdown in any segment), each solved for its fairlead forces (H, V) by Newton with a
  finite-difference Jacobian, warm-started from the last solution;
- linear hydrostatics, rigid-body + Morison added mass, modal damping from the tangent at the
  still-water equilibrium (solved by Newton);
- Newmark average acceleration with a fixed number of iterations per step on the constant
  effective stiffness ``K0 + a0 M + a1 C`` (the paper's scheme: no tangent per iteration).

``python benchmarks/numpy_reference.py`` runs 50 s of paper-A and prints the cost per step;
``benchmarks/simulation_bench.py`` times it against spardyn and checks that both give the same
response.
"""

from __future__ import annotations

import argparse
import math
import time
from typing import Any

import numpy as np
import scipy.linalg
from scipy.optimize import brentq

__all__ = ["Reference"]


def _rotation(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``R = Rz(yaw) Ry(pitch) Rx(roll)`` and its three derivatives ``dR/d angle`` (3, 3, 3)."""
    (sr, cr), (sp, cp), (sy, cy) = ((math.sin(a), math.cos(a)) for a in angles)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    drx = np.array([[0, 0, 0], [0, -sr, -cr], [0, cr, -sr]])
    dry = np.array([[-sp, 0, cp], [0, 0, 0], [-cp, 0, -sp]])
    drz = np.array([[-sy, -cy, 0], [cy, -sy, 0], [0, 0, 0]])
    return rz @ ry @ rx, np.stack([rz @ ry @ drx, rz @ dry @ rx, drz @ ry @ rx])


class Reference:
    """The paper's spar from a case dict (``spardyn.load_case(...).native()``)."""

    def __init__(self, case: dict[str, Any]) -> None:
        site, spar, hydro = case["site"], case["spar"], case["hydrodynamics"]
        if len(spar["sections"]) != 1 or spar["sections"][0]["bottom_diameter"] != spar["sections"][0]["top_diameter"]:
            raise ValueError("the NumPy reference models one uniform cylinder")
        if hydro["stretching"] != "wheeler" or hydro["heave_added_mass"] != "keel_disk":
            raise ValueError("the NumPy reference implements Wheeler stretching and the keel-disc heave model")
        if not case["stiffness"]["coupled"] or case["damping"]["form"] != "modal":
            raise ValueError("the NumPy reference implements the coupled stiffness and modal damping")
        section = spar["sections"][0]
        self.rho, self.g, self.h = site["water_density"], site["gravity"], site["water_depth"]
        self.D, self.height = section["bottom_diameter"], section["length"]
        self.draft, self.cg = spar["draft"], spar["cg_above_keel"]
        self.area = math.pi * self.D**2 / 4
        self.cg_elevation = self.cg - self.draft  # z of the CG at the zero pose

        # Waves.
        waves = case["waves"]
        self.a = waves["height"] / 2
        self.omega = 2 * math.pi / waves["period"]
        self.k = brentq(lambda k: self.g * k * math.tanh(k * self.h) - self.omega**2, 1e-9, 10.0, xtol=1e-15)
        heading = math.radians(waves["heading"])
        self.direction = np.array([math.cos(heading), math.sin(heading)])
        e2kh = math.exp(-2 * self.k * self.h)
        self.e2kh = e2kh
        self.velocity_scale = self.omega * self.a / (1 - e2kh)
        self.acceleration_scale = self.omega**2 * self.a / (1 - e2kh)
        self.pressure_scale = self.g * self.a / (1 + e2kh)

        # Composite Simpson rule from the keel to the waterline on an even number of intervals.
        n = hydro["strip_count"] + hydro["strip_count"] % 2
        self.unit_weights = np.where(np.arange(n + 1) % 2 == 1, 4.0, 2.0) / 3
        self.unit_weights[[0, -1]] = 1 / 3
        self.inertia_per_length = section["inertia_coefficient"] * self.rho * self.area
        self.drag_per_length = 0.5 * self.rho * section["drag_coefficient"] * self.D
        self.keel_added_mass = self.rho * self.D**3 / 6

        # Hydrostatics, mass.
        volume = self.area * self.draft
        self.buoyancy = self.rho * self.g * volume
        self.weight = spar["weight"]
        if spar["imbalance"] != "sink" or spar["inertia"] != "solid_cylinder":
            raise ValueError("the NumPy reference implements imbalance = sink and solid-cylinder inertias")
        metacentric = volume * (self.draft / 2 - self.cg) + math.pi * self.D**4 / 64
        self.hydrostatic = np.diag([0, 0, self.area, metacentric, metacentric, 0]) * self.rho * self.g
        mass = self.weight / self.g
        top = self.height - self.cg
        tilt = mass * (self.D**2 / 16 + (top**3 + self.cg**3) / (3 * self.height))
        structural = np.diag([mass, mass, mass, tilt, tilt, mass * self.D**2 / 8])
        added = (section["inertia_coefficient"] - 1) * self.rho * self.area
        d, c = self.draft, self.cg
        lateral, first, second = added * d, added * ((d - c) ** 2 - c**2) / 2, added * ((d - c) ** 3 + c**3) / 3
        A = np.zeros((6, 6))
        A[0, 0] = A[1, 1] = lateral
        A[0, 4] = A[4, 0] = first
        A[1, 3] = A[3, 1] = -first
        A[3, 3] = A[4, 4] = second
        A[2, 2] = self.keel_added_mass
        self.M = structural + A

        self._mooring(case["mooring"])
        self.equilibrium = self._solve_equilibrium()
        self.K0 = self._tangent(self.equilibrium)
        omega2, shapes = scipy.linalg.eigh(0.5 * (self.K0 + self.K0.T), self.M)
        MPhi = self.M @ shapes
        ratio = case["damping"]["ratio"]
        self.C = MPhi @ np.diag(2 * ratio * np.sqrt(np.maximum(omega2, 0))) @ MPhi.T

    # ---------------------------------------------------------------- mooring
    def _mooring(self, mooring: dict[str, Any]) -> None:
        if mooring["model"] != "exact" or mooring["stretch"] != "exact" or len(mooring["segments"]) < 2:
            raise ValueError("the NumPy reference implements exact elastic catenaries of two or more segments")
        if mooring["fairlead_angle_from"] != "horizontal":
            raise ValueError("the NumPy reference takes the fairlead angle from the horizontal")
        segments = mooring["segments"]
        # (segment, 1) columns, broadcast against the lines.
        self.w = np.array([[s["weight_per_length"]] for s in segments])
        self.EA = np.array([[s["axial_stiffness"]] for s in segments])
        self.L = np.array([[s["length"] or 0.0] for s in segments])
        H0 = mooring["initial_horizontal_force"]
        V0 = H0 * math.tan(math.radians(mooring["fairlead_angle"]))
        fairlead_z = self.cg_elevation + mooring["fairlead_above_cg"]
        height = fairlead_z + self.h

        # Section 6: the first segment's length, the line touching down in the second segment:
        # solved on the second segment's hanging length s (then L1 = (V0 - w2 s) / w1).
        def first_length(hanging: float) -> float:
            return (V0 - self.w[1, 0] * hanging) / self.w[0, 0]

        def misfit(hanging: float) -> float:
            self.L[0, 0] = first_length(hanging)
            return self._closure(np.array([H0]), np.array([V0]))[1][0] - height

        longest = min(self.L[1, 0], V0 / self.w[1, 0])
        self.L[0, 0] = first_length(brentq(misfit, 1e-9 * longest, longest * (1 - 1e-12), xtol=1e-13))
        span = self._closure(np.array([H0]), np.array([V0]))[0][0]
        headings = np.radians(mooring["headings"])
        radius = mooring["fairlead_radius"]
        unit = np.stack([np.cos(headings), np.sin(headings), np.zeros_like(headings)], axis=1)
        self.fairleads = unit * radius + np.array([0, 0, mooring["fairlead_above_cg"]])
        self.anchors = (unit * (radius + span))[:, :2]
        self.lines = np.stack([np.full(len(headings), H0), np.full(len(headings), V0)])

    def _closure(self, H: np.ndarray, V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Span and height of each line for fairlead forces H, V: every segment hangs from the
        fairlead down to where the weight hung equals V, the rest lies on the frictionless
        seabed (zero slope at the touchdown, stretched by H / EA)."""
        above = np.concatenate([[[0.0]], np.cumsum(self.w * self.L, axis=0)[:-1]])
        if np.any(V >= above[-1] + self.w[-1] * self.L[-1]) or np.any(V <= 0):
            raise ValueError(f"a line is fully suspended or slack: V = {V}")
        top = np.maximum(V - above, 0.0)  # vertical force at each segment's top
        hanging = np.minimum(top / self.w, self.L)
        bottom = top - self.w * hanging
        t, b = top / H, bottom / H
        x = H / self.w * (np.arcsinh(t) - np.arcsinh(b)) + H * hanging / self.EA
        z = H / self.w * (np.sqrt(1 + t * t) - np.sqrt(1 + b * b)) + (top * top - bottom * bottom) / (
            2 * self.w * self.EA
        )
        grounded = (self.L - hanging) * (1 + H / self.EA)
        return (x + grounded).sum(axis=0), z.sum(axis=0)

    def _solve_lines(self, span: np.ndarray, height: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Newton on the closure, finite-difference Jacobian, warm start from the last solution."""
        H, V = self.lines
        for _ in range(30):
            x, z = self._closure(H, V)
            rx, rz = x - span, z - height
            if max(np.abs(rx).max(), np.abs(rz).max()) < 1e-9:
                break
            dH, dV = 1e-7 * H, 1e-7 * V
            xh, zh = self._closure(H + dH, V)
            xv, zv = self._closure(H, V + dV)
            a, b, c, d = (xh - x) / dH, (xv - x) / dV, (zh - z) / dH, (zv - z) / dV
            det = a * d - b * c
            H = H - (d * rx - b * rz) / det
            V = V - (a * rz - c * rx) / det
        else:
            raise RuntimeError("a mooring line did not converge")
        self.lines = np.stack([H, V])
        return H, V

    def mooring_load(self, x: np.ndarray, R: np.ndarray, dR: np.ndarray) -> np.ndarray:
        offsets = self.fairleads @ R.T
        points = offsets + np.array([x[0], x[1], self.cg_elevation + x[2]])
        toward = self.anchors - points[:, :2]
        span = np.hypot(toward[:, 0], toward[:, 1])
        H, V = self._solve_lines(span, points[:, 2] + self.h)
        forces = np.column_stack([toward * (H / span)[:, None], -V])
        total = forces.sum(axis=0)
        levers = np.einsum("kij,lj->kli", dR, self.fairleads)  # dR_k r_l
        return np.concatenate([total, np.einsum("kli,li->k", levers, forces)])

    # ---------------------------------------------------------------- statics
    def static_load(self, x: np.ndarray) -> np.ndarray:
        R, dR = _rotation(x[3:])
        q = self.mooring_load(x, R, dR) - self.hydrostatic @ x
        q[2] += self.buoyancy - self.weight
        return q

    def _tangent(self, x: np.ndarray) -> np.ndarray:
        K = np.empty((6, 6))
        for j, step in enumerate([1e-3, 1e-3, 1e-3, 1e-6, 1e-6, 1e-6]):
            e = np.zeros(6)
            e[j] = step
            K[:, j] = -(self.static_load(x + e) - self.static_load(x - e)) / (2 * step)
        return K

    def _solve_equilibrium(self) -> np.ndarray:
        x = np.zeros(6)
        for _ in range(50):
            q = self.static_load(x)
            step = np.linalg.solve(self._tangent(x), q)
            x = x + step
            if np.abs(step).max() < 1e-11:
                return x
        raise RuntimeError("no equilibrium")

    # ---------------------------------------------------------------- waves
    def _elevation(self, xy: np.ndarray, t: float, ramp: float) -> float:
        return ramp * self.a * math.cos(self.k * (xy @ self.direction) - self.omega * t)

    def wave_load(
        self, t: float, x: np.ndarray, v: np.ndarray, ramp: float, R: np.ndarray, dR: np.ndarray
    ) -> np.ndarray:
        axis = R[:, 2]
        origin = np.array([x[0], x[1], self.cg_elevation + x[2]])
        lever_directions = dR[:, :, 2]  # dR_k e_z
        spin = lever_directions.T @ v[3:]

        # The wetted length: where the displaced axis crosses the ramped surface (secant).
        def gap(zeta: float) -> tuple[float, float]:
            p = origin + axis * (zeta - self.cg)
            eta = self._elevation(p[:2], t, ramp)
            return p[2] - eta, eta

        slope = max(axis[2], 0.1)
        previous = min(max(self.cg - origin[2] / slope, 0.0), self.height)
        previous_gap, eta = gap(previous)
        current = min(max(previous - previous_gap / slope, 0.0), self.height)
        for _ in range(50):
            if abs(current - previous) <= 1e-6:
                break
            current_gap, eta = gap(current)
            nxt = (
                current
                if current_gap == previous_gap
                else current - current_gap * (current - previous) / (current_gap - previous_gap)
            )
            previous, previous_gap, current = current, current_gap, min(max(nxt, 0.0), self.height)
        wetted = current
        if 0 < wetted < self.height:
            eta = (origin + axis * (wetted - self.cg))[2]

        # The nodes from the keel (the first) to the surface, each weighing its strip's length.
        spacing = wetted / (len(self.unit_weights) - 1)
        levers = np.arange(len(self.unit_weights)) * spacing - self.cg
        lengths = self.unit_weights * spacing
        p = origin + np.outer(levers, axis)
        scale = self.h / (self.h + eta)
        z = (p[:, 2] - eta) * scale  # Wheeler
        rising = np.exp(self.k * z)
        falling = self.e2kh / rising
        cosh, sinh = rising + falling, rising - falling
        sin, cos = (
            np.sin(self.k * (p[:, :2] @ self.direction) - self.omega * t),
            np.cos(self.k * (p[:, :2] @ self.direction) - self.omega * t),
        )
        horizontal_u = ramp * self.velocity_scale * cosh * cos
        horizontal_a = ramp * self.acceleration_scale * cosh * sin
        u = np.column_stack(
            [
                horizontal_u * self.direction[0],
                horizontal_u * self.direction[1],
                ramp * self.velocity_scale * sinh * sin,
            ]
        )
        du = np.column_stack(
            [
                horizontal_a * self.direction[0],
                horizontal_a * self.direction[1],
                -ramp * self.acceleration_scale * sinh * cos,
            ]
        )
        pressure = ramp * self.pressure_scale * cosh[0] * cos[0]

        relative = u - (v[:3] + np.outer(levers, spin))
        along = relative @ axis
        normal_speed = np.sqrt(np.maximum(np.einsum("ij,ij->i", relative, relative) - along * along, 0.0))
        f = (
            du * (self.inertia_per_length * lengths)[:, None]
            + relative * (self.drag_per_length * lengths * normal_speed)[:, None]
        )
        force = f.sum(axis=0)
        moment = levers @ f
        keel = self.rho * self.area * pressure + self.keel_added_mass * (du[0] @ axis)
        force = force - axis * (force @ axis) + axis * keel
        moment = moment - axis * (moment @ axis) + axis * (keel * -self.cg)
        return np.concatenate([force, lever_directions @ moment])

    # ---------------------------------------------------------------- time stepping
    def load(self, t: float, x: np.ndarray, v: np.ndarray, ramp: float) -> np.ndarray:
        R, dR = _rotation(x[3:])
        q = self.mooring_load(x, R, dR) - self.hydrostatic @ x
        q[2] += self.buoyancy - self.weight
        return q + self.wave_load(t, x, v, ramp, R, dR)

    def run(
        self, dt: float, steps: int, ramp_duration: float = 0.0, iterations: int = 2
    ) -> tuple[np.ndarray, np.ndarray, int]:
        """Newmark average acceleration from rest at the equilibrium; ``iterations`` loads per step.

        Returns the times, the response from the equilibrium (steps + 1, 6) and the number of
        load evaluations.
        """

        def ramp(t: float) -> float:
            return 1.0 if t >= ramp_duration else 0.5 * (1 - math.cos(math.pi * t / ramp_duration))

        a0, a1, a2, a6, a7 = 4 / dt**2, 2 / dt, 4 / dt, dt / 2, dt / 2
        inverse = np.linalg.inv(self.K0 + a0 * self.M + a1 * self.C)
        x, v = self.equilibrium.copy(), np.zeros(6)
        acceleration = np.linalg.solve(self.M, self.load(0.0, x, v, ramp(0.0)))
        out = np.empty((steps + 1, 6))
        out[0] = 0.0
        for n in range(1, steps + 1):
            t = n * dt
            r = ramp(t)
            acceleration_offset = -a2 * v - acceleration
            velocity_offset = v + a6 * acceleration + a7 * acceleration_offset
            u = dt * v + 0.5 * dt * dt * acceleration
            for _ in range(iterations):
                trial_v = a1 * u + velocity_offset
                residual = self.load(t, x + u, trial_v, r) - self.M @ (a0 * u + acceleration_offset) - self.C @ trial_v
                u = u + inverse @ residual
            x = x + u
            acceleration = a0 * u + acceleration_offset
            v = a1 * u + velocity_offset
            out[n] = x - self.equilibrium
        return np.arange(steps + 1) * dt, out, steps * iterations + 1


def main() -> None:
    import spardyn

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000, help="time steps of 0.05 s (default 1000)")
    parser.add_argument("--iterations", type=int, default=2, help="load evaluations per step (default 2)")
    args = parser.parse_args()
    case = spardyn.load_case("paper-A").native()
    reference = Reference(case)
    dt = case["simulation"]["time_step"]
    start = time.perf_counter()
    _, _, loads = reference.run(dt, args.steps, case["simulation"]["ramp_duration"], args.iterations)
    elapsed = time.perf_counter() - start
    print(f"equilibrium {np.array2string(reference.equilibrium, precision=6)}")
    print(
        f"{args.steps} steps in {elapsed:.3f} s: {elapsed / args.steps * 1e6:.1f} us per step, {elapsed / loads * 1e6:.1f} us per load"
    )


if __name__ == "__main__":
    main()
