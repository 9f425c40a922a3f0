//! Quasi-static multi-component catenary mooring lines and the mooring restoring force of a
//! spar (Agarwal & Jain 2003, sections 4-7 and eqs. 15-17).
//!
//! # One line
//!
//! A [`Line`] is a list of uniform [`Segment`]s from the fairlead to an anchor on a flat,
//! rigid, frictionless seabed (the paper's mooring line, clump weight and anchor line). Each
//! segment has an unstretched length `L` (m), a submerged weight per length `w > 0` (N/m) and
//! an axial stiffness `EA` (N). The unknowns are the horizontal force `H` (N, constant along
//! the line) and the vertical force `V` (N) at the fairlead. Walking down from the fairlead,
//! a segment whose top carries `Vt` hangs down to `Vb = Vt - w L`; the exact elastic catenary
//! (the default, [`StretchModel::Exact`], as in MoorPy and MAP++) gives its projections
//!
//! ```text
//! x = (H/w) [asinh(Vt/H) - asinh(Vb/H)] + H L / EA
//! z = (H/w) [sqrt(1 + (Vt/H)^2) - sqrt(1 + (Vb/H)^2)] + L (Vt + Vb) / (2 EA)
//! ```
//!
//! The segment in which the cumulative weight reaches `V` touches down with zero slope: its
//! hanging part is `Vt / w` long (`Vb = 0`), its rest and every segment below lie on the
//! seabed with tension `H` and stretch `H / EA`. If `V >= W_total` the whole line hangs and the
//! anchor carries the uplift `V - W_total`. [`Line::equilibrium`] solves the closure equations
//! `x(H, V) = span`, `z(H, V) = height` by Newton's method with the analytic Jacobian; every
//! regime boundary (touchdown moving from one segment to the next, lift-off of the anchor) is
//! continuous with a continuous Jacobian, so one Newton iteration covers them all.
//!
//! For the exact model the closure is the gradient of the complementary energy
//! `Pi*(H, V) = sum of integral (T + T^2 / (2 EA)) ds`, `T = sqrt(H^2 + v(s)^2)`, which is
//! convex in `(H, V)`: the closure Jacobian is symmetric positive definite and the Newton
//! step is a descent direction of `Pi* - H span - V height`, so a backtracking line search on
//! that function converges from any positive start. The line's stiffness
//! `d(H, V)/d(span, height)` is the inverse of the Jacobian (symmetric for the exact model).
//!
//! The paper's approximate stretch ([`StretchModel::Paper`], eqs. 8-9) stretches each segment
//! uniformly, `S = S0 [1 + (T - T0) / EA]` with `T` the mean of its end tensions and `T0` that
//! mean in the initial state, keeps its weight (`w = S0 w0 / S`) and takes the inextensible
//! catenary on `S`; its Jacobian is analytic too but not symmetric.
//!
//! A solution whose tension exceeds [`STRAIN_LIMIT`]` x EA` (or the line's own limit) or a
//! segment's `maximum_tension` is an error, as is a span so short that the line would go
//! slack (`H -> 0`).
//!
//! # Initial configuration and force-excursion
//!
//! [`initial_configuration`] derives the first segment's length from `H0`, the fairlead angle
//! and height (paper section 6); [`force_excursion`] traces `H`, `V` and their slopes against
//! the fairlead's horizontal excursion (section 7, Fig. 7).
//!
//! # The mooring system
//!
//! [`MooringSystem::evaluate`] turns each line's pull on its fairlead, `F = H e_h - V e_z`,
//! into the generalized force `Q = sum of J^T F` on the pose
//! `x = [surge, sway, heave, roll, pitch, yaw]` (see `spardyn_body::Kinematics`) and its
//! tangent stiffness `K = -dQ/dx`, either geometrically exact or as the paper's horizontal
//! springs ([`SystemForm`]).
//!
//! # Units and limits
//!
//! SI throughout: m, N, N/m, rad. Quasi-static: no line drag, inertia or current; the seabed
//! is flat and frictionless and the anchor lies on it. Not for taut or buoyant (negative
//! weight) lines, or lines whose both ends are off the seabed at different depths.
#![allow(non_snake_case)]

mod catenary;
mod error;
mod excursion;
mod initial;
mod line;
pub mod paper;
mod point;
mod root;
mod segment;
mod system;
mod table;

pub use error::{InitialSolution, MooringError};
pub use excursion::{ExcursionPoint, force_excursion};
pub use initial::{InitialConfiguration, initial_configuration};
pub use line::{Equilibrium, Line, LineGuess, LineSolution, Regime, StretchModel};
pub use point::Point;
pub use segment::Segment;
pub use system::{
    LineEvaluation, LineGeometry, MooredLine, MooringLoad, MooringState, MooringSystem, SystemForm,
};
pub use table::{LineTable, TableSettings};

/// Default largest strain `T / EA` a segment may take (1 %, beyond steel's elastic range).
pub const STRAIN_LIMIT: f64 = 0.01;

#[cfg(test)]
mod test_lines;
