//! Everything hydrodynamic about the spar hull: geometry, hydrostatics, mass and added mass,
//! linear waves and the Morison wave loads on the moving hull (Agarwal & Jain 2003, sections
//! 8-9; docs/model.md sections 1 and 4-7).
//!
//! # Frame and units
//! SI throughout (m, s, kg, N, rad). Global frame: X along the wave at heading 0, Z up, `z = 0`
//! the still water level, the seabed at `z = -h`. The hull is a stack of axisymmetric
//! [`Section`]s from the keel up; heights `zeta` are measured along its axis from the keel. The
//! six degrees of freedom `x = [surge, sway, heave, roll, pitch, yaw]` are at the centre of
//! gravity (CG), whose reference position is `(0, 0, z_G)` with `z_G = -draft + cg_above_keel`;
//! poses, point Jacobians and generalized forces `Q = J^T F` come from [`spardyn_body`].
//!
//! # What it computes
//! - [`Hull`]: volume, centre of buoyancy, waterplane area `A_wp = pi D^2/4` and second moment
//!   `I_wp = pi D^4/64` at the draft (exact for cylinders and cone frustums).
//! - [`Hydrostatics`]: `K33 = rho g A_wp`, `K44 = K55 = rho g Vol (z_B - z_G) + rho g I_wp`.
//! - [`rigid_body_mass`], [`solid_cylinder_inertia`] and [`added_mass`]:
//!   `A = int (Cm - 1) rho pi D^2/4 J^T P J dz` over the draft, e.g. `A11 = int a dz`,
//!   `A15 = int a (z - z_G) dz`, `A24 = -A15`, `A44 = A55 = int a (z - z_G)^2 dz`.
//! - [`WaveField`], [`AiryWave`]: with `s = z + h` and the phase
//!   `theta = k (x cos beta + y sin beta) - omega t`, `eta = (H/2) cos theta`,
//!   `u_h = omega (H/2) cosh(k s)/sinh(k h) cos theta`,
//!   `w = omega (H/2) sinh(k s)/sinh(k h) sin theta`, their time derivatives and
//!   `p/rho = g (H/2) cosh(k s)/cosh(k h) cos theta`, with `omega^2 = g k tanh(k h)` solved by
//!   [`wavenumber`].
//! - [`Spectrum`] (JONSWAP, Pierson-Moskowitz, a table; `f` in Hz, `S` in m^2/Hz) and its
//!   [`Spectrum::discretize`] into [`Component`]s (equal frequency with random offsets, or equal
//!   energy; seeded phases; cos-2s spreading); [`IrregularSea`] sums them
//!   (`eta = sum a_i cos theta_i` and the kinematics alike), fast along the strips' line.
//! - [`Current`] (uniform or power law over depth), added to the velocity by [`WithCurrent`].
//! - [`MorisonModel::loads`]: per strip of length `dl`,
//!   `f = [Cm rho A (du/dt)_n + 0.5 rho Cd D |(u - v_s)_n| (u - v_s)_n] dl` (n: normal to the
//!   displaced axis), from the keel up to the instantaneous free surface, plus the axial
//!   Froude-Krylov pressure on the keel, steps and tapers and the keel disc's inertia; returned
//!   as `Q = sum J^T f` (N, N m).
//!
//! # Modelling choices (where the paper is silent; docs/model.md's \[choice\] items)
//! - **Draft** (paper data, [`reference`](mod@reference)): 198.14 m, twice the centre of
//!   buoyancy's height 92.4 + 6.67 m of a uniform cylinder.
//! - **Inertias**: [`solid_cylinder_inertia`] spreads the mass uniformly over the hull's solid
//!   of revolution (the paper gives none).
//! - **Heave added mass** ([`HeaveAddedMass`]): `KeelDisk` (default) `rho D_keel^3/6`, half the
//!   disc-in-infinite-fluid value since only the keel face is wetted; `None`; `Lateral`
//!   (`A33 = A11`), physically unsound, but it is what the paper's Table 3 steady-state heave
//!   period implies (the lateral added mass of the paper's spar is about its own mass, and
//!   39.79/28.04 = sqrt(2.01)).
//! - **Yaw added mass** is zero (slender body, Morison).
//! - **Heave excitation**: the dynamic pressure on the keel face and on every horizontal-facing
//!   area (steps, tapers, a submerged top), plus the keel disc's inertia term
//!   `rho D_keel^3/6 (e . du/dt)` at the keel (kept for `Lateral`, dropped for `None`), all
//!   along the hull axis through `J^T`. No axial drag; the pressure's variation across the keel
//!   face (a moment about 1e-4 of the strips') is neglected.
//! - **Stretching** ([`Stretching`]): Wheeler (default) maps a point at `z` to
//!   `z' = (z - eta_c) h / (h + eta_c)` with `eta_c` the elevation where the displaced axis
//!   crosses the surface (the column's elevation, not each point's: identical for an upright
//!   hull, up to 0.3 % of the surge force for the paper's spar pitched 0.04 rad, and it keeps
//!   the stretched strips evenly spaced); `Extrapolation` holds the `z = 0` values above
//!   `z = 0`; `None` integrates to `z = 0`.
//! - **Strips**: `strip_count` intervals shared among the sections in proportion to their
//!   lengths (at least one each, rounded up to even), each section's wetted part, up to the
//!   surface, integrated by the composite Simpson rule (fourth order: 2e-5 in surge and 8e-5 in
//!   pitch for the paper's spar at rest with 20 intervals, where 40 midpoint strips gave 8e-4
//!   and 1.6e-3).
//! - **Dynamic pressure** in [`FluidKinematics`] is per unit density (`p/rho`, m^2/s^2): a wave
//!   field is kinematic; the Morison model multiplies by `rho`.
//! - **Validation**: `Cm >= 1` (a smaller value is a negative added mass), `Cd >= 0`, the draft
//!   and the CG inside the hull, the keel above the seabed, `0 <= H < 2 h`.
//!
//! # Not modelled
//! Diffraction beyond the Morison inertia coefficient (the paper's spar has `k a = 0.52`, where
//! MacCamy-Fuchs gives an effective inertia coefficient of 1.99, so `Cm = 2` is consistent; the
//! phase lag it also predicts is ignored), second-order (slow drift, mean drift) forces, the
//! hull's hydrostatic restoring at large angles (the [`Hydrostatics`] stiffness is the linear,
//! upright one), viscous heave damping.
#![allow(non_snake_case)]

pub mod current;
pub mod error;
pub mod fluid;
pub mod geometry;
pub mod hydrostatics;
pub mod irregular;
pub mod mass;
pub mod morison;
pub mod reference;
pub mod spectrum;
pub mod waves;

pub use current::{Current, CurrentProfile, WithCurrent};
pub use error::HydroError;
pub use fluid::Fluid;
pub use geometry::{Hull, Section, circle_area};
pub use hydrostatics::Hydrostatics;
pub use irregular::IrregularSea;
pub use mass::{
    HeaveAddedMass, added_mass, keel_disk_added_mass, rigid_body_mass, solid_cylinder_inertia,
};
pub use morison::{MorisonModel, MorisonOptions, Stretching, Waterline};
pub use spardyn_isa::InstructionSet;
pub use spectrum::{Component, Discretization, DiscretizationOptions, Spectrum, Spreading};
pub use waves::{AiryWave, FluidKinematics, LineKinematics, Pressure, WaveField, wavenumber};
